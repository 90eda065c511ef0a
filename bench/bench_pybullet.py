"""The catching scene built the way a user without ndacatch would: pybullet + OpenCV.

One tick of `PybulletScene` is the equivalent of one ndacatch tick:

- physics: `stepSimulation()` at 1 kHz (one 1 ms step, 10 solver iterations like
  ndacatch's Bullet world) with the hand from the same URDF (`loadURDF`, fixed base), the
  62 mm ball (the scenario's mass, restitution, frictions, release state and spin, no
  damping), the table and the backdrop as static boxes of the same size;
- render: `getCameraImage` with ER_TINY_RENDERER in DIRECT mode (no GUI, no GPU) at the
  scenario camera's resolution, from the same eye, target and field of view as ndacatch's
  camera, every tick (the camera runs at 1 kHz), into a numpy array;
- track: OpenCV's Python bindings, the same algorithm as ndacatch's tracker: gray
  conversion, threshold + `cv2.moments` in a window around the last estimate, a whole-frame
  `cv2.findContours` to acquire or re-acquire, the pixel turned into a point on y = 0;
- control: `setJointMotorControlArray` (POSITION_CONTROL within the URDF efforts) toward
  the joint targets that ndacatch's phase controller produced for the same throw (replayed
  from its log: the pybullet side has no controller of its own).

pybullet and opencv-python-headless come with the `bench` extra
(`.venv/bin/pip install pybullet opencv-python-headless`); `missing()` says which is absent. Run through
`python bench/run.py --suite sim`.
"""

from __future__ import annotations

import math
import time

import numpy as np

# Gray levels of ndacatch's scene (cpp/include/ndacatch/trial/world_scene.hpp SceneColors).
COLORS = {"ball": 235, "hand": 70, "palm": 55, "table": 45, "backdrop": 25}


def missing() -> str | None:
    """None when pybullet and cv2 import, else what is missing and how to get it."""
    absent = []
    for name in ("pybullet", "cv2"):
        try:
            __import__(name)
        except ImportError:
            absent.append({"pybullet": "pybullet", "cv2": "opencv-python-headless"}[name])
    if not absent:
        return None
    return f"{' and '.join(absent)} not installed (.venv/bin/pip install pybullet opencv-python-headless)"


# WorldOptions' defaults (cpp/include/ndacatch/sim/world.hpp), for keys a scenario file leaves out.
DEFAULTS = {"ball": {"mass": 0.05, "restitution": 0.85, "friction": 0.9, "rolling_friction": 1e-4,
                     "spinning_friction": 1e-4},
            "table": {"restitution": 1.0, "friction": 0.9}}


def scene_params(scenario, path=None) -> dict:
    """The physical parameters of a scenario: release state, ball radius and table height from
    the Scenario; mass, restitutions and frictions (not exposed by the binding) from its TOML."""
    import tomllib  # noqa: PLC0415  (Python >= 3.11; older ones get the defaults)

    from ndacatch.catching import DEFAULT_SCENARIO  # noqa: PLC0415

    try:
        with open(path or DEFAULT_SCENARIO, "rb") as fh:
            toml = tomllib.load(fh)
    except (ImportError, OSError):
        toml = {}
    out = {k: {**v, **{kk: float(vv) for kk, vv in toml.get(k, {}).items() if kk in v}} for k, v in DEFAULTS.items()}
    pos, vel, spin = scenario.release
    out["ball"]["radius"] = float(scenario.ball_radius)
    out["table"]["top_z"] = float(scenario.table_top_z)
    out["release"] = {"position": list(map(float, pos)), "velocity": list(map(float, vel)),
                      "spin": list(map(float, spin))}
    out["camera"] = camera_geometry(scenario)
    return out


def camera_geometry(scenario) -> dict:
    """Eye, target, up, vertical field of view and size of the scenario's camera. ndacatch's
    camera is Camera.high_speed(width, height): 1 m in front of y = 0, fov_y 40 degrees."""
    return {"eye": (0.275, -1.0, -0.07), "target": (0.275, 0.0, -0.07), "up": (0.0, 0.0, 1.0),
            "fov_deg": 40.0, "width": int(scenario.camera["width"]), "height": int(scenario.camera["height"])}


