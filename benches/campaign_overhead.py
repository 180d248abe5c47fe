#!/usr/bin/env python3
"""What a campaign case costs against a bare fmpy loop over the same FMU, in the same run.

    .venv/bin/python benches/campaign_overhead.py [--campaign FILE] [--case 0] [--repeat 15] [--profile]
    .venv/bin/python benches/campaign_overhead.py --fmi3 [--repeat 15]   # FMI 3.0 beside FMI 2.0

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

--fmi3 runs the same case on the FMI 3.0 servicer (target/fmu/fmi3/, the same shared library)
beside the FMI 2.0 one, alternately in one run: the campaign case (ffs.cosim's master: fmi3DoStep,
fmi3GetFloat64 of whole arrays) and the bare loop of fmpy's FMU3Slave (getFloat64 of the arrays
holding the signals, their layout from ffs.variables), and reports each FMI 3.0 / FMI 2.0 speed
ratio (FMI 2.0 time / FMI 3.0 time: above 1 is FMI 3.0 faster). The table is also written to
benches/results/<UTC date>-fmi3-loop-<revision>.md.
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


def alternate(runs: dict, repeat: int):
    """Each of `runs` (name -> callable) once per round, `repeat` rounds: their wall and CPU times."""
    wall = {k: [] for k in runs}
    cpu = {k: [] for k in runs}
    for _ in range(repeat):
        for k, f in runs.items():
            t, c = time.perf_counter(), time.process_time()
            f()
            wall[k].append(time.perf_counter() - t)
            cpu[k].append(time.process_time() - c)
    return wall, cpu


def bare_loop3(s, ld, spec, signals):
    """The same loop on fmpy's FMU3Slave: the arrays holding the signals read whole each step."""
    from ffs.variables import Layout, Writer

    s.instantiate(loggingOn=False)
    w = Writer(s, ld.md)
    for name, _, value in spec["start"]["servicer"]:
        w.set(name, value)
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    lay = Layout.of([ld.elements[n] for n in signals])
    vrs, nv = lay.vrs, lay.n_values
    h = spec["step"]
    n = int(round(spec["stop_time"] / h))
    rows = [s.getFloat64(vrs, nValues=nv)]
    for k in range(n):
        s.doStep(k * h, h)
        rows.append(s.getFloat64(vrs, nValues=nv))
    s.terminate()
    s.fmi3FreeInstance(s.component)
    return rows


