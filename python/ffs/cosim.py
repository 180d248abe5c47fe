"""A fixed-step co-simulation master over fmpy FMU2Slave and FMU3Slave instances.

    from ffs.cosim import Fmu, simulate
    fmus = {"target": Fmu.extract("target/fmu/TumblingTarget.fmu"),
            "servicer": Fmu.extract("target/fmu/FreeFloatingServicer.fmu")}
    times, traces = simulate(
        fmus, stop=12.0, step=0.01,
        start={"servicer": {"trajectory": 0}, "target": {"tumble.rate": 0.0349}},
        connections=[("target", "grasp.position[1]", "servicer", "target.position[1]"), ...],
        record={"servicer": ["error.position[1]", "tau[1]"]},
    )
    traces["servicer"]  # (N + 1, 2) array: the recorded outputs at t_0 … t_N

The scheme is libcosim's fixed-step algorithm (Jacobi): the connected outputs at t_k are read,
the inputs set, then every FMU steps t_k → t_k+1; the connected inputs are also set in
initialization mode. Time points are integer nanoseconds, t_k = k·ns / 1e9, and each step is
passed as t_k+1 − t_k, so that this master and libcosim hand bit-identical values to the FMUs.

The loop itself calls the FMI functions of the shared library directly (ctypes, with preallocated
value-reference and value arrays): one fmi2DoStep per FMU and step, one fmi2GetReal per source FMU
for the connections and one per recorded FMU, written straight into the rows of the result arrays,
one fmi2SetReal per destination. Instantiation and start values go through fmpy's FMU2Slave. Every
FMI status above fmi2Warning raises `CosimError` with the FMU's own messages and the time reached.

FMI 3.0 FMUs (fmiVersion 3.0 in their modelDescription.xml) run in the same loop, mixed with FMI
2.0 ones if need be, under the same FMI 2.0 names: `q[2]` is element 2 of the FMI 3.0 array `q`
(`ffs.variables` resolves every name to (value reference, index, type) for both versions). Their
calls are fmi3DoStep, fmi3GetFloat64 and fmi3SetFloat64 of whole arrays, each array once per call
(read in place when the names cover whole arrays in order; a record's columns are taken once at
the end, a connection's values gathered per step), enumerations set with setInt64; an input
array only partly connected keeps its other elements as they stand after initialization.
"""

from __future__ import annotations

import ctypes
import pathlib
import shutil
import tempfile
import threading
from ctypes import byref, c_bool, c_double, c_int, c_size_t, c_uint, c_void_p

import numpy as np

from .variables import Layout, Writer, fmi_major, scalars

_TLS = threading.local()
_KEEP_ALIVE = []  # ctypes callbacks handed to FMUs must outlive every instance


class CosimError(Exception):
    """An FMI call failed: `str(e)` says which (and the FMU's messages), `t_end` the time reached."""

    def __init__(self, message: str, t_end: float):
        super().__init__(message)
        self.t_end = t_end


class Fmu:
    """An unzipped FMU: its folder, model description and value references. The shared library is
    loaded once per thread (`slave()`); every run makes a fresh instance of it."""

    def __init__(self, directory, md=None, cleanup: bool = False):
        from fmpy import read_model_description

        self.dir = str(directory)
        self.md = md or read_model_description(self.dir)
        self.major = fmi_major(self.md)  # 2 or 3, from the modelDescription's fmiVersion
        self.elements = scalars(self.md)  # FMI 2.0 names, for both versions (ffs.variables)
        self.vr = {n: e.vr for n, e in self.elements.items()}
        self.types = {n: e.type for n, e in self.elements.items()}
        self._cleanup = cleanup
        self._slaves = threading.local()

    @classmethod
    def extract(cls, fmu, directory=None) -> "Fmu":
        """Unzip `fmu` into `directory` (default: a new temporary folder, removed by close())."""
        from fmpy import extract

        fmu = pathlib.Path(fmu)
        d = directory or tempfile.mkdtemp(prefix=f"{fmu.stem}-")
        extract(str(fmu), d)
        ex = cls(d, cleanup=directory is None)
        ex.fmu = fmu
        return ex

    def slave(self):
        """This thread's FMU2Slave / FMU3Slave of the FMU (library loaded and functions looked up once)."""
        s = getattr(self._slaves, "slave", None)
        if s is None:
            if self.major >= 3:
                from fmpy.fmi3 import FMU3Slave as Slave
            else:
                from fmpy.fmi2 import FMU2Slave as Slave

            s = self._slaves.slave = Slave(
                guid=self.md.guid, unzipDirectory=self.dir, modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="ffs",
            )
            s.raw = _raw_functions(s.dll, self.major)
        return s

    def close(self):
        """Unload this thread's copy of the library and remove a temporary folder."""
        s = getattr(self._slaves, "slave", None)
        if s is not None:
            self._slaves.slave = None
            s.freeLibrary()
        if self._cleanup:
            shutil.rmtree(self.dir, ignore_errors=True)


