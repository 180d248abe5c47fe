"""The facility twin's runs and numbers: the SSD's loop (servicer on a prescribed base ⇄ base
emulator) through the fmpy master of `ffs.cosim` and through libcosim, the free-floating run it
should reproduce, and the metrics of the three points of the study."""

from __future__ import annotations

import pathlib
import time

import numpy as np

from .. import libcosim, rotations as rot, ssp
from ..cosim import CosimError
from ..fmus import REPO, columns, names, simulate

SSD = REPO / "examples" / "facility.ssd"
STOP, STEP = 12.0, 1e-3
MANEUVER_START = 1.0  # s, the servicer's default maneuver.start (docs/model.md §4)
STEADY_WINDOW = 1.0  # s: steady = the last second, as in the paper pipeline
PAPER = dict(pos_track=0.008, ang_track=0.8, pos_steady=0.004, ang_steady=0.4)  # m, deg (paper §5)
COULOMB = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0)  # N·m, uniform on the seven joints
COULOMB_QUICK = (0.0, 0.3, 0.5, 1.0)
DELAYS = (0.0, 0.002, 0.005, 0.01, 0.02, 0.03, 0.05, 0.1, 0.2, 0.3, 0.5, 1.0)  # s
DELAYS_QUICK = (0.0, 0.05, 0.5)
TRACKS_FRACTION = 0.10  # "still tracks": base pose within 10 % of its free-floating excursion
AGREE_TOL = 1e-9  # fmpy vs libcosim: same FMUs, same values, same order (measured 0)

TRACE = {
    "servicer": names("error.position", 3) + names("ee.position", 3) + names("ee.orientation", 4)
    + names("reference.position", 3) + names("reference.orientation", 4) + names("base.position", 3)
    + names("base.orientation", 4) + names("momentum.linear", 3) + names("momentum.angular", 3)
    + names("baseWrench.force", 3) + names("baseWrench.torque", 3) + names("tau", 7),
    "emulator": names("base.position", 3) + names("base.orientation", 4) + names("command.position", 3)
    + names("command.orientation", 4),
}
FF_OUTPUTS = (
    names("error.position", 3) + names("ee.position", 3) + names("ee.orientation", 4)
    + names("reference.orientation", 4) + names("base.position", 3) + names("base.orientation", 4)
    + names("base.velocity", 3) + names("base.angularVelocity", 3)
)


def col(trace, comp, prefix, n):
    i = TRACE[comp].index(f"{prefix}[1]")
    return trace[comp][:, i : i + n]


# ----------------------------------------------------------------------------- (a) fmpy master


class Masters(ssp.System):
    """The SSD's two FMUs unzipped once per process, reused by every run."""

    def __init__(self, fmu_dir=None, ssd=SSD):
        super().__init__(ssd, fmu_dir)
        self.servicer_alone = self.fmus["servicer"]


def run_fmpy(m: Masters, overrides=None, stop=STOP, step=STEP, record=TRACE):
    """The SSD's system with `overrides` {component: {parameter: value}} on top of its parameter
    set, through the Jacobi master of ffs.cosim. Returns (times, {component: array of the `record`
    variables at every communication point}) or raises RuntimeError(time reached) when an FMU
    stops (a diverged run)."""
    try:
        return m.run(stop, step, record, overrides)
    except CosimError as e:
        raise RuntimeError(f"{e.t_end:.3f} s") from e


def run_free_floating(m: Masters, duration=8.0, stop=STOP, step=STEP):
    """FreeFloatingServicer.fmu alone in orbit (baseMode 0, no gravity), the same controller and
    manoeuvre: the simulation the facility should reproduce."""
    sv = {"baseMode": 0, "controller": 1, "flexibleJoints": True, "trajectory": 1, "maneuver.duration": duration}
    r = simulate(m.servicer_alone, sv, list(FF_OUTPUTS), stop_time=stop, output_interval=step)
    return {k: np.asarray(r[k]) for k in r.dtype.names}


# ----------------------------------------------------------------------------- (a') libcosim


def pack_ssp(out_dir: pathlib.Path, fmu_dir=None, ssd=SSD) -> pathlib.Path:
    return ssp.pack(ssd, out_dir, fmu_dir)


def run_libcosim(ssp_file: pathlib.Path, stop=STOP, step=STEP):
    return libcosim.run(ssp_file, TRACE, stop, step)


compare = libcosim.max_difference


# ----------------------------------------------------------------------------- metrics


def flange_metrics(t, err_pos, ee_q, ref_q, duration):
    track = (t >= MANEUVER_START) & (t <= MANEUVER_START + duration + 1e-9)
    steady = t >= STOP - STEADY_WINDOW - 1e-9
    e = np.linalg.norm(err_pos, axis=1)
    a = rot.deg(rot.rotation_angle(rot.error_rotation(ee_q, ref_q)))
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
    pf, qf = columns(ff, "base.position", 3), columns(ff, "base.orientation", 4)
    dp = float(np.linalg.norm(pb - pf, axis=1).max())
    da = float(rot.rotation_angle(rot.error_rotation(qb, qf)).max())
    Rf = rot.quat_to_matrix(qf)
    exc_p = float(np.linalg.norm(pf - pf[0], axis=1).max())
    exc_a = float(rot.rotation_angle(Rf @ np.swapaxes(Rf[:1], -1, -2)).max())
    return dp, da, exc_p, exc_a


def agreement(times, out, ff):
    """Point 1: twin vs free floating at every communication point, and the yardstick of a
    two-period lag of the base (tests/facility.rs, docs/model.md §10)."""
    e_tw, e_ff = col(out, "servicer", "error.position", 3), columns(ff, "error.position", 3)
    pb, qb = col(out, "servicer", "base.position", 3), col(out, "servicer", "base.orientation", 4)
    pf = columns(ff, "base.position", 3)
    qf = columns(ff, "base.orientation", 4)
    v = np.linalg.norm(columns(ff, "base.velocity", 3), axis=1).max()
    w = np.linalg.norm(columns(ff, "base.angularVelocity", 3), axis=1).max()
    r = np.linalg.norm(columns(ff, "ee.position", 3) - pf, axis=1).max()
    lag = 2 * STEP
    d = dict(
        error=np.linalg.norm(e_tw - e_ff, axis=1),
        position=np.linalg.norm(pb - pf, axis=1),
        attitude=rot.rotation_angle(rot.error_rotation(qb, qf)),
    )
    bounds = dict(error=lag * (v + w * r), position=lag * v, attitude=lag * w)
    return d, bounds


# ----------------------------------------------------------------------------- worker side

_M = None
_FF = {}


def init_worker(fmu_dir):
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


