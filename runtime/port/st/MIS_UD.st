(* MIS_UD: Y = the smallest of X1..X4 (blocks/extremum.hpp); QF stays 0: a selection cannot overflow. *)
VAR
  m : UDINT;
END_VAR
m := X1;
IF X2 < m THEN m := X2; END_IF;
IF X3 < m THEN m := X3; END_IF;
IF X4 < m THEN m := X4; END_IF;
Y := m;
QF := FALSE;
