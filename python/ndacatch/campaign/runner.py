"""Monte Carlo campaigns: many throws of a scenario, run where the caller says.

`run_campaign(...)` runs trials 0..N-1 with seeds seed+0 .. seed+N-1 in this process (one
worker), on local worker processes, or on a Dask cluster (an address, or
DASK_SCHEDULER_ADDRESS), and appends each trial's record to `trials.jsonl` as it finishes
(`records`); a rerun into the same directory runs only the trials not yet recorded. A trial
depends on nothing but the scenario and its seed, so the records are the same whatever the
number of workers or the executor. `summary.json` holds the statistics (`statistics`).
"""

from __future__ import annotations

import os
import sys
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

from ndacatch.campaign.records import RECORDS, RecordWriter, read_records, record_mode, repair
from ndacatch.campaign.statistics import write_summary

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
    rec = {"trial": index, "seed": seed, "mode": scenario.mode.name}
    rec.update(catching.trial_summary(r, scenario))
    rec["dropped_frames"] = int(r.dropped_frames)
    rec["perturbations"] = r.draw.to_dict()
    return rec


def _dask_trial(record, scenario_path, mode, index, seed):
    """One trial on a Dask worker, which loads the scenario on its first trial."""
    if _worker.get("path") != str(scenario_path) or _worker.get("mode") != mode:
        _init_worker(scenario_path, mode)
    return record(index, seed)


# --- the executors -------------------------------------------------------------------------

def _run_here(record, path, mode, seed, todo, writer, bar) -> None:
    """All trials in this process, one after another."""
    _init_worker(path, mode)
    for i in todo:
        writer.write(record(i, seed + i))
        if bar:
            bar.update()


def _run_dask(record, path, mode, seed, todo, writer, bar, scheduler) -> None:
    """The trials on the Dask cluster at `scheduler`, recorded as they finish."""
    from distributed import Client, as_completed as dask_completed  # noqa: PLC0415

    with Client(scheduler) as client:
        futures = [client.submit(_dask_trial, record, path, mode, i, seed + i, pure=False) for i in todo]
        for fut in dask_completed(futures):
            writer.write(fut.result())
            if bar:
                bar.update()


def _run_pool(record, path, mode, seed, todo, workers, writer, bar, restarts: int = 5) -> None:
    """Local worker processes. A worker that dies (killed, out of memory) breaks the pool;
    the finished trials are already on disk, so a new pool runs the rest."""
    from concurrent.futures.process import BrokenProcessPool  # noqa: PLC0415

    pending = list(todo)
    for attempt in range(restarts + 1):
        try:
            with ProcessPoolExecutor(max_workers=workers, initializer=_init_worker, initargs=(path, mode)) as ex:
                futures = {ex.submit(record, i, seed + i): i for i in pending}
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
    """A tqdm progress bar on stderr (None if tqdm is missing)."""
    try:
        from tqdm import tqdm  # noqa: PLC0415
    except ImportError:  # tqdm is a dependency; fall back quietly if it is missing
        return None
    return tqdm(total=total, initial=initial, desc=desc, unit="trial", file=sys.stderr, dynamic_ncols=True)


# --- the campaign --------------------------------------------------------------------------

def run_campaign(scenario=None, trials: int = 100, seed: int = 0, out_dir="out/campaign", *, mode=None,
                 workers: int = 1, scheduler=None, progress: bool = True, record=trial_record) -> dict:
    """Run (or continue) a campaign and return its summary. `scenario` is a TOML path (None: the
    built-in paper.toml); `mode` overrides the scenario's; `scheduler` a Dask address (default
    DASK_SCHEDULER_ADDRESS when set; otherwise local processes). `record(index, seed)` runs one
    trial in a worker, whose scenario is loaded, and returns its record (default
    `trial_record`); with several workers or Dask it must be picklable (a module-level function
    or a functools.partial of one)."""
    from ndacatch import catching  # noqa: PLC0415

    path = Path(scenario) if scenario is not None else catching.DEFAULT_SCENARIO
    for name, v, lo in (("trials", trials, 1), ("workers", workers, 1), ("seed", seed, 0)):
        if isinstance(v, bool) or not isinstance(v, int) or v < lo:
            raise ValueError(f"{name} must be an integer >= {lo}, got {v!r}")
    s = catching.load_scenario(path)  # fail early on a bad file or mode
    # The mode by name (a Mode or a str may be given): records, resumption and workers use it.
    run_mode = (s.with_mode(mode) if mode else s).mode.name
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    rec_path = out / RECORDS
    repair(rec_path)
    # One directory may hold campaigns of both modes (for the comparison plot): a trial is
    # identified by its mode and index.
    done = {r["trial"] for r in read_records(out) if record_mode(r) == run_mode}
    todo = [i for i in range(trials) if i not in done]
    scheduler = scheduler or os.environ.get("DASK_SCHEDULER_ADDRESS")
    bar = _progress(trials, trials - len(todo), f"{s.name} {run_mode}") if progress else None
    writer = RecordWriter(rec_path)
    try:
        if not todo:
            pass
        elif scheduler:
            _run_dask(record, str(path), run_mode, seed, todo, writer, bar, scheduler)
        elif workers == 1:
            _run_here(record, str(path), run_mode, seed, todo, writer, bar)
        else:
            _run_pool(record, str(path), run_mode, seed, todo, workers, writer, bar)
    finally:
        writer.close()
        if bar:
            bar.close()
    return write_summary(out, read_records(out))
