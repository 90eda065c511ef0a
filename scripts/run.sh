#!/usr/bin/env bash
# The main job on its built-in default: set up if needed, then `ndacatch catch`:
# one throw of the seed's set-up (python/ndacatch/data/scenarios/paper.toml),
# a printed summary, and the pictures and trial.json in out/catch.
# Extra arguments go to the command (e.g. --seed 3 --out DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/ndacatch catch "$@"
