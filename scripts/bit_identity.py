#!/usr/bin/env python3
"""Bit identity of the three FMUs of two builds (scripts/bit_identity.sh builds them).

    .venv/bin/python scripts/bit_identity.py BASE_FMU_DIR CURRENT_FMU_DIR [--diffs N] [--only NAME ...]

Runs the same deterministic scenarios on FreeFloatingServicer.fmu, TumblingTarget.fmu and
BaseEmulator.fmu of both directories and compares every output variable (Real, Integer, Boolean,
as declared in each modelDescription.xml) after exitInitializationMode, after every
fmi2SetReal of the inputs (the direct-feedthrough outputs such as tau at t_k) and after every
fmi2DoStep, bit for bit: Reals as their float64 bit patterns (so -0.0 vs 0.0 and NaN payloads
count as differences). Also compares the two modelDescriptions (GUID, variables, value references,
types, causality, variability, start values, output dependencies) and the bytes of the serialized
FMU states. Prints one line per scenario and exits 1 on any difference; the first N differences
of every failing scenario are printed with both values in hex (--diffs, default 1).

Each side runs in its own process (the two shared libraries never share an address space), the
two at once. docs/bit_identity.md lists the scenarios.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import math
import os
import pathlib
import shutil
import struct
import sys
import tempfile
import time
import zipfile
import xml.etree.ElementTree as ET

import numpy as np

MODELS = ("FreeFloatingServicer", "TumblingTarget", "BaseEmulator")

# ------------------------------------------------------------------------------ input signals
# Deterministic and different at every communication point: a smooth part (so the closed loop
# stays sane) plus a small step-to-step jitter (so an input read one step early or late changes
# the result). Pure functions of (channel, step, time), the same on both sides.


def jitter(channel: int, k: int) -> float:
    """A deterministic value in [-1, 1) that changes at every step k (channel: an integer)."""
    x = math.sin((k + 1) * 12.9898 + channel * 78.233) * 43758.5453
    return 2.0 * (x - math.floor(x)) - 1.0


def wave(channel: int, t: float, k: int, amp: float, jit: float, w: float = 1.3) -> float:
    return amp * math.sin(w * (1.0 + 0.17 * channel) * t + 0.7 * channel) + jit * jitter(channel, k)


def quat_about(axis, angle):
    n = math.sqrt(sum(a * a for a in axis))
    s = math.sin(angle / 2) / n
    return [math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s]


def names(prefix: str, n: int) -> list[str]:
    return [f"{prefix}[{i}]" for i in range(1, n + 1)]


def wrench_inputs(k, t, force=2.0, torque=0.3, base=0):
    """Fe[1..6]: a small varying flange wrench (N, N·m)."""
    return {f"Fe[{i + 1}]": wave(base + i, t, k, force if i < 3 else torque, 0.05 * (force if i < 3 else torque))
            for i in range(6)}


def tau_inputs(k, t):
    return {f"tauCommand[{i + 1}]": wave(20 + i, t, k, 1.5 / (1 + 0.3 * i), 0.02) for i in range(7)}


P0 = (0.005646424733950392, 0.0, 1.6400151357786457)  # the default flange position (target start)


def target_inputs(k, t):
    """target.* : a pose moving around the initial flange pose, its twist and acceleration (the
    derivatives of the smooth part), each with its own small jitter."""
    w = 1.1
    out = {}
    for i in range(3):
        a, ph = 0.04 * (1 + 0.2 * i), 0.5 * i
        out[f"target.position[{i + 1}]"] = P0[i] + a * math.sin(w * t + ph) - a * math.sin(ph) + 1e-5 * jitter(40 + i, k)
        out[f"target.velocity[{i + 1}]"] = a * w * math.cos(w * t + ph) + 1e-4 * jitter(43 + i, k)
        out[f"target.acceleration[{i + 1}]"] = -a * w * w * math.sin(w * t + ph) + 1e-3 * jitter(46 + i, k)
    axis = (0.3, 1.0, -0.2)
    n = math.sqrt(sum(a * a for a in axis))
    th, thd, thdd = 0.15 * math.sin(w * t), 0.15 * w * math.cos(w * t), -0.15 * w * w * math.sin(w * t)
    th += 1e-5 * jitter(49, k)
    q = quat_about(axis, th)
    for i in range(4):
        out[f"target.orientation[{i + 1}]"] = q[i]
    for i in range(3):
        out[f"target.angularVelocity[{i + 1}]"] = axis[i] / n * thd + 1e-4 * jitter(50 + i, k)
        out[f"target.angularAcceleration[{i + 1}]"] = axis[i] / n * thdd + 1e-3 * jitter(53 + i, k)
    return out


def base_motion_inputs(k, t):
    """baseMotion.* : a base (COM) swaying and rocking consistently (pose, twist, acceleration)
    plus jitter, as a facility robot would move it."""
    out = {}
    w = 2.0
    for i in range(3):
        a, ph = 0.01 * (1 + 0.5 * i), 0.9 * i
        out[f"baseMotion.position[{i + 1}]"] = a * math.sin(w * t + ph) + 1e-6 * jitter(60 + i, k)
        out[f"baseMotion.velocity[{i + 1}]"] = a * w * math.cos(w * t + ph) + 1e-5 * jitter(63 + i, k)
        out[f"baseMotion.acceleration[{i + 1}]"] = -a * w * w * math.sin(w * t + ph) + 1e-4 * jitter(66 + i, k)
    axis = (0.2, -0.4, 1.0)
    n = math.sqrt(sum(a * a for a in axis))
    th, thd, thdd = 0.02 * math.sin(w * t), 0.02 * w * math.cos(w * t), -0.02 * w * w * math.sin(w * t)
    q = quat_about(axis, th + 1e-6 * jitter(69, k))
    for i in range(4):
        out[f"baseMotion.orientation[{i + 1}]"] = q[i]
    for i in range(3):
        out[f"baseMotion.angularVelocity[{i + 1}]"] = axis[i] / n * thd + 1e-5 * jitter(70 + i, k)
        out[f"baseMotion.angularAcceleration[{i + 1}]"] = axis[i] / n * thdd + 1e-4 * jitter(73 + i, k)
    return out


Q0 = (0.0, 0.6, 0.0, -1.2, 0.0, 0.6, 0.0)


def joint_inputs(k, t):
    """BaseEmulator q, qd: the arm moving (consistent q and qd) plus jitter, from rest at t = 0:
    the emulated system starts at rest with zero momentum and refuses joints already moving
    (docs/model.md section 11)."""
    out = {}
    moving = 1.0 if k > 0 else 0.0
    for i in range(7):
        a, w, ph = 0.15 / (1 + 0.2 * i), 1.2 + 0.3 * i, 0.4 * i
        out[f"q[{i + 1}]"] = Q0[i] + a * math.sin(w * t + ph) - a * math.sin(ph) + 1e-6 * jitter(80 + i, k)
        out[f"qd[{i + 1}]"] = moving * (a * w * math.cos(w * t + ph) + 1e-4 * jitter(87 + i, k))
    return out


def servicer_inputs(*parts):
    def f(k, t):
        d = {}
        for p in parts:
            d.update(p(k, t))
        return d
    return f


def no_inputs(k, t):
    return {}


# ------------------------------------------------------------------------------ scenarios


class Scenario:
    """One run: `model`, fixed parameters set before initialization, `steps` communication step
    sizes, `inputs(k, t)` set before the k-th fmi2DoStep (and in initialization mode for k = 0),
    `tune` {k: {tunable: value}} set before the k-th step, and `state_at`: save the FMU state
    before that step (after its inputs), run `state_len` steps, restore and run them again, then
    serialize the state, deserialize it into a fresh instance and run them a third time."""

    def __init__(self, name, model, params=None, h=1e-3, stop=3.0, steps=None, inputs=no_inputs, tune=None,
                 state_at=None, state_len=100):
        self.name, self.model, self.params = name, model, dict(params or {})
        self.steps = steps if steps is not None else [h] * int(round(stop / h))
        self.inputs, self.tune = inputs, dict(tune or {})
        self.state_at, self.state_len = state_at, state_len


class Facility(Scenario):
    """The facility twin (examples/facility.ssd): FreeFloatingServicer on a prescribed base in 1 g
    and BaseEmulator, a Jacobi loop at 1 ms (q, qd to the emulator, base.* to baseMotion.*), the
    outputs of both recorded (servicer's first)."""

    LINKS = [(f"{g}[{i}]", f"{g}[{i}]") for g, n in (("q", 7), ("qd", 7)) for i in range(1, n + 1)]
    BACK = [(f"base.{g}[{i}]", f"baseMotion.{g}[{i}]") for g, n in (("position", 3), ("orientation", 4),
            ("velocity", 3), ("angularVelocity", 3), ("acceleration", 3), ("angularAcceleration", 3))
            for i in range(1, n + 1)]

    def __init__(self, name, servicer_params, emulator_params, h=1e-3, stop=2.0, inputs=no_inputs):
        super().__init__(name, "facility", servicer_params, h, stop, inputs=inputs)
        self.emulator_params = dict(emulator_params)


def irregular_steps(total: float) -> list[float]:
    """Communication steps between and across the 1 ms control grid, a fixed pattern."""
    pattern = [1e-3, 3.7e-4, 2.5e-3, 6.3e-4, 1e-2, 1.37e-3, 5e-4, 7.77e-3, 1e-3, 2e-4]
    out, t, i = [], 0.0, 0
    while t < total - 1e-12:
        out.append(pattern[i % len(pattern)])
        t += out[-1]
        i += 1
    return out


FLEX = {"flexibleJoints": True}
RIGID = {"flexibleJoints": False}
JT, ID, EXT = {"controller": 1}, {"controller": 2}, {"controller": 0}
FE = servicer_inputs(wrench_inputs)
ALL_SERVICER_INPUTS = servicer_inputs(wrench_inputs, tau_inputs, target_inputs)
FRICTION = {**{f"friction.coulomb[{i}]": 0.3 + 0.05 * i for i in range(1, 8)},
            **{f"friction.viscous[{i}]": 0.2 + 0.1 * i for i in range(1, 8)},
            "friction.smoothingVelocity": 0.005}
GRAVITY = {"gravity[1]": 0.0, "gravity[2]": 0.0, "gravity[3]": -9.81}
SHORT_MANEUVER = {"maneuver.start": 0.2, "maneuver.duration": 2.5}
STATE_TUNE = {**{f"jt.Kp[{i}]": v for i, v in zip(range(1, 7), (1500.0, 800.0, 1200.0, 250.0, 150.0, 220.0))},
              **{f"jt.Kd[{i}]": v for i, v in zip(range(1, 7), (30.0, 20.0, 28.0, 5.0, 3.0, 4.5))},
              "nullSpaceDamping": 1.7}
ID_TUNE = {**{f"id.Kp[{i}]": 50.0 + 3 * i for i in range(1, 7)}, **{f"id.Kd[{i}]": 11.0 + 0.5 * i for i in range(1, 7)},
           **{f"id.M[{i}]": 0.8 + 0.05 * i for i in range(1, 7)}}

S = "FreeFloatingServicer"
SCENARIOS = [
    # the default servicer (JT, flexible joints, built-in manoeuvre; its default start 1 s), Fe varying
    Scenario("servicer_jt_flexible_1ms", S, {**JT, **FLEX}, 1e-3, 3.0, inputs=ALL_SERVICER_INPUTS),
    Scenario("servicer_jt_flexible_10ms", S, {**JT, **FLEX}, 1e-2, 3.0, inputs=ALL_SERVICER_INPUTS),
    Scenario("servicer_id_flexible_1ms", S, {**ID, **FLEX, **SHORT_MANEUVER}, 1e-3, 3.0, inputs=ALL_SERVICER_INPUTS),
    Scenario("servicer_jt_rigid_1ms", S, {**JT, **RIGID, **SHORT_MANEUVER}, 1e-3, 3.0, inputs=ALL_SERVICER_INPUTS),
    Scenario("servicer_jt_rigid_10ms", S, {**JT, **RIGID, **SHORT_MANEUVER}, 1e-2, 3.0, inputs=ALL_SERVICER_INPUTS),
    Scenario("servicer_id_rigid_1ms", S, {**ID, **RIGID, **SHORT_MANEUVER}, 1e-3, 3.0, inputs=ALL_SERVICER_INPUTS,
             tune={1500: ID_TUNE}),
    Scenario("servicer_id_rigid_10ms", S, {**ID, **RIGID, **SHORT_MANEUVER}, 1e-2, 3.0, inputs=ALL_SERVICER_INPUTS),
    # external torques: tauCommand and the flange wrench Fe, both varying
    Scenario("servicer_external_torques_1ms", S, {**EXT, **FLEX}, 1e-3, 2.0,
             inputs=servicer_inputs(tau_inputs, lambda k, t: wrench_inputs(k, t, 5.0, 0.8, 30))),
    Scenario("servicer_external_torques_rigid_1ms", S, {**EXT, **RIGID}, 1e-3, 2.0,
             inputs=servicer_inputs(tau_inputs, lambda k, t: wrench_inputs(k, t, 5.0, 0.8, 30))),
    # targets from the inputs (pose, twist, acceleration), both Cartesian laws
    Scenario("servicer_targets_inputs_jt_10ms", S, {**JT, **FLEX, "trajectory": 0}, 1e-2, 3.0, inputs=ALL_SERVICER_INPUTS),
    Scenario("servicer_targets_inputs_id_1ms", S, {**ID, **FLEX, "trajectory": 0}, 1e-3, 3.0, inputs=ALL_SERVICER_INPUTS),
    # prescribed base in 1 g with friction, the base moved by baseMotion.*
    Scenario("servicer_prescribed_base_friction_1g_1ms", S, {**JT, **FLEX, "baseMode": 1, **GRAVITY, **FRICTION,
             **SHORT_MANEUVER}, 1e-3, 2.0, inputs=servicer_inputs(wrench_inputs, base_motion_inputs)),
    Scenario("servicer_prescribed_base_friction_1g_rigid_id_1ms", S, {**ID, **RIGID, "baseMode": 1, **GRAVITY,
             **FRICTION, "friction.smoothingVelocity": 0.5, **SHORT_MANEUVER, "trajectory": 0}, 1e-3, 2.0,
             inputs=servicer_inputs(wrench_inputs, base_motion_inputs, target_inputs)),
    # communication points between and across grid points
    Scenario("servicer_jt_flexible_irregular_steps", S, {**JT, **FLEX, **SHORT_MANEUVER}, steps=irregular_steps(2.0),
             inputs=ALL_SERVICER_INPUTS),
    # tunable gains changed mid-run, an FMU state saved off the grid, restored, serialized
    Scenario("servicer_tunable_and_state_10ms", S, {**JT, **FLEX, **SHORT_MANEUVER},
             steps=[1e-2] * 120 + [3.7e-3] + [1e-2] * 130, inputs=ALL_SERVICER_INPUTS, tune={60: STATE_TUNE},
             state_at=121, state_len=100),
    Scenario("servicer_id_state_1ms", S, {**ID, **RIGID, **SHORT_MANEUVER}, 1e-3, 1.0, inputs=ALL_SERVICER_INPUTS,
             tune={300: ID_TUNE}, state_at=500, state_len=300),
    # the emulator of the facility with a delay and a finite bandwidth, fed a moving arm
    Scenario("emulator_delay_bandwidth_1ms", "BaseEmulator",
             {"tracking.delay": 0.005, "tracking.bandwidth": 15.0, "tracking.damping": 0.7,
              "initial.position[1]": 0.1, "initial.position[2]": -0.05, "initial.position[3]": 0.2,
              **dict(zip(names("initial.orientation", 4), quat_about((1.0, 0.5, -0.3), 0.3)))},
             1e-3, 3.0, inputs=joint_inputs, state_at=1500, state_len=300),
    Scenario("emulator_ideal_irregular_steps", "BaseEmulator", {}, steps=irregular_steps(2.0), inputs=joint_inputs),
    Scenario("emulator_delay_bandwidth_10ms", "BaseEmulator",
             {"samplePeriod": 0.002, "tracking.delay": 0.01, "tracking.bandwidth": 5.0, "tracking.damping": 0.4},
             1e-2, 3.0, inputs=joint_inputs),
    # the facility twin: servicer on a prescribed base <-> emulator with delay and bandwidth
    Facility("facility_twin_1ms", {**JT, **FLEX, "baseMode": 1, **GRAVITY, **SHORT_MANEUVER,
             **{f"friction.coulomb[{i}]": 0.2 for i in range(1, 8)}, "friction.smoothingVelocity": 0.01},
             {"tracking.delay": 0.002, "tracking.bandwidth": 30.0, "tracking.damping": 0.8}, 1e-3, 2.0, inputs=FE),
    # the tumbling target
    Scenario("tumbling_target_10ms", "TumblingTarget", {}, 1e-2, 5.0, state_at=200, state_len=100),
    Scenario("tumbling_target_spin_irregular", "TumblingTarget",
             {"spin.rate": 0.2, "spin.axis[1]": 0.3, "spin.axis[2]": 0.1, "spin.axis[3]": 0.95, "tumble.rate": 0.05,
              "center[1]": 0.7, "graspOffset[3]": 0.25}, steps=irregular_steps(3.0)),
]


# ------------------------------------------------------------------------------ one side


def model_description_signature(fmu: pathlib.Path):
    """What both builds must declare alike: GUID, the co-simulation attributes and every
    variable's name, value reference, type, causality, variability, initial, start and the
    outputs' dependencies. Also returns the raw XML bytes (reported, not required equal)."""
    with zipfile.ZipFile(fmu) as z:
        raw = z.read("modelDescription.xml")
    root = ET.fromstring(raw)
    sig = {"guid": root.get("guid"), "fmiVersion": root.get("fmiVersion"), "modelName": root.get("modelName")}
    cs = root.find("CoSimulation")
    sig["CoSimulation"] = tuple(sorted(cs.attrib.items())) if cs is not None else None
    variables = []
    for sv in root.iter("ScalarVariable"):
        typ = next(iter(sv))
        variables.append((sv.get("name"), sv.get("valueReference"), typ.tag, sv.get("causality"),
                          sv.get("variability"), sv.get("initial"), typ.get("start"), typ.get("unit"),
                          typ.get("min"), typ.get("max")))
    sig["variables"] = variables
    ms = root.find("ModelStructure")
    sig["outputs"] = [(u.get("index"), u.get("dependencies"), u.get("dependenciesKind"))
                      for u in (ms.find("Outputs") if ms is not None and ms.find("Outputs") is not None else [])]
    return sig, raw


def outputs_of(md_sig):
    """[(name, vr, type)] of every output, in declaration order."""
    return [(n, int(vr), t) for (n, vr, t, c, *_rest) in md_sig["variables"] if c == "output"]


class Side:
    """One build's FMUs, extracted once; runs scenarios in this process."""

    def __init__(self, fmu_dir: pathlib.Path, work: pathlib.Path, outputs=None):
        from fmpy import extract, read_model_description

        # {model: output names} to record (--common: those both builds declare), or all.
        self.only_outputs = outputs

        from fmpy.fmi1 import calloc, free
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                               fmi2CallbackLoggerTYPE)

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
            d = work / m  # the same relative layout on both sides (resource paths)
            extract(str(fmu), str(d))
            md = read_model_description(str(fmu))
            self.models[m] = (d, md)

    def outputs(self, model, md):
        """The outputs to record, in declaration order."""
        keep = (self.only_outputs or {}).get(model)
        return [x for x in md.modelVariables if x.causality == "output" and (keep is None or x.name in keep)]

    def slave(self, model, instance):
        from fmpy.fmi2 import FMU2Slave

        d, md = self.models[model]
        s = FMU2Slave(guid=md.guid, unzipDirectory=str(d), modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName=instance)
        s.instantiate(callbacks=self.callbacks, loggingOn=False)
        return s

    def run(self, sc: Scenario):
        if isinstance(sc, Facility):
            return self.run_facility(sc)
        d, md = self.models[sc.model]
        v = {x.name: x for x in md.modelVariables}
        outs = self.outputs(sc.model, md)
        real_vr = [x.valueReference for x in outs if x.type == "Real"]
        int_vr = [x.valueReference for x in outs if x.type in ("Integer", "Enumeration")]
        bool_vr = [x.valueReference for x in outs if x.type == "Boolean"]
        order = ([x.name for x in outs if x.type == "Real"] + [x.name for x in outs if x.type in ("Integer", "Enumeration")]
                 + [x.name for x in outs if x.type == "Boolean"])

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
            if values:
                ns = list(values)
                s.setReal([v[n].valueReference for n in ns], [float(values[n]) for n in ns])

        def read(s):
            r = np.array(s.getReal(real_vr), dtype=np.float64).view(np.uint64) if real_vr else np.empty(0, np.uint64)
            i = np.array(s.getInteger(int_vr), dtype=np.int64).view(np.uint64) if int_vr else np.empty(0, np.uint64)
            b = np.array([1 if x else 0 for x in s.getBoolean(bool_vr)], dtype=np.uint64) if bool_vr else np.empty(0, np.uint64)
            return np.concatenate([r, i, b])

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
        state = None
        saved_rows = None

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
        slaves, vrs, outs = {}, {}, {}
        for m, params in (("FreeFloatingServicer", sc.params), ("BaseEmulator", sc.emulator_params)):
            md = self.models[m][1]
            vars_ = {x.name: x for x in md.modelVariables}
            s = self.slave(m, m)
            s.setupExperiment(startTime=0.0)
            for n, val in params.items():
                x = vars_[n]
                {"Real": s.setReal, "Integer": s.setInteger, "Boolean": s.setBoolean}[x.type]([x.valueReference], [val])
            slaves[m], vrs[m] = s, {n: x.valueReference for n, x in vars_.items()}
            outs[m] = self.outputs(m, md)
            assert all(x.type == "Real" for x in outs[m]), "the facility scenario reads Real outputs only"
        srv, emu = slaves["FreeFloatingServicer"], slaves["BaseEmulator"]
        fwd = ([vrs["FreeFloatingServicer"][a] for a, _ in sc.LINKS], [vrs["BaseEmulator"][b] for _, b in sc.LINKS])
        back = ([vrs["BaseEmulator"][a] for a, _ in sc.BACK], [vrs["FreeFloatingServicer"][b] for _, b in sc.BACK])
        out_vr = {m: [x.valueReference for x in outs[m]] for m in outs}
        order = [f"servicer.{x.name}" for x in outs["FreeFloatingServicer"]] + [f"emulator.{x.name}" for x in outs["BaseEmulator"]]

        def transfer(k, t):
            qv = srv.getReal(fwd[0])
            bv = emu.getReal(back[0])
            emu.setReal(fwd[1], qv)
            srv.setReal(back[1], bv)
            extra = sc.inputs(k, t)
            if extra:
                srv.setReal([vrs["FreeFloatingServicer"][n] for n in extra], list(extra.values()))

        def read():
            return np.concatenate([np.array(slaves[m].getReal(out_vr[m]), dtype=np.float64).view(np.uint64)
                                   for m in ("FreeFloatingServicer", "BaseEmulator")])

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
    """Runs every scenario on one build; returns {name: (rows, labels, order, extra, seconds)}."""
    work = pathlib.Path(tempfile.mkdtemp(prefix="bit-identity-"))
    try:
        side = Side(pathlib.Path(fmu_dir), work / "fmus", outputs)
        result = {}
        for sc in SCENARIOS:
            if only and sc.name not in only:
                continue
            t0 = time.perf_counter()
            try:
                rows, labels, order, extra = side.run(sc)
                result[sc.name] = (rows, labels, order, extra, time.perf_counter() - t0, None)
            except Exception as e:  # a scenario that fails on one side is a difference, reported
                result[sc.name] = (None, None, None, {}, time.perf_counter() - t0, f"{type(e).__name__}: {e}")
        return result
    finally:
        os.chdir(pathlib.Path(__file__).resolve().parents[1])
        shutil.rmtree(work, ignore_errors=True)


