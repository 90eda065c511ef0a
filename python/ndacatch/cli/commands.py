"""ndacatch: multi-fingered grasp analysis and high-manipulability ball catching with the
NDA Hand, simulated at 1 kHz. `ndacatch catch` runs one throw (the main job), `campaign`
many, `plan` the catching grasps, `analyze` seed 001's grasp properties
(or, with --quality, the wrench-space quality)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from ndacatch.catching.measured_rates import format_rates, measured_rates
from ndacatch.grasp import examples
from ndacatch.grasp.quality_report import format_quality, primary_grasp, quality_report
from ndacatch.grasp.report import format_report, grasp_report

# `ndacatch catch` without a scenario: the realistic default, caught by the project's best
# fixed-hand method (stereo prediction); `--mode paper` is the seed's strategy.
DEFAULT_CATCH_MODE = "predictive"
# Its default throw: one the predictive mode catches with all three fingers and the planned sigma
# (seed 1 ends in a two-finger pinch, seed 11 bounces off a finger). One throw is not the rate:
# the main job prints the measured campaign rates beside it.
DEFAULT_CATCH_SEED = 7


class CliError(Exception):
    """A user error: printed without a traceback, exit status 2."""


def load_matrix(path: str, name: str) -> np.ndarray:
    """A 2-D float matrix from a .npy or .csv (comma-separated) file."""
    p = Path(path)
    if not p.is_file():
        raise CliError(f"{name}: no such file: {path}")
    try:
        if p.suffix == ".npy":
            a = np.load(p, allow_pickle=False)
        elif p.suffix == ".csv":
            a = np.loadtxt(p, delimiter=",", ndmin=2)
        else:
            raise CliError(f"{name}: expected a .npy or .csv file, got {path}")
    except CliError:
        raise
    except Exception as err:  # numpy's parse errors are of many kinds
        raise CliError(f"{name}: cannot read {path}: {err}") from err
    if a.ndim == 1:
        a = a[:, None]
    if a.ndim != 2:
        raise CliError(f"{name}: expected a 2-D matrix in {path}, got {a.ndim}-D")
    return a


def _analyze_catch(args) -> int:
    """HO vs AHO for a catch planned with the NDA Hand on its arm."""
    from ndacatch import ArmHand  # noqa: PLC0415
    from ndacatch.planning import plan_arm_hand_grasp  # noqa: PLC0415

    try:
        r = plan_arm_hand_grasp(ArmHand.default(), args.catch, model=args.model, objective=args.objective)
    except (ValueError, TypeError) as err:
        raise CliError(str(err)) from err
    x, y, z = r.ball_center
    fixed = r.fixed_hand
    if args.json:
        print(json.dumps({"ball_center": r.ball_center.tolist(), "model": r.model, "feasible": r.feasible,
                          "reason": r.reason, "q_arm": r.q_arm.tolist(), "arm_joint_names": r.arm_joint_names,
                          "sigma": None if not r.feasible else r.sigma, "report": r.report,
                          "fixed_hand": {"feasible": fixed.feasible, "reason": fixed.reason,
                                         "sigma": fixed.sigma if fixed.feasible else None,
                                         "report": r.fixed_report}}, indent=2))
        return 0 if r.feasible else 1
    head = f"Catch at ({x:.3f}, {y:.3f}, {z:.3f}) m, {r.model} contacts, NDA Hand on its arm"
    print(head)
    print("fixed hand (arm at home): " + (f"feasible, sigma {fixed.sigma:.4g}" if fixed.feasible
                                          else f"infeasible: {fixed.reason}"))
    if not r.feasible:
        print(f"arm + hand: no grasp found: {r.reason}")
        return 1
    arm = ", ".join(f"{n} {v:+.4f}" for n, v in zip(r.arm_joint_names, r.q_arm))
    print(f"arm + hand: q_a = [{arm}] ({r.evaluations} plans tried), sigma {r.sigma:.4g} (hand), "
          f"{r.sigma_arm_hand:.4g} (arm + hand)")
    print()
    print(format_report(r.report, "The planned grasp, HO (fingers only) and AHO (J_AHO = [J_HO J_a])"))
    return 0


def _analyze_quality(args) -> int:
    """The wrench-space quality of contacts from files, or of the planner's primary grasp on the ball."""
    if bool(args.points) != bool(args.normals):
        raise CliError("give both --points and --normals (m x 3 each)")
    if args.points:
        points, normals = load_matrix(args.points, "--points"), load_matrix(args.normals, "--normals")
        center = np.asarray(args.center if args.center else points.mean(axis=0), dtype=float)
        title = f"Wrench-space quality of the contacts in {args.points} about {tuple(np.round(center, 6))}"
    else:
        points, normals, center = primary_grasp()
        title = "Wrench-space quality of the primary grasp: three contacts 120 deg apart on the 62 mm ball"
    try:
        report = quality_report(points, normals, center, model=args.model, friction=args.friction,
                                cone_edges=args.cone_edges)
    except (ValueError, TypeError) as err:
        raise CliError(str(err)) from err
    print(json.dumps(report, indent=2) if args.json else format_quality(report, title))
    return 0


