"""The NDA Hand on an arm. J_AHO built from the model, seed 001's example through the
same general code path, 3D grasps whose HO system lacks a property the AHO system has, and the
planner that chooses arm and finger coordinates together."""

import json
import subprocess
import sys

import numpy as np
import pytest

import ndacatch as nc
from ndacatch.planning import analyze_planned_grasp

S = np.sqrt(0.5)
HARD, SOFT, FRICTIONLESS = nc.ContactModel.HARD_FINGER, nc.ContactModel.SOFT_FINGER, nc.ContactModel.FRICTIONLESS

# Seed 001, section 6, as a robot: a prismatic arm along Y carries a palm with two prismatic
# fingers, finger 1 pushing along +X on the bevelled face (hard finger), finger 2 along -X on
# the right face (frictionless). Nothing of the printed matrices goes in.
SEED001_URDF = """<robot name="seed001">
  <link name="base"/>
  <joint name="arm" type="prismatic"><parent link="base"/><child link="carriage"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <link name="carriage"/>
  <joint name="mount" type="fixed"><parent link="carriage"/><child link="palm"/></joint>
  <link name="palm"/>
  <joint name="finger1_slide" type="prismatic"><parent link="palm"/><child link="finger1_tip"/>
    <origin xyz="-0.06 -0.01 0"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <link name="finger1_tip"><collision><geometry><sphere radius="0.005"/></geometry></collision></link>
  <joint name="finger2_slide" type="prismatic"><parent link="palm"/><child link="finger2_tip"/>
    <origin xyz="0.06 0 0"/><axis xyz="-1 0 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <link name="finger2_tip"><collision><geometry><sphere radius="0.005"/></geometry></collision></link>
</robot>"""


def _planar_rows(J3, normals, models):
    """The planar contact rows [n.v, t.v] (t = n rotated +90 degrees) of the model's 3D rows."""
    out, row = [], 0
    for n, m in zip(normals, models):
        k = nc.contact_rows(m)
        if m == FRICTIONLESS:
            out.append(J3[row])
        else:
            v = nc.contact_frame(n)[:, :3] @ J3[row:row + 3]  # back to world velocities
            t = np.array([-n[1], n[0], 0.0])
            out += [n @ v, t @ v]
        row += k
    return np.array(out)


def test_seed001_example_through_the_arm_hand_model():
    h = nc.ArmHand.from_urdf_string(SEED001_URDF)
    assert h.arm_joint_names == ["arm"] and h.n_joints == 2
    points = np.array([[-0.05, -0.01, 0.0], [0.05, 0.0, 0.0]])
    normals = np.array([[S, S, 0.0], [-1.0, 0.0, 0.0]])
    models = [HARD, FRICTIONLESS]
    q = np.zeros(2)
    J3 = h.arm_hand_jacobian(q, [0, 1], points, normals, models)
    np.testing.assert_array_equal(J3, np.hstack([h.hand_jacobian(q, [0, 1], points, normals, models),
                                                 h.arm_jacobian(q, [0, 1], points, normals, models)]))
    Jaho = _planar_rows(J3, normals, models)
    np.testing.assert_allclose(Jaho, [[S, 0, S], [-S, 0, S], [0, 1, 0]], atol=1e-15)  # the seed's J_AHO
    G = nc.planar_grasp_matrix(points[:, :2], normals[:, :2], models, center=(0.0, 0.0), rotation=False)
    r = nc.analyze_arm_hand(G, Jaho[:, :2], Jaho[:, 2:])
    assert r.hand.defective and not r.hand.motion_controllable
    assert not r.arm_hand.defective and r.arm_hand.motion_controllable
    assert r.condition_5_5 and r.condition_6_2 and r.condition_6_3


def test_arm_columns_are_rigid_motions_of_the_contacts():
    """Independent of the model's code: a prismatic stage moves every contact by its axis,
    the wrist roll about x at the palm by w x p."""
    ah = nc.ArmHand.default()
    ah.arm_q = [0.03, -0.02, 0.4]
    c = nc.plan_catch_grasps(nc.Hand.nda(), z_c=[0.0]).candidates[0]
    P, N = c.contact_points, c.contact_normals
    Ja = ah.arm_jacobian(c.q_goal, [0, 1, 2], P, N, HARD)
    palm = ah.link_pose(c.q_goal, "palm")
    axis_x = palm[:3, :3] @ [1.0, 0.0, 0.0]
    for i in range(3):
        R = nc.contact_frame(N[i])
        np.testing.assert_allclose(Ja[3 * i:3 * i + 3, 0], R.T @ [0, 1, 0], atol=1e-12)
        np.testing.assert_allclose(Ja[3 * i:3 * i + 3, 1], R.T @ [0, 0, 1], atol=1e-12)
        np.testing.assert_allclose(Ja[3 * i:3 * i + 3, 2], R.T @ np.cross(axis_x, P[i] - palm[:3, 3]), atol=1e-12)


