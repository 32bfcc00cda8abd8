#!/usr/bin/env bash
# A reduced repose run's ParaView series (output.vtk_interval) read back by VTK itself (Debian's
# python3-vtk9, vtkXMLPolyDataReader): tests/vtk/check_series.py. Usage: tests/vtk/run.sh path/to/repose.
# Exit 0 passed, 1 failed, 77 skipped (python3-vtk9 cannot be installed here).
set -euo pipefail
repose="$(realpath "$1")"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
python=/usr/bin/python3  # Debian's, which python3-vtk9 installs into
if ! "$python" -c 'import vtk' 2>/dev/null; then
  if [ "$(id -u)" -eq 0 ] && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends python3-vtk9 \
       >/tmp/repose-vtk-apt.log 2>&1; then
    echo "vtk-check: installed python3-vtk9"
  else
    echo "vtk-check: SKIPPED: python3-vtk9 is not installed and cannot be installed here (/tmp/repose-vtk-apt.log)"
    exit 77
  fi
fi
out="$(mktemp -d /tmp/repose-vtk-XXXXXX)"
trap 'rm -rf "$out"' EXIT
"$repose" run --set repose.scale=0.15 --set repose.settle_time=0.1 --set simulation.duration=0.25 \
  --set output.vtk_interval=0.1 --set simulation.threads=1 --out "$out" --no-progress >/dev/null
"$python" "$here/check_series.py" "$out" 0.1
