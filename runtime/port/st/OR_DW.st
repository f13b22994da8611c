(* OR_DW: QS = IS1 OR IS2 OR IS3 OR IS4, bit by bit on DWORD (blocks/bitwise.hpp). *)
QS := IS1 OR IS2 OR IS3 OR IS4;
