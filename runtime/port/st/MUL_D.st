(* MUL_D: Y = X1 * X2 * X3 * X4, exact, saturated at the range of DINT with QF. With no factor 0 the
   magnitude never shrinks, so the running product is clamped just beyond the range, as fbchart's
   blocks/mul.hpp does: the sign and the flag stay right. *)
VAR
  p : LINT;
END_VAR
p := DINT_TO_LINT(X1);
IF p > 2147483649 THEN p := 2147483649; ELSIF p < -2147483649 THEN p := -2147483649; END_IF;
p := p * DINT_TO_LINT(X2);
IF p > 2147483649 THEN p := 2147483649; ELSIF p < -2147483649 THEN p := -2147483649; END_IF;
p := p * DINT_TO_LINT(X3);
IF p > 2147483649 THEN p := 2147483649; ELSIF p < -2147483649 THEN p := -2147483649; END_IF;
p := p * DINT_TO_LINT(X4);
IF p > 2147483649 THEN p := 2147483649; ELSIF p < -2147483649 THEN p := -2147483649; END_IF;
IF p > 2147483647 THEN
  Y := LINT_TO_DINT(2147483647); QF := TRUE;
ELSIF p < -2147483648 THEN
  Y := LINT_TO_DINT(-2147483648); QF := TRUE;
ELSE
  Y := LINT_TO_DINT(p); QF := FALSE;
END_IF;
