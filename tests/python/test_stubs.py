"""The checked-in type stubs of the C++ module (python/ndacatch/_core.pyi) match the bindings."""

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
STUBS = ROOT / "python" / "ndacatch" / "_core.pyi"


def test_the_checked_in_stubs_are_current(tmp_path):
    run = subprocess.run(["bash", str(ROOT / "scripts" / "stubs.sh"), str(tmp_path)], capture_output=True, text=True,
                         env=dict(os.environ, PYTHON=sys.executable))
    assert run.returncode == 0, f"scripts/stubs.sh failed:\n{run.stdout}\n{run.stderr}"
    fresh = (tmp_path / "ndacatch" / "_core.pyi").read_text()
    assert fresh == STUBS.read_text(), (
        "python/ndacatch/_core.pyi differs from the bindings: run `bash scripts/stubs.sh` and commit the result")


def test_the_package_says_it_is_typed():
    assert (ROOT / "python" / "ndacatch" / "py.typed").is_file()
