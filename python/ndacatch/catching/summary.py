"""The summary of a catching trial: its JSON record (trial.json) and the text a person reads."""

from __future__ import annotations

import math

import numpy as np

from ndacatch import _core
from ndacatch.catching.scenario import scenario_hand, scenario_plan


def _num(x):
    """A float for JSON: NaN (not happened, not defined) becomes None."""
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
        "epsilon_achieved": _num(result.epsilon_achieved),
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
        "first_link": result.first_link,
        "contact_speed": _num(result.contact_speed),
        "contact_normal_speed": _num(result.contact_normal_speed),
        "peak_impact_force": _num(result.peak_impact_force),
        "held_time": _num(result.held_time),
    }
    if result.arm_q.shape[1] or not math.isnan(result.reach_error):
        d["reach_error"] = _num(result.reach_error)
    # The hand on an arm (its logs have arm columns; without logs, the scenario's mode says it).
    if result.arm_q.shape[1] or (scenario is not None and scenario.mode == _core.Mode.arm):
        d["arm_limit_excess"] = float(result.arm_limit_excess)
        d["arm_speed_ratio"] = float(result.arm_speed_ratio)
        d["arm_peak_acceleration"] = float(result.arm_peak_acceleration)
        d["arm_acceleration_ratio"] = float(result.arm_acceleration_ratio)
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
        """A time in ms, or '-'."""
        return "-" if t is None else f"{t * 1e3:.0f} ms"

    def mm(z):
        """A height in mm with its sign, or '-'."""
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
