"""Analytic grasps for each contact model, against SciPy's ranks and null spaces."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import ndacatch as nc
import numpy_reference as ref

from conftest import cartesian_grasp, ring

KEYS = ["sufficient", "indeterminate", "defective", "redundant", "motion_controllable",
        "internal_forces_controllable", "rank_G", "rank_GJ", "dim_null_G", "dim_null_Gt",
        "dim_null_J", "dim_null_Jt"]


def props(G, J):
    a = nc.analyze_grasp(G, J)
    return {k: getattr(a, k) for k in KEYS}


def test_grasp_matrix_maps_twists_to_contact_velocities(rng):
    pts, nrm = rng.normal(size=(4, 3)), rng.normal(size=(4, 3))
    c = rng.normal(size=3)
    G = nc.grasp_matrix(pts, nrm, nc.ContactModel.HARD_FINGER, c)
    np.testing.assert_allclose(G, ref.grasp_matrix_hard(pts, nrm, c), atol=1e-14)
    v, w = rng.normal(size=3), rng.normal(size=3)
    vs = G.T @ np.concatenate([v, w])
    for i in range(4):
        R = nc.contact_frame(nrm[i])
        np.testing.assert_allclose(vs[3 * i:3 * i + 3], R.T @ (v + np.cross(w, pts[i] - c)), atol=1e-13)


def test_planar_builder_matches_the_spatial_one_in_the_plane(rng):
    pts, nrm = rng.normal(size=(3, 2)), rng.normal(size=(3, 2))
    Gp = nc.planar_grasp_matrix(pts, nrm, nc.ContactModel.HARD_FINGER, (0.1, -0.2))
    # A planar force (f_x, f_y) at p gives the moment (p - c) x f about z.
    for i in range(3):
        x = nrm[i] / np.linalg.norm(nrm[i])
        y = np.array([-x[1], x[0]])
        r = pts[i] - (0.1, -0.2)
        for j, f in enumerate([x, y]):
            np.testing.assert_allclose(Gp[:, 2 * i + j], [f[0], f[1], r[0] * f[1] - r[1] * f[0]], atol=1e-14)
    assert nc.planar_grasp_matrix(pts, nrm, "soft_finger").shape == (3, 9)
    assert nc.planar_grasp_matrix(pts, nrm, "frictionless", rotation=False).shape == (2, 3)


@pytest.mark.parametrize("model,expect", [
    # hard fingers: the spin about the x-axis is free
    (nc.ContactModel.HARD_FINGER, dict(indeterminate=True, sufficient=True, defective=False,
                                       motion_controllable=False, internal_forces_controllable=True)),
    # soft fingers resist it, but Cartesian fingers cannot twist: defective, uncontrollable
    (nc.ContactModel.SOFT_FINGER, dict(indeterminate=False, sufficient=True, defective=True,
                                       motion_controllable=False, internal_forces_controllable=False)),
    # frictionless: one squeeze, free in five directions, redundant 3-joint fingers
    (nc.ContactModel.FRICTIONLESS, dict(indeterminate=True, sufficient=True, defective=False,
                                        redundant=True, internal_forces_controllable=True)),
])
def test_antipodal(model, expect):
    G, J = cartesian_grasp([[-0.03, 0, 0], [0.03, 0, 0]], [[1, 0, 0], [-1, 0, 0]], model)
    p = props(G, J)
    for k, v in expect.items():
        assert p[k] == v, k
    assert p == ref.analyze_grasp(G, J)


def test_ring_of_three_hard_fingers_is_good():
    pts, nrm = ring(3)
    G, J = cartesian_grasp(pts, nrm)
    p = props(G, J)
    assert p["rank_G"] == 6 and p["dim_null_G"] == 3
    assert p["sufficient"] and p["motion_controllable"] and p["internal_forces_controllable"]
    assert not (p["indeterminate"] or p["defective"] or p["redundant"])


def test_redundant_fingers():
    pts, nrm = ring(3)
    extra = [np.hstack([np.eye(3), np.eye(3)[:, :1]]) for _ in range(3)]  # 4 joints, 3 rows
    G, J = cartesian_grasp(pts, nrm, finger_jacobians=extra)
    a = nc.analyze_grasp(G, J)
    assert a.redundant and a.dim_null_J == 3
    np.testing.assert_allclose(J @ a.null_J, 0, atol=1e-12)


def test_bases_are_orthonormal_and_span_the_null_spaces(rng):
    G = rng.normal(size=(6, 12))
    J = rng.normal(size=(12, 5)) @ rng.normal(size=(5, 9))  # rank 5: defective and redundant
    a = nc.analyze_grasp(G, J)
    for B, A in [(a.null_G, G), (a.null_Gt, G.T), (a.null_J, J), (a.null_Jt, J.T)]:
        np.testing.assert_allclose(B.T @ B, np.eye(B.shape[1]), atol=1e-12)
        np.testing.assert_allclose(A @ B, 0, atol=1e-10)
    assert (a.dim_null_J, a.dim_null_Jt) == (4, 7)
    assert a.dim_null_G + a.rank_G == 12 and a.dim_null_J + a.rank_J == 9
    assert props(G, J) == ref.analyze_grasp(G, J)


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 6), st.integers(1, 12), st.integers(1, 10), st.integers(0, 2**32 - 1))
def test_properties_match_scipy_on_random_low_rank_matrices(n_v, l, n_q, seed):
    r = np.random.default_rng(seed)
    k = r.integers(1, min(n_v, l) + 1)
    G = r.normal(size=(n_v, k)) @ r.normal(size=(k, l))
    kj = r.integers(1, min(l, n_q) + 1)
    J = r.normal(size=(l, kj)) @ r.normal(size=(kj, n_q))
    assert props(G, J) == ref.analyze_grasp(G, J)
    a = nc.analyze_grasp(G, J)
    U = a.uncontrollable_internal
    if U.shape[1]:
        np.testing.assert_allclose(G @ U, 0, atol=1e-9)
        np.testing.assert_allclose(J.T @ U, 0, atol=1e-9)


def test_arm_hand_conditions_are_equivalent_to_the_aho_properties(rng):
    for _ in range(50):
        l = int(rng.integers(2, 8))
        G = rng.normal(size=(int(rng.integers(1, l + 1)), l))
        Jh = rng.normal(size=(l, 2)) @ rng.normal(size=(2, int(rng.integers(1, 6))))
        Ja = rng.normal(size=(l, int(rng.integers(1, 4))))
        r = nc.analyze_arm_hand(G, Jh, Ja)
        assert r.condition_6_2 == (not r.arm_hand.defective)
        assert r.condition_5_5 == (not r.arm_hand.defective)
        assert r.condition_6_3 == (r.arm_hand.rank_GJ == G.shape[0])
        # the exact identity behind (5.5)
        assert r.arm_hand.dim_null_Jt == r.lhs_5_5 - r.n_qa
