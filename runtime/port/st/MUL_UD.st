(* MUL_UD: Y = X1 * X2 * X3 * X4, exact, saturated at the range of UDINT with QF (blocks/mul.hpp).
   The product of two UDINTs takes 64 bits, more than LINT holds once a third factor comes: each
   step asks first whether the product would pass the range (p > 4294967295 / x) and holds it at
   4294967296, one past the range, if so. A factor 0 still gives 0, as the exact product does. *)
VAR
  p : LINT;
  x : LINT;
END_VAR
p := UDINT_TO_LINT(X1);
x := UDINT_TO_LINT(X2);
IF x = 0 THEN p := 0; ELSIF p > 4294967295 / x THEN p := 4294967296; ELSE p := p * x; END_IF;
x := UDINT_TO_LINT(X3);
IF x = 0 THEN p := 0; ELSIF p > 4294967295 / x THEN p := 4294967296; ELSE p := p * x; END_IF;
x := UDINT_TO_LINT(X4);
IF x = 0 THEN p := 0; ELSIF p > 4294967295 / x THEN p := 4294967296; ELSE p := p * x; END_IF;
IF p > 4294967295 THEN
  Y := LINT_TO_UDINT(4294967295); QF := TRUE;
ELSE
  Y := LINT_TO_UDINT(p); QF := FALSE;
END_IF;
