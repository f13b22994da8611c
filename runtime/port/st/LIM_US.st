(* LIM_US: Y = X limited to LL <= Y <= LU; with LL >= LU, Y = LU and both flags (blocks/limit.hpp). *)
IF X < LU AND X > LL THEN
  Y := X; QU := FALSE; QL := FALSE;
ELSIF LL >= LU THEN
  Y := LU; QU := TRUE; QL := TRUE;
ELSIF X >= LU THEN
  Y := LU; QU := TRUE; QL := FALSE;
ELSIF X <= LL THEN
  Y := LL; QU := FALSE; QL := TRUE;
ELSE
  Y := X; QU := FALSE; QL := FALSE;
END_IF;
