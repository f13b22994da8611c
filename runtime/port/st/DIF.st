(* DIF: Y = (X(n) - X(n-1))·TD/TA in REAL, TD limited to TD >= 0; X(-1) = 0 (blocks/dif.hpp).
   TA_MS: the sampling time of the instance's group in ms. *)
VAR
  xprev : REAL;
  td_lim : REAL;
END_VAR
IF TD < 0.0 THEN td_lim := 0.0; ELSE td_lim := TD; END_IF;
Y := DCC_FINITE(DCC_FINITE(X - xprev) * (td_lim / TA_MS));
xprev := X;
