#!/bin/bash
# Full-scale figures of the final build, one run after the other, nothing else running.
set -u
cd /work/main
R=/tmp/s14/m/repose
res=/work/main/bench/results/epyc_zen5_avx512/2692b46
out=$res/full_final_threads1_2.txt
echo "# full scale (repose run, the paper scene), final build $(git rev-parse --short HEAD), one after the other, nothing else running; $(date -u +%FT%TZ)" >> $out
full() {  # label, threads, extra...
  local label=$1 t=$2; shift 2
  local dir=/tmp/s14/m/run_${label}_${t}_$RANDOM
  $R run --no-progress --set simulation.threads=$t "$@" --out $dir > $dir.log 2>&1
  local fig=$(python3 -c "import json;d=json.load(open('$dir/result.json'));print('wall_s %.1f alpha %r %s' % (d['wall_s'], d['alpha_deg'], d['state_hash']))")
  echo "$label threads $t $fig" >> $out
}
full d0 1
full d0.0076 1 --set repose.d=0.0076
full d0 2
full d0.0076 2 --set repose.d=0.0076
S=1.0 REPOSE=$R WORK=/tmp/s14/m/peer_s OUT=$res/peer_liggghts_full_spheres_alone.txt bench/peers/liggghts/run.sh > /tmp/s14/m/peer_s.log 2>&1
echo "peer spheres done $(date -u +%T)" >> /tmp/s14/m/progress
full d0 1
full d0.0076 1 --set repose.d=0.0076
S=1.0 D=0.0076 REPOSE=$R WORK=/tmp/s14/m/peer_d OUT=$res/peer_liggghts_full_d7.6_alone.txt bench/peers/liggghts/run.sh > /tmp/s14/m/peer_d.log 2>&1
echo "peer d7.6 done $(date -u +%T)" >> /tmp/s14/m/progress
echo all done >> /tmp/s14/m/progress
