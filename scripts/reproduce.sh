#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs the main job: every experiment with every controller,
# the paper's Tables 4-9 beside ours, into reports/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
./build/bench/eodbench tables --out reports
