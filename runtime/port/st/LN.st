(* LN: Y = ln(X) for X > 0; else Y = -3.40282e38 and QF (blocks/ln.hpp). fbchart computes it in REAL
   (logf); an IEC compiler may compute it in LREAL and round (matiec: C's log), which can differ in
   the last bit. *)
IF X > 0.0 THEN
  Y := LN(X); QF := FALSE;
ELSE
  Y := -3.4028235E38; QF := TRUE;
END_IF;
