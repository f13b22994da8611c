(* XOR_BY: QS = IS1 XOR IS2 XOR IS3 XOR IS4, bit by bit on BYTE (blocks/bitwise.hpp). *)
QS := IS1 XOR IS2 XOR IS3 XOR IS4;
