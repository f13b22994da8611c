(* DFR: D flip-flop: R resets, else S sets, else a rising edge of I takes D; QN = NOT Q
   (blocks/dfr.hpp). *)
VAR
  q_state : BOOL;
  iprev : BOOL;
END_VAR
IF R THEN
  q_state := FALSE;
ELSIF S THEN
  q_state := TRUE;
ELSIF I AND NOT iprev THEN
  q_state := D;
END_IF;
iprev := I;
Q := q_state;
QN := NOT q_state;
