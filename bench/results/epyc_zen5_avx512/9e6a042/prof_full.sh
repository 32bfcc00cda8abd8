#!/bin/bash
# full-scale profiles, one thread: d = 7.6 mm then spheres
cd /tmp/s15
for d in 0.0076 0; do
  perf record -e cpu-clock -F 250 -o full_$d.data ./r0 run --no-progress --set simulation.threads=1 --set repose.d=$d --out full_o_$d > full_l_$d.log 2>&1
  perf report -i full_$d.data --stdio -n --sort symbol 2>/dev/null | grep -v "^#" | grep -v "^$" | head -30 | cut -c1-150 > full_rep_$d.txt
done