def cmd_analyze(args) -> int:
    """`ndacatch analyze`: the properties of a built-in grasp, of G and J from files, or of a planned catch."""
    if args.quality:
        return _analyze_quality(args)
    if args.catch is not None:
        return _analyze_catch(args)
    if args.G or args.J:
        if not (args.G and args.J):
            raise CliError("give both --G and --J (and optionally --J-arm)")
        G, J = load_matrix(args.G, "--G"), load_matrix(args.J, "--J")
        J_arm = load_matrix(args.J_arm, "--J-arm") if args.J_arm else None
        title = f"Grasp from {args.G} and {args.J}" + (f" with arm {args.J_arm}" if J_arm is not None else "")
    else:
        ex = examples.EXAMPLES[args.example]()
        G, J, J_arm, title = ex.G, ex.J_hand, ex.J_arm, ex.description
    try:
        report = grasp_report(G, J, J_arm, rtol=args.rtol)
    except (ValueError, TypeError) as err:
        raise CliError(str(err)) from err
    if args.json:
        print(json.dumps(report, indent=2))
    else:
        print(format_report(report, title))
    return 0


def cmd_plan(args) -> int:
    """`ndacatch plan`: the catching-grasp plan, its table and pictures."""
    from ndacatch import Hand, plan_catch_grasps  # noqa: PLC0415
    from ndacatch.planning.plots import plot_hand_grasps, plot_sigma  # noqa: PLC0415

    try:
        hand = Hand.from_urdf(args.urdf) if args.urdf else Hand.nda()
        plan = plan_catch_grasps(hand, ball_speed_x=args.ball_speed, x_c=args.x_c, x2=args.x2,
                                 offset_limit_deg=args.offset_limit)
    except (ValueError, TypeError) as err:
        raise CliError(str(err)) from err
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    plan.save(out / "plan.json")
    plan.to_csv(out / "plan.csv")
    if args.json:
        print(json.dumps(plan.to_dict(), indent=1))
    else:
        print(plan.table())
    if not args.no_plots:
        plot_sigma(plan, out / "sigma.png")
        if plan.feasible:
            plot_hand_grasps(hand, plan, out / "hand.png")
    if not args.json:
        print(f"\nwrote {out / 'plan.json'}, {out / 'plan.csv'}" + ("" if args.no_plots else
                                                                   f", {out / 'sigma.png'}, {out / 'hand.png'}"))
    return 0


def cmd_catch(args) -> int:
    """`ndacatch catch`: one throw, its summary, trial.json and pictures."""
    from ndacatch import catching  # noqa: PLC0415
    from ndacatch.catching import trial_plots  # noqa: PLC0415

    if args.manipulate:
        return _catch_and_manipulate(args)
    # The built-in default is caught by the best fixed-hand method; a file keeps its own mode.
    mode = args.mode or (DEFAULT_CATCH_MODE if args.scenario is None else None)
    record = _recorder() if args.rrd else None  # before the throw: a missing extra fails at once
    try:
        scenario = catching.load_scenario(args.scenario)
        if mode:
            scenario = scenario.with_mode(mode)
        result = catching.run_trial(scenario, args.seed)
    except (ValueError, TypeError) as err:
        raise CliError(str(err)) from err
    hand = catching.scenario_hand(scenario)
    summary = catching.trial_summary(result, scenario)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "trial.json").write_text(json.dumps(summary, indent=1))
    written = ["trial.json"]
    if not args.no_plots:
        trial_plots.plot_ball(result, scenario, out / "ball.png")
        trial_plots.plot_joints(result, hand, out / "joints.png")
        trial_plots.plot_snapshots(result, scenario, hand, out / "snapshots.png")
        trial_plots.write_camera_gif(result, scenario, hand, out / "camera.gif")
        written += ["ball.png", "joints.png", "snapshots.png", "camera.gif"]
    print(f"scenario {scenario.name}, mode {scenario.mode.name}, seed {args.seed}")
    print(catching.format_summary(summary))
    rates = measured_rates(args.scenario or catching.DEFAULT_SCENARIO)
    if rates:
        print(format_rates(rates))
    print(f"wrote {', '.join(str(out / w) for w in written)}")
    if record is not None:
        Path(args.rrd).parent.mkdir(parents=True, exist_ok=True)
        record(scenario, args.seed, args.rrd)
        print(f"wrote {args.rrd} (open with: rerun {args.rrd})")
    return 0


