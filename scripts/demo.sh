#!/usr/bin/env bash
# The main job on the embedded default: install the dependencies, build the two
# programs it runs (psoloc, psoloc-server), start a psoloc-server, upload the
# bundled workspace map, localize a simulated robot through a session, print its
# poses and errors, and stop the server.
#   PSOLOC_SKIP_DEPS=1   skip the apt-get step
#   PSOLOC_BUILD_DIR=DIR build somewhere else than ./build
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
# Only the packages and the two programs the demo runs: the tests, benchmarks and
# the ROS bridge (most of the install and the build) are scripts/test.sh's job. A
# later scripts/test.sh in the same build directory installs and builds the rest.
if [[ "${PSOLOC_SKIP_DEPS:-0}" != "1" ]]; then "$root/scripts/install-deps.sh" --demo; fi
PSOLOC_BUILD_TARGETS="psoloc psoloc-server" "$root/scripts/build.sh" \
  -DPSOLOC_BUILD_TESTS=OFF -DPSOLOC_BUILD_BENCHMARKS=OFF
build=${PSOLOC_BUILD_DIR:-$root/build}
psoloc="$build/bin/psoloc"
server_bin="$build/bin/psoloc-server"

work=$(mktemp -d)
server_pid=""
cleanup() {
  if [[ -n "$server_pid" ]] && kill -0 "$server_pid" 2>/dev/null; then
    kill -TERM "$server_pid" && wait "$server_pid" || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT

echo "== simulate the bundled workspace (Pepper's three lasers, pcL = 1 %, odometry slip + drift)"
"$psoloc" simulate --out "$work/robot.log" --map-out "$work/workspace.yaml" \
  --seed 7 --pcl 1 --steps-between 2 --odom-slip --odom-drift

echo "== start psoloc-server on a free loopback port"
"$server_bin" --listen 127.0.0.1:0 --data-dir "$work/maps" >"$work/server.log" 2>&1 &
server_pid=$!
for _ in $(seq 1 100); do
  if grep -q "psoloc-server ready on" "$work/server.log"; then break; fi
  sleep 0.1
done
address=$(grep -o "ready on [^ ]*" "$work/server.log" | head -n 1 | awk '{print $3}')
if [[ -z "$address" ]]; then cat "$work/server.log"; echo "server did not start" >&2; exit 1; fi
echo "server ready on $address"

echo "== upload the map and localize the robot through a session"
"$psoloc" map put --server "$address" workspace "$work/workspace.yaml"
"$psoloc" localize --server "$address" --map workspace --log "$work/robot.log" \
  --out "$work/trajectory.tum" --report "$work/report.csv" --per-scan

# The demo's verdict, from the report's own columns: the robot must be localized,
# and no LOCALIZED pose may be off (the integrity bench's simulation limits).
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
  { scans++ }
  $col["status"] == "LOCALIZED" { verified++
    if ($col["err_m"] > 0.15 || ($col["err_theta_deg"] > 15 || $col["err_theta_deg"] < -15)) wrong++ }
  END { printf "demo: %d of %d scans LOCALIZED, %d of them wrong (> 15 cm or > 15 deg)\n", verified, scans, wrong
        exit (verified > 0 && wrong == 0) ? 0 : 1 }' "$work/report.csv"

echo "== stop the server"
kill -TERM "$server_pid"
wait "$server_pid"
server_pid=""
echo "server exited cleanly"
