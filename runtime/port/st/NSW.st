(* NSW, REAL: Y = X1 while I, else X0 (blocks/nsw.hpp). *)
IF I THEN
  Y := DCC_FINITE(X1);
ELSE
  Y := DCC_FINITE(X0);
END_IF;
