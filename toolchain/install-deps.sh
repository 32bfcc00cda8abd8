#!/usr/bin/env bash
# Installs the Debian 12 packages this project builds with, only those not installed yet.
# Idempotent: when everything is present it changes nothing and needs no network or root.
set -euo pipefail

packages=(
  build-essential cmake ninja-build g++ clang libclang-rt-14-dev
  libeigen3-dev catch2 libbenchmark-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  libfmt-dev libboost-dev
)

missing=()
for pkg in "${packages[@]}"; do
  # `dpkg -s` also succeeds for removed-but-not-purged packages, so check the status line.
  if ! dpkg -s "$pkg" 2>/dev/null | grep -q '^Status: install ok installed$'; then
    missing+=("$pkg")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "install-deps: missing packages: ${missing[*]}" >&2
  echo "install-deps: not root and sudo is not available; install them as root" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y "${missing[@]}"
