#!/usr/bin/env bash
# CI fuzz stage: runs every libFuzzer target (tests/fuzz/fuzz_*.cc) for a bounded
# time from its seed corpus (tests/fuzz/corpus/<target>/; *.txtpb seeds are protobuf
# text, encoded here with protoc) and prints executions, coverage and findings per
# target. Fails when any target finds a crash, leak, timeout or OOM; the input is
# kept under <build>/fuzz/artifacts/<target>/ and must become a regression test.
#   PSOLOC_FUZZ_BUILD_DIR  build directory with the fuzzers (default build-asan, the
#                          ASan stage's: it is configured with PSOLOC_BUILD_FUZZERS=ON)
#   PSOLOC_FUZZ_SECONDS    seconds per target (default 60; targets run nproc at a time)
#   PSOLOC_FUZZ_TARGETS    space-separated subset of the targets (default: all)
#   PSOLOC_FUZZ_SEED       libFuzzer -seed (default 1: the same mutation sequence each
#                          run; a time-bounded run still reaches further on a faster machine)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PSOLOC_FUZZ_BUILD_DIR:-$root/build-asan}
seconds=${PSOLOC_FUZZ_SECONDS:-60}
fuzz_seed=${PSOLOC_FUZZ_SEED:-1}
jobs=$(nproc)
export CC=${CC:-clang} CXX=${CXX:-clang++}

if [[ ! -f "$build/CMakeCache.txt" ]] || ! grep -q '^PSOLOC_BUILD_FUZZERS:BOOL=ON' "$build/CMakeCache.txt"; then
  PSOLOC_ASAN_BUILD_DIR=$build "$root/scripts/ci-sanitizers.sh" configure-asan
fi
# PSOLOC_FUZZ_TARGETS="fuzz_a fuzz_b" runs only those (local use); CI runs them all.
if [[ -n "${PSOLOC_FUZZ_TARGETS:-}" ]]; then
  read -r -a wanted <<<"$PSOLOC_FUZZ_TARGETS"
else
  wanted=()
  for source in "$root"/tests/fuzz/fuzz_*.cc; do wanted+=("$(basename "$source" .cc)"); done
fi
cmake --build "$build" -j"$jobs" --target "${wanted[@]}"

# Message type of each protobuf target's seeds.
proto_message() {
  case "$1" in
    fuzz_proto_map) echo "psoloc.v1.Map map_service.proto" ;;
    fuzz_proto_session_config) echo "psoloc.v1.SessionConfig session_service.proto" ;;
    fuzz_proto_localize_request) echo "psoloc.v1.LocalizeRequest session_service.proto" ;;
  esac
}

work=$build/fuzz
mkdir -p "$work/artifacts" "$work/logs" "$work/corpus"
targets=()
for target in "${wanted[@]}"; do
  [[ -x "$build/tests/fuzz/$target" ]] || { echo "fuzz: $target was not built" >&2; exit 1; }
  targets+=("$target")
  corpus=$work/corpus/$target  # seeds plus what earlier runs found (kept between runs)
  rm -rf "$work/artifacts/$target" "$work/logs/$target.log" "$work/logs/$target.rc"
  mkdir -p "$corpus" "$work/artifacts/$target"
  for seed in "$root/tests/fuzz/corpus/$target"/*; do
    [[ -f "$seed" ]] || continue
    if [[ "$seed" == *.txtpb ]]; then
      read -r message file <<<"$(proto_message "$target")"
      protoc --proto_path="$root/proto" --encode="$message" "psoloc/v1/$file" \
        <"$seed" >"$corpus/$(basename "$seed" .txtpb).pb"
    else
      cp "$seed" "$corpus/"
    fi
  done
done

run_one() {
  local target=$1 rc=0
  # -rss_limit_mb/-malloc_limit_mb: a reader that allocates more than this on a
  # small input is a denial-of-service bug, reported like a crash.
  "$build/tests/fuzz/$target" "$work/corpus/$target" \
    -seed="$fuzz_seed" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/$target/" \
    >"$work/logs/$target.log" 2>&1 || rc=$?
  echo "$rc" >"$work/logs/$target.rc"
}

echo "fuzz: ${#targets[@]} targets, ${seconds} s each, ${jobs} at a time"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export -f run_one
export build work seconds fuzz_seed
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}'

# One line per target, for people and for scripts (scripts/reliability-report.sh):
#   fuzz-result target=NAME seconds=S execs=N exec_per_sec=N cov_initial=N cov=N ft=N
#               corpus=N findings=N exit=N status=ok|FAIL
# cov_initial: covered edges after loading the corpus (seeds plus what earlier runs in
# this build directory kept); cov/ft: covered edges and features at the end; corpus: units
# in the corpus afterwards; findings: crash/leak/timeout/OOM inputs saved; exit: the
# fuzzer's exit code. A value libFuzzer did not print is "?" (and the line says FAIL).
status=0
for target in "${targets[@]}"; do
  log=$work/logs/$target.log
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov0=$(grep -m1 -E 'INITED' "$log" | grep -oE 'cov: [0-9]+' | cut -d' ' -f2 || true)
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -oE 'ft: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
  corp=$(grep -oE 'corp: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
  findings=$(find "$work/artifacts/$target" -type f | wc -l)
  rc=$(cat "$work/logs/$target.rc" 2>/dev/null || echo '?')
  result=ok
  if [[ "$findings" != "0" || "$rc" != "0" || -z "$execs" || -z "$cov" ]]; then result=FAIL; fi
  echo "fuzz-result target=$target seconds=$seconds execs=${execs:-?} exec_per_sec=${speed:-?}" \
    "cov_initial=${cov0:-?} cov=${cov:-?} ft=${ft:-?} corpus=${corp:-?} findings=$findings exit=$rc status=$result"
  if [[ "$result" != "ok" ]]; then
    status=1
    echo "  finding(s) in $work/artifacts/$target/; log $log:"
    grep -m1 -A25 -E 'ERROR: |FUZZ_CHECK|runtime error|SUMMARY' "$log" | sed 's/^/    /' || tail -20 "$log"
  fi
done
exit $status
