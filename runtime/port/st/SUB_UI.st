(* SUB_UI: Y = X1 - X2, exact (in LINT) and saturated at the range of UINT; QF while saturated
   (blocks/sub.hpp, DCC's integer rule). *)
VAR
  s : LINT;
END_VAR
s := UINT_TO_LINT(X1) - UINT_TO_LINT(X2);
IF s > 65535 THEN
  Y := LINT_TO_UINT(65535); QF := TRUE;
ELSIF s < 0 THEN
  Y := LINT_TO_UINT(0); QF := TRUE;
ELSE
  Y := LINT_TO_UINT(s); QF := FALSE;
END_IF;
