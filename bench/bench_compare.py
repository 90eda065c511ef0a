"""The benchmark suites of `python bench/run.py --suite ...`: ndacatch side by side with what
users would pick instead.

Suites (`--suite all` runs them in this order, in one process, on one machine):

- grasp: the grasp math per call against numpy/SciPy (`bench_grasp`);
- sim: one 1 kHz tick of the paper scenario, ndacatch (C++ Bullet world, analytic renderer,
  C++ tracker and phase controller, timed inside `run_trial`) against the same scene in
  pybullet + OpenCV's Python bindings (`bench_pybullet`, timed from Python), stage
  by stage: median and p99 per tick and their ratio, the two interleaved trial by trial;
- campaign: `run_campaign` throughput with 1 and 2 workers at 1e2, 1e3, 1e4 trials
  (`bench_campaign`, a fresh process per run);
- memory: peak resident memory of one trial, of a campaign worker, of the pybullet scene.

`python bench/run.py --suite all --out docs/benchmarks.md` writes the tables (with the machine, date and command) and the
raw figures as JSON next to it (docs/benchmarks.json). Without pybullet / opencv-python-
headless (the `bench` extra) the pybullet columns say "not run" and why.
"""

from __future__ import annotations

import datetime
import json
import os
import platform
import shlex
import sys
import time
from pathlib import Path

import numpy as np

STAGES = ("physics", "render", "track", "control")
SUITES = ("grasp", "sim", "campaign", "memory")
COUNTS = (100, 1000, 10000)


def stats(us) -> dict:
    """Median, 99th percentile (numpy's linear interpolation) and mean of per-tick times in us."""
    a = np.asarray(us, dtype=float)
    return {"median": float(np.median(a)), "p99": float(np.percentile(a, 99)), "mean": float(a.mean()),
            "n": int(a.size)}


def _bar(total, desc, unit):
    """A transient tqdm progress bar on stderr."""
    from tqdm import tqdm  # noqa: PLC0415

    return tqdm(total=total, desc=desc, unit=unit, file=sys.stderr, dynamic_ncols=True, leave=False)


# --- the simulation loop ------------------------------------------------------------------

