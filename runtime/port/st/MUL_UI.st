(* MUL_UI: Y = X1 * X2 * X3 * X4, exact, saturated at the range of UINT with QF. With no factor 0 the
   magnitude never shrinks, so the running product is clamped just beyond the range, as fbchart's
   blocks/mul.hpp does: the sign and the flag stay right. *)
VAR
  p : LINT;
END_VAR
p := UINT_TO_LINT(X1);
IF p > 65537 THEN p := 65537; ELSIF p < -65537 THEN p := -65537; END_IF;
p := p * UINT_TO_LINT(X2);
IF p > 65537 THEN p := 65537; ELSIF p < -65537 THEN p := -65537; END_IF;
p := p * UINT_TO_LINT(X3);
IF p > 65537 THEN p := 65537; ELSIF p < -65537 THEN p := -65537; END_IF;
p := p * UINT_TO_LINT(X4);
IF p > 65537 THEN p := 65537; ELSIF p < -65537 THEN p := -65537; END_IF;
IF p > 65535 THEN
  Y := LINT_TO_UINT(65535); QF := TRUE;
ELSIF p < 0 THEN
  Y := LINT_TO_UINT(0); QF := TRUE;
ELSE
  Y := LINT_TO_UINT(p); QF := FALSE;
END_IF;
