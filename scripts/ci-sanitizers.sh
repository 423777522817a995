#!/usr/bin/env bash
# CI sanitizer stages (clang):
#   asan  ASan + UBSan (+ LeakSanitizer): builds everything and runs the whole ctest
#         suite but the soak (its verdict is RSS staying flat, which ASan's quarantine
#         distorts; LeakSanitizer checks every other test, and the Release suite runs
#         the soak) and client_install_package: that test configures and builds the
#         client standalone in Release (no sanitizer reaches it) and took 400 s of
#         the 485 s Release suite on 2 cores; the Release suite runs it. The same
#         build directory also gets the libFuzzer targets (PSOLOC_BUILD_FUZZERS=ON),
#         so scripts/ci-fuzz.sh reuses it instead of compiling the tree a third time.
#   tsan  ThreadSanitizer: builds and runs the server's session concurrency tests.
# Usage: scripts/ci-sanitizers.sh [asan|tsan|all|configure-asan]   (default all;
#        configure-asan only configures the ASan tree, for scripts/ci-fuzz.sh)
#   PSOLOC_ASAN_BUILD_DIR (default build-asan), PSOLOC_TSAN_BUILD_DIR (default build-tsan)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
mode=${1:-all}
jobs=$(nproc)
export CC=${CC:-clang} CXX=${CXX:-clang++}

# -O1 -gline-tables-only: the sanitizer builds compile faster than at -O2 and the
# line tables are enough for symbolized reports. Benchmarks are not built here.
sanitizer_flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG"
  -DPSOLOC_WERROR=ON -DPSOLOC_BUILD_BENCHMARKS=OFF)

# PSOLOC_ROS=OFF: the ROS node links Debian's uninstrumented roscpp/log4cxx, whose
# process-lifetime allocations LeakSanitizer would report (not verified on this tree
# yet); the bridge core's unit tests still run here, and the node's system test runs
# in the Release suite (here it reports SKIP).
configure_asan() {
  cmake -S "$root" -B "$1" -G Ninja "${sanitizer_flags[@]}" \
    -DPSOLOC_SANITIZE=address,undefined -DPSOLOC_BUILD_FUZZERS=ON -DPSOLOC_ROS=OFF >/dev/null
}

run_asan() {
  local build=${PSOLOC_ASAN_BUILD_DIR:-$root/build-asan}
  configure_asan "$build"
  cmake --build "$build" -j"$jobs"
  # abort_on_error / halt_on_error: any report fails its test. tests/lsan.supp
  # lists third-party caches that live as long as the process (fontconfig).
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1 \
  LSAN_OPTIONS="suppressions=$root/tests/lsan.supp:print_suppressions=0" \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$build" --output-on-failure -j"$jobs" --timeout 900 -E '^client_install_package$' \
      -LE soak
}

# The server's concurrency tests whose threads and synchronization are psoloc's:
# sessions (coalescing under backpressure, one stream at a time, close while
# computing, on the Asio compute pool) and the session manager (caps, idle
# expiry, attach vs expiry races). The gRPC-driven tests (Localize reactor, whole
# server, client SDK) are not run here: Debian's gRPC and abseil are not built
# with TSan, and TSan then reports races inside gRPC's own inline code (e.g.
# ServerUnaryReactor::InternalBindCall, CallbackWithSuccessTag::Run) whose
# synchronization lives in the uninstrumented library, on every run. A
# suppression broad enough to silence them would also hide races in the reactors
# gRPC calls back. Those tests run under ASan + UBSan and in the Release suite.
tsan_tests=(
  server_session_test_session
  server_session_test_session_manager
)

run_tsan() {
  local build=${PSOLOC_TSAN_BUILD_DIR:-$root/build-tsan}
  cmake -S "$root" -B "$build" -G Ninja "${sanitizer_flags[@]}" -DPSOLOC_SANITIZE=thread >/dev/null
  cmake --build "$build" -j"$jobs" --target "${tsan_tests[@]}"
  local suppressions=""
  if [[ -f "$root/tests/tsan.supp" ]]; then suppressions=":suppressions=$root/tests/tsan.supp"; fi
  # The binaries run directly (one process per executable, the environment ctest
  # would give them): ctest would also list the unbuilt executables of this tree.
  # Each binary runs in seconds; the limit turns a hang into a failure that names it
  # instead of a CI run that times out with no verdict.
  local limit_s=300
  local failed=0
  for exe in "${tsan_tests[@]}"; do
    local bin
    bin=$(find "$build/tests" -type f -name "$exe" -perm -u+x | head -1)
    if [[ -z "$bin" ]]; then echo "tsan: no test binary $exe" >&2; exit 1; fi
    echo "--- tsan: $exe"
    local rc=0
    PSOLOC_SHARED_DIR="${PSOLOC_SHARED_DIR:-$root/../shared}" PSOLOC_BINARY_DIR="$build" \
      TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1${suppressions}" \
      timeout --kill-after=10 "$limit_s" "$bin" --gtest_brief=1 || rc=$?
    if ((rc == 124 || rc == 137)); then
      echo "tsan: $exe FAILED: still running after ${limit_s} s (a hang)" >&2
      failed=1
    elif ((rc != 0)); then
      echo "tsan: $exe FAILED (exit $rc)" >&2
      failed=1
    fi
  done
  return $failed
}

case "$mode" in
  asan) run_asan ;;
  tsan) run_tsan ;;
  all) run_asan; run_tsan ;;
  configure-asan) configure_asan "${PSOLOC_ASAN_BUILD_DIR:-$root/build-asan}" ;;
  *) echo "usage: $0 [asan|tsan|all]" >&2; exit 2 ;;
esac