def sim_compare(trials: int = 3, ticks: int | None = None, seed: int = 0, progress: bool = True) -> dict:
    """Per-tick stage times of ndacatch and of the pybullet + cv2 scene on the paper scenario.

    Trial i (seed + i) runs in ndacatch three times: with its logs (the joint targets its
    controller produced and the ball's bounce, which the pybullet side replays), with stage
    timing (the per-tick figures) and bare (the wall time per tick); then the pybullet scene
    runs the same ticks. `ticks` caps the ticks per trial (both sides get the same ones).
    """
    import bench_mujoco, bench_pybullet  # noqa: PLC0415, E401
    from ndacatch import catching  # noqa: PLC0415
    from ndacatch.data import NDA_HAND_URDF  # noqa: PLC0415

    if isinstance(trials, bool) or not isinstance(trials, int) or trials < 1:
        raise ValueError(f"trials must be an integer >= 1, got {trials!r}")
    if ticks is not None and (isinstance(ticks, bool) or not isinstance(ticks, int) or ticks < 1):
        raise ValueError(f"ticks must be None or an integer >= 1, got {ticks!r}")
    scenario = catching.load_scenario()
    catching.scenario_plan(scenario)  # the plan (0.4 s) is not part of a tick
    catching.run_trial(scenario, seed, log=False)  # warm-up: first-call costs out of the figures
    why = bench_pybullet.missing()
    params = bench_pybullet.scene_params(scenario) if why is None else None

    nd = {k: [] for k in STAGES}
    pb = {k: [] for k in STAGES}
    nd_wall = pb_wall = 0.0
    nd_ticks = pb_ticks = 0
    pb_info = []
    outcomes, logged_runs = [], []  # logged_runs: (logs, ticks) of each throw, replayed by the MuJoCo side
    bar = None
    for i in range(trials):
        logged = catching.run_trial(scenario, seed + i, log=True)
        n = len(logged.t) if ticks is None else min(ticks, len(logged.t))
        if bar is None and progress and why is None:
            bar = _bar(trials * n, "pybullet ticks", "tick")
        timed = catching.run_trial(scenario, seed + i, log=False, time_stages=True)
        times = timed.stage_times_us  # the stages, and each tick's phase
        for k in nd:
            nd[k].extend(times[k][:n])
        t0 = time.perf_counter()
        bare = catching.run_trial(scenario, seed + i, log=False)
        nd_wall += time.perf_counter() - t0
        nd_ticks += len(logged.t)  # the bare run's wall covers the whole trial
        outcomes.append(bare.outcome.name)
        logged_runs.append((logged, n))
        if why is None:
            resync = bench_pybullet.after_bounce(logged.ball_true, params["ball"]["radius"])
            r = bench_pybullet.run_ticks(params, NDA_HAND_URDF, logged.q_target[:n], logged.q[0], bar, resync)
            for k in STAGES:
                pb[k].extend(r["times"][k])
            pb_wall += r["wall_s"]
            pb_ticks += r["ticks"]
            pb_info.append({k: r[k] for k in ("ticks", "found", "contact_ticks_sampled", "track_error_median_mm")})
    if bar is not None:
        bar.close()

    def block(times, wall, count):
        """Per-stage statistics, wall time per tick and real-time factor of one side."""
        total = np.sum([times[k] for k in STAGES], axis=0)
        out = {k: stats(times[k]) for k in STAGES}
        out["total"] = stats(total)
        out["wall_us_per_tick"] = wall / count * 1e6
        out["real_time_factor"] = 1e3 / out["wall_us_per_tick"]  # 1 ms of simulated time per tick
        return out

    res = {"scenario": scenario.name, "trials": trials, "seed": seed, "ticks_per_trial": ticks,
           "camera": f"{scenario.camera['width']}x{scenario.camera['height']}",
           "ndacatch": block(nd, nd_wall, nd_ticks), "ndacatch_outcomes": outcomes,
           "mujoco": bench_mujoco.physics_block(scenario, logged_runs, NDA_HAND_URDF)}
    if why is not None:
        res["pybullet"] = {"not_run": why}
        return res
    import cv2  # noqa: PLC0415
    import pybullet  # noqa: PLC0415, F401

    res["pybullet"] = block(pb, pb_wall, pb_ticks)
    res["pybullet"]["trials"] = pb_info
    res["pybullet"]["versions"] = {"pybullet": _version("pybullet"), "opencv": cv2.__version__}
    res["ratio"] = {k: {q: res["pybullet"][k][q] / res["ndacatch"][k][q] for q in ("median", "p99")}
                    for k in (*STAGES, "total")}
    res["ratio"]["wall_us_per_tick"] = res["pybullet"]["wall_us_per_tick"] / res["ndacatch"]["wall_us_per_tick"]
    return res


def _version(dist: str) -> str | None:
    """The installed version of a distribution (None if absent)."""
    try:
        from importlib.metadata import version  # noqa: PLC0415

        return version(dist)
    except Exception:  # not installed as a distribution
        return None


# --- everything, and the report -----------------------------------------------------------

def machine() -> dict:
    """The machine the figures were measured on: CPU, cores, OS, Python and library versions."""
    cpu = platform.processor() or ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "system": f"{platform.system()} {platform.release()}",
            "python": platform.python_version(), "numpy": np.__version__,
            "date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")}


def _load() -> list[float]:
    """The load averages now (empty where the OS has none)."""
    try:
        return [round(x, 2) for x in os.getloadavg()]
    except OSError:
        return []


