(* AVA_I: Y = |X|, SN = X < 0; |-32768| beyond the range saturates at 32767 with QF (blocks/ava.hpp). *)
VAR
  a : LINT;
END_VAR
SN := X < 0;
a := INT_TO_LINT(X);
IF a < 0 THEN a := -a; END_IF;
IF a > 32767 THEN
  Y := LINT_TO_INT(32767); QF := TRUE;
ELSE
  Y := LINT_TO_INT(a); QF := FALSE;
END_IF;
