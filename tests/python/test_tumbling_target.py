"""TumblingTarget.fmu through fmpy: validation, simulation against the closed form, illegal
call sequences, FMU state, several instances, communication-step independence."""

import math
import threading

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi2 import fmi2LastSuccessfulTime
from fmpy.validation import validate_fmu

from conftest import expect_error, init

GRASP = ["position", "orientation", "velocity", "angularVelocity", "acceleration", "angularAcceleration"]


def rotation(axis, angle):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + math.sin(angle) * K + (1 - math.cos(angle)) * K @ K


def expected(t, axis=(0, 0.6, 0.8), rate=math.radians(2), center=(0.6, 0, 1.4), offset=(-0.5, 0, 0.2)):
    """Independent closed form (Rodrigues) of the default tumble without spin."""
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    r = rotation(a, rate * t) @ np.asarray(offset)
    w = rate * a
    v = np.cross(w, r)
    q = np.concatenate([[math.cos(rate * t / 2)], a * math.sin(rate * t / 2)])
    return {
        "position": np.asarray(center) + r,
        "orientation": q,
        "velocity": v,
        "angularVelocity": w,
        "acceleration": np.cross(w, v),
        "angularAcceleration": np.zeros(3),
    }


def columns(result, group, n):
    return np.stack([result[f"grasp.{group}[{i}]"] for i in range(1, n + 1)], axis=1)


def test_validate_fmu_reports_no_problems(tumbling_fmu):
    assert validate_fmu(str(tumbling_fmu)) == []


def test_model_description_names_and_units(tumbling):
    md = tumbling.md
    assert md.coSimulation.canGetAndSetFMUstate and md.coSimulation.canSerializeFMUstate
    assert md.coSimulation.canHandleVariableCommunicationStepSize
    assert not md.coSimulation.canBeInstantiatedOnlyOncePerProcess
    assert not md.coSimulation.providesDirectionalDerivative
    units = {v.name: v.unit for v in md.modelVariables}
    assert units["grasp.position[1]"] == "m" and units["grasp.angularVelocity[3]"] == "rad/s"
    assert [c.name for c in md.logCategories] == ["logEvents", "logWarnings", "logErrors", "logAll"]
    # every servicer target input has a grasp output of the same shape
    for g, n in zip(GRASP, [3, 4, 3, 3, 3, 3]):
        assert f"grasp.{g}[{n}]" in tumbling.vr and f"grasp.{g}[{n + 1}]" not in tumbling.vr


def test_simulation_matches_the_closed_form(tumbling_fmu):
    r = simulate_fmu(str(tumbling_fmu), stop_time=12.0, output_interval=0.01)
    assert r["time"][-1] == pytest.approx(12.0)
    for k in [0, 1, 599, len(r) - 1]:
        e = expected(r["time"][k])
        for g, n in zip(GRASP, [3, 4, 3, 3, 3, 3]):
            got = columns(r, g, n)[k]
            assert np.all(np.isfinite(got))
            np.testing.assert_allclose(got, e[g], rtol=0, atol=1e-12, err_msg=f"{g} at t={r['time'][k]}")


def test_parameters_change_the_motion(tumbling_fmu):
    r = simulate_fmu(
        str(tumbling_fmu),
        stop_time=3.0,
        output_interval=0.1,
        start_values={"tumble.rate": 0.3, "tumble.axis[1]": 1.0, "tumble.axis[2]": 0.0, "tumble.axis[3]": 0.0},
    )
    e = expected(3.0, axis=(1, 0, 0), rate=0.3)
    np.testing.assert_allclose(columns(r, "position", 3)[-1], e["position"], atol=1e-12)


