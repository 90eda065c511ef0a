"""The realism ablation of docs/realism.md: each realism factor of the realistic default
(scenarios/paper.toml) switched on alone in the ideal world (scenarios/ideal.toml), then all
together, against the success of each mode, with Wilson intervals.

    .venv/bin/python tools/realism_ablation.py --trials 500 --out out/ablation

writes out/ablation/<row>/<mode>/ (campaign records, resumable), ablation.json and
ablation.md (the table). `--rows` picks rows, `--modes` modes, `--set KEY=VALUE` adds a
sensitivity row with one key changed in the realistic default (e.g. contact.fingertip_restitution=0.3).
"""

from __future__ import annotations

import argparse
import json
import sys
import tomllib
from pathlib import Path

from ndacatch import campaign
from ndacatch.campaign.statistics import wilson95
from ndacatch.catching.measured_rates import record_rates
from ndacatch.catching.scenario import SCENARIO_DIR

DEFAULT_ROW = "all (realistic default)"

# Each factor: the dotted keys of paper.toml that make it (sections or single keys).
FACTORS = {
    "contact": ["contact", "ball.inertia_factor"],
    "air": ["air"],
    "model mismatch": ["perturbations.restitution_std", "perturbations.friction_std",
                       "perturbations.hand_restitution_std", "perturbations.hand_friction_std",
                       "perturbations.drag_coefficient_std", "perturbations.lift_std",
                       "perturbations.release_position_std", "perturbations.release_speed_std",
                       "perturbations.release_spin_std"],
    "sensing": ["camera", "perturbations.dropped_frames", "perturbations.extra_latency_max",
                "perturbations.camera_noise_std"],
    "actuators": ["motor"],
    "arm": ["arm"],
    "lateral deviation": ["perturbations.lateral_velocity_std"],
}


def get(d: dict, dotted: str):
    """The value at a dotted key (None when absent)."""
    for part in dotted.split("."):
        if not isinstance(d, dict) or part not in d:
            return None
        d = d[part]
    return d


def put(d: dict, dotted: str, value) -> None:
    """Sets a dotted key, creating tables on the way."""
    *head, last = dotted.split(".")
    for part in head:
        d = d.setdefault(part, {})
    d[last] = value


def to_toml(d: dict, prefix: str = "") -> str:
    """A minimal TOML writer for scenario dicts (scalars, arrays, nested tables, arrays of tables)."""
    def value(v):
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, str):
            return json.dumps(v)
        if isinstance(v, list):
            return "[" + ", ".join(value(x) for x in v) + "]"
        return repr(v)
    lines = [f"{k} = {value(v)}" for k, v in d.items()
             if not isinstance(v, dict) and not (isinstance(v, list) and v and isinstance(v[0], dict))]
    for k, v in d.items():
        name = f"{prefix}{k}"
        if isinstance(v, dict):
            lines += ["", f"[{name}]", to_toml(v, name + ".")]
        elif isinstance(v, list) and v and isinstance(v[0], dict):
            for item in v:
                lines += ["", f"[[{name}]]", to_toml(item, name + ".")]
    return "\n".join(line for line in lines if line is not None)


def variant(ideal: dict, real: dict, keys: list[str], name: str) -> dict:
    """The ideal scenario with `keys` taken from the realistic one."""
    out = json.loads(json.dumps(ideal))
    out["name"] = name
    for key in keys:
        v = get(real, key)
        if v is not None:
            put(out, key, json.loads(json.dumps(v)))
    return out


def rows(ideal: dict, real: dict, settings: list[str]) -> dict[str, dict]:
    """The ablation's scenarios by row name."""
    out = {"ideal": dict(ideal, name="ideal")}
    for factor, keys in FACTORS.items():
        if any(get(real, k) is not None for k in keys):
            out[factor + " alone"] = variant(ideal, real, keys, factor)
    out[DEFAULT_ROW] = dict(real)
    for s in settings:  # KEY=VALUE, several joined by '&' for one row
        v = dict(json.loads(json.dumps(real)))
        names = []
        for item in s.split("&"):
            key, raw = item.split("=", 1)
            put(v, key, json.loads(raw))
            names.append(f"{key} = {raw}")
        out["default, " + ", ".join(names)] = v
    return out


def main(argv=None) -> int:
    """Runs the ablation campaigns and writes ablation.json and ablation.md."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--trials", type=int, default=500)
    p.add_argument("--seed", type=int, default=100000, help="seed of trial 0 (default 100000: untuned)")
    p.add_argument("--modes", default="paper,predictive,arm")
    p.add_argument("--rows", help="row names separated by ';' (default: all)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="a sensitivity row (several keys of one row joined by '&')")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--out", default="out/ablation")
    p.add_argument("--rates", type=int, default=0, metavar="N",
                   help="run the realistic default itself with N throws per mode and store them as its measured "
                        "rates (python/ndacatch/data/measured_rates.json, printed by `ndacatch catch`)")
    args = p.parse_args(argv)
    ideal = tomllib.loads((SCENARIO_DIR / "ideal.toml").read_text())
    real = tomllib.loads((SCENARIO_DIR / "paper.toml").read_text())
    table = rows(ideal, real, args.set)
    if args.rows:
        wanted = [w.strip() for w in args.rows.split(";")]
        table = {k: v for k, v in table.items() if k in wanted}
    out = Path(args.out)
    results = {}
    for row, scenario in table.items():
        d = out / "".join(c if c.isalnum() else "_" for c in row)
        d.mkdir(parents=True, exist_ok=True)
        default = row == DEFAULT_ROW
        path = SCENARIO_DIR / "paper.toml" if default else d / "scenario.toml"  # the default as shipped
        if not default:
            path.write_text(to_toml(scenario) + "\n")
        trials = max(args.trials, args.rates) if default else args.trials
        results[row] = {}
        summaries = {}
        for mode in args.modes.split(","):
            s = campaign.run_campaign(str(path), trials=trials, seed=args.seed,
                                      out_dir=str(d / mode), mode=mode, workers=args.workers, progress=False)
            summaries[mode] = s
            results[row][mode] = {"caught": s["caught"], "trials": s["trials"], "outcomes": s["outcomes"]}
            print(f"{row:40s} {mode:10s} {s['caught']}/{s['trials']}", flush=True)
        if default and args.rates:
            record_rates(path, summaries, args.seed,
                         f".venv/bin/python tools/realism_ablation.py --rows '{DEFAULT_ROW}' --rates {args.rates}")
    (out / "ablation.json").write_text(json.dumps(results, indent=1))
    note = (f"{args.trials} throws per cell ({max(args.trials, args.rates)} for the default), seeds from "
            f"{args.seed}; `.venv/bin/python tools/realism_ablation.py --trials {args.trials} --rates {args.rates}`")
    table_md = markdown(results, args.modes.split(","), note)
    (out / "ablation.md").write_text(table_md)
    print(table_md)
    return 0


def markdown(results: dict, modes: list[str], note: str) -> str:
    """The ablation table: caught % and Wilson 95 % interval per row and mode, then `note`."""
    lines = ["| world | " + " | ".join(modes) + " |", "|---|" + "---|" * len(modes)]
    for row, by_mode in results.items():
        cells = []
        for m in modes:
            r = by_mode.get(m)
            if r is None:
                cells.append("")
                continue
            lo, hi = wilson95(r["caught"], r["trials"])
            cells.append(f"{100 * r['caught'] / r['trials']:.1f} % ({100 * lo:.1f}-{100 * hi:.1f})")
        lines.append(f"| {row} | " + " | ".join(cells) + " |")
    lines.append("")
    lines.append(note)
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.exit(main())
