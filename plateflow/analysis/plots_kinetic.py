"""The picture of a kinetic read: each group's mean signal over time, with the rate window.

A scientist checks a kinetic read by eye first: is the course straight where the rate
was taken, do the replicates agree, did a curve flatten early?  One line per replicate
group (its mean over the wells), the window shaded, the fitted slope dashed over it.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from plateflow.analysis.plots import _save, plt
from plateflow.model.analysis import KineticReads

MAX_LINES = 24
"""More groups than this make an unreadable legend: the rest are drawn grey, unlabelled."""


def plot_kinetics(
    kinetic: KineticReads,
    groups: Sequence[tuple[str, Sequence[str]]],
    path: str | Path,
    signal: str = "signal",
) -> Path:
    """Mean signal per group against minutes from the first read; returns ``path``."""
    minutes = [t / 60 for t in kinetic.times_s]
    low, high = (s / 60 for s in kinetic.window_s)
    fig, ax = plt.subplots(figsize=(9, 5.5), dpi=150)
    ax.axvspan(low, high, color="#f0f0f0", zorder=0, label=f"rate window {low:g}–{high:g} min")
    for index, (name, wells) in enumerate(groups):
        series = [kinetic.series[w] for w in wells if w in kinetic.series]
        if not series:
            continue
        mean = [sum(values) / len(values) for values in zip(*series, strict=True)]
        rate = sum(kinetic.rates[w] for w in wells if w in kinetic.rates) / len(series)
        labelled = index < MAX_LINES
        (line,) = ax.plot(minutes, mean, marker="o", markersize=3, linewidth=1.2,
                          color=None if labelled else "#bbbbbb",
                          label=f"{name} ({rate:.3g}/min)" if labelled else None)
        inside = [i for i, m in enumerate(minutes) if low <= m <= high]
        if labelled and len(inside) >= 2:
            x0, x1 = minutes[inside[0]], minutes[inside[-1]]
            mid_x = sum(minutes[i] for i in inside) / len(inside)
            mid_y = sum(mean[i] for i in inside) / len(inside)
            ax.plot([x0, x1], [mid_y + rate * (x0 - mid_x), mid_y + rate * (x1 - mid_x)],
                    linestyle="--", linewidth=0.8, color=line.get_color())
    ax.set_xlabel("minutes from the first read")
    ax.set_ylabel(signal)
    ax.set_title("Kinetic read: mean of each group; dashed, the fitted rate", fontsize=10)
    ax.legend(fontsize=7, loc="best", ncol=2 if len(groups) > 12 else 1)
    fig.tight_layout()
    return _save(fig, Path(path))
