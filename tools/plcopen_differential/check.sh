#!/bin/bash
# One PLCopen program run two ways, cycle for cycle: Beremiz's generator and matiec (its C, 20 ms a
# cycle on the clock of Beremiz's test mode), and fbchart's import and run.
# usage: check.sh plc.xml CYCLES "name:TYPE ..."   (program0's variables; TYPE BOOL, INT, DINT or REAL)
# Needs: BEREMIZ (a checkout of beremiz/beremiz), MATIEC (a built checkout of beremiz/matiec, iec2c
# in it), FBCHART (the binary; default: build/fbchart beside this folder), WORK (default /tmp/plcdiff).
set -e
here=$(cd "$(dirname "$0")" && pwd)
: "${BEREMIZ:?set BEREMIZ to a Beremiz checkout}" "${MATIEC:?set MATIEC to a built matiec checkout}"
FBCHART=${FBCHART:-$here/../../build/fbchart}
x=$(readlink -f "$1"); n=$2; vars="$3"
d=${WORK:-/tmp/plcdiff}/$(basename "$x" .xml); rm -rf "$d"; mkdir -p "$d"; cd "$d"
"${PYTHON:-/usr/bin/python3}" "$here/beremiz_generate.py" "$BEREMIZ" "$x" c.st > gen.log 2>&1 || { echo GEN FAILED; tail -3 gen.log; exit 1; }
"$MATIEC/iec2c" -I "$MATIEC/lib" c.st > iec.log 2>&1 || { echo IEC2C FAILED; tail -5 iec.log; exit 1; }
fmtp=""; args=""; names=""
for v in $vars; do nm=${v%%:*}; ty=${v##*:}; U=${nm^^}; names="$names,$nm"
  case $ty in
    BOOL) fmtp="$fmtp,%d"; args="$args, p->$U.value?1:0";;
    REAL) fmtp="$fmtp,%.9g"; args="$args, (double)p->$U.value";;
    *) fmtp="$fmtp,%d"; args="$args, (int)p->$U.value";;
  esac
done
cat > main.c <<C
#include <stdio.h>
#include "iec_std_lib.h"
#include "POUS.h"
TIME __CURRENT_TIME; BOOL __DEBUG;
extern PROGRAM0 RESOURCE1__INSTANCE0;
extern void config_init__(void); extern void config_run__(unsigned long tick);
int main(void) { config_init__();
  for (unsigned long tick = 0; tick < $n; ++tick) {
    __CURRENT_TIME.tv_sec = (tick * 20) / 1000; __CURRENT_TIME.tv_nsec = ((tick * 20) % 1000) * 1000000;
    config_run__(tick); PROGRAM0* p = &RESOURCE1__INSTANCE0;
    printf("${fmtp#,}\n"$args); } return 0; }
C
gcc -o m main.c config.c resource1.c -I"$MATIEC/lib/C" -I. -lm 2>/dev/null
./m > m.csv
"$FBCHART" import plcopen "$x" -o "$d/f.xml" > imp.log 2>&1 || { echo IMPORT FAILED; grep -E "error" imp.log | head; exit 1; }
"$FBCHART" run f.xml --duration $((n*20))ms --trace "${names#,}" -o run > run.log 2>&1 || { echo RUN FAILED; tail -3 run.log; exit 1; }
grep -v '^#' run/trace.csv | tail -n +2 | cut -d, -f2- > f.csv
python3 "$here/compare.py" m.csv f.csv
