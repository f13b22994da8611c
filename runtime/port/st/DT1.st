(* DT1: Y = (TD/T1)·(X - YPT(n-1)), YPT(n) = YPT(n-1) + (TA/T1)·(X - YPT(n-1)) in REAL, TD >= 0,
   T1 >= TA; S = 1 sets Y = SV and YPT = X - SV·T1/TD, both hold with TD = 0 (blocks/dt1.hpp).
   TA_MS: the sampling time of the instance's group in ms. *)
VAR
  yptstate : REAL;
  td_lim : REAL;
  t1_lim : REAL;
  err : REAL;
END_VAR
IF TD < 0.0 THEN td_lim := 0.0; ELSE td_lim := TD; END_IF;
IF T1 < TA_MS THEN t1_lim := TA_MS; ELSE t1_lim := T1; END_IF;
IF S THEN
  IF td_lim <> 0.0 THEN
    yptstate := DCC_FINITE(X - SV * (t1_lim / td_lim));
    Y := SV;
    YPT := yptstate;
  END_IF;
ELSE
  err := DCC_FINITE(X - yptstate);
  Y := DCC_FINITE((td_lim / t1_lim) * err);
  yptstate := DCC_FINITE(yptstate + (TA_MS / t1_lim) * err);
  YPT := yptstate;
END_IF;
