(* XOR_W: QS = IS1 XOR IS2 XOR IS3 XOR IS4, bit by bit on WORD (blocks/bitwise.hpp). *)
QS := IS1 XOR IS2 XOR IS3 XOR IS4;
