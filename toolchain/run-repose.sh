#!/usr/bin/env bash
# Runs the paper's angle-of-repose test (the default scene) with the release build; results go to
# out/paper. Extra arguments are passed to `repose run`, e.g. --set KEY=VALUE.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

./toolchain/install-deps.sh
cmake --preset release
cmake --build --preset release -j 2 --target repose
exec build/release/host/repose run --out out/paper "$@"
