"""Worker side: one case = one fmpy co-simulation of the packaged FMU(s), reduced to its metrics.

The FMUs arrive as bytes (scattered once to every worker by the client) with their SHA-256; each
worker process unzips each FMU once, into a folder kept for the life of the process, reads its
model description and loads its shared library once (`EXTRACTIONS` counts the unzips, for the
tests). Every case then makes fresh FMU instances (fmi2Instantiate … fmi2FreeInstance).

The master loop is the fixed-step Jacobi scheme of examples/mission_cosim.py: outputs at t_k are
read, connected inputs set, then every FMU steps t_k -> t_k+1; connected inputs are also set in
initialization mode, and the time points are kept as integer nanoseconds (as libcosim does). With
one FMU it is a plain fixed-step loop. A case fails, with the FMU's own message, when any FMI call
returns an error (a start value the FMU rejects, a diverging integration, ...); that is a result,
recorded in the table, not an exception of the campaign.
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

import numpy as np

EXTRACTIONS = 0
_CACHE: dict[str, "_Loaded"] = {}
_CACHE_LOCK = threading.Lock()
_TLS = threading.local()
_KEEP_ALIVE = []  # the ctypes callbacks handed to the FMUs


class CaseFailure(Exception):
    def __init__(self, message: str, t_end: float):
        super().__init__(message)
        self.t_end = t_end


class _Loaded:
    def __init__(self, directory: str):
        from fmpy import read_model_description

        self.dir = directory
        self.md = read_model_description(directory)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}


def _scratch_root() -> str:
    try:
        from distributed import get_worker

        base = get_worker().local_directory
    except Exception:  # not inside a Dask worker (a direct call, a test)
        base = None
    return tempfile.mkdtemp(prefix="ffs-campaign-fmu-", dir=base)


def loaded(sha256: str, data: bytes) -> _Loaded:
    """The FMU of this content, unzipped once per process."""
    global EXTRACTIONS
    with _CACHE_LOCK:
        if sha256 not in _CACHE:
            d = _scratch_root()
            atexit.register(shutil.rmtree, d, True)
            with zipfile.ZipFile(io.BytesIO(data)) as z:
                z.extractall(d)
            _CACHE[sha256] = _Loaded(d)
            EXTRACTIONS += 1
        return _CACHE[sha256]


def cache_info() -> dict:
    """Per-process facts for the tests: how many unzips, of which FMUs."""
    return dict(extractions=EXTRACTIONS, fmus=sorted(_CACHE), pid=os.getpid())


# ----------------------------------------------------------------------------- FMU messages


def _logger(env, name, status, category, message):
    buf = getattr(_TLS, "messages", None)
    if buf is not None and status >= 2:  # discard, error, fatal: the reasons of a failure
        text = message.decode(errors="replace") if isinstance(message, bytes) else str(message)
        buf.append(text)


def _callbacks():
    """This thread's callbacks, made the current target of fmpy's logger proxy.

    fmpy's native logger proxy keeps one process-wide pointer to the logger last given to
    addLoggerProxy, and every instance logs through it. Another fmpy user in the same worker (a
    `simulate_fmu` task) leaves it pointing at a logger that may be freed by now: re-register ours
    before every case."""
    from ctypes import byref

    from fmpy.logging import addLoggerProxy

    cb = getattr(_TLS, "callbacks", None)
    if cb is None:
        from fmpy.fmi1 import calloc, free
        from fmpy.fmi2 import (
            fmi2CallbackAllocateMemoryTYPE,
            fmi2CallbackFreeMemoryTYPE,
            fmi2CallbackFunctions,
            fmi2CallbackLoggerTYPE,
        )
        cb = fmi2CallbackFunctions()
        pylogger = fmi2CallbackLoggerTYPE(_logger)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        _KEEP_ALIVE.append((cb, pylogger))
        _TLS.callbacks = cb
        _TLS.pylogger = pylogger
    # addLoggerProxy takes cb.logger as the proxy's target and puts the proxy in its place (it
    # ignores a cb whose logger already is the proxy): hand it our Python logger each time.
    cb.logger = _TLS.pylogger
    addLoggerProxy(byref(cb))  # formats the FMU's "%s" messages in C, as a real importer does
    return cb


def _reason(exc: Exception) -> str:
    msgs = getattr(_TLS, "messages", [])
    if msgs:
        seen = []
        for m in msgs:
            if m not in seen:
                seen.append(m)
        return " | ".join(seen[-3:])
    return f"{type(exc).__name__}: {exc}"


# ----------------------------------------------------------------------------- one case


def _worker_name() -> str:
    try:
        from distributed import get_worker

        return str(get_worker().address)
    except Exception:
        return f"{socket.gethostname()}:{os.getpid()}"


def _slave(ld: _Loaded, FMU2Slave):
    """One fmpy FMU2Slave per FMU and thread: the shared library is loaded and its functions looked
    up once; every case still gets a fresh FMU instance (fmi2Instantiate … fmi2FreeInstance)."""
    slaves = getattr(_TLS, "slaves", None)
    if slaves is None:
        slaves = _TLS.slaves = {}
    if ld.dir not in slaves:
        slaves[ld.dir] = FMU2Slave(
            guid=ld.md.guid, unzipDirectory=ld.dir, modelIdentifier=ld.md.coSimulation.modelIdentifier, instanceName="ffs-campaign",
        )
    return slaves[ld.dir]


def simulate(spec: dict, fmus: dict[str, _Loaded]):
    """Run the case's co-simulation. Returns (times, {inst: (names, array)}), or raises CaseFailure."""
    from fmpy.fmi2 import FMU2Slave

    _TLS.messages = []
    cb = _callbacks()
    step_ns = int(round(spec["step"] * 1e9))
    nsteps = int(round(spec["stop_time"] / spec["step"]))
    times = np.array([k * step_ns / 1e9 for k in range(nsteps + 1)])
    slaves: dict[str, FMU2Slave] = {}
    t_now = 0.0

    def call(what, fn, *args, **kw):
        _TLS.messages = []
        try:
            return fn(*args, **kw)
        except Exception as e:
            reason = _reason(e)
            func = what.rsplit(": ", 1)[-1]
            if func.startswith("fmi2") and reason.startswith(func + ":"):
                what = what.rsplit(": ", 1)[0]  # the FMU's message names the function already
            raise CaseFailure(f"{what}: {reason}", t_now) from None

    try:
        for inst, ld in fmus.items():
            s = _slave(ld, FMU2Slave)
            s.instanceName = f"{inst}-case{spec['case']}"
            call(f"{inst}: fmi2Instantiate", s.instantiate, callbacks=cb, loggingOn=False)
            slaves[inst] = s
            call(f"{inst}: fmi2SetupExperiment", s.setupExperiment, startTime=0.0)
            for name, typ, value in spec["start"][inst]:
                setter = {"Real": s.setReal, "Integer": s.setInteger, "Enumeration": s.setInteger, "Boolean": s.setBoolean, "String": s.setString}[typ]
                call(f"{inst}: setting {name} = {value!r}", setter, [ld.vr[name]], [value])
        links = [(fmus[a].vr[av], a, fmus[b].vr[bv], b) for a, av, b, bv in spec["connections"]]
        by_src: dict[str, list[int]] = {}
        by_dst: dict[str, tuple[list[int], list[int]]] = {}
        for j, (avr, a, bvr, b) in enumerate(links):
            by_src.setdefault(a, []).append(j)
            by_dst.setdefault(b, ([], []))
            by_dst[b][0].append(bvr)
            by_dst[b][1].append(j)

        def transfer():
            if not links:
                return
            vals = [0.0] * len(links)
            for a, idx in by_src.items():
                got = call(f"{a}: fmi2GetReal", slaves[a].getReal, [links[j][0] for j in idx])
                for j, v in zip(idx, got):
                    vals[j] = v
            for b, (vrs, idx) in by_dst.items():
                call(f"{b}: fmi2SetReal (connected inputs)", slaves[b].setReal, vrs, [vals[j] for j in idx])

        for inst, s in slaves.items():
            call(f"{inst}: fmi2EnterInitializationMode", s.enterInitializationMode)
        transfer()
        for inst, s in slaves.items():
            call(f"{inst}: fmi2ExitInitializationMode", s.exitInitializationMode)

        record = {inst: [fmus[inst].vr[n] for n in names] for inst, names in spec["record"].items() if names}
        traces = {inst: np.empty((nsteps + 1, len(vrs))) for inst, vrs in record.items()}

        def sample(k):
            for inst, vrs in record.items():
                traces[inst][k] = call(f"{inst}: fmi2GetReal", slaves[inst].getReal, vrs)

        sample(0)
        for k in range(nsteps):
            transfer()
            t_now = times[k]
            for inst, s in slaves.items():
                call(f"t = {times[k]:.6g} s, {inst}", s.doStep, currentCommunicationPoint=times[k], communicationStepSize=times[k + 1] - times[k])
            t_now = times[k + 1]
            sample(k + 1)
        for inst, s in slaves.items():
            call(f"{inst}: fmi2Terminate", s.terminate)
        return times, {inst: (spec["record"][inst], traces[inst]) for inst in traces}
    finally:
        for s in slaves.values():
            try:
                s.fmi2FreeInstance(s.component)  # the library stays loaded for the next case
            except Exception:
                pass
        _TLS.messages = None


