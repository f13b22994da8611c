(* PIC: PI controller. YE = (W1 + W2) - (X1 + X2); with EN = 0 Y = YI = 0 and the integrator
   cleared; else P = KP·YE (0 while IC), YI = YI(n-1) + (TA/TN)·KP·YE (held while HI, SV while S),
   Y = P + YI + WP limited to LL ... LU, the integrator moving at a limit only until Y reaches it
   (blocks/pic.hpp). TA_MS: the sampling time of the instance's group in ms. *)
VAR
  yistate : REAL;
  tn_lim : REAL;
  kpye : REAL;
  p : REAL;
  yi_new : REAL;
  yo : REAL;
  bound : REAL;
  at_lu : BOOL;
  at_ll : BOOL;
END_VAR
IF TN < TA_MS THEN tn_lim := TA_MS; ELSE tn_lim := TN; END_IF;
YE := DCC_FINITE((W1 + W2) - (X1 + X2));
IF NOT EN_v THEN
  yistate := 0.0;
  Y := 0.0;
  YI := 0.0;
  QU := FALSE;
  QL := FALSE;
ELSE
  kpye := DCC_FINITE(KP * YE);
  IF IC THEN p := 0.0; ELSE p := kpye; END_IF;
  IF S THEN
    yi_new := SV;
  ELSIF HI THEN
    yi_new := yistate;
  ELSE
    yi_new := DCC_FINITE(yistate + (TA_MS / tn_lim) * kpye);
  END_IF;
  yo := DCC_FINITE(p + yi_new + WP);
  IF yo < LU AND yo > LL THEN
    at_lu := FALSE; at_ll := FALSE;
  ELSIF LL >= LU THEN
    yo := LU; at_lu := TRUE; at_ll := TRUE;
  ELSIF yo >= LU THEN
    yo := LU; at_lu := TRUE; at_ll := FALSE;
  ELSIF yo <= LL THEN
    yo := LL; at_lu := FALSE; at_ll := TRUE;
  ELSE
    at_lu := FALSE; at_ll := FALSE;
  END_IF;
  IF NOT S THEN
    IF at_lu AND at_ll THEN
      yi_new := yistate;
    ELSIF at_lu AND yi_new > yistate THEN
      bound := DCC_FINITE(LU - p - WP);
      IF yistate < bound THEN yi_new := bound; ELSE yi_new := yistate; END_IF;
    ELSIF at_ll AND yi_new < yistate THEN
      bound := DCC_FINITE(LL - p - WP);
      IF bound < yistate THEN yi_new := bound; ELSE yi_new := yistate; END_IF;
    END_IF;
  END_IF;
  yistate := yi_new;
  Y := yo;
  YI := yi_new;
  QU := at_lu;
  QL := at_ll;
END_IF;
