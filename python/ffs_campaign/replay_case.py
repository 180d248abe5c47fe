"""`ffs-campaign run CAMPAIGN.toml --replay CASE`: case CASE again, with its draw (the seed gives
the same inputs as the table's row), its time series recorded, as a 3D replay page (ffs.replay,
docs/replay.md) in OUT/replay_caseN.html."""

from __future__ import annotations

import math
import pathlib

from ffs import replay
from ffs.cosim import Fmu
from ffs.cosim import simulate as cosimulate

from .common import SERVICER, CampaignError
from .metrics import reduce, signal


def run(campaign, case: int, out: pathlib.Path) -> dict:
    """The page of case `case` (and its metrics from this run, beside the table's if there is
    one); returns `ffs.replay.write`'s description with `inputs` and `metrics` added."""
    if not 0 <= case < campaign.n_cases:
        raise CampaignError([f"--replay {case}: the campaign has cases 0 to {campaign.n_cases - 1}"])
    if SERVICER not in campaign.fmus:
        raise CampaignError([f"--replay: the campaign has no instance {SERVICER!r} to draw"])
    spec = campaign.case_spec(case)
    servicer = campaign.fmus[SERVICER].path
    record = replay.record_for(spec["record"], servicer, spec["connections"])
    fmus = {inst: Fmu.extract(campaign.fmus[inst].path) for inst in spec["start"]}
    try:
        times, traces = cosimulate(
            fmus, spec["stop_time"], spec["step"],
            start={inst: [(name, value) for name, _, value in sv] for inst, sv in spec["start"].items()},
            connections=spec["connections"], record=record, names={inst: f"{inst}-replay{case}" for inst in fmus},
        )
    finally:
        for f in fmus.values():
            f.close()
    named = {inst: (record[inst], arr) for inst, arr in traces.items()}
    metrics = {m["name"]: reduce(m, times, signal(m["kind"], m["refs"], named)) for m in spec["metrics"]}
    parameters = {name: value for name, _, value in spec["start"][SERVICER]}
    inputs = ", ".join(f"{k} = {v:.6g}" if isinstance(v, float) else f"{k} = {v}" for k, v in spec["inputs"].items())
    out.mkdir(parents=True, exist_ok=True)
    info = replay.write_traces(out / f"replay_case{case}.html", times, traces, record, servicer, spec["connections"],
                               parameters=parameters, title=f"{campaign.name}, case {case}: {inputs}")
    info.update(inputs=spec["inputs"], metrics={k: float(v) for k, v in metrics.items() if not math.isnan(v)})
    return info
