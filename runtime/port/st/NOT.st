(* NOT: Q = NOT I (blocks/not.hpp). *)
Q := NOT I;
