(* MUL, REAL: Y = X1 * X2 * X3 * X4, multiplied left to right in REAL, saturated (blocks/mul.hpp). *)
Y := DCC_FINITE(X1 * X2 * X3 * X4);
