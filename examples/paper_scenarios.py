#!/usr/bin/env python3
"""Reproduce the simulation study of De Stefano et al. (paper §4, and the §5 experiment's
configuration) through the packaged FreeFloatingServicer.fmu with fmpy.

    python examples/paper_scenarios.py --out DIR [--interval 1e-3] [--quick] [--jobs 2] [--no-mission]

Writes into DIR:
  - figures in the style of the paper's Figs. 2–7, 10, 11, for the default 8 s manoeuvre (`T8s`)
    and the "paper-speed" 2 s variant (`T2s`, docs/model.md §4):
      fig02_reference_T*.png              reference trajectory x, y, z, θ
      fig03_jt_rigid_error_T*.png         §4.1 tracking error (position; Euler 321 ψ θ φ of R_c R_tᵀ)
      fig04_jt_rigid_base_T*.png          §4.1 relative motion of the satellite base
      fig05_id_rigid_error_T*.png / fig06_id_rigid_base_T*.png        §4.2
      fig07_id_flexible_error_T*.png / fig07b_id_flexible_base_T*.png  §4.3
      fig10_jt_flexible_error_T*.png / fig11_jt_flexible_base_T*.png   §5 configuration, simulated
  - stiffness_sweep.png, stiffness_sweep.csv: the §4.3 study (max tracking error vs joint stiffness)
  - results.md, results.csv: per-scenario metrics beside the paper's numbers
  - mission/ (unless --no-mission): the TumblingTarget → FreeFloatingServicer co-simulation,
    see mission_cosim.py
One progress line per scenario goes to stdout.
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import pathlib
import sys
import time

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import ffs_common as fc  # noqa: E402

# Defaults come from the FMU's modelDescription.xml, never typed here (docs/model.md §1, §4).
_MD = fc.servicer_description()
_START = fc.start_values(_MD)
MANEUVER_START = _START["maneuver.start"]  # s
STOP_TIME = fc.default_experiment(_MD)[0]  # s, the FMU's default experiment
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
PAPER_SPEED_DURATION = 2.0  # s: the "paper-speed" variant (docs/model.md §4)
DURATIONS = (_START["maneuver.duration"], PAPER_SPEED_DURATION)  # s: the default and the paper-speed variant

OUTPUTS = (
    fc.names("error.position", 3)
    + fc.names("error.orientation", 3)
    + fc.names("ee.orientation", 4)
    + fc.names("reference.position", 3)
    + fc.names("reference.orientation", 4)
    + fc.names("base.position", 3)
    + fc.names("base.orientation", 4)
    + fc.names("momentum.linear", 3)
    + fc.names("momentum.angular", 3)
    + ["singularity.sigmaMin"]
)

# ----------------------------------------------------------------------------- worker side

_FMU = None  # an fc.Extracted per worker process


def _init_worker(fmu_file: str):
    global _FMU
    _FMU = fc.Extracted(pathlib.Path(fmu_file))


def _fmu():
    global _FMU
    if _FMU is None:
        _FMU = fc.Extracted(fc.fmu_path("FreeFloatingServicer"))
    return _FMU


def run(start_values: dict, outputs=OUTPUTS, interval=1e-3, stop_time=STOP_TIME):
    """One fmpy run. Returns (result or None, time reached, error message or '')."""
    reached = [0.0]

    def step_finished(t, recorder):
        reached[0] = t
        return True

    from fmpy import simulate_fmu

    ex = _fmu()
    try:
        r = simulate_fmu(
            ex.dir,
            model_description=ex.md,
            stop_time=stop_time,
            output_interval=interval,
            start_values=start_values,
            output=list(outputs),
            logger=fc.quiet_logger,
            step_finished=step_finished,
        )
        return r, stop_time, ""
    except Exception as e:  # the FMU refuses to go on (numerical failure): a diverged run
        return None, reached[0], str(e)


def metrics(r, duration: float, stop_time=STOP_TIME) -> dict:
    """Per-run numbers of the results table (see results.md for the definitions)."""
    t = np.asarray(r["time"])
    track = (t >= MANEUVER_START) & (t <= MANEUVER_START + duration + 1e-9)
    steady = t >= stop_time - STEADY_WINDOW - 1e-9
    e_pos = np.linalg.norm(fc.columns(r, "error.position", 3), axis=1)
    Re = fc.error_rotation(fc.columns(r, "ee.orientation", 4), fc.columns(r, "reference.orientation", 4))
    e_ang = fc.deg(fc.rotation_angle(Re))
    e_eul = np.abs(fc.deg(fc.euler321(Re)))
    pb = fc.columns(r, "base.position", 3)
    Rb = fc.quat_to_matrix(fc.columns(r, "base.orientation", 4))
    base_rot = fc.deg(fc.rotation_angle(Rb @ np.swapaxes(Rb[:1], -1, -2)))
    P = fc.columns(r, "momentum.linear", 3)
    L = fc.columns(r, "momentum.angular", 3)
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
            np.max(np.abs(np.linalg.norm(fc.columns(r, "error.orientation", 3), axis=1) - np.sin(np.radians(e_ang))))
        ),
    )


def scenario_task(key: str, duration: float, interval: float, out: str | None):
    """Run one scenario, write its figures (if out), return its metrics."""
    t0 = time.perf_counter()
    sc = SCENARIOS[key]
    sv = dict(sc["start"], **{"maneuver.duration": duration})
    r, reached, err = run(sv, interval=interval)
    if r is None:
        return dict(key=key, duration=duration, failed=f"t = {reached:.3f} s: {err}", seconds=time.perf_counter() - t0)
    m = metrics(r, duration)
    if out:
        tag = f"T{duration:g}s"
        plot_error(r, duration, sc, pathlib.Path(out) / f"{sc['figs'][0]}_{key}_error_{tag}.png")
        plot_base(r, duration, sc, pathlib.Path(out) / f"{sc['figs'][1]}_{key}_base_{tag}.png")
        if key == "jt_rigid":
            plot_reference(r, duration, pathlib.Path(out) / f"fig02_reference_{tag}.png")
    m.update(key=key, duration=duration, failed="", seconds=time.perf_counter() - t0)
    return m


def sweep_settings(K: float, b_scale: float = 1.0):
    """Start values for a uniform joint stiffness K on all joints (flexible).

    Damping: D_i = D_i,default · sqrt(K/K_i,default · b_scale), which keeps each joint's
    spring–damper damping ratio ζ = D/(2 sqrt(K B)) at its default value: the sweep changes
    stiffness, not damping ratio. Motor inertia B = b_scale · B_default.

    Integration step: the joint mode's eigenvalues grow like sqrt(K/B). RK4 at the stiffest point
    (K = 1e6, default B) is stable at 1 ms/5 and unstable at 1 ms/4 (measured); we take twice
    that margin, n = ceil(10 sqrt(K/1e6 / b_scale)) substeps per 1 ms (at least 2, the FMU's
    own 0.5 ms for flexible joints), i.e. integrationStep = 1 ms / n, a divisor of the control
    period as the FMU requires.
    """
    n = max(2, math.ceil(10.0 * math.sqrt(K / 1e6 / b_scale)))
    sv = {"flexibleJoints": True, "integrationStep": 1e-3 / n}
    for i in range(7):
        sv[f"joint.stiffness[{i + 1}]"] = K
        sv[f"joint.damping[{i + 1}]"] = float(D_DEFAULT[i] * math.sqrt(K / K_DEFAULT[i] * b_scale))
        sv[f"motor.inertia[{i + 1}]"] = float(B_DEFAULT[i] * b_scale)
    return sv, n


def sweep_task(controller: int, K: float, duration: float, interval: float, b_scale: float = 1.0):
    t0 = time.perf_counter()
    sv, n = sweep_settings(K, b_scale)
    sv.update(controller=controller, **{"maneuver.duration": duration})
    outs = fc.names("error.position", 3) + fc.names("ee.orientation", 4) + fc.names("reference.orientation", 4)
    r, reached, err = run(sv, outputs=outs, interval=interval)
    row = dict(controller=controller, K=K, b_scale=b_scale, duration=duration, substeps=n, failed_at=reached if r is None else float("nan"))
    if r is None:
        row.update(pos_track_max=float("inf"), ang_track_max=float("inf"), pos_run_max=float("inf"), message=err)
    else:
        t = np.asarray(r["time"])
        track = (t >= MANEUVER_START) & (t <= MANEUVER_START + duration + 1e-9)
        e = np.linalg.norm(fc.columns(r, "error.position", 3), axis=1)
        Re = fc.error_rotation(fc.columns(r, "ee.orientation", 4), fc.columns(r, "reference.orientation", 4))
        a = fc.deg(fc.rotation_angle(Re))
        row.update(pos_track_max=float(e[track].max()), ang_track_max=float(a[track].max()), pos_run_max=float(e.max()), message="")
    row["seconds"] = time.perf_counter() - t0
    return row


def sweep_case(controller: int, K: float, duration: float, b_scale: float = 1.0) -> dict:
    """One explicit case of the sweep campaign: its table columns and its start values."""
    sv, n = sweep_settings(K, b_scale)
    sv.update(controller=controller, **{"maneuver.duration": duration})
    sv.pop("flexibleJoints")  # fixed for the whole campaign
    return dict(controller=controller, K=K, b_scale=b_scale, duration=duration, substeps=n, start=sv)


def sweep_campaign(fmu, sweep_k, quick: bool, interval: float):
    """The §4.3 stiffness sweep as a campaign of ffs_campaign (explicit cases, no random draw)."""
    import ffs_campaign

    cases = []
    for d in DURATIONS:
        for K in sweep_k:
            for ctrl in (1, 2):
                cases.append(sweep_case(ctrl, K, d))
        if not quick:
            for K in SWEEP_K_SMALL_B:
                cases.append(sweep_case(2, K, d, 0.01))
    track = ["maneuver.start", "maneuver.start + maneuver.duration"]
    return ffs_campaign.from_dict(
        dict(
            name="stiffness_sweep",
            description="§4.3 study: uniform joint stiffness K on all joints (flexible), damping ratio kept, "
            "integration step from the sweep's rule (see results.md); diverging soft-joint points are failed cases.",
            fmu=str(fmu),
            stop_time=STOP_TIME,
            step=interval,
            start={"flexibleJoints": True},
            cases=cases,
            metrics=dict(
                pos_track_max=dict(signal="|error.position|", reduce="max", window=track),
                ang_track_max=dict(signal="angle(ee.orientation, reference.orientation)", reduce="max", window=track, scale=180.0 / math.pi),
                pos_run_max=dict(signal="|error.position|", reduce="max"),
            ),
        ),
        source="paper_scenarios.py stiffness sweep",
    )


def sweep_rows_of(outcome) -> list[dict]:
    """Campaign rows -> the sweep's rows (a failed case: infinite errors, its message, the time reached)."""
    rows = []
    for r in outcome.rows:
        row = {k: r[k] for k in ("controller", "K", "b_scale", "duration", "substeps")}
        if r["status"] == "ok":
            row.update(pos_track_max=r["pos_track_max"], ang_track_max=r["ang_track_max"], pos_run_max=r["pos_run_max"], failed_at=float("nan"), message="")
        else:
            row.update(pos_track_max=float("inf"), ang_track_max=float("inf"), pos_run_max=float("inf"), failed_at=r["t_end"], message=r["error"])
        row["seconds"] = r["wall_time_s"]
        rows.append(row)
    return rows


