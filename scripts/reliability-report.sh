#!/usr/bin/env bash
# Regenerates docs/reliability.md (issue 6): the load knee (psoloc-lab bench load
# --ramp), loopback latency (bench latency), the soak RSS curve as an SVG
# (docs/reliability/soak_rss.svg), the fuzz executions and findings
# (scripts/ci-fuzz.sh) and the fault tests passed (ctest -L fault). Every figure
# comes from the runs this script makes; raw outputs go to docs/reliability/.
#
# Usage: scripts/reliability-report.sh [options]
#   --build DIR          build with the psoloc-lab binary (default: build)
#   --load-duration S    seconds per ramp step (default 20)
#   --ramp-max N         most sessions the ramp tries (default 300)
#   --latency-scans N    scans timed by bench latency (default 300)
#   --soak-sessions N    (default 50)
#   --soak-duration S    (default 600: the by-hand 10-minute soak; CI runs ctest -L soak)
#   --fuzz-log FILE|DIR  parse this scripts/ci-fuzz.sh output (or its directory of
#                        libFuzzer logs, <build>/fuzz/logs) instead of running it
#   --fuzz-seconds S     run scripts/ci-fuzz.sh with S s per target (needs clang)
#   --fault-build DIR    build whose `ctest -L fault` is run (default: --build)
#   --skip SECTION       skip load|latency|soak|fuzz|fault (repeatable); the report
#                        then says the section was not run
#   --note TEXT          a paragraph put under the title (e.g. why a section was skipped)
#   --reuse-raw          format the load, latency and soak sections from the raw outputs
#                        an earlier run left in docs/reliability/ instead of rerunning
#                        them (the report says so; their load averages were not kept)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$root/build
load_duration=20
ramp_max=300
latency_scans=300
soak_sessions=50
soak_duration=600
fuzz_log=""
fuzz_seconds=""
fault_build=""
note=""
reuse_raw=0
declare -A skip=()

while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --load-duration) load_duration=$2; shift 2 ;;
    --ramp-max) ramp_max=$2; shift 2 ;;
    --latency-scans) latency_scans=$2; shift 2 ;;
    --soak-sessions) soak_sessions=$2; shift 2 ;;
    --soak-duration) soak_duration=$2; shift 2 ;;
    --fuzz-log) fuzz_log=$2; shift 2 ;;
    --fuzz-seconds) fuzz_seconds=$2; shift 2 ;;
    --fault-build) fault_build=$2; shift 2 ;;
    --skip) skip[$2]=1; shift 2 ;;
    --note) note=$2; shift 2 ;;
    --reuse-raw) reuse_raw=1; shift ;;
    -h|--help) sed -n '2,27p' "$0"; exit 0 ;;
    *) echo "reliability-report: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
fault_build=${fault_build:-$build}
lab=$build/bin/psoloc-lab
if [[ -z "${skip[load]:-}" || -z "${skip[latency]:-}" || -z "${skip[soak]:-}" ]]; then
  [[ -x "$lab" ]] || { echo "reliability-report: no psoloc-lab binary at $lab (--build)" >&2; exit 1; }
fi

out=$root/docs/reliability
mkdir -p "$out"
report=$root/docs/reliability.md
machine="$(nproc) x $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1), $(. /etc/os-release && echo "$PRETTY_NAME")"
load_avg() { cut -d' ' -f1-3 /proc/loadavg; }
# --reuse-raw: true when section output $1 exists; sets before/after to say so.
reused() {
  [[ $reuse_raw -eq 1 && -f "$1" ]] || return 1
  before="(not kept: raw output of $(date -u -r "$1" '+%H:%M UTC') reused)"
  after="(not kept)"
}
status=0

