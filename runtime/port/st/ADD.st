(* ADD, REAL: Y = X1 + X2 + X3 + X4, summed left to right in REAL, saturated (blocks/add.hpp). *)
Y := DCC_FINITE(X1 + X2 + X3 + X4);
