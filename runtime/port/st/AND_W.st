(* AND_W: QS = IS1 AND IS2 AND IS3 AND IS4, bit by bit on WORD (blocks/bitwise.hpp). *)
QS := IS1 AND IS2 AND IS3 AND IS4;
