#!/usr/bin/env bash
# apt-install.sh LOG PACKAGE...: installs Debian packages the way install-deps.sh does: as root,
# or through sudo when not root (non-interactively when no terminal can answer a password
# prompt), `apt-get update` first, then `apt-get install -y --no-install-recommends`. The apt
# output goes to LOG. Exit 0 installed; 1 not possible (the last line of stderr says why: no root
# and no usable sudo, or apt-get failed and where its log is).
set -uo pipefail

log="$1"; shift
if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1 && { sudo -n true 2>/dev/null || [ -t 0 ]; }; then
  as_root=(sudo)
else
  echo "apt-install: cannot install $*: not root, and sudo is not available without a password" >&2
  exit 1
fi

{
  echo "apt-install: $(date -u +%FT%TZ) ${as_root[*]:-(root)} apt-get update && apt-get install $*"
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update &&
    "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "$@"
} >"$log" 2>&1
status=$?
if [ "$status" -ne 0 ]; then
  echo "apt-install: apt-get could not install $* (exit $status; its output: $log, last line: $(tail -n 1 "$log"))" >&2
  exit 1
fi
echo "apt-install: installed $*"
