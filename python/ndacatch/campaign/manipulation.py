"""Campaigns with the manipulation phase: a trial record that catches with the grasp set the
trial's index picks from the scenario's [manipulation] grasps and, if caught, runs the tasks;
and the summary's `manipulation` section (rank correlations of each measure with the achieved
sigma, with bootstrap intervals, and success by sigma quartile).
"""

from __future__ import annotations

import numpy as np

from ndacatch.campaign.runner import _worker
from ndacatch.catching.manipulation import quartile_bins

MEASURES = ("success", "task_time", "tracking_error", "slip", "friction_margin")


def manipulation_trial_record(index: int, seed: int) -> dict:
    """Trial `index` (seed `seed`) of the worker's scenario, caught with grasp set
    grasps[index % len(grasps)], then manipulated if caught (every task, or with
    one_task_per_trial the index's one): the catch record plus `grasp` and, for a catch,
    `manipulation` (see ndacatch.catching.manipulation.manipulation_record)."""
    from ndacatch import catching  # noqa: PLC0415
    from ndacatch.catching import manipulation as mp  # noqa: PLC0415

    scenario = _worker["scenario"]
    settings = scenario.manipulation
    grasps, tasks = settings["grasps"], settings["tasks"]
    grasp = grasps[index % len(grasps)]
    if settings["one_task_per_trial"]:
        tasks = [tasks[(index // len(grasps)) % len(tasks)]]
    r, man = mp.run_manipulation_trial(scenario, seed, grasp=grasp, tasks=tasks, log=False)
    rec = {"trial": index, "seed": seed, "mode": scenario.mode.name, "grasp": grasp}
    rec.update(catching.trial_summary(r))
    rec["scenario"] = scenario.name
    rec["dropped_frames"] = int(r.dropped_frames)
    rec["perturbations"] = r.draw.to_dict()
    if man is not None:
        rec["manipulation"] = mp.manipulation_record(r, man, grasp)
    return rec


def _ranks(x: np.ndarray) -> np.ndarray:
    """Ranks from 1, ties given their mean rank (as scipy.stats.rankdata)."""
    _, inverse, counts = np.unique(x, return_inverse=True, return_counts=True)
    ends = np.cumsum(counts)
    return ((ends - counts + 1 + ends) / 2.0)[inverse]


def spearman(x, y) -> float | None:
    """Spearman's rank correlation of x and y (None for fewer than 3 pairs or a constant side)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if len(x) < 3:
        return None
    rx, ry = _ranks(x), _ranks(y)
    sx, sy = rx.std(), ry.std()
    if sx == 0 or sy == 0:
        return None
    return float(np.mean((rx - rx.mean()) * (ry - ry.mean())) / (sx * sy))


def bootstrap_ci95(x, y, resamples: int = 1000, seed: int = 0) -> list[float] | None:
    """The 2.5 and 97.5 percentiles of Spearman's rho over `resamples` bootstrap resamples of
    the pairs (a fixed seed: the same records give the same interval)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if len(x) < 3:
        return None
    rng = np.random.default_rng(seed)
    rhos = []
    for _ in range(resamples):
        i = rng.integers(0, len(x), len(x))
        r = spearman(x[i], y[i])
        if r is not None:
            rhos.append(r)
    return [float(v) for v in np.percentile(rhos, [2.5, 97.5])] if rhos else None


def _correlations(recs: list[dict], key: str, resamples: int) -> dict:
    """Per measure: Spearman's rho between recs' `key` (a sigma) and the measure, its bootstrap
    ci95 and the number of pairs (records where both are defined)."""
    out = {}
    for name in MEASURES:
        pairs = [(m[key], m[name]) for m in recs if m.get(key) is not None and m.get(name) is not None]
        xs, ys = (np.array(v) for v in zip(*pairs)) if pairs else (np.array([]), np.array([]))
        out[name] = {"rho": spearman(xs, ys), "ci95": bootstrap_ci95(xs, ys, resamples), "n": len(pairs)}
    return out


def _quartiles(recs: list[dict], key: str) -> tuple[list, list]:
    """The success rate in each quarter of recs' `key` (lowest first) and the quartile edges."""
    sel = [m for m in recs if m.get(key) is not None]
    if not sel:
        return [None] * 4, []
    sigma = np.array([m[key] for m in sel])
    success = np.array([m["success"] for m in sel])
    bins, edges = quartile_bins(sigma)
    rates = [float(success[bins == k].mean()) if (bins == k).any() else None for k in range(4)]
    return rates, [float(e) for e in edges]


def manipulation_summary(records: list[dict], resamples: int = 1000) -> dict | None:
    """The `manipulation` section of a summary over the records that carry one (None if none):
    `trials` (catches manipulated), `success_rate` (mean share of tasks that succeeded),
    `all_tasks_rate`, `sigma_range` (achieved), `spearman` (per measure: `rho` between the
    achieved sigma and the measure, its bootstrap `ci95`, `n`), `by_sigma_quartile` (the
    success rate in each quarter of the achieved sigma, lowest first) with its edges; the same
    for the planned sigma (`spearman_planned`, `by_planned_sigma_quartile`, defined for every
    catch, where the achieved one is not: a ball held by two fingers can spin about the line
    through them, and seed 000's measure is undefined), `sigma_defined` (catches with an
    achieved sigma), `by_grasp` (success rate and sigma per grasp set), `by_task`, and
    `estimate_error` (median and p95 over the catches of the controller's RMS ball-estimate error
    while held: mm, and deg as `estimate_error_deg`)."""
    recs = [r["manipulation"] for r in records if r.get("manipulation")]
    if not recs:
        return None
    achieved = [m["sigma_achieved"] for m in recs if m.get("sigma_achieved") is not None]
    planned = [m["sigma_planned"] for m in recs if m.get("sigma_planned") is not None]
    out = {"trials": len(recs), "success_rate": float(np.mean([m["success"] for m in recs])),
           "all_tasks_rate": float(np.mean([m["all_success"] for m in recs])),
           "sigma_defined": len(achieved),
           "sigma_range": [float(min(achieved)), float(max(achieved))] if achieved else None,
           "sigma_planned_range": [float(min(planned)), float(max(planned))] if planned else None,
           "spearman": _correlations(recs, "sigma_achieved", resamples),
           "spearman_planned": _correlations(recs, "sigma_planned", resamples)}
    out["by_sigma_quartile"], out["sigma_quartile_edges"] = _quartiles(recs, "sigma_achieved")
    out["by_planned_sigma_quartile"], out["planned_sigma_quartile_edges"] = _quartiles(recs, "sigma_planned")
    by_grasp = {}
    for g in sorted({m["grasp"] for m in recs}):
        sel = [m for m in recs if m["grasp"] == g]
        sp = [m["sigma_planned"] for m in sel if m.get("sigma_planned") is not None]
        sa = [m["sigma_achieved"] for m in sel if m.get("sigma_achieved") is not None]
        by_grasp[g] = {"trials": len(sel), "success_rate": float(np.mean([m["success"] for m in sel])),
                       "sigma_planned_median": float(np.median(sp)) if sp else None,
                       "sigma_achieved_median": float(np.median(sa)) if sa else None}
    out["by_grasp"] = by_grasp
    by_task = {}
    for t in sorted({t["name"] for m in recs for t in m["tasks"]}):
        ok = [t2["success"] for m in recs for t2 in m["tasks"] if t2["name"] == t]
        by_task[t] = {"trials": len(ok), "success_rate": float(np.mean(ok))}
    out["by_task"] = by_task
    for key in ("estimate_error", "estimate_error_deg"):
        v = [m[key] for m in recs if m.get(key) is not None]
        out[key] = {"median": float(np.median(v)), "p95": float(np.percentile(v, 95))} if v else None
    return out
