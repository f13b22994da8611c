(* SQR: Y = sqrt(X) for X > 0, else 0 (blocks/sqr.hpp). A square root is correctly rounded in REAL
   and in LREAL alike, so an IEC compiler's SQRT in either gives fbchart's bits. *)
IF X > 0.0 THEN Y := SQRT(X); ELSE Y := 0.0; END_IF;
