(* DIV_I: Y = X1 / X2 truncated toward 0, YMOD = X1 - Y·X2 (the sign of X1); X2 = 0: Y = the range
   limit of X1's sign, YMOD = 0, QF; 0/0 keeps the outputs; the one overflow, the minimum / -1,
   saturates at the maximum with QF (blocks/div.hpp). Computed in LINT, where it cannot overflow. *)
VAR
  q : LINT;
END_VAR
IF X2 = 0 THEN
  QF := TRUE;
  IF X1 > 0 THEN
    Y := LINT_TO_INT(32767); YMOD := 0;
  ELSIF X1 < 0 THEN
    Y := LINT_TO_INT(-32768); YMOD := 0;
  END_IF;
ELSE
  q := INT_TO_LINT(X1) / INT_TO_LINT(X2);
  IF q > 32767 THEN
    Y := LINT_TO_INT(32767); QF := TRUE;
  ELSE
    Y := LINT_TO_INT(q); QF := FALSE;
  END_IF;
  YMOD := LINT_TO_INT(INT_TO_LINT(X1) MOD INT_TO_LINT(X2));
END_IF;
