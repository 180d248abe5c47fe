"""The facility twin's figures: the paper's Figs. 9–11 for the twin, the agreement with the
free-floating run, the Coulomb and the delay sweeps."""

from __future__ import annotations

import numpy as np

from .. import rotations as rot
from ..fmus import columns
from .. import plotting
from ..plotting import plt, save
from .twin import MANEUVER_START, PAPER, TRACKS_FRACTION, col

def shade(ax, duration=8.0):
    ax.axvspan(MANEUVER_START, MANEUVER_START + duration, color="0.92", zorder=0)


def plot_reference(times, out, path):
    plotting.plot_reference(
        times, col(out, "servicer", "reference.position", 3), col(out, "servicer", "reference.orientation", 4),
        "Fig. 9 analogue: input trajectory of the facility twin, inertial frame (quintic, T = 8 s)", path, all_angles=False, fontsize=10,
    )


def plot_error(runs, path):
    """Fig. 10 analogue: the twin's tracking error, without friction and with the Coulomb level
    nearest the paper's measurement, the paper's levels as dashed lines."""
    fig, ax = plt().subplots(2, len(runs), figsize=(6.2 * len(runs), 6.2), sharex=True, squeeze=False)
    for j, (label, (times, out)) in enumerate(runs):
        e = col(out, "servicer", "error.position", 3)
        eul = rot.deg(rot.euler321(rot.error_rotation(col(out, "servicer", "ee.orientation", 4), col(out, "servicer", "reference.orientation", 4))))
        for a in ax[:, j]:
            shade(a)
        for i, c in enumerate("xyz"):
            ax[0, j].plot(times, e[:, i], label=f"Δ{c}")
        for s in (1, -1):
            ax[0, j].axhline(s * PAPER["pos_track"], color="k", ls="--", lw=0.8, label="paper: 0.008 m" if s == 1 else None)
            ax[1, j].axhline(s * PAPER["ang_track"], color="k", ls="--", lw=0.8, label="paper: 0.8°" if s == 1 else None)
        for i, c in enumerate(["ψ", "θ", "φ"]):
            ax[1, j].plot(times, eul[:, i], label=c)
        ax[0, j].set_title(label, fontsize=9)
        ax[0, j].set_ylabel("position error p_c − p_t (m)")
        ax[1, j].set_ylabel("orientation error R_c R_tᵀ,\nEuler 321 (deg)")
        ax[1, j].set_xlabel("time (s)")
        ax[0, j].legend(loc="best", fontsize=7)
        ax[1, j].legend(loc="best", fontsize=7)
    save(fig, path, "Fig. 10 analogue — tracking error of the facility twin (JT, flexible joints, 1 g, exact g(q))", 10)


def plot_base(times, out, ff, path):
    """Fig. 11 analogue: the base motion the emulating robot imposes, beside the free-floating
    simulation's base."""
    pb, qb = col(out, "emulator", "base.position", 3), col(out, "emulator", "base.orientation", 4)
    pf = columns(ff, "base.position", 3)
    qf = columns(ff, "base.orientation", 4)
    eb, ef = rot.deg(rot.euler321(rot.quat_to_matrix(qb))), rot.deg(rot.euler321(rot.quat_to_matrix(qf)))
    fig, ax = plt().subplots(2, 1, figsize=(7, 6), sharex=True)
    for a in ax:
        shade(a)
    for i, c in enumerate("xyz"):
        ax[0].plot(times, pb[:, i] - pb[0, i], color=f"C{i}", label=f"{c} (twin)")
        ax[0].plot(ff["time"], pf[:, i] - pf[0, i], color=f"C{i}", ls=":", lw=2, label=f"{c} (free floating)")
    for i, c in enumerate(["ψ", "θ", "φ"]):
        ax[1].plot(times, eb[:, i], color=f"C{i}", label=f"{c} (twin)")
        ax[1].plot(ff["time"], ef[:, i], color=f"C{i}", ls=":", lw=2, label=f"{c} (free floating)")
    ax[0].set_ylabel("base COM displacement (m)")
    ax[1].set_ylabel("base attitude, Euler 321 (deg)")
    ax[1].set_xlabel("time (s)")
    ax[0].legend(loc="best", fontsize=7, ncol=2)
    ax[1].legend(loc="best", fontsize=7, ncol=2)
    save(fig, path, "Fig. 11 analogue — relative motion of the satellite base imposed by the emulator\n"
                 "(ideal tracking), against the free-floating simulation", 10)


