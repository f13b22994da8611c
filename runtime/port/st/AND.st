(* AND: Q = I1 AND I2 AND I3 AND I4 (blocks/and.cpp). *)
Q := I1 AND I2 AND I3 AND I4;
