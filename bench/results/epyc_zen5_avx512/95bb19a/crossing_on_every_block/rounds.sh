#!/bin/bash
cd /work/runs/cross
for r in 1 2; do for case in "0" "0.0076"; do for b in repose_base repose_cross; do
  ./$b run --no-progress --set simulation.threads=2 --set repose.d=$case --out /tmp/cr_$b > /tmp/cr_$b.log 2>&1
  echo "$r d=$case $b $(grep -o 'simulated in [0-9.]* s' /tmp/cr_$b.log) $(grep -o '"state_hash"[^,]*' /tmp/cr_$b/result.json | head -1)" >> threads2_rounds.txt
done; done; done
echo done >> threads2_rounds.txt
