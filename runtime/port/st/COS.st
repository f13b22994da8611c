(* COS: Y = cos(X) (blocks/unary.hpp). fbchart computes it in REAL (cosf); an IEC compiler may
   compute it in LREAL and round (matiec: C's cos), which can differ in the last bit. *)
Y := DCC_FINITE(COS(X));