def _recorder():
    """`catch --rrd FILE`: the function that records the same throw again, if rerun-sdk is installed."""
    try:
        import rerun  # noqa: PLC0415, F401

        from ndacatch.catching.recording import record_trial  # noqa: PLC0415
    except ImportError as err:
        raise CliError(f"--rrd needs rerun-sdk: pip install 'ndacatch[rerun]' ({err})") from err
    return record_trial


def _catch_and_manipulate(args) -> int:
    """`ndacatch catch --manipulate`: the throw, then the manipulation tasks (default scenario:
    manipulation.toml)."""
    from ndacatch import catching  # noqa: PLC0415
    from ndacatch.cli import manipulate  # noqa: PLC0415

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    try:
        scenario = catching.load_scenario(args.scenario or manipulate.MANIPULATION_SCENARIO)
        if args.mode:
            scenario = scenario.with_mode(args.mode)
        written = manipulate.catch_and_manipulate(args, scenario, out)
    except (ValueError, TypeError) as err:
        raise CliError(str(err)) from err
    print(f"wrote {', '.join(str(out / w) for w in written)}")
    return 0


def cmd_campaign(args) -> int:
    """`ndacatch campaign`: run or continue a campaign, then its summary and report."""
    from ndacatch import campaign  # noqa: PLC0415

    from ndacatch.cli.manipulate import has_manipulation_section  # noqa: PLC0415

    # A scenario with a [manipulation] section manipulates every catch (docs/manipulation.md).
    record = campaign.trial_record
    if args.manipulate or has_manipulation_section(args.scenario):
        from ndacatch.campaign.manipulation import manipulation_trial_record as record  # noqa: PLC0415
    try:
        s = campaign.run_campaign(args.scenario, args.trials, args.seed, args.out, mode=args.mode,
                                  workers=args.workers, scheduler=args.scheduler, progress=not args.quiet,
                                  record=record)
        png = campaign.plot_report(args.out)
    except (ValueError, TypeError) as err:
        raise CliError(str(err)) from err
    print(campaign.format_summary(s))
    print(f"wrote {Path(args.out) / campaign.RECORDS}, {Path(args.out) / campaign.SUMMARY}, {png}")
    return 0