def run(suites=SUITES, *, quick: bool = False, max_trials: int = COUNTS[-1], sim_trials: int = 3,
        sim_ticks: int | None = None, repeat: int = 20000, progress: bool = True) -> dict:
    """Run the chosen suites and return every figure (JSON-ready). `quick`: a smoke run
    (campaigns up to 100 trials, one short pybullet trial, fewer grasp calls)."""
    unknown = [s for s in suites if s not in SUITES]
    if unknown:
        raise ValueError(f"unknown suite(s) {unknown}; choose from {', '.join(SUITES)} or all")
    if isinstance(max_trials, bool) or not isinstance(max_trials, int) or max_trials < 1:
        raise ValueError(f"max_trials must be an integer >= 1, got {max_trials!r}")
    if quick:
        max_trials, sim_trials, sim_ticks, repeat = min(max_trials, 100), 1, sim_ticks or 300, min(repeat, 2000)
    # The machine may be shared: its load is recorded as each suite starts.
    out = {"machine": machine(), "load_before": _load(), "quick": quick, "load_at_start_of": {}}
    if "grasp" in suites:
        out["load_at_start_of"]["grasp"] = _load()
        import bench_grasp  # noqa: PLC0415

        out["grasp"] = bench_grasp.run(repeat)
    if "sim" in suites:
        out["load_at_start_of"]["sim"] = _load()
        out["sim"] = sim_compare(sim_trials, sim_ticks, progress=progress)
    if "campaign" in suites:
        import bench_campaign  # noqa: PLC0415

        out["load_at_start_of"]["campaign"] = _load()
        counts = tuple(c for c in COUNTS if c <= max_trials) or (max_trials,)
        out["campaign"] = bench_campaign.campaign_scaling(counts)
    if "memory" in suites:
        import bench_campaign  # noqa: PLC0415

        out["load_at_start_of"]["memory"] = _load()
        out["memory"] = bench_campaign.memory(300 if quick else 1000)
        if "campaign" in out:  # a worker of the 2-worker runs: the largest reaped child
            out["memory"]["campaign_worker"] = [{"trials": r["trials"], "kb": r["children_kb"]}
                                                for r in out["campaign"] if r["workers"] == 2]
            out["memory"]["campaign_one_process"] = [{"trials": r["trials"], "kb": r["self_kb"]}
                                                     for r in out["campaign"] if r["workers"] == 1]
    out["load_after"] = _load()
    return out


def _us(x: float) -> str:
    """Microseconds for a table cell."""
    return f"{x:,.0f}" if x >= 100 else f"{x:.1f}"


def _mb(kb) -> str:
    """kB as MB for a table cell."""
    return f"{kb / 1024:.0f} MB"


