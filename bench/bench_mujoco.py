"""The catching scene's physics in MuJoCo, beside ndacatch's Bullet world and pybullet.

`MujocoScene` is what a MuJoCo user would build for the same tick's physics:

- the hand from the same URDF (`mujoco.MjSpec.from_file`, MuJoCo's URDF importer: the
  collision shapes, the links' inertias, a fixed base), its revolute joints driven by
  position actuators with the gains of ndacatch's default servo (world.hpp ServoOptions: 40 Hz
  bandwidth, damping ratio 1, on each joint's inertia at the start) within the URDF efforts
  (ndacatch's motor model, which limits speed and torque further, is not rebuilt here);
- the 62 mm ball (the scenario's radius and mass, a free joint, its release state and spin),
  the fingertip friction of the scenario's [contact] section;
- contacts between the ball and the hand only (contype/conaffinity): no hand self-collision
  and no table, whose bounce ndacatch computes analytically; as on the pybullet side the ball is
  set to ndacatch's post-bounce state 3 ticks after the bounce (outside the timing);
- a 1 ms step (`mj_step`, implicitfast integrator, MuJoCo's default Newton solver), the joint
  targets ndacatch's controller produced for the same throw written to `ctrl` before each step.

mujoco comes with the `bench` extra (`.venv/bin/pip install mujoco`); `missing()` says so
when it is absent. Run through `python bench/run.py --suite sim`.
"""

from __future__ import annotations

import time

import numpy as np

SERVO_BANDWIDTH_HZ = 40.0  # cpp/include/ndacatch/sim/world.hpp ServoOptions::bandwidth_hz
SERVO_DAMPING_RATIO = 1.0  # ServoOptions::damping_ratio
BALL_GROUP, HAND_GROUP = 2, 1  # contype / conaffinity bits: the ball touches the hand, nothing else touches


def missing() -> str | None:
    """None when mujoco imports, else what is missing and how to get it."""
    try:
        import mujoco  # noqa: F401, PLC0415
    except ImportError:
        return "mujoco not installed (.venv/bin/pip install mujoco)"
    return None


def fingertip_friction(path=None) -> float:
    """The scenario's [contact] fingertip_friction (WorldOptions' default 1.0 without one)."""
    import tomllib  # noqa: PLC0415

    from ndacatch.catching import DEFAULT_SCENARIO  # noqa: PLC0415

    with open(path or DEFAULT_SCENARIO, "rb") as fh:
        return float(tomllib.load(fh).get("contact", {}).get("fingertip_friction", 1.0))