def _raw_functions(dll, major: int = 2):
    """The FMI functions of the loop, with pointer arguments taken as plain addresses, under
    version-neutral keys: DoStep, Get and Set (of Real / Float64 values). FMI 3.0's get and set
    take nValues after the values, its DoStep four pointers to its out-arguments."""
    if major >= 3:
        table = (("DoStep", "fmi3DoStep", None),
                 ("Get", "fmi3GetFloat64", [c_void_p, c_void_p, c_size_t, c_void_p, c_size_t]),
                 ("Set", "fmi3SetFloat64", [c_void_p, c_void_p, c_size_t, c_void_p, c_size_t]))
    else:
        table = (("DoStep", "fmi2DoStep", None),
                 ("Get", "fmi2GetReal", [c_void_p, c_void_p, c_size_t, c_void_p]),
                 ("Set", "fmi2SetReal", [c_void_p, c_void_p, c_size_t, c_void_p]))
    out = {}
    for key, name, args in table:
        f = dll[name]  # a new function object: fmpy's own (typed) one is left as it is
        f.argtypes, f.restype = args, c_int
        out[key] = f
        out[name] = f
    # The loop's read, called like DoStep with ctypes objects (no per-call conversion).
    out["GetEach"] = dll[table[1][1]]
    out["GetEach"].argtypes, out["GetEach"].restype = None, c_int
    return out


class _Api:
    """What differs between the versions in the master: function names (in messages), the
    instantiation, initialization, the step call and freeing. Everything else is shared."""

    def __init__(self, major: int):
        self.major = major
        p = f"fmi{major}"
        self.get, self.set, self.step = (f"{p}GetFloat64", f"{p}SetFloat64", f"{p}DoStep") if major >= 3 else (
            f"{p}GetReal", f"{p}SetReal", f"{p}DoStep")
        self.instantiate = f"{p}InstantiateCoSimulation" if major >= 3 else f"{p}Instantiate"
        self.prefix = p
        # DoStep is called without argtypes, with its arguments as ctypes objects made once (the
        # times as c_double): no per-call conversion, whose cost grows with FMI 3.0's arity.
        if major >= 3:  # out-arguments of fmi3DoStep, read by no one (the status says it all)
            self._out = (ctypes.c_bool(), ctypes.c_bool(), ctypes.c_bool(), c_double())
            self.step_tail = (ctypes.c_bool(True),) + tuple(c_void_p(ctypes.addressof(x)) for x in self._out)
        else:
            self.step_tail = (c_int(1),)  # noSetFMUStatePriorToCurrentCommunicationPoint

    def values_tail(self, n_values: int) -> tuple:
        return (n_values,) if self.major >= 3 else ()

    def start(self, call, inst, s, cb):
        """Instantiate (the FMU's messages to this module's logger) and, for FMI 2.0, set up the experiment."""
        if self.major >= 3:
            name = s.instanceName.encode()
            call(f"{inst}: {self.instantiate}", s.instantiate, loggingOn=False,
                 logMessage=lambda env, status, category, message: _logger(env, name, status, category, message))
        else:
            call(f"{inst}: {self.instantiate}", s.instantiate, callbacks=cb, loggingOn=False)
            call(f"{inst}: fmi2SetupExperiment", s.setupExperiment, startTime=0.0)

    def enter_initialization(self, call, inst, s):
        kw = {"startTime": 0.0} if self.major >= 3 else {}
        call(f"{inst}: {self.prefix}EnterInitializationMode", s.enterInitializationMode, **kw)

    def free(self, s):
        getattr(s, f"{self.prefix}FreeInstance")(s.component)  # the library stays loaded for the next run