def to_markdown(r: dict, command: str) -> str:
    """docs/benchmarks.md: a table per suite run, with the machine, date and command."""
    m = r["machine"]
    lines = ["# Benchmarks against what users would pick instead", "",
             f"Measured by `{command}` on {m['date']}: {m['cpu']}, {m['cores']} cores, {m['system']}, "
             f"Python {m['python']}, numpy {m['numpy']}"
             + (f", pybullet {r['sim']['pybullet']['versions']['pybullet']}, opencv-python-headless "
                f"{r['sim']['pybullet']['versions']['opencv']}" if "versions" in r.get("sim", {}).get("pybullet", {})
                else "") + ".",
             f"Load average (1, 5, 15 min) before: {r['load_before']}, "
             + "".join(f"at the start of {k}: {v}, " for k, v in r.get("load_at_start_of", {}).items() if v)
             + f"after: {r['load_after']}"
             + (" (a quick smoke run: small counts)" if r.get("quick") else "") + ".", ""]
    if "grasp" in r:
        import bench_grasp  # noqa: PLC0415

        lines += ["## Grasp math per call: C++ and the binding against numpy/SciPy", "",
                  "The same formulas in `bench/numpy_reference.py` (numpy + SciPy), timed per call "
                  "(medians of 15 repeats).", "", "```", bench_grasp.format_table(r["grasp"]), "```", ""]
    if "sim" in r:
        import bench_mujoco  # noqa: PLC0415

        lines += _sim_markdown(r["sim"]) + bench_mujoco.markdown(r["sim"])
    if "campaign" in r:
        lines += ["## Campaign throughput", "",
                  "`run_campaign` on the paper scenario into a fresh directory, in a fresh process, timed from "
                  "the call to the summary on disk (worker start-up, each worker's 21-candidate plan and one "
                  "fsync'ed JSON line per trial included).", "",
                  "| trials | workers | wall (s) | trials/s | ms per trial | caught | load average before |",
                  "|---|---|---|---|---|---|---|"]
        cores = r["machine"]["cores"] or 1
        busy = False
        for c in r["campaign"]:
            load = c.get("load_before", [0])[0]
            mark = " *" if load > cores else ""
            busy |= bool(mark)
            lines.append(f"| {c['trials']:,} | {c['workers']} | {c['wall_s']:.1f} | {c['trials_per_s']:.1f} | "
                         f"{c['ms_per_trial']:.1f} | {c['caught']}/{c['trials']} | {load}{mark} |")
        if busy:
            lines += ["", f"\\* started with a 1-minute load average above the {cores} cores: other jobs shared the "
                      "machine during that run, so its time per trial includes waiting for a core."]
        lines.append("")
    if "memory" in r:
        mem = r["memory"]
        lines += ["## Peak memory", "", "Peak resident set (VmHWM of a fresh process; for campaign workers "
                  "`ru_maxrss` of RUSAGE_CHILDREN, the largest worker).", "", "| what | peak RSS |", "|---|---|",
                  f"| `import ndacatch` alone | {_mb(mem['import_ndacatch']['self_kb'])} |",
                  f"| one paper trial with its 1 kHz logs (`run_trial(log=True)`) | {_mb(mem['one_trial']['self_kb'])} |"]
        for w in mem.get("campaign_one_process", []):
            lines.append(f"| a 1-worker campaign of {w['trials']:,} trials (in-process) | {_mb(w['kb'])} |")
        for w in mem.get("campaign_worker", []):
            lines.append(f"| one worker of a 2-worker campaign of {w['trials']:,} trials | {_mb(w['kb'])} |")
        pbm = mem.get("pybullet_scene")
        if pbm is not None:
            if "not_run" in pbm:
                lines.append(f"| the pybullet + cv2 scene | not run: {pbm['not_run']} |")
            else:  # the process first runs the ndacatch trial whose joint targets the scene replays
                lines.append(f"| the pybullet + cv2 scene, {pbm['ticks']} ticks, in a process that first ran one "
                             f"ndacatch trial ({_mb(pbm['before_kb'])} before the scene) | {_mb(pbm['self_kb'])} "
                             f"(+{_mb(pbm['self_kb'] - pbm['before_kb'])}) |")
        lines.append("")
    return "\n".join(lines)


