(* NOT_W: QS = NOT IS, bit by bit on WORD (blocks/bitwise.hpp). *)
QS := NOT IS;
