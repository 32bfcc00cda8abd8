#!/usr/bin/env bash
# The test command: installs dependencies, then configures, builds and tests the `asan` preset
# (Clang, AddressSanitizer + UndefinedBehaviorSanitizer: the tests, then each libFuzzer target for
# 20 s from its seed corpus, fuzz/README.md; one sanitized build for both, since builds are most of
# this script's time on two cores) and the `release` preset, release last so that the final ctest
# summary is the release one; then examples/ against the installed kernel, a ParaView series read
# back by VTK, and the Slurm launcher on a real one-node cluster.
# Exits non-zero if any step fails; a failure in an earlier stage is reported but the later stages
# still run. A stage that cannot run here (VTK or Slurm packages that cannot be installed) is a
# skip, named again in the summary at the end; under CI (CI=true, set by .ci/run) it fails.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

jobs=2  # the build machine has two cores
failed=()

./toolchain/install-deps.sh

# Stop at the first sanitizer report, with a stack trace; leak checking stays on. Values already
# in the environment win.
export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"

# Configure, build and test one preset; records the first step that fails.
run_preset() {
  local preset="$1"
  echo "== run-tests: ${preset} =="
  if ! cmake --preset "$preset"; then
    failed+=("${preset}: configure"); return
  fi
  if ! cmake --build --preset "$preset" -j "$jobs"; then
    failed+=("${preset}: build"); return
  fi
  if ! ctest --preset "$preset" --output-on-failure -j "$jobs"; then
    failed+=("${preset}: test")
  fi
}

run_preset asan
run_preset release

# The kernel as another project uses it: `cmake --install` of the release build, then examples/
# configured on its own against the installed package (find_package(dem)), built and run.
echo "== run-tests: examples against the installed kernel =="
rm -rf build/install build/examples
if cmake --install build/release --prefix build/install &&
   cmake -S examples -B build/examples -G Ninja -DCMAKE_PREFIX_PATH="$PWD/build/install" &&
   cmake --build build/examples -j "$jobs" &&
   build/examples/drop_spheres; then
  echo "run-tests: examples: passed"
else
  failed+=("examples")
fi

# A test script with the release build. Exit 77 means what it needs cannot be installed or run
# here: outside CI a skip, said as such and repeated in the summary at the end, never a pass;
# under CI (CI=true, which .ci/run sets) a failure (the scripts themselves fail there too).
run_script() {
  local name="$1" script="$2" needs="$3" status=0
  echo "== run-tests: ${name} =="
  "$script" build/release/host/repose || status=$?
  if [ "$status" -eq 77 ]; then
    if [ "${CI:-}" = true ]; then
      failed+=("${name}: cannot run (${needs})")
    else
      skipped+=("${name}: ${needs} cannot be installed or run on this machine")
      echo "run-tests: ${name}: SKIPPED (${needs} cannot be installed or run on this machine)"
    fi
  elif [ "$status" -ne 0 ]; then
    failed+=("${name}: test")
  fi
}
skipped=()
# A reduced run's ParaView series read back by VTK itself, and the Slurm launcher against a real
# one-node cluster started by the script.
run_script vtk ./tests/vtk/run.sh python3-vtk9
run_script slurm ./tests/slurm/run.sh "slurm-wlm and munge (and root)"

# The summary: the last lines say what failed and what did not run at all.
echo "== run-tests: summary =="
for s in "${skipped[@]}"; do
  echo "run-tests: SKIPPED, NOT RUN: ${s}" >&2
done
if [ "${#skipped[@]}" -ne 0 ]; then
  echo "run-tests: WARNING: ${#skipped[@]} stage(s) did not run; under CI (CI=true) this is a failure" >&2
fi
if [ "${#failed[@]}" -ne 0 ]; then
  printf 'run-tests: FAILED (%s)\n' "$(IFS=','; echo "${failed[*]}")" >&2
  exit 1
fi
if [ "${#skipped[@]}" -ne 0 ]; then
  echo "run-tests: passed what ran; ${#skipped[@]} stage(s) SKIPPED (see above)"
else
  echo "run-tests: passed (every stage ran)"
fi
