#!/bin/bash
# yard.sh OUT BIN... : perf cpu-clock samples of scale 0.6, 1.2 s, one thread, in rounds; prints total and per-function samples
out=$1; shift
for r in $(seq ${ROUNDS:-2}); do for b in "$@"; do
  perf record -e cpu-clock -F 1000 -o /tmp/s12/y_$b.data ./$b run --no-progress --set simulation.threads=${THREADS:-1} --set repose.scale=${SCALE:-0.6} --set simulation.duration=${DUR:-1.2} $EXTRA --out /tmp/s12/y_$b > /tmp/s12/y_$b.log 2>&1
  t=$(grep -o 'simulated in [0-9.]* s' /tmp/s12/y_$b.log)
  tot=$(perf report -i /tmp/s12/y_$b.data --stdio -n --sort symbol 2>/dev/null | grep -o 'Samples: [0-9.K]*')
  f() { perf report -i /tmp/s12/y_$b.data --stdio -n --sort symbol 2>/dev/null | grep "$1" | awk '{s+=$2} END {print s+0}'; }
  echo "$r $b $t $tot pair=$(f ForEachLiveBatch) pack=$(f PackKinematic) wall=$(f WallPass) find=$(f FindPairsInCells) kick=$(f KickRange)+$(f "ForLaneGroups<dem::(anonymous namespace)::KickRange") hist=$(f History) sums=$(f SphereSums)" >> $out
done; done
