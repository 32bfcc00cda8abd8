#!/usr/bin/env bash
# What an own grain and a spread of sizes cost per sphere-step beside today's cases: four `repose
# run` cases on the paper's rig (docs/repose-test.md), one thread, one after the other in each round
# (so every round's cases see the same stretch of a shared VM's speed), ROUNDS rounds. Prints each
# run's sphere-steps per second and, per round, each case's cost per sphere-step over the spheres'
# (spheres' rate / case's rate), then the medians.
#
#   bench/rounds/grain_cost.sh                       # scale 0.6, 2.5 s, 7 rounds
#   SCALE=1.0 ROUNDS=3 OUT=cost.txt bench/rounds/grain_cost.sh
#
# The cases (all on the paper's rig, materials and total mass, each its own step and skin):
#   spheres   the paper's sphere, r = 3.8 mm
#   d7.6      the paper's grain of two spheres 7.6 mm apart
#   mix1:2    spheres of r = 3.8 and 7.6 mm (sieve classes 5.37-10.75 and 10.75-21.5 mm), half the mass each
#   four      a wheat-like grain of four spheres in a row (host/scenes/wheat_repose.toml's shape, x 2.171
#             so that its two middle spheres are 3.8 mm: radii 3.04, 3.8, 3.8, 3.04 mm, 18.4 mm long)
#
# Settings (environment): REPOSE (default build/release/host/repose), SCALE (0.6), DURATION (2.5),
# ROUNDS (7), WORK (scratch directory), OUT (the report file; default: standard output only).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
REPOSE=${REPOSE:-$root/build/release/host/repose}
SCALE=${SCALE:-0.6}
DURATION=${DURATION:-2.5}
ROUNDS=${ROUNDS:-7}
WORK=${WORK:-$root/build/grain_cost}
OUT=${OUT:-/dev/null}
fail() { echo "grain_cost.sh: $*" >&2; exit 1; }
[[ -x $REPOSE ]] || fail "no repose binary at $REPOSE (build the release preset, or set REPOSE)"
[[ $ROUNDS =~ ^[1-9][0-9]*$ ]] || fail "ROUNDS must be a positive whole number, not '$ROUNDS'"
mkdir -p "$WORK"

rig="--set repose.cylinder_diameter=0.2 --set repose.cylinder_height=0.75 --set repose.total_mass=5.56"
declare -A scene=(
  [spheres]="--set repose.d=0"
  [d7.6]="--set repose.d=0.0076"
  [mix1:2]="$root/host/scenes/sieve_mix_repose.toml $rig --set repose.size.sieve_mm=[5.374012,10.748023,21.496046] --set repose.size.mass_fraction=[0.5,0.5]"
  [four]="$root/host/scenes/wheat_repose.toml $rig --set repose.grain.spheres=[[-0.0046686,0,0,0.00304],[-0.00152,0,0,0.0038],[0.00152,0,0,0.0038],[0.0046686,0,0,0.00304]]"
)
cases=(spheres d7.6 mix1:2 four)

log="$WORK/runs.txt"
: > "$log"
cpu=$(awk -F': ' '/^model name/ { print $2; exit }' /proc/cpuinfo)
echo "grain_cost.sh: $cpu; $("$REPOSE" --version); scale $SCALE, $DURATION s, one thread, $ROUNDS rounds" | tee "$OUT"
for round in $(seq "$ROUNDS"); do
  for c in "${cases[@]}"; do
    dir="$WORK/$round/${c/:/to}"
    mkdir -p "$WORK/$round"
    # shellcheck disable=SC2086  # the options are words on purpose
    "$REPOSE" run ${scene[$c]} --no-progress --set simulation.threads=1 --set repose.scale="$SCALE" \
      --set simulation.duration="$DURATION" --out "$dir" > "$dir.log" 2>&1 || fail "case $c failed: see $dir.log"
    jq -r --arg c "$c" --arg r "$round" \
      '"round=\($r) case=\($c) spheres=\(.spheres) grains=\(.grains) steps=\(.steps) dt_s=\(.dt_s) wall_s=\(.wall_s) sphere_steps_per_s=\(.sphere_steps_per_s) alpha_deg=\(.alpha_deg) build=\(.build | gsub(" "; "_"))"' \
      "$dir/result.json" | tee -a "$log"
  done
done
python3 - "$log" <<'PY' | tee -a "$OUT"
import re, statistics, sys
runs = [dict(kv.split("=", 1) for kv in line.split()) for line in open(sys.argv[1]) if line.strip()]
rounds = sorted({int(r["round"]) for r in runs})
cases = list(dict.fromkeys(r["case"] for r in runs))
rate = {(int(r["round"]), r["case"]): float(r["sphere_steps_per_s"]) for r in runs}
first = {c: next(r for r in runs if r["case"] == c) for c in cases}
print(f"\n{'case':8} {'spheres':>8} {'steps':>8} {'median M sphere-steps/s':>24} {'cost per sphere-step / spheres (median, range)':>48}")
for c in cases:
    rates = [rate[(k, c)] for k in rounds]
    ratios = [rate[(k, "spheres")] / rate[(k, c)] for k in rounds]
    print(f"{c:8} {first[c]['spheres']:>8} {first[c]['steps']:>8} {statistics.median(rates) / 1e6:>24.2f} "
          f"{statistics.median(ratios):>30.3f} ({min(ratios):.3f}-{max(ratios):.3f}, {len(ratios)} rounds)")
PY
