"""Monte Carlo campaigns: many throws of a scenario, their records and their summary.

`run_campaign(...)` runs trials 0..N-1 with seeds seed+0 .. seed+N-1 on local processes (the
default) or on a Dask cluster (an address, or DASK_SCHEDULER_ADDRESS), and appends one JSON
line per trial to `trials.jsonl` as each finishes (flushed and fsync'ed), so a crash or a kill
loses no finished trial; a rerun into the same directory runs only the trials not yet
recorded. A trial depends on nothing but the scenario and its seed, so the records are the
same whatever the number of workers or the executor. `summary.json` holds the counts, the
success rate with its Wilson 95 % interval and the failure breakdown.
"""

from __future__ import annotations

import json
import math
import os
import sys
from collections import Counter
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

import numpy as np

RECORDS = "trials.jsonl"
SUMMARY = "summary.json"

# --- one trial, in a worker --------------------------------------------------------------

_worker: dict = {}


def _init_worker(scenario_path, mode) -> None:
    """Load the scenario and its plan once per worker process."""
    from ndacatch import catching  # noqa: PLC0415

    scenario = catching.load_scenario(scenario_path)
    if mode:
        scenario = scenario.with_mode(mode)
    catching.scenario_plan(scenario)
    _worker.update(scenario=scenario, path=str(scenario_path), mode=mode)


def trial_record(index: int, seed: int) -> dict:
    """Run trial `index` (seed `seed`) of the worker's scenario and return its record."""
    from ndacatch import catching  # noqa: PLC0415

    scenario = _worker["scenario"]
    r = catching.run_trial(scenario, seed, log=False)
    _test_kill_hook(index)  # after the simulation, before the record leaves the worker
    rec = {"trial": index, "seed": seed, "mode": scenario.mode.name}
    rec.update(catching.trial_summary(r, scenario))
    rec["dropped_frames"] = int(r.dropped_frames)
    rec["perturbations"] = r.draw.to_dict()
    return rec


def _test_kill_hook(index: int) -> None:
    """For the reliability test: NDACATCH_TEST_KILL="trial:markerfile" makes the worker that
    runs that trial SIGKILL itself once, mid-trial: simulated but not yet recorded (the marker
    file records that it happened)."""
    spec = os.environ.get("NDACATCH_TEST_KILL")
    if not spec:
        return
    trial, marker = spec.split(":", 1)
    if int(trial) == index and not os.path.exists(marker):
        Path(marker).write_text("killed")
        os.kill(os.getpid(), 9)


def _dask_trial(scenario_path, mode, index, seed):
    if _worker.get("path") != str(scenario_path) or _worker.get("mode") != mode:
        _init_worker(scenario_path, mode)
    return trial_record(index, seed)


# --- records on disk -----------------------------------------------------------------------

def read_records(out_dir) -> list[dict]:
    """The complete records of a campaign directory (a line cut by a kill is ignored)."""
    path = Path(out_dir) / RECORDS
    if not path.exists():
        return []
    records = []
    for line in path.read_text().splitlines():
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError:
            continue  # the partial last line of a killed run
    return records


def _repair(path: Path) -> None:
    """Cut a partial last line (a kill during a write) so appends start on a fresh line."""
    if not path.exists() or path.stat().st_size == 0:
        return
    data = path.read_bytes()
    if not data.endswith(b"\n"):
        path.write_bytes(data[: data.rfind(b"\n") + 1])


class _Writer:
    def __init__(self, path: Path):
        self.fh = open(path, "a", encoding="utf-8")

    def write(self, rec: dict) -> None:
        self.fh.write(json.dumps(rec, sort_keys=True) + "\n")
        self.fh.flush()
        os.fsync(self.fh.fileno())

    def close(self) -> None:
        self.fh.close()


# --- statistics ----------------------------------------------------------------------------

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
    for m in sorted({r.get("mode", "paper") for r in records}):
        recs = [r for r in records if r.get("mode", "paper") == m and r.get("lateral_deviation") is not None]
        d = np.array([abs(r["lateral_deviation"]) for r in recs])
        c = np.array([r["outcome"] == "caught" for r in recs])
        rows = []
        for lo in np.arange(0.0, (d.max() if d.size else 0.0) + 1e-12, step):
            sel = (d >= lo) & (d < lo + step)
            if sel.any():
                rows.append((round(float(lo), 6), int(c[sel].sum()), int(sel.sum())))
        out[m] = rows
    return out


