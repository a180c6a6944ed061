"""Draws the FMUs' icons, export/<crate>/doc/model.png (FMI 2.0's optional model.png, which
fmu-pack puts at the root of each .fmu): the robot for the plant, a labelled block for each
controller. Run it again only to change a drawing; the PNG files are committed.

    .venv/bin/python scripts/icons.py
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, FancyBboxPatch, Rectangle  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
SIZE_INCHES, DPI = 2.0, 100  # 200 x 200 pixels
BLUE, GREY, DARK = "#3b6ea5", "#d9d9d9", "#1f2d3d"


def canvas():
    fig = plt.figure(figsize=(SIZE_INCHES, SIZE_INCHES), dpi=DPI)
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.axis("off")
    return fig, ax


def save(fig, crate: str) -> Path:
    path = REPO / "export" / crate / "doc" / "model.png"
    # No timestamps or software tag: the same drawing gives the same bytes.
    fig.savefig(path, dpi=DPI, transparent=True, metadata={"Software": None})
    plt.close(fig)
    return path


def plant() -> Path:
    fig, ax = canvas()
    ax.add_patch(Rectangle((0.42, 0.40), 0.16, 0.50, color=BLUE))  # body
    ax.add_patch(Rectangle((0.22, 0.80), 0.56, 0.06, color=DARK))  # the upper disc seen edge-on
    ax.add_patch(Circle((0.5, 0.24), 0.2, color=DARK))  # wheel
    ax.add_patch(Circle((0.5, 0.24), 0.12, color=GREY))
    ax.plot([0.08, 0.92], [0.04, 0.04], color=DARK, lw=3)  # ground
    return save(fig, "unicycle-plant")


def controller(crate: str, label: str, caption: str) -> Path:
    fig, ax = canvas()
    ax.add_patch(FancyBboxPatch((0.1, 0.2), 0.8, 0.6, boxstyle="round,pad=0.02", color=BLUE))
    ax.text(0.5, 0.55, label, ha="center", va="center", fontsize=30, color="white", weight="bold")
    ax.text(0.5, 0.32, caption, ha="center", va="center", fontsize=10, color="white")
    return save(fig, crate)


if __name__ == "__main__":
    for path in (plant(),
                 controller("feedback-linearization", "FL", "torque strategy"),
                 controller("adaptive-fuzzy", "AF", "voltage strategy")):
        print(path.relative_to(REPO))
