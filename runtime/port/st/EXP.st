(* EXP: Y = exp(X) (blocks/unary.hpp). fbchart computes it in REAL (expf); an IEC compiler may
   compute it in LREAL and round (matiec: C's exp), which can differ in the last bit. *)
Y := DCC_FINITE(EXP(X));