def cmd_report(args) -> int:
    """`ndacatch report`: redraw a campaign's summary and report from its records."""
    from ndacatch import campaign  # noqa: PLC0415

    records = campaign.read_records(args.dir)
    if not records:
        raise CliError(f"no trial records in {args.dir}")
    s = campaign.write_summary(args.dir, records)
    png = campaign.plot_report(args.dir)
    from ndacatch.cli.manipulate import plot_campaign  # noqa: PLC0415

    manipulation_png = plot_campaign(args.dir, records)
    print(campaign.format_summary(s))
    print(f"wrote {Path(args.dir) / campaign.SUMMARY}, {png}" + (f", {manipulation_png}" if manipulation_png else ""))
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of `ndacatch` and its subcommands."""
    parser = argparse.ArgumentParser(prog="ndacatch", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("analyze", help="grasp properties, AHO conditions and manipulability")
    p.add_argument("--example", choices=sorted(examples.EXAMPLES), default="seed001_two_finger",
                   help="built-in grasp (default: seed 001's two-finger example)")
    p.add_argument("--G", help="grasp matrix G (n_v x l) as .npy or .csv")
    p.add_argument("--J", help="hand Jacobian J (l x n_q) as .npy or .csv")
    p.add_argument("--J-arm", dest="J_arm", help="arm Jacobian J_a (l x n_qa): adds the AHO analysis")
    p.add_argument("--rtol", type=float, default=1e-9, help="relative rank tolerance (default 1e-9)")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.add_argument("--catch", nargs=3, type=float, metavar=("X", "Y", "Z"),
                   help="plan a catch of the ball centred at (X, Y, Z) m with the NDA Hand on its arm and "
                        "compare the HO and AHO properties (e.g. --catch 0.07 0.1 0 --model soft_finger)")
    p.add_argument("--model", default="hard_finger", choices=["frictionless", "hard_finger", "soft_finger"],
                   help="contact model for --catch (default hard_finger)")
    p.add_argument("--objective", default="hand", choices=["hand", "arm_hand"],
                   help="--catch maximises the hand's sigma or the AHO system's (default hand)")
    p.add_argument("--quality", action="store_true",
                   help="wrench-space quality instead: force closure, epsilon and volume (L1, L-infinity), the "
                        "forces that hold the ball, robust epsilon; of --points/--normals or the primary grasp")
    p.add_argument("--points", help="--quality: contact points (m x 3) as .npy or .csv")
    p.add_argument("--normals", help="--quality: inward contact normals (m x 3) as .npy or .csv")
    p.add_argument("--center", nargs=3, type=float, metavar=("X", "Y", "Z"),
                   help="--quality: the point torques are taken about (default the mean contact point)")
    p.add_argument("--friction", type=float, default=0.5, help="--quality: friction coefficient (default 0.5)")
    p.add_argument("--cone-edges", dest="cone_edges", type=int, default=8,
                   help="--quality: edges of each linearised friction cone (default 8)")
    p.set_defaults(func=cmd_analyze)

    p = sub.add_parser("catch", help="one throw of a catching scenario, with its pictures")
    p.add_argument("--scenario", help="scenario TOML (default: the built-in paper.toml)")
    p.add_argument("--seed", type=int, default=DEFAULT_CATCH_SEED,
                   help=f"the trial's seed (default {DEFAULT_CATCH_SEED}, a throw the predictive mode catches)")
    p.add_argument("--mode", choices=["paper", "predictive", "arm"],
                   help="override the scenario's mode (default: the file's; the built-in paper.toml: predictive)")
    p.add_argument("--out", default="out/catch", help="output directory (default out/catch)")
    p.add_argument("--no-plots", action="store_true", help="only trial.json")
    p.add_argument("--rrd", metavar="FILE", help="also write the throw as a Rerun recording (needs rerun-sdk)")
    p.add_argument("--manipulate", action="store_true",
                   help="after the catch, the manipulation tasks on the held ball, and manipulation.png (default "
                        "scenario: manipulation.toml; docs/manipulation.md)")
    p.add_argument("--grasp", default="planned", choices=["planned", "primary", "poorest"],
                   help="--manipulate: the grasp set to catch with (default planned)")
    p.add_argument("--tasks", help="--manipulate: comma-separated tasks, e.g. '+x,-rz,+x +rz -z' (default: the "
                                   "scenario's, one after another)")
    p.set_defaults(func=cmd_catch)

    p = sub.add_parser("campaign", help="many throws of a scenario: records, summary, report")
    p.add_argument("--scenario", help="scenario TOML (default: the built-in paper.toml)")
    p.add_argument("--trials", type=int, default=100, help="number of trials (default 100)")
    p.add_argument("--seed", type=int, default=0, help="seed of trial 0; trial i uses seed + i (default 0)")
    p.add_argument("--mode", choices=["paper", "predictive", "arm"], help="override the scenario's mode")
    p.add_argument("--workers", type=int, default=1, help="local worker processes (default 1)")
    p.add_argument("--scheduler", help="Dask scheduler address (default: $DASK_SCHEDULER_ADDRESS, else local)")
    p.add_argument("--out", default="out/campaign", help="output directory (default out/campaign)")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--manipulate", action="store_true",
                   help="manipulate every catch (automatic for a scenario with a [manipulation] section)")
    p.set_defaults(func=cmd_campaign)

    p = sub.add_parser("report", help="redraw a campaign's summary and report from its records")
    p.add_argument("dir", help="campaign directory (with trials.jsonl)")
    p.set_defaults(func=cmd_report)

    p = sub.add_parser("plan", help="plan the catching grasps of seed 000 (21 candidates on line 3)")
    p.add_argument("--urdf", help="hand URDF (default: the built-in NDA Hand)")
    p.add_argument("--out", default="out/plan", help="output directory (default out/plan)")
    p.add_argument("--ball-speed", type=float, default=-3.0, help="v_x of eq. (6) in m/s (default -3)")
    p.add_argument("--x-c", type=float, default=0.07, help="line 3 / catching line x_c in m (default 0.07)")
    p.add_argument("--x2", type=float, default=0.15, help="line 2 in m (default 0.15)")
    p.add_argument("--offset-limit", type=float, default=15.0, help="|u|, |v| bound in degrees (default 15)")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG pictures")
    p.add_argument("--json", action="store_true", help="print the plan as JSON instead of a table")
    p.set_defaults(func=cmd_plan)

    return parser


def main(argv=None) -> int:
    """The `ndacatch` console script: parse `argv` (default sys.argv[1:]), run the command and
    return its exit status (2 for a user error, printed without a traceback)."""
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except CliError as err:
        print(f"ndacatch {args.command}: error: {err}", file=sys.stderr)
        return 2
    except BrokenPipeError:  # the reader (e.g. `| head`) left: not an error of ours
        sys.stderr.close()
        return 0
