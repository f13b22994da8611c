(* ADD_US: Y = X1 + X2 + X3 + X4, summed exactly (in LINT) and saturated at the range of USINT; QF
   while saturated (blocks/add.hpp, DCC's integer rule). *)
VAR
  s : LINT;
END_VAR
s := USINT_TO_LINT(X1) + USINT_TO_LINT(X2) + USINT_TO_LINT(X3) + USINT_TO_LINT(X4);
IF s > 255 THEN
  Y := LINT_TO_USINT(255); QF := TRUE;
ELSIF s < 0 THEN
  Y := LINT_TO_USINT(0); QF := TRUE;
ELSE
  Y := LINT_TO_USINT(s); QF := FALSE;
END_IF;
