#!/usr/bin/env bash
# Two `repose run` cases timed side by side: in each round both start together, one thread each,
# each pinned to one of the two cores (swapped every round), so both see the same stretch of a
# shared VM's speed, which drifts by 20-40% within an hour (docs/performance.md). Whichever ends
# first is followed on its core by a filler run of itself, stopped when the other ends, so neither
# runs alone with the memory to itself. Prints one line per run (wall time, core, angle, state
# hash), then each round's ratio B / A of the wall times and their median. Beside another run the
# more memory-bound case may lose more than alone (the vCPUs share the host's memory): compare
# medians of many rounds, and with runs one after the other (docs/performance.md).
#
#   bench/rounds/side_by_side.sh                               # spheres against d = 7.6 mm, full scale, 3 rounds
#   ROUNDS=6 OUT=ratio.txt bench/rounds/side_by_side.sh
#   A="--set repose.scale=0.6" B="--set repose.scale=0.6 --set repose.d=0.0038" bench/rounds/side_by_side.sh
#   REPOSE=/tmp/repose_old B_REPOSE=/tmp/repose_new A="" B="" bench/rounds/side_by_side.sh   # two builds, one case
#
# Settings (environment): A, B (each case's extra `repose run` options; default spheres and
# d = 7.6 mm at the paper's full scale), REPOSE (the binary; default build/release/host/repose),
# A_REPOSE / B_REPOSE (a binary per case, to time two builds), ROUNDS (default 3), WORK (scratch
# directory), OUT (the report file; default: standard output only).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
A=${A---set repose.d=0}
B=${B---set repose.d=0.0076}
REPOSE=${REPOSE:-$root/build/release/host/repose}
A_REPOSE=$(realpath "${A_REPOSE:-$REPOSE}")
B_REPOSE=$(realpath "${B_REPOSE:-$REPOSE}")
ROUNDS=${ROUNDS:-3}
WORK=${WORK:-$root/build/side_by_side}
OUT=${OUT:-/dev/null}

fail() { echo "side_by_side.sh: $*" >&2; exit 1; }
[[ -x $A_REPOSE && -x $B_REPOSE ]] || fail "no repose binary at $A_REPOSE or $B_REPOSE (build the release preset, or set REPOSE)"
[[ $ROUNDS =~ ^[1-9][0-9]*$ ]] || fail "ROUNDS must be a positive whole number, not '$ROUNDS'"
[[ $(nproc) -ge 2 ]] || fail "needs two cores (this machine has $(nproc))"
mkdir -p "$WORK"
# On any exit (a failed case, ^C) no run is left behind on either core.
trap 'kill $(jobs -p) 2> /dev/null || true; pkill -f -- "--out $WORK/" || true' EXIT
log="$WORK/report.txt"
: > "$log"
report() { echo "$*" | tee -a "$log" >> "$OUT"; echo "$*"; }

# run NAME BINARY CPU OPTIONS...: one case on one core; prints its line.
run() {
  local name=$1 bin=$2 cpu=$3; shift 3
  local dir="$WORK/out_$name"
  # shellcheck disable=SC2086  # the options are words on purpose
  taskset -c "$cpu" "$bin" run --no-progress --set simulation.threads=1 "$@" --out "$dir" > "$WORK/$name.log" 2>&1 \
    || fail "case $name failed: see $WORK/$name.log"
  python3 - "$dir/result.json" "$WORK/$name.log" "$name" "$cpu" <<'EOF'
import json, re, sys
result = json.load(open(sys.argv[1]))
wall = re.search(r"simulated in ([0-9.]+) s", open(sys.argv[2]).read()).group(1)
print(f"case={sys.argv[3]} cpu={sys.argv[4]} wall_s={wall} alpha_deg={result['alpha_deg']} state_hash={result['state_hash']}")
EOF
}

# filler BINARY CPU OPTIONS...: the case again and again on its core until killed.
filler() {
  local bin=$1 cpu=$2; shift 2
  while true; do taskset -c "$cpu" "$bin" run --no-progress --set simulation.threads=1 "$@" --out "$WORK/filler" \
    > /dev/null 2>&1 || true; done
}

ratios=()
for r in $(seq "$ROUNDS"); do
  ca=$((r % 2)) cb=$((1 - r % 2))
  # shellcheck disable=SC2086
  run A "$A_REPOSE" $ca $A > "$WORK/line_A" & a=$!
  # shellcheck disable=SC2086
  run B "$B_REPOSE" $cb $B > "$WORK/line_B" & b=$!
  wait -n $a $b
  # shellcheck disable=SC2086
  if kill -0 $a 2> /dev/null; then filler "$B_REPOSE" $cb $B & f=$!; wait $a; else filler "$A_REPOSE" $ca $A & f=$!; wait $b; fi
  kill $f; wait $f 2> /dev/null || true
  pkill -f -- "--out $WORK/filler" || true
  [[ -s $WORK/line_A && -s $WORK/line_B ]] || fail "round $r left no result (see $WORK/A.log, $WORK/B.log)"
  la=$(cat "$WORK/line_A") lb=$(cat "$WORK/line_B")
  report "round=$r $la"
  report "round=$r $lb"
  ta=${la#*wall_s=}; ta=${ta%% *}; tb=${lb#*wall_s=}; tb=${tb%% *}
  ratios+=("$(python3 -c "print(f'{$tb / $ta:.3f}')")")
done
report "ratios B/A: ${ratios[*]}  median $(python3 -c "import statistics, sys; print(f'{statistics.median(map(float, sys.argv[1:])):.3f}')" "${ratios[@]}")"
report "A: $A_REPOSE $A"
report "B: $B_REPOSE $B"
report "cpu: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores, $(grep -q avx512f /proc/cpuinfo && echo AVX-512 || echo no AVX-512)"
