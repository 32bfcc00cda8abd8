#!/bin/bash
# ab.sh OUT BIN... : interleaved runs of scale 0.6, 1.2 s, one thread
out=$1; shift
for r in $(seq ${ROUNDS:-3}); do for b in "$@"; do
  ./$b run --no-progress --set simulation.threads=1 --set repose.scale=${SCALE:-0.6} --set simulation.duration=${DUR:-1.2} $EXTRA --out /tmp/s11/ab_$b > /tmp/s11/ab_$b.log 2>&1
  t=$(grep -o 'simulated in [0-9.]* s' /tmp/s11/ab_$b.log)
  h=$(grep -o '"state_hash"[^,]*' /tmp/s11/ab_$b/result.json 2>/dev/null | head -1)
  echo "$r $b $t $h" >> $out
done; done
