#!/usr/bin/env bash
# The whole test suite: set up if needed, then ctest (C++) and pytest (Python).
# Both always run; the exit status is non-zero when either fails.
set -uo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --test || exit 1
status=0
echo "== ctest =="
.venv/bin/ctest --test-dir build/py --output-on-failure -j2 || status=1
echo "== pytest =="
.venv/bin/python -m pytest -q tests/python || status=1
exit $status
