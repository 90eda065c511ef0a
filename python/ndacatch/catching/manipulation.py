"""The manipulation phase after a catch (issue 17): commanded motions of the held ball.

`manipulate(world, ...)` runs tasks on a World whose hand holds the ball (the C++ controller:
object twist to joint rates through G and J, the squeeze an internal force from N(G));
`run_manipulation_trial(scenario, seed, grasp=...)` catches with one of the grasp sets
(`GRASPS`) and, if caught, runs the scenario's [manipulation] tasks on the same world;
`manipulation_record` condenses one into the `manipulation` dict of a trial record.
"""

from __future__ import annotations

import math

import numpy as np

from ndacatch import _core
from ndacatch.catching.scenario import scenario_hand, scenario_plan

GRASPS = ("planned", "primary", "poorest")


def quartile_bins(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each value's quarter of `values` (0-3, lowest first; a value on an inner edge goes to the
    quarter above it) and the five quartile edges."""
    edges = np.percentile(values, [0, 25, 50, 75, 100])
    return np.clip(np.searchsorted(edges[1:-1], values, side="right"), 0, 3), edges

_plans: dict = {}


def _check_scenario(scenario) -> None:
    """TypeError unless `scenario` is an ndacatch.Scenario."""
    if not isinstance(scenario, _core.Scenario):
        raise TypeError(f"scenario must be an ndacatch.Scenario (see load_scenario), got {type(scenario).__name__}")


def grasp_plan(scenario, grasp: str = "planned"):
    """The catching plan of `scenario` for a grasp set: 'planned' (seed 000's optimised offsets),
    'primary' (the primary grasps, offsets 0) or 'poorest' (the offsets that minimise sigma
    within the same bounds). Computed once per scenario setting and grasp set."""
    _check_scenario(scenario)
    if grasp not in GRASPS:
        raise ValueError(f"grasp must be one of {', '.join(GRASPS)}; got {grasp!r}")
    if grasp == "planned":
        return scenario_plan(scenario)
    options = scenario.planner
    if grasp == "primary":
        options.offset_limit_deg = 0.0
    else:
        options.poorest = True
    from ndacatch.catching.scenario import _planner_key  # noqa: PLC0415

    key = (grasp, _planner_key(scenario))
    if key not in _plans:
        _plans[key] = _core._plan_catch_grasps(scenario_hand(scenario), options)
    return _plans[key]


def manipulate(world, tasks=None, *, log: bool = True, ball_guess=None, **settings) -> dict:
    """Run manipulation tasks on `world` (an ndacatch.World whose hand holds the ball) from now.

    `tasks`: a list of task strings ('+x', '-rz', '+x +rz -z'; default the issue's 13);
    `settings`: translation (m), rotation_deg, budget (s per task), tolerance (m),
    tolerance_deg, speed_fraction, feedback_hz, squeeze_deg, settle (s), sensing
    ("kinematic": the hand's own estimate of the ball from its joints and contacts, the
    default; "true": the simulator's ball, an upper bound). `ball_guess`: where the hand
    believes the ball's centre to be (world, m; default the touching fingertips' mean),
    which the contacts correct where they determine it. Returns a dict:
    `tasks` (per task: name, success, held, planned_duration, task_time, tracking_error (m),
    tracking_error_deg, final_error, final_error_deg, slip (m), friction_margin (N)),
    `sigma_start`, `estimate_error` (m) and `estimate_error_deg` (RMS of the controller's
    ball estimate from the true ball while held), and `log` (t, commanded, achieved and estimated pose (N x 6:
    position m, rotation vector rad, from the starting pose), task index per tick)."""
    if not isinstance(world, _core.World):
        raise TypeError(f"world must be an ndacatch.World, got {type(world).__name__}")
    if tasks is not None:
        settings["tasks"] = _task_list(tasks)
    guess = None if ball_guess is None else np.asarray(ball_guess, dtype=float)
    if guess is not None and guess.shape != (3,):
        raise ValueError(f"ball_guess must be 3 numbers (m), got shape {guess.shape}")
    return _core._manipulate(world, settings, bool(log), guess)


def _task_list(tasks) -> list[str]:
    """The tasks as a list of strings (TypeError otherwise)."""
    if isinstance(tasks, str) or not all(isinstance(t, str) for t in tasks):
        raise TypeError("tasks must be a list of task strings such as ['+x', '-rz']")
    return list(tasks)


def run_manipulation_trial(scenario, seed: int = 0, *, grasp: str = "planned", tasks=None, log: bool = True,
                           **settings):
    """A catching trial of `scenario` with grasp set `grasp` (see grasp_plan) and, if the ball is
    caught, the scenario's [manipulation] tasks (or `tasks`, with `settings` overriding the
    section) on the same world. Returns (TrialResult, manipulation dict or None)."""
    _check_scenario(scenario)
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    if tasks is not None:
        settings["tasks"] = _task_list(tasks)
    plan = grasp_plan(scenario, grasp)
    return _core._run_manipulation_trial(scenario, scenario_hand(scenario), plan, int(seed), settings, bool(log))


def _num(x):
    """A float for JSON, None for NaN or None."""
    return None if x is None or (isinstance(x, float) and math.isnan(x)) else float(x)


def manipulation_record(result, manipulation: dict, grasp: str) -> dict:
    """The `manipulation` dict of a trial record: per trial `success` (the share of tasks that
    succeeded), `all_success`, `task_time` (s, mean over the tasks that succeeded),
    `tracking_error` (mm, mean RMS), `tracking_error_deg`, `slip` (mm, the largest),
    `friction_margin` (N, the smallest), `estimate_error` (mm) and `estimate_error_deg` (RMS of
    the controller's ball estimate from the true ball while held), the grasp set, sigma planned,
    achieved (at the catch) and at the start of the manipulation, and the per-task measures."""
    every = manipulation["tasks"]
    tasks = [t for t in every if t["attempted"]]  # after a lost ball the rest are not run
    ok = [t for t in tasks if t["success"]]
    margins = [t["friction_margin"] for t in tasks if not math.isnan(t["friction_margin"])]
    return {
        "grasp": grasp,
        "sigma_planned": _num(result.sigma_planned),
        "sigma_achieved": _num(result.sigma_achieved),
        "sigma_start": _num(manipulation["sigma_start"]),
        "success": len(ok) / len(every),
        "all_success": len(ok) == len(every),
        "held_at_end": bool(tasks[-1]["held"]),
        "task_time": _num(np.mean([t["task_time"] for t in ok])) if ok else None,
        "tracking_error": float(np.mean([t["tracking_error"] for t in tasks]) * 1e3),
        "tracking_error_deg": float(np.mean([t["tracking_error_deg"] for t in tasks])),
        "slip": float(max(t["slip"] for t in tasks) * 1e3),
        "friction_margin": _num(min(margins)) if margins else None,
        "estimate_error": _num(manipulation["estimate_error"] * 1e3),
        "estimate_error_deg": _num(manipulation["estimate_error_deg"]),
        "tasks": [{k: (_num(v) if isinstance(v, float) else v) for k, v in t.items()} for t in every],
    }
