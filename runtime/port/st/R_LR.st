(* R_LR: Y = X as LREAL, exact (blocks/r_lr.cpp). *)
Y := REAL_TO_LREAL(X);
