#!/usr/bin/env bash
# Sets up (scripts/setup.sh --tests: eodbench and every test binary) and runs the whole test
# suite. For the quick loop while developing, skip the tests labelled slow (README.md, "Tests"):
#   ctest --test-dir build -LE slow -j"$(nproc)"
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --tests
ctest --test-dir "${EODBENCH_BUILD_DIR:-build}" --output-on-failure -j"$(nproc)"
