(* SUB_I: Y = X1 - X2, exact (in LINT) and saturated at the range of INT; QF while saturated
   (blocks/sub.hpp, DCC's integer rule). *)
VAR
  s : LINT;
END_VAR
s := INT_TO_LINT(X1) - INT_TO_LINT(X2);
IF s > 32767 THEN
  Y := LINT_TO_INT(32767); QF := TRUE;
ELSIF s < -32768 THEN
  Y := LINT_TO_INT(-32768); QF := TRUE;
ELSE
  Y := LINT_TO_INT(s); QF := FALSE;
END_IF;
