#!/usr/bin/env bash
# The one Python of eodbench (README.md, "One Python"): $EODBENCH_PYTHON when it is set and not
# empty, else /usr/bin/python3 when it exists (Debian's, which has the packages scripts/setup.sh
# installs: python3-pandas, python3-matplotlib, ...), else python3 on PATH. The eodbench verbs
# that start Python (sweep and merge, for the figures) and the tests follow the same rule.
#
#   source scripts/python.sh       # sets and exports EODBENCH_PYTHON; then "$EODBENCH_PYTHON" x.py
#   bash scripts/python.sh ARG...  # runs that Python with ARG...
if [ -z "${EODBENCH_PYTHON:-}" ]; then
  if [ -x /usr/bin/python3 ]; then EODBENCH_PYTHON=/usr/bin/python3; else EODBENCH_PYTHON=python3; fi
fi
export EODBENCH_PYTHON
if [ "${BASH_SOURCE[0]}" = "$0" ]; then exec "$EODBENCH_PYTHON" "$@"; fi
