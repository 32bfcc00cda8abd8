#!/bin/bash
# per run and test phase: samples in groups (pair onto sums, pair into rows, scatter, find, walls, kicks, clump, history, rebuild other, pool/yield/kernel)
cd /work/runs/phases
for tag in d0_t1 d0_t2 d0.0076_t1 d0.0076_t2; do
  t0=$(grep -v '^#' $tag.times | head -1 | awk '{print $1-1}')
  t1=$(grep -v '^#' $tag.times | awk '$2>=0.3{print $1; exit}')
  t2=$(grep -v '^#' $tag.times | awk '$2>=0.6{print $1; exit}')
  t3=$(grep -v '^#' $tag.times | tail -1 | awk '{print $1+5}')
  for ph in "fill $t0 $t1" "settle $t1 $t2" "lift $t2 $t3"; do
    set -- $ph
    perf report -i $tag.perf.data --time $2,$3 --sort symbol --stdio -n 2>/dev/null | grep -v '^#' | awk -v tag=$tag -v ph=$1 '
      NF > 3 { n = $2; line = $0
        g = "other"
        if (line ~ /ForEachLiveBatch/ && line ~ /IntoRows/) g = "pair_rows"
        else if (line ~ /ForEachLiveBatch/) g = "pair"
        else if (line ~ /ScatterPairRows|StoreSums|LoadSphereSums|ResetSphereSums/) g = "scatter_sums"
        else if (line ~ /FindPairsInCells/) g = "find"
        else if (line ~ /WallPass|WallBatch|FindWallCandidates/) g = "walls"
        else if (line ~ /KickRange|DriftRange/) g = "kick_drift"
        else if (line ~ /Clump|Gather|PlaceSpheres|KickBodies|DriftBodies|Rotation/) g = "clump"
        else if (line ~ /History/) g = "history"
        else if (line ~ /BuildCellList|RadixSort|Permute|PartitionPairs|CopyPairsToSegments|CountPairSegments|Unpack|PackRows/) g = "rebuild_other"
        else if (line ~ /sched_yield|WorkerLoop|SpinUntil|\[k\]|futex|steady_clock|clock_gettime|vdso/) g = "wait_kernel"
        s[g] += n; tot += n }
      END { printf "%s %s total=%d", tag, ph, tot; for (k in s) printf " %s=%d", k, s[k]; printf "\n" }'
  done
done
