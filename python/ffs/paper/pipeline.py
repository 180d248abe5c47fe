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
    see ffs.mission (examples/mission_cosim.py)
One progress line per scenario goes to stdout.
"""

from __future__ import annotations

import argparse
import math
import os
import pathlib
import time

from ..fmus import fmu_path
from .figures import plot_sweep
from .report import write_results
from .scenarios import DURATIONS, SCENARIOS, on_worker, scenario_task
from .sweep import SWEEP_K, SWEEP_K_QUICK, step_check, sweep_campaign, sweep_rows_of, sweep_settings, sweep_verdict


def run_sweep_and_scenarios(fmu, out, sweep_k, quick, interval, sweep_interval, jobs, results, stiff_check):
    """The scenarios (plain Dask tasks) and the sweep (a campaign) on one embedded Dask cluster.
    Fills `results` with the scenarios' metrics; returns the sweep's rows and its step check."""
    import ffs_campaign
    from distributed import as_completed

    camp = sweep_campaign(fmu, sweep_k, quick, sweep_interval)
    sweep_dir = pathlib.Path(out) / "stiffness_sweep"
    with ffs_campaign.cluster(workers=jobs) as client:
        # longest first (Dask runs higher priorities first): the stiff sweep points need many
        # substeps; a scenario costs about two
        scen = [
            client.submit(on_worker, str(fmu), scenario_task, k, d, interval, str(out), pure=False, priority=2)
            for d in DURATIONS for k in SCENARIOS
        ]
        check = client.submit(on_worker, str(fmu), step_check, stiff_check[0], stiff_check[1], sweep_interval, pure=False, priority=2 * stiff_check[1])
        outcome = ffs_campaign.run(camp, sweep_dir, client=client, progress=False, fresh=True, plots=False, priority=lambda c: c["substeps"])
        for f in as_completed(scen):
            res = f.result()
            results.append(res)
            if res.get("replay"):
                print(f"[scenario] {res['key']:<12} {res['replay']}", flush=True)
            if res["failed"]:
                print(f"[scenario] {res['key']:<12} T={res['duration']:g} s  FAILED {res['failed']}", flush=True)
            else:
                print(
                    f"[scenario] {res['key']:<12} T={res['duration']:g} s  max |Δp| {res['pos_track_max']:.3e} m, "
                    f"max angle {res['ang_track_max']:.3e}°, steady {res['pos_steady']:.2e} m  ({res['seconds']:.1f} s)",
                    flush=True,
                )
        checked = check.result()
    return sweep_rows_of(outcome), dict(step_check=checked, dir=sweep_dir, outcome=outcome)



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
    fmu = fmu_path("FreeFloatingServicer", fmu_dir)
    interval = 1e-2 if a.quick and a.interval == 1e-3 else a.interval
    sweep_interval = max(interval, 2e-3)  # only maxima are needed there

    sweep_k = SWEEP_K_QUICK if a.quick else SWEEP_K
    # the step check of the stiffest point: n and 2n substeps must agree
    stiff = max(sweep_k)
    n_stiff = sweep_settings(stiff)[1]
    results = []
    print(f"{len(SCENARIOS) * len(DURATIONS)} scenario runs and the stiffness-sweep campaign of {fmu.name} on {a.jobs} Dask worker(s), output interval {interval:g} s", flush=True)
    sweep_rows, sweep_out = run_sweep_and_scenarios(fmu, out, sweep_k, a.quick, interval, sweep_interval, a.jobs, results, (stiff, n_stiff))
    check_text = sweep_out["step_check"][0]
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
        from .. import mission

        t_m = time.perf_counter()
        mission.main(["--out", str(out / "mission")] + (["--fmu-dir", str(fmu_dir)] if fmu_dir else []))
        mission_txt = f", mission {time.perf_counter() - t_m:.1f} s"
    timing = f"Wall time: scenarios + sweep {t_paper:.1f} s on {a.jobs} worker(s){mission_txt}."
    write_results(out, results, sweep_rows, verdict, check_text, timing)
    print(f"[done]     {out / 'results.md'}  ({time.perf_counter() - t_start:.1f} s)", flush=True)
    return results, sweep_rows

