#!/bin/bash
# old vs new worker pool: (a) alone, 2 threads, scale 0.6, 2.5 s, alternating; (b) two runs at once, 2 threads each
cd /work/bin
o=/work/runs/yield_report.txt; : > $o
for r in 1 2 3; do for b in repose_7c3f0bb repose_yield; do
  ./$b run --no-progress --set repose.scale=0.6 --set simulation.threads=2 --out /tmp/yy_$b > /dev/null 2>&1
  echo "alone round=$r $b wall_s=$(jq .wall_s /tmp/yy_$b/result.json) hash=$(jq -r .state_hash /tmp/yy_$b/result.json)" >> $o
done; done
for r in 1 2; do for b in repose_7c3f0bb repose_yield; do
  ./$b run --no-progress --set repose.scale=0.6 --set simulation.threads=2 --out /tmp/yz1_$b > /dev/null 2>&1 &
  ./$b run --no-progress --set repose.scale=0.6 --set repose.d=0.0076 --set simulation.threads=2 --out /tmp/yz2_$b > /dev/null 2>&1 &
  wait
  echo "pair round=$r $b spheres_wall_s=$(jq .wall_s /tmp/yz1_$b/result.json) d7.6_wall_s=$(jq .wall_s /tmp/yz2_$b/result.json) hashes=$(jq -r .state_hash /tmp/yz1_$b/result.json),$(jq -r .state_hash /tmp/yz2_$b/result.json)" >> $o
done; done
echo done >> $o
