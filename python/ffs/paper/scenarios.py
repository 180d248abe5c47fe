"""The paper's scenarios (§4.1–4.3 and the §5 configuration) through FreeFloatingServicer.fmu
with fmpy.simulate_fmu: their definitions, one run, its metrics, one Dask task per scenario."""

from __future__ import annotations

import pathlib
import time

import numpy as np

from .. import replay
from .. import rotations as rot
from ..cosim import Fmu
from ..fmus import columns, default_experiment, fmu_path, names, servicer_description, simulate, start_values

# Defaults come from the FMU's modelDescription.xml, never typed here (docs/model.md §1, §4).
_MD = servicer_description()
_START = start_values(_MD)
MANEUVER_START = _START["maneuver.start"]  # s
STOP_TIME = default_experiment(_MD)[0]  # s, the FMU's default experiment
STEADY_WINDOW = 1.0  # s: "steady state" = the last second of the run (t in [11, 12] s)

# Joint defaults (the paper publishes none): used to scale the sweep's damping.
K_DEFAULT = np.array([_START[f"joint.stiffness[{i}]"] for i in range(1, 8)], float)
D_DEFAULT = np.array([_START[f"joint.damping[{i}]"] for i in range(1, 8)], float)
B_DEFAULT = np.array([_START[f"motor.inertia[{i}]"] for i in range(1, 8)], float)

# key: (title, start values, paper figure numbers (error, base), paper's numbers)
SCENARIOS = {
    "jt_rigid": dict(
        title="§4.1 generalized Jacobian transpose, rigid joints",
        start={"controller": 1, "flexibleJoints": False},
        figs=("fig03", "fig04"),
        paper=dict(pos=0.007, ang=0.01, pos_ss=None, ang_ss=None, note="Figs. 3–4"),
    ),
    "id_rigid": dict(
        title="§4.2 inverse-dynamics linearization, rigid joints",
        start={"controller": 2, "flexibleJoints": False},
        figs=("fig05", "fig06"),
        paper=dict(pos=0.004, ang=0.003, pos_ss=1e-6, ang_ss=0.001, note="Figs. 5–6"),
    ),
    "id_flexible": dict(
        title="§4.3 inverse-dynamics linearization, flexible joints",
        start={"controller": 2, "flexibleJoints": True},
        figs=("fig07", "fig07b"),
        paper=dict(pos=None, ang=None, pos_ss=None, ang_ss=None, note="Fig. 7: fails to track"),
    ),
    "jt_flexible": dict(
        title="§5 experiment configuration (JT, flexible joints), simulated",
        start={"controller": 1, "flexibleJoints": True},
        figs=("fig10", "fig11"),
        paper=dict(pos=0.008, ang=0.8, pos_ss=0.004, ang_ss=0.4, note="Figs. 10–11, hardware (joint friction)"),
    ),
}
#: The scenarios whose run of the default manoeuvre gets a 3D replay (out/replay_KEY.html).
REPLAYS = ("jt_rigid", "id_rigid")
PAPER_SPEED_DURATION = 2.0  # s: the "paper-speed" variant (docs/model.md §4)
DURATIONS = (_START["maneuver.duration"], PAPER_SPEED_DURATION)  # s: the default and the paper-speed variant

OUTPUTS = (
    names("error.position", 3)
    + names("error.orientation", 3)
    + names("ee.orientation", 4)
    + names("reference.position", 3)
    + names("reference.orientation", 4)
    + names("base.position", 3)
    + names("base.orientation", 4)
    + names("momentum.linear", 3)
    + names("momentum.angular", 3)
    + ["singularity.sigmaMin"]
)

# ----------------------------------------------------------------------------- worker side

_FMU = None  # an unzipped ffs.cosim.Fmu per worker process


def init_worker(fmu_file: str):
    global _FMU
    _FMU = Fmu.extract(pathlib.Path(fmu_file))


def _fmu():
    global _FMU
    if _FMU is None:
        _FMU = Fmu.extract(fmu_path("FreeFloatingServicer"))
    return _FMU


def on_worker(fmu_file: str, task, *args):
    """A Dask task of this package, on the worker's copy of the FMU (extracted once per worker)."""
    if _FMU is None or str(_FMU.fmu) != fmu_file:
        init_worker(fmu_file)
    return task(*args)


