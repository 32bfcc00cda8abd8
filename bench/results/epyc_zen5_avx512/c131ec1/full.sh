#!/bin/bash
# Full scale, one thread, alone, two rounds: 651f6be's kernel (v2f, physics version 2) on
# spheres and d = 7.6 mm, and the version 1 kernel (old, 16d824b, physics version 1) on d = 7.6 mm.
cd /tmp/s17
for r in 1 2; do
  for run in "v2f 0" "v2f 0.0076" "old 0.0076"; do
    set -- $run
    ./$1 run --no-progress --set simulation.threads=1 --set repose.d=$2 --out full_o_$1_$2 > full_l_$1_$2.log 2>&1
    echo "$r $1 d=$2 $(grep -o 'simulated in [0-9.]* s' full_l_$1_$2.log) angle=$(python3 -c "import json; print(json.load(open('full_o_$1_$2/result.json'))['alpha_deg'])") hash=$(grep -o '"state_hash": "[0-9a-f]*"' full_o_$1_$2/result.json | cut -d'"' -f4)" >> full_ab.txt
  done
done
echo done >> full_ab.txt
