"""FreeFloatingServicer.fmu through fmpy: validation, the default run, every mode, inputs that
drive the target, several instances and threads, FMU state (also across processes), illegal
call sequences and bad input, communication-step independence."""

import json
import math
import pathlib
import subprocess
import sys
import threading

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

from conftest import expect_error, init

OUTPUTS = (
    [f"tau[{i}]" for i in range(1, 8)]
    + [f"tauJoint[{i}]" for i in range(1, 8)]
    + [f"q[{i}]" for i in range(1, 8)]
    + [f"qd[{i}]" for i in range(1, 8)]
    + [f"{g}[{i}]" for g in ("base.position", "base.velocity", "base.angularVelocity", "ee.position",
                             "error.position", "error.orientation", "momentum.linear", "momentum.angular",
                             "reference.position") for i in range(1, 4)]
    + [f"{g}[{i}]" for g in ("base.orientation", "ee.orientation", "reference.orientation") for i in range(1, 5)]
    + ["singularity.sigmaMin"]
)


def norm3(r, group):
    return np.sqrt(sum(r[f"{group}[{i}]"] ** 2 for i in (1, 2, 3)))


def test_validate_fmu_reports_no_problems(servicer_fmu):
    assert validate_fmu(str(servicer_fmu)) == []


def test_model_description_is_the_contract(servicer):
    md = servicer.md
    assert md.modelName == "FreeFloatingServicer"
    assert md.coSimulation.modelIdentifier == "FreeFloatingServicer"
    cs = md.coSimulation
    assert cs.canHandleVariableCommunicationStepSize and cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert not cs.canBeInstantiatedOnlyOncePerProcess
    v = {x.name: x for x in md.modelVariables}
    for name in OUTPUTS:
        assert v[name].causality == "output", name
    for name in ["target.position[3]", "target.orientation[4]", "target.angularAcceleration[3]", "tauCommand[7]", "Fe[6]"]:
        assert v[name].causality == "input", name
    assert v["controller"].start == "1" and v["controller"].type == "Integer"
    assert v["flexibleJoints"].type == "Boolean" and v["urdf"].type == "String" and v["urdf"].start == "servicer.urdf"
    assert v["jt.Kp[1]"].variability == "tunable" and v["q0[1]"].variability == "fixed"
    # Input start values: the initial flange pose of the default model.
    assert float(v["target.position[1]"].start) == pytest.approx(0.01 * math.sin(0.6), abs=1e-12)
    assert float(v["target.position[3]"].start) == pytest.approx(0.91 + 0.79 * math.cos(0.6) + 0.078, abs=1e-12)
    assert float(v["target.orientation[1]"].start) == pytest.approx(1.0, abs=1e-12)
    assert v["momentum.angular[1]"].unit == "kg.m2/s" and v["tau[1]"].unit == "N.m"
    names = set(v)
    for n in names:  # no name is both a variable and the prefix of others
        base = n.split("[")[0]
        assert not any(m.startswith(base + ".") for m in names), n


def test_default_run_is_finite_and_conserves_momentum(servicer_fmu):
    r = simulate_fmu(str(servicer_fmu), stop_time=12.0, output_interval=1e-3, output=OUTPUTS)
    assert len(r) == 12001 and r["time"][-1] == pytest.approx(12.0)
    for name in OUTPUTS:
        assert np.all(np.isfinite(r[name])), name
    # Zero initial momentum; the plant integrates all 13 dof, nothing enforces this but physics.
    for g in ("momentum.linear", "momentum.angular"):
        assert norm3(r, g).max() < 1e-9, g
    err = norm3(r, "error.position")
    print(f"default run (JT, flexible): max |error.position| = {err.max():.3e} m")
    assert 1e-5 < err.max() < 5e-3  # it tracks, and the error is real (not identically 0)
    assert norm3(r, "base.position")[-1] > 1e-3  # the base reacts


