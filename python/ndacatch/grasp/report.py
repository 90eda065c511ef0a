"""Person-readable and JSON reports of grasp analyses."""

from __future__ import annotations

import numpy as np

from ndacatch._core import analyze_arm_hand, analyze_grasp, manipulability

_ROWS = [
    ("rank G", "rank_G"),
    ("rank J", "rank_J"),
    ("rank GJ", "rank_GJ"),
    ("dim N(G)", "dim_null_G"),
    ("dim N(G^T)", "dim_null_Gt"),
    ("dim N(J)", "dim_null_J"),
    ("dim N(J^T)", "dim_null_Jt"),
    ("sufficient", "sufficient"),
    ("indeterminate", "indeterminate"),
    ("defective", "defective"),
    ("redundant", "redundant"),
    ("motion controllable", "motion_controllable"),
    ("internal forces controllable", "internal_forces_controllable"),
]


def manipulability_dict(G: np.ndarray, J: np.ndarray, rtol: float) -> dict:
    """sigma, eigenvalues and axes, or the reason the measure is undefined."""
    try:
        m = manipulability(G, J, rtol)
    except ValueError as err:
        return {"defined": False, "reason": str(err)}
    return {
        "defined": True,
        "sigma": float(m.sigma),
        "eigenvalues": m.eigenvalues.tolist(),
        "axes": m.axes.tolist(),
    }


def grasp_report(G, J_hand, J_arm=None, rtol: float = 1e-9) -> dict:
    """The HO analysis (and the AHO one when J_arm is given) as a JSON-ready dict."""
    G = np.asarray(G, dtype=float)
    J_hand = np.asarray(J_hand, dtype=float)
    out = {"G_shape": list(G.shape), "J_hand_shape": list(J_hand.shape)}
    if J_arm is None:
        out["hand"] = analyze_grasp(G, J_hand, rtol).to_dict()
    else:
        J_arm = np.asarray(J_arm, dtype=float)
        out["J_arm_shape"] = list(J_arm.shape)
        out.update(analyze_arm_hand(G, J_hand, J_arm, rtol).to_dict())
    out["hand"]["manipulability"] = manipulability_dict(G, J_hand, rtol)
    if J_arm is not None:
        out["arm_hand"]["manipulability"] = manipulability_dict(G, np.hstack([J_hand, J_arm]), rtol)
    return out


def _cell(value) -> str:
    """A table cell: yes/no for booleans."""
    if isinstance(value, bool):
        return "yes" if value else "no"
    return str(value)


def _manip_cells(m: dict) -> tuple[str, str]:
    """The sigma and eigenvalue cells of a manipulability dict."""
    if not m["defined"]:
        return "undefined", "-"
    eig = ", ".join(f"{d:.4g}" for d in m["eigenvalues"])
    return f"{m['sigma']:.4g}", f"[{eig}]"


def format_report(report: dict, title: str = "") -> str:
    """A table of the HO (and AHO) properties, manipulability and (5.5), (6.2), (6.3)."""
    systems = ["hand"] + (["arm_hand"] if "arm_hand" in report else [])
    heads = {"hand": "HO (hand)", "arm_hand": "AHO (arm + hand)"}
    lines = []
    if title:
        lines += [title, ""]
    shapes = f"G {tuple(report['G_shape'])}, J_HO {tuple(report['J_hand_shape'])}"
    if "J_arm_shape" in report:
        shapes += f", J_a {tuple(report['J_arm_shape'])}"
    lines += [shapes, ""]
    width = 30
    lines.append(f"{'':{width}}" + "".join(f"{heads[s]:>20}" for s in systems))
    for label, key in _ROWS:
        lines.append(f"{label:{width}}" + "".join(f"{_cell(report[s][key]):>20}" for s in systems))
    sig = [_manip_cells(report[s]["manipulability"]) for s in systems]
    lines.append(f"{'manipulability sigma':{width}}" + "".join(f"{c[0]:>20}" for c in sig))
    lines.append(f"{'eigenvalues (descending)':{width}}" + "".join(f"{c[1]:>20}" for c in sig))
    for s in systems:
        m = report[s]["manipulability"]
        if not m["defined"]:
            lines.append(f"  {heads[s]}: manipulability undefined: {m['reason']}")
    if "arm_hand" in report:
        c55, c62, c63 = report["condition_5_5"], report["condition_6_2"], report["condition_6_3"]
        lines += [
            "",
            "Seed 001 conditions for the arm + hand system:",
            f"  (5.5) dim N(J_AHO) - dim N(J_HO) + dim N(J_HO^T) = {c55['lhs']}, n_qa = {c55['n_qa']}: "
            f"{'holds' if c55['holds'] else 'fails'} (AHO not defective iff equal)",
            f"  (6.2) N(J_HO^T) ∩ N(J_a^T) = 0: dims {c62['dim_null_Jt_hand']} and "
            f"{c62['dim_null_Jt_arm']}, intersection {c62['dim_intersection']}: "
            f"{'holds' if c62['holds'] else 'fails'}",
            f"  (6.3) N(J_HO^T G^T) ∩ N(J_a^T G^T) = 0: dims {c63['dim_null_GJ_hand_t']} and "
            f"{c63['dim_null_GJ_arm_t']}, intersection {c63['dim_intersection']}: "
            f"{'holds' if c63['holds'] else 'fails'}",
        ]
    return "\n".join(lines)
