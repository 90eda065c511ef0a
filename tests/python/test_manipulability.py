"""Seed 000's manipulability against independent methods and its invariances."""

import numpy as np
import pytest
import scipy.linalg as sla
from hypothesis import given, settings
from hypothesis import strategies as st

import ndacatch as nc
import numpy_reference as ref

from conftest import cartesian_grasp, ring


def random_hand(rng, n_q_per_finger=3):
    """Three hard contacts on a 31 mm ball, fingers with random world Jacobians."""
    pts, nrm = ring(3)
    pts = pts + rng.normal(scale=0.002, size=pts.shape)
    fj = [rng.normal(scale=0.05, size=(3, n_q_per_finger)) for _ in range(3)]
    return cartesian_grasp(pts, nrm, finger_jacobians=fj)


def generalized(G, J, basis_transform=None):
    """Second method: the generalized eigenproblem C_V^T C_V z = d C_t^T C_t z, in any basis."""
    n_v = G.shape[0]
    C = sla.null_space(np.hstack([G.T, -J]))
    if basis_transform is not None:
        C = C @ basis_transform(C.shape[1])
    d = sla.eigh(C[:n_v].T @ C[:n_v], C[n_v:].T @ C[n_v:], eigvals_only=True)[::-1]
    out = np.zeros(n_v)
    out[: min(n_v, d.size)] = np.clip(d[:n_v], 0, None)
    return out


def test_closed_form_for_square_invertible_J(rng):
    G, J = random_hand(rng)
    # qdot = J^-1 G^T V, so the ellipsoid is V^T G (J J^T)^-1 G^T V <= 1.
    B = G @ np.linalg.inv(J @ J.T) @ G.T
    expect = np.sort(1 / np.linalg.eigvalsh(B))[::-1]
    m = nc.manipulability(G, J)
    np.testing.assert_allclose(m.eigenvalues, expect, rtol=1e-9)
    assert m.sigma == pytest.approx(expect[-1], rel=1e-9)
    # each axis a is a principal direction: a^T B a = 1 / d
    for d, a in zip(m.eigenvalues, m.axes.T):
        assert a @ B @ a == pytest.approx(1 / d, rel=1e-8)


def test_agrees_with_the_seed_appendix_and_the_generalized_eigenproblem(rng):
    for n_q in (3, 4, 5):
        G, J = random_hand(rng, n_q)
        m = nc.manipulability(G, J)
        d_ref, sigma_ref = ref.manipulability(G, J)
        np.testing.assert_allclose(m.eigenvalues, d_ref, rtol=1e-8)
        np.testing.assert_allclose(m.eigenvalues, generalized(G, J), rtol=1e-8)
        assert m.sigma == pytest.approx(sigma_ref, rel=1e-8)


def test_independent_of_the_null_space_basis(rng):
    G, J = random_hand(rng, 4)
    base = generalized(G, J)
    for _ in range(5):
        R = lambda k: rng.normal(size=(k, k)) + 3 * np.eye(k)  # any invertible change of basis
        np.testing.assert_allclose(generalized(G, J, R), base, rtol=1e-7)
    np.testing.assert_allclose(nc.manipulability(G, J).eigenvalues, base, rtol=1e-8)


def test_invariant_under_a_rotation_of_the_world(rng):
    pts, nrm = ring(3)
    fj = [rng.normal(scale=0.05, size=(3, 3)) for _ in range(3)]
    G, J = cartesian_grasp(pts, nrm, finger_jacobians=fj)
    R = sla.expm(np.cross(np.eye(3), rng.normal(size=3)))  # a random rotation
    G2, J2 = cartesian_grasp(pts @ R.T, nrm @ R.T, finger_jacobians=[R @ j for j in fj])
    m, m2 = nc.manipulability(G, J), nc.manipulability(G2, J2)
    np.testing.assert_allclose(m2.eigenvalues, m.eigenvalues, rtol=1e-9)
    # the axes turn with the world: [v; w] -> [R v; R w]
    T = np.kron(np.eye(2), R)
    for a, a2 in zip(m.axes.T, m2.axes.T):
        assert abs((T @ a) @ a2) == pytest.approx(1.0, abs=1e-8)


def test_invariant_under_reordering_contacts(rng):
    pts, nrm = ring(3)
    fj = [rng.normal(scale=0.05, size=(3, 3)) for _ in range(3)]
    G, J = cartesian_grasp(pts, nrm, finger_jacobians=fj)
    order = [2, 0, 1]
    G2, J2 = cartesian_grasp(pts[order], nrm[order], finger_jacobians=[fj[i] for i in order])
    np.testing.assert_allclose(nc.manipulability(G2, J2).eigenvalues, nc.manipulability(G, J).eigenvalues,
                               rtol=1e-10)


def test_zero_when_a_direction_cannot_be_moved():
    pts, nrm = ring(3)
    G, J = cartesian_grasp(pts, nrm, nc.ContactModel.SOFT_FINGER)  # no spin joints
    m = nc.manipulability(G, J)
    assert m.sigma == 0.0
    assert np.count_nonzero(m.eigenvalues) == 4


def test_indeterminate_grasp_raises():
    G, J = cartesian_grasp([[-0.03, 0, 0], [0.03, 0, 0]], [[1, 0, 0], [-1, 0, 0]])
    assert nc.analyze_grasp(G, J).indeterminate
    with pytest.raises(ValueError, match="kinematically identical"):
        nc.manipulability(G, J)


def test_ill_conditioned_gram_takes_the_general_path():
    # Soft fingers without spin joints make [G^T -J] rank deficient (an internal moment
    # nobody controls): the fast Gram path is refused and the QR path must agree with SciPy.
    pts, nrm = ring(4)
    G, J = cartesian_grasp(pts, nrm, nc.ContactModel.SOFT_FINGER)
    np.testing.assert_allclose(nc.manipulability(G, J).eigenvalues, generalized(G, J), rtol=1e-8, atol=1e-12)


@settings(max_examples=80, deadline=None)
@given(st.integers(1, 6), st.integers(1, 4), st.integers(0, 2**32 - 1))
def test_random_systems_match_the_generalized_eigenproblem(n_v, extra, seed):
    r = np.random.default_rng(seed)
    l = n_v + int(r.integers(0, 6))
    G = r.normal(size=(n_v, l))
    J = r.normal(size=(l, l + extra - 1))
    try:
        m = nc.manipulability(G, J)
    except ValueError:
        # C_theta z = 0 with C z != 0 means G^T V = 0 for some V != 0: indeterminate
        assert nc.analyze_grasp(G, J).indeterminate
        return
    expect = generalized(G, J)
    np.testing.assert_allclose(m.eigenvalues, expect, rtol=1e-6, atol=1e-9 * max(1, expect[0]))
    assert np.all(np.diff(m.eigenvalues) <= 1e-12 * max(1, m.eigenvalues[0]))
