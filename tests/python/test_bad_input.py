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


HAND = nc.Hand.nda()
Q = HAND.mid_range()


@pytest.mark.parametrize("call,err,match", [
    # Each of these escaped as RuntimeError ("Unable to cast Python instance ...") or IndexError.
    (lambda: HAND.link_pose(Q, 2**70), ValueError, "link index is out of range"),
    (lambda: HAND.fingertip_center(Q, -(2**70)), ValueError, "finger index is out of range"),
    (lambda: HAND.clearance(Q, [0.07, 0, 0], 0.031, touching=5), TypeError, "touching must be a sequence"),
    (lambda: nc.World(ball_radius=np.array([0.03])), TypeError, "ball_radius must be a real number"),
    (lambda: nc.Camera(color="abc"), TypeError, "color must be a bool"),
    (lambda: nc.Camera(width=2**70), ValueError, "width is out of range"),
    (lambda: nc.hand_jacobian(np.array(0.0)), TypeError, "finger_jacobians must be a sequence"),
    (lambda: nc.Scene.from_dict({"spheres": [{"center": (0, 0, 0), "id": "x"}]}), TypeError,
     r"scene\['spheres'\]\[0\]\['id'\] must be an integer"),
    (lambda: nc.Scene.from_dict({"spheres": [{"center": (0, 0, 0), "dynamic": "yes"}]}), TypeError,
     r"\['dynamic'\] must be a bool"),
    # Python-level: AttributeError / numpy's conversion message / an internal q0 error before.
    (lambda: nc.run_trial("paper.toml"), TypeError, "scenario must be an ndacatch.Scenario"),
    (lambda: nc.trial_summary("x"), TypeError, "result must be an ndacatch.TrialResult"),
    (lambda: nc.plan_catch_grasps(HAND, z_c="abc"), TypeError, "z_c must be a list of numbers"),
    (lambda: nc.plan_catch_grasps(HAND, z_c=[0.0], ball_radius=1e154), ValueError, "ball_radius must be at most 1 m"),
    (lambda: nc.analyze_grasp(np.zeros((111111, 9)), np.eye(9)), ValueError, "at most 4096 rows and columns"),
    (lambda: nc.Camera.look_at((0, -1, 0), (0, 0, 0), fov_y=5e-324), ValueError, "fov_y must be in"),  # was "fx ... inf"
    (lambda: HAND.clearance(Q, [0.07, 0, 0], float("inf")), ValueError, "ball_radius must be finite"),  # was -inf
    (lambda: HAND.fingertip_ik("finger2", [7.5e306] * 3, [0, -0.6, -0.8]), ValueError, "contact_point is unreachable"),
    (lambda: nc.plan_catch_grasps(HAND, z_c=[1.34e154]), ValueError, "within 10 m"),  # was "q0 must have 9 ..."
    (lambda: nc.plan_catch_grasps(HAND, z_c=np.zeros(1001)), ValueError, "at most 1000 heights"),
])
def test_conversion_failures_are_named_errors(call, err, match):
    with pytest.raises(err, match=match):
        call()


def test_a_plan_file_with_bad_values_is_a_value_error(tmp_path):
    plan = nc.plan_catch_grasps(HAND, z_c=[0.0], max_evaluations=10)
    d = plan.to_dict()
    d["q_standby"] = ["a"] * 9  # numpy's "could not convert string to float" escaped before
    import json
    (tmp_path / "p.json").write_text(json.dumps(d))
    with pytest.raises(ValueError, match="cannot read a plan"):
        nc.Plan.load(tmp_path / "p.json")
    with pytest.raises(TypeError, match="z must be a number"):
        plan.nearest(np.zeros(2))
