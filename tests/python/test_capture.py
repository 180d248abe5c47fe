"""The capture co-simulation (examples/capture_cosim.py, docs/model.md sections 11-12):
TumblingTarget -> FreeFloatingServicer <-> AttitudeControl, the grasp as an event."""

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import fmu_path


def test_the_capture_runs_in_fmpy_and_libcosim_bit_for_bit(tmp_path):
    """Approach, grasp at 3 s, detumble: the two masters agree bit for bit, the target comes to
    rest, and no force acts on the stack after the grasp (its linear momentum is constant to
    round-off: 1e-9 N·s against a momentum of ~1e-3 N·s carried by ~300 kg)."""
    from ffs import capture

    s = capture.main(["--out", str(tmp_path), "--stop", "10"])
    assert s["max_diff"] == 0.0
    assert 0.0 < s["time_to_rest"] < 5.0, s
    assert s["impulse"] > 0.0 and s["peak_force"] > 0.0
    assert s["linear_momentum_drift"] < 1e-9, s
    # The wheels take the angular momentum: the AOCS integrates them with the rate it sampled
    # at each 10 ms step, which leaves 1e-6 N·m·s of a 0.04 N·m·s budget (measured 3e-5).
    assert s["angular_momentum_drift"] < 1e-3 * s["target_angular_momentum"], s
    for f in ("rates.png", "wrench.png", "torques.png", "wheels.png", "capture.csv", "results.md"):
        assert (tmp_path / f).stat().st_size > 0, f
    text = (tmp_path / "results.md").read_text()
    assert "time to rest after the grasp" in text and "peak grasp force" in text


def test_the_sweep_runs_on_dask(tmp_path):
    """Two tumble rates and one inertia on a LocalCluster: a faster tumble takes a larger grasp
    load and more wheel momentum."""
    from ffs import capture

    rows = capture.sweep(8.0, 0.01, 3.0, rates=(1.0, 4.0), scales=(1.0,))
    capture.write_sweep(tmp_path, rows)
    slow, fast = rows
    assert fast["peak_wheel_momentum"] > slow["peak_wheel_momentum"]
    assert fast["peak_torque"] > slow["peak_torque"]
    table = [line for line in (tmp_path / "sweep.md").read_text().splitlines() if line.startswith("| ")]
    assert len(table) == 1 + 2, table  # the header and one row per case


def slave(path, tmp_path):
    md = read_model_description(str(path))
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(path), str(tmp_path / "u")), modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="aocs")
    return md, s


def test_the_attitude_control_holds_with_limited_wheels(tmp_path):
    """At rest and turned by 0.2 rad about x: the PD torque is limited to wheel.maxTorque, the
    wheels store exactly −∫τ (no rate, no gyroscopic term), and the torque of a step is the
    command of the step before (one step of computation delay)."""
    path = fmu_path("AttitudeControl")
    md, s = slave(path, tmp_path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    q = [np.cos(0.1), np.sin(0.1), 0.0, 0.0]
    s.setReal([vr[f"base.orientation[{i}]"] for i in range(1, 5)], q)
    s.exitInitializationMode()
    torque = [vr[f"actuation.torque[{i}]"] for i in (1, 2, 3)]
    wheels = [vr[f"wheel.momentum[{i}]"] for i in (1, 2, 3)]
    assert s.getReal(torque) == [-1.0, 0.0, 0.0]  # -20 * 0.2 clipped to 1 N·m
    for k in range(10):
        s.doStep(k * 0.01, 0.01)
    assert s.getReal(wheels)[0] == pytest.approx(0.1, abs=1e-15)
    s.terminate()
    s.freeInstance()


def test_fmutool_checks_the_attitude_control_compliant():
    from test_importers import fmutool

    rc, out, _ = fmutool(fmu_path("AttitudeControl"))
    assert rc == 0 and "compliant" in out.lower(), out[-2000:]


def test_a_state_serialized_across_the_grasp_continues_bit_for_bit(servicer):
    """fmi2SerializeFMUstate before and after the grasp, deserialized into a fresh instance: the
    run goes on bit for bit (the grasp, the payload in the plant and the held pose are saved);
    a release is refused and changes nothing."""
    from conftest import init

    u = servicer
    outs = [v for v in u.md.modelVariables if v.causality == "output" and v.type == "Real"]
    vrs = [v.valueReference for v in outs]
    twist = {"target.velocity[1]": 0.01, "target.angularVelocity[2]": 0.03, "target.angularVelocity[3]": -0.02}

    def start():
        s = u.slave()
        init(s, integers={"trajectory": 0, "controller": 2}, vr=u.vr)
        s.setReal([u.vr[n] for n in twist], list(twist.values()))
        s.doStep(0.0, 0.2)
        return s

    def run(s, t, n):
        rows = []
        for _ in range(n):
            s.doStep(t, 0.01)
            t += 0.01
            rows.append(s.getReal(vrs))
        return rows

    for grasp_first in (False, True):
        s = start()
        s.setBoolean([u.vr["grasp"]], [True])
        t = 0.2
        if grasp_first:
            run(s, t, 5)
            t += 0.05
            assert s.getBoolean([u.vr["grasped"]]) == [True]
        state = s.serializeFMUstate(s.getFMUstate())
        expected = run(s, t, 100)
        b = start()
        b.setFMUstate(b.deSerializeFMUstate(state))
        assert run(b, t, 100) == expected, f"grasped before saving: {grasp_first}"
        from fmpy.fmi1 import FMICallException

        b.setBoolean([u.vr["grasp"]], [False])
        before = b.getReal(vrs)
        with pytest.raises(FMICallException):
            b.doStep(t + 1.0, 0.01)
        assert "releasing it is not supported" in u.messages[-1][2], u.messages[-1]
        assert b.getReal(vrs) == before
        s.freeInstance()
        b.freeInstance()
