#!/bin/bash
# pair.sh OUT A B [ROUNDS]: A and B at the same time (one core each), ROUNDS times; scale/duration from SCALE, DUR, EXTRA
out=$1; a=$2; b=$3; n=${4:-3}
for r in $(seq $n); do
  for x in $a $b; do
    ./$x run --no-progress --set simulation.threads=1 --set repose.scale=${SCALE:-0.6} --set simulation.duration=${DUR:-1.2} $EXTRA --out /tmp/s11/pr_$x > /tmp/s11/pr_$x.log 2>&1 &
  done
  wait
  for x in $a $b; do
    echo "$r $x $(grep -o 'simulated in [0-9.]* s' /tmp/s11/pr_$x.log) $(grep -o '"state_hash"[^,]*' /tmp/s11/pr_$x/result.json | head -1)" >> $out
  done
done
