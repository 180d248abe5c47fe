"""The FMI 3.0 FMUs (target/fmu/fmi3/, docs/interface.md "FMI 3.0") through fmpy: validation,
simulate_fmu, FMU3Slave with arrays, and bit identity with the FMI 2.0 FMUs of the same build:
the same scenario (scripts/bit_identity/scenarios.py, shortened) run through both, every output
bit-identical after every step (the two ABIs share one instance, so any difference is a bug of
the FMI 3.0 layer: an array element set or read at the wrong place, a value converted).

Needs `cargo run --release -p fmu-build` (both versions are built by default).
"""

import pathlib
import sys

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

REPO = pathlib.Path(__file__).resolve().parents[2]
FMU2 = REPO / "target" / "fmu"
FMU3 = FMU2 / "fmi3"
MODELS = ("FreeFloatingServicer", "TumblingTarget", "BaseEmulator", "AttitudeControl")
TIME_VR = 0x7FFFFFFF

sys.path.insert(0, str(REPO / "scripts"))
from bit_identity import scenarios as bs  # noqa: E402
from bit_identity.signals import attitude_inputs, joint_inputs  # noqa: E402

pytestmark = pytest.mark.skipif(not (FMU3 / "FreeFloatingServicer.fmu").is_file(),
                                reason="run `cargo run --release -p fmu-build` first")


@pytest.fixture(scope="module")
def unzipped(tmp_path_factory):
    """{(version, model): (directory, model description)}, each FMU extracted once."""
    out = {}
    root = tmp_path_factory.mktemp("fmi3")
    for m in MODELS:
        for v, d in ((2, FMU2), (3, FMU3)):
            fmu = d / f"{m}.fmu"
            out[(v, m)] = (extract(str(fmu), str(root / f"{v}" / m)), read_model_description(str(fmu)))
    return out


@pytest.mark.parametrize("model", MODELS)
def test_the_fmi3_fmus_validate_and_simulate_like_the_fmi2_ones(model):
    fmu3 = str(FMU3 / f"{model}.fmu")
    assert validate_fmu(fmu3) == [], "fmpy validates against the FMI 3.0 XSD of its wheel"
    md = read_model_description(fmu3)
    assert md.fmiVersion == "3.0" and md.coSimulation is not None and md.modelExchange is None
    r3 = simulate_fmu(fmu3, stop_time=0.3)
    r2 = simulate_fmu(str(FMU2 / f"{model}.fmu"), stop_time=0.3)
    # simulate_fmu records the outputs: FMI 3.0 arrays are one column of shape (n,)
    assert len(r3) == len(r2) > 1
    for name in r3.dtype.names:
        a = np.asarray(r3[name], dtype=np.float64).reshape(len(r3), -1)
        cols = [c for c in r2.dtype.names if c == name or c.startswith(name + "[")]
        b = np.stack([np.asarray(r2[c], dtype=np.float64) for c in cols], axis=1)
        assert a.shape == b.shape, name
        assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), f"{model}.{name} differs between the versions"


