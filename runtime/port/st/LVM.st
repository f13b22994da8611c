(* LVM: QU = X above M + L, QL = X below M - L, each with hysteresis HY >= 0 once set; QM = neither
   (blocks/lvm.hpp). *)
VAR
  hy_lim : REAL;
  upper : REAL;
  lower : REAL;
  qu_state : BOOL;
  ql_state : BOOL;
END_VAR
IF HY < 0.0 THEN hy_lim := 0.0; ELSE hy_lim := HY; END_IF;
upper := DCC_FINITE(M + L);
lower := DCC_FINITE(M - L);
IF qu_state THEN qu_state := X > upper - hy_lim; ELSE qu_state := X > upper; END_IF;
IF ql_state THEN ql_state := X < lower + hy_lim; ELSE ql_state := X < lower; END_IF;
QU := qu_state;
QL := ql_state;
QM := NOT qu_state AND NOT ql_state;
