#!/usr/bin/env bash
# scripts/sequence_instant.py on made-up traces: the instant where the controllers' joint angles
# differ most among the rows where each is within 1 deg of its reference (a larger difference
# during a shared lag does not count), inside the window; bad input is exit 2 naming it.
set -euo pipefail
source scripts/python.sh   # EODBENCH_PYTHON, the one Python (README.md, "One Python")
script=scripts/sequence_instant.py
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# a sits on its reference; b lags 3 deg (both far off) up to t = 0.5 with a 2 deg difference
# from a there, then differs from a by a bump of 0.8 deg on q2 peaking at t = 1.2 s.
"$EODBENCH_PYTHON" - "$dir" <<'EOF'
import math, sys
folder = sys.argv[1]
header = "t,qd1,qd2,qd3,q1,q2,q3,u1,u2,u3\n"
for name in ("a", "b"):
    with open(f"{folder}/x-{name}.csv", "w") as f:
        f.write(header)
        for k in range(201):
            t = k / 100
            qd = [100.0, 130.0, 100.0]
            q = list(qd)
            if t < 0.5:
                q = [v - 3.0 for v in qd]  # both lag
                if name == "b":
                    q[0] -= 2.0
            elif name == "b":
                q[1] -= 0.8 * math.exp(-((t - 1.2) / 0.1) ** 2)
            f.write(",".join(f"{v:g}" for v in [t] + qd + q + [0, 0, 0]) + "\n")
EOF
run() { "$EODBENCH_PYTHON" "$script" --traces "$dir" --experiment x --controllers a,b "$@"; }
[ "$(run --window 0,2)" = "1.200" ] || fail "expected 1.200, got $(run --window 0,2)"
[ "$(run --window 0,1)" = "0.990" ] || fail "window 0,1: expected 0.990, got $(run --window 0,1)"

expect_refusal() {  # expect_refusal TEXT ARGS...: exit 2 with TEXT in the message
  local text=$1; shift
  set +e
  message=$("$EODBENCH_PYTHON" "$script" --traces "$dir" --experiment x "$@" 2>&1)
  status=$?
  set -e
  [ "$status" -eq 2 ] || fail "$*: exit $status, expected 2"
  case "$message" in *"$text"*) ;; *) fail "$*: message does not name $text: $message" ;; esac
}
expect_refusal "x-nope.csv" --controllers a,nope --window 0,2
expect_refusal "--window" --controllers a,b --window 2,1
expect_refusal "--controllers" --controllers a --window 0,2
expect_refusal "within 1 deg" --controllers a,b --window 0,0.4
head -n 100 "$dir/x-b.csv" > "$dir/x-short.csv"
expect_refusal "time column" --controllers a,short --window 0,2
echo "sequence_instant: ok"
