(* XOR: Q = 1 where an odd number of I1..I4 is 1 (blocks/xor.cpp). *)
Q := I1 XOR I2 XOR I3 XOR I4;
