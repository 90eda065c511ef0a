"""One catching trial of seed 000 in simulation.

`run_trial(scenario, seed)` runs the 1 kHz loop world -> camera -> tracker -> phase
controller -> world in C++ with the GIL released and returns a TrialResult.
"""

from __future__ import annotations

import numpy as np

from ndacatch import _core
from ndacatch.catching.scenario import load_scenario, scenario_hand, scenario_plan

OUTCOMES = tuple(o.name for o in _core.Outcome)  # the records' strings: caught, missed, ..., out_of_reach


def run_trial(scenario=None, seed: int = 0, *, log: bool = True, time_stages: bool = False):
    """Run one throw of `scenario` (default: the built-in paper scenario) with `seed`.

    Returns a TrialResult: outcome (an ndacatch.Outcome: caught, missed, bounced_off, dropped,
    late, lost_track, out_of_reach), t_line1, t_line2, t_contact, z1, z2, candidate, sigma_planned,
    sigma_achieved, catch_point, and 1 kHz logs (t, ball_true, ball_measured, q, q_target,
    phase). The same scenario and seed give the same result. Without logs (log=False, what
    campaigns run) the cameras stop once the controller reads them no more: the same result,
    faster.
    """
    if scenario is None:
        scenario = load_scenario()
    if not isinstance(scenario, _core.Scenario):
        raise TypeError(f"scenario must be an ndacatch.Scenario (see load_scenario), got {type(scenario).__name__}")
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, got {seed!r}")
    return _core._run_trial(scenario, scenario_hand(scenario), scenario_plan(scenario), int(seed), log, time_stages)
