"""The NDA Hand model against an independent URDF parser, finite differences and IK residuals."""

import numpy as np
import pytest
from urdf_parser_py.urdf import URDF

import ndacatch as nc


@pytest.fixture(scope="module")
def hand():
    return nc.Hand.nda()


def rpy_matrix(rpy):
    r, p, y = rpy
    Rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    Ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    Rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def axis_angle(axis, angle):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.cross(np.eye(3), a)
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def reference_poses(robot, q_by_joint):
    """Forward kinematics straight from urdf_parser_py's joint origins and axes."""
    poses = {robot.get_root(): np.eye(4)}
    pending = list(robot.joints)
    while pending:
        for j in list(pending):
            if j.parent in poses:
                T = np.eye(4)
                T[:3, :3] = rpy_matrix(j.origin.rpy)
                T[:3, 3] = j.origin.xyz
                M = np.eye(4)
                if j.type == "revolute":
                    M[:3, :3] = axis_angle(j.axis, q_by_joint[j.name])
                poses[j.child] = poses[j.parent] @ T @ M
                pending.remove(j)
    return poses


def test_the_urdf_loads_in_an_independent_parser_and_matches_the_seed(hand):
    robot = URDF.from_xml_file(str(nc.NDA_HAND_URDF))
    revolute = [j for j in robot.joints if j.type == "revolute"]
    assert len(revolute) == 9 and hand.n_joints == 9
    assert sum(l.inertial.mass for l in robot.links) == pytest.approx(0.6)
    assert hand.total_mass == pytest.approx(0.6)
    for link in robot.links:  # every link has mass and a positive inertia
        assert link.inertial.mass > 0
        i = link.inertial.inertia
        assert min(i.ixx, i.iyy, i.izz) > 0
        for c in link.collisions:
            assert type(c.geometry).__name__ in ("Box", "Cylinder", "Sphere")
    assert hand.finger_names == ["finger1", "finger2", "finger3"]
    assert hand.fingertip_links == ["finger1_tip", "finger2_tip", "finger3_tip"]
    assert hand.joint_names == [f"finger{f}_joint{j}" for f in (1, 2, 3) for j in (1, 2, 3)]
    lim = {j.name: (j.limit.lower, j.limit.upper) for j in revolute}
    np.testing.assert_allclose(hand.joint_limits, [lim[n] for n in hand.joint_names])


def test_forward_kinematics_matches_the_independent_parser(hand):
    robot = URDF.from_xml_file(str(nc.NDA_HAND_URDF))
    rng = np.random.default_rng(1)
    lim = hand.joint_limits
    for _ in range(20):
        q = rng.uniform(lim[:, 0], lim[:, 1])
        ref = reference_poses(robot, dict(zip(hand.joint_names, q)))
        for name in hand.link_names:
            np.testing.assert_allclose(hand.link_pose(q, name), ref[name], atol=1e-12)


def test_point_jacobians_match_central_differences(hand):
    rng = np.random.default_rng(2)
    lim = hand.joint_limits
    for _ in range(10):
        q = rng.uniform(lim[:, 0], lim[:, 1])
        for link in hand.link_names[1:]:
            p = rng.normal(scale=0.01, size=3)
            J = hand.point_jacobian(q, link, p)
            fd = np.column_stack([(hand.point_position(q + e, link, p) - hand.point_position(q - e, link, p)) / 2e-6
                                  for e in np.eye(9) * 1e-6])
            np.testing.assert_allclose(J, fd, atol=1e-8)


def test_fingertip_ik_residuals_and_limits(hand):
    rng = np.random.default_rng(3)
    lim = hand.joint_limits
    r_tip = hand.fingertip_radii
    for _ in range(20):
        q_true = rng.uniform(lim[:, 0], lim[:, 1])
        q = None
        for f in range(3):
            n = rng.normal(size=3)
            n /= np.linalg.norm(n)
            point = hand.fingertip_center(q_true, f) + r_tip[f] * n
            q = hand.fingertip_ik(f, point, n, q)
            assert np.linalg.norm(hand.fingertip_center(q, f) + r_tip[f] * n - point) < 1e-9
            assert np.all(q >= lim[:, 0]) and np.all(q <= lim[:, 1])
        # solving finger 2 and 3 kept finger 1's solution
        assert np.linalg.norm(hand.fingertip_center(q, 0) - hand.fingertip_center(q_true, 0)) < 1e-9


def test_unreachable_ik_is_a_clear_error(hand):
    with pytest.raises(ValueError, match="unreachable"):
        hand.fingertip_ik("finger2", [0.4, 0, 0], [1, 0, 0])


TINY = """<robot name="tiny">
  <link name="palm"/>
  <link name="a"/>
  <link name="f_tip"><collision><geometry><sphere radius="0.01"/></geometry></collision></link>
  <joint name="j1" type="revolute"><parent link="palm"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="a"/><child link="f_tip"/><origin xyz="0.1 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>"""


@pytest.mark.parametrize("edit,match", [
    (lambda s: s.replace('<link name="a"/>', ""), "a"),  # a joint names a missing link
    (lambda s: s.replace("</robot>", '<joint name="j3" type="fixed"><parent link="palm"/>'
                         '<child link="f_tip"/></joint></robot>'), "twice"),  # a loop
    (lambda s: s.replace('name="j2" type="revolute"', 'name="j2" type="floating"'), "must be revolute"),
    (lambda s: s.replace('<collision><geometry><sphere radius="0.01"/></geometry></collision>', ""), "no fingertip"),
    (lambda s: s[: len(s) // 2], "malformed URDF"),  # truncated
    (lambda s: s.replace('<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>\n  <joint name="j2"',
                         '</joint>\n  <joint name="j2"'), "does not specify limits"),
])
def test_malformed_urdf_is_a_clear_error(tmp_path, edit, match):
    assert nc.Hand.from_urdf_string(TINY).n_joints == 2
    path = tmp_path / "bad.urdf"
    path.write_text(edit(TINY))
    with pytest.raises(ValueError, match=match):
        nc.Hand.from_urdf(str(path))


def test_bad_arguments(hand):
    q = hand.mid_range()
    with pytest.raises(ValueError, match="q must have shape"):
        hand.link_pose(q[:3], "palm")
    with pytest.raises(ValueError, match="q contains NaN"):
        hand.link_pose(np.full(9, np.nan), "palm")
    with pytest.raises(ValueError, match="unknown link 'nope'"):
        hand.link_pose(q, "nope")
    with pytest.raises(ValueError, match="unknown finger"):
        hand.fingertip_ik("thumb", [0.07, 0, 0], [0, 0, 1])
    with pytest.raises(ValueError, match="normal has zero length"):
        hand.fingertip_ik(0, [0.07, 0, 0], [0, 0, 0])
    with pytest.raises(TypeError, match="finger must be"):
        hand.fingertip_ik(1.5, [0.07, 0, 0], [0, 0, 1])
    with pytest.raises(ValueError, match="cannot read URDF"):
        nc.Hand.from_urdf("/no/such/file.urdf")
