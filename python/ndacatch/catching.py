"""One catching trial of seed 000 in simulation: scenarios, the trial, its summary.

`load_scenario(path=None)` reads a scenario TOML (None: the built-in paper.toml, the seed's
set-up); `run_trial(scenario, seed)` runs the 1 kHz loop world -> camera -> tracker ->
phase controller -> world in C++ with the GIL released and returns a TrialResult.
The catching-grasp plan of a scenario is computed once (about 0.4 s) and cached.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ndacatch import _core
from ndacatch.data import DATA_DIR

SCENARIO_DIR = DATA_DIR / "scenarios"
DEFAULT_SCENARIO = SCENARIO_DIR / "paper.toml"
OUTCOMES = tuple(o.name for o in _core.Outcome)  # the records' strings: caught, missed, ..., out_of_reach

_plans: dict = {}
_hands: dict = {}


def load_scenario(path=None):
    """A Scenario from a TOML file (None: the built-in paper.toml). Unknown keys, wrong types
    and impossible values raise ValueError naming the key."""
    p = DEFAULT_SCENARIO if path is None else Path(path)
    if not p.is_file():
        raise ValueError(f"no scenario file {p}")
    return _core._load_scenario_file(str(p))


def _hand_key(scenario) -> tuple:
    return (scenario.hand_urdf or "", (scenario.arm_urdf or "<default>") if scenario.mode == _core.Mode.arm else None)


def scenario_hand(scenario):
    """The hand of a scenario (its hand_urdf, or the NDA Hand), loaded once; in arm mode the
    ArmHand of its arm_urdf (default: the built-in catching stage) carrying that hand."""
    from ndacatch import ArmHand, Hand  # noqa: PLC0415
    from ndacatch.data import NDA_ARM_URDF, NDA_HAND_URDF  # noqa: PLC0415

    key = _hand_key(scenario)
    if key not in _hands:
        hand_path = scenario.hand_urdf or str(NDA_HAND_URDF)
        if key[1] is None:
            _hands[key] = Hand.from_urdf(hand_path)
        else:
            _hands[key] = ArmHand.from_urdf(scenario.arm_urdf or str(NDA_ARM_URDF), hand_path)
    return _hands[key]


def _planner_key(scenario) -> tuple:
    o = scenario.planner
    return (_hand_key(scenario), o.ball_radius, o.x_c, o.y_c, tuple(o.z_c), tuple(o.y_extra), tuple(o.primary_angles_deg),
            o.offset_limit_deg, o.model, o.min_clearance, o.standby_open_deg, o.ball_speed_x, o.x2,
            o.max_evaluations)


def scenario_plan(scenario):
    """The C++ catching-grasp plan of a scenario, computed once per planner setting."""
    key = _planner_key(scenario)
    if key not in _plans:
        _plans[key] = _core._plan_catch_grasps(scenario_hand(scenario), scenario.planner)
    return _plans[key]


def run_trial(scenario=None, seed: int = 0, *, log: bool = True, time_stages: bool = False):
    """Run one throw of `scenario` (default: the built-in paper scenario) with `seed`.

    Returns a TrialResult: outcome (an ndacatch.Outcome: caught, missed, bounced_off, dropped,
    late, lost_track, out_of_reach), t_line1, t_line2, t_contact, z1, z2, candidate, sigma_planned,
    sigma_achieved, catch_point, and 1 kHz logs (t, ball_true, ball_measured, q, q_target,
    phase). The same scenario and seed give the same result.
    """
    if scenario is None:
        scenario = load_scenario()
    if not isinstance(scenario, _core.Scenario):
        raise TypeError(f"scenario must be an ndacatch.Scenario (see load_scenario), got {type(scenario).__name__}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    return _core._run_trial(scenario, scenario_hand(scenario), scenario_plan(scenario), int(seed), log, time_stages)


def _num(x):
    x = float(x)
    return None if math.isnan(x) else x


def trial_summary(result, scenario=None) -> dict:
    """The JSON-ready summary of a trial (trial.json): the result's scalar attributes."""
    if not isinstance(result, _core.TrialResult):
        raise TypeError(f"result must be an ndacatch.TrialResult (from run_trial), got {type(result).__name__}")
    if scenario is not None and not isinstance(scenario, _core.Scenario):
        raise TypeError(f"scenario must be an ndacatch.Scenario or None, got {type(scenario).__name__}")
    d = {
        "outcome": result.outcome.name,
        "detail": result.detail,
        "seed": int(result.seed),
        "sigma_planned": _num(result.sigma_planned),
        "sigma_achieved": _num(result.sigma_achieved),
        "candidate": int(result.candidate),
        "candidate_line1": int(result.candidate_line1),
        "z1": _num(result.z1),
        "z2": _num(result.z2),
        "t_line1": _num(result.t_line1),
        "t_line2": _num(result.t_line2),
        "t_contact": _num(result.t_contact),
        "t_close": _num(result.t_close),
        "t_arrival_predicted": _num(result.t_arrival),
        "catch_point": [_num(v) for v in result.catch_point],
        "fingers_holding": list(result.fingers_holding),
        "duration": float(result.duration),
        "lateral_deviation": _num(result.lateral_deviation),
    }
    if result.arm_q.shape[1] or not math.isnan(result.reach_error):
        d["reach_error"] = _num(result.reach_error)
        d["arm_limit_excess"] = float(result.arm_limit_excess)
        d["arm_speed_ratio"] = float(result.arm_speed_ratio)
        if result.arm_q.shape[0]:
            d["arm_q_final"] = [float(v) for v in result.arm_q[-1]]
            if scenario is not None:
                hand = scenario_hand(scenario)
                d["arm_joints"] = [list(p) for p in zip(hand.arm_joint_names, hand.arm_joint_types)]
    if scenario is not None:
        plan = scenario_plan(scenario)
        if result.candidate >= 0:
            d["candidate_z_c"] = float(plan.candidates[result.candidate].z_c)
        d["scenario"] = scenario.name
        d["lines"] = list(scenario.lines)
    return d


