(* NOT_DW: QS = NOT IS, bit by bit on DWORD (blocks/bitwise.hpp). *)
QS := NOT IS;
