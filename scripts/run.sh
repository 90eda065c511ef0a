#!/usr/bin/env bash
# The main job on its built-in default: set up if needed, then `ndacatch analyze`
# on seed 001's two-finger example. Extra arguments go to the command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
exec .venv/bin/ndacatch analyze "$@"
