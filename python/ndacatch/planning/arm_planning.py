"""Grasp planning for the arm + hand + object (AHO) system (seed 001, sections 4-6).

`plan_arm_hand_grasp(arm_hand, ball_center)` chooses the arm coordinates q_a and the finger
joints q together: for each q_a tried, the catching-grasp planner of seed 000 (contact offsets
maximising the hand's manipulability sigma, fingertip IK within the limits, no penetration)
plans the grasp of the ball where it is; a compass search over q_a, within the arm's limits,
keeps the q_a whose grasp has the largest sigma (the hand's, or the AHO system's) among those
whose AHO system has the required properties. The result carries the HO and AHO analyses side by side (`grasp_report`), and the
same ball planned for the hand with the arm at home, which is what a fixed hand could do.

Why sigma of the hand: after the catch the fingers manipulate the ball (seed 000); the arm
adds motion and force directions (J_a), which the AHO report shows. A rigid arm cannot add
controllable internal forces: J_a = G^T A for the palm twist map A, so N(G) lies in
N(J_a^T) and N(G) ∩ N(J_AHO^T) = N(G) ∩ N(J_HO^T) (tests/python/test_arm_hand.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ndacatch._core import ContactModel, Hand, grasp_matrix
from ndacatch.grasp.report import grasp_report
from ndacatch.planning.catch_grasps import Candidate, contact_model, plan_catch_grasps

# What the AHO system must have for a grasp to count (names of GraspAnalysis fields;
# "not_defective" is N(J_AHO^T) = 0, the seed's condition 6.2).
PROPERTIES = ("not_defective", "motion_controllable", "internal_forces_controllable", "not_redundant")
NOMINAL_BALL_IN_PALM = np.array([0.07, 0.0, 0.0])  # the seed's catching point, in the palm frame at home


@dataclass
class ArmHandGrasp:
    """A grasp planned for the AHO system and, beside it, for the hand with the arm at home."""

    ball_center: np.ndarray
    model: str
    feasible: bool
    reason: str
    q_arm: np.ndarray
    grasp: Candidate | None  # the hand's grasp at q_arm (contacts, q_goal, sigma)
    report: dict | None  # grasp_report(G, J_HO, J_a): HO and AHO side by side
    fixed_hand: Candidate | None = None  # the same ball, arm at home
    fixed_report: dict | None = None  # grasp_report of that grasp (J_a at home), when feasible
    evaluations: int = 0
    arm_joint_names: list[str] = field(default_factory=list)

    @property
    def sigma(self) -> float:
        """The fingers' sigma of the chosen grasp (seed 000's measure)."""
        return self.grasp.sigma if self.grasp is not None else math.nan

    @property
    def sigma_arm_hand(self) -> float:
        """sigma of the AHO system (the measure with J_AHO) at the chosen grasp."""
        m = self.report["arm_hand"]["manipulability"] if self.report else {"defined": False}
        return m["sigma"] if m["defined"] else math.nan


def _has(report: dict, prop: str) -> bool:
    """Whether the AHO system of a report has a property (a not_ name negates it)."""
    if prop.startswith("not_"):
        return not report["arm_hand"][prop[4:]]
    return bool(report["arm_hand"][prop])


def analyze_planned_grasp(hand: Hand, grasp: Candidate, model) -> dict:
    """HO and AHO analysis (grasp_report) of a planned grasp at the hand's current arm_q."""
    model = contact_model(model)
    fingers = list(range(len(grasp.contact_points)))
    G = grasp_matrix(grasp.contact_points, grasp.contact_normals, model, grasp.ball_center)
    J_hand = hand.hand_jacobian(grasp.q_goal, fingers, grasp.contact_points, grasp.contact_normals, model)
    J_arm = hand.arm_jacobian(grasp.q_goal, fingers, grasp.contact_points, grasp.contact_normals, model)
    return grasp_report(G, J_hand, J_arm)


