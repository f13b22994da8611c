(* AVA, REAL: Y = |X|, SN = X < 0 (blocks/ava.hpp). *)
SN := X < 0.0;
(* + 0.0: ABS of -0.0 may keep its sign (matiec: op < 0 ? -op : op); |X| is +0 as fabs gives it. *)
Y := DCC_FINITE(ABS(X) + 0.0);
