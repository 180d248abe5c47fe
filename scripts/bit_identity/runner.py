"""One side of the comparison: one build's FMUs run through every scenario in this process,
recording the bit patterns of every output at every communication point (docs/bit_identity.md,
*What is compared*)."""

from __future__ import annotations

import os
import pathlib
import re
import shutil
import tempfile
import time

import numpy as np

from .scenarios import MODELS, SCENARIOS, Facility, Scenario

REPO = pathlib.Path(__file__).resolve().parents[2]


class Unavailable(Exception):
    """The build lacks an FMU or a variable the scenario uses (an older revision): with --common
    the scenario is reported and not counted."""


def reader(outs):
    """(column names, read(slave) -> uint64 bit patterns) of the outputs `outs`: the Reals, then
    the Integers, then the Booleans, each in declaration order."""
    real_vr = [x.valueReference for x in outs if x.type == "Real"]
    int_vr = [x.valueReference for x in outs if x.type in ("Integer", "Enumeration")]
    bool_vr = [x.valueReference for x in outs if x.type == "Boolean"]
    order = ([x.name for x in outs if x.type == "Real"] + [x.name for x in outs if x.type in ("Integer", "Enumeration")]
             + [x.name for x in outs if x.type == "Boolean"])

    def read(s):
        r = np.array(s.getReal(real_vr), dtype=np.float64).view(np.uint64) if real_vr else np.empty(0, np.uint64)
        i = np.array(s.getInteger(int_vr), dtype=np.int64).view(np.uint64) if int_vr else np.empty(0, np.uint64)
        b = np.array([1 if x else 0 for x in s.getBoolean(bool_vr)], dtype=np.uint64) if bool_vr else np.empty(0, np.uint64)
        return np.concatenate([r, i, b])
    return order, read


def joint_count(md) -> int:
    """n, the number of joints of a servicer: its q[k] outputs."""
    return sum(1 for x in md.modelVariables if x.causality == "output" and re.fullmatch(r"q\[\d+\]", x.name))


