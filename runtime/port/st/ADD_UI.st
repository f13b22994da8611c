(* ADD_UI: Y = X1 + X2 + X3 + X4, summed exactly (in LINT) and saturated at the range of UINT; QF
   while saturated (blocks/add.hpp, DCC's integer rule). *)
VAR
  s : LINT;
END_VAR
s := UINT_TO_LINT(X1) + UINT_TO_LINT(X2) + UINT_TO_LINT(X3) + UINT_TO_LINT(X4);
IF s > 65535 THEN
  Y := LINT_TO_UINT(65535); QF := TRUE;
ELSIF s < 0 THEN
  Y := LINT_TO_UINT(0); QF := TRUE;
ELSE
  Y := LINT_TO_UINT(s); QF := FALSE;
END_IF;
