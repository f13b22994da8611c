(* D_I: Y = X saturated at the range of INT, QF where it saturates (blocks/convert.hpp). *)
IF X > 32767 THEN
  Y := 32767; QF := TRUE;
ELSIF X < -32768 THEN
  Y := -32768; QF := TRUE;
ELSE
  Y := DINT_TO_INT(X); QF := FALSE;
END_IF;
