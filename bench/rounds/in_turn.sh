#!/bin/bash
# in_turn.sh OUT BIN... : the binaries in turn, ROUNDS (3) rounds, `repose run` at scale SCALE (0.6),
# DUR (1.2) s, one thread (EXTRA adds settings); appends round, binary, wall time and state hash to OUT.
# Run from the directory holding the binaries; WORK (default /tmp/in_turn) holds the runs.
out=$1; shift
w=${WORK:-/tmp/in_turn}; mkdir -p "$w"
for r in $(seq ${ROUNDS:-3}); do for b in "$@"; do
  ./$b run --no-progress --set simulation.threads=1 --set repose.scale=${SCALE:-0.6} --set simulation.duration=${DUR:-1.2} $EXTRA --out $w/ab_$b > $w/ab_$b.log 2>&1
  t=$(grep -o 'simulated in [0-9.]* s' $w/ab_$b.log)
  h=$(grep -o '"state_hash"[^,]*' $w/ab_$b/result.json 2>/dev/null | head -1)
  echo "$r $b $t $h" >> $out
done; done
