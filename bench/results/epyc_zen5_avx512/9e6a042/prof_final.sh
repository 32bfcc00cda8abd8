#!/bin/bash
# full-scale profiles of the final kernel (r5), one thread: spheres, then d = 7.6 mm; then the d = 7.6 mm peer run
cd /tmp/s15

for d in 0 0.0076; do
  perf record -e cpu-clock -F 250 -o pf_$d.data ./r5 run --no-progress --set simulation.threads=1 --set repose.d=$d --out pf_o_$d > pf_l_$d.log 2>&1
  { echo "# perf record -e cpu-clock -F 250 of: repose run --no-progress --set simulation.threads=1 --set repose.d=$d (full scale, the paper scene), the final kernel (r5, db826a1), alone; $(grep -o 'simulated in [0-9.]* s' pf_l_$d.log) under perf; first 30 symbols"
    perf report -i pf_$d.data --stdio -n --sort symbol 2>/dev/null | grep -v "^#" | grep -v "^$" | head -30 | cut -c1-150; } > pf_rep_$d.txt
done
cd /work/main && S=1.0 D=0.0076 REPOSE=/tmp/s15/r5 WORK=/tmp/s15/peer_d OUT=/work/main/bench/results/epyc_zen5_avx512/9e6a042/peer_liggghts_full_d7.6_alone.txt bench/peers/liggghts/run.sh > /tmp/s15/peer_d.log 2>&1
echo done > /tmp/s15/peer_done
