(* PT1: Y(n) = Y(n-1) + (TA/T)·(X - Y(n-1)) in REAL, T limited to T >= TA; S = 1 sets Y = SV
   (blocks/pt1.hpp). TA_MS: the sampling time of the instance's group in ms. *)
VAR
  ystate : REAL;
  t_lim : REAL;
END_VAR
IF T < TA_MS THEN t_lim := TA_MS; ELSE t_lim := T; END_IF;
IF S THEN
  ystate := SV;
ELSE
  ystate := DCC_FINITE(ystate + (TA_MS / t_lim) * (X - ystate));
END_IF;
Y := ystate;
