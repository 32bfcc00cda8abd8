#!/usr/bin/env bash
# The repose scene run by repose and by LIGGGHTS 3.8, one after the other, one core each; prints
# both wall times, both sphere-steps per second and their ratio, and saves the report to OUT
# (default build/peer_liggghts/report.txt; committed reports live in bench/results/<machine>/).
#
#   bench/peers/liggghts/run.sh                 # S = 0.4 (1312 spheres), the full 2.5 s
#   S=0.3 DURATION=1.2 bench/peers/liggghts/run.sh
#   D=0.0076 bench/peers/liggghts/run.sh        # grains of two spheres 7.6 mm apart (LIGGGHTS multisphere)
#   SCENE=bench/peers/liggghts/three_sphere_spread.toml S=1.0 bench/peers/liggghts/run.sh   # an own grain
#   REPOSE=build/bench/host/repose bench/peers/liggghts/run.sh   # use an existing repose build
#
# repose runs first; LIGGGHTS is given what it made (result.json): the grains of every size class as
# particle templates, the count, the rig, the step and the step count.
#
# Settings (environment): S (repose.scale), D (repose.d, m; 0 = spheres; the paper's scene), SCENE (a
# scene file instead of the paper's: its own grain, sizes and rig; its own step), MODEL (repose's --model,
# e.g. liggghts for the cross-code check; default: the scene's own), DURATION (s, > 0.6), SEED (repose's fill seed),
# LIGGGHTS_SEED (its insertion seed), WORK (scratch directory), OUT (the report file).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../../.." && pwd)
S=${S:-0.4}
D=${D:-0}
SCENE=${SCENE:-}
MODEL=${MODEL:-}
DURATION=${DURATION:-2.5}
SEED=${SEED:-1}
LIGGGHTS_SEED=${LIGGGHTS_SEED:-15485863}
WORK=${WORK:-$root/build/peer_liggghts}
OUT=${OUT:-$WORK/report.txt}
DT=2.0188e-5          # s: the paper's scene's step, 0.25 x its Rayleigh time step (docs/design.md section 2)
export OMP_NUM_THREADS=1

fail() { echo "run.sh: $*" >&2; exit 1; }

# --- LIGGGHTS -------------------------------------------------------------------------------
find_liggghts() {
  local name
  for name in liggghts lmp_auto lmp_serial lmp_mpi; do
    if command -v "$name" > /dev/null; then command -v "$name"; return 0; fi
  done
  return 1
}
if ! LIGGGHTS=$(find_liggghts); then
  echo "run.sh: LIGGGHTS not found; installing the Debian package liggghts" >&2
  if [ "$(id -u)" -eq 0 ]; then sudo=""; elif command -v sudo > /dev/null; then sudo="sudo"; else
    fail "LIGGGHTS is not installed and installing it needs root (apt-get install liggghts)"
  fi
  $sudo apt-get update || fail "apt-get update failed; cannot install LIGGGHTS"
  $sudo apt-get install -y liggghts || fail "apt-get install liggghts failed; no LIGGGHTS to compare with"
  LIGGGHTS=$(find_liggghts) || fail "the liggghts package installed no liggghts or lmp_* binary"
fi

# --- the repose binary ----------------------------------------------------------------------
REPOSE=${REPOSE:-$root/build/release/host/repose}
if [ ! -x "$REPOSE" ]; then
  echo "run.sh: building repose (cmake --preset release)" >&2
  (cd "$root" && cmake --preset release > /dev/null && cmake --build --preset release --target repose) \
    || fail "building repose failed"
  REPOSE=$root/build/release/host/repose
fi

# --- repose ---------------------------------------------------------------------------------
rm -rf "$WORK" && mkdir -p "$WORK/repose" "$WORK/liggghts" "$(dirname "$OUT")"
cpu=$(awk -F': ' '/^model name/ { print $2; exit }' /proc/cpuinfo)
if [ -n "$SCENE" ]; then
  [ -f "$SCENE" ] || fail "SCENE=$SCENE: no such file"
  scene_args=("$SCENE"); what="the grains of $SCENE"
else
  scene_args=(--set repose.d="$D" --set simulation.dt="$DT"); what="the paper's grains, d = $D m"
fi
echo "run.sh: repose, S = $S, $what, $DURATION s, 1 thread" >&2
t0=$(date +%s.%N)
"$REPOSE" run "${scene_args[@]}" ${MODEL:+--model "$MODEL"} --set repose.scale="$S" --set simulation.duration="$DURATION" \
  --set simulation.seed="$SEED" --set simulation.threads=1 --set output.trace_interval="$DURATION" \
  --out "$WORK/repose" > "$WORK/repose/stdout.txt" 2>&1 || { cat "$WORK/repose/stdout.txt" >&2; fail "repose run failed"; }
