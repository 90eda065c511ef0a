"""Campaign throughput and peak memory, each measured in a fresh Python process.

A fresh process per measurement keeps one measurement's memory and warm caches out of the
next: `ru_maxrss` of RUSAGE_SELF is the peak resident set of that process, of
RUSAGE_CHILDREN the largest of its reaped children (the campaign's worker processes).

    python bench/bench_campaign.py campaign TRIALS WORKERS OUT_DIR
    python bench/bench_campaign.py trial          # one paper trial with its logs
    python bench/bench_campaign.py import         # `import ndacatch` alone
    python bench/bench_campaign.py pybullet TICKS # the pybullet + cv2 scene

Each prints one JSON line on stdout.
"""

from __future__ import annotations

import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path


def vm_hwm_kb() -> int:
    """Peak resident set of this process (kB), from /proc (ru_maxrss where /proc is absent)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1])
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss


def child(argv: list[str]) -> dict:
    """The measurement itself, in the fresh process."""
    what = argv[0]
    if what == "import":
        import ndacatch  # noqa: F401, PLC0415

        return {"self_kb": vm_hwm_kb()}
    if what == "trial":
        from ndacatch import catching  # noqa: PLC0415

        s = catching.load_scenario()
        r = catching.run_trial(s, 0, log=True)  # what `ndacatch catch` runs (with its 1 kHz logs)
        return {"self_kb": vm_hwm_kb(), "outcome": r.outcome.name, "ticks": len(r.t)}
    if what == "campaign":
        from ndacatch import campaign  # noqa: PLC0415

        trials, workers, out = int(argv[1]), int(argv[2]), argv[3]
        t0 = time.perf_counter()
        s = campaign.run_campaign(None, trials, 0, out, workers=workers, progress=True)
        wall = time.perf_counter() - t0
        return {"trials": trials, "workers": workers, "wall_s": wall, "caught": s["caught"],
                "self_kb": vm_hwm_kb(), "children_kb": resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss}
    if what == "pybullet":
        import bench_pybullet  # noqa: PLC0415
        from ndacatch import catching  # noqa: PLC0415
        from ndacatch.data import NDA_HAND_URDF  # noqa: PLC0415

        s = catching.load_scenario()
        ticks = int(argv[1])
        r = catching.run_trial(s, 0, log=True)
        before = vm_hwm_kb()
        n = min(ticks, len(r.t))
        bench_pybullet.run_ticks(bench_pybullet.scene_params(s), NDA_HAND_URDF, r.q_target[:n], r.q[0])
        return {"self_kb": vm_hwm_kb(), "before_kb": before, "ticks": n}
    raise SystemExit(f"bench_campaign: unknown measurement {what!r}")


def measure(*args, timeout: float | None = None) -> dict:
    """Run `child(args)` in a fresh interpreter and return its JSON (stderr, e.g. the
    campaign's progress bar, goes to ours)."""
    cmd = [sys.executable, str(Path(__file__).resolve()), *map(str, args)]
    out = subprocess.run(cmd, stdout=subprocess.PIPE, text=True, check=True, timeout=timeout).stdout
    return json.loads(out.strip().splitlines()[-1])


def campaign_scaling(counts=(100, 1000, 10000), workers=(1, 2)) -> list[dict]:
    """Wall time of `run_campaign` on the paper scenario for each trial count and worker
    count, from the start of the call (worker start-up and each worker's plan included) to
    the summary on disk, into a fresh directory each time."""
    rows = []
    for n in counts:
        for w in workers:
            load = [round(x, 2) for x in os.getloadavg()]
            with tempfile.TemporaryDirectory(prefix="ndacatch-bench-") as d:
                r = measure("campaign", n, w, d)
            r["load_before"] = load
            r["trials_per_s"] = n / r["wall_s"]
            r["ms_per_trial"] = r["wall_s"] / n * 1e3
            rows.append(r)
    return rows


def memory(pybullet_ticks: int | None = 1000) -> dict:
    """Peak resident memory (kB) of: importing ndacatch; one paper trial with its logs;
    the pybullet + cv2 scene over `pybullet_ticks` ticks (None: skipped)."""
    out = {"import_ndacatch": measure("import"), "one_trial": measure("trial")}
    if pybullet_ticks:
        import bench_pybullet  # noqa: PLC0415

        why = bench_pybullet.missing()
        out["pybullet_scene"] = {"not_run": why} if why else measure("pybullet", pybullet_ticks)
    return out


if __name__ == "__main__":
    print(json.dumps(child(sys.argv[1:])))
