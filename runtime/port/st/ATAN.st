(* ATAN: Y = atan(X) (blocks/unary.hpp). fbchart computes it in REAL (atanf); an IEC compiler may
   compute it in LREAL and round (matiec: C's atan), which can differ in the last bit. *)
Y := DCC_FINITE(ATAN(X));