# ----------------------------------------------------------------------------- FMU messages


def _logger(env, name, status, category, message):
    """Keeps the reasons of a failure (discard, error, fatal) for CosimError; prints warnings and
    errors when the run asked for it."""
    if status >= 2:
        buf = getattr(_TLS, "messages", None)
        if buf is not None:
            buf.append(message.decode(errors="replace") if isinstance(message, bytes) else str(message))
    if status >= 1 and getattr(_TLS, "echo", False):
        text = message.decode(errors="replace") if isinstance(message, bytes) else str(message)
        print(f"[{name.decode() if isinstance(name, bytes) else name}] {text}")


def callbacks():
    """This thread's fmi2CallbackFunctions, made the current target of fmpy's logger proxy.

    fmpy's native logger proxy keeps one process-wide pointer to the logger last given to
    addLoggerProxy, and every instance logs through it; another fmpy user in the process (a
    `simulate_fmu` call) leaves it pointing at a logger that may be freed by now. So it is
    registered again before every run."""
    from fmpy.logging import addLoggerProxy

    cb = getattr(_TLS, "callbacks", None)
    if cb is None:
        from fmpy.fmi1 import calloc, free
        from fmpy.fmi2 import fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE

        cb = fmi2CallbackFunctions()
        pylogger = fmi2CallbackLoggerTYPE(_logger)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        _KEEP_ALIVE.append((cb, pylogger))
        _TLS.callbacks, _TLS.pylogger = cb, pylogger
    # addLoggerProxy takes cb.logger as the proxy's target and puts the proxy in its place
    cb.logger = _TLS.pylogger
    addLoggerProxy(byref(cb))  # formats the FMU's "%s" messages in C, as a real importer does
    return cb


def _reason(exc: Exception) -> str:
    msgs = getattr(_TLS, "messages", None) or []
    if msgs:
        seen = []
        for m in msgs:
            if m not in seen:
                seen.append(m)
        return " | ".join(seen[-3:])
    return f"{type(exc).__name__}: {exc}"


def _failure(what: str, exc: Exception, t: float) -> CosimError:
    reason = _reason(exc)
    func = what.rsplit(": ", 1)[-1]
    if func.startswith(("fmi2", "fmi3")) and reason.startswith(func + ":"):
        what = what.rsplit(": ", 1)[0]  # the FMU's message names the function already
    return CosimError(f"{what}: {reason}", t)


def _check(status: int, function: str):
    if status > 1:
        raise _status(function, status)


def _status(function: str, status: int) -> Exception:
    from fmpy.fmi1 import FMICallException

    return FMICallException(function=function, status=status)


# ----------------------------------------------------------------------------- the master


def time_points(stop: float, step: float) -> np.ndarray:
    """t_k = k·ns / 1e9 for k = 0 … N, ns the step in integer nanoseconds (libcosim's arithmetic)."""
    ns = int(round(step * 1e9))
    n = int(round(stop / step))
    return (np.arange(n + 1, dtype=np.int64) * ns) / 1e9


