"""How still a held ball is: over the last `--window` ms of each caught throw's hold, the largest
joint speed of the hand and the ball's largest speed, from run_trial's 1 kHz logs (true state).

    .venv/bin/python tools/hold_motion.py --mode arm --trials 40 --seed 200000

prints their median, 90th percentile and largest over the catches, and the share of catches
whose fastest joint moves faster than 0.5 rad/s (docs/catching.md, "Held for 1 s").
"""

from __future__ import annotations

import argparse
from collections import Counter

import numpy as np

import ndacatch as nc
from ndacatch.catching.scenario import SCENARIO_DIR


def hold_motion(result, window: int) -> tuple[int, float, float]:
    """(fastest joint's index, its largest speed in rad/s, the ball's largest speed in m/s) over the
    last `window` ticks of a trial's logs."""
    q, ball = np.asarray(result.q)[-window - 1:], np.asarray(result.ball_true)[-window - 1:]
    dt = result.t[1] - result.t[0]
    joint_speed = np.abs(np.diff(q, axis=0)).max(axis=0) / dt
    ball_speed = np.linalg.norm(np.diff(ball, axis=0), axis=1).max() / dt
    j = int(joint_speed.argmax())
    return j, float(joint_speed[j]), float(ball_speed)


def main(argv=None) -> int:
    """Run the throws and print the figures."""
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scenario", default=None, help="a scenario TOML (default: the realistic paper.toml)")
    p.add_argument("--mode", default="arm", choices=["paper", "predictive", "arm"])
    p.add_argument("--trials", type=int, default=40)
    p.add_argument("--seed", type=int, default=200000)
    p.add_argument("--window", type=int, default=100, help="ticks at the end of the hold (default 100)")
    a = p.parse_args(argv)
    if a.trials < 1 or a.window < 1:
        p.error("--trials and --window must be >= 1")
    scenario = nc.load_scenario(a.scenario or SCENARIO_DIR / "paper.toml").with_mode(a.mode)
    rows = []
    for seed in range(a.seed, a.seed + a.trials):
        r = nc.run_trial(scenario, seed)
        if r.outcome == nc.Outcome.caught:
            rows.append(hold_motion(r, a.window))
    if not rows:
        print(f"{a.mode}: no throw of {a.trials} was caught")
        return 0
    joint = np.array([s for _, s, _ in rows])
    ball = np.array([b for _, _, b in rows])
    fastest = Counter(j for j, _, _ in rows).most_common(3)
    print(f"{a.mode}: {len(rows)} catches of {a.trials} (seeds {a.seed}-{a.seed + a.trials - 1}), "
          f"the last {a.window} ms of the hold")
    print(f"  fastest joint: median {np.median(joint):.3g} rad/s, p90 {np.percentile(joint, 90):.3g}, "
          f"largest {joint.max():.3g}; faster than 0.5 rad/s in {int((joint > 0.5).sum())} catches; "
          f"which joint (index: catches): {fastest}")
    print(f"  ball: median {np.median(ball):.3g} m/s, p90 {np.percentile(ball, 90):.3g}, largest {ball.max():.3g}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
