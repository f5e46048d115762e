#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs the main job: every experiment (the paper's three on the
# ideal plant and on the real-arm profile, and the precision suite) with every controller, the
# paper's Tables 4-9 beside ours and the paper's figures, into reports/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
B=./build/bench/eodbench
traces=build/traces   # about 100 MB of CSV: kept out of the repository
# The real-arm profile against the paper: fit, profiles, out-of-sample cells and claims into
# reports/identification.json and reports/real-arm.md (a few minutes). It reads the scenarios and
# never rewrites them: `identify --write-scenarios` did that once, and the fitted values are committed.
$B identify --out reports
$B tables --out reports --traces "$traces"
# The paper's figures for its three experiments, on the ideal plant and on the real-arm profile.
/usr/bin/python3 scripts/figures.py --traces "$traces" --tables reports/tables.json --out reports/figures \
  --experiments exp1,exp2,exp3,real-arm-exp1,real-arm-exp2,real-arm-exp3
/usr/bin/python3 scripts/settling_readings.py --traces "$traces" --paper reports/paper.json \
  --out reports/settling-readings.md
# Fig. 19: the arm at successive instants of exp3's third step (q3 from 80 to 110 deg at t = 10 s).
$B render --scenario scenarios/exp3.json --controller abftsmc,rcsmc,pid \
  --sequence 10,10.5,11,11.5,12,13 --out reports/figures
echo "reproduce: reports/tables.md, reports/real-arm.md and reports/figures/ are up to date"