def _plan_at(hand: Hand, q_arm: np.ndarray, ball: np.ndarray, model: ContactModel, **planner) -> Candidate:
    """The catching grasp of the ball with the arm at q_arm (left there)."""
    hand.arm_q = q_arm
    plan = plan_catch_grasps(hand, x_c=float(ball[0]), y_c=float(ball[1]), z_c=[float(ball[2])],
                             model=model, **planner)
    return plan.candidates[0]


def centering_arm_q(hand: Hand, ball_center, target_in_palm=NOMINAL_BALL_IN_PALM, iterations: int = 30):
    """The q_a (within limits) that brings the ball nearest `target_in_palm` in the palm frame:
    damped least squares on finite-difference Jacobians (arms are a few joints)."""
    ball = np.asarray(ball_center, dtype=float)
    lim = hand.arm_joint_limits
    keep = hand.arm_q.copy()
    palm = hand.palm_link
    q0 = hand.mid_range()

    def residual(qa):
        """The ball in the palm frame at arm coordinates qa, minus the target."""
        hand.arm_q = qa
        T = hand.link_pose(q0, palm)
        return T[:3, :3].T @ (ball - T[:3, 3]) - target_in_palm

    qa = np.clip(np.zeros(hand.n_arm_joints), lim[:, 0], lim[:, 1])
    try:
        for _ in range(iterations):
            r = residual(qa)
            if np.linalg.norm(r) < 1e-9:
                break
            h = 1e-6
            Jr = np.column_stack([(residual(np.clip(qa + h * e, lim[:, 0], lim[:, 1])) - r) / h
                                  for e in np.eye(len(qa))])
            step = -np.linalg.solve(Jr.T @ Jr + 1e-9 * np.eye(len(qa)), Jr.T @ r)
            qa = np.clip(qa + step, lim[:, 0], lim[:, 1])
    finally:
        hand.arm_q = keep
    return qa


def _checked_arguments(arm_hand, ball_center, require, objective, max_evaluations):
    """The ArmHand (default ArmHand.default()) and the ball centre as a float array, after
    checking every argument of plan_arm_hand_grasp; TypeError/ValueError name the bad one."""
    from ndacatch import ArmHand  # noqa: PLC0415 - avoid an import cycle

    arm_hand = ArmHand.default() if arm_hand is None else arm_hand
    if not isinstance(arm_hand, Hand):
        raise TypeError("arm_hand must be an ndacatch.ArmHand (or a Hand with arm joints)")
    if arm_hand.n_arm_joints == 0:
        raise ValueError("arm_hand has no arm joints: use plan_catch_grasps for a fixed hand")
    try:
        raw = np.asarray(ball_center)
        if raw.dtype.kind not in "iuf":  # no complex, bool, string or object values
            raise TypeError(f"of dtype {raw.dtype}")
        ball = raw.astype(float)
    except (TypeError, ValueError) as err:
        raise ValueError(f"ball_center must be 3 finite real numbers: {err}") from None
    if ball.shape != (3,) or not np.all(np.isfinite(ball)):
        raise ValueError(f"ball_center must be 3 finite numbers, got shape {ball.shape}")
    if np.any(np.abs(ball) > 10):  # the planner's bound on x_c, y_c, z_c, named here by the argument given
        raise ValueError(f"ball_center must be within 10 m in each coordinate, got {ball.tolist()}")
    if isinstance(require, (str, bytes)) or not isinstance(require, (list, tuple)) or \
            not all(isinstance(p, str) for p in require):
        raise TypeError("require must be a list of property names")
    if not isinstance(objective, str) or objective not in ("hand", "arm_hand"):
        raise ValueError(f"objective must be 'hand' or 'arm_hand', got {objective!r}")
    unknown = [p for p in require if p not in PROPERTIES]
    if unknown:
        raise ValueError(f"unknown properties {unknown}; choose from {PROPERTIES}")
    if isinstance(max_evaluations, bool) or not isinstance(max_evaluations, (int, np.integer)) or max_evaluations < 1:
        raise ValueError("max_evaluations must be a positive integer")
    return arm_hand, ball


