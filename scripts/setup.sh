#!/usr/bin/env bash
# Installs what eodbench needs from Debian 12's archive (only what is missing), then
# configures and builds it into build/ (Release). Safe to run again.
#
#   scripts/setup.sh [--tests] [--benchmarks] [--build-dir DIR] [--no-cache] [-- CMAKE_ARG...]
#
# By default it builds what the main job runs and what `cmake --install` installs: the
# eodbench binary and the libraries plugins link (controllers, conformance); the Python reader
# (python/eodbench) needs no build, only Debian's python3-pandas, which it installs. --tests also
# builds every test binary and the test plugins (scripts/test.sh passes it); --benchmarks
# configures the Google Benchmark targets (tests/benchmarks/) and builds everything. --build-dir (default build, or
# EODBENCH_BUILD_DIR) chooses the folder; arguments after -- (or EODBENCH_CMAKE_ARGS) go to
# cmake, and a -DCMAKE_BUILD_TYPE there replaces Release. Debian's ccache is installed and used
# as the compiler launcher (one cache for every build on the machine); --no-cache builds
# without it.
#
# One line per stage; the full output of apt-get, cmake and the compiler goes to
# <build dir>/setup-logs/{apt,configure,build}.log, and the end of the failing stage's log is
# shown only if it fails.
set -euo pipefail
cd "$(dirname "$0")/.."

tests=0
benchmarks=0
cache=1
build_dir="${EODBENCH_BUILD_DIR:-build}"
read -r -a extra <<<"${EODBENCH_CMAKE_ARGS:-}"
while [ $# -gt 0 ]; do
  case "$1" in
    --tests) tests=1; shift ;;
    --benchmarks) benchmarks=1; shift ;;
    --no-cache) cache=0; shift ;;
    --build-dir)
      [ $# -ge 2 ] || { echo "setup: --build-dir needs a folder" >&2; exit 2; }
      build_dir="$2"; shift 2 ;;
    --) shift; extra+=("$@"); break ;;
    *)
      echo "setup: unknown argument '$1' (expected --tests, --benchmarks, --build-dir DIR," \
           "--no-cache or -- CMAKE_ARG...)" >&2
      exit 2 ;;
  esac
done

packages=(
  cmake g++ make pkg-config bc
  libmujoco-dev libmujoco-samples libqhull-dev
  libeigen3-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libosmesa6-dev liblodepng-dev libdeflate-dev libvalijson-dev zlib1g-dev libssl-dev
  librandom123-dev libtinyxml2-dev
  python3-matplotlib python3-pandas
)
if [ "$cache" -eq 1 ]; then packages+=(ccache); fi
# The tests check the paired statistics against scipy's (tests/bench/campaign/paired_scipy_test.py)
# and the Python reader (python/eodbench, on python3-pandas) under pytest (tests/python/).
if [ "$tests" -eq 1 ] || [ "$benchmarks" -eq 1 ]; then packages+=(python3-scipy python3-pytest); fi
logs="$build_dir/setup-logs"
bash scripts/ensure-packages.sh --name setup --log "$logs/apt.log" "${packages[@]}"

# Runs "$@" with its output in $logs/$1.log (after the first word); on failure shows the end.
stage() {
  local log="$logs/$1.log"
  shift
  mkdir -p "$logs"
  if ! "$@" >"$log" 2>&1 </dev/null; then
    echo "setup: failed; the end of $log:" >&2
    tail -n 40 "$log" >&2
    exit 1
  fi
}

build_type=Release
for argument in "${extra[@]}"; do
  case "$argument" in -DCMAKE_BUILD_TYPE=*) build_type="${argument#-DCMAKE_BUILD_TYPE=}" ;; esac
done
on_off() { if [ "$1" -eq 1 ]; then echo ON; else echo OFF; fi; }
options=(-DEODBENCH_BUILD_BENCHMARKS="$(on_off "$benchmarks")" -DEODBENCH_CCACHE="$(on_off "$cache")")
echo "setup: configuring ($build_type${extra[*]:+; ${extra[*]}}) into $build_dir/"
stage configure cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${options[@]}" "${extra[@]}"
# What to build: the binary and the installed libraries, or (--tests, --benchmarks) everything.
targets=(--target eodbench controllers conformance)
what="eodbench"
if [ "$tests" -eq 1 ] || [ "$benchmarks" -eq 1 ]; then
  targets=()
  what="everything (eodbench, the tests$([ "$benchmarks" -eq 0 ] || echo " and the benchmarks"))"
fi
echo "setup: building $what with $(nproc) jobs…"
start=$(date +%s)
stage build cmake --build "$build_dir" -j"$(nproc)" "${targets[@]}"
echo "setup: done in $(( $(date +%s) - start )) s ($build_dir/bench/eodbench)"
