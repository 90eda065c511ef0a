"""`ndacatch bench`: per-call timings of the grasp math in C++, through the Python binding,
and for the plain numpy/SciPy implementation of the same formulas, in one run.

The grasp is the one of bench/bench_grasp.cpp: three hard contacts 120 degrees apart on a
31 mm ball, G 6 x 9, J 9 x 9. Figures, not pass/fail: they vary with the machine.
"""

from __future__ import annotations

import json
import subprocess
import timeit
from pathlib import Path

import numpy as np

import ndacatch as nc
from ndacatch import _core
from ndacatch import numpy_reference as ref


def bench_grasp() -> tuple[np.ndarray, np.ndarray]:
    """The benchmark grasp (identical to bench/bench_grasp.cpp)."""
    a = 2 * np.pi * np.arange(3) / 3
    P = np.column_stack([np.zeros(3), 0.031 * np.cos(a), 0.031 * np.sin(a)])
    N = -P / np.linalg.norm(P, axis=1, keepdims=True)
    fingers = [np.array([[0.05, 0.02 * i, 0.01], [-0.03, 0.04, 0.02], [0.01, -0.02, 0.03 + 0.01 * i]])
               for i in range(3)]
    return nc.grasp_matrix(P, N, nc.ContactModel.HARD_FINGER, (0, 0, 0)), nc.hand_jacobian(fingers)


def median_us(fn, number: int, repeat: int = 15) -> float:
    return float(np.median(timeit.repeat(fn, number=number, repeat=repeat)) / number * 1e6)


def cpp_binary() -> Path | None:
    exe = Path(_core.__file__).parent / "bin" / "ndacatch_bench_grasp"
    return exe if exe.exists() else None


def run(calls: int = 20000) -> dict:
    G, J = bench_grasp()
    out: dict = {"grasp": "3 hard contacts, G 6x9, J 9x9"}
    exe = cpp_binary()
    if exe is not None:
        cpp = json.loads(subprocess.run([str(exe), str(calls)], capture_output=True, text=True, check=True).stdout)
        out["cpp"] = {"manipulability_us": cpp["manipulability_us"], "analyze_grasp_us": cpp["analyze_grasp_us"]}
        out["cpp_sigma"] = cpp["sigma"]
    else:
        out["cpp"] = None
        out["cpp_missing"] = "bench binary not installed next to the module"
    n_py = max(calls // 10, 100)
    out["python"] = {
        "manipulability_us": median_us(lambda: nc.manipulability(G, J), n_py),
        "analyze_grasp_us": median_us(lambda: nc.analyze_grasp(G, J), n_py),
    }
    n_np = max(calls // 100, 20)
    out["numpy"] = {
        "manipulability_us": median_us(lambda: ref.manipulability(G, J), n_np),
        "analyze_grasp_us": median_us(lambda: ref.analyze_grasp(G, J), n_np),
    }
    out["sigma"] = {"binding": nc.manipulability(G, J).sigma, "numpy": ref.manipulability(G, J)[1]}
    ratios = {}
    for key in ("manipulability_us", "analyze_grasp_us"):
        if out["cpp"]:
            ratios[f"numpy_over_cpp_{key[:-3]}"] = out["numpy"][key] / out["cpp"][key]
        ratios[f"numpy_over_python_{key[:-3]}"] = out["numpy"][key] / out["python"][key]
    out["ratios"] = ratios
    return out


def format_table(r: dict) -> str:
    rows = [f"Grasp math per call, median ({r['grasp']})", "",
            f"{'':18}{'C++':>12}{'Python binding':>18}{'numpy/SciPy':>14}{'numpy/C++':>12}"]
    for key, label in (("manipulability_us", "manipulability"), ("analyze_grasp_us", "analyze_grasp")):
        cpp = r["cpp"][key] if r["cpp"] else float("nan")
        rows.append(f"{label:18}{cpp:>10.2f}us{r['python'][key]:>16.2f}us{r['numpy'][key]:>12.1f}us"
                    f"{r['numpy'][key] / cpp:>11.0f}x")
    rows.append("")
    rows.append(f"sigma: binding {r['sigma']['binding']:.10g}, numpy {r['sigma']['numpy']:.10g}"
                + (f", C++ {r['cpp_sigma']:.10g}" if r["cpp"] else f"  ({r['cpp_missing']})"))
    return "\n".join(rows)


def main(args) -> int:
    r = run(args.repeat)
    print(json.dumps(r, indent=2) if args.json else format_table(r))
    return 0
