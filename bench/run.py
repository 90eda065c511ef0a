"""Benchmarks of ndacatch, run from the source tree after `bash scripts/setup.sh`:

    .venv/bin/python bench/run.py                        # the grasp math (C++, binding, numpy/SciPy)
    .venv/bin/python bench/run.py --suite sim --quick    # one tick against pybullet + OpenCV
    .venv/bin/python bench/run.py --suite all --out docs/benchmarks.md   # ~30 min

Suites: grasp (bench_grasp), sim (bench_compare, bench_pybullet, bench_mujoco), campaign and memory
(bench_campaign), all. The C++ side of the grasp suite is build/py/ndacatch_bench_core; the
pybullet side of sim needs the bench extra (`.venv/bin/pip install pybullet opencv-python-headless`). Figures, not
pass/fail; the long-run memory test is bench/reliability.py.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def build_parser() -> argparse.ArgumentParser:
    """The options of bench/run.py."""
    p = argparse.ArgumentParser(prog="python bench/run.py",
                                description="benchmarks: the grasp math against numpy/SciPy (default), the "
                                            "simulation against pybullet + OpenCV, campaign throughput, memory")
    p.add_argument("--suite", choices=["grasp", "sim", "campaign", "memory", "all"], default="grasp",
                   help="what to measure (default grasp; the pybullet side of sim needs the bench extra: "
                        ".venv/bin/pip install pybullet opencv-python-headless)")
    p.add_argument("--out", help="write the tables to this .md file and the figures to the .json next to it")
    p.add_argument("--quick", action="store_true", help="a smoke run: campaigns up to 100 trials, one short "
                                                        "pybullet trial, fewer grasp calls")
    p.add_argument("--max-trials", type=int, default=10000,
                   help="largest campaign of the 1e2, 1e3, 1e4 series (default 10000)")
    p.add_argument("--sim-trials", type=int, default=3, help="throws timed on each side by the sim suite (default 3)")
    p.add_argument("--repeat", type=int, default=20000, help="calls per grasp-math timing (default 20000)")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    return p


def main(argv=None) -> int:
    """Run the chosen suite; 2 (with the reason on stderr) for bad arguments."""
    here = str(Path(__file__).resolve().parent)
    if here not in sys.path:  # the sibling bench modules, also when run.py is imported
        sys.path.insert(0, here)
    args = build_parser().parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)  # quoted in the report
    try:
        for name in ("repeat", "max_trials", "sim_trials"):
            if getattr(args, name) < 1:
                raise ValueError(f"--{name.replace('_', '-')} must be >= 1, got {getattr(args, name)}")
        if args.out and Path(args.out).suffix != ".md":
            raise ValueError(f"--out: give a .md file (the JSON goes next to it), got {args.out}")
        if args.suite == "grasp" and not args.out:
            import bench_grasp  # noqa: PLC0415

            return bench_grasp.main(args)
        import bench_compare  # noqa: PLC0415

        return bench_compare.main(args)
    except (ValueError, TypeError) as err:
        print(f"bench/run.py: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
