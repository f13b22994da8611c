(* XOR_DW: QS = IS1 XOR IS2 XOR IS3 XOR IS4, bit by bit on DWORD (blocks/bitwise.hpp). *)
QS := IS1 XOR IS2 XOR IS3 XOR IS4;
