(* NCM_US: QU = X1 > X2, QE = X1 = X2, QL = X1 < X2 (blocks/ncm.hpp). *)
QU := X1 > X2;
QE := X1 = X2;
QL := X1 < X2;