@pytest.mark.parametrize("controller", [0, 1, 2])
@pytest.mark.parametrize("flexible", [False, True])
@pytest.mark.parametrize("trajectory", [0, 1])
def test_every_mode_simulates(servicer_fmu, controller, flexible, trajectory):
    r = simulate_fmu(
        str(servicer_fmu),
        stop_time=3.0,
        output_interval=1e-2,
        start_values={"controller": controller, "flexibleJoints": flexible, "trajectory": trajectory,
                      "maneuver.start": 0.2, "maneuver.duration": 2.0},
        output=OUTPUTS,
    )
    for name in OUTPUTS:
        assert np.all(np.isfinite(r[name])), name
    moved = np.ptp(r["ee.position[1]"])
    if controller != 0 and trajectory == 1:
        assert moved > 0.05, "the built-in manoeuvre moves the flange 0.15 m in x"
        assert norm3(r, "error.position").max() < 0.03  # paper speed: JT flexible reaches ~1 cm
    else:
        assert moved < 1e-9, "holding the initial pose (or zero torque) keeps the flange still"


def test_input_signals_drive_the_target(servicer_fmu):
    t = np.arange(0.0, 6.0001, 0.01)
    p0 = np.array([0.01 * math.sin(0.6), 0.0, 0.91 + 0.79 * math.cos(0.6) + 0.078])
    amp, w = 0.03, 2 * math.pi * 0.25
    signals = np.zeros(len(t), dtype=[("time", float), ("target.position[1]", float), ("target.velocity[1]", float),
                                      ("target.acceleration[1]", float), ("target.position[2]", float),
                                      ("target.position[3]", float), ("target.orientation[1]", float)])
    signals["time"] = t
    signals["target.position[1]"] = p0[0] + amp * np.sin(w * t)
    signals["target.velocity[1]"] = amp * w * np.cos(w * t)
    signals["target.acceleration[1]"] = -amp * w * w * np.sin(w * t)
    signals["target.position[2]"] = p0[1]
    signals["target.position[3]"] = p0[2]
    signals["target.orientation[1]"] = 1.0
    for controller, bound in [(1, 3e-3), (2, 1e-3)]:
        r = simulate_fmu(str(servicer_fmu), stop_time=6.0, output_interval=1e-2, input=signals,
                         start_values={"trajectory": 0, "controller": controller, "flexibleJoints": False},
                         output=["ee.position[1]", "error.position[1]", "reference.position[1]"])
        want = p0[0] + amp * np.sin(w * r["time"])
        late = r["time"] > 2.0
        dev = np.abs(r["ee.position[1]"] - want)[late].max()
        print(f"controller {controller}: flange follows a ±{amp} m input target to {dev:.2e} m")
        assert np.ptp(r["ee.position[1]"]) > 1.5 * amp, "the flange must follow the moving target"
        assert dev < bound, f"controller {controller} tracks the input target to {dev:e} m"
        # The reference output is the sampled input.
        assert np.abs(r["reference.position[1]"] - want)[late].max() < amp * w * 0.011


def run_slave(u, name, params, steps, h=1e-2):
    s = u.slave(name)
    init(s, reals=params, vr=u.vr)
    vrs = [u.vr[n] for n in OUTPUTS]
    out, t = [], 0.0
    for _ in range(steps):
        s.doStep(t, h)
        t += h
        out.append(s.getReal(vrs))
    s.terminate()
    s.freeInstance()
    return out


def test_two_instances_at_once_and_on_two_threads(servicer):
    pa, pb = {"maneuver.duration": 2.0}, {"jt.Kp[1]": 500.0, "maneuver.start": 0.5}
    alone_a = run_slave(servicer, "a", pa, 150)
    alone_b = run_slave(servicer, "b", pb, 150)
    assert alone_a != alone_b
    a, b = servicer.slave("A"), servicer.slave("B")
    init(a, reals=pa, vr=servicer.vr)
    init(b, reals=pb, vr=servicer.vr)
    vrs = [servicer.vr[n] for n in OUTPUTS]
    t = 0.0
    for k in range(150):
        a.doStep(t, 1e-2)
        b.doStep(t, 1e-2)
        t += 1e-2
        assert a.getReal(vrs) == alone_a[k]
        assert b.getReal(vrs) == alone_b[k]
    a.freeInstance()
    b.freeInstance()
    results = {}
    threads = [threading.Thread(target=lambda n, p: results.__setitem__(n, run_slave(servicer, n, p, 150)), args=(n, p))
               for n, p in (("a", pa), ("b", pb))]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert results["a"] == alone_a and results["b"] == alone_b


