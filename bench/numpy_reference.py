"""Plain numpy/SciPy versions of the grasp formulas, written the way the seeds state them.

They are the yardstick of the benchmark and a second, independent method in the tests:
the manipulability follows seed 000's appendix literally (a null-space basis C from SciPy,
C_theta^T C_theta = P^T P by Cholesky, Q = P^-T C_V^T C_V P^-1, its eigenvalues), where the
C++ core reads the same numbers off a projector; the properties use SciPy's SVD-based ranks
and null spaces. SciPy is imported lazily: it is a test/bench dependency only.
"""

from __future__ import annotations

import numpy as np


def _scipy_linalg():
    """scipy.linalg, imported on first use (a test/bench dependency only)."""
    import scipy.linalg  # noqa: PLC0415 - optional dependency

    return scipy.linalg


def _rank(A: np.ndarray, rtol: float) -> int:
    """Numerical rank: singular values above rtol times the largest."""
    if A.size == 0:
        return 0
    s = np.linalg.svd(A, compute_uv=False)
    return int(np.sum(s > rtol * s[0])) if s[0] > 0 else 0


def _null(A: np.ndarray, rtol: float) -> np.ndarray:
    """An orthonormal basis of the null space of A (SciPy)."""
    return _scipy_linalg().null_space(A, rcond=rtol)


def manipulability(G: np.ndarray, J: np.ndarray, rtol: float = 1e-9):
    """(eigenvalues descending, padded to n_v; sigma) by seed 000's eqs. (1)-(11)."""
    la = _scipy_linalg()
    n_v = G.shape[0]
    C = _null(np.hstack([G.T, -J]), rtol)
    C_V, C_t = C[:n_v], C[n_v:]
    try:
        L = np.linalg.cholesky(C_t.T @ C_t)  # C_t^T C_t = L L^T = P^T P with P = L^T
    except np.linalg.LinAlgError as err:
        raise ValueError("C_theta^T C_theta is singular (not kinematically identical)") from err
    Pinv = la.solve_triangular(L.T, np.eye(L.shape[0]), lower=False)  # P^-1
    Q = Pinv.T @ C_V.T @ C_V @ Pinv
    d = np.sort(np.linalg.eigvalsh(Q))[::-1]
    d = np.clip(d, 0.0, None)
    out = np.zeros(n_v)
    k = min(n_v, d.size)
    out[:k] = d[:k]
    out[out < 1e-12 * max(out[0], 1e-300)] = 0.0
    return out, float(out[-1])


def analyze_grasp(G: np.ndarray, J: np.ndarray, rtol: float = 1e-9) -> dict:
    """The seed-001 properties by SciPy's ranks and null spaces."""
    n_v = G.shape[0]
    rank_G, rank_GJ = _rank(G, rtol), _rank(G @ J, rtol)
    dims = {
        "dim_null_G": _null(G, rtol).shape[1],
        "dim_null_Gt": _null(G.T, rtol).shape[1],
        "dim_null_J": _null(J, rtol).shape[1],
        "dim_null_Jt": _null(J.T, rtol).shape[1],
    }
    inter = _null(np.vstack([G, J.T]), rtol).shape[1]
    return {
        "rank_G": rank_G,
        "rank_GJ": rank_GJ,
        **dims,
        "sufficient": dims["dim_null_G"] > 0,
        "indeterminate": dims["dim_null_Gt"] > 0,
        "defective": dims["dim_null_Jt"] > 0,
        "redundant": dims["dim_null_J"] > 0,
        "motion_controllable": rank_GJ == rank_G == n_v,
        "internal_forces_controllable": inter == 0,
    }


def contact_frame(normal: np.ndarray) -> np.ndarray:
    """The same deterministic frame as the core: x the normal, tangent from the least aligned axis."""
    x = normal / np.linalg.norm(normal)
    a = np.zeros(3)
    a[np.argmin(np.abs(x))] = 1.0
    y = np.cross(a, x)
    y /= np.linalg.norm(y)
    return np.column_stack([x, y, np.cross(x, y)])


def grasp_matrix_hard(points: np.ndarray, normals: np.ndarray, center: np.ndarray) -> np.ndarray:
    """G for hard-finger contacts: blocks [R; [r]x R]."""
    blocks = []
    for p, n in zip(points, normals):
        R = contact_frame(n)
        r = p - center
        S = np.array([[0, -r[2], r[1]], [r[2], 0, -r[0]], [-r[1], r[0], 0]])
        blocks.append(np.vstack([R, S @ R]))
    return np.hstack(blocks)
