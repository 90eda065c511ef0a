"""Fuzzing every public function and method that takes input (hypothesis): wrong shapes and dtypes,
NaN/inf, empty, huge (10^6 elements), Fortran-ordered, non-contiguous and read-only arrays, and
non-array junk. Each call either returns finite output of the documented shape or raises
ValueError/TypeError (or the error its docstring names) with a message naming the argument; a
crash would end pytest, a hang trips the guard. NDACATCH_FUZZ_EXAMPLES scales the examples."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import ndacatch as nc
from fuzzing import (FUZZ, JUNK, array_arg, call, finite, fuzz_hang_guard, fuzz_report, integer,  # noqa: F401
                     mutate, name, number)

HAND = nc.Hand.nda()
Q = HAND.mid_range()
A = 2 * np.pi * np.arange(3) / 3
PTS = np.column_stack([np.zeros(3), 0.031 * np.cos(A), 0.031 * np.sin(A)])
NRM = -PTS / 0.031
HF = nc.ContactModel.HARD_FINGER
G = nc.grasp_matrix(PTS, NRM, HF, (0, 0, 0))
J = nc.hand_jacobian([nc.contact_frame(n).T for n in NRM])
MODELS = st.one_of(st.sampled_from(list(nc.ContactModel.__members__.values())),
                   st.sampled_from(["hard_finger", "soft_finger", "frictionless", "sticky", "HARD_FINGER"]),
                   st.lists(st.sampled_from([HF, "soft_finger", None, 3]), max_size=4), JUNK)



def shaped(*shape):
    def ok(r):
        assert isinstance(r, np.ndarray) and r.dtype == np.float64, type(r)
        if shape:
            assert r.shape[:len(shape)] == shape or None in shape, r.shape
        finite(r)
    return ok


# ------------------------------------------------------------------ grasp analysis
@FUZZ
@given(st.data())
def test_grasp_matrix(data):
    kw, names = mutate(data, dict(points=PTS, normals=NRM, models=HF, center=(0, 0, 0)),
                       dict(points=array_arg((3, 3)), normals=array_arg((3, 3)), models=MODELS,
                            center=array_arg((3,))), {"models": ["contact model"], "points": ["normals"]})
    r = call("grasp_matrix", nc.grasp_matrix, kw, names=names)
    if r is not None:
        assert r.shape[0] == 6 and r.dtype == np.float64
        finite(r)


@FUZZ
@given(st.data())
def test_planar_grasp_matrix(data):
    P, N = PTS[:, 1:], NRM[:, 1:]
    kw, names = mutate(data, dict(points=P, normals=N, models=HF, center=(0, 0), rotation=True),
                       dict(points=array_arg((3, 2)), normals=array_arg((3, 2)), models=MODELS,
                            center=array_arg((2,)), rotation=JUNK), {"models": ["contact model"], "points": ["normals"]})
    r = call("planar_grasp_matrix", nc.planar_grasp_matrix, kw, names=names)
    if r is not None:
        assert r.shape[0] in (2, 3)
        finite(r)


@FUZZ
@given(st.data())
def test_contact_frame_and_rows(data):
    kw, names = mutate(data, dict(normal=NRM[0]), dict(normal=array_arg((3,))))
    r = call("contact_frame", nc.contact_frame, kw, shaped(3, 3), names=names)
    if r is not None:
        np.testing.assert_allclose(r.T @ r, np.eye(3), atol=1e-9)
    kw, names = mutate(data, dict(model=HF, planar=False), dict(model=MODELS, planar=JUNK),
                       {"model": ["contact model"]})
    def rows_ok(r):
        assert r in (1, 2, 3, 4), r

    r = call("contact_rows", nc.contact_rows, kw, rows_ok, names=names)


@FUZZ
@given(st.data())
def test_hand_and_arm_hand_jacobian(data):
    blocks = data.draw(st.lists(array_arg((3, 3)), max_size=4) | JUNK | array_arg((3, 3)), label="finger_jacobians")
    call("hand_jacobian", nc.hand_jacobian, dict(finger_jacobians=blocks), shaped(),
         names=("finger_jacobians", "incompatible function arguments"))
    kw, names = mutate(data, dict(J_hand=J, J_arm=np.ones((9, 1))), dict(J_hand=array_arg((9, 9)),
                                                                        J_arm=array_arg((9, 1))), {"J_hand": ["J_arm"]})

    def stacked(r):  # [J_hand J_arm]
        shaped()(r)
        assert r.shape == (kw["J_hand"].shape[0], kw["J_hand"].shape[1] + kw["J_arm"].shape[1])

    call("arm_hand_jacobian", nc.arm_hand_jacobian, kw, stacked, names=names)


def analysis_ok(a):
    finite(a.to_dict())
    for arr in (a.null_G, a.null_Gt, a.null_J, a.null_Jt, a.uncontrollable_internal):
        assert arr.ndim == 2
        finite(arr)


@FUZZ
@given(st.data())
def test_analyze_grasp_manipulability_arm_hand(data):
    rtol = st.one_of(number, st.sampled_from([1e-9, 1e-3, 0.5, 1.0, 2.0]))
    kw, names = mutate(data, dict(G=G, J=J, rtol=1e-9),
                       dict(G=array_arg((6, 9), 10.0), J=array_arg((9, 9), 10.0), rtol=rtol), {"G": ["J"], "J": ["G"]})
    call("analyze_grasp", nc.analyze_grasp, kw, analysis_ok, names=names)

    def manip_ok(m):
        assert m.eigenvalues.shape == (m.axes.shape[0],) and m.sigma == m.eigenvalues[-1]
        finite([m.eigenvalues, m.axes, m.sigma])

    # Documented: ValueError when C_theta^T C_theta is singular.
    call("manipulability", nc.manipulability, kw, manip_ok, names=names + ("singular", "kinematically"))
    kw, names = mutate(data, dict(G=G, J_hand=J, J_arm=np.ones((9, 1)), rtol=1e-9),
                       dict(G=array_arg((6, 9)), J_hand=array_arg((9, 9)), J_arm=array_arg((9, 1)), rtol=rtol),
                       {"G": ["J"], "J_hand": ["J", "G"], "J_arm": ["J"]})

    def aho_ok(r):
        analysis_ok(r.hand), analysis_ok(r.arm_hand)
        finite(r.to_dict())

    call("analyze_arm_hand", nc.analyze_arm_hand, kw, aho_ok, names=names)


@FUZZ
@given(st.data())
def test_line1_position(data):
    kw, names = mutate(data, dict(v_x=-3.0, dt_max=0.035, x_c=0.07), dict(v_x=number, dt_max=number, x_c=number))
    call("line1_position", nc.line1_position, kw, lambda r: None, names=names)


# ------------------------------------------------------------------ the hand
LINK, FINGER = st.one_of(st.sampled_from(HAND.link_names), name), st.one_of(st.sampled_from(HAND.finger_names), name)
QS = array_arg((9,), 3.0)


@FUZZ
@given(st.data())
def test_hand_kinematics(data):
    aliases = {"link": ["link"], "finger": ["finger"], "point": ["point"]}
    for method, valid, strategies, ok in [
        ("link_pose", dict(q=Q, link="finger2_distal"), dict(q=QS, link=LINK), shaped(4, 4)),
        ("point_position", dict(q=Q, link=3, point=(0, 0, 0)), dict(q=QS, link=LINK, point=array_arg((3,))),
         shaped(3)),
        ("point_jacobian", dict(q=Q, link="finger2_tip", point=(0, 0, 0)),
         dict(q=QS, link=LINK, point=array_arg((3,))), shaped(3, 9)),
        ("angular_jacobian", dict(q=Q, link=5), dict(q=QS, link=LINK), shaped(3, 9)),
        ("fingertip_center", dict(q=Q, finger=1), dict(q=QS, finger=FINGER), shaped(3)),
        ("collision_primitives", dict(q=Q), dict(q=QS), finite),
    ]:
        kw, names = mutate(data, valid, strategies, aliases)
        call(f"Hand.{method}", getattr(HAND, method), kw, ok, names=names)


@FUZZ
@given(st.data())
def test_hand_ik_jacobian_clearance(data):
    # fingertip_ik documents ValueError for an unreachable point (its reason names why).
    kw, names = mutate(data, dict(finger="finger2", contact_point=(0.07, 0.02, 0.02), normal=(0, -0.6, -0.8), q0=None),
                       dict(finger=FINGER, contact_point=array_arg((3,), 0.2), normal=array_arg((3,)),
                            q0=QS), {"finger": ["finger"], "contact_point": ["unreachable", "limit", "residual"],
                                     "normal": ["unreachable", "zero", "limit", "residual"]})
    call("Hand.fingertip_ik", HAND.fingertip_ik, kw, shaped(9), names=names)
    fingers = st.one_of(st.lists(FINGER, max_size=4), JUNK)
    kw, names = mutate(data, dict(q=Q, fingers=[0, 1, 2], points=PTS + [0.07, 0, 0], normals=NRM, models=HF),
                       dict(q=QS, fingers=fingers, points=array_arg((3, 3)), normals=array_arg((3, 3)), models=MODELS),
                       {"fingers": ["finger"], "models": ["contact model"], "points": ["contact point", "normals"],
                        "normals": ["contact point", "normal"]})
    call("Hand.hand_jacobian", HAND.hand_jacobian, kw, shaped(), names=names)
    kw, names = mutate(data, dict(q=Q, ball_center=(0.07, 0, 0), ball_radius=0.031, touching=None),
                       dict(q=QS, ball_center=array_arg((3,)), ball_radius=number,
                            touching=st.one_of(st.lists(FINGER, max_size=3), JUNK)),
                       {"touching": ["finger", "sequence", "iterable"], "ball_radius": ["radius"]})
    call("Hand.clearance", HAND.clearance, kw, finite, names=names)


# ------------------------------------------------------------------ the world
WORLD_OPTIONS = ["ball_radius", "ball_mass", "ball_restitution", "ball_friction", "table_top_z", "table_restitution",
                 "release_position", "release_velocity", "dt", "gravity", "q_initial", "servo_bandwidth_hz"]


def world_ok(w):
    w.step(3)
    finite([w.time, w.ball_position, w.ball_velocity, w.ball_spin, w.q, w.qd])
    for c in w.contacts():
        finite([c.point, c.normal, c.normal_force, c.depth])


@FUZZ
@given(st.data())
def test_world_options(data):
    key = data.draw(st.sampled_from(WORLD_OPTIONS + ["bogus_option"]), label="option")
    vector = key in ("release_position", "release_velocity", "gravity", "q_initial")
    value = data.draw(array_arg((9,) if key == "q_initial" else (3,), 3.0) if vector else number, label="value")
    aliases = {key: [key, "restitution", "friction", "table", "servo", "release", "ball", "dt", "gravity"]}
    call("World(**options)", lambda **kw: nc.World(**kw), {key: value}, world_ok, names=(key, *aliases[key]))
    call("World(hand)", lambda hand: nc.World(hand), dict(hand=data.draw(JUNK, label="hand")), world_ok,
         names=("hand",))


WORLD = nc.World()


@FUZZ
@given(st.data())
def test_world_methods(data):
    WORLD.reset()
    kw, names = mutate(data, dict(position=(0.5, 0, 0.1), velocity=(-2, 0, 0), spin=(0, 0, 0)),
                       dict(position=array_arg((3,)), velocity=array_arg((3,), 5.0), spin=array_arg((3,), 50.0)),
                       {"position": ["ball"], "velocity": ["ball"], "spin": ["ball"]})
    call("World.set_ball", WORLD.set_ball, kw, lambda r: world_ok(WORLD), names=names)
    for method in ("set_joint_targets", "set_hand_state"):
        kw, names = mutate(data, dict(q=Q), dict(q=QS))
        call(f"World.{method}", getattr(WORLD, method), kw, lambda r: world_ok(WORLD), names=names)
    n = data.draw(st.one_of(st.integers(-3, 20), JUNK), label="n")
    call("World.step", WORLD.step, dict(n=n), lambda r: world_ok(WORLD), names=("step", "n", "incompatible"))
    call("world_scene", nc.world_scene, dict(world=data.draw(st.one_of(st.just(WORLD), JUNK))),
         lambda s: None, names=("world", "incompatible"))


# ------------------------------------------------------------------ vision
CAM = nc.Camera()
POSE = CAM.pose


def camera_ok(c):
    assert isinstance(c, nc.Camera) and 1 <= c.width <= 8192 and 1 <= c.height <= 8192
    finite([c.fx, c.fy, c.cx, c.cy, c.K, c.pose])


@FUZZ
@given(st.data())
def test_camera_constructors(data):
    size = st.one_of(st.integers(-5, 300), st.sampled_from([0, 10**5, 2**31, 2**70]), JUNK)
    kw, names = mutate(data, dict(fx=None, fy=None, cx=None, cy=None, width=None, height=None, pose=None, color=None),
                       dict(fx=number, fy=number, cx=number, cy=number, width=size, height=size,
                            pose=st.one_of(array_arg((4, 4)), st.just(POSE + 0.0)), color=JUNK),
                       {"pose": ["rotation", "transform"], "color": ["color", "bool"]})
    call("Camera()", lambda **k: nc.Camera(**k), kw, camera_ok, names=names)
    kw, names = mutate(data, dict(eye=(0.3, -1, 0), target=(0.3, 0, 0), up=(0, 0, 1), width=64, height=64,
                                  fov_y=0.7, color=False),
                       dict(eye=array_arg((3,)), target=array_arg((3,)), up=array_arg((3,)), width=size, height=size,
                            fov_y=number), {"target": ["eye", "up"], "eye": ["target", "up"], "up": ["up"]})
    call("Camera.look_at", nc.Camera.look_at, kw, camera_ok, names=names)
    kw, names = mutate(data, dict(width=64, height=64), dict(width=size, height=size))
    call("Camera.high_speed", nc.Camera.high_speed, kw, camera_ok, names=names)


@FUZZ
@given(st.data())
def test_camera_methods(data):
    def project_ok(r):
        # Documented: points not in front of the camera project to NaN; no inf for points within 1 km.
        P = np.asarray(kw["points"], dtype=float).reshape(-1, 3)
        front = CAM.in_front(P)
        uv = np.asarray(r).reshape(-1, 2)
        sane = front & (np.abs(P) < 1e3).all(axis=1)
        assert np.isfinite(uv[sane]).all() and np.isnan(uv[~front]).all()

    kw, names = mutate(data, dict(points=PTS + [0.3, 0, 0]), dict(points=array_arg((3, 3))))
    call("Camera.project", CAM.project, kw, project_ok, names=names)
    call("Camera.in_front", CAM.in_front, kw, lambda r: None, names=names)
    kw, names = mutate(data, dict(u=128.0, v=100.0), dict(u=number, v=number), {"u": ["v"], "v": ["u"]})
    call("Camera.ray", CAM.ray, kw, finite, names=names)
    kw, names = mutate(data, dict(center=(0.3, 0, 0), radius=0.031), dict(center=array_arg((3,)), radius=number))
    call("Camera.sphere_image", CAM.sphere_image, kw, lambda d: finite(d) if d["valid"] else None, names=names)


PRIMS = {"spheres": dict(center=(0.3, 0, 0), radius=0.031, color=255),
         "capsules": dict(a=(0.3, 0, 0), b=(0.4, 0, 0), radius=0.01, color=100),
         "boxes": dict(pose=np.eye(4), size=(0.1, 0.1, 0.1), color=80)}
PRIM_STRATEGIES = {"center": array_arg((3,)), "radius": number, "color": st.one_of(number, array_arg((3,), 300.0)),
                   "a": array_arg((3,)), "b": array_arg((3,)), "pose": array_arg((4, 4)), "size": array_arg((3,)),
                   "id": integer, "dynamic": JUNK, "velocity": array_arg((3,)), "typo": number}


def render_ok(img, camera=CAM):
    assert img.dtype == np.uint8 and img.shape[:2] == (camera.height, camera.width)


@FUZZ
@given(st.data())
def test_scene_and_render(data):
    kind = data.draw(st.sampled_from(sorted(PRIMS)), label="kind")
    valid = dict(PRIMS[kind])
    keys = [k for k in PRIM_STRATEGIES if k in valid or k in ("id", "dynamic", "typo")
            or (k == "velocity" and kind == "spheres")]
    entry, names = mutate(data, valid, {k: PRIM_STRATEGIES[k] for k in keys},
                          {k: ["scene", "rotation", "transform", "incompatible"] for k in keys})
    d = {"background": data.draw(st.one_of(st.just(20), number, array_arg((3,), 300.0)), label="background"),
         kind: [entry]}
    scene = call("Scene.from_dict", nc.Scene.from_dict, dict(d=d), lambda s: None,
                 names=names + ("background", "unknown key", "id", "dynamic", "bool", "int"))
    # render() validates the scene too (sizes, colours, orthonormal poses).
    noise = st.one_of(st.just(0.0), st.floats(0, 40), number)
    kw, rnames = mutate(data, dict(camera=CAM, scene=d, noise_std=0.0, seed=0, exposure=0.0, subframes=4),
                        dict(noise_std=noise, seed=integer, exposure=st.one_of(st.floats(0, 0.02), number),
                             subframes=integer, scene=st.one_of(st.just(d), JUNK)), max_changed=2)
    call("render", nc.render, kw, render_ok, names=names + rnames + ("background", "unknown key", "scene", "int"))
    if scene is not None:
        r = nc.Renderer(CAM, seed=1)
        call("Renderer.render", r.render, dict(scene=scene, noise_std=kw["noise_std"]), render_ok,
             names=names + ("noise_std", "incompatible", "scene", "background"))
        s = nc.Scene()
        call("Scene.move_sphere", s.move_sphere, dict(index=data.draw(integer), center=data.draw(array_arg((3,)))),
             lambda r: None, errors=(ValueError, TypeError, IndexError), names=("index", "center", "incompatible"))


IMAGE = CAM.render(nc.World())


@FUZZ
@given(st.data())
def test_blob_tracker(data):
    kw, names = mutate(data, dict(camera=CAM, ball_radius=0.031, threshold=80.0, polarity="bright",
                                  plane_point=(0, 0, 0), plane_normal=(0, 1, 0)),
                       dict(ball_radius=number, threshold=number, polarity=name, plane_point=array_arg((3,)),
                            plane_normal=array_arg((3,)), camera=JUNK), {"ball_radius": ["radius"]})
    tracker = call("BlobTracker()", lambda **k: nc.BlobTracker(**k), kw, lambda t: None, names=names)
    tracker = nc.BlobTracker(CAM)
    image = data.draw(st.one_of(st.just(IMAGE), st.just(IMAGE.T.copy()), st.just(np.asfortranarray(IMAGE)),
                                st.just(IMAGE[:, ::-1]), st.just(IMAGE.astype(np.float64)),
                                st.just(np.zeros((256, 256, 4), np.uint8)), st.just(np.full((256, 256, 3), 255, np.uint8)),
                                st.just(np.zeros((10**3, 10**3), np.uint8)), arrays_u8(), JUNK), label="image")

    def measured(m):
        if m.found:
            finite([m.u, m.v, m.confidence, m.world])
            assert 0 <= m.confidence <= 1

    call("BlobTracker.update", tracker.update, dict(image=image), measured, names=("image",))


def arrays_u8():
    from fuzzing import arrays  # noqa: PLC0415
    return arrays().map(lambda a: a.astype(np.uint8) if a.dtype.kind in "fiub" else a)


@FUZZ
@given(st.data())
def test_triangulate(data):
    other = nc.Camera.look_at((0.3, -0.8, 0.6), (0.3, 0, 0))
    X = np.array([0.3, 0.0, 0.05])
    kw, names = mutate(data, dict(camera_a=CAM, uv_a=CAM.project(X), camera_b=other, uv_b=other.project(X)),
                       dict(uv_a=array_arg((2,), 300.0), uv_b=array_arg((2,), 300.0), camera_a=JUNK, camera_b=JUNK),
                       {"uv_a": ["ray", "behind", "parallel"], "uv_b": ["ray", "behind", "parallel"]})
    call("triangulate", nc.triangulate, kw, shaped(3), names=names)


# ------------------------------------------------------------------ planning and trials
@FUZZ
@given(st.data())
def test_plan_catch_grasps(data):
    # One height and few evaluations keep a plan to milliseconds.
    zs = st.one_of(st.just([0.0]), st.lists(floats_small(), min_size=0, max_size=2), JUNK, array_arg((1,)))
    kw, names = mutate(data, dict(hand=HAND, z_c=[0.0], max_evaluations=10, x_c=0.07),
                       dict(hand=JUNK, z_c=zs, max_evaluations=integer.filter(lambda n: not isinstance(n, int) or n < 50),
                            x_c=number, ball_radius=number, offset_limit_deg=number, model=MODELS,
                            ball_speed_x=number, primary_angles_deg=st.one_of(array_arg((3,), 180.0), JUNK)),
                       {"model": ["contact model"]})

    def plan_ok(p):
        assert len(p.candidates) == (21 if kw["z_c"] is None else len(np.ravel(kw["z_c"])))  # None: the default
        for c in p.feasible:
            finite([c.sigma, c.q_goal, c.contact_points, c.contact_normals])

    call("plan_catch_grasps", nc.plan_catch_grasps, kw, plan_ok, names=names)


def floats_small():
    return st.floats(-0.05, 0.05) | st.sampled_from([math.nan, math.inf, 1e308])


SCENARIO = nc.load_scenario()


@FUZZ
@given(st.data())
def test_run_trial_scene_at_and_summary_with_bad_arguments(data):
    seed = st.one_of(st.integers(-(2**70), 2**70), JUNK, st.just(np.int64(3)))
    kw, names = mutate(data, dict(scenario=SCENARIO, seed=0), dict(scenario=JUNK, seed=seed), max_changed=1)
    if kw["scenario"] is None and isinstance(kw["seed"], int) and 0 <= kw["seed"] < 2**64:
        kw["seed"] = -1  # None is the documented default scenario: that case is a real trial, run elsewhere
    def trial_ok(r):
        assert isinstance(r.outcome, nc.Outcome), r.outcome

    call("run_trial", nc.run_trial, kw, trial_ok,
         names=names + ("mode", "incompatible", "integer"))
    def junk_accepted(d):
        pytest.fail(f"trial_summary accepted junk and returned {d!r}")

    call("trial_summary", nc.trial_summary, dict(result=data.draw(JUNK, label="result")), junk_accepted,
         errors=(ValueError, TypeError, AttributeError), names=("result", "attribute", "int", "float"))
    kw, names = mutate(data, dict(scenario=SCENARIO, hand=HAND, q=Q, ball=(0.3, 0, 0), presentation=False),
                       dict(scenario=JUNK, hand=JUNK, q=QS, ball=array_arg((3,)), presentation=JUNK))
    call("scene_at", nc.scene_at, kw, lambda s: None, names=names)
    call("Scenario.with_mode", SCENARIO.with_mode, dict(mode=data.draw(name, label="mode")), lambda s: None,
         names=("mode", "incompatible"))
    call("Plan.nearest", PLAN.nearest, dict(z=data.draw(number, label="z")), lambda i: None,
         names=("z", "must be", "float"))


PLAN = nc.plan_catch_grasps(HAND, z_c=[-0.01, 0.0, 0.01], max_evaluations=20)


@FUZZ
@given(data=st.data())
def test_plan_from_dict_and_load(data, tmp_path_factory):
    d = PLAN.to_dict()
    key = data.draw(st.sampled_from(sorted(d) + ["candidates.0"]), label="key")
    bad = data.draw(st.one_of(JUNK, st.just("delete")), label="value")
    if key == "candidates.0":
        d["candidates"] = [dict(d["candidates"][0], z_c=bad)] if bad != "delete" else [{}]
    elif bad == "delete":
        d.pop(key)
    else:
        d[key] = bad
    path = tmp_path_factory.mktemp("plan") / "plan.json"
    import json  # noqa: PLC0415
    path.write_text(json.dumps(d, default=repr))
    # Documented: Plan.load raises ValueError for a file it cannot read as a plan.
    call("Plan.load", nc.Plan.load, dict(path=path), lambda p: None, errors=(ValueError,),
         names=("cannot read a plan",))


# ------------------------------------------------------------------ the hand on an arm
ARM_HAND = nc.ArmHand.default()
QA = st.one_of(array_arg((3,), 0.1), array_arg((3,)))


def _set_arm_q(value):
    ARM_HAND.arm_q = value
    return ARM_HAND.arm_q


@FUZZ
@given(st.data())
def test_arm_hand_kinematics(data):
    ARM_HAND.arm_q = np.zeros(3)
    call("ArmHand.arm_q", _set_arm_q, dict(value=data.draw(QA, label="arm_q")), shaped(3),
         names=("arm_q", "q_a", "incompatible"))
    fingers = st.one_of(st.lists(FINGER, max_size=4), JUNK)
    for method in ("arm_jacobian", "arm_hand_jacobian"):
        kw, names = mutate(data, dict(q=Q, fingers=[0, 1, 2], points=PTS + [0.07, 0, 0], normals=NRM, models=HF),
                           dict(q=QS, fingers=fingers, points=array_arg((3, 3)), normals=array_arg((3, 3)),
                                models=MODELS),
                           {"fingers": ["finger"], "models": ["contact model"], "points": ["contact point", "normals"],
                            "normals": ["contact point", "normal"]})
        call(f"ArmHand.{method}", getattr(ARM_HAND, method), kw, shaped(), names=names)


@FUZZ
@given(st.data())
def test_arm_hand_loaders(data):
    arm = nc.NDA_ARM_URDF.read_text()
    hand = nc.NDA_HAND_URDF.read_text()
    cut = data.draw(st.integers(0, len(arm)), label="cut")
    junk = data.draw(st.one_of(st.text(max_size=40), st.sampled_from(["<robot>", "</robot>", "<robot name='x'/>"])),
                     label="junk")
    for target, fn, kw in [
        ("compose_urdf", nc.compose_urdf, dict(arm_xml=arm[:cut] + junk, hand_xml=hand)),
        ("ArmHand.from_urdf_string", nc.ArmHand.from_urdf_string, dict(xml=arm[:cut] + junk, hand_xml=hand)),
        ("ArmHand.from_urdf_string(hand)", nc.ArmHand.from_urdf_string, dict(xml=arm, hand_xml=hand[:cut] + junk)),
    ]:
        call(target, fn, kw, lambda r: None, names=("urdf", "robot", "arm", "link", "joint", "xml", "malformed"))


@FUZZ
@given(st.data())
def test_plan_arm_hand_grasp(data):
    kw, names = mutate(data, dict(ball_center=(0.07, 0.0, 0.0), model="hard_finger", max_evaluations=3),
                       dict(ball_center=array_arg((3,), 0.1), model=MODELS, max_evaluations=integer,
                            objective=st.one_of(st.sampled_from(["hand", "arm_hand", "x"]), JUNK),
                            require=st.one_of(st.lists(st.sampled_from(["not_defective", "graceful"]), max_size=2),
                                              JUNK)),
                       {"model": ["contact model"], "ball_center": ["ball_center", "finite"],
                        "max_evaluations": ["max_evaluations"], "objective": ["objective"],
                        "require": ["properties", "require", "iterable"]})
    kw.setdefault("max_evaluations", 3)
    call("plan_arm_hand_grasp", lambda **k: nc.plan_arm_hand_grasp(ARM_HAND, **k), kw, lambda r: None, names=names)


ARM_WORLD = nc.World(ARM_HAND)


@FUZZ
@given(st.data())
def test_arm_world_methods(data):
    ARM_WORLD.reset()
    for method in ("set_arm_targets", "set_arm_state"):
        value = data.draw(QA, label=method)
        call(f"World.{method}", getattr(ARM_WORLD, method), dict(arm_q=value),
             lambda r: (ARM_WORLD.step(3), finite([ARM_WORLD.arm_q, ARM_WORLD.arm_qd])),
             names=("arm_q", "q_a", "incompatible"))