def fmi3_beside_fmi2(a, camp, spec):
    """--fmi3: the case and the bare loop on both versions, alternately; a results file."""
    import os
    import platform
    import subprocess

    from fmpy.fmi3 import FMU3Slave

    from ffs.fmus import fmu_dir
    from ffs_campaign import simulate
    from ffs_campaign.fmu import read_fmu_info

    path3 = fmu_dir() / "fmi3" / "FreeFloatingServicer.fmu"
    info3 = read_fmu_info(path3)
    assert info3.fmi == 3, path3
    spec3 = dict(spec, fmus={"servicer": dict(spec["fmus"]["servicer"], sha256=info3.sha256)})
    data = {"servicer": camp.fmus["servicer"].path.read_bytes()}
    data3 = {"servicer": path3.read_bytes()}
    for sp, d in ((spec, data), (spec3, data3)):
        row = simulate.run_case(sp, d)
        assert row["status"] == "ok", row
    r2, r3 = simulate.run_case(spec, data), simulate.run_case(spec3, data3)
    same = all(r2[m["name"]] == r3[m["name"]] for m in spec["metrics"])
    ld2 = simulate.loaded(spec["fmus"]["servicer"]["sha256"], data["servicer"])
    ld3 = simulate.loaded(spec3["fmus"]["servicer"]["sha256"], data3["servicer"])
    signals = spec["record"]["servicer"]
    s2 = bare_slave(ld2)
    s3 = FMU3Slave(guid=ld3.md.guid, unzipDirectory=ld3.dir, modelIdentifier=ld3.md.coSimulation.modelIdentifier, instanceName="bare")
    bare_loop(s2, ld2, spec, signals)
    bare_loop3(s3, ld3, spec, signals)
    runs = {
        "case2": lambda: simulate.run_case(spec, data), "case3": lambda: simulate.run_case(spec3, data3),
        "bare2": lambda: bare_loop(s2, ld2, spec, signals), "bare3": lambda: bare_loop3(s3, ld3, spec, signals),
    }
    load0 = os.getloadavg()
    wall, cpu = alternate(runs, a.repeat)
    load1 = os.getloadavg()
    med = {k: (statistics.median(wall[k]), statistics.median(cpu[k]), min(wall[k])) for k in runs}
    nsteps = int(round(spec["stop_time"] / spec["step"]))
    rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=REPO, capture_output=True, text=True).stdout.strip() or "unknown"
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=REPO, capture_output=True, text=True).stdout.strip()
    this = "worktree" if dirty else rev
    lines = [
        f"# FMI 3.0 beside FMI 2.0: the fmpy loops ({time.strftime('%Y-%m-%d', time.gmtime())}, {this})", "",
        f"`.venv/bin/python benches/campaign_overhead.py --fmi3 --repeat {a.repeat}` on {platform.node() or 'this machine'}, "
        f"nproc {os.cpu_count()}, load average {load0[0]:.2f} at the start, {load1[0]:.2f} at the end.",
        f"{camp.name} case {a.case}: {spec['stop_time']:g} s at a {spec['step']:g} s step ({nsteps} steps), "
        f"{len(signals)} recorded signals; medians of {a.repeat} alternating repeats. The same shared library: "
        f"metrics of the two cases {'bit-identical' if same else 'DIFFERENT'}.", "",
        "| loop | FMI 2.0 wall | FMI 3.0 wall | FMI 2.0 CPU | FMI 3.0 CPU | FMI 3.0 speed / FMI 2.0 (wall, CPU, fastest) |",
        "|---|---|---|---|---|---|",
    ]
    for k, label in (("case", "campaign case (ffs.cosim master)"), ("bare", "bare fmpy loop, same signals")):
        (w2, c2, f2), (w3, c3, f3) = med[k + "2"], med[k + "3"]
        lines.append(f"| {label} | {w2 * 1e3:.1f} ms | {w3 * 1e3:.1f} ms | {c2 * 1e3:.1f} ms | {c3 * 1e3:.1f} ms | "
                     f"{w2 / w3:.3f}, {c2 / c3:.3f}, {f2 / f3:.3f} |")
    text = "\n".join(lines) + "\n"
    print(text)
    out = REPO / "benches" / "results" / f"{time.strftime('%Y-%m-%d', time.gmtime())}-fmi3-loop-{this}.md"
    n = 2
    while out.exists():
        out = out.with_name(f"{time.strftime('%Y-%m-%d', time.gmtime())}-fmi3-loop-{this}-{n}.md")
        n += 1
    out.write_text(text)
    print(f"written to {out.relative_to(REPO)}")
    return med


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--campaign", default=str(REPO / "examples" / "campaigns" / "stiffness_dispersion.toml"))
    ap.add_argument("--case", type=int, default=0)
    ap.add_argument("--repeat", type=int, default=15)
    ap.add_argument("--profile", action="store_true")
    ap.add_argument("--fmi3", action="store_true", help="the FMI 3.0 servicer beside the FMI 2.0 one (ratio, results file)")
    a = ap.parse_args(argv)

    import ffs_campaign
    from ffs_campaign import simulate

    camp = ffs_campaign.load(a.campaign, runs=1)
    assert 0 <= a.case < camp.n_cases, f"--case: the first draw has cases 0..{camp.n_cases - 1}"
    spec = camp.case_spec(a.case)
    assert list(spec["fmus"]) == ["servicer"], "one-FMU campaigns only"
    if a.fmi3:
        return fmi3_beside_fmi2(a, camp, spec)
    data = {k: f.path.read_bytes() for k, f in camp.fmus.items()}
    signals = spec["record"]["servicer"]
    nsteps = int(round(spec["stop_time"] / spec["step"]))
    row = simulate.run_case(spec, data)  # warm-up: unzips the FMU, loads its library
    assert row["status"] == "ok", row
    ld = simulate.loaded(spec["fmus"]["servicer"]["sha256"], data["servicer"])
    one = [signals[0]]
    s = bare_slave(ld)
    bare_loop(s, ld, spec, signals)

    runs = dict(case=lambda: simulate.run_case(spec, data), bare=lambda: bare_loop(s, ld, spec, signals), one=lambda: bare_loop(s, ld, spec, one))
    wall, cpu = alternate(runs, a.repeat)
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
