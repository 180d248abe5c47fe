#!/usr/bin/env python3
"""End-to-end throughput of the packaged FMU through fmpy: simulated seconds per wall second.

    .venv/bin/python benches/throughput.py [--stop 12] [--interval 1e-3] [--repeat 3]

Runs the default 12 s manoeuvre for every controller, rigid and flexible, and, in the same run,
a baseline: TumblingTarget.fmu (closed-form, no dynamics) with the same output interval, which
measures what fmpy's master loop itself costs. Figures are reported as simulated s per wall s
(best of --repeat) and as the ratio to the baseline, since these machines are noisy.
"""

import argparse
import pathlib
import time

from fmpy import simulate_fmu

REPO = pathlib.Path(__file__).resolve().parents[1]
FMU = REPO / "target" / "fmu"


def best_time(path, repeat, **kw):
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        simulate_fmu(str(path), **kw)
        best = min(best, time.perf_counter() - t)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--stop", type=float, default=12.0)
    ap.add_argument("--interval", type=float, default=1e-3)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    kw = dict(stop_time=a.stop, output_interval=a.interval)
    base = best_time(FMU / "TumblingTarget.fmu", a.repeat, output=["grasp.position[1]"], **kw)
    print(f"baseline TumblingTarget: {a.stop / base:8.1f} simulated s per wall s")
    print(f"{'controller':<22}{'joints':<10}{'sim s / wall s':>16}{'cost vs baseline':>18}")
    for controller, name in [(0, "external torque"), (1, "Jacobian transpose"), (2, "inverse dynamics")]:
        for flexible in (False, True):
            wall = best_time(FMU / "FreeFloatingServicer.fmu", a.repeat, output=["error.position[1]"],
                             start_values={"controller": controller, "flexibleJoints": flexible}, **kw)
            print(f"{name:<22}{'flexible' if flexible else 'rigid':<10}{a.stop / wall:16.1f}{wall / base:17.2f}x")


if __name__ == "__main__":
    main()
