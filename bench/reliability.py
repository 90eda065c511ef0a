"""Long-run stability: many consecutive catching trials in one process, and the memory they keep.

`python bench/reliability.py --trials 10000` runs trials 0..N-1 of a scenario (default: the
built-in paper.toml; trial i uses seed i) one after another in this process, samples the resident
set size (/proc/self/statm) every K trials, and reports the growth after a warm-up (the first
trials fill caches, the allocator's arenas and the plan) as the RSS difference and as the slope
of a least-squares line through the samples, in bytes per trial. A trial that raises is counted
as an error; a crash would end the process, so finishing is itself the "crashes: 0".
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from collections import Counter

import numpy as np

_PAGE = os.sysconf("SC_PAGE_SIZE")


def rss_bytes() -> int:
    """Resident set size of this process now (Linux /proc/self/statm)."""
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * _PAGE


def measure(run_one, trials: int, every: int = 100, warmup: int = 500, progress: bool = False) -> dict:
    """Call run_one(i) for i in 0..trials-1, sampling RSS every `every` calls.

    Returns trials, errors (calls that raised, with the first message), outcomes (a Counter of
    run_one's return values), rss_warm (RSS at the first sample at or after `warmup` calls),
    rss_end, growth_bytes (end - warm), slope_bytes_per_trial (least-squares over the samples
    from the warm-up on; None with fewer than two) and samples [(calls, rss)].
    """
    if trials < 1 or every < 1 or not 0 <= warmup < trials:
        raise ValueError("need trials >= 1, every >= 1 and 0 <= warmup < trials")
    bar = None
    if progress:
        from tqdm import tqdm  # noqa: PLC0415

        bar = tqdm(total=trials, unit="trial", file=sys.stderr, dynamic_ncols=True)
    samples, outcomes, errors, first_error = [(0, rss_bytes())], Counter(), 0, None
    for i in range(trials):
        try:
            outcomes[run_one(i)] += 1
        except Exception as err:  # counted, not fatal: the run is about surviving
            errors += 1
            first_error = first_error or f"trial {i}: {type(err).__name__}: {err}"
        if (i + 1) % every == 0 or i + 1 == trials:
            samples.append((i + 1, rss_bytes()))
        if bar:
            bar.update()
    if bar:
        bar.close()
    warm = [(n, r) for n, r in samples if n >= warmup]
    slope = None
    if len(warm) >= 2:
        n, r = np.array(warm, dtype=float).T
        slope = float(np.polyfit(n, r, 1)[0])
    return {"trials": trials, "errors": errors, "first_error": first_error, "outcomes": dict(outcomes),
            "warmup": warmup, "every": every, "rss_start": samples[0][1], "rss_warm": warm[0][1],
            "rss_end": samples[-1][1], "growth_bytes": samples[-1][1] - warm[0][1],
            "slope_bytes_per_trial": slope, "samples": samples}


def trial_runner(scenario=None):
    """run_one(i) for measure(): trial i (seed i) of `scenario` (a path, a Scenario or None for
    paper.toml), without the 1 kHz logs (the campaigns' fast path); returns the outcome."""
    from ndacatch import catching  # noqa: PLC0415

    s = scenario if hasattr(scenario, "mode") else catching.load_scenario(scenario)
    catching.scenario_plan(s)  # plan before the first sample
    return lambda i: catching.run_trial(s, i, log=False).outcome.name


def format_report(r: dict, seconds: float) -> str:
    """The figures of measure() as the text the script prints."""
    mib = 1024 * 1024
    slope = "-" if r["slope_bytes_per_trial"] is None else f"{r['slope_bytes_per_trial']:.1f} bytes/trial"
    return "\n".join([
        f"trials: {r['trials']} in {seconds:.0f} s, errors: {r['errors']}, crashes: 0",
        "outcomes: " + ", ".join(f"{k} {v}" for k, v in sorted(r["outcomes"].items())),
        f"RSS: start {r['rss_start'] / mib:.1f} MiB, after {r['warmup']} warm-up trials {r['rss_warm'] / mib:.1f} MiB, "
        f"end {r['rss_end'] / mib:.1f} MiB",
        f"growth after warm-up: {r['growth_bytes'] / 1024:.0f} KiB; fitted slope {slope}",
    ] + ([f"first error: {r['first_error']}"] if r["first_error"] else []))


def main(argv=None) -> int:
    """The command line of bench/reliability.py; 1 if a trial raised, 2 for bad arguments."""
    ap = argparse.ArgumentParser(prog="python bench/reliability.py",
                                 description="N consecutive trials in one process: memory growth and errors.")
    ap.add_argument("--trials", type=int, default=10000)
    ap.add_argument("--every", type=int, default=100, help="sample RSS every K trials")
    ap.add_argument("--warmup", type=int, default=None, help="trials before the growth is measured (default N/10)")
    ap.add_argument("--scenario", default=None, help="scenario TOML (default: the built-in paper.toml)")
    ap.add_argument("--json", default=None, help="write the figures (and the RSS samples) to this file")
    ap.add_argument("--quiet", action="store_true", help="no progress bar")
    a = ap.parse_args(argv)
    warmup = a.trials // 10 if a.warmup is None else a.warmup
    t0 = time.perf_counter()
    try:
        r = measure(trial_runner(a.scenario), a.trials, a.every, warmup, progress=not a.quiet)
    except ValueError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    seconds = time.perf_counter() - t0
    print(format_report(r, seconds))
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(dict(r, seconds=seconds), fh, indent=1)
    return 0 if r["errors"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
