(* PDE: on delay. Q = 1 once I has been 1 for more than T, counted in cycles of TA: T/TA rounded up,
   the float quotient first shrunk by 2^-22 so that a T that is a whole number of TA is that number
   (blocks/pde.hpp, blocks/timer.hpp). TA_MS: the sampling time in ms. *)
VAR
  on_count : DINT;
  n : REAL;
  v : LREAL;
  c : DINT;
END_VAR
IF I THEN
  IF on_count < 2000000000 THEN on_count := on_count + 1; END_IF;
ELSE
  on_count := 0;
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
Q := on_count > c;
