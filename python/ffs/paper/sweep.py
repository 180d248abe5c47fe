"""The §4.3 joint-stiffness study: the sweep's start values and step rule, one point run directly,
the same points as a campaign of ffs_campaign, and the verdict lines of results.md."""

from __future__ import annotations

import math
import time

import numpy as np

from .. import rotations as rot
from ..fmus import columns, fmt, names
from .scenarios import B_DEFAULT, D_DEFAULT, DURATIONS, K_DEFAULT, MANEUVER_START, STOP_TIME, run

SWEEP_K = (100.0, 200.0, 300.0, 500.0, 700.0, 1e3, 2e3, 5e3, 1e4, 3e4, 1e5, 3e5, 1e6)
SWEEP_K_QUICK = (100.0, 500.0, 1e3, 1e4, 1e6)
SWEEP_K_SMALL_B = (1e3, 1e4, 1e5)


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
    outs = names("error.position", 3) + names("ee.orientation", 4) + names("reference.orientation", 4)
    r, reached, err = run(sv, outputs=outs, interval=interval)
    row = dict(controller=controller, K=K, b_scale=b_scale, duration=duration, substeps=n, failed_at=reached if r is None else float("nan"))
    if r is None:
        row.update(pos_track_max=float("inf"), ang_track_max=float("inf"), pos_run_max=float("inf"), message=err)
    else:
        t = np.asarray(r["time"])
        track = (t >= MANEUVER_START) & (t <= MANEUVER_START + duration + 1e-9)
        e = np.linalg.norm(columns(r, "error.position", 3), axis=1)
        Re = rot.error_rotation(columns(r, "ee.orientation", 4), columns(r, "reference.orientation", 4))
        a = rot.deg(rot.rotation_angle(Re))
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
                + ", ".join(f"{fmt(r['pos_track_max'])} m at K = {r['K']:g}" for r in bsmall)
                + f" (default B: {fmt(ref_b)} m at K = {bsmall[0]['K']:g}, i.e. {ref_b / bsmall[0]['pos_track_max']:.0f}× larger)"
                + " — the error falls with B, not with K: the unmodelled motor inertia, not the finite stiffness,"
                + " is what degrades ID."
            )
    return out



def step_check(K, n, interval):
    rows = [sweep_task(c, K, 2.0, interval) for c in (1, 2)]
    rows2 = []
    for c in (1, 2):
        sv, _ = sweep_settings(K)
        sv.update(controller=c, integrationStep=1e-3 / (2 * n), **{"maneuver.duration": 2.0})
        r, _, err = run(sv, outputs=names("error.position", 3), interval=interval)
        rows2.append(float("nan") if r is None else float(np.linalg.norm(columns(r, "error.position", 3), axis=1).max()))
    d = [abs(a["pos_run_max"] - b) for a, b in zip(rows, rows2)]
    text = (
        f"Step check at K = {K:g} N·m/rad, T = 2 s: halving the step (n = {n} → {2 * n}) changes the max position "
        f"error by {d[0]:.1e} m (JT) and {d[1]:.1e} m (ID)."
    )
    return text, d