# ------------------------------------------------------------------------------ comparison

# Differences that a fix made on purpose, against a base built before it: (scenario, row phase,
# step index, output-name prefix, why). Only those values are excused, each is reported, and
# --strict excuses none. A base built after the fix simply shows none of them.
FIXED = [
    # Setting the same inputs again at a pending control instant on a prescribed base made the
    # mount wrench combine the derivative kept by the plant with the workspace's kinematics of
    # the sampled base (that of the inputs) instead of the integrated one: 4e-5 relative, in
    # the read after fmi2SetReal at t = 0 only. Now the read gives the exitInitializationMode
    # values, as a fresh instance does.
    ("servicer_prescribed_base_friction_1g_1ms", "run:inputs", 0, "baseWrench.",
     "the mount wrench no longer reads the kinematics of the sampled base (explicit data flow)"),
    ("servicer_prescribed_base_friction_1g_rigid_id_1ms", "run:inputs", 0, "baseWrench.",
     "the mount wrench no longer reads the kinematics of the sampled base (explicit data flow)"),
]


def excuse_fixed(name, diff, labels, order, strict):
    """Clears from `diff` the values that FIXED excuses for scenario `name`; returns the notes."""
    notes = []
    if strict:
        return notes
    for scenario, phase, step, prefix, why in FIXED:
        if scenario != name:
            continue
        rows = [r for r, lab in enumerate(labels) if lab[0] == phase and lab[1] == step]
        cols = [c for c, n in enumerate(order) if n.startswith(prefix)]
        sub = np.ix_(rows, cols)
        n = int(diff[sub].sum())
        diff[sub] = False
        notes.append(f"excused {n} differing values of {prefix}* at {phase} {step}: {why}")
    return notes


