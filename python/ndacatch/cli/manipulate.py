"""`ndacatch catch --manipulate`: one throw, then the manipulation tasks on the held ball, with
the picture of the commanded and achieved object pose; and the campaign's record choice."""

from __future__ import annotations

import json
import tomllib
from pathlib import Path

from ndacatch.catching.scenario import SCENARIO_DIR

MANIPULATION_SCENARIO = SCENARIO_DIR / "manipulation.toml"


def has_manipulation_section(path) -> bool:
    """Whether a scenario TOML has a [manipulation] section (its campaign manipulates each catch)."""
    if path is None:
        return False
    try:
        return "manipulation" in tomllib.loads(Path(path).read_text())
    except (OSError, tomllib.TOMLDecodeError):
        return False  # the scenario loader reports the file's error


def format_manipulation(m: dict) -> str:
    """The lines a person reads: per task its outcome and measures, then the totals."""
    def g(x):
        """A sigma, or '-' (undefined: a ball held by two fingers)."""
        return "-" if x is None else f"{x:.4g}"

    lines = [f"manipulation with the {m['grasp']} grasp: sigma planned {g(m['sigma_planned'])}, "
             f"achieved {g(m['sigma_achieved'])}, at the start {g(m['sigma_start'])}"]
    for t in m["tasks"]:
        if not t.get("attempted", True):
            lines.append(f"  {t['name']:<10} not run: the ball was lost in an earlier task")
            continue
        time = "-" if t["task_time"] is None else f"{t['task_time'] * 1e3:.0f} ms"
        margin = "-" if t["friction_margin"] is None else f"{t['friction_margin']:.2f} N"
        lines.append(f"  {t['name']:<10} {'ok' if t['success'] else 'FAIL':<4} time {time:>7}, "
                     f"error {t['final_error'] * 1e3:.2f} mm / {t['final_error_deg']:.2f} deg, "
                     f"tracking {t['tracking_error'] * 1e3:.2f} mm, slip {t['slip'] * 1e3:.2f} mm, "
                     f"margin {margin}" + ("" if t["held"] else ", DROPPED"))
    off = ("-" if m["estimate_error"] is None else
           f"{m['estimate_error']:.2f} mm / {m['estimate_error_deg']:.2f} deg RMS while held")
    lines.append(f"tasks done: {sum(t['success'] for t in m['tasks'])}/{len(m['tasks'])}; "
                 f"the controller's ball estimate off the true ball: {off}")
    return "\n".join(lines)


def catch_and_manipulate(args, scenario, out: Path) -> list[str]:
    """Run the throw and the tasks; write trial.json (with `manipulation`) and manipulation.png.
    Returns the names written; raises ValueError for a bad setting."""
    from ndacatch import catching  # noqa: PLC0415
    from ndacatch.catching import manipulation as mp  # noqa: PLC0415
    from ndacatch.catching.manipulation_plots import plot_pose  # noqa: PLC0415

    tasks = [t.strip() for t in args.tasks.split(",")] if args.tasks else None
    result, man = mp.run_manipulation_trial(scenario, args.seed, grasp=args.grasp, tasks=tasks)
    summary = catching.trial_summary(result)
    summary["scenario"] = scenario.name
    written = ["trial.json"]
    print(f"scenario {scenario.name}, mode {scenario.mode.name}, seed {args.seed}, grasp {args.grasp}")
    print(catching.format_summary(summary))
    if man is None:
        print("not caught: no manipulation")
    else:
        summary["manipulation"] = mp.manipulation_record(result, man, args.grasp)
        print(format_manipulation(summary["manipulation"]))
        if not args.no_plots:
            plot_pose(man, out / "manipulation.png",
                      f"{scenario.name}, seed {args.seed}, {args.grasp} grasp: commanded (dashed), achieved (solid)"
                      + (", estimated (dotted)" if scenario.manipulation["sensing"] != "true" else ""))
            written.append("manipulation.png")
    (out / "trial.json").write_text(json.dumps(summary, indent=1))
    return written


def plot_campaign(out_dir, records) -> Path | None:
    """manipulation.png (sigma against success and task time) in a campaign directory whose
    records carry manipulation dicts; None (nothing drawn) otherwise."""
    from ndacatch.catching.manipulation_plots import plot_sigma_success  # noqa: PLC0415

    if not any(r.get("manipulation") for r in records):
        return None
    path = Path(out_dir) / "manipulation.png"
    plot_sigma_success(records, path)
    return path
