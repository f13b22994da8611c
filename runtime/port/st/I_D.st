(* I_D: Y = X as DINT, exact (blocks/convert.hpp). *)
Y := INT_TO_DINT(X);
