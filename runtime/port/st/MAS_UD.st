(* MAS_UD: Y = the largest of X1..X4 (blocks/extremum.hpp); QF stays 0: a selection cannot overflow. *)
VAR
  m : UDINT;
END_VAR
m := X1;
IF m < X2 THEN m := X2; END_IF;
IF m < X3 THEN m := X3; END_IF;
IF m < X4 THEN m := X4; END_IF;
Y := m;
QF := FALSE;