class MujocoScene:
    """The scenario's hand and ball in MuJoCo, contacts between the ball and the hand only."""

    def __init__(self, params: dict, urdf_path, q_initial=None, friction: float = 1.0):
        """Build the model of `params` (bench_pybullet.scene_params) with the hand of `urdf_path`."""
        import mujoco  # noqa: PLC0415

        from ndacatch import Hand  # noqa: PLC0415

        self.mj = mujoco
        hand = Hand.from_urdf(str(urdf_path))
        self.efforts = dict(zip(hand.joint_names, map(float, hand.effort_limits)))  # the URDF's, as ndacatch reads them
        spec = mujoco.MjSpec.from_file(str(urdf_path))
        spec.option.timestep = 1e-3
        spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
        spec.option.gravity = [0.0, 0.0, -9.81]
        for g in spec.geoms:
            g.contype, g.conaffinity = HAND_GROUP, 0  # the hand's geoms touch only what has the hand's bit
            g.friction = [friction, 0.005, 0.0001]
        b = params["ball"]
        ball = spec.worldbody.add_body(name="ball", pos=params["release"]["position"])
        ball.add_freejoint(name="ball")
        ball.add_geom(name="ball", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[b["radius"], 0, 0], mass=b["mass"],
                      contype=BALL_GROUP, conaffinity=HAND_GROUP, friction=[friction, 0.005, 0.0001])
        self.joints = [j.name for j in spec.joints if j.type == mujoco.mjtJoint.mjJNT_HINGE]
        self.actuators = [spec.add_actuator(name=f"{j}_servo", target=j, trntype=mujoco.mjtTrn.mjTRN_JOINT)
                          for j in self.joints]
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        m, d = self.model, self.data
        self.qpos = np.array([m.jnt_qposadr[m.joint(j).id] for j in self.joints])
        if q_initial is not None:
            d.qpos[self.qpos] = q_initial
        self._set_gains(spec)
        self.ball_qpos = m.jnt_qposadr[m.joint("ball").id]
        self.ball_dof = m.jnt_dofadr[m.joint("ball").id]
        self.ball_geom = m.geom("ball").id
        self.set_ball(params["release"]["position"], params["release"]["velocity"], params["release"]["spin"])

    def _set_gains(self, spec) -> None:
        """Position servos of 40 Hz bandwidth, critically damped, on each joint's inertia now."""
        mj, m, d = self.mj, self.model, self.data
        mj.mj_forward(m, d)
        dense = np.zeros((m.nv, m.nv))
        mj.mj_fullM(m, d, dense)  # MuJoCo 4: (model, data, out)
        w = 2 * np.pi * SERVO_BANDWIDTH_HZ
        for a, j in zip(self.actuators, self.joints):
            jid = m.joint(j).id
            inertia = dense[m.jnt_dofadr[jid], m.jnt_dofadr[jid]]
            a.set_to_position(kp=inertia * w * w, kv=2 * SERVO_DAMPING_RATIO * inertia * w)
            a.forcelimited, a.forcerange = True, [-self.efforts[j], self.efforts[j]]
        qpos = d.qpos.copy()
        self.model = spec.compile()
        self.data = mj.MjData(self.model)
        self.data.qpos[:] = qpos

    def control(self, q_target) -> None:
        """The joint targets, for the next step."""
        self.data.ctrl[:] = q_target

    def physics(self) -> None:
        """One 1 ms step."""
        self.mj.mj_step(self.model, self.data)

    def ball_position(self) -> np.ndarray:
        """The ball's centre now (world, m)."""
        return self.data.qpos[self.ball_qpos:self.ball_qpos + 3].copy()

    def set_ball(self, position, velocity, spin) -> None:
        """Put the ball at a position with a velocity and spin (world frame)."""
        d = self.data
        d.qpos[self.ball_qpos:self.ball_qpos + 7] = [*position, 1.0, 0.0, 0.0, 0.0]
        d.qvel[self.ball_dof:self.ball_dof + 6] = [*velocity, *spin]  # a free joint's angular velocity: body = world frame at identity

    def hand_contacts(self) -> int:
        """The number of ball-hand contacts now."""
        c = self.data.contact[: self.data.ncon]
        return int(np.count_nonzero((c.geom1 == self.ball_geom) | (c.geom2 == self.ball_geom)))


def run_steps(params: dict, urdf_path, q_targets, q_initial=None, resync=None, friction: float = 1.0) -> dict:
    """len(q_targets) steps of the MuJoCo scene: per-step times (us) of `mj_step` alone, the wall
    time of the loop (with the ctrl writes), the steps with ball-hand contact and the final ball
    position; `resync` as in bench_pybullet.run_ticks."""
    scene = MujocoScene(params, urdf_path, q_initial, friction)
    clock = time.perf_counter
    n = len(q_targets)
    times = np.empty(n)
    contact_steps = 0
    overhead = 0.0
    wall0 = clock()
    for i in range(n):
        if resync is not None and i == resync[0]:
            t = clock()
            scene.set_ball(*resync[1:])
            overhead += clock() - t
        scene.control(q_targets[i])
        t0 = clock()
        scene.physics()
        t1 = clock()
        times[i] = (t1 - t0) * 1e6
        contact_steps += scene.hand_contacts() > 0
        overhead += clock() - t1
    wall = clock() - wall0 - overhead
    bad = int(scene.data.warning[scene.mj.mjtWarning.mjWARN_BADQACC].number)
    return {"times": times, "wall_s": wall, "steps": n, "contact_steps": contact_steps,
            "ball_final": scene.ball_position().tolist(), "unstable_steps": bad}