def _sim_markdown(s: dict) -> list[str]:
    """The sim suite's section of docs/benchmarks.md."""
    nd, pb = s["ndacatch"], s["pybullet"]
    lines = ["## One simulation tick: ndacatch against pybullet + OpenCV", "",
             f"The {s['scenario']} scenario ({s['trials']} throw(s), seeds {s['seed']}-{s['seed'] + s['trials'] - 1}"
             + (f", first {s['ticks_per_trial']} ticks each" if s["ticks_per_trial"] else "")
             + f"), camera {s['camera']} at 1 kHz, one core. Microseconds per tick; ratio = pybullet / ndacatch.", ""]
    if "not_run" in pb:
        lines += ["| stage | ndacatch median | ndacatch p99 |", "|---|---|---|"]
        for k in (*STAGES, "total"):
            lines.append(f"| {k} | {_us(nd[k]['median'])} | {_us(nd[k]['p99'])} |")
        lines += ["", f"pybullet + OpenCV: **not run**: {pb['not_run']}.", ""]
        return lines
    ra = s["ratio"]
    lines += ["| stage | ndacatch median | ndacatch p99 | pybullet median | pybullet p99 | ratio median | ratio p99 |",
              "|---|---|---|---|---|---|---|"]
    for k in (*STAGES, "total"):
        b = "**" if k == "total" else ""
        lines.append(f"| {b}{k}{b} | {_us(nd[k]['median'])} | {_us(nd[k]['p99'])} | {_us(pb[k]['median'])} | "
                     f"{_us(pb[k]['p99'])} | {b}{ra[k]['median']:.0f}x{b} | {b}{ra[k]['p99']:.0f}x{b} |")
    lines.append(f"| wall per tick (whole loop, mean) | {_us(nd['wall_us_per_tick'])} | | {_us(pb['wall_us_per_tick'])} | "
                 f"| {ra['wall_us_per_tick']:.0f}x | |")
    lines.append(f"| real-time factor | {nd['real_time_factor']:.1f}x | | {pb['real_time_factor']:.3f}x | | | |")
    found = sum(t["found"] for t in pb["trials"])
    ticks = sum(t["ticks"] for t in pb["trials"])
    err = [t["track_error_median_mm"] for t in pb["trials"] if t["track_error_median_mm"] is not None]
    lines += ["", "What each side does per tick:", "",
              "- ndacatch (timed in C++ inside `run_trial(time_stages=True)`): physics = one 1 ms step of its "
              "Bullet multibody world (hand PD torques, ball, analytic table bounce, contacts); render = the "
              "analytic 256x256 gray frame with sensor noise; track = the windowed threshold + moments tracker "
              "(whole-frame contours to acquire) with the ellipse correction; control = the ball estimate and the "
              "phase controller. Wall per tick = a bare `run_trial` timed from Python / its ticks.",
              "- pybullet (timed from Python with `perf_counter`): physics = `stepSimulation` (1 ms, 10 solver "
              "iterations) with the hand from the same URDF (`loadURDF`, fixed base), the ball, table and backdrop; "
              "render = `getCameraImage` (ER_TINY_RENDERER, DIRECT mode) at the same size, eye, target and field "
              "of view, into numpy; track = cv2 gray conversion, threshold + `cv2.moments` in a window, "
              "`cv2.findContours` to acquire, the pixel to a point on y = 0; control = "
              "`setJointMotorControlArray` (POSITION_CONTROL) toward the joint targets ndacatch's controller "
              "produced for the same throw (replayed: pybullet has no controller of its own, so its control "
              "column is only the motor command). Bullet's restitution at 1 kHz depends on where the impact "
              "falls within a step, so the pybullet ball is set to ndacatch's post-bounce state 3 ticks after "
              "the bounce (outside the timing) so that both balls fly into the hand. Wall per tick = the loop / "
              "its ticks, without the sampled checks.",
              f"- The cv2 tracker found the ball in {found} of {ticks} pybullet frames (the ball starts outside "
              "the view); its median error on y = 0 against the true ball"
              + (f": {np.median(err):.1f} mm." if err else ": -."),
              f"- ndacatch outcomes: {', '.join(s['ndacatch_outcomes'])}; ball-hand contact in pybullet in "
              f"{sum(t['contact_ticks_sampled'] for t in pb['trials'])} of {sum(-(-t['ticks'] // 10) for t in pb['trials'])}"
              " sampled ticks (every 10th).", ""]
    return lines


KEEP_MARKER = "<!-- sections below are written by hand; bench/run.py keeps them -->"


def kept_sections(path: Path) -> str:
    """The hand-written part of an existing report (from KEEP_MARKER on), to keep on rewriting it."""
    text = path.read_text() if path.exists() else ""
    i = text.find(KEEP_MARKER)
    return "\n" + text[i:] if i >= 0 else ""


def main(args) -> int:
    """The entry of `python bench/run.py --suite ...` for figures written to a file or more
    than the grasp suite; argument errors raise ValueError."""
    suites = SUITES if args.suite == "all" else (args.suite,)
    r = run(suites, quick=args.quick, max_trials=args.max_trials, sim_trials=args.sim_trials,
            repeat=args.repeat, progress=True)
    command = "python bench/run.py " + " ".join(shlex.quote(a) for a in args.argv)
    md = to_markdown(r, command)
    if args.out:
        out = Path(args.out)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(md + "\n" + kept_sections(out))
        out.with_suffix(".json").write_text(json.dumps(r, indent=1) + "\n")
    print(json.dumps(r, indent=2) if args.json else md)
    if args.out:
        print(f"wrote {args.out}, {Path(args.out).with_suffix('.json')}", file=sys.stderr)
    return 0
