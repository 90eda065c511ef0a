#!/usr/bin/env bash
# Everything a new Debian 12 machine needs, idempotent: the Debian packages,
# a virtual environment in .venv, and the build in build/py.
#
#   bash scripts/setup.sh          # what the main job needs (scripts/run.sh)
#   bash scripts/setup.sh --test   # plus the test suite: GoogleTest, the test extra
#
# Re-running it rebuilds only what changed. Once build/py holds the C++ tests
# they stay built, so alternating run.sh and test.sh never rebuilds them.
set -euo pipefail
cd "$(dirname "$0")/.."

test_suite=0
for arg in "$@"; do
  case "$arg" in
    --test) test_suite=1 ;;
    *) echo "setup.sh: unknown argument '$arg' (known: --test)" >&2; exit 2 ;;
  esac
done

# --- Debian packages --------------------------------------------------------
lists=(scripts/debian-packages.txt)
((test_suite)) && lists+=(scripts/debian-packages-test.txt)
missing() {  # the listed packages that are not installed
  local pkg
  for pkg in "$@"; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || echo "$pkg"
  done
}
mapfile -t listed < <(grep -hv '^[[:space:]]*\(#\|$\)' "${lists[@]}")
mapfile -t want < <(missing "${listed[@]}")
# A Python without venv/ensurepip or its headers (Debian's own python3) needs these too.
python3 -c 'import ensurepip, venv' 2>/dev/null || want+=(python3-venv)
python3 -c 'import os, sysconfig; assert os.path.exists(os.path.join(sysconfig.get_paths()["include"], "Python.h"))' \
  2>/dev/null || want+=(python3-dev)
if ((${#want[@]})); then
  echo "setup: installing Debian packages: ${want[*]}"
  sudo=""; [[ $(id -u) -eq 0 ]] || sudo="sudo"
  $sudo apt-get update -qq || echo "setup: apt-get update failed; trying the package lists this machine has" >&2
  apt_install() { DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "$@" >/dev/null; }
  # One unknown package fails the whole batch: then try each, so the message names only the culprits.
  apt_install "${want[@]}" || for pkg in "${want[@]}"; do apt_install "$pkg" || true; done
  mapfile -t still < <(missing "${want[@]}")
  if ((${#still[@]})); then
    echo "setup: these Debian packages could not be installed: ${still[*]}" >&2
    echo "setup: install them as root (apt-get update && apt-get install ${still[*]}) and re-run" >&2
    exit 1
  fi
fi

# --- Python environment -----------------------------------------------------
if [[ ! -x .venv/bin/python ]]; then
  echo "setup: creating .venv"
  python3 -m venv .venv
fi
py=.venv/bin/python
pip=("$py" -m pip install -q --disable-pip-version-check)
"${pip[@]}" --upgrade pip
# The project is built without isolation so that rebuilds are incremental; its
# build requirements (pyproject.toml's, plus CMake and Ninja from PyPI, never
# Debian's older pybind11) live in the venv. Dependencies are installed with
# isolation first: one that ships only an sdist then builds with the backend it
# declares, not with the venv's old setuptools.
extras=(); ((test_suite)) && extras+=(test)
# Not `mapfile < <(...)`: a failure inside a process substitution would pass unseen.
reqs=$("$py" scripts/requirements.py build) || exit 1
mapfile -t build_reqs <<<"$reqs"
reqs=$("$py" scripts/requirements.py run "${extras[@]}") || exit 1
mapfile -t run_reqs <<<"$reqs"
echo "setup: installing Python packages${extras:+ (with the ${extras[*]} extra)}"
"${pip[@]}" "${build_reqs[@]}" "cmake>=3.20" ninja "${run_reqs[@]}"

# --- build ------------------------------------------------------------------
build_tests=OFF
if ((test_suite)) || grep -qs '^NDACATCH_BUILD_TESTS:BOOL=ON' build/py/CMakeCache.txt; then
  build_tests=ON
fi
echo "setup: building in build/py (C++ core, Python module$([[ $build_tests == ON ]] && echo ', C++ tests'))"
"${pip[@]}" --no-build-isolation --no-deps -e . \
  -C build-dir=build/py -C cmake.define.NDACATCH_BUILD_TESTS=$build_tests
echo "setup: done"
