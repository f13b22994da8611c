(* NSW_SI: Y = X1 while I, else X0 (blocks/nsw.hpp). *)
IF I THEN Y := X1; ELSE Y := X0; END_IF;
