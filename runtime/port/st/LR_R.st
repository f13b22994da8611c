(* LR_R: Y = X as REAL, the nearest float, saturated at the largest REAL, NaN as 0; QF where X has no
   REAL value (blocks/lr_r.hpp). *)
IF X <> X THEN
  Y := 0.0; QF := TRUE;
ELSIF X > 3.4028234663852886E38 THEN
  Y := 3.4028235E38; QF := TRUE;
ELSIF X < -3.4028234663852886E38 THEN
  Y := -3.4028235E38; QF := TRUE;
ELSE
  Y := LREAL_TO_REAL(X); QF := FALSE;
END_IF;