def as_float(bits: np.ndarray) -> np.ndarray:
    return bits.astype(np.uint64).view(np.float64)


def compare_bits(ra: np.ndarray, rb: np.ndarray, typ):
    """Two recordings (rows x outputs, uint64 bit patterns; typ: each column's FMI type) ->
    (mask of differing values, their number, max |difference|: float difference for Reals, nan
    if a NaN is involved; 0.0 with differing bits means signed zeros)."""
    diff = ra != rb
    ndiff = int(diff.sum())
    maxd = 0.0
    if ndiff:
        real_cols = np.array([t == "Real" for t in typ])
        with np.errstate(invalid="ignore", over="ignore"):
            da = np.where(real_cols[None, :], np.abs(as_float(ra) - as_float(rb)),
                          np.abs(ra.view(np.int64) - rb.view(np.int64)).astype(float))
        da = da[diff]
        maxd = float("nan") if np.isnan(da).any() else float(da.max())
    return diff, ndiff, maxd


def hexval(bits: int, typ: str) -> str:
    if typ == "Real":
        f = struct.unpack("<d", struct.pack("<Q", int(bits)))[0]
        return f"0x{int(bits):016x} ({f.hex()} = {f!r})"
    return f"0x{int(bits):016x} ({np.uint64(bits).view(np.int64)})"


