#!/bin/bash
# Random Beremiz FBD programs (random_fbd.py), each run through Beremiz's generator and matiec and
# through fbchart's import (check.sh), 30 cycles. usage: run_random.sh FIRST_SEED LAST_SEED
# One line per program: SAME, or DIFF with the cells that differ, or where a tool refused it.
here=$(cd "$(dirname "$0")" && pwd)
progs=${WORK:-/tmp/plcdiff}/programs; mkdir -p "$progs"
for s in $(seq "$1" "$2"); do
  vars=$(python3 "$here/random_fbd.py" "$s" "$progs")
  echo "seed $s: $("$here/check.sh" "$progs/p$s.xml" 30 "$vars" 2>&1 | head -3 | tr '\n' ' ')"
done