def test_communication_step_does_not_change_outputs(tumbling_fmu):
    fine = simulate_fmu(str(tumbling_fmu), stop_time=2.0, output_interval=0.001)
    coarse = simulate_fmu(str(tumbling_fmu), stop_time=2.0, output_interval=0.01)
    idx = np.searchsorted(fine["time"], coarse["time"] - 1e-9)
    np.testing.assert_allclose(fine["time"][idx], coarse["time"], atol=1e-9)
    for g, n in zip(GRASP, [3, 4, 3, 3, 3, 3]):
        np.testing.assert_allclose(columns(fine, g, n)[idx], columns(coarse, g, n), rtol=0, atol=1e-12)


def test_do_step_before_initialization_is_an_error(tumbling):
    s = tumbling.slave()
    expect_error(tumbling, lambda: s.doStep(0.0, 0.1), "fmi2DoStep: not allowed in state instantiated")
    s.reset()  # recovers
    init(s)
    s.doStep(0.0, 0.1)
    s.terminate()
    s.freeInstance()


def test_bad_value_reference_is_an_error(tumbling):
    s = tumbling.slave()
    init(s)
    expect_error(tumbling, lambda: s.getReal([123456]), "unknown value reference 123456")
    s.freeInstance()


def test_negative_step_is_an_error(tumbling):
    s = tumbling.slave()
    init(s)
    expect_error(tumbling, lambda: s.doStep(0.0, -0.01), "communicationStepSize must be >= 0, received -0.01")
    s.freeInstance()


def test_nan_and_inf_are_rejected(tumbling):
    for bad in [float("nan"), float("inf")]:
        s = tumbling.slave()
        expect_error(tumbling, lambda: s.setReal([tumbling.vr["center[1]"]], [bad]), "must be finite")
        s.freeInstance()


def test_fixed_parameter_after_initialization_is_an_error(tumbling):
    s = tumbling.slave()
    init(s)
    expect_error(tumbling, lambda: s.setReal([tumbling.vr["tumble.rate"]], [0.1]), "`tumble.rate` is fixed")
    s.freeInstance()


def test_wrong_guid_gives_null_and_a_message(tumbling):
    with pytest.raises(Exception, match="Failed to instantiate"):
        tumbling.slave(guid="{12345678-0000-0000-0000-000000000000}")
    assert "unknown fmuGUID" in tumbling.last_error()