def test_arrays_are_set_and_read_whole_and_nvalues_is_checked(unzipped):
    d, md = unzipped[(3, "FreeFloatingServicer")]
    v = {x.name: x for x in md.modelVariables}
    assert [int(x.start) for x in v["tau"].dimensions] == [7] and v["tau"].unit == "N.m"
    assert v["controller"].type == "Enumeration" and v["controller"].declaredType.name == "ControllerKind"
    assert v["time"].causality == "independent" and v["time"].valueReference == TIME_VR
    md2 = unzipped[(2, "FreeFloatingServicer")][1]
    assert v["tauCommand"].valueReference == next(x for x in md2.modelVariables if x.name == "tauCommand[1]").valueReference
    s = FMU3Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="FreeFloatingServicer", instanceName="arrays")
    s.instantiate()
    s.setInt64([v["controller"].valueReference], [0])  # external torques: tau follows tauCommand
    s.enterInitializationMode(startTime=0.0)
    command = [0.1, -0.2, 0.3, -0.4, 0.5, -0.6, 0.7]
    s.setFloat64([v["tauCommand"].valueReference], command)
    s.exitInitializationMode()
    assert s.getFloat64([v["tauCommand"].valueReference], nValues=7) == command
    assert s.getFloat64([TIME_VR]) == [0.0]
    s.doStep(0.0, 1e-3)
    assert s.getFloat64([TIME_VR]) == [1e-3]
    q = s.getFloat64([v["q"].valueReference, v["qd"].valueReference], nValues=14)
    assert len(q) == 14 and all(np.isfinite(q))
    with pytest.raises(Exception):  # nValues must be the sum of the arrays' sizes
        s.getFloat64([v["q"].valueReference], nValues=6)
    s.reset()
    with pytest.raises(Exception):  # the FMU has no event mode
        s2 = FMU3Slave(guid=md.guid, unzipDirectory=d, modelIdentifier="FreeFloatingServicer", instanceName="em")
        s2.instantiate(eventModeUsed=True)
    s.freeInstance()


class Side3:
    """The FMI 3.0 slave of a model, addressed with the FMI 2.0 scalar names of the scenarios:
    `tau[3]` is element 3 of the array `tau`. Inputs are set whole, from a shadow of the values
    set so far (the start values at first)."""

    def __init__(self, d, md3, md2, name):
        self.s = FMU3Slave(guid=md3.guid, unzipDirectory=d, modelIdentifier=md3.coSimulation.modelIdentifier,
                           instanceName=name)
        self.s.instantiate()
        self.where = {}
        for x in md3.modelVariables:
            if x.dimensions:
                n = int(x.dimensions[0].start)
                for i in range(n):
                    self.where[f"{x.name}[{i + 1}]"] = (x, i, n)
            else:
                self.where[x.name] = (x, None, 1)
        cast = {"Real": float, "Integer": int, "Enumeration": int, "Boolean": lambda s: s in ("true", "1"),
                "String": str}
        self.shadow = {x.name: cast[x.type](x.start) for x in md2.modelVariables if x.start is not None}
        self.outputs = [x for x in md3.modelVariables if x.causality == "output"]

    def set(self, values):
        groups = {}
        for name, val in values.items():
            x, i, n = self.where[name]
            self.shadow[name] = val
            groups[x.name] = (x, n)
        for base, (x, n) in groups.items():
            vals = [self.shadow[f"{base}[{i + 1}]"] for i in range(n)] if x.dimensions else [self.shadow[base]]
            vr = [x.valueReference]
            if x.type == "Float64":
                self.s.setFloat64(vr, [float(a) for a in vals])
            elif x.type in ("Int64", "Enumeration"):
                self.s.setInt64(vr, [int(a) for a in vals])
            elif x.type == "Boolean":
                self.s.setBoolean(vr, [bool(a) for a in vals])
            else:
                self.s.setString(vr, vals)

    def read(self, order):
        """Every output, as FMI 2.0 bit patterns in the FMI 2.0 reader's order."""
        got = {}
        for x in self.outputs:
            n = int(x.dimensions[0].start) if x.dimensions else 1
            if x.type == "Float64":
                vals = np.array(self.s.getFloat64([x.valueReference], nValues=n), dtype=np.float64).view(np.uint64)
            elif x.type in ("Int64", "Enumeration"):
                vals = np.array(self.s.getInt64([x.valueReference], nValues=n), dtype=np.int64).view(np.uint64)
            else:
                vals = np.array([1 if b else 0 for b in self.s.getBoolean([x.valueReference], nValues=n)],
                                dtype=np.uint64)
            names = [f"{x.name}[{i + 1}]" for i in range(n)] if x.dimensions else [x.name]
            got.update(zip(names, vals))
        return np.array([got[name] for name in order], dtype=np.uint64)


