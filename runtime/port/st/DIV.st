(* DIV, REAL: Y = X1 / X2 in REAL, saturated, QF where it saturates; X2 = 0: Y = YIN = the largest
   REAL of X1's sign, YMOD = 0, QF; 0/0 keeps the outputs. YIN = Y truncated toward 0; YMOD =
   X1 - YIN·X2, exact below quotients of 2^24, with X1's sign (blocks/div.hpp). *)
VAR
  q : REAL;
  d : LREAL;
  r : LREAL;
END_VAR
IF X2 = 0.0 THEN
  QF := TRUE;
  IF X1 <> 0.0 THEN
    IF X1 > 0.0 THEN Y := 3.4028235E38; ELSE Y := -3.4028235E38; END_IF;
    YIN := Y;
    YMOD := 0.0;
  END_IF;
ELSE
  q := X1 / X2;
  Y := DCC_FINITE(q);
  IF ABS(Y) < 8388608.0 THEN
    YIN := DINT_TO_REAL(TRUNC(Y));
  ELSE
    YIN := Y;
  END_IF;
  d := REAL_TO_LREAL(X1) / REAL_TO_LREAL(X2);
  IF ABS(d) < 16777216.0 THEN
    r := REAL_TO_LREAL(X1) - DINT_TO_LREAL(TRUNC(d)) * REAL_TO_LREAL(X2);
    IF r = 0.0 THEN YMOD := X1 * 0.0; ELSE YMOD := LREAL_TO_REAL(r); END_IF;
  ELSE
    YMOD := X1 - YIN * X2;
  END_IF;
  QF := Y <> q;
END_IF;
