(* I_R: Y = X as REAL, exact (blocks/convert.hpp). *)
Y := INT_TO_REAL(X);
