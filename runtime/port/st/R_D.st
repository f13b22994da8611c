(* R_D: Y = X truncated toward 0 as DINT, saturated at its range with QF (blocks/convert.hpp). No REAL
   lies between -2^31 - 1 and -2^31, so the truncation is below -2^31 exactly where X is. *)
IF X < -2147483648.0 THEN
  Y := -2147483648; QF := TRUE;
ELSIF X >= 2147483648.0 THEN
  Y := 2147483647; QF := TRUE;
ELSE
  Y := TRUNC(X); QF := FALSE;
END_IF;
