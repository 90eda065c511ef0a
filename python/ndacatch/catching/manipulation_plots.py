"""Pictures of the manipulation phase: the commanded and achieved object pose over time, and
a campaign's achieved sigma against manipulation success and task time."""

from __future__ import annotations

import numpy as np

from ndacatch._matplotlib import pyplot as _pyplot
from ndacatch.catching.manipulation import quartile_bins


def plot_pose(manipulation: dict, path, title: str = "") -> None:
    """The commanded (dashed), achieved (solid) and, where it differs from the achieved, the
    controller's estimated (dotted) object position (mm) and rotation (deg) against time, from
    `manipulate`'s dict (with its log), each task's span marked and named."""
    plt = _pyplot()
    log, tasks = manipulation["log"], manipulation["tasks"]
    t = np.asarray(log["t"])
    t = t - t[0]
    cmd, ach, k = np.asarray(log["commanded"]), np.asarray(log["achieved"]), np.asarray(log["task"])
    est = np.asarray(log["estimated"])
    sensed = not np.allclose(est, ach, rtol=0, atol=1e-12)  # the hand's estimate, not the simulator's ball
    fig, ax = plt.subplots(2, 1, figsize=(9, 5.6), dpi=110, sharex=True)
    colors = ("tab:red", "tab:green", "tab:blue")
    for row, (scale, unit, what) in enumerate(((1e3, "mm", "position"), (180 / np.pi, "deg", "rotation"))):
        for a in range(3):
            c = colors[a]
            ax[row].plot(t, scale * cmd[:, 3 * row + a], "--", color=c, lw=1.0, label=f"{'xyz'[a]} commanded")
            ax[row].plot(t, scale * ach[:, 3 * row + a], "-", color=c, lw=1.3, label=f"{'xyz'[a]} achieved")
            if sensed:
                ax[row].plot(t, scale * est[:, 3 * row + a], ":", color=c, lw=1.1, label=f"{'xyz'[a]} estimated")
        ax[row].set_ylabel(f"object {what} ({unit})")
        span = max(np.abs(scale * cmd[:, 3 * row:3 * row + 3]).max(), 5.0)  # a dropped ball leaves the picture
        ax[row].set_ylim(-2.5 * span, 2.5 * span)
        ax[row].grid(alpha=0.3)
        ax[row].legend(fontsize=6, ncol=3, loc="upper left")
    for i, task in enumerate(tasks):
        sel = np.flatnonzero(k == i)
        if sel.size == 0:
            continue
        t0 = t[sel[0]]
        for a in ax:
            a.axvline(t0, color="0.6", lw=0.6)
        mark = "ok" if task["success"] else ("dropped" if not task["held"] else "no")
        ax[0].text(t0, ax[0].get_ylim()[1], f" {task['name']}\n {mark}", fontsize=6, va="top", color="0.25")
    ax[1].set_xlabel("time since the manipulation began (s)")
    default = "Manipulation after the catch: commanded (dashed), achieved (solid)" + (
        " and estimated (dotted) pose" if sensed else " pose")
    fig.suptitle(title or default, fontsize=9)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def _rate_bars(ax, sigma: np.ndarray, success: np.ndarray) -> None:
    """The success rate as black bars: per sigma value where sigma takes at most four values (the
    arm mode's one candidate per grasp set), else per sigma quartile."""
    levels = np.unique(sigma)
    if len(levels) <= 4:
        width = 0.02 * (levels.max() - levels.min() or levels.max())
        for v in levels:
            ax.plot([v - width, v + width], [success[sigma == v].mean()] * 2, "k-", lw=3)
        return
    bins, edges = quartile_bins(sigma)  # as the summary's rates: each trial in one quarter
    for k in range(4):
        if (bins == k).any():
            ax.plot([edges[k], edges[k + 1]], [success[bins == k].mean()] * 2, "k-", lw=2.5)


def plot_sigma_success(records: list[dict], path) -> None:
    """A campaign's sigma against manipulation success and task time, one point per caught
    trial, coloured by grasp set: the planned sigma (every catch; top) and the achieved one
    (catches held by all three fingers; bottom). Black bars: the success rate per sigma value or
    quartile (_rate_bars)."""
    plt = _pyplot()
    recs = [r["manipulation"] for r in records if r.get("manipulation")]
    fig, ax = plt.subplots(2, 2, figsize=(10, 7.5), dpi=110)
    rng = np.random.default_rng(0)  # jitter: success is 0 or 1 per trial
    for row, key in enumerate(("sigma_planned", "sigma_achieved")):
        sel_all = [m for m in recs if m.get(key) is not None]
        for g, color in (("planned", "tab:blue"), ("primary", "tab:orange"), ("poorest", "tab:red")):
            sel = [m for m in sel_all if m["grasp"] == g]
            if not sel:
                continue
            s = np.array([m[key] for m in sel])
            y = np.array([m["success"] for m in sel]) + rng.uniform(-0.04, 0.04, len(sel))
            ax[row, 0].plot(s, y, ".", color=color, ms=3, alpha=0.5, label=f"{g} ({len(sel)})")
            ok = [(m[key], m["task_time"]) for m in sel if m["task_time"] is not None]
            if ok:
                x, t = zip(*ok)
                ax[row, 1].plot(x, 1e3 * np.array(t), ".", color=color, ms=5, alpha=0.7, label=g)
        if sel_all:
            _rate_bars(ax[row, 0], np.array([m[key] for m in sel_all]), np.array([m["success"] for m in sel_all]))
        name = key.replace("sigma_", "sigma ")
        ax[row, 0].set_xlabel(f"{name} ((m/s)^2 per (rad/s)^2)")
        ax[row, 0].set_ylabel("task succeeded (jittered); bars: rate")
        ax[row, 1].set_xlim(ax[row, 0].get_xlim())  # the same sigma axis, however few successes
        ax[row, 1].set_xlabel(name)
        ax[row, 1].set_ylabel("task time (ms, tasks that succeeded)")
        for a in ax[row]:
            a.grid(alpha=0.3)
            a.legend(fontsize=7)
    ax[0, 0].set_title("success against sigma", fontsize=9)
    ax[0, 1].set_title("time to complete against sigma", fontsize=9)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
