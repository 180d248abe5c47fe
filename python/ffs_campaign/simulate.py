"""Worker side: one case = one co-simulation of the packaged FMU(s) by `ffs.cosim`, reduced to its
metrics.

The FMUs arrive as bytes (scattered once to every worker by the client) with their SHA-256; each
worker process unzips each FMU once, into a folder kept for the life of the process, reads its
model description and loads its shared library once per thread (`EXTRACTIONS` counts the unzips,
for the tests). Every case then makes fresh FMU instances (fmi2Instantiate … fmi2FreeInstance).

The master is the fixed-step Jacobi scheme of `ffs.cosim.simulate` (also that of
examples/mission_cosim.py): with one FMU a plain fixed-step loop. A case fails, with the FMU's own
message, when any FMI call returns an error (a start value the FMU rejects, a diverging
integration, ...); that is a result, recorded in the table, not an exception of the campaign.
"""

from __future__ import annotations

import atexit
import io
import math
import os
import shutil
import socket
import tempfile
import threading
import time
import zipfile

from ffs.cosim import CosimError, Fmu
from ffs.cosim import simulate as cosimulate

from .metrics import reduce, signal

EXTRACTIONS = 0
_CACHE: dict[str, Fmu] = {}
_CACHE_LOCK = threading.Lock()
CaseFailure = CosimError  # a failed FMI call: its message and the time reached (`t_end`)


def _scratch_root() -> str:
    try:
        from distributed import get_worker

        base = get_worker().local_directory
    except Exception:  # not inside a Dask worker (a direct call, a test)
        base = None
    return tempfile.mkdtemp(prefix="ffs-campaign-fmu-", dir=base)


def loaded(sha256: str, data: bytes) -> Fmu:
    """The FMU of this content, unzipped once per process."""
    global EXTRACTIONS
    with _CACHE_LOCK:
        if sha256 not in _CACHE:
            d = _scratch_root()
            atexit.register(shutil.rmtree, d, True)
            with zipfile.ZipFile(io.BytesIO(data)) as z:
                z.extractall(d)
            _CACHE[sha256] = Fmu(d)
            EXTRACTIONS += 1
        return _CACHE[sha256]


def cache_info() -> dict:
    """Per-process facts for the tests: how many unzips, of which FMUs."""
    return dict(extractions=EXTRACTIONS, fmus=sorted(_CACHE), pid=os.getpid())


def _worker_name() -> str:
    try:
        from distributed import get_worker

        return str(get_worker().address)
    except Exception:
        return f"{socket.gethostname()}:{os.getpid()}"


def simulate(spec: dict, fmus: dict[str, Fmu]):
    """Run the case's co-simulation. Returns (times, {inst: (names, array)}), or raises CaseFailure."""
    times, traces = cosimulate(
        fmus, spec["stop_time"], spec["step"],
        start={inst: [(name, value) for name, _, value in sv] for inst, sv in spec["start"].items()},
        connections=spec["connections"], record=spec["record"],
        names={inst: f"{inst}-case{spec['case']}" for inst in fmus},
    )
    return times, {inst: (spec["record"][inst], arr) for inst, arr in traces.items()}


def run_case(spec: dict, fmu_data: dict, topic: str | None = None) -> dict:
    """One case -> one row of the table. Never raises for a failing case."""
    t0 = time.perf_counter()
    if topic:
        try:
            from distributed import get_worker

            get_worker().log_event(topic, {"start": spec["case"]})
        except Exception:
            pass
    row = dict(case=spec["case"])
    row.update(spec["inputs"])
    for m in spec["metrics"]:
        row[m["name"]] = math.nan
    status, error, t_end = "ok", "", spec["stop_time"]
    try:
        fmus = {inst: loaded(spec["fmus"][inst]["sha256"], fmu_data[inst]) for inst in spec["start"]}
        times, traces = simulate(spec, fmus)
        for m in spec["metrics"]:
            row[m["name"]] = reduce(m, times, signal(m["kind"], m["refs"], traces))
    except CaseFailure as e:
        status, error, t_end = "failed", str(e), e.t_end
    except Exception as e:  # a bug or a broken FMU file: still a result of this case
        status, error, t_end = "failed", f"{type(e).__name__}: {e}", math.nan
    row.update(status=status, error=error, t_end=float(t_end), wall_time_s=time.perf_counter() - t0, worker=_worker_name())
    return row
