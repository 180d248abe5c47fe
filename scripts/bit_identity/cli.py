"""The command line: the two FMU directories, the options, both sides run at once, the report."""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import pathlib
import sys
import time

from . import __doc__ as DOC
from .compare import compare_model_descriptions, model_description_signature, output_types, outputs_of, report
from .runner import run_side
from .scenarios import MODELS, SCENARIOS


def main(argv=None):
    ap = argparse.ArgumentParser(prog="bit_identity", description=DOC.split("\n\n")[0])
    ap.add_argument("base", help="FMU directory of the reference build")
    ap.add_argument("current", help="FMU directory of the build under test")
    ap.add_argument("--diffs", type=int, default=1, help="differences printed per failing scenario (default 1)")
    ap.add_argument("--only", nargs="*", default=None, help="run only these scenarios")
    ap.add_argument("--list", action="store_true", help="list the scenarios and exit")
    ap.add_argument("--strict", action="store_true", help="excuse none of the FIXED differences")
    ap.add_argument("--common", action="store_true",
                    help="a change that adds variables: record only the outputs both builds declare, and print the "
                         "modelDescription and serialized-state differences (and the scenarios the base cannot run) "
                         "without counting them")
    args = ap.parse_args(argv)
    if args.list:
        for sc in SCENARIOS:
            print(f"{sc.name:50s} {sc.model:22s} steps {len(sc.steps)}")
        return 0
    base_dir, cur_dir = pathlib.Path(args.base).resolve(), pathlib.Path(args.current).resolve()
    # The build under test has every model; an older base may lack one (its scenarios are skipped).
    for d, models in ((cur_dir, MODELS), (base_dir, MODELS[:1])):
        for m in models:
            if not (d / f"{m}.fmu").is_file():
                print(f"bit_identity: {d / (m + '.fmu')} does not exist", file=sys.stderr)
                return 2
    only = set(args.only) if args.only else None
    if only and only - {s.name for s in SCENARIOS}:
        print(f"bit_identity: unknown scenarios {sorted(only - {s.name for s in SCENARIOS})}", file=sys.stderr)
        return 2

    problems = compare_model_descriptions(base_dir, cur_dir)
    for p in problems:
        print(f"  DIFFERENT {p}" + (" (not counted: --common)" if args.common else ""))
    failed = bool(problems) and not args.common
    common = None
    if args.common:
        present = [m for m in MODELS if (base_dir / f"{m}.fmu").is_file()]
        names = {d: {m: {n for (n, _vr, _t) in outputs_of(model_description_signature(d / f"{m}.fmu")[0])}
                     for m in present} for d in (base_dir, cur_dir)}
        common = {m: names[base_dir][m] & names[cur_dir][m] for m in present}

    t0 = time.perf_counter()
    with cf.ProcessPoolExecutor(max_workers=2) as ex:
        fa = ex.submit(run_side, str(base_dir), only, common)
        fb = ex.submit(run_side, str(cur_dir), only, common)
        base, cur = fa.result(), fb.result()
    wall = time.perf_counter() - t0

    bad, total_values, total_excused = report(base, cur, output_types(cur_dir), args)
    failed |= bad
    print(f"compared {total_values} values in {wall:.1f} s (both sides at once): "
          f"{'DIFFERENCES FOUND' if failed else 'all bit-identical'}"
          + (f" but for {total_excused} values excused by FIXED (--strict to count them)" if total_excused else ""))
    return 1 if failed else 0
