(* PT2: semi-implicit Euler, V(n) = V + (TA/T)·((X - Y) - 2·D·V), Y(n) = Y + (TA/T)·V(n) in REAL,
   D limited to 0 ... 1e6, T to T >= TA·max(1, 2·D); S = 1 sets Y = SV, V = 0 (blocks/pt2.hpp).
   TA_MS: the sampling time of the instance's group in ms. *)
VAR
  ystate : REAL;
  vstate : REAL;
  d_lim : REAL;
  m : REAL;
  t_lim : REAL;
  a : REAL;
  two : REAL;
END_VAR
(* A literal in an expression may be computed in LREAL (matiec writes it as a C double): the 2 is a
   REAL variable, so 2·D·V is computed in REAL as fbchart computes it. *)
two := 2.0;
IF D < 0.0 THEN d_lim := 0.0; ELSIF 1.0E6 < D THEN d_lim := 1.0E6; ELSE d_lim := D; END_IF;
IF 1.0 < two * d_lim THEN m := two * d_lim; ELSE m := 1.0; END_IF;
IF T < TA_MS * m THEN t_lim := TA_MS * m; ELSE t_lim := T; END_IF;
IF S THEN
  ystate := SV;
  vstate := 0.0;
ELSE
  a := TA_MS / t_lim;
  vstate := DCC_FINITE(vstate + a * (DCC_FINITE(X - ystate) - two * d_lim * vstate));
  ystate := DCC_FINITE(ystate + a * vstate);
END_IF;
Y := ystate;
