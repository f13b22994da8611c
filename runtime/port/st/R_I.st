(* R_I: Y = X truncated toward 0 as INT, saturated at its range with QF (blocks/convert.hpp). Its
   truncation is below -32768 exactly where X <= -32769, and at or above 32768 where X is. *)
IF X <= -32769.0 THEN
  Y := -32768; QF := TRUE;
ELSIF X >= 32768.0 THEN
  Y := 32767; QF := TRUE;
ELSE
  Y := TRUNC(X); QF := FALSE;
END_IF;
