#!/bin/bash
# together.sh OUT A B [ROUNDS]: binaries A and B at the same time (one core each), ROUNDS (3) times;
# SCALE, DUR, EXTRA and WORK (default /tmp/together) as in_turn.sh
out=$1; a=$2; b=$3; n=${4:-3}
w=${WORK:-/tmp/together}; mkdir -p "$w"
for r in $(seq $n); do
  for x in $a $b; do
    ./$x run --no-progress --set simulation.threads=1 --set repose.scale=${SCALE:-0.6} --set simulation.duration=${DUR:-1.2} $EXTRA --out $w/pr_$x > $w/pr_$x.log 2>&1 &
  done
  wait
  for x in $a $b; do
    echo "$r $x $(grep -o 'simulated in [0-9.]* s' $w/pr_$x.log) $(grep -o '"state_hash"[^,]*' $w/pr_$x/result.json | head -1)" >> $out
  done
done