CONTINUE = r"""
import json, sys
sys.path.insert(0, sys.argv[1])
from conftest import Unpacked
from fmpy import extract
import tempfile
d = tempfile.mkdtemp()
extract(sys.argv[2], d)
u = Unpacked(sys.argv[2], d)
s = u.slave("other process")
state = s.deSerializeFMUstate(open(sys.argv[3], "rb").read())
s.setFMUstate(state)
names = json.loads(sys.argv[4])
t = float(sys.argv[5])
out = []
for _ in range(50):
    s.doStep(t, 1e-2)
    t += 1e-2
    out.append([v.hex() for v in s.getReal([u.vr[n] for n in names])])
print(json.dumps(out))
"""


def test_fmu_state_round_trip_bit_for_bit_also_in_another_process(servicer, tmp_path):
    s = servicer.slave()
    init(s, vr=servicer.vr)
    vrs = [servicer.vr[n] for n in OUTPUTS]
    t = 0.0
    for _ in range(137):
        s.doStep(t, 1e-2)
        t += 1e-2
    s.doStep(t, 3.7e-3)  # between grid points
    t += 3.7e-3
    state = s.getFMUstate()
    t_saved = t
    ref = []
    for _ in range(50):
        s.doStep(t, 1e-2)
        t += 1e-2
        ref.append(s.getReal(vrs))
    s.setFMUstate(state)
    t = t_saved
    for want in ref:
        s.doStep(t, 1e-2)
        t += 1e-2
        assert s.getReal(vrs) == want
    data = bytes(s.serializeFMUstate(state))
    path = tmp_path / "state.bin"
    path.write_bytes(data)
    proc = subprocess.run(
        [sys.executable, "-c", CONTINUE, str(pathlib.Path(__file__).parent), str(servicer.fmu), str(path),
         json.dumps(OUTPUTS), repr(t_saved)],
        capture_output=True, text=True, timeout=120,
    )
    assert proc.returncode == 0, proc.stderr
    other = [[float.fromhex(x) for x in row] for row in json.loads(proc.stdout.strip().splitlines()[-1])]
    assert other == ref, "a state loaded by another process continues bit for bit"
    # Corrupted and truncated buffers are rejected with fmi2Error.
    fresh = servicer.expect_bad_states_refused(s, data, len(data) // 3, 0x01, 3)
    s.freeFMUstate(state)
    s.freeInstance()
    fresh.freeInstance()


def test_illegal_sequences_and_bad_values(servicer):
    u = servicer
    s = u.slave()
    expect_error(u, lambda: s.doStep(0.0, 1e-3), "not allowed in state instantiated")
    s.reset()
    init(s, vr=u.vr)
    expect_error(u, lambda: s.setReal([u.vr["q0[2]"]], [0.1]), "`q0[2]` is fixed")
    s.reset()
    init(s, vr=u.vr)
    s.setReal([u.vr["jt.Kp[1]"]], [900.0])  # tunable: allowed between steps
    s.doStep(0.0, 1e-2)
    assert s.getReal([u.vr["jt.Kp[1]"]]) == [900.0]
    expect_error(u, lambda: s.getReal([999999]), "unknown value reference 999999")
    s.reset()  # back to the start values: parameters, time, state
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()  # (getReal is not allowed in the instantiated state)
    assert s.getReal([u.vr["jt.Kp[1]"]]) == [1000.0]
    s.reset()
    init(s, vr=u.vr)
    expect_error(u, lambda: s.doStep(0.0, -1e-3), "communicationStepSize must be >= 0")
    s.reset()
    init(s, vr=u.vr)
    expect_error(u, lambda: s.setReal([u.vr["target.position[1]"]], [float("nan")]), "must be finite")
    s.freeInstance()


def test_zero_target_quaternion_is_rejected_and_loses_nothing(servicer):
    u = servicer
    s = u.slave()
    init(s, integers={"trajectory": 0}, vr=u.vr)
    s.doStep(0.0, 1e-2)
    before = s.getReal([u.vr[n] for n in OUTPUTS])
    state = s.getFMUstate()
    s.setReal([u.vr[f"target.orientation[{i}]"] for i in (1, 2, 3, 4)], [0.0, 0.0, 0.0, 0.0])
    expect_error(u, lambda: s.doStep(1e-2, 1e-2), "quaternion")
    s.setFMUstate(state)  # the standard's way out of the error state
    assert s.getReal([u.vr[n] for n in OUTPUTS]) == before
    s.doStep(1e-2, 1e-2)
    s.freeFMUstate(state)
    s.freeInstance()


def test_invalid_parameters_are_named(servicer):
    u = servicer
    # Outside the range declared in modelDescription.xml: refused when set, naming the variable,
    # its range and the value, and nothing is written.
    for setter, needle in [
        (lambda s: s.setInteger([u.vr["controller"]], [7]), "`controller` must be in [0, 2], received 7"),
        (lambda s: s.setReal([u.vr["joint.stiffness[3]"]], [-1.0]), "`joint.stiffness[3]` must be in [1, 10000000000], received -1"),
        (lambda s: s.setReal([u.vr["maneuver.duration"]], [0.0]), "`maneuver.duration` must be in [0.001, 1000000000], received 0"),
        (lambda s: s.setReal([u.vr["maneuver.displacement[1]"]], [1e308]), "`maneuver.displacement[1]` must be in [-10, 10]"),
    ]:
        s = u.initializing()
        expect_error(u, lambda: setter(s), needle)
        s.freeInstance()
    # In range, but inconsistent with another parameter: refused at initialization.
    s = u.initializing()
    s.setReal([u.vr["integrationStep"]], [3e-4])
    expect_error(u, s.exitInitializationMode, "integrationStep")
    assert "must divide controlPeriod" in u.last_error()
    s.freeInstance()
    # Tunable gains are checked when set between steps too, and the instance goes on after a
    # restore (the value was not written).
    s = u.slave()
    init(s, vr=u.vr)
    state = s.getFMUstate()
    expect_error(u, lambda: s.setReal([u.vr["jt.Kp[1]"]], [-5.0]), "`jt.Kp[1]` must be in [0, inf], received -5")
    s.setFMUstate(state)
    assert s.getReal([u.vr["jt.Kp[1]"]]) == [1000.0]
    s.doStep(0.0, 1e-3)
    s.freeInstance()


def test_missing_and_malformed_urdf(servicer):
    u = servicer
    s = u.initializing()
    s.setString([u.vr["urdf"]], ["no_such_robot.urdf"])
    expect_error(u, s.exitInitializationMode, "no_such_robot.urdf")
    assert "cannot be read" in u.last_error()
    s.freeInstance()
    broken = pathlib.Path(u.dir) / "resources" / "broken.urdf"
    broken.write_text("<robot name='x'><link name='a'>")
    s = u.initializing()
    s.setString([u.vr["urdf"]], ["broken.urdf"])
    expect_error(u, s.exitInitializationMode, "malformed URDF")
    s.freeInstance()


def test_urdf_warning_reaches_the_log(servicer):
    """The shipped paper data (link 4 breaks the triangle inequality) is documented and gives no
    warning in every run; a user URDF with such an inertia is warned about, naming the link."""
    s = servicer.slave()
    init(s, vr=servicer.vr)
    assert not any("triangle" in m for (_, _, m) in servicer.messages), servicer.messages
    s.freeInstance()
    md = servicer.md
    assert "triangle inequality" in next(v.description for v in md.modelVariables if v.name == "urdf")
    res = pathlib.Path(servicer.dir) / "resources"
    text = (res / "servicer.urdf").read_text()
    assert 'mass value="4.1"' in text
    (res / "mine.urdf").write_text(text.replace('mass value="4.1"', 'mass value="4.2"'))
    s = servicer.initializing()
    s.setString([servicer.vr["urdf"]], ["mine.urdf"])
    s.exitInitializationMode()
    warnings = [m for (st, _, m) in servicer.messages if st == 1 and "triangle" in m]
    assert warnings and "link4" in warnings[0], servicer.messages
    s.freeInstance()


def test_communication_step_does_not_change_outputs(servicer_fmu):
    kw = dict(stop_time=3.0, start_values={"maneuver.start": 0.2, "maneuver.duration": 2.0}, output=OUTPUTS)
    fine = simulate_fmu(str(servicer_fmu), output_interval=1e-3, **kw)
    coarse = simulate_fmu(str(servicer_fmu), output_interval=1e-2, **kw)
    idx = np.searchsorted(fine["time"], coarse["time"])
    np.testing.assert_allclose(fine["time"][idx], coarse["time"], atol=1e-12)
    worst = max(np.abs(fine[n][idx] - coarse[n]).max() for n in OUTPUTS)
    print(f"1 ms vs 10 ms communication steps: largest difference {worst:.2e}")
    assert worst < 1e-12
