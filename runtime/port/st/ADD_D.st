(* ADD_D: Y = X1 + X2 + X3 + X4, summed exactly (in LINT) and saturated at the range of DINT; QF
   while saturated (blocks/add.hpp, DCC's integer rule). *)
VAR
  s : LINT;
END_VAR
s := DINT_TO_LINT(X1) + DINT_TO_LINT(X2) + DINT_TO_LINT(X3) + DINT_TO_LINT(X4);
IF s > 2147483647 THEN
  Y := LINT_TO_DINT(2147483647); QF := TRUE;
ELSIF s < -2147483648 THEN
  Y := LINT_TO_DINT(-2147483648); QF := TRUE;
ELSE
  Y := LINT_TO_DINT(s); QF := FALSE;
END_IF;
