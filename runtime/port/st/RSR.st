(* RSR: RS flip-flop, reset dominant: Q = NOT R AND (S OR Q), QN = NOT Q (blocks/rsr.hpp). *)
VAR
  q_state : BOOL;
END_VAR
q_state := NOT R AND (S OR q_state);
Q := q_state;
QN := NOT q_state;
