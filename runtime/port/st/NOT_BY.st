(* NOT_BY: QS = NOT IS, bit by bit on BYTE (blocks/bitwise.hpp). *)
QS := NOT IS;
