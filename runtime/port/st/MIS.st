(* MIS, REAL: Y = the smallest of X1..X4, taken pairwise left to right as std::min does (the second
   only where it is less) (blocks/extremum.hpp). *)
VAR
  m : REAL;
END_VAR
m := X1;
IF X2 < m THEN m := X2; END_IF;
IF X3 < m THEN m := X3; END_IF;
IF X4 < m THEN m := X4; END_IF;
Y := DCC_FINITE(m);
