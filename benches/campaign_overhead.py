#!/usr/bin/env python3
"""What a campaign case costs against a bare fmpy loop over the same FMU, in the same run.

    .venv/bin/python benches/campaign_overhead.py [--campaign FILE] [--case 0] [--repeat 15] [--profile]

A case of `examples/campaigns/stiffness_dispersion.toml` (8 s at a 2 ms step: 4000 steps) is run
through the campaign's worker function (`ffs_campaign.simulate.run_case`: instantiate, start
values, the master loop, the metrics) and, alternately, through two bare loops on the same
unzipped FMU with the same start values:

  bare (same signals)  fmpy's own FMU2Slave calls: doStep(k·h, h), then getReal(the vrs the
                       case records) once per step, kept in a list; fmi2Instantiate …
                       fmi2FreeInstance included (the FMU2Slave, i.e. the loaded library, is
                       made once, as the campaign's worker keeps its own)
  bare (one output)    the same with getReal of one output (the issue's yardstick)

Reported: the median wall time and process CPU time of each over --repeat alternating repeats,
and the ratios of the case to each bare loop (on a shared machine the CPU time is the steadier
figure). --profile prints the cProfile of one more case (the top functions by
internal time), which says where the Python time of the master goes.
"""

from __future__ import annotations

import argparse
import cProfile
import io
import pathlib
import pstats
import statistics
import time

REPO = pathlib.Path(__file__).resolve().parents[1]


def bare_slave(ld):
    """One FMU2Slave for every bare run (library loaded once, as the campaign's worker does)."""
    from fmpy.fmi2 import FMU2Slave

    return FMU2Slave(guid=ld.md.guid, unzipDirectory=ld.dir, modelIdentifier=ld.md.coSimulation.modelIdentifier, instanceName="bare")


def bare_loop(s, ld, spec, signals):
    """A hand-written fmpy loop: the FMU2Slave API as a user of fmpy writes it."""
    s.instantiate(loggingOn=False)  # fmpy's default callbacks
    s.setupExperiment(startTime=0.0)
    for name, typ, value in spec["start"]["servicer"]:
        setter = {"Real": s.setReal, "Integer": s.setInteger, "Enumeration": s.setInteger, "Boolean": s.setBoolean, "String": s.setString}[typ]
        setter([ld.vr[name]], [value])
    s.enterInitializationMode()
    s.exitInitializationMode()
    vrs = [ld.vr[n] for n in signals]
    h = spec["step"]
    n = int(round(spec["stop_time"] / h))
    rows = [s.getReal(vrs)]
    for k in range(n):
        s.doStep(k * h, h)
        rows.append(s.getReal(vrs))
    s.terminate()
    s.fmi2FreeInstance(s.component)  # the library stays loaded, as in the campaign
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--campaign", default=str(REPO / "examples" / "campaigns" / "stiffness_dispersion.toml"))
    ap.add_argument("--case", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=15)
    ap.add_argument("--profile", action="store_true")
    a = ap.parse_args(argv)

    import ffs_campaign
    from ffs_campaign import simulate

    camp = ffs_campaign.load(a.campaign, runs=1)
    assert 0 <= a.case < camp.n_cases, f"--case: the first draw has cases 0..{camp.n_cases - 1}"
    spec = camp.case_spec(a.case)
    assert list(spec["fmus"]) == ["servicer"], "one-FMU campaigns only"
    data = {k: f.path.read_bytes() for k, f in camp.fmus.items()}
    signals = spec["record"]["servicer"]
    nsteps = int(round(spec["stop_time"] / spec["step"]))
    row = simulate.run_case(spec, data)  # warm-up: unzips the FMU, loads its library
    assert row["status"] == "ok", row
    ld = simulate.loaded(spec["fmus"]["servicer"]["sha256"], data["servicer"])
    one = [signals[0]]
    s = bare_slave(ld)
    bare_loop(s, ld, spec, signals)

    wall = {k: [] for k in ("case", "bare", "one")}
    cpu = {k: [] for k in wall}
    runs = dict(case=lambda: simulate.run_case(spec, data), bare=lambda: bare_loop(s, ld, spec, signals), one=lambda: bare_loop(s, ld, spec, one))
    for _ in range(a.repeat):
        for k, f in runs.items():
            t, c = time.perf_counter(), time.process_time()
            f()
            wall[k].append(time.perf_counter() - t)
            cpu[k].append(time.process_time() - c)
    print(f"{camp.name} case {a.case}: {spec['stop_time']:g} s at a {spec['step']:g} s step ({nsteps} steps), "
          f"{len(signals)} recorded signals, {len(camp.metrics)} metrics; medians of {a.repeat} alternating repeats")
    print(f"  {'':32}{'wall':>10}{'CPU':>10}{'case / bare (wall, CPU)':>28}")
    med = {k: (statistics.median(wall[k]), statistics.median(cpu[k])) for k in wall}
    for k, label in (("case", "campaign case (run_case)"), ("bare", "bare fmpy loop, same signals"), ("one", "bare fmpy loop, one output")):
        w, c = med[k]
        ratio = "" if k == "case" else f"{med['case'][0] / w:14.2f}x {med['case'][1] / c:9.2f}x"
        print(f"  {label:<32}{w * 1e3:8.1f}ms{c * 1e3:8.1f}ms{ratio}")
    if a.profile:
        pr = cProfile.Profile()
        pr.enable()
        simulate.run_case(spec, data)
        pr.disable()
        buf = io.StringIO()
        pstats.Stats(pr, stream=buf).sort_stats("tottime").print_stats(14)
        print(buf.getvalue())
    return med


if __name__ == "__main__":
    main()
