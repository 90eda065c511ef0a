"""The catching ablation of docs/catching.md: each catching lever of the controller switched on
alone on the realistic default (scenarios/paper.toml), then all together, in the predictive and
arm modes, with Wilson intervals; and the harder tier (scenarios/fast.toml, the ball at twice the
speed) with and without the levers.

    .venv/bin/python tools/catching_ablation.py --trials 500 --out out/catching

writes out/catching/<row>/<mode>/ (campaign records, resumable), ablation.json and ablation.md
(the table), and prints how the ball met the hand (relative speed at first contact, peak force,
time held) per row. `--rows` picks rows (names separated by ';'), `--modes` the modes.
"""

from __future__ import annotations

import argparse
import json
import sys
import tomllib
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from realism_ablation import markdown, put, to_toml  # noqa: E402  (one table and TOML writer for both)

from ndacatch import campaign  # noqa: E402
from ndacatch.campaign.statistics import CONTACT_KEYS  # noqa: E402
from ndacatch.catching.scenario import SCENARIO_DIR  # noqa: E402

# Each lever: the keys that switch it on ([control]: ControlSettings, control_settings.hpp;
# the hand-eye calibration: trial/hand_eye.hpp). The shipped files switch the arm's soft catch
# (impedance and squeeze) and the hand-eye calibration on; fast.toml also aims the arm off the
# grasp's centre (arm_aim_offset_y, _z), which the "no lever" rows zero.
NO_LEVER = {"control.catch_bandwidth_hz": 0.0,  # the squeeze of the soft catch goes with it
            "camera.calibration.hand_eye": False, "control.arm_aim_offset_y": 0.0, "control.arm_aim_offset_z": 0.0}
LEVERS = {
    "hand-eye calibration": {"camera.calibration.hand_eye": True},
    "re-planning while closing": {"control.replan_while_closing": True},
    "closing by the arrival's spread (1 sigma)": {"control.close_sigma": 1.0},
    "grasp margin (1 sigma)": {"control.grasp_margin": 1.0},
    "finger impedance (20 Hz, zeta 2)": {"control.catch_bandwidth_hz": 20.0, "control.catch_damping_ratio": 2.0,
                                         "control.catch_impedance_in_predictive": True},
}
ALL = {k: v for keys in LEVERS.values() for k, v in keys.items()}


def rows() -> dict[str, tuple[str, dict]]:
    """The ablation's rows: name -> (base scenario file, keys to set; none: the file as shipped)."""
    out = {"realistic default (no lever)": ("paper.toml", NO_LEVER)}
    out.update({f"+ {name}": ("paper.toml", {**NO_LEVER, **keys}) for name, keys in LEVERS.items()})
    out["all levers"] = ("paper.toml", ALL)
    out["realistic default as shipped (arm: impedance 15 Hz, zeta 2, squeeze 5 deg)"] = ("paper.toml", {})
    out["as shipped, with squeeze_deg's 10 deg (catch_squeeze_deg = 0)"] = ("paper.toml",
                                                                            {"control.catch_squeeze_deg": 0.0})
    hold_1s = {"control.hold_time": 1.0, "duration": 1.8}
    out["as shipped, judged after a 1 s hold"] = ("paper.toml", hold_1s)
    out["as shipped, judged after a 1 s hold, without the hand-eye calibration"] = (
        "paper.toml", {**hold_1s, "camera.calibration.hand_eye": False})
    out["as shipped, judged after a 1 s hold, squeeze 10 deg"] = ("paper.toml", {**hold_1s, "control.catch_squeeze_deg": 0.0})
    out["fast tier (no lever)"] = ("fast.toml", NO_LEVER)
    out["fast tier, all levers"] = ("fast.toml", ALL)
    out["fast tier as shipped"] = ("fast.toml", {})
    out["fast tier, squeeze 5 deg"] = ("fast.toml", {"control.catch_squeeze_deg": 5.0})
    out["fast tier as shipped, the ball met at the grasp's centre"] = (
        "fast.toml", {"control.arm_aim_offset_y": 0.0, "control.arm_aim_offset_z": 0.0})
    return out


def scenario_file(base: str, keys: dict, d: Path) -> Path:
    """The row's scenario: the shipped file itself, or a copy with `keys` set, written into d."""
    if not keys:
        return SCENARIO_DIR / base
    s = tomllib.loads((SCENARIO_DIR / base).read_text())
    for k, v in keys.items():
        put(s, k, v)
    path = d / "scenario.toml"
    path.write_text(to_toml(s) + "\n")
    return path


def contact_line(summary: dict) -> str:
    """How the ball met the hand, from a campaign summary's spreads."""
    parts = []
    for key, unit in CONTACT_KEYS.items():
        q = summary.get(key)
        if q:
            parts.append(f"{key} {q['median']:.3g} {unit} (p5 {q['p5']:.3g}, p95 {q['p95']:.3g})")
    return "; ".join(parts)


def main(argv=None) -> int:
    """Runs the ablation campaigns and writes ablation.json and ablation.md."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--trials", type=int, default=500)
    p.add_argument("--seed", type=int, default=500000, help="seed of trial 0 (default 500000: untuned)")
    p.add_argument("--modes", default="predictive,arm")
    p.add_argument("--rows", help="row names separated by ';' (default: all)")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--out", default="out/catching")
    args = p.parse_args(argv)
    table = rows()
    if args.rows:
        wanted = [w.strip() for w in args.rows.split(";")]
        unknown = [w for w in wanted if w not in table]
        if unknown:
            p.error(f"unknown rows {unknown}; the rows are {list(table)}")
        table = {k: v for k, v in table.items() if k in wanted}
    out = Path(args.out)
    results = {}
    for row, (base, keys) in table.items():
        d = out / "".join(c if c.isalnum() else "_" for c in row)
        d.mkdir(parents=True, exist_ok=True)
        path = scenario_file(base, keys, d)
        results[row] = {}
        for mode in args.modes.split(","):
            s = campaign.run_campaign(str(path), trials=args.trials, seed=args.seed, out_dir=str(d / mode),
                                      mode=mode, workers=args.workers, progress=False)
            results[row][mode] = {"caught": s["caught"], "trials": s["trials"], "outcomes": s["outcomes"],
                                  "contact": {k: s.get(k) for k in CONTACT_KEYS}}
            print(f"{row:45s} {mode:10s} {s['caught']}/{s['trials']}  {s['outcomes']}  {contact_line(s)}", flush=True)
    modes = args.modes.split(",")
    note = (f"{args.trials} throws per cell, seeds from {args.seed}; "
            f"`.venv/bin/python tools/catching_ablation.py --trials {args.trials}`")
    (out / "ablation.json").write_text(json.dumps(results, indent=1))
    (out / "ablation.md").write_text(markdown(results, modes, note))
    print(markdown(results, modes, note))
    return 0


if __name__ == "__main__":
    sys.exit(main())
