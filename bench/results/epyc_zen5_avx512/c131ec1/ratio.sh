#!/bin/bash
# Full scale, one thread, alone: version 1 (eb8e5c3's repose, byte for byte 16d824b's) on spheres
# and d = 7.6 mm, alternating, two rounds: the two-sphere grains' cost per sphere-step.
cd /tmp/s17
for r in 1 2; do
  for d in 0 0.0076; do
    ./final run --no-progress --set simulation.threads=1 --set repose.d=$d --out ratio_o_$d > ratio_l_$d.log 2>&1
    echo "$r final d=$d $(grep -o 'simulated in [0-9.]* s' ratio_l_$d.log) angle=$(python3 -c "import json; print(json.load(open('ratio_o_$d/result.json'))['alpha_deg'])") hash=$(grep -o '"state_hash": "[0-9a-f]*"' ratio_o_$d/result.json | cut -d'"' -f4)" >> ratio.txt
  done
done
echo done >> ratio.txt
