#!/usr/bin/env bash
# Configures and builds psoloc into ${PSOLOC_BUILD_DIR:-build} (Release, -Werror).
# Extra arguments go to CMake's configure step.
#   PSOLOC_BUILD_TARGETS="a b"  build only these targets (and what they need), not all
#                               (scripts/demo.sh: the two programs it runs, no tests)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PSOLOC_BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPSOLOC_WERROR=ON "$@" >/dev/null
targets=()
for target in ${PSOLOC_BUILD_TARGETS:-}; do targets+=(--target "$target"); done
cmake --build "$build" -j"$(nproc)" "${targets[@]}"
