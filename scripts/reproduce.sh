#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs the main job: every experiment (the paper's three on the
# ideal plant and on the real-arm profile, and the precision suite) with every controller, the
# paper's Tables 4-9 beside ours and the paper's figures, into reports/; and two small
# robustness campaigns (scripts/robustness.sh: campaigns/real-arm.json and real-arm-prior.json,
# 120 runs each, about a minute on 2 cores) into reports/robustness.md, robustness-prior.md and
# reports/figures/robustness-*.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
source scripts/python.sh   # EODBENCH_PYTHON, the one Python (README.md, "One Python")
B=./build/bench/eodbench
traces=build/traces   # about 100 MB of CSV: kept out of the repository
# The real-arm profile against the paper: fit, profiles, out-of-sample cells and claims into
# reports/identification.json and reports/real-arm.md (a few minutes). It reads the scenarios and
# never rewrites them: `identify --write-scenarios` did that once, and the fitted values are committed.
$B identify --out reports
"$EODBENCH_PYTHON" scripts/identification_figures.py --identification reports/identification.json \
  --out reports/figures
$B tables --out reports --traces "$traces"
# The paper's figures for its three experiments, on the ideal plant and on the real-arm profile,
# and beside them the steady state and the errors zoomed past the slews (scripts/figures.py).
"$EODBENCH_PYTHON" scripts/figures.py --traces "$traces" --tables reports/tables.json --out reports/figures \
  --experiments exp1,exp2,exp3,real-arm-exp1,real-arm-exp2,real-arm-exp3
# The precision suite: each scenario's steady state and zoomed errors, and the suite's bars.
"$EODBENCH_PYTHON" scripts/figures.py --traces "$traces" --tables reports/tables.json --out reports/figures \
  --experiments precision-small-steps,precision-slow-tracking,precision-knocks,precision-grab \
  --figures errors-zoom,steady,precision-suite
"$EODBENCH_PYTHON" scripts/settling_readings.py --traces "$traces" --paper reports/paper.json \
  --out reports/settling-readings.md
# Fig. 19, where the arms differ: during exp3's third step (to (85, 115, 110) deg at t = 10 s) every
# controller slews at the motors' full speed, alike, so the picture is of the instant after the
# slew where their joint angles differ most (scripts/sequence_instant.py), the camera close on
# the payload at that step's target (the tool at (0.024, 0.270, 0.407) m by models/eod3.xml's
# links), looking across the arm's plane; the caption gives the tool's distance from its reference.
instant=$("$EODBENCH_PYTHON" scripts/sequence_instant.py --traces "$traces" --experiment exp3 \
  --controllers abftsmc,rcsmc,pid --window 10,15)
$B render --scenario scenarios/exp3.json --controller abftsmc,rcsmc,pid --sequence "$instant" \
  --camera 175,-5,0.25,0.024,0.27,0.407 --out reports/figures
# Each real-arm effect alone, at both ends of its plausible range: reports/sensitivity.md and .json.
$B sensitivity --out reports
# The real arm's imperfections drawn across their plausible ranges (campaigns/README.md). A
# fresh folder each time: a folder is bound to the campaign's hash, which includes the
# eodbench version.
bash scripts/robustness.sh reports build/campaigns
echo "reproduce: reports/tables.md, real-arm.md, sensitivity.md, robustness.md, robustness-prior.md and figures/ are up to date"
