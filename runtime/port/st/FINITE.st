(* DCC's rule for a REAL result: never NaN, never INF. A value beyond the largest REAL saturates
   there, NaN becomes 0 (fbchart blocks/real_guard.hpp, finite). V <> V holds for NaN alone. *)
IF ABS(V) <= 3.4028235E38 THEN
  DCC_FINITE := V;
ELSIF V <> V THEN
  DCC_FINITE := 0.0;
ELSIF V > 0.0 THEN
  DCC_FINITE := 3.4028235E38;
ELSE
  DCC_FINITE := -3.4028235E38;
END_IF;
