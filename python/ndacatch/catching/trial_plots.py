"""Pictures of one trial: the seed's Figs. 11-13 and an animated GIF of the 1 kHz camera."""

from __future__ import annotations

import numpy as np

from ndacatch import _core
from ndacatch._matplotlib import pyplot as _pyplot



def _event_lines(ax, result):
    """Vertical marks at the line 1, line 2 and first-contact times."""
    for t, label, style in ((result.t_line1, "line 1", ":"), (result.t_line2, "line 2", "-."),
                            (result.t_contact, "contact", "--")):
        if np.isfinite(t):
            ax.axvline(t, color="0.4", ls=style, lw=0.8)
            ax.text(t, ax.get_ylim()[1], f" {label}", fontsize=7, va="top", color="0.3")


def plot_ball(result, scenario, path) -> None:
    """Fig. 11: the ball's horizontal and vertical position against time, true and measured."""
    plt = _pyplot()
    t, true, meas = result.t, result.ball_true, result.ball_measured
    fig, ax = plt.subplots(2, 1, figsize=(7, 5.2), dpi=110, sharex=True)
    ax[0].plot(t, true[:, 0], "k-", lw=1.2, label="x true")
    ax[0].plot(t, meas[:, 0], "r.", ms=1.5, label="x measured (camera)")
    for x, name in zip(scenario.lines, ("line 1", "line 2", "line 3")):
        ax[0].axhline(x, color="tab:blue", lw=0.7, ls="--")
        ax[0].text(t[0], x, f" {name} x = {x:.2f} m", fontsize=7, va="bottom", color="tab:blue")
    ax[0].set_ylabel("horizontal x (m)")
    ax[1].plot(t, true[:, 2], "k-", lw=1.2, label="z true")
    ax[1].plot(t, meas[:, 2], "r.", ms=1.5, label="z measured")
    ax[1].set_ylabel("vertical z (m)")
    ax[1].set_xlabel("time (s)")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=7, loc="lower left")
        _event_lines(a, result)
    fig.suptitle(f"Ball position (seed 000, Fig. 11): {result.outcome.name}", fontsize=10)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def plot_joints(result, hand, path) -> None:
    """Fig. 12: the joint angles of each finger with their targets."""
    plt = _pyplot()
    t = result.t
    arm = result.arm_q.shape[1] > 0
    fig, ax = plt.subplots(3 + arm, 1, figsize=(7, 7 + 2 * arm), dpi=110, sharex=True)
    styles = ("-", "-.", ":")
    if arm:  # the stage: mm for prismatic joints, degrees for the roll
        a = ax[3]
        for k, (name, kind) in enumerate(zip(hand.arm_joint_names, hand.arm_joint_types)):
            scale, unit = (1e3, "mm") if kind == "prismatic" else (np.degrees(1.0), "deg")
            line, = a.plot(t, scale * result.arm_q[:, k], lw=1.3, label=f"{name} ({unit})")
            a.plot(t, scale * result.arm_q_target[:, k], color=line.get_color(), lw=0.6, alpha=0.5)
        a.set_ylabel("arm")
        a.grid(alpha=0.3)
        a.legend(fontsize=7, loc="upper left", ncol=3)
        _event_lines(a, result)
    for f, joints in enumerate(hand.finger_joints):
        for k, j in enumerate(joints):
            line, = ax[f].plot(t, np.degrees(result.q[:, j]), styles[k], lw=1.3, label=f"joint {k + 1}")
            ax[f].plot(t, np.degrees(result.q_target[:, j]), styles[k], color=line.get_color(), lw=0.6, alpha=0.5)
        ax[f].set_ylabel(f"{hand.finger_names[f]} (deg)")
        ax[f].grid(alpha=0.3)
        ax[f].legend(fontsize=7, loc="upper left", ncol=3)
        _event_lines(ax[f], result)
    ax[-1].set_xlabel("time (s)   (thin lines: targets)")
    fig.suptitle("Joint angles (seed 000, Fig. 12)" + (" and the arm" if arm else ""), fontsize=10)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def _frame(scenario, hand, result, i, camera, noise_std=0.0, seed=0, presentation=False):
    """The camera image of tick i of a trial (the hand and arm where they were then)."""
    if result.arm_q.shape[1] == 0:
        scene = _core.scene_at(scenario, hand, result.q[i], result.ball_true[i], presentation)
    else:  # the hand where the arm had carried it at tick i
        keep = hand.arm_q.copy()
        lim = hand.arm_joint_limits
        hand.arm_q = np.clip(result.arm_q[i], lim[:, 0], lim[:, 1])
        try:
            scene = _core.scene_at(scenario, hand, result.q[i], result.ball_true[i], presentation)
        finally:
            hand.arm_q = keep
    return _core.render(camera, scene, noise_std=noise_std, seed=seed)


def snapshot_times(result, n=6):
    """n instants from before line 1 to the end of the hold."""
    t = result.t
    start = result.t_line1 - 0.08 if np.isfinite(result.t_line1) else t[0]
    return np.linspace(max(t[0], start), t[-1], n)


def plot_snapshots(result, scenario, hand, path, n=6) -> None:
    """Fig. 13: a strip of snapshots from the camcorder view."""
    plt = _pyplot()
    cam = _core.Camera.camcorder()
    times = snapshot_times(result, n)
    if np.isfinite(result.t_contact):  # the seed's strip: approach, pre-shape, catch, hold
        times = np.array([result.t_line1 - 0.04, result.t_line1 + 0.03, result.t_line2 + 0.01,
                          result.t_contact, result.t_contact + 0.05, result.t[-1]])[:n]
    fig, ax = plt.subplots(1, n, figsize=(2.6 * n, 2.3), dpi=110)
    for a, tt in zip(ax, times):
        i = int(np.clip(np.searchsorted(result.t, tt), 0, len(result.t) - 1))
        a.imshow(_frame(scenario, hand, result, i, cam, presentation=True))
        a.set_title(f"t = {result.t[i]:.3f} s  ({_core.PHASES[result.phase[i]]})", fontsize=7)
        a.axis("off")
    fig.suptitle("Snapshots (seed 000, Fig. 13), camcorder view", fontsize=9)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def write_camera_gif(result, scenario, hand, path, every=4, noise_std=0.0) -> int:
    """The 1 kHz camera re-rendered from the log (every `every` ms), the tracker's estimate as a
    red cross; returns the frame count. Rendered without the sensor noise the tracker saw by
    default (noise_std=None adds the scenario's): noise does not compress, a noisy GIF is ~8 MB."""
    from PIL import Image, ImageDraw  # noqa: PLC0415 - matplotlib's dependency

    cam = _core.Camera.high_speed(scenario.camera["width"], scenario.camera["height"])
    noise = scenario.camera["noise_std"] if noise_std is None else noise_std
    frames = []
    for i in range(0, len(result.t), every):
        img = Image.fromarray(_frame(scenario, hand, result, i, cam, noise, seed=i)).convert("RGB")
        d = ImageDraw.Draw(img)
        m = result.ball_measured[i]
        if np.all(np.isfinite(m)):
            u, v = cam.project(m[None, :])[0]
            d.line([(u - 6, v), (u + 6, v)], fill=(255, 40, 40))
            d.line([(u, v - 6), (u, v + 6)], fill=(255, 40, 40))
        d.text((4, 4), f"{result.t[i] * 1e3:5.0f} ms {_core.PHASES[result.phase[i]]}", fill=(255, 255, 0))
        frames.append(img)
    frames[0].save(path, save_all=True, append_images=frames[1:], duration=40, loop=0, optimize=False)
    return len(frames)
