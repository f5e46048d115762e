#!/usr/bin/env bash
# scripts/identification_figures.py: draws the committed identification's profiles, the same
# bytes twice; a malformed identification.json is exit 2 naming the field, nothing written.
set -euo pipefail
source scripts/python.sh   # EODBENCH_PYTHON, the one Python (README.md, "One Python")
script=scripts/identification_figures.py
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

"$EODBENCH_PYTHON" "$script" --identification reports/identification.json --out "$dir/a" >/dev/null
"$EODBENCH_PYTHON" "$script" --identification reports/identification.json --out "$dir/b" >/dev/null
for f in identification-profiles.png identification-profiles.svg; do
  [ -s "$dir/a/$f" ] || fail "$f not written"
  cmp -s "$dir/a/$f" "$dir/b/$f" || fail "$f differs between two runs"
done

echo '{"fit": {"values": {"drag_nm": 10}}, "profiles": [{"key": "drag_nm", "values": [1, 2], "objective": [3]}]}' > "$dir/bad.json"
set +e
message=$("$EODBENCH_PYTHON" "$script" --identification "$dir/bad.json" --out "$dir/c" 2>&1)
status=$?
set -e
[ "$status" -eq 2 ] || fail "malformed input: exit $status, expected 2"
case "$message" in *"bad.json: profiles[0]"*) ;; *) fail "message does not name the field: $message" ;; esac
[ ! -e "$dir/c" ] || fail "malformed input wrote $dir/c"
echo "identification_figures: ok"
