(* DIV_SI: Y = X1 / X2 truncated toward 0, YMOD = X1 - Y·X2 (the sign of X1); X2 = 0: Y = the range
   limit of X1's sign, YMOD = 0, QF; 0/0 keeps the outputs; a quotient beyond the range saturates
   with QF (blocks/div.hpp). Computed in LINT, where it cannot overflow. *)
VAR
  q : LINT;
END_VAR
IF X2 = 0 THEN
  QF := TRUE;
  IF X1 > 0 THEN
    Y := LINT_TO_SINT(127); YMOD := 0;
  ELSIF X1 < 0 THEN
    Y := LINT_TO_SINT(-128); YMOD := 0;
  END_IF;
ELSE
  q := SINT_TO_LINT(X1) / SINT_TO_LINT(X2);
  IF q > 127 THEN
    Y := LINT_TO_SINT(127); QF := TRUE;
  ELSE
    Y := LINT_TO_SINT(q); QF := FALSE;
  END_IF;
  YMOD := LINT_TO_SINT(SINT_TO_LINT(X1) MOD SINT_TO_LINT(X2));
END_IF;