def test_fmu_state_round_trip_continues_bit_for_bit(tumbling):
    s = tumbling.slave()
    init(s)
    vrs = [tumbling.vr[f"grasp.{g}[1]"] for g in GRASP]
    t, h = 0.0, 0.37
    for _ in range(3):
        s.doStep(t, h)
        t += h
    state = s.getFMUstate()
    t_saved = t
    ref = []
    for _ in range(4):
        s.doStep(t, h)
        t += h
        ref.append(s.getReal(vrs))
    s.setFMUstate(state)
    t = t_saved
    for want in ref:
        s.doStep(t, h)
        t += h
        assert s.getReal(vrs) == want
    # serialize → bytes → another instance (as another process would)
    data = bytes(s.serializeFMUstate(state))
    other = tumbling.slave("other")
    st2 = other.deSerializeFMUstate(data)
    other.setFMUstate(st2)
    assert other.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(t_saved)
    t = t_saved
    for want in ref:
        other.doStep(t, h)
        t += h
        assert other.getReal(vrs) == want
    # corrupted and truncated buffers are rejected
    third = tumbling.expect_bad_states_refused(other, data, len(data) // 2, 0xFF, 5, fresh="third")
    s.freeFMUstate(state)
    for x in (s, other, third):
        x.freeInstance()


def run_alone(tumbling, name, rate, steps=200):
    s = tumbling.slave(name)
    s.setReal([tumbling.vr["tumble.rate"]], [rate])
    init(s)
    t = 0.0
    for _ in range(steps):
        s.doStep(t, 0.05)
        t += 0.05
    out = s.getReal([tumbling.vr["grasp.position[1]"], tumbling.vr["grasp.position[2]"]])
    s.freeInstance()
    return out


def test_two_instances_at_once_are_independent(tumbling):
    a, b = tumbling.slave("a"), tumbling.slave("b")
    a.setReal([tumbling.vr["tumble.rate"]], [0.2])
    b.setReal([tumbling.vr["tumble.rate"]], [-0.1])
    init(a)
    init(b)
    t = 0.0
    for _ in range(200):  # interleaved
        a.doStep(t, 0.05)
        b.doStep(t, 0.05)
        t += 0.05
    vrs = [tumbling.vr["grasp.position[1]"], tumbling.vr["grasp.position[2]"]]
    pa, pb = a.getReal(vrs), b.getReal(vrs)
    a.freeInstance()
    b.freeInstance()
    assert pa == run_alone(tumbling, "a1", 0.2)
    assert pb == run_alone(tumbling, "b1", -0.1)
    assert pa != pb


def test_instances_on_two_threads(tumbling):
    results = {}

    def work(rate):
        results[rate] = run_alone(tumbling, f"t{rate}", rate, steps=2000)

    threads = [threading.Thread(target=work, args=(r,)) for r in (0.05, 0.15)]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert results[0.05] == run_alone(tumbling, "s1", 0.05, steps=2000)
    assert results[0.15] == run_alone(tumbling, "s2", 0.15, steps=2000)


def test_log_messages_pass_percent_signs_verbatim(tumbling):
    # user text with printf conversions (%n would write memory) must reach the log verbatim
    s = tumbling.slave("100%d%s")
    s.setDebugLogging(True, ["log%s%n%d"])  # unknown: ignored with a warning that quotes it verbatim
    assert tumbling.messages[-1][0] == 1 and 'unknown log category "log%s%n%d" ignored' in tumbling.messages[-1][2]
    s.freeInstance()


def test_debug_logging_categories(tumbling):
    s = tumbling.slave(logging_on=False)
    n = len(tumbling.messages)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    assert len(tumbling.messages) == n, "no event messages with debug logging off"
    s.setDebugLogging(True, ["logEvents"])
    s.exitInitializationMode()
    assert tumbling.messages[-1][1] == "logEvents"
    # An unknown category is ignored with a warning (FMI allows it); the instance goes on.
    s.setDebugLogging(True, ["logNothing"])
    status, category, message = tumbling.messages[-1]
    assert (status, category) == (1, "logWarnings") and 'unknown log category "logNothing" ignored' in message
    s.doStep(0.0, 0.1)
    s.freeInstance()


def test_a_turned_grasp_frame_turns_the_grasp_attitude_only(tumbling_fmu):
    """graspOrientation (given unnormalized) turns the grasp frame in the body: its attitude is
    the body's times it (quaternion product), the position, twist and acceleration unchanged."""
    names = [f"grasp.{g}[{i}]" for g in GRASP for i in range(1, 5 if g == "orientation" else 4)]
    plain = simulate_fmu(str(tumbling_fmu), stop_time=3.0, output_interval=0.5, output=names)
    turned = simulate_fmu(str(tumbling_fmu), stop_time=3.0, output_interval=0.5, output=names,
                          start_values={f"graspOrientation[{i + 1}]": v for i, v in enumerate([3.0, 0.0, 4.0, 0.0])})
    g = np.array([0.6, 0.0, 0.8, 0.0])
    for k in range(len(plain)):
        w, x, y, z = (plain[f"grasp.orientation[{i}]"][k] for i in range(1, 5))
        product = np.array([w * g[0] - x * g[1] - y * g[2] - z * g[3], w * g[1] + x * g[0] + y * g[3] - z * g[2],
                            w * g[2] - x * g[3] + y * g[0] + z * g[1], w * g[3] + x * g[2] - y * g[1] + z * g[0]])
        got = np.array([turned[f"grasp.orientation[{i}]"][k] for i in range(1, 5)])
        assert np.max(np.abs(got - product)) < 1e-15
    for n in names:
        if "orientation" not in n:
            assert np.array_equal(plain[n], turned[n]), n