def summarize(records: list[dict]) -> dict:
    """`trials`, `caught`, `success_rate`, `wilson95`, `outcomes`, per mode and overall, and the
    achieved-sigma distribution of the catches."""
    def block(recs):
        n = len(recs)
        caught = sum(r["outcome"] == "caught" for r in recs)
        sig = [r["sigma_achieved"] for r in recs if r["outcome"] == "caught" and r.get("sigma_achieved")]
        out = {"trials": n, "caught": caught, "success_rate": caught / n if n else 0.0,
               "wilson95": list(wilson95(caught, n)), "outcomes": dict(Counter(r["outcome"] for r in recs))}
        if sig:
            q = np.percentile(sig, [5, 50, 95])
            out["sigma_achieved"] = {"median": float(q[1]), "p5": float(q[0]), "p95": float(q[2])}
        within = reach95(recs)
        if within is not None:
            out["within_95_m"] = within  # caught >= 95 % of the throws this close to the plane
        return out

    s = block(records)
    modes = sorted({r.get("mode", "paper") for r in records})
    if len(modes) > 1:
        s["modes"] = {m: block([r for r in records if r.get("mode", "paper") == m]) for m in modes}
    return s


def write_summary(out_dir, records) -> dict:
    s = summarize(records)
    Path(out_dir, SUMMARY).write_text(json.dumps(s, indent=1))
    return s


# --- the campaign --------------------------------------------------------------------------

def _run_pool(path, mode, seed, todo, workers, writer, bar, restarts: int = 5) -> None:
    """Local worker processes. A worker that dies (killed, out of memory) breaks the pool;
    the finished trials are already on disk, so a new pool runs the rest."""
    from concurrent.futures.process import BrokenProcessPool  # noqa: PLC0415

    pending = list(todo)
    for attempt in range(restarts + 1):
        try:
            with ProcessPoolExecutor(max_workers=workers, initializer=_init_worker, initargs=(path, mode)) as ex:
                futures = {ex.submit(trial_record, i, seed + i): i for i in pending}
                for fut in as_completed(futures):
                    writer.write(fut.result())
                    pending.remove(futures[fut])
                    if bar:
                        bar.update()
            return
        except BrokenProcessPool:
            if attempt == restarts:
                raise
            print(f"campaign: a worker died; restarting the pool for {len(pending)} trials", file=sys.stderr)


def _progress(total, initial, desc):
    try:
        from tqdm import tqdm  # noqa: PLC0415
    except ImportError:  # tqdm is a dependency; fall back quietly if it is missing
        return None
    return tqdm(total=total, initial=initial, desc=desc, unit="trial", file=sys.stderr, dynamic_ncols=True)


def run_campaign(scenario=None, trials: int = 100, seed: int = 0, out_dir="out/campaign", *, mode=None,
                 workers: int = 1, scheduler=None, progress: bool = True) -> dict:
    """Run (or continue) a campaign and return its summary. `scenario` is a TOML path (None: the
    built-in paper.toml); `mode` overrides the scenario's; `scheduler` a Dask address (default
    DASK_SCHEDULER_ADDRESS when set; otherwise local processes)."""
    from ndacatch import catching  # noqa: PLC0415

    path = Path(scenario) if scenario is not None else catching.DEFAULT_SCENARIO
    for name, v, lo in (("trials", trials, 1), ("workers", workers, 1), ("seed", seed, 0)):
        if isinstance(v, bool) or not isinstance(v, int) or v < lo:
            raise ValueError(f"{name} must be an integer >= {lo}, got {v!r}")
    s = catching.load_scenario(path)  # fail early on a bad file or mode
    if mode:
        s.with_mode(mode)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    rec_path = out / RECORDS
    _repair(rec_path)
    run_mode = mode or s.mode.name
    # One directory may hold campaigns of both modes (for the comparison plot): a trial is
    # identified by its mode and index.
    done = {r["trial"] for r in read_records(out) if r.get("mode", "paper") == run_mode}
    todo = [i for i in range(trials) if i not in done]
    scheduler = scheduler or os.environ.get("DASK_SCHEDULER_ADDRESS")
    bar = _progress(trials, trials - len(todo), f"{s.name} {run_mode}") if progress else None
    writer = _Writer(rec_path)
    try:
        if not todo:
            pass
        elif scheduler:
            from distributed import Client, as_completed as dask_completed  # noqa: PLC0415

            with Client(scheduler) as client:
                futures = [client.submit(_dask_trial, str(path), mode, i, seed + i, pure=False) for i in todo]
                for fut in dask_completed(futures):
                    writer.write(fut.result())
                    if bar:
                        bar.update()
        elif workers == 1:
            _init_worker(str(path), mode)
            for i in todo:
                writer.write(trial_record(i, seed + i))
                if bar:
                    bar.update()
        else:
            _run_pool(str(path), mode, seed, todo, workers, writer, bar)
    finally:
        writer.close()
        if bar:
            bar.close()
    return write_summary(out, read_records(out))


