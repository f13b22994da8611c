(* MAS, REAL: Y = the largest of X1..X4, taken pairwise left to right as std::max does (the second
   only where the first is less) (blocks/extremum.hpp). *)
VAR
  m : REAL;
END_VAR
m := X1;
IF m < X2 THEN m := X2; END_IF;
IF m < X3 THEN m := X3; END_IF;
IF m < X4 THEN m := X4; END_IF;
Y := DCC_FINITE(m);