def signal(kind: str, refs, traces) -> np.ndarray:
    def cols(operand):
        out = []
        for inst, var in operand:
            names, arr = traces[inst]
            out.append(arr[:, names.index(var)])
        return np.stack(out, axis=1)

    if kind == "scalar":
        return cols(refs[0])[:, 0]
    if kind == "norm":
        return np.linalg.norm(cols(refs[0]), axis=1)
    if kind == "norm-diff":
        return np.linalg.norm(cols(refs[0]) - cols(refs[1]), axis=1)
    if kind == "angle":  # rotation angle of q1⁻¹ ⊗ q2 (scalar-first), hemisphere-safe, accurate near 0
        q1, q2 = cols(refs[0]), cols(refs[1])
        q1 = q1 / np.linalg.norm(q1, axis=1, keepdims=True)
        q2 = q2 / np.linalg.norm(q2, axis=1, keepdims=True)
        w1, v1, w2, v2 = q1[:, :1], q1[:, 1:], q2[:, :1], q2[:, 1:]
        w = (w1 * w2 + np.sum(v1 * v2, axis=1, keepdims=True))[:, 0]
        v = w1 * v2 - w2 * v1 - np.cross(v1, v2)
        return 2.0 * np.arctan2(np.linalg.norm(v, axis=1), np.abs(w))
    raise ValueError(kind)


