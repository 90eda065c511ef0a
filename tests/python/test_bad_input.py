"""Bad input is a clear ValueError/TypeError naming what was wrong, never a crash."""

import numpy as np
import pytest

import ndacatch as nc

from conftest import cartesian_grasp, ring

PTS, NRM = ring(3)
G, J = cartesian_grasp(PTS, NRM)
HF = nc.ContactModel.HARD_FINGER


@pytest.mark.parametrize("call,err,match", [
    (lambda: nc.grasp_matrix(PTS[:, :2], NRM[:, :2], HF, (0, 0, 0)), ValueError, "points must have shape"),
    (lambda: nc.grasp_matrix(PTS, NRM[:2], HF, (0, 0, 0)), ValueError, "normals must have shape"),
    (lambda: nc.grasp_matrix(PTS, NRM, [HF, HF], (0, 0, 0)), ValueError, "models has 2 entries"),
    (lambda: nc.grasp_matrix(PTS, NRM, "sticky", (0, 0, 0)), ValueError, "unknown contact model 'sticky'"),
    (lambda: nc.grasp_matrix(PTS, NRM, 7, (0, 0, 0)), TypeError, "models"),
    (lambda: nc.grasp_matrix(PTS, NRM, [HF, HF, None], (0, 0, 0)), TypeError, "models entries"),
    (lambda: nc.grasp_matrix(PTS, np.zeros((3, 3)), HF, (0, 0, 0)), ValueError, "zero length"),
    (lambda: nc.grasp_matrix(np.zeros((0, 3)), np.zeros((0, 3)), [], (0, 0, 0)), ValueError, "points is empty"),
    (lambda: nc.grasp_matrix(PTS, NRM, HF, (0, 0)), ValueError, "center must have shape"),
    (lambda: nc.grasp_matrix(PTS, NRM, HF, (0, np.nan, 0)), ValueError, "center contains NaN"),
    (lambda: nc.grasp_matrix(np.where(PTS == 0, np.inf, PTS), NRM, HF, (0, 0, 0)), ValueError, "points contains NaN"),
    (lambda: nc.grasp_matrix(PTS.astype(complex), NRM, HF, (0, 0, 0)), TypeError, "points must hold real"),
    (lambda: nc.grasp_matrix("abc", NRM, HF, (0, 0, 0)), TypeError, "points must hold real"),
    (lambda: nc.grasp_matrix(None, NRM, HF, (0, 0, 0)), TypeError, "points must be an array"),
    (lambda: nc.grasp_matrix(PTS > 0, NRM, HF, (0, 0, 0)), TypeError, "points must hold real"),
    (lambda: nc.grasp_matrix([[0, 0], [1, 2, 3]], NRM, HF, (0, 0, 0)), TypeError, "points"),
    (lambda: nc.contact_frame([0, 0, 0]), ValueError, "zero length"),
    (lambda: nc.contact_frame([0, 0, np.nan]), ValueError, "normal contains NaN"),
    (lambda: nc.contact_frame([1, 0]), ValueError, "normal must have shape"),
    (lambda: nc.analyze_grasp(G, J[:8]), ValueError, "J must have as many rows as G has columns"),
    (lambda: nc.analyze_grasp(G[0], J), ValueError, "G must be 2-D"),
    (lambda: nc.analyze_grasp(np.zeros((6, 0)), J), ValueError, "G is empty"),
    (lambda: nc.analyze_grasp(G, J, rtol=0.0), ValueError, "rtol"),
    (lambda: nc.analyze_grasp(G, J, rtol=float("nan")), ValueError, "rtol"),
    (lambda: nc.analyze_grasp(G, J, rtol="1e-9"), TypeError, "rtol"),
    (lambda: nc.manipulability(G, np.full_like(J, np.nan)), ValueError, "J contains NaN"),
    (lambda: nc.manipulability(np.zeros((7, 9)), J), ValueError, "at most 6 rows"),
    (lambda: nc.hand_jacobian([]), ValueError, "finger_jacobians is empty"),
    (lambda: nc.hand_jacobian(np.eye(3)), ValueError, r"finger_jacobians\[0\] must be 2-D"),
    (lambda: nc.hand_jacobian(5), TypeError, "sequence"),
    (lambda: nc.hand_jacobian([np.eye(3), np.ones(3)]), ValueError, r"finger_jacobians\[1\] must be 2-D"),
    (lambda: nc.arm_hand_jacobian(J, np.ones((8, 1))), ValueError, "J_arm must be"),
    (lambda: nc.analyze_arm_hand(G, J, np.ones((9, 1)) * np.inf), ValueError, "J_arm contains NaN"),
    (lambda: nc.planar_grasp_matrix(PTS, NRM, HF), ValueError, "points must have shape"),
])
def test_bad_input_raises_clearly(call, err, match):
    with pytest.raises(err, match=match):
        call()


def test_non_contiguous_read_only_and_integer_arrays_are_accepted():
    Gf = np.asfortranarray(G)
    Js = np.zeros((9, 18))
    Js[:, ::2] = J
    Jv = Js[:, ::2]
    assert not Jv.flags.c_contiguous
    Gf.setflags(write=False)
    ref = nc.manipulability(G, J).eigenvalues
    np.testing.assert_allclose(nc.manipulability(Gf, Jv).eigenvalues, ref, rtol=1e-12)
    Gi = nc.grasp_matrix(np.array([[-3, 0, 0], [3, 0, 0]]), [[1, 0, 0], [-1, 0, 0]], HF, [0, 0, 0])
    assert Gi.dtype == np.float64 and Gi.shape == (6, 6)
    assert nc.grasp_matrix(PTS.astype(np.float32), NRM, "hard_finger", (0, 0, 0)).shape == (6, 9)


def test_results_are_float64_arrays():
    a = nc.analyze_grasp(G, J)
    for arr in (a.null_G, a.null_Gt, a.null_J, a.null_Jt, a.uncontrollable_internal):
        assert isinstance(arr, np.ndarray) and arr.dtype == np.float64 and arr.ndim == 2
    m = nc.manipulability(G, J)
    assert m.eigenvalues.shape == (6,) and m.axes.shape == (6, 6)
