(* PLI20: Y = the polyline through (A1, B1) .. (A20, B20) at X: B1 at or left of A1, B20 right of
   A20, else B(k) + (X - A(k))·(B(k+1) - B(k)) / (A(k+1) - A(k)) on the first segment with X < A(k+1),
   in REAL, each difference halved and the step doubled so that points spanning the whole REAL range
   give finite differences, the weighted form where the step itself would leave the range
   (blocks/pli20.hpp). The constants are locals: matiec writes a REAL literal as a C double, which
   would carry the whole expression in double and round it once. *)
VAR
  a : ARRAY [1..20] OF REAL;
  b : ARRAY [1..20] OF REAL;
  k : INT;
  rise : REAL;
  part : REAL;
  yv : REAL;
  half : REAL := 0.5;
  two : REAL := 2.0;
  one : REAL := 1.0;
END_VAR
a[1] := A1;
a[2] := A2;
a[3] := A3;
a[4] := A4;
a[5] := A5;
a[6] := A6;
a[7] := A7;
a[8] := A8;
a[9] := A9;
a[10] := A10;
a[11] := A11;
a[12] := A12;
a[13] := A13;
a[14] := A14;
a[15] := A15;
a[16] := A16;
a[17] := A17;
a[18] := A18;
a[19] := A19;
a[20] := A20;
b[1] := B1;
b[2] := B2;
b[3] := B3;
b[4] := B4;
b[5] := B5;
b[6] := B6;
b[7] := B7;
b[8] := B8;
b[9] := B9;
b[10] := B10;
b[11] := B11;
b[12] := B12;
b[13] := B13;
b[14] := B14;
b[15] := B15;
b[16] := B16;
b[17] := B17;
b[18] := B18;
b[19] := B19;
b[20] := B20;
yv := b[20];
IF X <= a[1] THEN
  yv := b[1];
ELSE
  FOR k := 1 TO 19 DO
    IF X < a[k + 1] THEN
      rise := (X * half - a[k] * half) * (b[k + 1] * half - b[k] * half) / (a[k + 1] * half - a[k] * half) * two;
      IF ABS(rise) <= 3.40282347E38 THEN
        yv := b[k] + rise;
      ELSE
        part := (X * half - a[k] * half) / (a[k + 1] * half - a[k] * half);
        yv := b[k] * (one - part) + b[k + 1] * part;
      END_IF;
      EXIT;
    END_IF;
  END_FOR;
END_IF;
Y := DCC_FINITE(yv);
