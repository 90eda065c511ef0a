#!/usr/bin/env bash
# Everything a new Debian 12 machine needs, idempotent: the Debian packages,
# a virtual environment in .venv, and the build (C++ core, Python module,
# GoogleTest suite) in build/py. Re-running it rebuilds only what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

want=()
while read -r pkg; do
  [[ -z "$pkg" || "$pkg" == \#* ]] && continue
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || want+=("$pkg")
done < scripts/debian-packages.txt
# A Python without venv/ensurepip or its headers (Debian's own python3) needs these too.
python3 -c 'import ensurepip, venv' 2>/dev/null || want+=(python3-venv)
python3 -c 'import os, sysconfig; assert os.path.exists(os.path.join(sysconfig.get_paths()["include"], "Python.h"))' \
  2>/dev/null || want+=(python3-dev)
if ((${#want[@]})); then
  echo "setup: installing Debian packages: ${want[*]}"
  sudo=""; [[ $(id -u) -eq 0 ]] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${want[@]}" >/dev/null
fi

if [[ ! -x .venv/bin/python ]]; then
  echo "setup: creating .venv"
  python3 -m venv .venv
fi
py=.venv/bin/python
$py -m pip install -q --disable-pip-version-check --upgrade pip
# Build requirements live in the venv so rebuilds are incremental (no isolated
# build env); pybind11 comes from PyPI, never Debian's older copy.
$py -m pip install -q --disable-pip-version-check "scikit-build-core>=0.10" "pybind11>=3.0" "cmake>=3.20" ninja
echo "setup: building (C++ core, Python module, tests) in build/py"
$py -m pip install -q --disable-pip-version-check --no-build-isolation -e ".[test]" \
  -C build-dir=build/py -C cmake.define.NDACATCH_BUILD_TESTS=ON
echo "setup: done"
