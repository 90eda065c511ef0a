#!/usr/bin/env bash
# Regenerate the type stubs of the C++ module, python/ndacatch/_core.pyi, from the built
# module (after bash scripts/setup.sh, and after every change to bindings/):
#
#   bash scripts/stubs.sh          # writes python/ndacatch/_core.pyi
#   bash scripts/stubs.sh DIR      # writes DIR/ndacatch/_core.pyi instead (the test's check)
#
# tests/python/test_stubs.py fails when the checked-in stubs differ from what this writes.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-python}
py=${PYTHON:-.venv/bin/python}
# --exit-code: a signature the stubs cannot express is an error here, not a silent "...".
# Every enum (ContactModel, ...) is a class of ndacatch._core: that is how default values
# such as <ContactModel.HARD_FINGER: 3> become ndacatch._core.ContactModel.HARD_FINGER.
"$py" -m pybind11_stubgen ndacatch._core --output-dir "$out" --exit-code \
  --enum-class-locations '.+:ndacatch._core' --numpy-array-wrap-with-annotated