def test_soft_finger_catch_is_defective_for_the_hand_but_not_with_the_arm():
    """A 3D catch of the NDA Hand: 3 soft contacts give 12 rows against 9 finger joints, so the
    hand alone is defective (dim N(J_HO^T) = 3); the arm's 3 joints make J_AHO 12 x 12 of full
    rank, so the AHO system is not, as (5.5) and (6.2) say."""
    ah = nc.ArmHand.default()
    c = nc.plan_catch_grasps(ah, z_c=[0.0], model="soft_finger").candidates[0]
    assert c.feasible
    rep = analyze_planned_grasp(ah, c, SOFT)
    assert rep["hand"]["defective"] and rep["hand"]["dim_null_Jt"] == 3
    assert not rep["arm_hand"]["defective"] and rep["arm_hand"]["rank_J"] == 12
    assert rep["condition_5_5"]["holds"] and rep["condition_6_2"]["holds"]


def test_an_arm_cannot_add_controllable_internal_forces():
    """J_a = G^T A for a rigid arm, so N(G) ∩ N(J_AHO^T) = N(G) ∩ N(J_HO^T). With fingers 2 and
    3 locked the squeeze between them is uncontrollable; the arm does not change that."""
    ah = nc.ArmHand.default()
    c = nc.plan_catch_grasps(ah, z_c=[0.0]).candidates[0]
    G = nc.grasp_matrix(c.contact_points, c.contact_normals, HARD, c.ball_center)
    Jh = ah.hand_jacobian(c.q_goal, [0, 1, 2], c.contact_points, c.contact_normals, HARD)
    Jh[:, 3:] = 0.0  # fingers 2 and 3 locked
    rng = np.random.default_rng(0)
    for _ in range(5):
        ah.arm_q = rng.uniform(ah.arm_joint_limits[:, 0], ah.arm_joint_limits[:, 1])
        Ja = ah.arm_jacobian(c.q_goal, [0, 1, 2], c.contact_points, c.contact_normals, HARD)
        r = nc.analyze_arm_hand(G, Jh, Ja)
        assert r.hand.uncontrollable_internal.shape[1] == 1
        assert r.arm_hand.uncontrollable_internal.shape[1] == 1
        assert not r.arm_hand.internal_forces_controllable


def test_plan_arm_hand_grasp_reaches_where_the_fixed_hand_cannot():
    r = nc.plan_arm_hand_grasp(nc.ArmHand.default(), (0.07, 0.10, 0.03))
    assert not r.fixed_hand.feasible and r.feasible
    np.testing.assert_allclose(r.q_arm[:2], [0.10, 0.03], atol=0.01)  # the stages carry the hand there
    assert r.report["arm_hand"]["motion_controllable"] and not r.report["arm_hand"]["defective"]
    # The grasp is the hand's own grasp, moved: sigma within 1 % of the grasp at home.
    home = nc.plan_catch_grasps(nc.Hand.nda(), z_c=[0.0]).candidates[0]
    assert abs(r.sigma - home.sigma) / home.sigma < 0.01


def test_plan_arm_hand_grasp_bad_input():
    with pytest.raises(ValueError, match="no arm joints"):
        nc.plan_arm_hand_grasp(nc.Hand.nda())
    with pytest.raises(ValueError, match="ball_center"):
        nc.plan_arm_hand_grasp(None, (0.07, np.nan, 0))
    with pytest.raises(ValueError, match="unknown properties"):
        nc.plan_arm_hand_grasp(None, require=("graceful",))
    with pytest.raises(ValueError, match="no arm"):
        nc.ArmHand.from_urdf(str(nc.NDA_HAND_URDF))
    with pytest.raises(ValueError, match="outside its limits"):
        nc.ArmHand.default().arm_q = [0.5, 0, 0]


def test_cli_analyze_catch_compares_ho_and_aho():
    out = subprocess.run([sys.executable, "-m", "ndacatch", "analyze", "--catch", "0.07", "0.1", "0",
                          "--model", "soft_finger", "--json"], capture_output=True, text=True, check=True).stdout
    rep = json.loads(out)
    assert rep["fixed_hand"]["feasible"] is False and rep["feasible"] is True
    assert rep["report"]["hand"]["defective"] is True and rep["report"]["arm_hand"]["defective"] is False
    text = subprocess.run([sys.executable, "-m", "ndacatch", "analyze", "--catch", "0.07", "0.0", "0.0"],
                          capture_output=True, text=True, check=True).stdout
    assert "HO (hand)" in text and "AHO (arm + hand)" in text and "arm_y" in text


def test_aho_objective_finds_arm_coordinates_that_raise_the_aho_measure():
    """With soft fingers the hand's own sigma is 0 (defective); maximising the AHO measure over
    the arm's coordinates finds a configuration far better than simply centring the ball."""
    from ndacatch.planning import centering_arm_q

    ah = nc.ArmHand.default()
    ball = (0.07, 0.1, 0.0)
    r = nc.plan_arm_hand_grasp(ah, ball, model="soft_finger", objective="arm_hand")
    assert r.feasible and r.sigma == 0.0
    ah.arm_q = centering_arm_q(ah, ball)
    start = nc.plan_catch_grasps(ah, x_c=0.07, y_c=0.1, z_c=[0.0], model="soft_finger").candidates[0]
    sigma_start = analyze_planned_grasp(ah, start, SOFT)["arm_hand"]["manipulability"]["sigma"]
    assert r.sigma_arm_hand > 10 * sigma_start
    assert np.all(r.q_arm >= ah.arm_joint_limits[:, 0]) and np.all(r.q_arm <= ah.arm_joint_limits[:, 1])
    with pytest.raises(ValueError, match="objective"):
        nc.plan_arm_hand_grasp(ah, ball, objective="speed")