t1=$(date +%s.%N)
json=$WORK/repose/result.json
field() { jq -r ".$1" "$json"; }
[ "$(field end)" = "completed" ] || fail "repose's run ended $(field end), not completed"
r_spheres=$(field spheres) r_steps=$(field steps) r_wall=$(field wall_s) r_rate=$(field sphere_steps_per_s)
r_height=$(field pile_height_m) r_alpha=$(field alpha_deg) r_excluded=$(field excluded_grains)
N=$(field grains) SPHERES=$r_spheres STEPS=$r_steps STEP=$(field dt_s)

# --- the same scene for LIGGGHTS --------------------------------------------------------------
# The lift starts after ceil(settle_time / dt) steps (repose's 1e-9 relative slack); the skin is
# repose's, the scene's or 0.2 x the smallest sphere radius.
read -r NSETTLE TUBE_R TUBE_H VLIFT RHO SKIN < <(jq -r '.scene.repose as $r | .scene.simulation as $s |
  ([.grain_classes[].spheres[][3]] | min) as $rmin |
  "\(.dt_s) \($r.settle_time) \($r.cylinder_diameter / 2 * $r.scale) \($r.cylinder_height * $r.scale) \($r.lift_speed) \(.scene.materials[$r.grain_material].density) \($s.skin // (0.2 * $rmin))"' "$json" |
  awk '{ e = $2 / $1 * (1 - 1e-9); n = int(e); if (n < e) n++; print n, $3, $4, $5, $6, $7 }')
[ "$STEPS" -gt "$NSETTLE" ] || fail "DURATION ($DURATION s) must be longer than the settle time"
NLIFT=$((STEPS - NSETTLE))
# One particle template per size class (a seed and a multisphere body type each; seeds are primes
# > 10000), drawn by repose's share of the number of grains; spheres integrate with nve/sphere,
# clumps as multisphere bodies.
jq -r --argjson rho "$RHO" '
  [15485867, 15485917, 15485927, 15485933, 15485941, 15485959, 15485989, 15485993,
   15486013, 15486041, 15486047, 15486059, 15486071, 15486101, 15486139, 15486157] as $seed |
  [.grain_classes[] | select(.count > 0)] as $c | ($c | map(.count) | add) as $n |
  (if all($c[]; (.spheres | length) == 1) then 0 else 1 end) as $ms |
  ($c | to_entries[] | .key as $k | .value.spheres as $sp |
    if $ms == 0 then
      "fix pt\($k) all particletemplate/sphere \($seed[$k]) atom_type 1 density constant \($rho) radius constant \($sp[0][3])"
    else
      "fix pt\($k) all particletemplate/multisphere \($seed[$k]) atom_type 1 density constant \($rho) nspheres \($sp | length) ntry 1000000 spheres \([$sp[][]] | map(tostring) | join(" ")) type \(1 + $k)"
    end),
  "fix pdd all particledistribution/discrete/numberbased 32452843 \($c | length) \([$c | to_entries[] | "pt\(.key) \(.value.count / $n)"] | join(" "))",
  "variable multisphere equal \($ms)"' "$json" > "$WORK/liggghts/grains.in" || fail "could not write LIGGGHTS's grains from $json"

echo "run.sh: LIGGGHTS ($LIGGGHTS), the same scene, 1 MPI process" >&2
"$here/make_tube_stl.sh" "$WORK/liggghts/tube.stl" "$TUBE_R" "$TUBE_H" 48 16
cp "$here/in.repose" "$WORK/liggghts/"
t2=$(date +%s.%N)
(cd "$WORK/liggghts" && "$LIGGGHTS" -in in.repose -log log.liggghts -var N "$N" -var dt "$STEP" \
  -var grains grains.in -var nsettle "$NSETTLE" -var nlift "$NLIFT" -var seed "$LIGGGHTS_SEED" -var mesh tube.stl \
  -var tubeR "$TUBE_R" -var tubeH "$TUBE_H" -var vlift "$VLIFT" -var skin "$SKIN" > screen.txt 2>&1) \
  || { tail -20 "$WORK/liggghts/screen.txt" >&2; fail "LIGGGHTS failed (see $WORK/liggghts/screen.txt)"; }
