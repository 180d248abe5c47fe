"""The paper's ground facility as a twin (De Stefano et al. §5, Fig. 8; docs/model.md §8–10):
FreeFloatingServicer.fmu on a prescribed base (baseMode = 1, 1 g, g(q) added by the controller)
in a loop with BaseEmulator.fmu, which integrates the free-floating base from the measured joint
positions and rates and stands for the industrial robot that carries the arm.

    python examples/facility_cosim.py --out DIR [--quick] [--jobs N] [--no-engine]

The system is `examples/facility.ssd` (SSP 1.0): servicer q, qd → emulator; emulator base.* →
servicer baseMotion.*, at a 1 ms communication step. It runs

  (a) with fmpy as the master (the fixed-step Jacobi master of ffs.cosim) and, the same SSD
      packed with both FMUs into DIR/facility.ssp, in libcosim (libcosimpy); the two agree bit for
      bit (neither FMU has direct feedthrough on the loop's connections);
  (b) against the free-floating simulation in orbit (FreeFloatingServicer.fmu alone, baseMode = 0):
      point 1 of the study, the twin with ideal tracking, no friction and exact g(q);
  (c) with joint friction: a sweep of uniform Coulomb levels (point 2), beside the paper's measured
      0.008 m / 0.8° (tracking) and 0.004 m / 0.4° (steady);
  (d) with a pure delay of the emulating robot (point 3), for the default 8 s and the 2 s manoeuvre.

Writes DIR/fig09_facility_reference.png, fig10_facility_error.png, fig11_facility_base.png (the
paper's Figs. 9–11 for the twin), facility_agreement.png, coulomb_sweep.png, delay_sweep.png,
results.md (included by the paper pipeline in the main results.md), results.csv and the 3D replay of
the twin's run, replay.html (docs/replay.md).
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import os
import pathlib
import time

from .. import replay
from ..fmus import columns
from .figures import plot_agreement, plot_base, plot_coulomb, plot_delay, plot_error, plot_reference
from .report import crossing, write_results
from .twin import (
    AGREE_TOL, COULOMB, COULOMB_QUICK, DELAYS, DELAYS_QUICK, PAPER, SSD, STEP, TRACE, TRACKS_FRACTION, Masters, agreement,
    compare, flange_metrics, init_worker, pack_ssp, run_fmpy, run_free_floating, run_libcosim, task, twin_metrics,
)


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
    with cf.ProcessPoolExecutor(max_workers=a.jobs, initializer=init_worker, initargs=(str(fmu_dir) if fmu_dir else "",)) as pool:
        futs = {pool.submit(task, *t): t for t in tasks}
        m = Masters(fmu_dir)
        try:
            t0 = time.perf_counter()
            # the trace and, after its columns, what the replay draws
            record = replay.system_record(TRACE, SSD, fmu_dir=fmu_dir)
            times, traced = run_fmpy(m, record=record)
            twin = {c: traced[c][:, :len(TRACE[c])] for c in TRACE}
            t_fmpy = time.perf_counter() - t0
            ff = {8.0: run_free_floating(m, 8.0), 2.0: run_free_floating(m, 2.0)}
        finally:
            m.close()
        print(f"[facility] fmpy master: {len(times) - 1} steps of {STEP:g} s ({t_fmpy:.1f} s)", flush=True)
        engine_diff = "not run (--no-engine)"
        if not a.no_engine:
            ssp = pack_ssp(out_dir, fmu_dir)
            t1 = time.perf_counter()
            try:
                _, lc, _ = run_libcosim(ssp)
            except RuntimeError as e:  # FMI 3.0 FMUs: libcosim refuses them (docs/verification.md)
                engine_diff = f"not run ({e})"
                print(f"[facility] libcosim: {engine_diff}", flush=True)
            else:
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
    ff_metrics = flange_metrics(ff[8.0]["time"], columns(ff[8.0], "error.position", 3),
                                columns(ff[8.0], "ee.orientation", 4),
                                columns(ff[8.0], "reference.orientation", 4), 8.0)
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

    shown = replay.write_system(out_dir / "replay.html", SSD, times, traced, record, fmu_dir,
                                title="Facility twin: the arm on the emulating robot, base from BaseEmulator")
    print(f"[facility] {replay.describe(shown)}", flush=True)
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