def plot_agreement(times, d, bounds, path):
    fig, ax = plt().subplots(3, 1, figsize=(7, 7.5), sharex=True)
    for a, (k, lab, unit) in zip(ax, [("error", "flange error, twin − free floating", "m"),
                                       ("position", "base position, twin − free floating", "m"),
                                       ("attitude", "base attitude, angle of R_twin R_ffᵀ", "rad")]):
        a.semilogy(times, np.maximum(d[k], 1e-14), label=lab)
        a.axhline(bounds[k], color="k", ls="--", lw=0.8, label="two-period lag of the base (bound)")
        a.set_ylabel(unit)
        a.legend(loc="lower right", fontsize=7)
    ax[-1].set_xlabel("time (s)")
    save(fig, path, "Point 1: the facility twin (1 g, ideal tracking, exact g) against the free-floating run (orbit), 1 ms loop", 9)


def plot_coulomb(rows, path):
    ok = sorted([r for r in rows if r["kind"] == "coulomb" and not r["failed"]], key=lambda r: r["value"])
    fc_ = [r["value"] for r in ok]
    fig, ax = plt().subplots(1, 2, figsize=(11, 4.4))
    ax[0].plot(fc_, [r["pos_track"] for r in ok], "o-", label="tracking (max over the manoeuvre)")
    ax[0].plot(fc_, [r["pos_steady"] for r in ok], "s-", label="steady (last second)")
    ax[0].axhline(PAPER["pos_track"], color="C0", ls="--", lw=0.8, label="paper, measured: 0.008 m tracking")
    ax[0].axhline(PAPER["pos_steady"], color="C1", ls="--", lw=0.8, label="paper, measured: 0.004 m steady")
    ax[0].set_ylabel("max position error (m)")
    ax[1].plot(fc_, [r["ang_track"] for r in ok], "o-", label="tracking")
    ax[1].plot(fc_, [r["ang_steady"] for r in ok], "s-", label="steady")
    ax[1].axhline(PAPER["ang_track"], color="C0", ls="--", lw=0.8, label="paper: 0.8° tracking")
    ax[1].axhline(PAPER["ang_steady"], color="C1", ls="--", lw=0.8, label="paper: 0.4° steady")
    ax[1].set_ylabel("max orientation error (deg)")
    for a in ax:
        a.set_xlabel("Coulomb friction F_c on every joint (N·m), v_s = 1e-3 rad/s")
        a.grid(alpha=0.3)
        a.legend(fontsize=7)
    save(fig, path, "Point 2: joint friction explains the gap between the paper's simulation and its experiment", 10)


def plot_delay(rows, path):
    fig, ax = plt().subplots(1, 3, figsize=(15, 4.4))
    for j, d in enumerate(sorted({r["duration"] for r in rows if r["kind"] == "delay"}, reverse=True)):
        sel = sorted([r for r in rows if r["kind"] == "delay" and r["duration"] == d and not r["failed"]], key=lambda r: r["value"])
        ok = [r for r in sel if r["value"] > 0]
        zero = [r for r in sel if r["value"] == 0]
        x = [r["value"] for r in ok]
        ax[0].loglog(x, [r["base_pos_rel"] for r in ok], "o-", color=f"C{j}", label=f"position, T = {d:g} s")
        ax[0].loglog(x, [r["base_ang_rel"] for r in ok], "s--", color=f"C{j}", label=f"attitude, T = {d:g} s")
        ax[1].semilogx(x, [r["pos_track"] for r in ok], "o-", color=f"C{j}", label=f"T = {d:g} s")
        ax[2].loglog(x, [r["L_max"] for r in ok], "o-", color=f"C{j}", label=f"|L|, T = {d:g} s")
        ax[2].loglog(x, [r["P_max"] for r in ok], "s--", color=f"C{j}", label=f"|P|, T = {d:g} s")
        for z in zero:  # no delay: the loop's own one-period delay
            ax[0].axhline(max(z["base_pos_rel"], z["base_ang_rel"]), color=f"C{j}", ls=":", lw=0.8, label=f"no delay, T = {d:g} s")
            ax[1].axhline(z["pos_track"], color=f"C{j}", ls=":", lw=0.8)
            ax[2].axhline(z["L_max"], color=f"C{j}", ls=":", lw=0.8)
    ax[0].axhline(TRACKS_FRACTION, color="k", ls="--", lw=0.8, label="10 % of the excursion")
    ax[0].set_ylabel("base pose error / free-floating excursion")
    ax[1].set_ylabel("max flange position error, tracking (m)")
    ax[2].set_ylabel("momentum of the emulated system (kg·m/s, N·m·s)")
    for a in ax:
        a.set_xlabel("delay of the emulating robot (s)")
        a.grid(alpha=0.3, which="both")
        a.legend(fontsize=7)
    save(fig, path, "Point 3: the emulating robot's delay (momentum-based emulation: no force loop)", 10)

