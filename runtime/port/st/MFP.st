(* MFP: pulse. A rising edge of I starts a pulse of max(1, T/TA) cycles (counted as PDE counts
   them), not retriggered while it runs (blocks/mfp.hpp, blocks/timer.hpp). TA_MS: the sampling
   time in ms. *)
VAR
  since : DINT;
  iprev : BOOL;
  n : REAL;
  v : LREAL;
  c : DINT;
END_VAR
IF since > 0 AND since < 2000000000 THEN since := since + 1; END_IF;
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
IF c < 1 THEN c := 1; END_IF;
IF since > c THEN since := 0; END_IF;
IF I AND NOT iprev AND since = 0 THEN since := 1; END_IF;
iprev := I;
Q := since > 0;
