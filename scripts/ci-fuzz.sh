#!/usr/bin/env bash
# CI fuzz stage: runs every libFuzzer target (tests/fuzz/fuzz_*.cc) for a bounded
# time from its seed corpus (tests/fuzz/corpus/<target>/; *.txtpb seeds are protobuf
# text, encoded here with protoc) and prints executions, coverage and findings per
# target. Fails when any target finds a crash, leak, timeout or OOM; the input is
# kept under <build>/fuzz/artifacts/<target>/ and must become a regression test.
#   PSOLOC_FUZZ_BUILD_DIR  build directory with the fuzzers (default build-asan, the
#                          ASan stage's: it is configured with PSOLOC_BUILD_FUZZERS=ON)
#   PSOLOC_FUZZ_SECONDS    seconds per target (default 60; targets run nproc at a time)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PSOLOC_FUZZ_BUILD_DIR:-$root/build-asan}
seconds=${PSOLOC_FUZZ_SECONDS:-60}
jobs=$(nproc)
export CC=${CC:-clang} CXX=${CXX:-clang++}

if [[ ! -f "$build/CMakeCache.txt" ]] || ! grep -q '^PSOLOC_BUILD_FUZZERS:BOOL=ON' "$build/CMakeCache.txt"; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPSOLOC_WERROR=ON \
    -DPSOLOC_SANITIZE=address,undefined -DPSOLOC_BUILD_FUZZERS=ON \
    -DPSOLOC_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$build" -j"$jobs" --target psoloc_fuzzers

# Message type of each protobuf target's seeds.
proto_message() {
  case "$1" in
    fuzz_proto_map) echo "psoloc.v1.Map map_service.proto" ;;
    fuzz_proto_session_config) echo "psoloc.v1.SessionConfig session_service.proto" ;;
    fuzz_proto_localize_request) echo "psoloc.v1.LocalizeRequest session_service.proto" ;;
  esac
}

work=$build/fuzz
rm -rf "$work/artifacts" "$work/logs"
mkdir -p "$work/artifacts" "$work/logs" "$work/corpus"
targets=()
for source in "$root"/tests/fuzz/fuzz_*.cc; do
  target=$(basename "$source" .cc)
  [[ -x "$build/tests/fuzz/$target" ]] || { echo "fuzz: $target was not built" >&2; exit 1; }
  targets+=("$target")
  corpus=$work/corpus/$target  # seeds plus what earlier runs found (kept between runs)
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
  local target=$1
  # -rss_limit_mb/-malloc_limit_mb: a reader that allocates more than this on a
  # small input is a denial-of-service bug, reported like a crash.
  "$build/tests/fuzz/$target" "$work/corpus/$target" \
    -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
    -print_final_stats=1 -artifact_prefix="$work/artifacts/$target/" \
    >"$work/logs/$target.log" 2>&1
}

echo "fuzz: ${#targets[@]} targets, ${seconds} s each, ${jobs} at a time"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export -f run_one
export build work seconds
status=0
printf '%s\n' "${targets[@]}" | xargs -P "$jobs" -I{} bash -c 'run_one {}' || status=1

printf '%-30s %12s %8s %8s %8s  %s\n' target execs exec/s cov ft findings
for target in "${targets[@]}"; do
  log=$work/logs/$target.log
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -oE 'ft: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
  findings=$(find "$work/artifacts/$target" -type f | wc -l)
  printf '%-30s %12s %8s %8s %8s  %s\n' "$target" "${execs:-?}" "${speed:-?}" "${cov:-?}" \
    "${ft:-?}" "$findings"
  if [[ "$findings" != "0" ]]; then
    status=1
    echo "  finding(s) in $work/artifacts/$target/; log $log:"
    grep -m1 -A25 -E 'ERROR: |FUZZ_CHECK|runtime error|SUMMARY' "$log" | sed 's/^/    /'
  fi
done
exit $status
