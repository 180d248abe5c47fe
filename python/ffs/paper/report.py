"""The paper pipeline's table: results.csv, stiffness_sweep.csv and results.md (with the facility
twin's and the capture's sections when out/facility/results.md and out/capture/results.md exist)."""

from __future__ import annotations

import csv
import math
import pathlib

from ..fmus import fmt
from .scenarios import DURATIONS, SCENARIOS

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
            f"| {m['key']} | {m['duration']:g} | {fmt(m['pos_track_max'])} | {fmt(m['ang_track_max'])} | "
            f"{fmt(m['pos_steady'])} | {fmt(m['ang_steady'])} | {fmt(m['base_disp_max'])} | "
            f"{fmt(m['base_rot_max'])} | {fmt(m['P_drift'])} | {fmt(m['L_drift'])} | {pt} | {ps} |"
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
    # Written by examples/facility_cosim.py and examples/capture_cosim.py (scripts/run.sh runs
    # both before this pipeline).
    for part in ("facility", "capture"):
        path = out / part / "results.md"
        if path.is_file():
            lines += [path.read_text()]
    lines += replay_links(out)
    (out / "results.md").write_text("\n".join(lines))


def replay_links(out: pathlib.Path) -> list[str]:
    """The section that links the 3D replays the main job wrote under `out` (docs/replay.md)."""
    pages = sorted(out.glob("replay*.html")) + sorted(out.glob("*/replay*.html")) + sorted(out.glob("campaigns/*/replay*.html"))
    if not pages:
        return []
    lines = ["## 3D replays (one offline HTML page each, docs/replay.md)", "", "| run | page | size | film strip |",
             "|---|---|---|---|"]
    for page in pages:
        rel = page.relative_to(out).as_posix()
        strip = page.with_name(f"{page.stem}_strip.png")
        shown = f"[{strip.name}]({strip.relative_to(out).as_posix()})" if strip.is_file() else "—"
        lines.append(f"| {rel.rsplit('/', 1)[0] if '/' in rel else page.stem.removeprefix('replay_')} | [{rel}]({rel}) | "
                     f"{page.stat().st_size / 1e6:.2f} MB | {shown} |")
    return lines + [""]


def differences(results: list[dict]) -> list[str]:
    """The "where we differ" section: every statement with a number is computed from this run;
    lines marked *note* explain the default parameters and are not measurements."""
    by = {(m["key"], m["duration"]): m for m in results if not m["failed"]}
    slow, fast = DURATIONS
    f = fmt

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
    out += [] if jtf_slow is None else [
        f"- JT, flexible (the configuration of the paper's experiment, §5): {f(jtf_slow)} m while tracking and "
        f"{f(jtf_ss)} m steady, {0.008 / jtf_slow:.2g}× and {0.004 / jtf_ss:.2g}× below the measured 0.008 m and "
        "0.004 m. *Note:* simulated without the joint friction, sensor noise and KUKA-emulated base of the "
        "hardware, to which the paper attributes its errors; a quantitative match is not expected."
    ]
    drift = max((max(m["P_drift"], m["L_drift"]) for m in by.values()), default=float("nan"))
    out.append(f"- Momentum drift (zero initial momentum, F_b = F_e = 0) is at most {f(drift)} over all runs: round-off.")
    return out


