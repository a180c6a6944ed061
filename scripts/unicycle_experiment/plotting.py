"""Figure and number helpers shared by both experiments."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

__all__ = ["plt", "fmt", "savefig", "mark_discard", "finish_axes"]


def fmt(x, unit="", digits=4):
    if x is None:
        return "n/a"
    if isinstance(x, float) and math.isnan(x):
        return "nan"
    return f"{x:.{digits}g}{(' ' + unit) if unit else ''}"


def savefig(fig, path: Path, written: list[str]):
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    written.append(path.name)


def mark_discard(ax, res):
    if res.discard_time is not None:
        ax.axvline(res.discard_time, color="red", lw=0.8, ls=":", label="fmi2Discard")


def finish_axes(ax, res, ylabel: str, title: str | None = None, legend=True):
    """The common end of every time plot: the discard mark, labels, grid and legend."""
    mark_discard(ax, res)
    ax.set_xlabel("time [s]")
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.3)
    if legend:
        ax.legend(fontsize="small")
