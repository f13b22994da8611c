(* TAN: Y = tan(X) (blocks/unary.hpp). fbchart computes it in REAL (tanf); an IEC compiler may
   compute it in LREAL and round (matiec: C's tan), which can differ in the last bit. *)
Y := DCC_FINITE(TAN(X));