def _on_worker(fmu_file: str, task, *args):
    """A Dask task of this module, on the worker's copy of the FMU (extracted once per worker)."""
    if _FMU is None or str(_FMU.fmu) != fmu_file:
        _init_worker(fmu_file)
    return task(*args)


def run_sweep_and_scenarios(fmu, out, sweep_k, quick, interval, sweep_interval, jobs, results, stiff_check):
    """The scenarios (plain Dask tasks) and the sweep (a campaign) on one embedded Dask cluster.
    Fills `results` with the scenarios' metrics; returns the sweep's rows and its step check."""
    import ffs_campaign
    from distributed import as_completed

    import paper_scenarios as this  # tasks by reference to the module, also when run as a script

    camp = sweep_campaign(fmu, sweep_k, quick, sweep_interval)
    sweep_dir = pathlib.Path(out) / "stiffness_sweep"
    with ffs_campaign.cluster(workers=jobs) as client:
        # longest first (Dask runs higher priorities first): the stiff sweep points need many
        # substeps; a scenario costs about two
        scen = [
            client.submit(this._on_worker, str(fmu), this.scenario_task, k, d, interval, str(out), pure=False, priority=2)
            for d in DURATIONS for k in SCENARIOS
        ]
        check = client.submit(this._on_worker, str(fmu), this._step_check, stiff_check[0], stiff_check[1], sweep_interval, pure=False, priority=2 * stiff_check[1])
        outcome = ffs_campaign.run(camp, sweep_dir, client=client, progress=False, fresh=True, plots=False, priority=lambda c: c["substeps"])
        for f in as_completed(scen):
            res = f.result()
            results.append(res)
            if res["failed"]:
                print(f"[scenario] {res['key']:<12} T={res['duration']:g} s  FAILED {res['failed']}", flush=True)
            else:
                print(
                    f"[scenario] {res['key']:<12} T={res['duration']:g} s  max |Δp| {res['pos_track_max']:.3e} m, "
                    f"max angle {res['ang_track_max']:.3e}°, steady {res['pos_steady']:.2e} m  ({res['seconds']:.1f} s)",
                    flush=True,
                )
        step_check = check.result()
    return sweep_rows_of(outcome), dict(step_check=step_check, dir=sweep_dir, outcome=outcome)


