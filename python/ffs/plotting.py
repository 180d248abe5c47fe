"""Matplotlib (Agg) helpers shared by the pipelines' figures."""

from __future__ import annotations

from .rotations import deg, euler321, quat_to_matrix


def plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as pyplot

    return pyplot


def save(fig, path, suptitle=None, fontsize=None):
    """Title, tight layout, 110 dpi PNG, figure closed."""
    if suptitle is not None:
        fig.suptitle(suptitle, **({"fontsize": fontsize} if fontsize else {}))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt().close(fig)


def plot_base_motion(times, base_position, base_orientation, title, path, figsize=(7, 6), shade=None):
    """Relative motion of the satellite base: COM displacement from its start (m) and attitude as
    Euler 321 (deg), one panel each; `shade(ax)` marks the manoeuvre where given."""
    eul = deg(euler321(quat_to_matrix(base_orientation)))
    fig, ax = plt().subplots(2, 1, figsize=figsize, sharex=True)
    if shade:
        shade(ax[0])
    for i, c in enumerate("xyz"):
        ax[0].plot(times, base_position[:, i] - base_position[0, i], label=c)
    ax[0].set_ylabel("base COM displacement (m)")
    ax[0].legend(loc="best")
    if shade:
        shade(ax[1])
    for i, c in enumerate(["ψ (yaw)", "θ (pitch)", "φ (roll)"]):
        ax[1].plot(times, eul[:, i], label=c)
    ax[1].set_ylabel("base attitude, Euler 321 (deg)")
    ax[1].set_xlabel("time (s)")
    ax[1].legend(loc="best")
    save(fig, path, title, 10)


def plot_reference(times, position, orientation, title, path, all_angles=True, fontsize=None):
    """The reference trajectory: position (m) and Euler 321 attitude (deg; θ alone unless all_angles)."""
    eul = deg(euler321(quat_to_matrix(orientation)))
    fig, ax = plt().subplots(2, 1, figsize=(7, 6), sharex=True)
    for i, c in enumerate("xyz"):
        ax[0].plot(times, position[:, i], label=c)
    ax[0].set_ylabel("reference position (m)")
    ax[0].legend(loc="best")
    ax[1].plot(times, eul[:, 1], label="θ (pitch)")
    if all_angles:
        ax[1].plot(times, eul[:, 0], "--", label="ψ (yaw)")
        ax[1].plot(times, eul[:, 2], ":", label="φ (roll)")
    ax[1].set_ylabel("reference attitude, Euler 321 (deg)")
    ax[1].set_xlabel("time (s)")
    ax[1].legend(loc="best")
    save(fig, path, title, fontsize)
