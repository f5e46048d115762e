#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with clang into build-fuzz/ (installing clang and
# libclang-rt-14-dev from Debian's archive if missing) and runs each for a bounded time on a
# copy of its committed seed corpus, so tests/fuzz/corpus/ is never modified.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]    default: 60 s each, every target
#   scripts/fuzz.sh --deadline EPOCH [--min S] [--max S] [TARGET...]
#
# With --deadline (seconds since 1970, as `date +%s` prints), the time left after the build and
# the regression replays is shared evenly between the targets, each getting at least --min
# (default 10) and at most --max (default 60) seconds: CI gives fuzzing what its budget leaves.
# Every committed regression input is replayed first, whatever the time.
#
# Prints libFuzzer's final stats (executions, coverage) per target and exits 1 if any
# target found a crash; the crashing inputs are kept in build-fuzz/fuzz-findings/<target>/.
# Environment: EODBENCH_FUZZ_BUILD_DIR (default build-fuzz), EODBENCH_FUZZ_JOBS (build -j).
set -euo pipefail
cd "$(dirname "$0")/.."

whole_number() { [[ "$2" =~ ^[0-9]+$ ]] && [ "$2" -ge 1 ] || {
  echo "fuzz: $1: expected a whole number of seconds, got '$2'" >&2; exit 2; }; }
seconds=60
deadline=""
min_seconds=10
max_seconds=60
while [ $# -gt 0 ]; do
  case "$1" in
    --deadline) whole_number --deadline "${2:-}"; deadline="$2"; shift 2 ;;
    --min) whole_number --min "${2:-}"; min_seconds="$2"; shift 2 ;;
    --max) whole_number --max "${2:-}"; max_seconds="$2"; shift 2 ;;
    *) break ;;
  esac
done
if [ -z "$deadline" ] && [ $# -gt 0 ]; then
  whole_number SECONDS "$1"
  seconds="$1"
  shift
fi
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario params csv thresholds paper campaign journal rows)
if [ "$min_seconds" -gt "$max_seconds" ]; then
  echo "fuzz: --min $min_seconds is more than --max $max_seconds" >&2
  exit 2
fi

packages=(cmake make clang libclang-rt-14-dev
          libmujoco-dev libeigen3-dev libcli11-dev nlohmann-json3-dev libtinyxml2-dev
          libssl-dev librandom123-dev zlib1g-dev)
build_dir="${EODBENCH_FUZZ_BUILD_DIR:-build-fuzz}"
bash scripts/ensure-packages.sh --name fuzz --log "$build_dir/setup-logs/apt.log" "${packages[@]}"

# RelWithDebInfo without -DNDEBUG: assertions (nlohmann's JSON_ASSERT, Eigen's) stay on, so an
# unchecked access that would be silent undefined behaviour in Release aborts here. Line tables
# only (-g1): what a crash's stack needs.
CC=clang CXX=clang++ cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1" -DEODBENCH_FUZZ=ON \
  -DEODBENCH_BUILD_TESTS=OFF -DEODBENCH_BUILD_BENCHMARKS=OFF >/dev/null
if ! grep -q "^EODBENCH_FUZZ:BOOL=ON" "$build_dir/CMakeCache.txt"; then
  echo "fuzz: the top-level CMakeLists.txt has no EODBENCH_FUZZ option (tests/fuzz/README.md)" >&2
  exit 2
fi
cmake --build "$build_dir" -j"${EODBENCH_FUZZ_JOBS:-$(nproc)}" \
  --target "${targets[@]/%/_fuzzer}"

work="$(mktemp -d "${TMPDIR:-/tmp}/eodbench-fuzz.XXXXXX")"
trap 'rm -rf "$work"' EXIT
findings_root="$(cd "$build_dir" && pwd)/fuzz-findings"
failed=()
found() {  # found TARGET STATUS: records a crash of TARGET, with its inputs and log
  local t=$1 status=$2 findings="$findings_root/$1"
  echo "fuzz: $t FOUND A CRASH (exit $status); inputs in $findings; from the log:"
  grep -E "FINDING|ERROR|SUMMARY|Assertion|runtime error|what\(\)| in eodbench::|Test unit" \
    "$work/$t.log" | head -30 || true
  cp "$work/$t.log" "$findings/log.txt"
  failed+=("$t")
}
for t in "${targets[@]}"; do
  binary="$build_dir/tests/fuzz/${t}_fuzzer"
  corpus="tests/fuzz/corpus/$t"
  if [ ! -x "$binary" ] || [ ! -d "$corpus" ]; then
    echo "fuzz: no target '$t' (expected $binary and $corpus)" >&2
    exit 2
  fi
  findings="$findings_root/$t"
  rm -rf "$findings" && mkdir -p "$findings"
  # Every input that once crashed this target runs once, before any fuzzing.
  regressions=(tests/fuzz/regressions/"$t"/*)
  if [ -e "${regressions[0]}" ]; then
    echo "== $t: ${#regressions[@]} regression inputs"
    status=0
    "$binary" -artifact_prefix="$findings/" "${regressions[@]}" >"$work/$t.log" 2>&1 || status=$?
    [ "$status" -eq 0 ] || found "$t" "$status"
  fi
done
if [ -n "$deadline" ]; then
  left=$((deadline - $(date +%s)))
  seconds=$((left / ${#targets[@]}))
  [ "$seconds" -ge "$min_seconds" ] || seconds=$min_seconds
  [ "$seconds" -le "$max_seconds" ] || seconds=$max_seconds
  echo "fuzz: $left s left before the deadline: $seconds s for each of ${#targets[@]} targets"
fi
for t in "${targets[@]}"; do
  [[ " ${failed[*]} " == *" $t "* ]] && continue
  binary="$build_dir/tests/fuzz/${t}_fuzzer"
  findings="$findings_root/$t"
  cp -r "tests/fuzz/corpus/$t" "$work/$t"
  echo "== $t: ${seconds} s"
  status=0
  # -rss_limit_mb: the readers hold one small document; more is a leak or a blow-up.
  dict=()
  [ -f "tests/fuzz/dict/$t.dict" ] && dict=(-dict="tests/fuzz/dict/$t.dict")
  "$binary" -max_total_time="$seconds" -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 \
    -max_len=8192 "${dict[@]}" -artifact_prefix="$findings/" "$work/$t" \
    >"$work/$t.log" 2>&1 || status=$?
  grep -E "^(#[0-9]+[[:space:]]+DONE|stat::)" "$work/$t.log" || true
  if [ "$status" -ne 0 ] || ls "$findings" | grep -q .; then
    found "$t" "$status"
  else
    rm -rf "$findings"
  fi
done

if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: crashes in ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: no crashes in ${targets[*]}"
