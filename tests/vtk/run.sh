#!/usr/bin/env bash
# A reduced repose run's ParaView series (output.vtk_interval) read back by VTK itself (Debian's
# python3-vtk9, vtkXMLPolyDataReader): tests/vtk/check_series.py. Usage: tests/vtk/run.sh path/to/repose.
# A missing python3-vtk9 is installed as toolchain/install-deps.sh installs (apt-get update, then
# install; sudo when not root). Exit 0 passed, 1 failed, 77 skipped: python3-vtk9 cannot be
# installed here. Under CI (CI=true) a stage that cannot run fails (exit 1) with a line saying why.
set -euo pipefail
repose="$(realpath "$1")"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
python=/usr/bin/python3  # Debian's, which python3-vtk9 installs into

# The stage cannot run here: a skip (77), or under CI a failure.
cannot_run() {
  if [ "${CI:-}" = true ]; then
    echo "vtk-check: FAILED: $1 (CI=true: a stage that cannot run fails)"
    exit 1
  fi
  echo "vtk-check: SKIPPED: $1"
  exit 77
}

if ! "$python" -c 'import vtk' 2>/dev/null; then
  log=/tmp/repose-vtk-apt.log
  if ! "$root/toolchain/apt-install.sh" "$log" python3-vtk9; then
    cannot_run "python3-vtk9 is not installed and cannot be installed here (see the apt-install line above)"
  fi
  "$python" -c 'import vtk' 2>/dev/null || cannot_run "python3-vtk9 is installed but $python cannot import vtk"
fi
out="$(mktemp -d /tmp/repose-vtk-XXXXXX)"
trap 'rm -rf "$out"' EXIT
"$repose" run --set repose.scale=0.15 --set repose.settle_time=0.1 --set simulation.duration=0.25 \
  --set output.vtk_interval=0.1 --set simulation.threads=1 --out "$out" --no-progress >/dev/null
"$python" "$here/check_series.py" "$out" 0.1
