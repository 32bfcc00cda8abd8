#!/bin/bash
# Full scale, d4a52b0 (r_place), alone: one then two threads, spheres then d = 7.6 mm.
cd /tmp/s16
for d in 0 0.0076; do for t in 1 2; do
  ./r_place run --no-progress --set simulation.threads=$t --set repose.d=$d --out thr_o_${t}_$d > thr_l_${t}_$d.log 2>&1
  echo "threads=$t d=$d $(grep -o 'simulated in [0-9.]* s' thr_l_${t}_$d.log) alpha=$(python3 -c "import json; print(json.load(open('thr_o_${t}_$d/result.json'))['alpha_deg'])") hash=$(grep -o '"state_hash": "[0-9a-f]*"' thr_o_${t}_$d/result.json | cut -d'"' -f4)" >> threads.txt
done; done
echo done >> threads.txt
