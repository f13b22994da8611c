(* MUL_I: Y = X1 * X2 * X3 * X4, exact, saturated at the range of INT with QF. With no factor 0 the
   magnitude never shrinks, so the running product is clamped just beyond the range, as fbchart's
   blocks/mul.hpp does: the sign and the flag stay right. *)
VAR
  p : LINT;
END_VAR
p := INT_TO_LINT(X1);
IF p > 32769 THEN p := 32769; ELSIF p < -32769 THEN p := -32769; END_IF;
p := p * INT_TO_LINT(X2);
IF p > 32769 THEN p := 32769; ELSIF p < -32769 THEN p := -32769; END_IF;
p := p * INT_TO_LINT(X3);
IF p > 32769 THEN p := 32769; ELSIF p < -32769 THEN p := -32769; END_IF;
p := p * INT_TO_LINT(X4);
IF p > 32769 THEN p := 32769; ELSIF p < -32769 THEN p := -32769; END_IF;
IF p > 32767 THEN
  Y := LINT_TO_INT(32767); QF := TRUE;
ELSIF p < -32768 THEN
  Y := LINT_TO_INT(-32768); QF := TRUE;
ELSE
  Y := LINT_TO_INT(p); QF := FALSE;
END_IF;
