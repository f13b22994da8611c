(* MUL_SI: Y = X1 * X2 * X3 * X4, exact, saturated at the range of SINT with QF. With no factor 0 the
   magnitude never shrinks, so the running product is clamped just beyond the range, as fbchart's
   blocks/mul.hpp does: the sign and the flag stay right. *)
VAR
  p : LINT;
END_VAR
p := SINT_TO_LINT(X1);
IF p > 129 THEN p := 129; ELSIF p < -129 THEN p := -129; END_IF;
p := p * SINT_TO_LINT(X2);
IF p > 129 THEN p := 129; ELSIF p < -129 THEN p := -129; END_IF;
p := p * SINT_TO_LINT(X3);
IF p > 129 THEN p := 129; ELSIF p < -129 THEN p := -129; END_IF;
p := p * SINT_TO_LINT(X4);
IF p > 129 THEN p := 129; ELSIF p < -129 THEN p := -129; END_IF;
IF p > 127 THEN
  Y := LINT_TO_SINT(127); QF := TRUE;
ELSIF p < -128 THEN
  Y := LINT_TO_SINT(-128); QF := TRUE;
ELSE
  Y := LINT_TO_SINT(p); QF := FALSE;
END_IF;
