(* INT: Y(n) = Y(n-1) + (TA/TI)·X, in REAL, TI limited to TI >= TA, then limited to LL ... LU;
   S = 1 sets Y = SV (blocks/int.hpp). TA_MS is the sampling time of the instance's group in ms,
   set by the program that calls it. *)
VAR
  ystate : REAL;
  ti_lim : REAL;
  yn : REAL;
END_VAR
ti_lim := MAX(TI, TA_MS);
IF S THEN
  yn := SV;
ELSE
  yn := DCC_FINITE(ystate + (TA_MS / ti_lim) * X);
END_IF;
IF yn < LU AND yn > LL THEN
  QU := FALSE; QL := FALSE;
ELSIF LL >= LU THEN
  yn := LU; QU := TRUE; QL := TRUE;
ELSIF yn >= LU THEN
  yn := LU; QU := TRUE; QL := FALSE;
ELSIF yn <= LL THEN
  yn := LL; QU := FALSE; QL := TRUE;
ELSE
  QU := FALSE; QL := FALSE;
END_IF;
ystate := yn;
Y := yn;
