"""Per-stage and per-phase cost of a tick, from Python: `run_trial(time_stages=True)` with the
1 kHz logs, the phase of each tick taken from the log, so it works with any build of the package
(also one whose `ndacatch-run` reports no phases). With logs the cameras run on every tick.

    .venv/bin/python bench/tick_phases.py MODE [TRIALS] [SEED]    # prints one JSON line
"""

from __future__ import annotations

import json
import sys

import numpy as np

PHASES = ("standby", "preshape", "catching", "holding")  # _core.PHASES, which builds before it lack
STAGES = ("physics", "render", "track", "control")


def stats(v: np.ndarray) -> dict:
    """Mean, median and p99 of per-tick microseconds (zeros when there are none)."""
    if v.size == 0:
        return {"mean": 0.0, "median": 0.0, "p99": 0.0}
    return {"mean": float(v.mean()), "median": float(np.median(v)), "p99": float(np.percentile(v, 99))}


def profile(mode: str, trials: int = 10, seed: int = 0) -> dict:
    """Stage times of `trials` throws of the default scenario in `mode`, overall and per phase."""
    from ndacatch import catching  # noqa: PLC0415

    scenario = catching.load_scenario().with_mode(mode)
    catching.scenario_plan(scenario)
    cols = {k: [] for k in STAGES}
    phases = []
    for i in range(trials):
        r = catching.run_trial(scenario, seed + i, log=True, time_stages=True)
        times = r.stage_times_us
        for k in STAGES:
            cols[k].append(np.asarray(times[k]))
        phases.append(np.asarray(r.phase))
    t = {k: np.concatenate(v) for k, v in cols.items()}
    t["total"] = sum(t[k] for k in STAGES)
    phase = np.concatenate(phases)
    out = {"mode": mode, "trials": trials, "seed": seed, "tick_us": {k: stats(v) for k, v in t.items()},
           "phases": {}}
    for p, name in enumerate(PHASES):
        sel = phase == p
        out["phases"][name] = {"ticks": int(sel.sum()), "share_ticks": float(sel.mean()),
                               "share_time": float(t["total"][sel].sum() / t["total"].sum()),
                               "tick_us": {k: stats(v[sel]) for k, v in t.items()}}
    return out


if __name__ == "__main__":
    args = sys.argv[1:]
    print(json.dumps(profile(args[0], *(int(a) for a in args[1:3]))))
