"""A campaign for people: the text summary and the report figure (report.png)."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import numpy as np

from ndacatch._matplotlib import pyplot
from ndacatch.campaign.records import read_records, record_mode
from ndacatch.campaign.statistics import deviation_table, wilson95


def format_summary(s: dict) -> str:
    """The summary a person reads: per mode, the success rate with its interval, the
    outcomes, the reach and the achieved sigma."""
    lines = []
    blocks = s.get("modes", {"all": s})
    for name, b in blocks.items():
        lo, hi = b["wilson95"]
        lines.append(f"{name}: {b['caught']}/{b['trials']} caught = {100 * b['success_rate']:.1f} % "
                     f"(Wilson 95 %: {100 * lo:.1f} - {100 * hi:.1f} %)")
        lines.append("  outcomes: " + ", ".join(f"{k} {v}" for k, v in sorted(b["outcomes"].items())))
        if b.get("within_95_m"):
            lines.append(f"  >= 95 % caught of the throws within {1e3 * b['within_95_m']:.0f} mm of the plane")
        if "sigma_achieved" in b:
            sa = b["sigma_achieved"]
            lines.append(f"  sigma achieved: median {sa['median']:.4g} (p5 {sa['p5']:.4g}, p95 {sa['p95']:.4g})")
    return "\n".join(lines)


def plot_report(out_dir, path=None, bins: int = 8) -> Path:
    """Success against lateral deviation per mode, the failure breakdown and the achieved-sigma
    histogram, from the records of `out_dir` (report.png)."""
    plt = pyplot()
    records = read_records(out_dir)
    if not records:
        raise ValueError(f"no trial records in {out_dir}")
    path = Path(out_dir) / "report.png" if path is None else Path(path)
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8), dpi=110)
    modes = sorted({record_mode(r) for r in records})
    devs = [abs(r["lateral_deviation"]) for r in records if r.get("lateral_deviation") is not None]
    step = max(max(devs, default=0.01), 1e-3) / bins
    # The same bins as summary.json's deviation table (deviation_table).
    for m, rows in deviation_table(records, step).items():
        x, y, lo, hi = [], [], [], []
        for a, k, n in rows:
            w = wilson95(k, n)
            x.append((a + step / 2) * 1e3)
            y.append(k / n)
            lo.append(max(0.0, k / n - w[0]))
            hi.append(max(0.0, w[1] - k / n))
        ax[0].errorbar(x, y, yerr=[lo, hi], fmt="o-", capsize=3, label=m)
    ax[0].set_xlabel("|lateral deviation| at line 3 (mm)")
    ax[0].set_ylabel("caught (Wilson 95 %)")
    ax[0].set_ylim(-0.05, 1.05)
    ax[0].grid(alpha=0.3)
    ax[0].legend(fontsize=8)
    counts = Counter((record_mode(r), r["outcome"]) for r in records)
    names = sorted({o for _, o in counts})
    width = 0.8 / len(modes)
    for k, m in enumerate(modes):
        ax[1].bar(np.arange(len(names)) + k * width, [counts[(m, o)] for o in names], width, label=m)
    ax[1].set_xticks(np.arange(len(names)) + 0.4 - width / 2, names, rotation=30, fontsize=7)
    ax[1].set_ylabel("trials")
    ax[1].legend(fontsize=8)
    for m in modes:
        sig = [r["sigma_achieved"] for r in records if record_mode(r) == m and r["outcome"] == "caught"
               and r.get("sigma_achieved")]
        if sig:
            ax[2].hist(sig, bins=20, alpha=0.6, label=m)
    ax[2].set_xlabel("sigma achieved (caught throws)")
    if ax[2].get_legend_handles_labels()[0]:
        ax[2].legend(fontsize=8)
    fig.suptitle(f"Campaign {Path(out_dir).name}: {len(records)} trials", fontsize=10)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return path