WINDOW_EPS = 1e-9


def reduce(m: dict, times: np.ndarray, x: np.ndarray) -> float:
    sel = (times >= m["t0"] - WINDOW_EPS) & (times <= m["t1"] + WINDOW_EPS)
    t, x = times[sel], x[sel]
    if len(x) == 0:
        return math.nan
    r = m["reduce"]
    if r == "max":
        v = np.max(x)
    elif r == "min":
        v = np.min(x)
    elif r == "max-abs":
        v = np.max(np.abs(x))
    elif r == "final":
        v = x[-1]
    elif r == "mean":
        v = np.mean(x)
    elif r == "rms":
        v = np.sqrt(np.mean(x * x))
    elif r == "crossing":
        d = x - m["threshold"]
        up = (d[:-1] < 0) & (d[1:] >= 0)
        down = (d[:-1] > 0) & (d[1:] <= 0)
        hit = {"up": up, "down": down, "any": up | down}[m["direction"]]
        ks = np.nonzero(hit)[0]
        if len(ks) == 0:
            return math.nan  # never crossed inside the window
        k = ks[0] if m["occurrence"] == "first" else ks[-1]
        frac = (m["threshold"] - x[k]) / (x[k + 1] - x[k]) if x[k + 1] != x[k] else 1.0
        return float((t[k] + frac * (t[k + 1] - t[k])))  # time: not scaled
    else:
        raise ValueError(r)
    return float(v) * m["scale"]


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
