#!/usr/bin/env bash
# Installs the Debian packages psoloc needs. Used by the README, .ci/run and
# docker/Dockerfile; keep the three in step.
#   (no argument)  everything: build, test, fuzz, benchmark, the ROS bridge
#   --demo         only what scripts/demo.sh builds and runs (psoloc, psoloc-server)
#   --print [--demo]  list the packages instead of installing them
set -euo pipefail

# What psoloc and psoloc-server need to build and run.
demo_packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git xz-utils ca-certificates
  # core: linear algebra and logging
  libeigen3-dev libspdlog-dev libfmt-dev
  # core io: YAML maps and configs, PNG grids, compressed (.gz/.xz) logs
  libyaml-cpp-dev libpng-dev libboost-dev libboost-iostreams-dev zlib1g-dev liblzma-dev
  # command line tool
  libcli11-dev
  # network: gRPC + Protobuf (server, client SDK)
  libgrpc++-dev libprotobuf-dev protobuf-compiler protobuf-compiler-grpc
  # the HTTP port's TLS (Boost.Asio ssl over OpenSSL)
  libssl-dev
)
# The rest of the development set: tests, benchmarks, the ROS bridge, the checks.
dev_packages=(
  # librsvg + cairo rasterize the SVG figures (psoloc render --png; about 100 packages,
  # so not in the demo's set: CMake finds them when a later configure runs)
  librsvg2-dev libcairo2-dev
  # tests and benchmarks; the HTTP port's tests: a WebSocket client, the Prometheus
  # text parser, and a real browser (headless)
  libgtest-dev libgmock-dev libbenchmark-dev openssl
  python3 python3-websocket python3-prometheus-client chromium
  # the ROS 1 bridge (ros/): roscpp, tf2 and the message headers the node builds
  # against; roscore, rosbag play/record and rospy for its system test and
  # ros/scripts/log2bag. Debian packages ROS 1 (not ROS 2). Measured on the dev
  # machine: about 85 s more install time (download + unpack, 148 packages).
  ros-core libroscpp-dev librosbag-dev libtf2-ros-dev libtf2-geometry-msgs-dev
  libsensor-msgs-dev libnav-msgs-dev libgeometry-msgs-dev libstd-srvs-dev
  libdiagnostic-msgs-dev python3-rosbag python3-rospy python3-sensor-msgs
  python3-nav-msgs python3-geometry-msgs python3-tf2-msgs python3-diagnostic-msgs
  python3-std-srvs
  # sanitizers, fuzzing and static checks; lld links the test executables about 4x
  # faster than GNU ld (cmake/Linker.cmake)
  clang libclang-rt-14-dev clang-format clang-tidy lld
)

print=0
packages=("${demo_packages[@]}" "${dev_packages[@]}")
for arg in "$@"; do
  case "$arg" in
    --print) print=1 ;;
    --demo) packages=("${demo_packages[@]}") ;;
    *) echo "install-deps.sh: unknown argument '$arg' (expected --demo or --print)" >&2; exit 2 ;;
  esac
done
if ((print)); then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

sudo=""
if [[ "$(id -u)" != "0" ]]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${packages[@]}"
