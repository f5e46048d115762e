#!/usr/bin/env bash
# scripts/campaign_figures.py on a made-up runs.csv: a box only where a set has 10 values or
# more (else its points alone), the paired differences per pair with summary.json's interval,
# every pair on the default metrics without a summary.json, the same bytes twice, and a
# malformed summary.json is exit 2 naming it, nothing written.
set -euo pipefail
source scripts/python.sh   # EODBENCH_PYTHON, the one Python (README.md, "One Python")
script=scripts/campaign_figures.py
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# Controllers a and c finish all 12 samples; b finishes 3 (the others diverged).
"$EODBENCH_PYTHON" - "$dir/runs.csv" <<'EOF'
import csv, sys
metrics = ["rmse", "iae", "settling_time", "steady_rmse", "limit_cycle"]
header = ["run", "sample", "scenario", "controller", "status", "failed"] + [
    f"{m}_q{j}" for m in metrics for j in (1, 2, 3)]
with open(sys.argv[1], "w", newline="") as f:
    out = csv.writer(f)
    out.writerow(header)
    run = 0
    for sample in range(12):
        for k, controller in enumerate(("a", "b", "c")):
            ok = controller != "b" or sample < 3
            values = [("%.3f" % (1 + 0.1 * sample + k + 0.01 * j * (i + 1)) if ok else "")
                      for i, _ in enumerate(metrics) for j in (1, 2, 3)]
            out.writerow([run, sample, "s", controller, "ok" if ok else "diverged", 0] + values)
            run += 1
EOF
cat > "$dir/summary.json" <<'EOF'
{"pairs": [{"scenario": "s", "a": "a", "b": "b", "paired": [
  {"metric": "iae", "unit": "deg·s", "score": true, "n": 3, "mean_diff": -3.0,
   "ci_low": -3.2, "ci_high": -2.8}]},
 {"scenario": "s", "a": "a", "b": "c", "paired": [
  {"metric": "iae", "unit": "deg·s", "score": true, "n": 12, "mean_diff": -6.0,
   "ci_low": -6.1, "ci_high": -5.9}]}]}
EOF

"$EODBENCH_PYTHON" "$script" --runs "$dir/runs.csv" --out "$dir/a" --formats png,svg
"$EODBENCH_PYTHON" "$script" --runs "$dir/runs.csv" --out "$dir/b" --formats png
for f in s-boxes.png s-ecdf.png; do
  [ -s "$dir/a/$f" ] || fail "$f not written"
  cmp -s "$dir/a/$f" "$dir/b/$f" || fail "$f differs between two runs"
done
svg=$(cat "$dir/a/s-boxes.svg")
has() { case "$svg" in *"id=\"$1\""*) ;; *) fail "no $1 in s-boxes.svg" ;; esac; }
lacks() { case "$svg" in *"id=\"$1\""*) fail "$1 in s-boxes.svg" ;; *) ;; esac; }
has box-score-a; has points-score-a; has box-score-c
lacks box-score-b; has points-score-b                       # 3 values: the points alone
lacks box-paired-iae-a-b; has points-paired-iae-a-b          # 3 pairs
has box-paired-iae-a-c; has points-paired-iae-a-c            # 12 pairs
has ci-iae-a-b; has ci-iae-a-c
lacks points-paired-rmse-a-b                                # summary.json compares iae only

# Without a summary.json: every pair of controllers, the score and rmse, steady_rmse,
# limit_cycle, no intervals.
rm "$dir/summary.json"
"$EODBENCH_PYTHON" "$script" --runs "$dir/runs.csv" --out "$dir/c" --formats svg
svg=$(cat "$dir/c/s-boxes.svg")
for pair in a-b a-c b-c; do
  for metric in iae rmse steady_rmse limit_cycle; do has "points-paired-$metric-$pair"; done
done
lacks ci-iae-a-b

echo '{"pairs": [' > "$dir/bad.json"
set +e
message=$("$EODBENCH_PYTHON" "$script" --runs "$dir/runs.csv" --out "$dir/d" --summary "$dir/bad.json" 2>&1)
status=$?
set -e
[ "$status" -eq 2 ] || fail "malformed summary: exit $status, expected 2"
case "$message" in *"bad.json"*) ;; *) fail "message does not name the file: $message" ;; esac
[ ! -e "$dir/d" ] || fail "malformed summary wrote $dir/d"
echo "campaign_figures: ok"
