(* BSW: Q = I1 while I, else I0 (blocks/bsw.hpp). *)
IF I THEN Q := I1; ELSE Q := I0; END_IF;
