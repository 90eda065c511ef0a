"""The statistics of a campaign: success rates with Wilson intervals, per mode and overall,
the failure breakdown, the reach (how far from the plane throws are still caught) and the
achieved-sigma distribution; `write_summary` keeps them in summary.json.
"""

from __future__ import annotations

import json
import math
from collections import Counter
from pathlib import Path

import numpy as np

from ndacatch.campaign.records import SUMMARY, record_mode

# How the ball met the hand, per trial with a contact (TrialResult), with their units.
CONTACT_KEYS = {"contact_speed": "m/s", "peak_impact_force": "N", "held_time": "s"}


def wilson95(successes: int, n: int) -> tuple[float, float]:
    """Wilson score interval at 95 % (z = 1.959964) for a binomial proportion."""
    if n <= 0:
        return (0.0, 1.0)
    z = 1.959963984540054
    p = successes / n
    den = 1 + z * z / n
    center = (p + z * z / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return (max(0.0, center - half), min(1.0, center + half))


def reach95(records: list[dict], step: float = 0.01, rate: float = 0.95) -> float | None:
    """The largest deviation D (a multiple of `step`, m) such that at least `rate` of the throws
    that crossed line 3 within D of the plane were caught (None without deviations)."""
    d = np.array([abs(r["lateral_deviation"]) for r in records if r.get("lateral_deviation") is not None])
    c = np.array([r["outcome"] == "caught" for r in records if r.get("lateral_deviation") is not None])
    if d.size == 0:
        return None
    best = 0.0
    for D in np.arange(step, d.max() + step, step):
        sel = d < D
        if sel.any() and c[sel].mean() >= rate:
            best = float(D)
    return round(best, 6)


def deviation_table(records: list[dict], step: float = 0.01) -> dict:
    """Per mode, caught / trials in bins of |lateral deviation| (m): {mode: [(lo, caught, n)]}."""
    out = {}
    for m in sorted({record_mode(r) for r in records}):
        recs = [r for r in records if record_mode(r) == m and r.get("lateral_deviation") is not None]
        d = np.array([abs(r["lateral_deviation"]) for r in recs])
        c = np.array([r["outcome"] == "caught" for r in recs])
        rows = []
        for lo in np.arange(0.0, (d.max() if d.size else 0.0) + 1e-12, step):
            sel = (d >= lo) & (d < lo + step)
            if sel.any():
                rows.append((round(float(lo), 6), int(c[sel].sum()), int(sel.sum())))
        out[m] = rows
    return out


def spread(values) -> dict:
    """The median and the 5th and 95th percentiles of `values`."""
    q = np.percentile(values, [5, 50, 95])
    return {"median": float(q[1]), "p5": float(q[0]), "p95": float(q[2])}


def summarize(records: list[dict]) -> dict:
    """`trials`, `caught`, `success_rate`, `wilson95`, `outcomes`, per mode and overall; the
    achieved-sigma and achieved-epsilon distributions of the catches; over every trial with a
    contact, how the ball met the hand (contact_speed, peak_impact_force, held_time); and for
    catches followed by manipulation tasks, the `manipulation` section."""
    from ndacatch.campaign.manipulation import manipulation_summary  # noqa: PLC0415 (it imports the runner)

    def block(recs):
        """The statistics of one group of records."""
        n = len(recs)
        caught = sum(r["outcome"] == "caught" for r in recs)
        out = {"trials": n, "caught": caught, "success_rate": caught / n if n else 0.0,
               "wilson95": list(wilson95(caught, n)), "outcomes": dict(Counter(r["outcome"] for r in recs))}
        sig = [r["sigma_achieved"] for r in recs if r["outcome"] == "caught" and r.get("sigma_achieved")]
        if sig:
            out["sigma_achieved"] = spread(sig)
        eps = [r["epsilon_achieved"] for r in recs if r["outcome"] == "caught" and r.get("epsilon_achieved") is not None]
        if eps:  # 0 counts: a catch held without force closure
            out["epsilon_achieved"] = spread(eps)
        for key in CONTACT_KEYS:
            vals = [r[key] for r in recs if r.get(key) is not None]
            if vals:
                out[key] = spread(vals)
        manipulation = manipulation_summary(recs)
        if manipulation is not None:
            out["manipulation"] = manipulation  # catches followed by the manipulation tasks
        within = reach95(recs)
        if within is not None:
            out["within_95_m"] = within  # caught >= 95 % of the throws this close to the plane
        return out

    s = block(records)
    modes = sorted({record_mode(r) for r in records})
    if len(modes) > 1:
        s["modes"] = {m: block([r for r in records if record_mode(r) == m]) for m in modes}
    return s


def write_summary(out_dir, records) -> dict:
    """Summarize `records` into out_dir/summary.json and return the summary."""
    s = summarize(records)
    Path(out_dir, SUMMARY).write_text(json.dumps(s, indent=1))
    return s