def _compass_search(score, start, lim, steps0, max_evaluations, evaluations):
    """Move each coordinate of `start` by +-step within `lim`, keeping the first move that
    raises score(q)[0] and halving the steps when none does, until the steps are 1/16 of
    `steps0` or evaluations() reaches max_evaluations. Returns (best score, best q)."""
    best_q = start
    best = score(best_q)
    steps = steps0.copy()
    while evaluations() < max_evaluations and np.any(steps > steps0 / 16):
        improved = False
        for k in range(len(best_q)):
            for sign in (1.0, -1.0):
                if evaluations() >= max_evaluations:
                    break
                trial = best_q.copy()
                trial[k] = np.clip(trial[k] + sign * steps[k], lim[k, 0], lim[k, 1])
                if trial[k] == best_q[k]:
                    continue
                s = score(trial)
                if s[0] > best[0]:
                    best, best_q, improved = s, trial, True
                    break
        if not improved:
            steps /= 2
    return best, best_q


def plan_arm_hand_grasp(arm_hand=None, ball_center=(0.07, 0.0, 0.0), *, model="hard_finger",
                        require=("not_defective", "motion_controllable"), objective: str = "hand",
                        max_evaluations: int = 60, linear_step: float = 0.01, angular_step: float = 0.2,
                        **planner) -> ArmHandGrasp:
    """Choose q_a and q together for catching a ball at `ball_center` (world, m).

    arm_hand: an ArmHand (default ArmHand.default()). model: the contact model. require: the
    properties the AHO system must have (any of PROPERTIES). objective: "hand" maximises the
    fingers' sigma (seed 000's measure), "arm_hand" the AHO system's (the measure with J_AHO;
    the one to use with soft fingers, where the hand alone is defective and its sigma 0). The
    contact offsets are always the seed's sigma-optimal ones for the hand. The search starts where the arm
    brings the ball to the seed's catching point in the palm (0.07, 0, 0) and moves each arm
    coordinate by +-step (halved when nothing improves) while sigma grows, within the limits.
    Further keyword arguments go to plan_catch_grasps (offset_limit_deg, min_clearance, ...).
    The arm_hand's arm_q is left as it was.
    """
    arm_hand, ball = _checked_arguments(arm_hand, ball_center, require, objective, max_evaluations)
    cm = contact_model(model)
    lim = arm_hand.arm_joint_limits
    steps0 = np.array([linear_step if t == "prismatic" else angular_step for t in arm_hand.arm_joint_types])
    keep = arm_hand.arm_q.copy()
    evaluations = 0

    def score(qa):
        """The grasp planned at arm coordinates qa: (sigma, or -inf if unfit; it; its report; why unfit)."""
        nonlocal evaluations
        evaluations += 1
        c = _plan_at(arm_hand, qa, ball, cm, **planner)
        if not c.feasible:
            return -math.inf, c, None, c.reason
        rep = analyze_planned_grasp(arm_hand, c, cm)
        missing = [p for p in require if not _has(rep, p)]
        if missing:
            return -math.inf, c, rep, "the AHO grasp lacks " + ", ".join(missing)
        m = rep[objective]["manipulability"]
        return (m["sigma"] if m["defined"] else -math.inf), c, rep, ""

    try:
        home = np.clip(np.zeros(len(lim)), lim[:, 0], lim[:, 1])
        fixed = _plan_at(arm_hand, home, ball, cm, **planner)
        fixed_report = analyze_planned_grasp(arm_hand, fixed, cm) if fixed.feasible else None
        best, best_q = _compass_search(score, centering_arm_q(arm_hand, ball), lim, steps0, max_evaluations,
                                       lambda: evaluations)
    finally:
        arm_hand.arm_q = keep
    sigma, grasp, rep, reason = best
    return ArmHandGrasp(ball_center=ball, model=cm.name.lower(), feasible=math.isfinite(sigma), reason=reason,
                        q_arm=best_q, grasp=grasp, report=rep, fixed_hand=fixed, fixed_report=fixed_report,
                        evaluations=evaluations, arm_joint_names=list(arm_hand.arm_joint_names))
