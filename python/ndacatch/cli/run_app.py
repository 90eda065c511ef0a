"""`ndacatch-run`: the C++ timing app installed with the package, with the package's own
hand and paper scenario as defaults. All arguments go to apps/ndacatch_run."""

from __future__ import annotations

import os
import sys
from pathlib import Path

from ndacatch import _core
from ndacatch.data import DATA_DIR, NDA_ARM_URDF, NDA_HAND_URDF


def binary() -> Path:
    """Where the package installs apps/ndacatch_run (beside the _core module, in bin/)."""
    return Path(_core.__file__).parent / "bin" / "ndacatch_run"


def main(argv=None) -> int:
    """Run the C++ app with `argv` (default sys.argv[1:]) plus the package's defaults."""
    args = list(sys.argv[1:] if argv is None else argv)
    if "--scenario" not in args:
        args += ["--scenario", str(DATA_DIR / "scenarios" / "paper.toml")]
    if "--urdf" not in args:
        args += ["--urdf", str(NDA_HAND_URDF)]
    if "--arm-urdf" not in args:
        args += ["--arm-urdf", str(NDA_ARM_URDF)]
    exe = binary()
    if not exe.exists():
        print(f"ndacatch-run: the C++ app is not installed ({exe})", file=sys.stderr)
        return 2
    os.execv(str(exe), [str(exe), *args])
    return 0  # not reached


if __name__ == "__main__":
    raise SystemExit(main())