def run(start_values: dict, outputs=OUTPUTS, interval=1e-3, stop_time=STOP_TIME):
    """One fmpy run. Returns (result or None, time reached, error message or '')."""
    reached = [0.0]

    def step_finished(t, recorder):
        reached[0] = t
        return True

    try:
        r = simulate(_fmu(), start_values, outputs, stop_time=stop_time, output_interval=interval, step_finished=step_finished)
        return r, stop_time, ""
    except Exception as e:  # the FMU refuses to go on (numerical failure): a diverged run
        return None, reached[0], str(e)


def metrics(r, duration: float, stop_time=STOP_TIME) -> dict:
    """Per-run numbers of the results table (see results.md for the definitions)."""
    t = np.asarray(r["time"])
    track = (t >= MANEUVER_START) & (t <= MANEUVER_START + duration + 1e-9)
    steady = t >= stop_time - STEADY_WINDOW - 1e-9
    e_pos = np.linalg.norm(columns(r, "error.position", 3), axis=1)
    Re = rot.error_rotation(columns(r, "ee.orientation", 4), columns(r, "reference.orientation", 4))
    e_ang = rot.deg(rot.rotation_angle(Re))
    e_eul = np.abs(rot.deg(rot.euler321(Re)))
    pb = columns(r, "base.position", 3)
    Rb = rot.quat_to_matrix(columns(r, "base.orientation", 4))
    base_rot = rot.deg(rot.rotation_angle(Rb @ np.swapaxes(Rb[:1], -1, -2)))
    P = columns(r, "momentum.linear", 3)
    L = columns(r, "momentum.angular", 3)
    return dict(
        pos_track_max=float(e_pos[track].max()),
        ang_track_max=float(e_ang[track].max()),
        euler_track_max=float(e_eul[track].max()),
        pos_run_max=float(e_pos.max()),
        pos_steady=float(e_pos[steady].max()),
        ang_steady=float(e_ang[steady].max()),
        base_disp_max=float(np.linalg.norm(pb - pb[0], axis=1).max()),
        base_rot_max=float(base_rot.max()),
        P_drift=float(np.linalg.norm(P - P[0], axis=1).max()),
        L_drift=float(np.linalg.norm(L - L[0], axis=1).max()),
        sigma_min=float(np.min(r["singularity.sigmaMin"])),
        # consistency of our reconstruction with the FMU's own Δφ = −2ηê, whose norm is sin(angle) (rad)
        dphi_vs_angle=float(
            np.max(np.abs(np.linalg.norm(columns(r, "error.orientation", 3), axis=1) - np.sin(np.radians(e_ang))))
        ),
    )


def scenario_task(key: str, duration: float, interval: float, out: str | None):
    """Run one scenario, write its figures (if out), return its metrics."""
    t0 = time.perf_counter()
    sc = SCENARIOS[key]
    sv = dict(sc["start"], **{"maneuver.duration": duration})
    shown = out and key in REPLAYS and duration == DURATIONS[0]
    outputs = OUTPUTS + [n for n in replay.outputs(7) if n not in OUTPUTS] if shown else OUTPUTS
    r, reached, err = run(sv, outputs=outputs, interval=interval)
    if r is None:
        return dict(key=key, duration=duration, failed=f"t = {reached:.3f} s: {err}", seconds=time.perf_counter() - t0)
    m = metrics(r, duration)
    if out:
        tag = f"T{duration:g}s"
        from .figures import plot_base, plot_error, plot_reference

        plot_error(r, duration, sc, pathlib.Path(out) / f"{sc['figs'][0]}_{key}_error_{tag}.png")
        plot_base(r, duration, sc, pathlib.Path(out) / f"{sc['figs'][1]}_{key}_base_{tag}.png")
        if key == "jt_rigid":
            plot_reference(r, duration, pathlib.Path(out) / f"fig02_reference_{tag}.png")
        if shown:
            info = replay.write(pathlib.Path(out) / f"replay_{key}.html", None, r, _fmu().fmu, parameters=sv,
                                title=f"{sc['title']}, T = {duration:g} s")
            m["replay"] = replay.describe(info)
    m.update(key=key, duration=duration, failed="", seconds=time.perf_counter() - t0)
    return m