class Cv2Tracker:
    """Threshold + moments in a window, contours to acquire: ndacatch's algorithm in cv2."""

    def __init__(self, cam: dict, ball_radius: float, threshold: float = 100.0):
        """Track with threshold `threshold` for a ball of `ball_radius` seen by camera `cam`."""
        import cv2  # noqa: PLC0415

        cv2.setNumThreads(1)  # one core per trial, like ndacatch's workers
        self.cv2 = cv2
        self.threshold = threshold
        self.w, self.h = cam["width"], cam["height"]
        self.f = self.h / 2 / math.tan(math.radians(cam["fov_deg"]) / 2)
        # The image of the ball 1 m away: its radius in px sets the window and the minimum area.
        dist = abs(cam["eye"][1])
        self.r_px = self.f * ball_radius / dist
        self.half = int(math.ceil(2.5 * self.r_px)) + 2
        self.min_area = 0.25 * math.pi * self.r_px ** 2
        self.eye = np.asarray(cam["eye"], float)
        self.last = None  # (u, v) of the last estimate, None when lost

    def pixel_to_plane(self, u: float, v: float) -> np.ndarray:
        """The point on y = 0 seen at pixel (u, v) (camera looking along +y, z up)."""
        x_c, y_c = (u - self.w / 2) / self.f, (v - self.h / 2) / self.f
        d = np.array([x_c, 1.0, -y_c])  # camera x = world x, camera z = world y, camera y = -world z
        s = -self.eye[1] / d[1]
        return self.eye + s * d

    def update(self, rgba: np.ndarray):
        """(u, v, world point) of the ball in an H x W x 4 RGBA image, or None when it is not found."""
        cv2 = self.cv2
        gray = cv2.cvtColor(rgba, cv2.COLOR_RGBA2GRAY)
        if self.last is not None:
            u0, v0 = int(self.last[0]), int(self.last[1])
            x0, y0 = max(u0 - self.half, 0), max(v0 - self.half, 0)
            win = gray[y0:min(v0 + self.half, self.h), x0:min(u0 + self.half, self.w)]
            _, b = cv2.threshold(win, self.threshold, 255, cv2.THRESH_BINARY)
            m = cv2.moments(b, binaryImage=True)
            if m["m00"] >= self.min_area:
                self.last = (x0 + m["m10"] / m["m00"] + 0.5, y0 + m["m01"] / m["m00"] + 0.5)
                return (*self.last, self.pixel_to_plane(*self.last))
            self.last = None
        _, b = cv2.threshold(gray, self.threshold, 255, cv2.THRESH_BINARY)
        contours, _ = cv2.findContours(b, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        best = max(contours, key=cv2.contourArea, default=None)
        if best is None or cv2.contourArea(best) < self.min_area:
            return None
        m = cv2.moments(best)
        self.last = (m["m10"] / m["m00"] + 0.5, m["m01"] / m["m00"] + 0.5)
        return (*self.last, self.pixel_to_plane(*self.last))


class PybulletScene:
    """The scenario's world in pybullet (DIRECT mode) with its camera and a cv2 tracker."""

    def __init__(self, params: dict, urdf_path, q_initial=None):
        """Build the scene of `params` in a new DIRECT pybullet connection, the hand from `urdf_path`."""
        import pybullet as p  # noqa: PLC0415

        self.p = p
        self.cid = p.connect(p.DIRECT)
        c = self.cid
        p.setGravity(0, 0, -9.81, physicsClientId=c)
        p.setTimeStep(1e-3, physicsClientId=c)
        # ndacatch's world keeps Bullet's default of 10 solver iterations; pybullet's is 50.
        p.setPhysicsEngineParameter(numSolverIterations=10, numSubSteps=0, physicsClientId=c)
        gray = lambda k: [COLORS[k] / 255.0] * 3 + [1.0]  # noqa: E731

        self.hand = p.loadURDF(str(urdf_path), [0, 0, 0], useFixedBase=True, physicsClientId=c)
        self.joints, self.efforts = [], []
        for j in range(p.getNumJoints(self.hand, physicsClientId=c)):
            info = p.getJointInfo(self.hand, j, physicsClientId=c)
            if info[2] == p.JOINT_REVOLUTE:
                self.joints.append(j)
                self.efforts.append(info[10])
        for link in range(-1, p.getNumJoints(self.hand, physicsClientId=c)):
            p.changeVisualShape(self.hand, link, rgbaColor=gray("palm" if link == -1 else "hand"), physicsClientId=c)
            p.changeDynamics(self.hand, link, lateralFriction=params["ball"]["friction"], linearDamping=0,
                             angularDamping=0, physicsClientId=c)
        if q_initial is not None:
            for j, q in zip(self.joints, q_initial):
                p.resetJointState(self.hand, j, float(q), physicsClientId=c)

        # ndacatch's table: x 0.15 ... 1.2 m, y +-0.3 m, 4 cm thick; the backdrop at y = 0.25 m.
        t = params["table"]
        self.table = self._box([0.525, 0.3, 0.02], [0.675, 0.0, t["top_z"] - 0.02], gray("table"))
        self.backdrop = self._box([1.0, 0.01, 0.6], [0.4, 0.26, 0.0], gray("backdrop"))
        p.changeDynamics(self.table, -1, restitution=t["restitution"], lateralFriction=t["friction"],
                         physicsClientId=c)

        b = params["ball"]
        self.radius = b["radius"]
        col = p.createCollisionShape(p.GEOM_SPHERE, radius=self.radius, physicsClientId=c)
        vis = p.createVisualShape(p.GEOM_SPHERE, radius=self.radius, rgbaColor=gray("ball"), physicsClientId=c)
        rel = params["release"]
        self.ball = p.createMultiBody(b["mass"], col, vis, rel["position"], physicsClientId=c)
        p.changeDynamics(self.ball, -1, restitution=b["restitution"], lateralFriction=b["friction"],
                         rollingFriction=b["rolling_friction"], spinningFriction=b["spinning_friction"],
                         linearDamping=0, angularDamping=0, physicsClientId=c)
        p.resetBaseVelocity(self.ball, rel["velocity"], rel["spin"], physicsClientId=c)

        cam = params["camera"]
        self.cam = cam
        self.view = p.computeViewMatrix(cam["eye"], cam["target"], cam["up"], physicsClientId=c)
        self.proj = p.computeProjectionMatrixFOV(cam["fov_deg"], cam["width"] / cam["height"], 0.1, 3.0,
                                                 physicsClientId=c)
        self.tracker = Cv2Tracker(cam, self.radius)
        self.gains = [0.1] * len(self.joints)  # pybullet's default position gain

    def _box(self, half, center, rgba) -> int:
        """A static box of half extents `half` at `center`."""
        p, c = self.p, self.cid
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=c)
        vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=rgba, physicsClientId=c)
        return p.createMultiBody(0, col, vis, center, physicsClientId=c)

    def close(self) -> None:
        """Disconnect from pybullet."""
        self.p.disconnect(self.cid)

    # --- the four stages of one tick --------------------------------------------------------

    def physics(self) -> None:
        """One 1 ms physics step."""
        self.p.stepSimulation(physicsClientId=self.cid)

    def render(self) -> np.ndarray:
        """The camera image as pybullet returns it: H x W x 4 uint8 RGBA."""
        w, h = self.cam["width"], self.cam["height"]
        img = self.p.getCameraImage(w, h, self.view, self.proj, renderer=self.p.ER_TINY_RENDERER,
                                    flags=self.p.ER_NO_SEGMENTATION_MASK, physicsClientId=self.cid)[2]
        return np.asarray(img, dtype=np.uint8).reshape(h, w, 4)

    def track(self, img):
        """The tracker's ball estimate from one camera image."""
        return self.tracker.update(img)

    def control(self, q_target) -> None:
        """Position control toward the joint targets, within the URDF efforts."""
        self.p.setJointMotorControlArray(self.hand, self.joints, self.p.POSITION_CONTROL,
                                         targetPositions=list(map(float, q_target)), forces=self.efforts,
                                         positionGains=self.gains, physicsClientId=self.cid)

    # --- state ------------------------------------------------------------------------------

    def ball_position(self) -> np.ndarray:
        """The ball's centre now (world, m)."""
        return np.array(self.p.getBasePositionAndOrientation(self.ball, physicsClientId=self.cid)[0])

    def set_ball(self, position, velocity, spin) -> None:
        """Put the ball at a position with a velocity and spin."""
        self.p.resetBasePositionAndOrientation(self.ball, list(position), [0, 0, 0, 1], physicsClientId=self.cid)
        self.p.resetBaseVelocity(self.ball, list(velocity), list(spin), physicsClientId=self.cid)

    def hand_contacts(self) -> int:
        """The number of ball-hand contact points now."""
        return len(self.p.getContactPoints(self.ball, self.hand, physicsClientId=self.cid))


