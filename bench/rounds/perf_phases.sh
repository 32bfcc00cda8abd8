#!/bin/bash
# perf_phases.sh OUT BIN... : perf cpu-clock samples of `repose run` at scale ${SCALE:-0.6}, ${DUR:-1.2} s,
# ${THREADS:-1} thread(s), the binaries interleaved in ${ROUNDS:-3} rounds ($EXTRA adds settings);
# prints wall time, total samples and the samples of the step's phases per run, and the state
# hash. Run from the directory holding the binaries; WORK (default /tmp/perf_phases) holds the runs.
# (DriftAndPlace, counted as drift: a build that placed the spheres inside the drift.)
out=$1; shift
w=${WORK:-/tmp/perf_phases}
mkdir -p "$w"
for r in $(seq ${ROUNDS:-3}); do for b in "$@"; do
  perf record -e cpu-clock -F 1000 -o $w/y_$b.data ./$b run --no-progress --set simulation.threads=${THREADS:-1} \
    --set repose.scale=${SCALE:-0.6} --set simulation.duration=${DUR:-1.2} $EXTRA --out $w/y_$b > $w/y_$b.log 2>&1
  t=$(grep -o 'simulated in [0-9.]* s' $w/y_$b.log)
  rep=$(perf report -i $w/y_$b.data --stdio -n --sort symbol 2>/dev/null)
  tot=$(echo "$rep" | grep -v '^#' | awk 'NF>2{s+=$2} END {print s+0}')
  f() { echo "$rep" | grep "$@" | awk '{s+=$2} END {print s+0}'; }
  echo "$r $b $t samples=$tot pair=$(f ForEachLiveBatch) kick=$(f KickRange) find=$(f FindPairsInCells) wall=$(f WallPass) hist=$(f History) sums=$(f -E '\] dem::(Reset|Store|Load)SphereSums') place=$(f PlaceSpheres) gather=$(f -E "GatherClump|GatherBodies") drift=$(f -E "DriftClump|DriftRange|DriftAndPlace|StoreRotation") bodykick=$(f KickClump) hash=$(grep -o '"state_hash": "[0-9a-f]*"' $w/y_$b/result.json | cut -d'"' -f4)" >> $out
done; done