def format_summary(s: dict) -> str:
    lines = []
    blocks = s.get("modes", {"all": s})
    for name, b in blocks.items():
        lo, hi = b["wilson95"]
        lines.append(f"{name}: {b['caught']}/{b['trials']} caught = {100 * b['success_rate']:.1f} % "
                     f"(Wilson 95 %: {100 * lo:.1f} - {100 * hi:.1f} %)")
        lines.append("  outcomes: " + ", ".join(f"{k} {v}" for k, v in sorted(b["outcomes"].items())))
        if b.get("within_95_m"):
            lines.append(f"  >= 95 % caught of the throws within {1e3 * b['within_95_m']:.0f} mm of the plane")
        if "sigma_achieved" in b:
            sa = b["sigma_achieved"]
            lines.append(f"  sigma achieved: median {sa['median']:.4g} (p5 {sa['p5']:.4g}, p95 {sa['p95']:.4g})")
    return "\n".join(lines)


def plot_report(out_dir, path=None, bins: int = 8) -> Path:
    """Success against lateral deviation per mode, the failure breakdown and the achieved-sigma
    histogram, from the records of `out_dir` (report.png)."""
    from ndacatch.plots import _pyplot  # noqa: PLC0415

    plt = _pyplot()
    records = read_records(out_dir)
    if not records:
        raise ValueError(f"no trial records in {out_dir}")
    path = Path(out_dir) / "report.png" if path is None else Path(path)
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8), dpi=110)
    modes = sorted({r.get("mode", "paper") for r in records})
    devs = [abs(r["lateral_deviation"]) for r in records if r.get("lateral_deviation") is not None]
    step = max(max(devs, default=0.01), 1e-3) / bins
    # The same bins as summary.json's deviation table (deviation_table).
    for m, rows in deviation_table(records, step).items():
        x, y, lo, hi = [], [], [], []
        for a, k, n in rows:
            w = wilson95(k, n)
            x.append((a + step / 2) * 1e3)
            y.append(k / n)
            lo.append(max(0.0, k / n - w[0]))
            hi.append(max(0.0, w[1] - k / n))
        ax[0].errorbar(x, y, yerr=[lo, hi], fmt="o-", capsize=3, label=m)
    ax[0].set_xlabel("|lateral deviation| at line 3 (mm)")
    ax[0].set_ylabel("caught (Wilson 95 %)")
    ax[0].set_ylim(-0.05, 1.05)
    ax[0].grid(alpha=0.3)
    ax[0].legend(fontsize=8)
    counts = Counter((r.get("mode", "paper"), r["outcome"]) for r in records)
    names = sorted({o for _, o in counts})
    width = 0.8 / len(modes)
    for k, m in enumerate(modes):
        ax[1].bar(np.arange(len(names)) + k * width, [counts[(m, o)] for o in names], width, label=m)
    ax[1].set_xticks(np.arange(len(names)) + 0.4 - width / 2, names, rotation=30, fontsize=7)
    ax[1].set_ylabel("trials")
    ax[1].legend(fontsize=8)
    for m in modes:
        sig = [r["sigma_achieved"] for r in records if r.get("mode", "paper") == m and r["outcome"] == "caught"
               and r.get("sigma_achieved")]
        if sig:
            ax[2].hist(sig, bins=20, alpha=0.6, label=m)
    ax[2].set_xlabel("sigma achieved (caught throws)")
    if ax[2].get_legend_handles_labels()[0]:
        ax[2].legend(fontsize=8)
    fig.suptitle(f"Campaign {Path(out_dir).name}: {len(records)} trials", fontsize=10)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path
