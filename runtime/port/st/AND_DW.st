(* AND_DW: QS = IS1 AND IS2 AND IS3 AND IS4, bit by bit on DWORD (blocks/bitwise.hpp). *)
QS := IS1 AND IS2 AND IS3 AND IS4;