class Side:
    """One build's FMUs, extracted once; runs scenarios in this process."""

    def __init__(self, fmu_dir: pathlib.Path, work: pathlib.Path, outputs=None):
        from fmpy import extract, read_model_description
        from fmpy.fmi1 import calloc, free
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                               fmi2CallbackLoggerTYPE)

        # {model: output names} to record (--common: those both builds declare), or all.
        self.only_outputs = outputs
        # The models' log messages (e.g. the shipped URDF's link-4 warning) are not compared; an
        # error still shows as the exception of the failing call. Kept alive with the side.
        self.messages = []
        self._logger = fmi2CallbackLoggerTYPE(lambda env, name, status, cat, msg: self.messages.append((status, msg)))
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = self._logger
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        self.models = {}
        for m in MODELS:
            fmu = fmu_dir / f"{m}.fmu"
            if not fmu.is_file():  # an older build without this model: its scenarios are unavailable
                continue
            d = work / m  # the same relative layout on both sides (resource paths)
            extract(str(fmu), str(d))
            self.models[m] = (d, read_model_description(str(fmu)))

    def model(self, model):
        if model not in self.models:
            raise Unavailable(f"no {model}.fmu")
        return self.models[model]

    def outputs(self, model, md):
        """The outputs to record, in declaration order."""
        keep = (self.only_outputs or {}).get(model)
        return [x for x in md.modelVariables if x.causality == "output" and (keep is None or x.name in keep)]

    def slave(self, model, instance):
        from fmpy.fmi2 import FMU2Slave

        d, md = self.model(model)
        s = FMU2Slave(guid=md.guid, unzipDirectory=str(d), modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=instance)
        s.instantiate(callbacks=self.callbacks, loggingOn=False)
        return s

    def run(self, sc: Scenario):
        """(rows of uint64 bit patterns, labels (phase, step index, time) of the rows, output
        names of the columns, extra: serialized state and whether the state runs reproduce)."""
        if isinstance(sc, Facility):
            return self.run_facility(sc)
        d, md = self.model(sc.model)
        v = {x.name: x for x in md.modelVariables}
        used = set(sc.params) | {n for tune in sc.tune.values() for n in tune} | set(sc.inputs(0, 0.0))
        if used - set(v):
            raise Unavailable(f"{sc.model} lacks {', '.join(sorted(used - set(v))[:6])}")
        order, read = reader(self.outputs(sc.model, md))

        def setter(s, name, value):
            x = v[name]
            if x.type == "Real":
                s.setReal([x.valueReference], [float(value)])
            elif x.type == "Boolean":
                s.setBoolean([x.valueReference], [bool(value)])
            elif x.type in ("Integer", "Enumeration"):
                s.setInteger([x.valueReference], [int(value)])
            else:
                s.setString([x.valueReference], [value])

        def set_inputs(s, values):
            # the Reals in one fmi2SetReal, then the Booleans (the grasp) in one fmi2SetBoolean
            reals = [n for n in values if v[n].type == "Real"]
            if reals:
                s.setReal([v[n].valueReference for n in reals], [float(values[n]) for n in reals])
            bools = [n for n in values if v[n].type == "Boolean"]
            if bools:
                s.setBoolean([v[n].valueReference for n in bools], [bool(values[n]) for n in bools])
            for n in values:
                if v[n].type not in ("Real", "Boolean"):
                    setter(s, n, values[n])

        rows, labels = [], []  # labels: (phase, step index, time)
        extra = {}
        times = [0.0]
        for h in sc.steps:
            times.append(times[-1] + h)

        s = self.slave(sc.model, "bit identity")
        s.setupExperiment(startTime=0.0)
        for n, val in sc.params.items():
            setter(s, n, val)
        s.enterInitializationMode()
        set_inputs(s, sc.inputs(0, 0.0))
        s.exitInitializationMode()
        rows.append(read(s))
        labels.append(("init", 0, 0.0))

        def step_once(s, k, phase, rec):
            t = times[k]
            for n, val in sc.tune.get(k, {}).items():
                setter(s, n, val)
            set_inputs(s, sc.inputs(k, t))
            rec[0].append(read(s))
            rec[1].append((phase + ":inputs", k, t))
            s.doStep(currentCommunicationPoint=t, communicationStepSize=sc.steps[k])
            rec[0].append(read(s))
            rec[1].append((phase + ":step", k, times[k + 1]))

        k = 0
        rec = (rows, labels)
        while k < len(sc.steps):
            if sc.state_at is not None and k == sc.state_at:
                t = times[k]
                for n, val in sc.tune.get(k, {}).items():
                    setter(s, n, val)
                set_inputs(s, sc.inputs(k, t))
                state = s.getFMUstate()
                first = ([], [])
                # the continuation, then again from the restored state, then from a deserialized one
                end = min(k + sc.state_len, len(sc.steps))
                for j in range(k, end):
                    step_once(s, j, "run", first)
                s.setFMUstate(state)
                again = ([], [])
                for j in range(k, end):
                    step_once(s, j, "restored", again)
                blob = s.serializeFMUstate(state)
                extra["serialized_state"] = np.frombuffer(bytes(blob), dtype=np.uint8).copy()
                fresh = self.slave(sc.model, "bit identity")
                st2 = fresh.deSerializeFMUstate(bytes(blob))
                fresh.setFMUstate(st2)
                third = ([], [])
                for j in range(k, end):
                    step_once(fresh, j, "deserialized", third)
                fresh.freeFMUstate(st2)
                fresh.terminate()
                fresh.freeInstance()
                # after the three runs the instance goes on from the end of the second one
                for part in (first, again, third):
                    rows.extend(part[0])
                    labels.extend(part[1])
                a, b, c = (np.array(p[0]) for p in (first, again, third))
                extra["state_reproduces"] = bool(np.array_equal(a, b) and np.array_equal(a, c))
                s.freeFMUstate(state)
                k = end
                continue
            step_once(s, k, "run", rec)
            k += 1
        s.terminate()
        s.freeInstance()
        return np.array(rows), labels, order, extra

    def run_facility(self, sc: Facility):
        """The Jacobi loop of the facility twin: before every step q, qd go from the servicer to
        the emulator and base.* from the emulator to the servicer's baseMotion.*."""
        n = joint_count(self.model("FreeFloatingServicer")[1])
        links = sc.links(n)
        slaves, vrs, outs = {}, {}, {}
        for m, params in (("FreeFloatingServicer", {**sc.params, **sc.joint_params(n)}),
                          ("BaseEmulator", sc.emulator_params)):
            md = self.model(m)[1]
            vars_ = {x.name: x for x in md.modelVariables}
            wired = [a for a, _ in links] + [b for _, b in sc.BACK] if m == "FreeFloatingServicer" else \
                [b for _, b in links] + [a for a, _ in sc.BACK]
            missing = sorted((set(params) | set(wired)) - set(vars_))
            if missing:
                raise Unavailable(f"{m} (for the servicer's {n} joints) lacks {', '.join(missing[:6])}")
            s = self.slave(m, m)
            s.setupExperiment(startTime=0.0)
            for name, val in params.items():
                x = vars_[name]
                {"Real": s.setReal, "Integer": s.setInteger, "Boolean": s.setBoolean}[x.type]([x.valueReference], [val])
            slaves[m], vrs[m] = s, {name: x.valueReference for name, x in vars_.items()}
            outs[m] = reader(self.outputs(m, md))
        srv, emu = slaves["FreeFloatingServicer"], slaves["BaseEmulator"]
        fwd = ([vrs["FreeFloatingServicer"][a] for a, _ in links], [vrs["BaseEmulator"][b] for _, b in links])
        back = ([vrs["BaseEmulator"][a] for a, _ in sc.BACK], [vrs["FreeFloatingServicer"][b] for _, b in sc.BACK])
        order = [f"servicer.{x}" for x in outs["FreeFloatingServicer"][0]] + [f"emulator.{x}" for x in outs["BaseEmulator"][0]]

        def transfer(k, t):
            qv = srv.getReal(fwd[0])
            bv = emu.getReal(back[0])
            emu.setReal(fwd[1], qv)
            srv.setReal(back[1], bv)
            extra = sc.inputs(k, t)
            if extra:
                srv.setReal([vrs["FreeFloatingServicer"][name] for name in extra], list(extra.values()))

        def read():
            return np.concatenate([outs[m][1](slaves[m]) for m in ("FreeFloatingServicer", "BaseEmulator")])

        for s in (srv, emu):
            s.enterInitializationMode()
        transfer(0, 0.0)
        for s in (srv, emu):
            s.exitInitializationMode()
        rows, labels = [read()], [("init", 0, 0.0)]
        t = 0.0
        for k, h in enumerate(sc.steps):
            transfer(k, t)
            rows.append(read())
            labels.append(("run:inputs", k, t))
            srv.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            emu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            t += h
            rows.append(read())
            labels.append(("run:step", k, t))
        for s in (srv, emu):
            s.terminate()
            s.freeInstance()
        return np.array(rows), labels, order, {}


def run_side(fmu_dir: str, only, outputs=None):
    """Runs every scenario on one build; returns {name: result} with result a dict of rows,
    labels, order, extra, seconds and error (a scenario that fails on one side is a difference,
    reported) or unavailable (the build lacks what it uses)."""
    work = pathlib.Path(tempfile.mkdtemp(prefix="bit-identity-"))
    try:
        side = Side(pathlib.Path(fmu_dir), work / "fmus", outputs)
        result = {}
        for sc in SCENARIOS:
            if only and sc.name not in only:
                continue
            t0 = time.perf_counter()
            r = dict(rows=None, labels=None, order=None, extra={}, error=None, unavailable=None)
            try:
                r["rows"], r["labels"], r["order"], r["extra"] = side.run(sc)
            except Unavailable as e:
                r["unavailable"] = str(e)
            except Exception as e:
                r["error"] = f"{type(e).__name__}: {e}"
            r["seconds"] = time.perf_counter() - t0
            result[sc.name] = r
        return result
    finally:
        os.chdir(REPO)
        shutil.rmtree(work, ignore_errors=True)
