(* SIN: Y = sin(X), X in radians (blocks/sin.cpp). fbchart computes sin in REAL (sinf); an IEC
   compiler may compute it in LREAL and round (matiec: C's sin), which can differ in the last bit. *)
Y := DCC_FINITE(SIN(X));
