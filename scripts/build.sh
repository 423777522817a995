#!/usr/bin/env bash
# Configures and builds psoloc into ${PSOLOC_BUILD_DIR:-build} (Release, -Werror,
# unity build). Extra arguments go to CMake's configure step.
# The unity build compiles each library's sources in batches of 8 per compiler run:
# the gRPC, Protobuf, Boost and Eigen headers are parsed once per batch, not once per
# file, which halves the build's CPU time (the demo's two programs: 383 s instead of
# 721 s, same binaries' output). A plain `cmake -S . -B build` builds file by file, as
# the sanitizer builds in CI do, so both modes stay compiling.
#   PSOLOC_BUILD_TARGETS="a b"  build only these targets (and what they need), not all
#                               (scripts/demo.sh: the two programs it runs, no tests)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PSOLOC_BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPSOLOC_WERROR=ON \
  -DCMAKE_UNITY_BUILD=ON "$@" >/dev/null
targets=()
for target in ${PSOLOC_BUILD_TARGETS:-}; do targets+=(--target "$target"); done
cmake --build "$build" -j"$(nproc)" "${targets[@]}"