def compare_model_descriptions(base_dir, cur_dir):
    problems = []
    for m in MODELS:
        a, araw = model_description_signature(base_dir / f"{m}.fmu")
        b, braw = model_description_signature(cur_dir / f"{m}.fmu")
        for key in a:
            if a[key] != b[key]:
                if key == "variables":
                    da = {x[0]: x for x in a[key]}
                    db = {x[0]: x for x in b[key]}
                    if list(da) != list(db):
                        problems.append(f"{m}: variable lists differ (base {len(da)}, current {len(db)}; "
                                        f"only in base {sorted(set(da) - set(db))[:5]}, only in current "
                                        f"{sorted(set(db) - set(da))[:5]}, or their order)")
                    for n in da:
                        if n in db and da[n] != db[n]:
                            problems.append(f"{m}: variable {n}: base {da[n][1:]} current {db[n][1:]}")
                            break
                else:
                    problems.append(f"{m}: {key}: base {a[key]!r} current {b[key]!r}")
        n_out = len(outputs_of(a))
        same_xml = araw == braw
        print(f"modelDescription {m:22s} guid {a['guid']} variables {len(a['variables'])} outputs {n_out} "
              f"{'same' if not [p for p in problems if p.startswith(m + ':')] else 'DIFFERENT'}"
              f" (xml bytes {'identical' if same_xml else 'differ'})")
    return problems


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("base", help="FMU directory of the reference build")
    ap.add_argument("current", help="FMU directory of the build under test")
    ap.add_argument("--diffs", type=int, default=1, help="differences printed per failing scenario (default 1)")
    ap.add_argument("--only", nargs="*", default=None, help="run only these scenarios")
    ap.add_argument("--list", action="store_true", help="list the scenarios and exit")
    ap.add_argument("--strict", action="store_true", help="excuse none of the FIXED differences")
    ap.add_argument("--common", action="store_true",
                    help="a change that adds variables: record only the outputs both builds declare, and print the "
                         "modelDescription and serialized-state differences without counting them")
    args = ap.parse_args(argv)
    if args.list:
        for sc in SCENARIOS:
            print(f"{sc.name:50s} {sc.model:22s} steps {len(sc.steps)}")
        return 0
    base_dir, cur_dir = pathlib.Path(args.base).resolve(), pathlib.Path(args.current).resolve()
    for d in (base_dir, cur_dir):
        for m in MODELS:
            if not (d / f"{m}.fmu").is_file():
                print(f"bit_identity: {d / (m + '.fmu')} does not exist", file=sys.stderr)
                return 2
    only = set(args.only) if args.only else None
    if only and only - {s.name for s in SCENARIOS}:
        print(f"bit_identity: unknown scenarios {sorted(only - {s.name for s in SCENARIOS})}", file=sys.stderr)
        return 2

    failed = False
    problems = compare_model_descriptions(base_dir, cur_dir)
    for p in problems:
        print(f"  DIFFERENT {p}" + (" (not counted: --common)" if args.common else ""))
    failed |= bool(problems) and not args.common
    common = None
    if args.common:
        names = {d: {m: {n for (n, _vr, _t) in outputs_of(model_description_signature(d / f"{m}.fmu")[0])} for m in MODELS}
                 for d in (base_dir, cur_dir)}
        common = {m: names[base_dir][m] & names[cur_dir][m] for m in MODELS}

    t0 = time.perf_counter()
    with cf.ProcessPoolExecutor(max_workers=2) as ex:
        fa = ex.submit(run_side, str(base_dir), only, common)
        fb = ex.submit(run_side, str(cur_dir), only, common)
        base, cur = fa.result(), fb.result()
    wall = time.perf_counter() - t0

    types = {}
    for m in MODELS:
        sig, _ = model_description_signature(cur_dir / f"{m}.fmu")
        types[m] = {n: t for (n, _vr, t) in outputs_of(sig)}
    types["facility"] = {**{f"servicer.{n}": t for n, t in types["FreeFloatingServicer"].items()},
                         **{f"emulator.{n}": t for n, t in types["BaseEmulator"].items()}}

    print(f"{'scenario':50s} {'steps':>6s} {'outputs':>7s} {'values':>9s} {'max|diff|':>10s} {'differing':>9s}"
          f" {'state':>6s} {'s base':>6s} {'s cur':>6s}")
    total_values = 0
    total_excused = 0
    for sc in SCENARIOS:
        if sc.name not in base:
            continue
        ra, la, oa, ea, ta, erra = base[sc.name]
        nsteps = sum(1 for lab in (la or []) if lab[0].endswith(":step"))  # fmi2DoStep calls
        rb, lb, ob, eb, tb, errb = cur[sc.name]
        notes = []
        if erra or errb:
            if erra:
                notes.append(f"base failed: {erra}")
            if errb:
                notes.append(f"current failed: {errb}")
            print(f"{sc.name:50s} {len(sc.steps):6d} {'-':>7s} {'-':>9s} {'-':>10s} {'FAILED':>9s}")
            for n in notes:
                print(f"  {n}")
            failed = True
            continue
        if oa != ob or ra.shape != rb.shape or la != lb:
            print(f"{sc.name:50s} {len(sc.steps):6d} {len(ob):7d} {'-':>9s} {'-':>10s} {'SHAPE':>9s}")
            print(f"  the recorded outputs differ in shape: base {ra.shape} current {rb.shape}")
            failed = True
            continue
        typ = [types[sc.model][n] for n in ob]
        diff, ndiff, maxd = compare_bits(ra, rb, typ)
        excused = excuse_fixed(sc.name, diff, la, ob, args.strict)
        total_excused += ndiff - int(diff.sum())
        if excused:
            ndiff = int(diff.sum())
            maxd = compare_bits(np.where(diff, ra, 0), np.where(diff, rb, 0), typ)[2]
            notes.extend(excused)
        state_col = "-"
        sa, sb = ea.get("serialized_state"), eb.get("serialized_state")
        if sa is not None or sb is not None:
            same_blob = sa is not None and sb is not None and sa.shape == sb.shape and np.array_equal(sa, sb)
            state_col = "same" if same_blob else "DIFF"
            if not same_blob:
                nb = int((sa != sb).sum()) if sa is not None and sb is not None and sa.shape == sb.shape else -1
                notes.append(f"serialized FMU states differ: {len(sa) if sa is not None else None} vs "
                             f"{len(sb) if sb is not None else None} bytes"
                             + (f", {nb} bytes differ, the first at offset {int(np.argmax(sa != sb))}" if nb > 0 else ""))
            for side, e in (("base", ea), ("current", eb)):
                if not e.get("state_reproduces", True):
                    notes.append(f"{side}: the run from the restored / deserialized state does not reproduce the first run")
            if not eb.get("state_reproduces", True) or (not same_blob and not args.common):
                failed = True
        total_values += diff.size
        print(f"{sc.name:50s} {nsteps:6d} {len(ob):7d} {diff.size:9d} {maxd:10.3g} {ndiff:9d} {state_col:>6s}"
              f" {ta:6.1f} {tb:6.1f}")
        for n in notes:
            print(f"  {n}")
        if ndiff:
            failed = True
            rows_, cols_ = np.nonzero(diff)
            for r, c in list(zip(rows_, cols_))[: args.diffs]:
                phase, k, t = la[r]
                print(f"  first difference: {ob[c]} at step {k} ({phase}, t = {t!r}): "
                      f"base {hexval(ra[r, c], typ[c])} current {hexval(rb[r, c], typ[c])}")
            bad = sorted({ob[c] for c in cols_})
            print(f"  differing outputs ({len(bad)}): {', '.join(bad[:12])}{' ...' if len(bad) > 12 else ''}")
    print(f"compared {total_values} values in {wall:.1f} s (both sides at once): "
          f"{'DIFFERENCES FOUND' if failed else 'all bit-identical'}"
          + (f" but for {total_excused} values excused by FIXED (--strict to count them)" if total_excused else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
