(* SUB, REAL: Y = X1 - X2 in REAL, saturated (blocks/sub.hpp). *)
Y := DCC_FINITE(X1 - X2);