# ----------------------------------------------------------------------------- figures


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _shade(ax, duration):
    ax.axvspan(MANEUVER_START, MANEUVER_START + duration, color="0.92", zorder=0, label="manoeuvre")


def plot_reference(r, duration, path):
    plt = _plt()
    t = r["time"]
    p = fc.columns(r, "reference.position", 3)
    eul = fc.deg(fc.euler321(fc.quat_to_matrix(fc.columns(r, "reference.orientation", 4))))
    fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for i, c in enumerate("xyz"):
        ax[0].plot(t, p[:, i], label=c)
    ax[0].set_ylabel("reference position (m)")
    ax[0].legend(loc="best")
    ax[1].plot(t, eul[:, 1], label="θ (pitch)")
    ax[1].plot(t, eul[:, 0], "--", label="ψ (yaw)")
    ax[1].plot(t, eul[:, 2], ":", label="φ (roll)")
    ax[1].set_ylabel("reference attitude, Euler 321 (deg)")
    ax[1].set_xlabel("time (s)")
    ax[1].legend(loc="best")
    fig.suptitle(f"Fig. 2 analogue: input trajectory in the inertial frame (quintic, T = {duration:g} s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_error(r, duration, sc, path):
    plt = _plt()
    t = r["time"]
    e = fc.columns(r, "error.position", 3)
    Re = fc.error_rotation(fc.columns(r, "ee.orientation", 4), fc.columns(r, "reference.orientation", 4))
    eul = fc.deg(fc.euler321(Re))
    fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    _shade(ax[0], duration)
    for i, c in enumerate("xyz"):
        ax[0].plot(t, e[:, i], label=f"Δ{c}")
    ax[0].set_ylabel("position error p_c − p_t (m)")
    ax[0].legend(loc="best")
    _shade(ax[1], duration)
    for i, c in enumerate(["ψ", "θ", "φ"]):
        ax[1].plot(t, eul[:, i], label=c)
    ax[1].set_ylabel("orientation error R_c R_tᵀ,\nEuler 321 (deg)")
    ax[1].set_xlabel("time (s)")
    ax[1].legend(loc="best")
    fig.suptitle(f"{sc['paper']['note'].split(':')[0].split(',')[0]} analogue — tracking error\n{sc['title']}, T = {duration:g} s", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_base(r, duration, sc, path):
    fc.plot_base_motion(
        _plt(),
        r["time"],
        fc.columns(r, "base.position", 3),
        fc.columns(r, "base.orientation", 4),
        f"Relative motion of the satellite base\n{sc['title']}, T = {duration:g} s",
        path,
        shade=lambda ax: _shade(ax, duration),
    )


def plot_sweep(rows, rigid, path):
    plt = _plt()
    durations = sorted({r["duration"] for r in rows}, reverse=True)
    fig, axes = plt.subplots(1, len(durations), figsize=(6 * len(durations), 4.8), squeeze=False)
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
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ----------------------------------------------------------------------------- table


def write_results(out: pathlib.Path, results: list[dict], sweep_rows: list[dict], verdict: list[str], step_check: str, timing: str):
    cols = [
        "scenario", "duration_s", "pos_track_max_m", "ang_track_max_deg", "pos_steady_m", "ang_steady_deg",
        "base_disp_max_m", "base_rot_max_deg", "P_drift_kg_m_s", "L_drift_N_m_s", "sigma_min",
        "paper_pos_m", "paper_ang_deg", "paper_pos_steady_m", "paper_ang_steady_deg", "paper_note", "failed",
    ]
    with open(out / "results.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for m in results:
            p = SCENARIOS[m["key"]]["paper"]
            g = lambda k: m.get(k, float("nan"))  # noqa: E731
            w.writerow([
                m["key"], m["duration"], g("pos_track_max"), g("ang_track_max"), g("pos_steady"), g("ang_steady"),
                g("base_disp_max"), g("base_rot_max"), g("P_drift"), g("L_drift"), g("sigma_min"),
                p["pos"] if p["pos"] is not None else "", p["ang"] if p["ang"] is not None else "",
                p["pos_ss"] if p["pos_ss"] is not None else "", p["ang_ss"] if p["ang_ss"] is not None else "",
                p["note"], m["failed"],
            ])
    with open(out / "stiffness_sweep.csv", "w", newline="") as f:
        keys = ["controller", "K", "b_scale", "duration", "substeps", "pos_track_max", "ang_track_max", "pos_run_max", "failed_at", "message"]
        w = csv.DictWriter(f, fieldnames=keys, extrasaction="ignore")
        w.writeheader()
        for r in sorted(sweep_rows, key=lambda r: (r["duration"], r["b_scale"], r["controller"], r["K"])):
            w.writerow(r)

    P = lambda x: "—" if x is None else f"{x:g}"  # noqa: E731
    lines = [
        "# Paper reproduction through FreeFloatingServicer.fmu (fmpy)",
        "",
        "Written by `examples/paper_scenarios.py`. Built-in quintic trajectory (docs/model.md §4): start 1 s,",
        "displacement (0.15, 0.10, −0.10) m, 20° pitch, duration T = 8 s (default) or 2 s (\"paper-speed\").",
        "",
        "Definitions: *tracking* = t ∈ [1 s, 1 s + T]; *steady* = max over the last second of the 12 s run",
        "(t ∈ [11, 12] s); position error = ‖Δp‖ = ‖p_c − p_t‖; orientation error = rotation angle of",
        "R_c R_tᵀ, rebuilt from `ee.orientation` and `reference.orientation` (its Euler 321 ψ, θ, φ are",
        "plotted); base = max displacement of the base COM / max rotation angle of the base attitude from",
        "t = 0; momentum drift = max ‖P(t) − P(0)‖ (kg·m/s) and ‖L(t) − L(0)‖ (N·m·s), both 0 ideally.",
        "",
        "| scenario | T (s) | max ‖Δp‖ tracking (m) | max angle tracking (°) | steady ‖Δp‖ (m) | steady angle (°) | base disp. (m) | base rot. (°) | P drift | L drift | paper: tracking | paper: steady |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for m in results:
        p = SCENARIOS[m["key"]]["paper"]
        if m["failed"]:
            lines.append(f"| {m['key']} | {m['duration']:g} | failed: {m['failed']} | | | | | | | | | |")
            continue
        pt = p["note"] if p["pos"] is None else f"{P(p['pos'])} m / {P(p['ang'])}° ({p['note']})"
        ps = "—" if p["pos_ss"] is None else f"{P(p['pos_ss'])} m / {P(p['ang_ss'])}°"
        lines.append(
            f"| {m['key']} | {m['duration']:g} | {fc.fmt(m['pos_track_max'])} | {fc.fmt(m['ang_track_max'])} | "
            f"{fc.fmt(m['pos_steady'])} | {fc.fmt(m['ang_steady'])} | {fc.fmt(m['base_disp_max'])} | "
            f"{fc.fmt(m['base_rot_max'])} | {fc.fmt(m['P_drift'])} | {fc.fmt(m['L_drift'])} | {pt} | {ps} |"
        )
    lines += [
        "",
        "## Where we differ from the paper, and why",
        "",
    ]
    lines += differences(results)
    lines += [
        "",
        "## §4.3 study: joint stiffness sweep (`stiffness_sweep.png`, `stiffness_sweep.csv`)",
        "",
        "Uniform stiffness K on all seven joints, flexible joints, default motor inertia; damping scaled as",
        "D_i = D_i,default·sqrt(K/K_i,default) so that every joint keeps its default damping ratio (the sweep",
        "varies stiffness, not damping). Integration step per point: n = max(2, ceil(10·sqrt(K/10⁶ · B_default/B)))",
        "RK4 substeps per 1 ms control period (integrationStep = 1 ms/n): the joint-mode eigenvalues grow",
        "like sqrt(K/B); at K = 10⁶ N·m/rad RK4 is stable at n = 5 and unstable at n = 4 (measured), so n = 10",
        "keeps a factor-2 margin there and the sqrt law carries it to the other points.",
        step_check,
        "",
        "Criteria: *degraded* = max tracking error > 10× the same controller's rigid-joint error; *lost* =",
        "the run diverges (the FMU stops with a numerical failure) or the error exceeds 0.1 m.",
        "",
    ]
    lines += verdict
    lines += ["", timing, ""]
    facility = out / "facility" / "results.md"  # written by examples/facility_cosim.py (scripts/run.sh)
    if facility.is_file():
        lines += [facility.read_text()]
    (out / "results.md").write_text("\n".join(lines))


def differences(results: list[dict]) -> list[str]:
    """The "where we differ" section: every statement with a number is computed from this run;
    lines marked *note* explain the default parameters and are not measurements."""
    by = {(m["key"], m["duration"]): m for m in results if not m["failed"]}
    slow, fast = DURATIONS
    f = fc.fmt

    def err(key, d, k="pos_track_max"):
        m = by.get((key, d))
        return None if m is None else m[k]

    out = [
        "- *Note:* the paper publishes neither its trajectory (Fig. 2 has no numbers) nor its joint",
        "  parameters (B, K, D of eq. 17–18); ours are the assumptions of docs/model.md §1 and §4, so the",
        "  *ranking* and the *mechanisms* are comparable, not the magnitudes.",
        f"- Tracking error scales with the trajectory's acceleration (peak 5.77·|Δp|/T² for a quintic): the",
        f"  {fast:g} s variant is {(slow / fast) ** 2:.3g}× more demanding than the {slow:g} s default.",
    ]
    jt_fast, jt_slow = err("jt_rigid", fast), err("jt_rigid", slow)
    if jt_fast is not None and jt_slow is not None:
        out.append(
            f"  Jacobian transpose, rigid: {f(jt_slow)} m at {slow:g} s and {f(jt_fast)} m at {fast:g} s "
            f"({jt_fast / jt_slow:.3g}× more), against the paper's 0.007 m ({jt_fast / 0.007:.2g}× of it at {fast:g} s)."
        )
    id_slow, id_ss = err("id_rigid", slow), err("id_rigid", slow, "pos_steady")
    if id_slow is not None:
        out.append(
            f"- ID, rigid: {f(id_slow)} m while tracking, {0.004 / id_slow:.2g}× below the paper's 0.004 m; steady "
            f"{f(id_ss)} m against the paper's 1e-6 m ({'within' if id_ss <= 1e-6 else 'above'} it). *Note:* our "
            "controller uses the exact model of the plant, so its error is only the sampled-data (1 kHz "
            "zero-order-hold) residue; the paper's 0.004 m needs a mismatch between its controller model and its plant."
        )
    idf_slow, idf_ss, idf_fast = err("id_flexible", slow), err("id_flexible", slow, "pos_steady"), err("id_flexible", fast)
    if idf_slow is not None and id_slow is not None:
        ratio = idf_slow / id_slow
        out.append(
            f"- ID, flexible: {f(idf_slow)} m while tracking, {ratio:.3g}× ID rigid (10^{math.log10(ratio):.1f}); "
            f"steady {f(idf_ss)} m ({idf_ss / idf_slow:.2g} of the tracking error: it rings slowly after the manoeuvre)"
            + (f"; at {fast:g} s {f(idf_fast)} m (the paper's §4.2 figure is 0.004 m)" if idf_fast is not None else "")
            + ". The paper says the robot \"is not able to follow the reference trajectory\"; here the run "
            + ("stays bounded" if idf_slow < 0.1 else "is lost")
            + " at the default stiffness. The stiffness sweep below measures where tracking is lost and what "
            "sets the degradation (the motor inertia B that the controller ignores)."
        )
    jtf_slow, jtf_ss = err("jt_flexible", slow), err("jt_flexible", slow, "pos_steady")
    if jtf_slow is not None:
        out.append(
            f"- JT, flexible (the configuration of the paper's experiment, §5): {f(jtf_slow)} m while tracking and "
            f"{f(jtf_ss)} m steady, {0.008 / jtf_slow:.2g}× and {0.004 / jtf_ss:.2g}× below the measured 0.008 m and "
            "0.004 m. *Note:* simulated without the joint friction, sensor noise and KUKA-emulated base of the "
            "hardware, to which the paper attributes its errors; a quantitative match is not expected."
        )
    drift = max((max(m["P_drift"], m["L_drift"]) for m in by.values()), default=float("nan"))
    out.append(f"- Momentum drift (zero initial momentum, F_b = F_e = 0) is at most {f(drift)} over all runs: round-off.")
    return out


def sweep_verdict(rows, rigid) -> list[str]:
    out = []
    for d in sorted({r["duration"] for r in rows}, reverse=True):
        for ctrl, name in [(2, "ID"), (1, "JT")]:
            sel = sorted([r for r in rows if r["controller"] == ctrl and r["duration"] == d and r["b_scale"] == 1.0], key=lambda r: r["K"])
            if not sel:
                continue
            lost = [r["K"] for r in sel if not (r["pos_run_max"] < 0.1)]
            kept = [r["K"] for r in sel if r["pos_run_max"] < 0.1]
            ref = rigid.get((ctrl, d))
            degraded = [r["K"] for r in sel if ref and r["pos_run_max"] < 0.1 and r["pos_track_max"] > 10 * ref]
            kept_all = [r for r in sel if r["pos_run_max"] < 0.1]
            txt = f"- T = {d:g} s, {name}: "
            if lost:
                txt += f"loses tracking at K ≤ {max(lost):g} N·m/rad"
                if kept:
                    txt += f" (tracks from K = {min(k for k in kept if k > max(lost)):g} up)" if any(k > max(lost) for k in kept) else ""
            else:
                txt += "tracks at every swept stiffness"
            if ref:
                ratios = [r["pos_track_max"] / ref for r in sel if r["pos_run_max"] < 0.1]
                if ratios:
                    txt += f"; where it tracks, error / rigid-joint error = {min(ratios):.3g} … {max(ratios):.3g}"
                if degraded and len(degraded) == len(kept_all):
                    txt += " (degraded, > 10×, at every stiffness where it tracks)"
                elif degraded:
                    txt += f" (degraded, > 10×, at K ≤ {max(degraded):g})"
                else:
                    txt += " (never degraded > 10× where it tracks)"
            out.append(txt + ".")
        bsmall = sorted([r for r in rows if r["controller"] == 2 and r["duration"] == d and r["b_scale"] != 1.0], key=lambda r: r["K"])
        if bsmall:
            same = [r for r in rows if r["controller"] == 2 and r["duration"] == d and r["b_scale"] == 1.0 and r["K"] == bsmall[0]["K"]]
            ref_b = same[0]["pos_track_max"] if same else float("nan")
            out.append(
                f"- T = {d:g} s, ID with motor inertia B/100: "
                + ", ".join(f"{fc.fmt(r['pos_track_max'])} m at K = {r['K']:g}" for r in bsmall)
                + f" (default B: {fc.fmt(ref_b)} m at K = {bsmall[0]['K']:g}, i.e. {ref_b / bsmall[0]['pos_track_max']:.0f}× larger)"
                + " — the error falls with B, not with K: the unmodelled motor inertia, not the finite stiffness,"
                + " is what degrades ID."
            )
    return out


# ----------------------------------------------------------------------------- main

SWEEP_K = (100.0, 200.0, 300.0, 500.0, 700.0, 1e3, 2e3, 5e3, 1e4, 3e4, 1e5, 3e5, 1e6)
SWEEP_K_QUICK = (100.0, 500.0, 1e3, 1e4, 1e6)
SWEEP_K_SMALL_B = (1e3, 1e4, 1e5)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True, help="output folder (created)")
    ap.add_argument("--interval", type=float, default=1e-3, help="fmpy output interval (s), default 1e-3")
    ap.add_argument("--quick", action="store_true", help="fewer sweep points, 1e-2 s output interval")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="worker processes (default: all cores)")
    ap.add_argument("--no-mission", action="store_true", help="skip the mission co-simulation")
    ap.add_argument("--fmu-dir", default=None, help="folder of the FMUs (default: target/fmu)")
    a = ap.parse_args(argv)

    t_start = time.perf_counter()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    fmu_dir = pathlib.Path(a.fmu_dir) if a.fmu_dir else None
    fmu = fc.fmu_path("FreeFloatingServicer", fmu_dir)
    interval = 1e-2 if a.quick and a.interval == 1e-3 else a.interval
    sweep_interval = max(interval, 2e-3)  # only maxima are needed there

    sweep_k = SWEEP_K_QUICK if a.quick else SWEEP_K
    # the step check of the stiffest point: n and 2n substeps must agree
    stiff = max(sweep_k)
    n_stiff = sweep_settings(stiff)[1]
    results = []
    print(f"{len(SCENARIOS) * len(DURATIONS)} scenario runs and the stiffness-sweep campaign of {fmu.name} on {a.jobs} Dask worker(s), output interval {interval:g} s", flush=True)
    sweep_rows, sweep_out = run_sweep_and_scenarios(fmu, out, sweep_k, a.quick, interval, sweep_interval, a.jobs, results, (stiff, n_stiff))
    step_check = sweep_out["step_check"][0]
    n_sweep = len(sweep_rows)
    n_lost = sum(1 for r in sweep_rows if not math.isfinite(r["pos_track_max"]))
    first = next((r["message"] for r in sweep_rows if r["message"]), "")
    print(
        f"[sweep]    {n_sweep} stiffness points done, {n_lost} failed (the FMU stopped a diverging run"
        + (f", e.g. {first[:90]!r}" if first else "")
        + f"); campaign table and summary in {sweep_out['dir']}",
        flush=True,
    )

    order = {k: i for i, k in enumerate(SCENARIOS)}
    results.sort(key=lambda m: (-m["duration"], order[m["key"]]))
    rigid = {}
    for m in results:
        if not m["failed"] and m["key"] in ("jt_rigid", "id_rigid"):
            rigid[(1 if m["key"] == "jt_rigid" else 2, m["duration"])] = m["pos_track_max"]
    plot_sweep(sweep_rows, rigid, out / "stiffness_sweep.png")
    verdict = sweep_verdict(sweep_rows, rigid)
    for v in verdict:
        print(f"[sweep]    {v[2:]}", flush=True)
    t_paper = time.perf_counter() - t_start

    mission_txt = ""
    if not a.no_mission:
        import mission_cosim

        t_m = time.perf_counter()
        summary = mission_cosim.main(["--out", str(out / "mission")] + (["--fmu-dir", str(fmu_dir)] if fmu_dir else []))
        mission_txt = f", mission {time.perf_counter() - t_m:.1f} s"
        _ = summary
    timing = f"Wall time: scenarios + sweep {t_paper:.1f} s on {a.jobs} worker(s){mission_txt}."
    write_results(out, results, sweep_rows, verdict, step_check, timing)
    print(f"[done]     {out / 'results.md'}  ({time.perf_counter() - t_start:.1f} s)", flush=True)
    return results, sweep_rows


def _step_check(K, n, interval):
    rows = [sweep_task(c, K, 2.0, interval) for c in (1, 2)]
    rows2 = []
    for c in (1, 2):
        sv, _ = sweep_settings(K)
        sv.update(controller=c, integrationStep=1e-3 / (2 * n), **{"maneuver.duration": 2.0})
        r, _, err = run(sv, outputs=fc.names("error.position", 3), interval=interval)
        rows2.append(float("nan") if r is None else float(np.linalg.norm(fc.columns(r, "error.position", 3), axis=1).max()))
    d = [abs(a["pos_run_max"] - b) for a, b in zip(rows, rows2)]
    text = (
        f"Step check at K = {K:g} N·m/rad, T = 2 s: halving the step (n = {n} → {2 * n}) changes the max position "
        f"error by {d[0]:.1e} m (JT) and {d[1]:.1e} m (ID)."
    )
    return text, d


if __name__ == "__main__":
    main()
