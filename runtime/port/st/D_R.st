(* D_R: Y = X as REAL, the nearest float (a DINT beyond 2^24 may round) (blocks/convert.hpp). *)
Y := DINT_TO_REAL(X);
