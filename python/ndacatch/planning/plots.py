"""Pictures of plans and hands (matplotlib, off-screen)."""

from __future__ import annotations

import numpy as np

from ndacatch._matplotlib import pyplot as _pyplot

# Side view looks along +y (x right, z up); front view looks from the ball toward the palm (y, z).
VIEWS = {"side (x-z)": (0, 2), "front (y-z)": (1, 2)}


def plot_sigma(plan, path) -> None:
    """sigma at the primary grasp and at the optimum against the catching height."""
    plt = _pyplot()
    z = np.array([c.z_c for c in plan.candidates]) * 1e3
    fig, ax = plt.subplots(figsize=(6, 3.6), dpi=120)
    ax.plot(z, [c.sigma_primary for c in plan.candidates], "o--", label="primary grasp (120 deg on the equator)")
    ax.plot(z, [c.sigma for c in plan.candidates], "s-", label="optimum, |u|, |v| <= 15 deg")
    bad = [c.z_c * 1e3 for c in plan.candidates if not c.feasible]
    if bad:
        ax.plot(bad, np.zeros(len(bad)), "rx", label="no feasible grasp")
    ax.set_xlabel("catching height z_c (mm) on line 3")
    ax.set_ylabel("manipulability sigma")
    ax.set_title("Catching grasps of the NDA Hand (seed 000, IV-B)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def draw_hand(ax, hand, q, axes=(0, 2), color="tab:blue", ball=None, contacts=None) -> None:
    """Project the hand's collision primitives (and a ball) onto two world axes."""
    import matplotlib.patches as mpatches  # noqa: PLC0415

    a, b = axes
    for p in hand.collision_primitives(q):
        T = np.asarray(p["pose"])
        c = T[:3, 3]
        if p["kind"] == "sphere":
            ax.add_patch(mpatches.Circle((c[a], c[b]), p["radius"], color=color, alpha=0.8, lw=0))
        elif p["kind"] == "cylinder":
            half = T[:3, 2] * p["length"] / 2
            s, e = c - half, c + half
            # a capsule's outline: a thick segment, width in points from the radius
            ax.plot([s[a], e[a]], [s[b], e[b]], color=color, lw=1.0, solid_capstyle="round")
            ax.add_patch(mpatches.Polygon(_capsule_outline(s[[a, b]], e[[a, b]], p["radius"]), color=color,
                                          alpha=0.55, lw=0))
        else:
            corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * p["size"] / 2
            w = (T[:3, :3] @ corners.T).T + c
            lo, hi = w[:, [a, b]].min(axis=0), w[:, [a, b]].max(axis=0)
            ax.add_patch(mpatches.Rectangle(lo, *(hi - lo), color="0.6", alpha=0.6, lw=0))
    if ball is not None:
        center, radius = ball
        ax.add_patch(mpatches.Circle((center[a], center[b]), radius, fill=False, color="tab:orange", lw=1.5))
    if contacts is not None:
        ax.plot(contacts[:, a], contacts[:, b], "k.", ms=5)
    ax.set_aspect("equal")


def _capsule_outline(s, e, r, n=12):
    """The closed outline (x, y) of a 2-D capsule from s to e of radius r."""
    d = e - s
    L = np.linalg.norm(d)
    u = d / L if L > 0 else np.array([1.0, 0.0])
    v = np.array([-u[1], u[0]])
    ang = np.linspace(-np.pi / 2, np.pi / 2, n)
    cap_e = [e + r * (np.cos(t) * u + np.sin(t) * v) for t in ang]
    cap_s = [s + r * (-np.cos(t) * u - np.sin(t) * v) for t in ang]
    return np.array(cap_e + cap_s)


def plot_hand_grasps(hand, plan, path, heights=(-0.02, 0.0, 0.02)) -> None:
    """The hand at standby and at the grasps nearest three heights, side and front views."""
    plt = _pyplot()
    radius = plan.options.get("ball_radius", 0.031)
    panels = [("standby", plan.q_standby, None, None)]
    for z in heights:
        c = plan.candidates[plan.nearest(z)]
        panels.append((f"z_c = {c.z_c * 1e3:+.0f} mm, sigma = {c.sigma:.3g}", c.q_goal, (c.ball_center, radius),
                       c.contact_points))
    fig, axs = plt.subplots(2, len(panels), figsize=(3.2 * len(panels), 6.2), dpi=110)
    for j, (title, q, ball, contacts) in enumerate(panels):
        for i, (view, axes) in enumerate(VIEWS.items()):
            ax = axs[i, j]
            draw_hand(ax, hand, q, axes, ball=ball, contacts=contacts)
            ax.set_xlim(-0.03, 0.13) if axes[0] == 0 else ax.set_xlim(-0.08, 0.08)
            ax.set_ylim(-0.11, 0.1)
            ax.set_title(f"{title}\n{view}" if i == 0 else view, fontsize=8)
            ax.tick_params(labelsize=6)
    fig.suptitle("NDA Hand: standby and planned catching grasps (metres)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
