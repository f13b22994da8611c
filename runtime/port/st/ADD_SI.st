(* ADD_SI: Y = X1 + X2 + X3 + X4, summed exactly (in LINT) and saturated at the range of SINT; QF
   while saturated (blocks/add.hpp, DCC's integer rule). *)
VAR
  s : LINT;
END_VAR
s := SINT_TO_LINT(X1) + SINT_TO_LINT(X2) + SINT_TO_LINT(X3) + SINT_TO_LINT(X4);
IF s > 127 THEN
  Y := LINT_TO_SINT(127); QF := TRUE;
ELSIF s < -128 THEN
  Y := LINT_TO_SINT(-128); QF := TRUE;
ELSE
  Y := LINT_TO_SINT(s); QF := FALSE;
END_IF;
