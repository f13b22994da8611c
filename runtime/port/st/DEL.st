(* DEL: Y(n) = X(n - N), N in cycles of TA limited to 0 ... 128, the inputs before reset 0
   (blocks/del.hpp): a ring of the last 129 inputs, the newest at pos. *)
VAR
  ring : ARRAY [0..128] OF REAL;
  pos : INT;
  lag : INT;
END_VAR
pos := (pos + 1) MOD 129;
ring[pos] := X;
lag := N;
IF lag < 0 THEN lag := 0; ELSIF lag > 128 THEN lag := 128; END_IF;
Y := ring[(pos - lag + 129) MOD 129];
