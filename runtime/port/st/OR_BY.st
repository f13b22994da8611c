(* OR_BY: QS = IS1 OR IS2 OR IS3 OR IS4, bit by bit on BYTE (blocks/bitwise.hpp). *)
QS := IS1 OR IS2 OR IS3 OR IS4;
