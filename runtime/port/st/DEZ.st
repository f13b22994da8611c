(* DEZ: Y = 0 for |X| <= TH, else X moved towards 0 by TH; TH limited to TH >= 0 (blocks/dez.hpp). *)
VAR
  th_lim : REAL;
END_VAR
IF TH < 0.0 THEN th_lim := 0.0; ELSE th_lim := TH; END_IF;
IF X > th_lim THEN
  Y := X - th_lim;
ELSIF X < -th_lim THEN
  Y := X + th_lim;
ELSE
  Y := 0.0;
END_IF;
