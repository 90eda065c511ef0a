"""Print pyproject.toml's requirements, one per line, for scripts/setup.sh.

  python3 scripts/requirements.py build        # [build-system].requires
  python3 scripts/requirements.py run          # [project].dependencies
  python3 scripts/requirements.py run test     # ... plus the named extras

setup.sh installs these with pip's build isolation (so a dependency that ships
only an sdist builds with its own declared backend) and then the project itself
without isolation (so rebuilds are incremental); pyproject.toml stays the one
list of requirements.
"""

import sys
import tomllib
from pathlib import Path

PYPROJECT = Path(__file__).resolve().parent.parent / "pyproject.toml"


def requirements(kind: str, extras: list[str]) -> list[str]:
    """The build requirements (kind "build") or the dependencies plus the named extras ("run")."""
    data = tomllib.loads(PYPROJECT.read_text())
    if kind == "build":
        return list(data["build-system"]["requires"])
    if kind != "run":
        raise SystemExit(f"requirements.py: unknown kind {kind!r} (build or run)")
    found = list(data["project"]["dependencies"])
    optional = data["project"].get("optional-dependencies", {})
    for extra in extras:
        if extra not in optional:
            raise SystemExit(f"requirements.py: no extra {extra!r} in pyproject.toml "
                             f"(have: {', '.join(sorted(optional))})")
        found += optional[extra]
    return found


if __name__ == "__main__":
    if len(sys.argv) < 2:
        raise SystemExit(__doc__)
    print("\n".join(requirements(sys.argv[1], sys.argv[2:])))