class _Block:
    """Real elements of one instance (FMI 2.0 names), read or written with one FMI call: the
    value references and value count of their `Layout` (an FMI 3.0 array whole), and `gather`,
    where each element is in the call's values (None: the call's values are the elements)."""

    def __init__(self, fmu, names, api, buf=None):
        lay = Layout.of([fmu.elements[n] for n in names])
        self.n = len(names)
        self.nvr, self.n_values = len(lay.vrs), lay.n_values
        self.vrs = (c_uint * max(1, self.nvr))(*lay.vrs)
        self.vr_addr = ctypes.addressof(self.vrs)
        self.gather = None if lay.gather is None else np.array(lay.gather, dtype=np.intp)
        self.tail = api.values_tail(self.n_values)
        self.buf = buf if buf is not None and self.gather is None else np.empty(self.n_values)


def event_steps(events, times) -> dict:
    """{k: [(instance, name, value)]}: each event (time, instance, name, value) at the first
    communication point t_k at or after its time (half a nanosecond of slack)."""
    at = {}
    for time, inst, name, value in events or ():
        k = int(np.searchsorted(times, time - 5e-10))
        if k < len(times) - 1:
            at.setdefault(k, []).append((inst, name, value))
    return at


def simulate(fmus: dict, stop: float, step: float, start=None, connections=(), record=None, names=None, echo=False,
             events=()):
    """Run the system once. Returns (times, {instance: array (N + 1, len(record[instance]))}).

    fmus: {instance: Fmu} (FMI 2.0 or 3.0), stepped in this order; start: {instance: {name: value}
    or [(name, value)]}, set one by one in that order after fmi2SetupExperiment / fmi3Instantiate
    (types from the model description; an element of an FMI 3.0 array sets the array whole); connections: [(source instance, output, destination instance, input)], Real;
    record: {instance: [Real variable names]}; names: {instance: FMI instance name} (default:
    the instance's key); echo: print the FMUs' warnings and errors; events: [(time, instance,
    input, value)] set at the first communication point t_k >= time, after the connections and
    before the step from t_k (what libcosim's override manipulator does). Raises CosimError."""
    start = start or {}
    record = {k: v for k, v in (record or {}).items() if v}
    names = names or {}
    times = time_points(stop, step)
    tl = times.tolist()
    nsteps = len(tl) - 1
    _TLS.messages = msgs = []
    _TLS.echo = echo
    cb = callbacks() if any(f.major < 3 for f in fmus.values()) else None
    apis = {inst: _Api(f.major) for inst, f in fmus.items()}
    slaves, writers = {}, {}
    t_now = 0.0

    def call(what, fn, *args, **kw):
        msgs.clear()
        try:
            return fn(*args, **kw)
        except Exception as e:
            raise _failure(what, e, t_now) from None

    try:
        for inst, f in fmus.items():
            s = f.slave()
            s.instanceName = names.get(inst, inst)
            apis[inst].start(call, inst, s, cb)
            slaves[inst] = s
            w = writers[inst] = Writer(s, f.md)
            sv = start.get(inst, {})
            for name, value in (sv.items() if isinstance(sv, dict) else sv):
                call(f"{inst}: setting {name} = {value!r}", w.set, name, value)

        # connections: one value buffer, grouped by destination (in the order of first appearance)
        dst_order = list(dict.fromkeys(b for _, _, b, _ in connections))
        links = sorted(connections, key=lambda c: dst_order.index(c[2]))  # stable: link order kept per destination
        values = np.empty(len(links))
        sets, pos = [], 0  # (function, component, block, slice of `values` to scatter or None, instance)
        for b in dst_order:
            mine = [c for c in links if c[2] == b]
            blk = _Block(fmus[b], [c[3] for c in mine], apis[b], values[pos:pos + len(mine)])
            sets.append((slaves[b].raw["Set"], slaves[b].component, blk, None if blk.gather is None else slice(pos, pos + len(mine)), b))
            pos += len(mine)
        gets = []  # (function, component, block, positions in `values` or None when read in place, instance)
        for a in dict.fromkeys(c[0] for c in connections):
            idx = [j for j, c in enumerate(links) if c[0] == a]
            contiguous = idx == list(range(idx[0], idx[0] + len(idx)))
            blk = _Block(fmus[a], [links[j][1] for j in idx], apis[a], values[idx[0]:idx[0] + len(idx)] if contiguous else None)
            in_place = contiguous and blk.gather is None
            gets.append((slaves[a].raw["Get"], slaves[a].component, blk, None if in_place else np.array(idx), a))
        for _, _, blk, *_ in gets + sets:
            blk.addr = blk.buf.ctypes.data

        def transfer():
            for get, comp, blk, idx, a in gets:
                if msgs:
                    msgs.clear()
                st = get(comp, blk.vr_addr, blk.nvr, blk.addr, *blk.tail)
                if st > 1:
                    raise _failure(f"{a}: {apis[a].get}", _status(apis[a].get, st), t_now)
                if idx is not None:
                    values[idx] = blk.buf if blk.gather is None else blk.buf[blk.gather]
            for set_, comp, blk, part, b in sets:
                if msgs:
                    msgs.clear()
                if part is not None:
                    blk.buf[blk.gather] = values[part]
                st = set_(comp, blk.vr_addr, blk.nvr, blk.addr, *blk.tail)
                if st > 1:
                    raise _failure(f"{b}: {apis[b].set} (connected inputs)", _status(apis[b].set, st), t_now)

        for inst, s in slaves.items():
            apis[inst].enter_initialization(call, inst, s)
            writers[inst].live = True
        for _, comp, blk, part, b in sets:  # an FMI 3.0 array partly connected: the rest as it stands
            if part is not None:
                call(f"{b}: {apis[b].get} (connected inputs)", lambda: _check(
                    slaves[b].raw["Get"](comp, blk.vr_addr, blk.nvr, blk.addr, *blk.tail), apis[b].get))
        transfer()
        for inst, s in slaves.items():
            call(f"{inst}: {apis[inst].prefix}ExitInitializationMode", s.exitInitializationMode)

        traces, reads = {}, []  # reads: (function, component, address of the vrs, nvr, tail, address of row 0, row stride, instance)
        for inst, vs in record.items():
            blk = _Block(fmus[inst], vs, apis[inst])
            arr = np.empty((nsteps + 1, blk.n_values))  # the whole FMI 3.0 arrays, the elements taken at the end
            traces[inst] = (arr, blk)
            reads.append((slaves[inst].raw["GetEach"], c_void_p(slaves[inst].component), c_void_p(blk.vr_addr),
                          c_size_t(blk.nvr), tuple(c_size_t(n) for n in blk.tail), arr.ctypes.data, arr.strides[0], inst))
        steps = [(s.raw["DoStep"], c_void_p(s.component), apis[inst].step_tail, inst) for inst, s in slaves.items()]

        def sample(k):
            for get, comp, vrs, n, tail, base, stride, inst in reads:
                if msgs:
                    msgs.clear()
                st = get(comp, vrs, n, c_void_p(base + k * stride), *tail)
                if st > 1:
                    raise _failure(f"{inst}: {apis[inst].get}", _status(apis[inst].get, st), t_now)

        at = event_steps(events, times)
        sample(0)
        for k in range(nsteps):
            if gets:
                transfer()
            for inst, name, value in at.get(k, ()):
                call(f"{inst}: setting {name} = {value!r} at t = {tl[k]:g} s", writers[inst].set, name, value)
            t, h = tl[k], tl[k + 1] - tl[k]
            t_now = t
            for do, comp, tail, inst in steps:
                if msgs:
                    msgs.clear()
                st = do(comp, c_double(t), c_double(h), *tail)
                if st > 1:
                    raise _failure(f"t = {t:.6g} s, {inst}", _status(apis[inst].step, st), t)
            t_now = tl[k + 1]
            sample(k + 1)
        for inst, s in slaves.items():
            call(f"{inst}: {apis[inst].prefix}Terminate", s.terminate)
        return times, {inst: arr if blk.gather is None else arr[:, blk.gather] for inst, (arr, blk) in traces.items()}
    finally:
        for inst, s in slaves.items():
            try:
                apis[inst].free(s)
            except Exception:
                pass
        _TLS.messages = None
        _TLS.echo = False
