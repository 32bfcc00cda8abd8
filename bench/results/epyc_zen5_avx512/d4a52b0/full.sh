#!/bin/bash
# Full scale, one thread, alone: d4a52b0 (r_place) on spheres and d = 7.6 mm, and edd475a's (pf_0_0) on d = 7.6 mm, two rounds.
cd /tmp/s16
for r in 1 2; do
  for run in "r_place 0" "r_place 0.0076" "pf_0_0 0.0076"; do
    set -- $run
    ./$1 run --no-progress --set simulation.threads=1 --set repose.d=$2 --out full_o_$1_$2 > full_l_$1_$2.log 2>&1
    echo "$r $1 d=$2 $(grep -o 'simulated in [0-9.]* s' full_l_$1_$2.log) angle=$(python3 -c "import json; print(json.load(open('full_o_$1_$2/result.json'))['alpha_deg'])") hash=$(grep -o '"state_hash": "[0-9a-f]*"' full_o_$1_$2/result.json | cut -d'"' -f4)" >> full_ab.txt
  done
done
echo done >> full_ab.txt
