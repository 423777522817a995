#!/usr/bin/env bash
# The test command: installs the Debian dependencies, builds, and runs every test
# through ctest. Exits non-zero when any test fails.
#   PSOLOC_SKIP_DEPS=1   skip the apt-get step (dependencies already installed)
#   PSOLOC_BUILD_DIR=DIR build somewhere else than ./build
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [[ "${PSOLOC_SKIP_DEPS:-0}" != "1" ]]; then "$root/scripts/install-deps.sh"; fi
# Tests and benchmarks on, also where scripts/demo.sh configured this build without them.
"$root/scripts/build.sh" -DPSOLOC_BUILD_TESTS=ON -DPSOLOC_BUILD_BENCHMARKS=ON
build=${PSOLOC_BUILD_DIR:-$root/build}
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" --timeout 600