def short(sc, stop, h=None):
    """The scenario cut after `stop` seconds (its state round trip dropped)."""
    steps, t = [], 0.0
    for step in (sc.steps if h is None else [h] * len(sc.steps)):
        if t >= stop - 1e-12:
            break
        steps.append(step)
        t += step
    return bs.Scenario(sc.name, sc.model, sc.params, steps=steps, inputs=sc.inputs, tune=sc.tune)


def by_name(name):
    return next(s for s in bs.SCENARIOS if s.name == name)


S = "FreeFloatingServicer"
SCENARIOS = [
    bs.Scenario("servicer_default", S, {}, 1e-3, 0.5),
    *[bs.Scenario(f"servicer_controller{c}_{joints}", S, {"controller": c, "flexibleJoints": joints == "flexible",
                                                          **bs.SHORT_MANEUVER, "maneuver.start": 0.05},
                  1e-2, 1.0, inputs=bs.ALL_SERVICER_INPUTS)
      for c in (0, 1, 2) for joints in ("rigid", "flexible")],
    short(by_name("servicer_prescribed_base_friction_1g_1ms"), 0.4),
    short(by_name("servicer_capture_grasp_jt_flexible_1ms"), 0.7),
    short(by_name("tumbling_target_spin_irregular"), 1.5),
    # the emulator: q and qd move from the second step on (joint_inputs)
    bs.Scenario("emulator_joint_rates", "BaseEmulator", by_name("emulator_delay_bandwidth_1ms").params, 1e-3, 0.4,
                inputs=joint_inputs),
    # the attitude control of a base turning at 0.05 rad/s
    bs.Scenario("attitude_control_base_rate", "AttitudeControl", bs.ATTITUDE_GAINS, 1e-3, 0.4,
                inputs=attitude_inputs()),
]


@pytest.mark.parametrize("sc", SCENARIOS, ids=[s.name for s in SCENARIOS])
def test_every_output_is_bit_identical_to_fmi2_after_every_step(sc, unzipped):
    sys.path.insert(0, str(REPO / "scripts"))
    from bit_identity.runner import reader

    d2, md2 = unzipped[(2, sc.model)]
    d3, md3 = unzipped[(3, sc.model)]
    v2 = {x.name: x for x in md2.modelVariables}
    order, read2 = reader([x for x in md2.modelVariables if x.causality == "output"])
    s2 = FMU2Slave(guid=md2.guid, unzipDirectory=d2, modelIdentifier=sc.model, instanceName="fmi2")
    s2.instantiate()
    s3 = Side3(d3, md3, md2, "fmi3")

    def set2(values):
        for n, val in values.items():
            x = v2[n]
            if x.type == "Real":
                s2.setReal([x.valueReference], [float(val)])
            elif x.type == "Boolean":
                s2.setBoolean([x.valueReference], [bool(val)])
            elif x.type in ("Integer", "Enumeration"):
                s2.setInteger([x.valueReference], [int(val)])
            else:
                s2.setString([x.valueReference], [val])

    s2.setupExperiment(startTime=0.0)
    set2(sc.params)
    s3.set(sc.params)
    s2.enterInitializationMode()
    s3.s.enterInitializationMode(startTime=0.0)
    set2(sc.inputs(0, 0.0))
    s3.set(sc.inputs(0, 0.0))
    s2.exitInitializationMode()
    s3.s.exitInitializationMode()
    t, compared = 0.0, 0
    for k, h in enumerate(sc.steps):
        tune = sc.tune.get(k, {})
        values = {**tune, **sc.inputs(k, t)}
        set2(values)
        s3.set(values)
        s2.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        s3.s.doStep(t, h)
        a, b = read2(s2), s3.read(order)
        if not np.array_equal(a, b):
            bad = [order[i] for i in np.flatnonzero(a != b)[:5]]
            pytest.fail(f"{sc.name}: step {k} (t = {t + h}): {bad} differ between FMI 2.0 and FMI 3.0")
        compared += a.size
        t += h
    assert compared > 0
    for s in (s2, s3.s):
        s.terminate()
        s.freeInstance()
