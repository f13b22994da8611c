(* OR: Q = I1 OR I2 OR I3 OR I4 (blocks/or.cpp). *)
Q := I1 OR I2 OR I3 OR I4;
