(* PDF: off delay. Q = 1 while I is 1 and until I has been 0 for T, counted in cycles of TA as PDE
   counts them; 0 after reset (blocks/pdf.hpp, blocks/timer.hpp). TA_MS: the sampling time in ms. *)
VAR
  off_count : DINT := 2000000000;
  n : REAL;
  v : LREAL;
  c : DINT;
END_VAR
IF I THEN
  off_count := 0;
ELSIF off_count < 2000000000 THEN
  off_count := off_count + 1;
END_IF;
n := T / TA_MS;
IF NOT (T > 0.0) THEN
  c := 0;
ELSIF NOT (n < 2.0E9) THEN
  c := 2000000000;
ELSE
  v := REAL_TO_LREAL(n) * (1.0 - 2.384185791015625E-7);
  c := TRUNC(v);
  IF DINT_TO_LREAL(c) < v THEN c := c + 1; END_IF;
END_IF;
Q := off_count <= c;
