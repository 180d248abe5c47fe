"""The paper pipeline's figures: Figs. 2–7, 10, 11 analogues and the stiffness sweep."""

from __future__ import annotations

import math

from .. import rotations as rot
from ..fmus import columns
from .. import plotting
from ..plotting import plot_base_motion, plt, save
from .scenarios import MANEUVER_START

def shade(ax, duration):
    ax.axvspan(MANEUVER_START, MANEUVER_START + duration, color="0.92", zorder=0, label="manoeuvre")


def plot_reference(r, duration, path):
    plotting.plot_reference(
        r["time"], columns(r, "reference.position", 3), columns(r, "reference.orientation", 4),
        f"Fig. 2 analogue: input trajectory in the inertial frame (quintic, T = {duration:g} s)", path,
    )


def plot_error(r, duration, sc, path):
    t = r["time"]
    e = columns(r, "error.position", 3)
    Re = rot.error_rotation(columns(r, "ee.orientation", 4), columns(r, "reference.orientation", 4))
    eul = rot.deg(rot.euler321(Re))
    fig, ax = plt().subplots(2, 1, figsize=(7, 6), sharex=True)
    shade(ax[0], duration)
    for i, c in enumerate("xyz"):
        ax[0].plot(t, e[:, i], label=f"Δ{c}")
    ax[0].set_ylabel("position error p_c − p_t (m)")
    ax[0].legend(loc="best")
    shade(ax[1], duration)
    for i, c in enumerate(["ψ", "θ", "φ"]):
        ax[1].plot(t, eul[:, i], label=c)
    ax[1].set_ylabel("orientation error R_c R_tᵀ,\nEuler 321 (deg)")
    ax[1].set_xlabel("time (s)")
    ax[1].legend(loc="best")
    save(fig, path, f"{sc['paper']['note'].split(':')[0].split(',')[0]} analogue — tracking error\n{sc['title']}, T = {duration:g} s", 10)


def plot_base(r, duration, sc, path):
    plot_base_motion(
        r["time"],
        columns(r, "base.position", 3),
        columns(r, "base.orientation", 4),
        f"Relative motion of the satellite base\n{sc['title']}, T = {duration:g} s",
        path,
        shade=lambda ax: shade(ax, duration),
    )


def plot_sweep(rows, rigid, path):
    durations = sorted({r["duration"] for r in rows}, reverse=True)
    fig, axes = plt().subplots(1, len(durations), figsize=(6 * len(durations), 4.8), squeeze=False)
    style = {1: ("C0", "o", "JT (controller 1)"), 2: ("C3", "s", "ID (controller 2)")}
    for ax, d in zip(axes[0], durations):
        for (ctrl, b), lab in [((1, 1.0), ""), ((2, 1.0), ""), ((2, 0.01), ", motor inertia B/100")]:
            sel = sorted([r for r in rows if r["controller"] == ctrl and r["duration"] == d and r["b_scale"] == b], key=lambda r: r["K"])
            if not sel:
                continue
            col, mk, name = style[ctrl]
            ok = [r for r in sel if math.isfinite(r["pos_track_max"])]
            ls = "-" if b == 1.0 else ":"
            ax.loglog([r["K"] for r in ok], [r["pos_track_max"] for r in ok], ls, color=col, marker=mk, label=name + lab)
            bad = [r for r in sel if not math.isfinite(r["pos_track_max"])]
            if bad:
                ax.scatter([r["K"] for r in bad], [1.0] * len(bad), marker="x", color=col, s=60, zorder=5, label=f"{name}{lab}: diverged (FMU stopped; drawn at 1 m)")
        for ctrl in (1, 2):
            v = rigid.get((ctrl, d))
            if v:
                ax.axhline(v, color=style[ctrl][0], ls="--", lw=1, label=f"{style[ctrl][2]}, rigid joints")
        ax.set_xlabel("joint stiffness K, all joints (N·m/rad)")
        ax.set_ylabel("max tracking position error (m)")
        ax.set_title(f"§4.3 study, flexible joints, manoeuvre T = {d:g} s", fontsize=10)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    save(fig, path)