def after_bounce(ball_true: np.ndarray, radius: float, dt: float = 1e-3, lag: int = 3):
    """(tick, position, velocity, spin) of the ball `lag` ticks after its first bounce in an
    ndacatch log (N x 3 true positions), or None if it did not bounce. The velocity is the
    central difference; the ball leaves the table rolling (spin_y = v_x / r)."""
    vz = np.diff(ball_true[:, 2])
    up = np.flatnonzero((vz[:-1] < 0) & (vz[1:] >= 0))
    if up.size == 0 or up[0] + lag + 2 >= len(ball_true):
        return None
    k = int(up[0]) + lag
    v = (ball_true[k + 1] - ball_true[k - 1]) / (2 * dt)
    return k, ball_true[k], v, np.array([0.0, v[0] / radius, 0.0])


def run_ticks(params: dict, urdf_path, q_targets, q_initial=None, progress=None, resync=None) -> dict:
    """Run len(q_targets) ticks of the pybullet scene; per-tick stage times in us, the
    tracker's hits, the ticks with ball-hand contact and the final ball position.

    `resync` = (tick, position, velocity, spin), from `after_bounce`: before that tick the
    ball is set to ndacatch's post-bounce state (outside the timed stages). Bullet's own
    restitution at 1 kHz depends on where the impact falls within a step (ndacatch replaces
    it with an analytic impact model), and without the resync pybullet's ball passes under
    the hand, which would leave pybullet's physics without the contacts ndacatch solves."""
    scene = PybulletScene(params, urdf_path, q_initial)
    clock = time.perf_counter
    n = len(q_targets)
    times = {k: np.empty(n) for k in ("physics", "render", "track", "control")}
    found = contact_ticks = 0
    errors = []  # tracker error on y = 0 (m) against the true ball, every 10th tick
    overhead = 0.0
    wall0 = clock()
    try:
        for i in range(n):
            if resync is not None and i == resync[0]:
                t = clock()
                scene.set_ball(*resync[1:])
                overhead += clock() - t
            t0 = clock()
            scene.physics()
            t1 = clock()
            img = scene.render()
            t2 = clock()
            m = scene.track(img)
            t3 = clock()
            scene.control(q_targets[i])
            t4 = clock()
            times["physics"][i], times["render"][i] = (t1 - t0) * 1e6, (t2 - t1) * 1e6
            times["track"][i], times["control"][i] = (t3 - t2) * 1e6, (t4 - t3) * 1e6
            found += m is not None
            # Checks and the progress bar: outside the timed stages and the wall time.
            if i % 10 == 0:
                contact_ticks += scene.hand_contacts() > 0
                if m is not None:
                    errors.append(float(np.hypot(*(m[2] - scene.ball_position())[[0, 2]])))
            if progress is not None:
                progress.update()
            overhead += clock() - t4
        wall = clock() - wall0 - overhead
        final = scene.ball_position()
    finally:
        scene.close()
    return {"times": times, "wall_s": wall, "ticks": n, "found": found, "contact_ticks_sampled": contact_ticks,
            "ball_final": final.tolist(),
            "track_error_median_mm": float(np.median(errors) * 1e3) if errors else None}
