(* MUL_US: Y = X1 * X2 * X3 * X4, exact, saturated at the range of USINT with QF. With no factor 0 the
   magnitude never shrinks, so the running product is clamped just beyond the range, as fbchart's
   blocks/mul.hpp does: the sign and the flag stay right. *)
VAR
  p : LINT;
END_VAR
p := USINT_TO_LINT(X1);
IF p > 257 THEN p := 257; ELSIF p < -257 THEN p := -257; END_IF;
p := p * USINT_TO_LINT(X2);
IF p > 257 THEN p := 257; ELSIF p < -257 THEN p := -257; END_IF;
p := p * USINT_TO_LINT(X3);
IF p > 257 THEN p := 257; ELSIF p < -257 THEN p := -257; END_IF;
p := p * USINT_TO_LINT(X4);
IF p > 257 THEN p := 257; ELSIF p < -257 THEN p := -257; END_IF;
IF p > 255 THEN
  Y := LINT_TO_USINT(255); QF := TRUE;
ELSIF p < 0 THEN
  Y := LINT_TO_USINT(0); QF := TRUE;
ELSE
  Y := LINT_TO_USINT(p); QF := FALSE;
END_IF;