def physics_block(scenario, logged, urdf_path) -> dict:
    """The MuJoCo side of the sim suite: the throws `logged` ((TrialResult with logs, ticks) pairs)
    replayed step by step; physics statistics as bench_compare.stats, or {'not_run': why}."""
    import bench_compare  # noqa: PLC0415
    import bench_pybullet  # noqa: PLC0415

    why = missing()
    if why is not None:
        return {"not_run": why}
    import mujoco  # noqa: PLC0415

    params = bench_pybullet.scene_params(scenario)
    friction = fingertip_friction()
    times, wall, steps, contact, unstable = [], 0.0, 0, 0, 0
    for result, n in logged:
        resync = bench_pybullet.after_bounce(result.ball_true, params["ball"]["radius"])
        r = run_steps(params, urdf_path, result.q_target[:n], result.q[0], resync, friction)
        times.extend(r["times"])
        wall += r["wall_s"]
        steps += r["steps"]
        contact += r["contact_steps"]
        unstable += r["unstable_steps"]
    return {"physics": bench_compare.stats(times), "wall_us_per_step": wall / steps * 1e6, "steps": steps,
            "contact_steps": contact, "unstable_steps": unstable, "version": mujoco.__version__}


def markdown(s: dict) -> list[str]:
    """The sim suite's physics-per-step table: ndacatch's Bullet world, pybullet and MuJoCo."""
    mj, nd, pb = s.get("mujoco"), s["ndacatch"]["physics"], s.get("pybullet", {})
    if mj is None:
        return []
    lines = ["### Physics per step: ndacatch's Bullet world, pybullet and MuJoCo", "",
             "The same throws, hand URDF, ball and 1 ms step, in one run; microseconds per step "
             "(the ndacatch and pybullet columns are the physics rows above).", ""]
    if "not_run" in mj:
        return lines + [f"MuJoCo: **not run**: {mj['not_run']}.", ""]
    rows = [("ndacatch (Bullet multibody, C++)", nd)]
    if "physics" in pb:
        rows.append((f"pybullet {pb.get('versions', {}).get('pybullet', '')} `stepSimulation`", pb["physics"]))
    rows.append((f"MuJoCo {mj['version']} `mj_step`", mj["physics"]))
    lines += ["| engine | median | p99 | median / ndacatch |", "|---|---|---|---|"]
    for name, st in rows:
        lines.append(f"| {name} | {st['median']:.1f} | {st['p99']:.1f} | {st['median'] / nd['median']:.2f}x |")
    lines += ["", f"MuJoCo: {mj['steps']} steps, the ball touching the hand in {mj['contact_steps']} of them, "
              f"{mj['unstable_steps']} unstable (MuJoCo's bad-acceleration warning); wall "
              f"{mj['wall_us_per_step']:.1f} us per step with the `ctrl` writes. As built in bench/bench_mujoco.py: "
              "the URDF read by MuJoCo's importer (`MjSpec.from_file`), position actuators with ndacatch's "
              "servo gains (40 Hz, damping ratio 1) within the URDF efforts, contacts between the ball and the "
              "hand only (contype/conaffinity), the implicitfast integrator and MuJoCo's default Newton "
              "solver; the table bounce is ndacatch's post-bounce state set 3 steps after it, as on the pybullet "
              "side. MuJoCo's contacts are soft (solref/solimp), so the ball's bounce off the fingers is not "
              "Bullet's restitution model: the column compares the cost of a step of the same scene, not "
              "the same trajectory.", ""]
    return lines
