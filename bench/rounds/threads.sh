#!/bin/bash
# threads.sh OUT ROUNDS BIN... : each binary on 1 and 2 threads, interleaved; SCALE, DUR, EXTRA and
# WORK (default /tmp/threads) as in_turn.sh
out=$1; n=$2; shift 2
w=${WORK:-/tmp/threads}; mkdir -p "$w"
for r in $(seq $n); do for b in "$@"; do for t in 1 2; do
  ./$b run --no-progress --set simulation.threads=$t --set repose.scale=${SCALE:-0.6} --set simulation.duration=${DUR:-1.2} $EXTRA --out $w/th_$b > $w/th_$b.log 2>&1
  echo "$r $b threads=$t $(grep -o 'simulated in [0-9.]* s' $w/th_$b.log) $(grep -o '"state_hash"[^,]*' $w/th_$b/result.json | head -1)" >> $out
done; done; done
