"""The catching layer in Python: scenarios, one trial, its summary and its pictures.

- `scenario`: `load_scenario` (TOML), the hand and the catching-grasp plan of a scenario;
- `trial`: `run_trial`, the 1 kHz C++ loop, and the outcome names;
- `summary`: `trial_summary` (trial.json) and `format_summary`;
- `trial_plots`: the ball, the joints, snapshots and the camera GIF of a trial.
"""

from ndacatch.catching.scenario import (
    DEFAULT_SCENARIO,
    SCENARIO_DIR,
    load_scenario,
    scenario_hand,
    scenario_plan,
)
from ndacatch.catching.summary import format_summary, trial_summary
from ndacatch.catching.trial import OUTCOMES, run_trial

__all__ = [
    "DEFAULT_SCENARIO",
    "OUTCOMES",
    "SCENARIO_DIR",
    "format_summary",
    "load_scenario",
    "run_trial",
    "scenario_hand",
    "scenario_plan",
    "trial_summary",
]
