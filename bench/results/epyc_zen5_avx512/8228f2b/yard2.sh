#!/bin/bash
# yard2.sh OUT BIN... : perf samples by function group, scale 0.6 (EXTRA adds settings), one thread, in rounds
out=$1; shift
for r in $(seq ${ROUNDS:-2}); do for b in "$@"; do
  perf record -e cpu-clock -F 1000 -o /tmp/s12/y2_$b.data ./$b run --no-progress --set simulation.threads=1 --set repose.scale=${SCALE:-0.6} --set simulation.duration=${DUR:-1.2} $EXTRA --out /tmp/s12/y2_$b > /tmp/s12/y2_$b.log 2>&1
  t=$(grep -o 'simulated in [0-9.]* s' /tmp/s12/y2_$b.log)
  perf report -i /tmp/s12/y2_$b.data --stdio -n --sort symbol 2>/dev/null | grep '%' > /tmp/s12/y2_$b.rep
  f() { grep -E "$1" /tmp/s12/y2_$b.rep | awk '{s+=$2} END {print s+0}'; }
  echo "$r $b $t total=$(f .) pair=$(f ForEachLive) place=$(f PlaceSpheres) drift=$(f 'DriftClump|DriftClumps') gather=$(f GatherClumpForces) ckick=$(f 'KickClump') pack=$(f PackKinematic) wall=$(f WallPass) find=$(f FindPairs) hist=$(f History) sums=$(f SphereSums) $(grep -o '"state_hash"[^,]*' /tmp/s12/y2_$b/result.json)" >> $out
done; done
