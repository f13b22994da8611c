(* RGE: Y follows X at most TA/TU per cycle away from 0 and TA/TD towards 0 (only as far as 0 in one
   cycle), with no limit where TU or TD is 0; S = 1 sets Y = SV; QE = Y has reached X
   (blocks/rge.hpp, std::min and std::max in their order). TA_MS: the sampling time in ms. *)
VAR
  ystate : REAL;
  yv : REAL;
  rising : BOOL;
  up : BOOL;
  tsel : REAL;
  target : REAL;
  cand : REAL;
END_VAR
yv := ystate;
IF S THEN
  yv := SV;
ELSIF X <> yv THEN
  rising := X > yv;
  IF rising THEN up := yv >= 0.0; ELSE up := yv <= 0.0; END_IF;
  IF up THEN tsel := TU; ELSE tsel := TD; END_IF;
  target := X;
  IF NOT up THEN
    IF rising THEN
      IF 0.0 < X THEN target := 0.0; END_IF;
    ELSE
      IF X < 0.0 THEN target := 0.0; END_IF;
    END_IF;
  END_IF;
  IF tsel > 0.0 THEN
    IF rising THEN
      cand := yv + TA_MS / tsel;
      IF cand < target THEN yv := cand; ELSE yv := target; END_IF;
    ELSE
      cand := yv - TA_MS / tsel;
      IF target < cand THEN yv := cand; ELSE yv := target; END_IF;
    END_IF;
  ELSE
    yv := target;
  END_IF;
END_IF;
ystate := DCC_FINITE(yv);
Y := ystate;
QE := ystate = X;
