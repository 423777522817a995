#!/usr/bin/env bash
# Configures and builds psoloc into ${PSOLOC_BUILD_DIR:-build} (Release, -Werror).
# Extra arguments go to CMake's configure step.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PSOLOC_BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPSOLOC_WERROR=ON "$@" >/dev/null
cmake --build "$build" -j"$(nproc)"
