(* OR_W: QS = IS1 OR IS2 OR IS3 OR IS4, bit by bit on WORD (blocks/bitwise.hpp). *)
QS := IS1 OR IS2 OR IS3 OR IS4;