def format_summary(d: dict) -> str:
    """The summary a person reads after `ndacatch catch`."""
    def ms(t):
        return "-" if t is None else f"{t * 1e3:.0f} ms"

    def mm(z):
        return "-" if z is None else f"{z * 1e3:+.1f} mm"

    cp = d["catch_point"]
    ratio = (d["sigma_achieved"] / d["sigma_planned"]) if d["sigma_achieved"] and d["sigma_planned"] else None
    lines = [
        f"outcome: {d['outcome'].upper()}" + (f" ({d['detail']})" if d["detail"] else ""),
        f"catch point: " + ("-" if cp[0] is None else f"x = {cp[0]:.3f} m, y = {cp[1]:+.3f} m, z = {cp[2]:+.3f} m"),
        f"line 1 at {ms(d['t_line1'])}: z1 = {mm(d['z1'])} -> candidate {d['candidate_line1']}",
        f"line 2 at {ms(d['t_line2'])}: z2 = {mm(d['z2'])} -> candidate {d['candidate']}"
        + (f" (z_c = {mm(d.get('candidate_z_c'))})" if "candidate_z_c" in d else ""),
        f"closing at {ms(d['t_close'])}, predicted arrival {ms(d['t_arrival_predicted'])}, "
        f"first contact {ms(d['t_contact'])}",
        "sigma planned {} / achieved {}{}".format(
            "-" if d["sigma_planned"] is None else f"{d['sigma_planned']:.4g}",
            "-" if d["sigma_achieved"] is None else f"{d['sigma_achieved']:.4g}",
            "" if ratio is None else f" ({ratio * 100:.0f} %)"),
    ]
    if "arm_q_final" in d:
        joints = d.get("arm_joints") or [(f"arm joint {k}", "?") for k in range(len(d["arm_q_final"]))]
        pos = ", ".join(f"{n} {v * 1e3:+.1f} mm" if kind == "prismatic" else f"{n} {np.degrees(v):+.1f} deg"
                        for (n, kind), v in zip(joints, d["arm_q_final"]))
        lines.append(f"arm at the end: {pos}; limit excess {d['arm_limit_excess']:.1g}, peak speed "
                     f"{100 * d['arm_speed_ratio']:.0f} % of its limit")
    return "\n".join(lines)