t3=$(date +%s.%N)
log=$WORK/liggghts/log.liggghts
grep -q "^ERROR" "$log" && { grep "^ERROR" "$log" >&2; fail "LIGGGHTS reported an error"; }
# "Loop time of T on 1 procs for K steps with N atoms": the stepping time of each run command.
read -r l_loop l_steps l_atoms < <(awk '/^Loop time of/ { t += $4; k += $9; n = $12 } END { print t, k, n }' "$log")
[ "$l_steps" = "$STEPS" ] || fail "LIGGGHTS ran $l_steps steps, expected $STEPS"
[ "$l_atoms" = "$SPHERES" ] || fail "LIGGGHTS ended with $l_atoms spheres, expected $SPHERES (insertion fell short?)"

# Crude pile statistics from the end positions, the same for both codes (no stray exclusion):
# the highest centre and the 95th percentile of the distance from the tube axis.
pile_stats() {  # reads "x y z" lines, prints "ymax r95"
  awk '{ print sqrt($1 * $1 + $3 * $3), $2 }' | sort -g |
    awk '{ r[NR] = $1; if (NR == 1 || $2 > ymax) ymax = $2 } END { printf "%.4f %.4f\n", ymax, r[int(0.95 * NR + 0.5)] }'
}
read -r r_ymax r_r95 < <(awk -F, 'NR > 1 && $1 > 0 { print $3, $4, $5 }' "$WORK/repose/trace.csv" | pile_stats)
read -r l_ymax l_r95 < <(awk '/^ITEM: ATOMS/ { on = 1; next } on { print $2, $3, $4 }' "$WORK/liggghts/final.dump" | pile_stats)
# LIGGGHTS's final state by repose's own pile rule (the paper's pile_gap_ratio); in a two-sphere
# run of clumps each sphere counts as a grain (the dump has no body ids), which moves the stray rule only.
"$REPOSE" pile "$WORK/liggghts/final.dump" > "$WORK/liggghts/pile.json" || fail "repose pile could not measure LIGGGHTS's dump"
l_alpha=$(jq -r .alpha_deg "$WORK/liggghts/pile.json") l_height=$(jq -r .pile_height_m "$WORK/liggghts/pile.json")
l_excluded=$(jq -r .excluded_grains "$WORK/liggghts/pile.json")

awk -v cpu="$cpu" -v S="$S" -v N="$SPHERES" -v what="$N grains, $what" -v steps="$STEPS" -v dt="$STEP" -v T="$DURATION" \
    -v rw="$r_wall" -v rr="$r_rate" -v rp="$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" -v ra="$r_alpha" -v rh="$r_height" -v rx="$r_excluded" \
    -v lw="$l_loop" -v lp="$(awk -v a="$t2" -v b="$t3" 'BEGIN { print b - a }')" \
    -v rym="$r_ymax" -v rr95="$r_r95" -v lym="$l_ymax" -v lr95="$l_r95" \
    -v la="$l_alpha" -v lh="$l_height" -v lx="$l_excluded" -v model="${MODEL:-as the scene}" \
    -v rbuild="$(field build)" -v lver="$(head -1 "$log")" 'BEGIN {
  lr = N * steps / lw
  printf "Peer run: repose vs LIGGGHTS, the repose scene at scale S = %s, %s (%d spheres), %d steps of %s s (%s s)\n", S, what, N, steps, dt, T
  printf "machine: %s, one core each, run one after the other (other jobs share the machine)\n", cpu
  printf "repose:   %s; threads 1\n", rbuild
  printf "LIGGGHTS: %s; 1 MPI process\n\n", lver
  printf "%-10s %12s %14s %18s\n", "code", "wall_s", "process_s", "sphere-steps/s"
  printf "%-10s %12.2f %14.2f %18.4g\n", "repose", rw, rp, rr
  printf "%-10s %12.2f %14.2f %18.4g\n", "LIGGGHTS", lw, lp, lr
  printf "\nratio repose / LIGGGHTS (sphere-steps/s): %.2f\n", rr / lr
  printf "(wall_s: repose result.json wall_s, LIGGGHTS summed Loop time: stepping only, no setup;\n"
  printf " process_s: the whole process, setup and output included)\n\n"
  printf "end state (centres, no stray exclusion): highest centre, 95th-percentile distance from axis\n"
  printf "%-10s ymax %.4f m  r95 %.4f m\n", "repose", rym, rr95
  printf "%-10s ymax %.4f m  r95 %.4f m\n", "LIGGGHTS", lym, lr95
  printf "pile measure, by the repose rule, both codes (model: %s):\n", model
  printf "%-10s alpha %.2f deg, pile height %.4f m, %d grains excluded (result.json)\n", "repose", ra, rh, rx
  printf "%-10s alpha %.2f deg, pile height %.4f m, %d grains excluded (repose pile final.dump)\n", "LIGGGHTS", la, lh, lx
}' | tee "$OUT"
