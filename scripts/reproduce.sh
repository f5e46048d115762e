#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs the main job: every experiment with every controller.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
for s in exp1 exp2 exp3; do
  for c in $(./build/bench/eodbench list-controllers 2>/dev/null || echo ""); do
    ./build/bench/eodbench run --scenario "scenarios/$s.json" --controller "$c" --out reports/runs
  done
done
