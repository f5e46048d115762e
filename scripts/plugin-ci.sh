#!/usr/bin/env bash
# CI stage: eodbench as a user without a fork gets it. Installs the built tree into a temporary
# prefix, builds examples/my_controller out of tree against that install (find_package), and
# from a folder outside the source tree, with the installed binary and data only: runs the
# conformance checks on the plugin, a table that includes it, and the regression gate on it
# (listed without thresholds; --require-all fails; --merge adds its bounds; then it passes).
#
#   bash scripts/plugin-ci.sh [BUILD_DIR]     (default: build, as scripts/setup.sh makes it)
#
# Exits non-zero on the first failure, saying which step. Removes its temporary folder.
set -euo pipefail
source_dir="$(cd "$(dirname "$0")/.." && pwd)"
source "$source_dir/scripts/python.sh"   # EODBENCH_PYTHON, the one Python (README.md, "One Python")
build_dir="$(cd "${1:-$source_dir/build}" && pwd)"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
prefix="$scratch/prefix"
start=$(date +%s.%N)

step() { echo "plugin-ci: $*"; }
fail() { echo "plugin-ci: FAILED: $*" >&2; exit 1; }

step "build and install into a temporary prefix"
cmake --build "$build_dir" -j"$(nproc)" --target eodbench controllers conformance >"$scratch/build.log" 2>&1 ||
  { tail -n 40 "$scratch/build.log" >&2; fail "building eodbench in $build_dir"; }
cmake --install "$build_dir" --prefix "$prefix" >"$scratch/install.log" 2>&1 ||
  { tail -n 40 "$scratch/install.log" >&2; fail "cmake --install"; }
eodbench="$prefix/bin/eodbench"
data="$prefix/share/eodbench"
for f in "$eodbench" "$data/models/eod3.xml" "$data/scenarios/exp1.json" "$data/reports/paper.json" \
         "$prefix/lib/cmake/eodbench/eodbenchConfig.cmake" \
         "$prefix/lib/cmake/eodbench/eodbenchConfigVersion.cmake"; do
  [ -e "$f" ] || fail "the install lacks ${f#"$prefix"/}"
done

step "build examples/my_controller out of tree against the install"
cp -r "$source_dir/examples/my_controller" "$scratch/my_controller"
(cd "$scratch/my_controller" &&
 cmake -S . -B build -DCMAKE_PREFIX_PATH="$prefix" >"$scratch/example.log" 2>&1 &&
 cmake --build build -j"$(nproc)" >>"$scratch/example.log" 2>&1) ||
  { tail -n 40 "$scratch/example.log" >&2; fail "building the example against the installed package"; }
plugin="$scratch/my_controller/build/libmy_controller.so"
[ -f "$plugin" ] || fail "the example built no $plugin"

# Everything from here runs outside the source tree, with the installed binary, which looks for
# its data in <prefix>/share/eodbench before anywhere else (bench/io/data_files.h).
work="$scratch/work"
mkdir -p "$work"
cd "$work"
e() { "$eodbench" --plugin "$plugin" "$@"; }

step "conform"
e conform >"$scratch/conform.txt" || { cat "$scratch/conform.txt" >&2; fail "eodbench conform"; }
grep -q "| smc | allocation | pass |" "$scratch/conform.txt" || fail "conform did not check smc"

step "tables with smc beside pid"
# A copy of exp1 without "model" and outside any scenarios/ folder: the arm comes from the
# installed data folder.
"$EODBENCH_PYTHON" -c "import json,sys; d=json.load(open(sys.argv[1])); d.pop('model'); json.dump(d, open(sys.argv[2],'w'))" \
  "$data/scenarios/exp1.json" "$work/exp1.json"
e tables --controllers pid smc --scenarios "$work/exp1.json" --out "$work/results" >"$scratch/tables.txt" ||
  { cat "$scratch/tables.txt" >&2; fail "eodbench tables"; }
grep -q "| smc |" "$work/results/tables.md" || fail "tables.md has no smc row"

step "the regression gate sees smc"
e thresholds --controllers pid --results results/tables.json --out thresholds.json >/dev/null ||
  fail "eodbench thresholds"
e check --thresholds thresholds.json --results results/tables.json | grep -q "exp1 smc" ||
  fail "check did not list smc as a run without thresholds"
if e check --thresholds thresholds.json --results results/tables.json --require-all >/dev/null 2>&1; then
  fail "check --require-all passed with smc unthresholded"
fi
e thresholds --controllers smc --merge --results results/tables.json --out thresholds.json >/dev/null ||
  fail "eodbench thresholds --merge"
e check --thresholds thresholds.json --results results/tables.json --require-all >/dev/null ||
  fail "check --require-all after --merge"

size=$(du -sh "$prefix" | cut -f1)
seconds=$(echo "$(date +%s.%N) - $start" | bc)
printf 'plugin-ci: passed in %.1f s (install %s)\n' "$seconds" "$size"
