#!/usr/bin/env python3
"""The paper's ground facility as a twin (De Stefano et al. §5, Fig. 8; docs/model.md §8–10):
FreeFloatingServicer.fmu on a prescribed base (baseMode = 1, 1 g, g(q) added by the controller)
in a loop with BaseEmulator.fmu, which integrates the free-floating base from the measured joint
positions and rates and stands for the industrial robot that carries the arm.

    python examples/facility_cosim.py --out DIR [--quick] [--jobs N] [--no-engine]

The system is `examples/facility.ssd` (SSP 1.0): servicer q, qd → emulator; emulator base.* →
servicer baseMotion.*, at a 1 ms communication step. It runs

  (a) with fmpy as the master (a fixed-step Jacobi loop, as in mission_cosim.py) and, the same SSD
      packed with both FMUs into DIR/facility.ssp, in libcosim (libcosimpy); the two agree bit for
      bit (neither FMU has direct feedthrough on the loop's connections);
  (b) against the free-floating simulation in orbit (FreeFloatingServicer.fmu alone, baseMode = 0):
      point 1 of the study, the twin with ideal tracking, no friction and exact g(q);
  (c) with joint friction: a sweep of uniform Coulomb levels (point 2), beside the paper's measured
      0.008 m / 0.8° (tracking) and 0.004 m / 0.4° (steady);
  (d) with a pure delay of the emulating robot (point 3), for the default 8 s and the 2 s manoeuvre.

Writes DIR/fig09_facility_reference.png, fig10_facility_error.png, fig11_facility_base.png (the
paper's Figs. 9–11 for the twin), facility_agreement.png, coulomb_sweep.png, delay_sweep.png,
results.md (included by paper_scenarios.py in the main results.md) and results.csv.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import csv
import math
import os
import pathlib
import sys
import time
import zipfile

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import ffs_common as fc  # noqa: E402
import mission_cosim as mc  # noqa: E402  (the SSD reader)

SSD = pathlib.Path(__file__).resolve().parent / "facility.ssd"
STOP, STEP = 12.0, 1e-3
MANEUVER_START = 1.0  # s, the servicer's default maneuver.start (docs/model.md §4)
STEADY_WINDOW = 1.0  # s: steady = the last second, as in paper_scenarios.py
PAPER = dict(pos_track=0.008, ang_track=0.8, pos_steady=0.004, ang_steady=0.4)  # m, deg (paper §5)
COULOMB = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0)  # N·m, uniform on the seven joints
COULOMB_QUICK = (0.0, 0.3, 0.5, 1.0)
DELAYS = (0.0, 0.002, 0.005, 0.01, 0.02, 0.03, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0)  # s
DELAYS_QUICK = (0.0, 0.05, 0.5)
TRACKS_FRACTION = 0.10  # "still tracks": base pose within 10 % of its free-floating excursion
AGREE_TOL = 1e-9  # fmpy vs libcosim: same FMUs, same values, same order (measured 0)

TRACE = {
    "servicer": fc.names("error.position", 3) + fc.names("ee.position", 3) + fc.names("ee.orientation", 4)
    + fc.names("reference.position", 3) + fc.names("reference.orientation", 4) + fc.names("base.position", 3)
    + fc.names("base.orientation", 4) + fc.names("momentum.linear", 3) + fc.names("momentum.angular", 3)
    + fc.names("baseWrench.force", 3) + fc.names("baseWrench.torque", 3) + fc.names("tau", 7),
    "emulator": fc.names("base.position", 3) + fc.names("base.orientation", 4) + fc.names("command.position", 3)
    + fc.names("command.orientation", 4),
}
FF_OUTPUTS = (
    fc.names("error.position", 3) + fc.names("ee.position", 3) + fc.names("ee.orientation", 4)
    + fc.names("reference.orientation", 4) + fc.names("base.position", 3) + fc.names("base.orientation", 4)
    + fc.names("base.velocity", 3) + fc.names("base.angularVelocity", 3)
)


def col(trace, comp, prefix, n):
    names = TRACE[comp]
    i = names.index(f"{prefix}[1]")
    return trace[comp][:, i : i + n]


# ----------------------------------------------------------------------------- (a) fmpy master


class Masters:
    """The two FMUs unzipped once per process, reused by every run."""

    def __init__(self, fmu_dir=None, ssd=SSD):
        self.comps, self.conns = mc.read_ssd(ssd)
        self.ex = {name: fc.Extracted(fc.fmu_path(pathlib.Path(src).stem, fmu_dir)) for name, (src, _) in self.comps.items()}
        self.servicer_alone = self.ex["servicer"]

    def close(self):
        for e in self.ex.values():
            e.close()


def run_fmpy(m: Masters, overrides=None, stop=STOP, step=STEP):
    """The SSD's system with `overrides` {component: {parameter: value}} on top of its parameter
    set, stepped by a Jacobi loop (all outputs at t_k read, all inputs set, every FMU steps
    t_k → t_k+1; the connected inputs also set in initialization mode, as libcosim does). Returns
    (times, {component: array of the TRACE variables at every communication point}) or raises
    RuntimeError(time reached) when an FMU stops (a diverged run)."""
    from fmpy.fmi2 import FMU2Slave

    overrides = overrides or {}
    slaves, cbs = {}, []
    try:
        for name, (_, params) in m.comps.items():
            e = m.ex[name]
            s = FMU2Slave(guid=e.md.guid, unzipDirectory=e.dir, modelIdentifier=e.md.coSimulation.modelIdentifier, instanceName=name)
            cbs.append(fc.callbacks())
            s.instantiate(callbacks=cbs[-1], loggingOn=False)
            s.setupExperiment(startTime=0.0)
            types = {v.name: v.type for v in e.md.modelVariables}
            for pn, pv in {**params, **overrides.get(name, {})}.items():
                {"Real": s.setReal, "Integer": s.setInteger, "Boolean": s.setBoolean, "String": s.setString}[types[pn]]([e.vr[pn]], [pv])
            slaves[name] = s
        links = [(a, m.ex[a].vr[ac], b, m.ex[b].vr[bc]) for a, ac, b, bc in m.conns]
        src_vrs = {}
        for a, avr, _, _ in links:
            src_vrs.setdefault(a, []).append(avr)
        dst = {}
        for a, avr, b, bvr in links:
            dst.setdefault(b, ([], []))[0].append(bvr)
            dst[b][1].append((a, src_vrs[a].index(avr)))

        def transfer():
            values = {a: slaves[a].getReal(vrs) for a, vrs in src_vrs.items()}
            for b, (vrs, srcs) in dst.items():
                slaves[b].setReal(vrs, [values[a][i] for a, i in srcs])

        for s in slaves.values():
            s.enterInitializationMode()
        transfer()
        for s in slaves.values():
            s.exitInitializationMode()
        trace_vr = {n: [m.ex[n].vr[v] for v in TRACE[n]] for n in TRACE}
        nsteps = int(round(stop / step))
        out = {n: np.empty((nsteps + 1, len(TRACE[n]))) for n in TRACE}
        ns = int(round(step * 1e9))
        times = np.array([k * ns / 1e9 for k in range(nsteps + 1)])  # libcosim's time arithmetic
        for n in TRACE:
            out[n][0] = slaves[n].getReal(trace_vr[n])
        for k in range(nsteps):
            transfer()
            for s in slaves.values():
                try:
                    s.doStep(currentCommunicationPoint=times[k], communicationStepSize=times[k + 1] - times[k])
                except Exception as e:  # fmpy raises on fmi2Discard / fmi2Error: a diverged run
                    raise RuntimeError(f"{times[k]:.3f} s") from e
            for n in TRACE:
                out[n][k + 1] = slaves[n].getReal(trace_vr[n])
        for s in slaves.values():
            s.terminate()
        return times, out
    finally:
        for s in slaves.values():
            try:
                s.freeInstance()
            except Exception:
                pass


def run_free_floating(m: Masters, duration=8.0, stop=STOP, step=STEP):
    """FreeFloatingServicer.fmu alone in orbit (baseMode 0, no gravity), the same controller and
    manoeuvre: the simulation the facility should reproduce."""
    sv = {"baseMode": 0, "controller": 1, "flexibleJoints": True, "trajectory": 1, "maneuver.duration": duration}
    r = fc.simulate(m.servicer_alone, sv, list(FF_OUTPUTS), stop_time=stop, output_interval=step)
    return {k: np.asarray(r[k]) for k in r.dtype.names}


# ----------------------------------------------------------------------------- (a') libcosim


def pack_ssp(out_dir: pathlib.Path, fmu_dir=None, ssd=SSD) -> pathlib.Path:
    comps, _ = mc.read_ssd(ssd)
    path = out_dir / "facility.ssp"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(ssd, "SystemStructure.ssd")
        for source, _ in comps.values():
            z.write(fc.fmu_path(pathlib.Path(source).stem, fmu_dir), source)
    return path


def run_libcosim(ssp: pathlib.Path, stop=STOP, step=STEP):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_ssp_file(str(ssp), step_size=int(round(step * 1e9)))
    idx = {n: execution.slave_index_from_instance_name(n) for n in TRACE}
    vrs = {}
    for n, i in idx.items():
        byname = {v.name.decode(): v.reference for v in execution.slave_variables(i)}
        vrs[n] = [byname[v] for v in TRACE[n]]
    obs = CosimObserver.create_last_value()
    execution.add_observer(obs)
    nsteps = int(round(stop / step))
    out = {n: np.full((nsteps + 1, len(TRACE[n])), np.nan) for n in TRACE}  # row 0: libcosim initializes on step 1
    for k in range(nsteps):
        if not execution.step(1):
            raise RuntimeError(f"libcosim step {k} failed")
        for n in TRACE:
            out[n][k + 1] = obs.last_real_values(idx[n], vrs[n])
    return np.arange(nsteps + 1) * step, out, execution.status()


def compare(a, b):
    """Max abs difference over every traced variable after t = 0."""
    return max(float(np.max(np.abs(a[n][1:] - b[n][1:]))) for n in TRACE)


# ----------------------------------------------------------------------------- metrics


def flange_metrics(t, err_pos, ee_q, ref_q, duration):
    track = (t >= MANEUVER_START) & (t <= MANEUVER_START + duration + 1e-9)
    steady = t >= STOP - STEADY_WINDOW - 1e-9
    e = np.linalg.norm(err_pos, axis=1)
    a = fc.deg(fc.rotation_angle(fc.error_rotation(ee_q, ref_q)))
    return dict(pos_track=float(e[track].max()), ang_track=float(a[track].max()), pos_steady=float(e[steady].max()),
                ang_steady=float(a[steady].max()))


def twin_metrics(times, out, duration):
    m = flange_metrics(times, col(out, "servicer", "error.position", 3), col(out, "servicer", "ee.orientation", 4),
                       col(out, "servicer", "reference.orientation", 4), duration)
    P, L = col(out, "servicer", "momentum.linear", 3), col(out, "servicer", "momentum.angular", 3)
    m.update(P_max=float(np.linalg.norm(P, axis=1).max()), L_max=float(np.linalg.norm(L, axis=1).max()))
    return m


def base_error(out, ff):
    """Emulated base (the emulator's output: the robot's motion) against the free-floating base:
    max position error (m) and attitude error (rad), and the free-floating excursion."""
    pb, qb = col(out, "emulator", "base.position", 3), col(out, "emulator", "base.orientation", 4)
    pf, qf = np.stack([ff[f"base.position[{i}]"] for i in (1, 2, 3)], 1), np.stack([ff[f"base.orientation[{i}]"] for i in (1, 2, 3, 4)], 1)
    dp = float(np.linalg.norm(pb - pf, axis=1).max())
    da = float(fc.rotation_angle(fc.error_rotation(qb, qf)).max())
    Rf = fc.quat_to_matrix(qf)
    exc_p = float(np.linalg.norm(pf - pf[0], axis=1).max())
    exc_a = float(fc.rotation_angle(Rf @ np.swapaxes(Rf[:1], -1, -2)).max())
    return dp, da, exc_p, exc_a


def agreement(times, out, ff):
    """Point 1: twin vs free floating at every communication point, and the yardstick of a
    two-period lag of the base (tests/facility.rs, docs/model.md §10)."""
    e_tw, e_ff = col(out, "servicer", "error.position", 3), np.stack([ff[f"error.position[{i}]"] for i in (1, 2, 3)], 1)
    pb, qb = col(out, "servicer", "base.position", 3), col(out, "servicer", "base.orientation", 4)
    pf = np.stack([ff[f"base.position[{i}]"] for i in (1, 2, 3)], 1)
    qf = np.stack([ff[f"base.orientation[{i}]"] for i in (1, 2, 3, 4)], 1)
    v = np.linalg.norm(np.stack([ff[f"base.velocity[{i}]"] for i in (1, 2, 3)], 1), axis=1).max()
    w = np.linalg.norm(np.stack([ff[f"base.angularVelocity[{i}]"] for i in (1, 2, 3)], 1), axis=1).max()
    r = np.linalg.norm(np.stack([ff[f"ee.position[{i}]"] for i in (1, 2, 3)], 1) - pf, axis=1).max()
    lag = 2 * STEP
    d = dict(
        error=np.linalg.norm(e_tw - e_ff, axis=1),
        position=np.linalg.norm(pb - pf, axis=1),
        attitude=fc.rotation_angle(fc.error_rotation(qb, qf)),
    )
    bounds = dict(error=lag * (v + w * r), position=lag * v, attitude=lag * w)
    return d, bounds


# ----------------------------------------------------------------------------- worker side

_M = None
_FF = {}


def _init_worker(fmu_dir):
    global _M
    _M = Masters(pathlib.Path(fmu_dir) if fmu_dir else None)


def _free_floating(duration):
    if duration not in _FF:
        _FF[duration] = run_free_floating(_M, duration)
    return _FF[duration]


def task(kind, value, duration, keep_trace=False):
    """One twin run of a sweep: kind 'coulomb' (N·m on every joint) or 'delay' (s)."""
    t0 = time.perf_counter()
    srv = {"maneuver.duration": duration}
    emu = {}
    if kind == "coulomb":
        srv.update({f"friction.coulomb[{i}]": value for i in range(1, 8)})
    else:
        emu["tracking.delay"] = value
    row = dict(kind=kind, value=value, duration=duration, failed="")
    try:
        times, out = run_fmpy(_M, {"servicer": srv, "emulator": emu})
    except RuntimeError as e:
        row.update(failed=f"stopped at t = {e}", seconds=time.perf_counter() - t0)
        return row, None
    row.update(twin_metrics(times, out, duration))
    if kind == "delay":
        dp, da, exc_p, exc_a = base_error(out, _free_floating(duration))
        row.update(base_pos_err=dp, base_ang_err=da, base_pos_rel=dp / exc_p, base_ang_rel=da / exc_a)
        row["tracks"] = row["base_pos_rel"] <= TRACKS_FRACTION and row["base_ang_rel"] <= TRACKS_FRACTION
    row["seconds"] = time.perf_counter() - t0
    return row, ((times, out) if keep_trace else None)


# ----------------------------------------------------------------------------- figures


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _shade(ax, duration=8.0):
    ax.axvspan(MANEUVER_START, MANEUVER_START + duration, color="0.92", zorder=0)


def plot_reference(times, out, path):
    plt = _plt()
    p = col(out, "servicer", "reference.position", 3)
    eul = fc.deg(fc.euler321(fc.quat_to_matrix(col(out, "servicer", "reference.orientation", 4))))
    fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for i, c in enumerate("xyz"):
        ax[0].plot(times, p[:, i], label=c)
    ax[0].set_ylabel("reference position (m)")
    ax[0].legend(loc="best")
    ax[1].plot(times, eul[:, 1], label="θ (pitch)")
    ax[1].set_ylabel("reference attitude, Euler 321 (deg)")
    ax[1].set_xlabel("time (s)")
    ax[1].legend(loc="best")
    fig.suptitle("Fig. 9 analogue: input trajectory of the facility twin, inertial frame (quintic, T = 8 s)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_error(runs, path):
    """Fig. 10 analogue: the twin's tracking error, without friction and with the Coulomb level
    nearest the paper's measurement, the paper's levels as dashed lines."""
    plt = _plt()
    fig, ax = plt.subplots(2, len(runs), figsize=(6.2 * len(runs), 6.2), sharex=True, squeeze=False)
    for j, (label, (times, out)) in enumerate(runs):
        e = col(out, "servicer", "error.position", 3)
        eul = fc.deg(fc.euler321(fc.error_rotation(col(out, "servicer", "ee.orientation", 4), col(out, "servicer", "reference.orientation", 4))))
        for a in ax[:, j]:
            _shade(a)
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
    fig.suptitle("Fig. 10 analogue — tracking error of the facility twin (JT, flexible joints, 1 g, exact g(q))", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_base(times, out, ff, path):
    """Fig. 11 analogue: the base motion the emulating robot imposes, beside the free-floating
    simulation's base."""
    plt = _plt()
    pb, qb = col(out, "emulator", "base.position", 3), col(out, "emulator", "base.orientation", 4)
    pf = np.stack([ff[f"base.position[{i}]"] for i in (1, 2, 3)], 1)
    qf = np.stack([ff[f"base.orientation[{i}]"] for i in (1, 2, 3, 4)], 1)
    eb, ef = fc.deg(fc.euler321(fc.quat_to_matrix(qb))), fc.deg(fc.euler321(fc.quat_to_matrix(qf)))
    fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for a in ax:
        _shade(a)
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
    fig.suptitle("Fig. 11 analogue — relative motion of the satellite base imposed by the emulator\n"
                 "(ideal tracking), against the free-floating simulation", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_agreement(times, d, bounds, path):
    plt = _plt()
    fig, ax = plt.subplots(3, 1, figsize=(7, 7.5), sharex=True)
    for a, (k, lab, unit) in zip(ax, [("error", "flange error, twin − free floating", "m"),
                                       ("position", "base position, twin − free floating", "m"),
                                       ("attitude", "base attitude, angle of R_twin R_ffᵀ", "rad")]):
        a.semilogy(times, np.maximum(d[k], 1e-14), label=lab)
        a.axhline(bounds[k], color="k", ls="--", lw=0.8, label="two-period lag of the base (bound)")
        a.set_ylabel(unit)
        a.legend(loc="lower right", fontsize=7)
    ax[-1].set_xlabel("time (s)")
    fig.suptitle("Point 1: the facility twin (1 g, ideal tracking, exact g) against the free-floating run (orbit), 1 ms loop", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_coulomb(rows, path):
    plt = _plt()
    ok = sorted([r for r in rows if r["kind"] == "coulomb" and not r["failed"]], key=lambda r: r["value"])
    fc_ = [r["value"] for r in ok]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.4))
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
    fig.suptitle("Point 2: joint friction explains the gap between the paper's simulation and its experiment", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_delay(rows, path):
    plt = _plt()
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.4))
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
    fig.suptitle("Point 3: the emulating robot's delay (momentum-based emulation: no force loop)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ----------------------------------------------------------------------------- table


def crossing(xs, ys, level):
    """First x at which the piecewise-linear curve (xs, ys) reaches `level` (None if never)."""
    for (x0, y0), (x1, y1) in zip(zip(xs, ys), zip(xs[1:], ys[1:])):
        if (y0 - level) * (y1 - level) <= 0 and y1 != y0:
            return x0 + (level - y0) * (x1 - x0) / (y1 - y0)
    return None


def write_results(out_dir, summary, rows):
    keys = ["kind", "value", "duration", "pos_track", "ang_track", "pos_steady", "ang_steady", "P_max", "L_max",
            "base_pos_err", "base_ang_err", "base_pos_rel", "base_ang_rel", "tracks", "failed", "seconds"]
    with open(out_dir / "results.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        for r in sorted(rows, key=lambda r: (r["kind"], -r["duration"], r["value"])):
            w.writerow(r)
    s = summary
    g = fc.fmt
    lines = [
        "## Facility twin: the arm on a prescribed base with the base emulator (`out/facility/`)",
        "",
        "Written by `examples/facility_cosim.py` (system `examples/facility.ssd`, docs/model.md §8–10):",
        "FreeFloatingServicer.fmu with `baseMode = 1` in 1 g, JT controller adding g(q) computed on the",
        "current base attitude, flexible joints, the default 8 s manoeuvre; BaseEmulator.fmu integrating",
        "the free-floating base from the measured q, q̇ (momentum conservation, same URDF); 1 ms loop.",
        "",
        "### 1. Twin vs free-floating simulation (ideal tracking, no friction, exact g)",
        "",
        f"- fmpy master and libcosim: max difference over every traced output {s['engine_diff']} (tolerance {AGREE_TOL:g}).",
        f"- flange error: free floating {g(s['ff']['pos_track'])} m / {g(s['ff']['ang_track'])}°, twin "
        f"{g(s['twin']['pos_track'])} m / {g(s['twin']['ang_track'])}° (max during tracking).",
        f"- max |twin − free floating| over the run: flange error {g(s['agree']['error'])} m, base position "
        f"{g(s['agree']['position'])} m, base attitude {g(s['agree']['attitude'])} rad; a two-period lag of the",
        f"  base would give {g(s['bounds']['error'])} m, {g(s['bounds']['position'])} m, {g(s['bounds']['attitude'])} rad.",
        "  The differences are first order in the loop period (they halve with it, `tests/facility.rs`): the",
        "  loop's one-period delay (the emulator's base acceleration is the mean of the last period, held",
        "  over the next) and the compensation g(q) held over each period; in orbit they are 20× smaller.",
        f"- momentum of the emulated system (arm + base as prescribed; zero for a faithful emulation): "
        f"{g(s['twin']['P_max'])} kg·m/s, {g(s['twin']['L_max'])} N·m·s.",
        "",
        "### 2. Joint friction (uniform Coulomb level on the seven motors, v_s = 1e-3 rad/s)",
        "",
        "| F_c (N·m) | tracking ‖Δp‖ (m) | tracking angle (°) | steady ‖Δp‖ (m) | steady angle (°) |",
        "|---|---|---|---|---|",
    ]
    for r in sorted([r for r in rows if r["kind"] == "coulomb"], key=lambda r: r["value"]):
        if r["failed"]:
            lines.append(f"| {r['value']:g} | failed: {r['failed']} | | | |")
        else:
            lines.append(f"| {r['value']:g} | {g(r['pos_track'])} | {g(r['ang_track'])} | {g(r['pos_steady'])} | {g(r['ang_steady'])} |")
    lines += [
        f"| paper, measured | {PAPER['pos_track']} | {PAPER['ang_track']} | {PAPER['pos_steady']} | {PAPER['ang_steady']} |",
        "",
        "Coulomb level at which the twin reaches the paper's measured numbers (linear between sweep points): "
        + ", ".join(f"{k} {('≈ ' + format(v, '.2f') + ' N·m') if v is not None else 'not reached'}" for k, v in s["coulomb_cross"].items())
        + ".",
        "This is the paper's own explanation (\"the difference with the analyzed case in simulation is given by",
        "the presence of joint friction in the hardware\") made quantitative for our model: a few tenths of a",
        "N·m of Coulomb friction, which the JT controller does not compensate, is enough for the measured",
        "magnitudes. It is not a fit of the hardware: the paper gives neither its friction, its joint",
        "parameters nor its trajectory, and other effects it does not model (sensor noise, the KUKA's tracking)",
        "add to the same numbers.",
        "",
        "### 3. Delay of the emulating robot (pure delay, ideal bandwidth)",
        "",
        "| T (s) | delay (s) | base position error / excursion | base attitude error / excursion | tracking ‖Δp‖ (m) | |L| emulated (N·m·s) | tracks |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in sorted([r for r in rows if r["kind"] == "delay"], key=lambda r: (-r["duration"], r["value"])):
        if r["failed"]:
            lines.append(f"| {r['duration']:g} | {r['value']:g} | failed: {r['failed']} | | | | no |")
        else:
            lines.append(f"| {r['duration']:g} | {r['value']:g} | {g(r['base_pos_rel'])} | {g(r['base_ang_rel'])} | "
                         f"{g(r['pos_track'])} | {g(r['L_max'])} | {'yes' if r['tracks'] else 'no'} |")
    lines += [
        "",
        "\"Tracks\": the emulated base stays within 10 % of the free-floating base's excursion, in position and",
        "attitude. " + " ".join(s["delay_verdict"]),
        "The momentum formulation puts no force in the loop: the emulating robot's delay only delays the base",
        "(error ≈ delay × base speed) and gives the emulated system a momentum it should not have (the energy",
        "the delayed emulation injects; it grows linearly with the delay); the flange error barely changes,",
        "because the controller closes its loop on the flange pose it measures. The facility's known",
        "energy-injection instability belongs to force-based (admittance) emulation, where the measured wrench",
        "drives the base dynamics; that mode is not part of BaseEmulator.",
        "",
        f"Wall time: {s['seconds']:.0f} s ({s['runs']} co-simulations on {s['jobs']} worker(s)).",
        "",
    ]
    (out_dir / "results.md").write_text("\n".join(lines))


# ----------------------------------------------------------------------------- main


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--quick", action="store_true", help="fewer sweep points")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--no-engine", action="store_true", help="fmpy master only")
    ap.add_argument("--fmu-dir", default=None)
    a = ap.parse_args(argv)
    t_start = time.perf_counter()
    out_dir = pathlib.Path(a.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    fmu_dir = pathlib.Path(a.fmu_dir) if a.fmu_dir else None

    coulomb = COULOMB_QUICK if a.quick else COULOMB
    delays = DELAYS_QUICK if a.quick else DELAYS
    tasks = [("coulomb", c, 8.0, c == 0.5) for c in coulomb if c != 0.0]
    tasks += [("delay", d, dur, False) for dur in (8.0, 2.0) for d in delays]
    rows, kept = [], {}
    with cf.ProcessPoolExecutor(max_workers=a.jobs, initializer=_init_worker, initargs=(str(fmu_dir) if fmu_dir else "",)) as pool:
        futs = {pool.submit(task, *t): t for t in tasks}
        m = Masters(fmu_dir)
        try:
            t0 = time.perf_counter()
            times, twin = run_fmpy(m)
            t_fmpy = time.perf_counter() - t0
            ff = {8.0: run_free_floating(m, 8.0), 2.0: run_free_floating(m, 2.0)}
        finally:
            m.close()
        print(f"[facility] fmpy master: {len(times) - 1} steps of {STEP:g} s ({t_fmpy:.1f} s)", flush=True)
        engine_diff = "not run (--no-engine)"
        if not a.no_engine:
            ssp = pack_ssp(out_dir, fmu_dir)
            t1 = time.perf_counter()
            _, lc, _ = run_libcosim(ssp)
            diff = compare(twin, lc)
            engine_diff = f"{diff:.1e}"
            print(f"[facility] libcosim ({ssp.name}): max |fmpy − libcosim| = {diff:.1e} ({time.perf_counter() - t1:.1f} s)", flush=True)
            if diff > AGREE_TOL:
                print("[facility] WARNING: the two masters disagree", flush=True)
        for f in cf.as_completed(futs):
            row, trace = f.result()
            rows.append(row)
            if trace is not None:
                kept[(row["kind"], row["value"])] = trace
            extra = f", base error {row['base_pos_rel']:.1%} / {row['base_ang_rel']:.1%} of its excursion" if row["kind"] == "delay" and not row["failed"] else ""
            print(f"[facility] {row['kind']} {row['value']:g} (T = {row['duration']:g} s): "
                  + (row["failed"] or f"{row['pos_track']:.2e} m / {row['ang_track']:.2f}° tracking, "
                     f"{row['pos_steady']:.2e} m / {row['ang_steady']:.2f}° steady{extra}") + f"  ({row['seconds']:.1f} s)", flush=True)

    base = twin_metrics(times, twin, 8.0)
    rows.append(dict(kind="coulomb", value=0.0, duration=8.0, failed="", **base))
    d, bounds = agreement(times, twin, ff[8.0])
    ff_metrics = flange_metrics(ff[8.0]["time"], np.stack([ff[8.0][f"error.position[{i}]"] for i in (1, 2, 3)], 1),
                                np.stack([ff[8.0][f"ee.orientation[{i}]"] for i in (1, 2, 3, 4)], 1),
                                np.stack([ff[8.0][f"reference.orientation[{i}]"] for i in (1, 2, 3, 4)], 1), 8.0)
    summary = dict(engine_diff=engine_diff, ff=ff_metrics, twin=base, agree={k: float(v.max()) for k, v in d.items()},
                   bounds=bounds, jobs=a.jobs, runs=len(tasks) + 1 + (0 if a.no_engine else 1))
    print(f"[facility] point 1: max |twin − free floating|: flange error {summary['agree']['error']:.2e} m, base "
          f"{summary['agree']['position']:.2e} m / {summary['agree']['attitude']:.2e} rad (two-period lag: "
          f"{bounds['error']:.2e} m, {bounds['position']:.2e} m, {bounds['attitude']:.2e} rad)", flush=True)
    # Point 2: where the sweep reaches the paper's numbers.
    cs = sorted([r for r in rows if r["kind"] == "coulomb" and not r["failed"]], key=lambda r: r["value"])
    xs = [r["value"] for r in cs]
    summary["coulomb_cross"] = {
        "tracking 0.008 m": crossing(xs, [r["pos_track"] for r in cs], PAPER["pos_track"]),
        "0.8°": crossing(xs, [r["ang_track"] for r in cs], PAPER["ang_track"]),
        "steady 0.004 m": crossing(xs, [r["pos_steady"] for r in cs], PAPER["pos_steady"]),
        "0.4°": crossing(xs, [r["ang_steady"] for r in cs], PAPER["ang_steady"]),
    }
    verdict = []
    summary["largest_delay"] = {}
    for dur in (8.0, 2.0):
        dr = sorted([r for r in rows if r["kind"] == "delay" and r["duration"] == dur and not r["failed"]], key=lambda r: r["value"])
        worst = [max(r["base_pos_rel"], r["base_ang_rel"]) for r in dr]
        at = crossing([r["value"] for r in dr], worst, TRACKS_FRACTION)
        good = [r["value"] for r in dr if r["tracks"]]
        summary["largest_delay"][dur] = at
        if at is None:
            verdict.append(f"T = {dur:g} s: tracks at every swept delay (up to {max(good):g} s)." if good else f"T = {dur:g} s: no swept delay tracks.")
        else:
            verdict.append(f"T = {dur:g} s manoeuvre: the largest delay that still tracks is ≈ {at * 1e3:.0f} ms (interpolated; largest swept {max(good) * 1e3:g} ms).")
    summary["delay_verdict"] = verdict
    for v in verdict:
        print(f"[facility] point 3: {v}", flush=True)
    for k, v in summary["coulomb_cross"].items():
        print(f"[facility] point 2: {k} reached at F_c ≈ {v:.2f} N·m" if v is not None else f"[facility] point 2: {k} not reached", flush=True)

    plot_reference(times, twin, out_dir / "fig09_facility_reference.png")
    runs = [("no friction (ideal tracking, exact g)", (times, twin))]
    if ("coulomb", 0.5) in kept:
        runs.append(("Coulomb friction F_c = 0.5 N·m on every joint", kept[("coulomb", 0.5)]))
    plot_error(runs, out_dir / "fig10_facility_error.png")
    plot_base(times, twin, ff[8.0], out_dir / "fig11_facility_base.png")
    plot_agreement(times, d, bounds, out_dir / "facility_agreement.png")
    plot_coulomb(rows, out_dir / "coulomb_sweep.png")
    plot_delay(rows, out_dir / "delay_sweep.png")
    summary["seconds"] = time.perf_counter() - t_start
    write_results(out_dir, summary, rows)
    print(f"[facility] {out_dir / 'results.md'}  ({summary['seconds']:.1f} s)", flush=True)
    return summary, rows


if __name__ == "__main__":
    main()
