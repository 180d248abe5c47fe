"""The facility twin's table: results.csv and the results.md section that the paper pipeline's
results.md includes."""

from __future__ import annotations

import csv

from ..fmus import fmt
from .twin import AGREE_TOL, PAPER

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
    g = fmt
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


