(* AVA_D: Y = |X|, SN = X < 0; |-2147483648| beyond the range saturates at 2147483647 with QF (blocks/ava.hpp). *)
VAR
  a : LINT;
END_VAR
SN := X < 0;
a := DINT_TO_LINT(X);
IF a < 0 THEN a := -a; END_IF;
IF a > 2147483647 THEN
  Y := LINT_TO_DINT(2147483647); QF := TRUE;
ELSE
  Y := LINT_TO_DINT(a); QF := FALSE;
END_IF;
