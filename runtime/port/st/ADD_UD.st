(* ADD_UD: Y = X1 + X2 + X3 + X4, summed exactly (in LINT) and saturated at the range of UDINT; QF
   while saturated (blocks/add.hpp, DCC's integer rule). *)
VAR
  s : LINT;
END_VAR
s := UDINT_TO_LINT(X1) + UDINT_TO_LINT(X2) + UDINT_TO_LINT(X3) + UDINT_TO_LINT(X4);
IF s > 4294967295 THEN
  Y := LINT_TO_UDINT(4294967295); QF := TRUE;
ELSIF s < 0 THEN
  Y := LINT_TO_UDINT(0); QF := TRUE;
ELSE
  Y := LINT_TO_UDINT(s); QF := FALSE;
END_IF;