# --- load knee ---------------------------------------------------------------
load_md="Not run in this regeneration (--skip load)."
if [[ -z "${skip[load]:-}" ]]; then
  if reused "$out/load_ramp.txt"; then
    rc=$(grep -q '^knee:' "$out/load_ramp.txt" && echo 0 || echo 1)
  else
    before=$(load_avg)
    set +e
    "$lab" bench load --ramp --ramp-max "$ramp_max" --duration "$load_duration" \
      --out "$out/load_ramp.csv" >"$out/load_ramp.txt" 2>&1
    rc=$?
    set -e
    after=$(load_avg)
  fi
  [[ $rc -eq 0 ]] || status=1
  knee=$(grep '^knee:' "$out/load_ramp.txt" || echo "knee: not reached (exit $rc, see load_ramp.txt)")
  table=$(awk -F, 'NR == 1 { next }
    { printf "| %s | %s | %s | %s | %s | %s | %.2f | %.2f | %.2f | %.2f | %s |\n",
        $1, $4, $5, $6, $7, $8, $11, $13, $14, $15, ($19 == 1 ? "yes" : "**no**") }' \
    "$out/load_ramp.csv" 2>/dev/null || true)
  load_md=$(cat <<EOF
\`psoloc-lab bench load --ramp --ramp-max $ramp_max --duration $load_duration\` (in-process
server with one worker per core, simulated robots at 6.25 Hz open loop, the first 2 s
of each step left out of the percentiles; load average $before before, $after after).

**$knee**

| sessions | sent | answered | dropped | SDK-coalesced | lost | p50 ms | p99 ms | max ms | server compute p50 ms | sustained |
|---|---|---|---|---|---|---|---|---|---|---|
$table

"lost" is a scan neither answered nor reported as dropped (server coalescing, the
estimates' \`dropped\`) nor coalesced by the SDK; it must be 0. Every step also checks
each session's GetSession counters against the client's tally. Raw output:
[load_ramp.txt](reliability/load_ramp.txt), [load_ramp.csv](reliability/load_ramp.csv).
EOF
)
fi

# --- latency -----------------------------------------------------------------
latency_md="Not run in this regeneration (--skip latency)."
if [[ -z "${skip[latency]:-}" ]]; then
  if reused "$out/latency.txt"; then
    rc=$(grep -q '^estimates equal to the offline run' "$out/latency.txt" && echo 0 || echo 1)
  else
    before=$(load_avg)
    set +e
    "$lab" bench latency --scans "$latency_scans" --out "$out/latency.csv" >"$out/latency.txt" 2>&1
    rc=$?
    set -e
    after=$(load_avg)
  fi
  [[ $rc -eq 0 ]] || status=1
  latency_md=$(cat <<EOF
\`psoloc-lab bench latency --scans $latency_scans\` (lockstep over loopback through the SDK,
against the core Localizer on the same scans; load average $before before, $after after):

\`\`\`
$(cat "$out/latency.txt")
\`\`\`
EOF
)
fi

# --- soak --------------------------------------------------------------------
soak_md="Not run in this regeneration (--skip soak)."
if [[ -z "${skip[soak]:-}" ]]; then
  if reused "$out/soak.txt"; then
    rc=$(grep -q '^soak passed' "$out/soak.txt" && echo 0 || echo 1)
    soak_sessions=$(sed -n 's/^bench soak: \([0-9]*\) sessions.*/\1/p' "$out/soak.txt")
    soak_duration=$(sed -n 's/^bench soak: .* for \([0-9]*\) s.*/\1/p' "$out/soak.txt")
  else
    before=$(load_avg)
    set +e
    "$lab" bench soak --sessions "$soak_sessions" --duration "$soak_duration" \
      --out "$out/soak_rss.csv" --plot "$out/soak_rss.svg" >"$out/soak.txt" 2>"$out/soak_samples.txt"
    rc=$?
    set -e
    after=$(load_avg)
  fi
  [[ $rc -eq 0 ]] || status=1
  verdict=$([[ $rc -eq 0 ]] && echo "passed" || echo "**FAILED** (exit $rc)")
  soak_md=$(cat <<EOF
\`psoloc-lab bench soak --sessions $soak_sessions --duration $soak_duration\`: $verdict
(in-process server, so the RSS is that of the server and the $soak_sessions clients
together; load average $before before, $after after).

![soak RSS](reliability/soak_rss.svg)

\`\`\`
$(cat "$out/soak.txt")
\`\`\`

The CI-sized soak (20 sessions x 60 s) is \`ctest -L soak\`. Samples:
[soak_rss.csv](reliability/soak_rss.csv).
EOF
)
fi

# --- fuzzing -----------------------------------------------------------------
fuzz_md="Not run: give --fuzz-log FILE (the output of scripts/ci-fuzz.sh) or --fuzz-seconds S."
if [[ -z "${skip[fuzz]:-}" ]]; then
  if [[ -z "$fuzz_log" && -n "$fuzz_seconds" ]]; then
    if command -v clang++ >/dev/null; then
      fuzz_log=$out/fuzz.txt
      set +e
      PSOLOC_FUZZ_SECONDS=$fuzz_seconds "$root/scripts/ci-fuzz.sh" >"$fuzz_log" 2>&1
      [[ $? -eq 0 ]] || status=1
      set -e
    else
      fuzz_md="Not run: clang++ is not installed."
    fi
  fi
  if [[ -n "$fuzz_log" && -d "$fuzz_log" ]]; then
    # A directory of libFuzzer logs (<build>/fuzz/logs/<target>.log): read the final stats.
    rows=""
    for log in "$fuzz_log"/*.log; do
      [[ -f "$log" ]] || continue
      target=$(basename "$log" .log)
      execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
      speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
      cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
      ft=$(grep -oE 'ft: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
      findings=$(grep -cE '^==[0-9]+==ERROR|^SUMMARY: |runtime error|ERROR: libFuzzer' "$log" || true)
      rows+="| $target | ${execs:-?} | ${speed:-?} | ${cov:-?} | ${ft:-?} | $findings |"$'\n'
    done
    fuzz_md=$(cat <<EOF
From the libFuzzer logs in \`$(realpath --relative-to="$root" "$fuzz_log" 2>/dev/null || echo "$fuzz_log")\`
(scripts/ci-fuzz.sh; ASan + UBSan; findings = error reports in the log):

| log | executions | exec/s | coverage | features | findings |
|---|---|---|---|---|---|
$rows
EOF
)
  elif [[ -n "$fuzz_log" ]]; then
    [[ -f "$fuzz_log" ]] || { echo "reliability-report: --fuzz-log '$fuzz_log' does not exist" >&2; exit 1; }
    # ci-fuzz.sh prints one "fuzz-result key=value ..." line per target.
    rows=$(grep '^fuzz-result ' "$fuzz_log" | sed 's/^fuzz-result //' | awk '{
      delete f; for (i = 1; i <= NF; ++i) { split($i, kv, "="); f[kv[1]] = kv[2] }
      printf "| %s | %s | %s | %s | %s | %s | %s | %s |\n", f["target"], f["seconds"], f["execs"],
        f["exec_per_sec"], f["cov"], f["ft"], f["findings"], f["status"] }')
    if [[ -n "$rows" ]]; then
      fuzz_md=$(cat <<EOF
From \`$(realpath --relative-to="$root" "$fuzz_log" 2>/dev/null || echo "$fuzz_log")\` (scripts/ci-fuzz.sh, libFuzzer with ASan + UBSan):

| target | s | executions | exec/s | coverage | features | findings | status |
|---|---|---|---|---|---|---|---|
$rows
EOF
)
    else
      fuzz_md="The fuzz log $fuzz_log has no fuzz-result lines; its tail:"$'\n\n```\n'"$(tail -20 "$fuzz_log")"$'\n```'
    fi
  fi
fi

# --- fault tests -------------------------------------------------------------
fault_md="Not run in this regeneration (--skip fault)."
if [[ -z "${skip[fault]:-}" ]]; then
  set +e
  ctest --test-dir "$fault_build" -L fault --output-on-failure >"$out/fault.txt" 2>&1
  rc=$?
  set -e
  if grep -q 'No tests were found' "$out/fault.txt"; then
    fault_md="No test with the ctest label \"fault\" in $fault_build (build the fault tests first)."
  else
    [[ $rc -eq 0 ]] || status=1
    summary=$(grep -E 'tests passed|tests failed' "$out/fault.txt" | tail -1)
    # "|| true": no match (no test failed) is not an error under pipefail.
    passed=$(grep -E 'Test +#[0-9]+: .* Passed' "$out/fault.txt" | sed -E 's/.*Test +#[0-9]+: ([^ ]+) .*/- \1/' || true)
    failed=$(grep -E 'Test +#[0-9]+: .* (Failed|\*\*\*)' "$out/fault.txt" | sed -E 's/.*Test +#[0-9]+: ([^ ]+) .*/- **\1 FAILED**/' || true)
    fault_md=$(cat <<EOF
\`ctest -L fault\` in $(realpath --relative-to="$root" "$fault_build" 2>/dev/null || echo "$fault_build"): $summary

$passed
$failed
EOF
)
  fi
fi

cat >"$report" <<EOF
# Reliability

Regenerated by \`scripts/reliability-report.sh\` on $(date -u '+%Y-%m-%d %H:%M UTC').
Machine: $machine. The 2 cores are shared: the load averages below say how busy the
machine was during each run, and the clients run on the same cores as the server.

$note

## Load: the knee at 6.25 Hz

$load_md

## Latency over loopback

$latency_md

## Soak

$soak_md

## Fuzzing

$fuzz_md

## Fault tests

$fault_md
EOF
echo "reliability-report: wrote $report (exit $status)"
exit $status
