"""The `ffs-campaign` command.

    ffs-campaign run CAMPAIGN.toml [--out DIR] [--scheduler ADDRESS] [--workers N] [--runs N]
                                   [--fresh] [--no-plots] [--quiet] [--fmu-dir DIR] [--replay CASE]
    ffs-campaign check CAMPAIGN.toml [--runs N] [--show N] [--fmu-dir DIR]

Exit status: 0 when every case finished (failed cases are results, not errors), 1 when the Dask
scheduler cannot be reached, 2 for an invalid campaign file, 3 when cases are left unfinished
(lost workers: run again to resume), 130 when interrupted (Ctrl-C or SIGTERM: run again to resume).
"""

from __future__ import annotations

import argparse
import pathlib
import sys

from . import engine, report
from .common import CampaignError
from .validate import load


def _parser():
    ap = argparse.ArgumentParser(prog="ffs-campaign", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run (or resume) a campaign")
    r.add_argument("campaign", help="campaign file (TOML)")
    r.add_argument("--out", help="output folder (default: out/campaigns/NAME)")
    r.add_argument("--scheduler", metavar="ADDRESS", help="address of an existing Dask scheduler (default: an embedded LocalCluster)")
    r.add_argument("--workers", type=int, help="LocalCluster worker processes, one thread each (default: one per core)")
    r.add_argument("--runs", type=int, help="number of random draws, overriding the file's `runs` (e.g. a short run)")
    r.add_argument("--fresh", action="store_true", help="discard the output folder's journal instead of resuming from it")
    r.add_argument("--no-plots", action="store_true", help="table and summary only")
    r.add_argument("--quiet", action="store_true", help="no progress bar")
    r.add_argument("--fmu-dir", help="folder of the packaged FMUs (default: target/fmu of the repository)")
    r.add_argument("--replay", type=int, metavar="CASE",
                   help="run case CASE again (its draw, from the seed), record its time series and write the 3D replay "
                        "OUT/replay_caseCASE.html instead of running the campaign")
    c = sub.add_parser("check", help="validate a campaign file and list its first cases")
    c.add_argument("campaign")
    c.add_argument("--runs", type=int)
    c.add_argument("--show", type=int, default=5, help="cases to print (default 5)")
    c.add_argument("--fmu-dir")
    return ap


def main(argv=None) -> int:
    a = _parser().parse_args(argv)
    try:
        campaign = load(a.campaign, runs=a.runs, fmu_dir=pathlib.Path(a.fmu_dir) if a.fmu_dir else None)
    except CampaignError as e:
        print(f"ffs-campaign: {e}", file=sys.stderr)
        return 2
    if a.command == "check":
        print(f"{campaign.name}: valid; {campaign.n_cases} cases, metrics {', '.join(m.name for m in campaign.metrics)}")
        for m in campaign.metrics:
            print(f"  {m.name}: {report.metric_definition(m)}")
        for i in range(min(a.show, campaign.n_cases)):
            print(f"  case {i}: {campaign.case_inputs(i)}")
        return 0
    if a.scheduler and a.workers:
        print("ffs-campaign: --workers is for the embedded LocalCluster; with --scheduler the cluster's workers are used", file=sys.stderr)
        return 2
    out = pathlib.Path(a.out) if a.out else pathlib.Path("out") / "campaigns" / campaign.name
    if a.replay is not None:
        from . import replay_case
        from ffs.replay import describe

        try:
            info = replay_case.run(campaign, a.replay, out)
        except CampaignError as e:
            print(f"ffs-campaign: {e}", file=sys.stderr)
            return 2
        print(f"{campaign.name}: case {a.replay} ({', '.join(f'{k} = {v:.6g}' for k, v in info['metrics'].items())}); "
              + describe(info), flush=True)
        return 0
    try:
        o = engine.run(campaign, out, scheduler=a.scheduler, workers=a.workers, progress=not a.quiet, fresh=a.fresh, plots=not a.no_plots)
    except CampaignError as e:
        print(f"ffs-campaign: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except (OSError, TimeoutError) as e:  # e.g. no Dask scheduler at that address
        where = f" (scheduler {a.scheduler})" if a.scheduler else ""
        print(f"ffs-campaign: {type(e).__name__}{where}: {e}", file=sys.stderr)
        return 1
    print(
        f"{campaign.name}: {o.ok} ok, {o.failed} failed of {o.total} cases"
        + (f", {o.missing} NOT FINISHED (run again to resume)" if o.missing else "")
        + (f"; {o.ran} run now in {o.seconds:.1f} s ({o.cases_per_minute:.1f} cases/min on {o.workers} workers)" if o.ran else "")
        + (f"; {o.resumed} resumed from the journal" if o.resumed else "")
        + f" -> {out / 'summary.md'}",
        flush=True,
    )
    return 0 if o.complete else 3


if __name__ == "__main__":
    sys.exit(main())
