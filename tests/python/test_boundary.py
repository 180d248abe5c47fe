"""The FMU boundary of FreeFloatingServicer.fmu (docs/model.md §5): inputs set before
fmi2DoStep(t_c, h) are the inputs at t_c, outputs that depend on them are direct feedthrough, and
a saved FMU state holds exactly what was set."""

import json
import pathlib

import numpy as np
import pytest

from conftest import init

REFERENCE = pathlib.Path(__file__).resolve().parents[1] / "reference" / "held_torque_reference.json"


def reals(s, u, names):
    return s.getReal([u.vr[n] for n in names])


def arr(name, n):
    return [f"{name}[{i}]" for i in range(1, n + 1)]


def held_torque_run(u, ref, H):
    """Controller 0, rigid joints, the reference's torques set before each fmi2DoStep(t_c, H)."""
    s = u.initializing()
    s.setInteger([u.vr["controller"]], [0])
    s.setBoolean([u.vr["flexibleJoints"]], [False])
    s.setReal([u.vr["integrationStep"]], [ref["rk4_step"]])
    s.exitInitializationMode()
    a, f, ph = (np.array(ref["tau_command"][k]) for k in ("amplitude", "frequency_hz", "phase"))
    records = {round(r["time"] / H): r for r in ref["cases"][f"{H:g}"]["on_time"]}
    late = {round(r["time"] / H): r for r in ref["cases"][f"{H:g}"]["late"]}
    worst, worst_late = np.zeros(3), 0.0
    groups = [slice(0, 7), slice(7, 14), slice(14, 17)]
    for k in range(round(ref["horizon"] / H)):
        t = k * H
        s.setReal([u.vr[n] for n in arr("tauCommand", 7)], list(a * np.sin(2 * np.pi * f * t + ph)))
        s.doStep(t, H)
        if k + 1 in records:
            got = np.array(reals(s, u, arr("q", 7) + arr("qd", 7) + arr("base.position", 3)))
            for table, which in ((records, "on"), (late, "late")):
                r = table[k + 1]
                want = np.array(r["q"] + r["qd"] + r["base_position"])
                d = np.array([np.max(np.abs(got[g] - want[g])) for g in groups])
                if which == "on":
                    worst = np.maximum(worst, d)
                else:
                    worst_late = max(worst_late, float(d.max()))
    s.freeInstance()
    return worst, worst_late


@pytest.mark.parametrize("H", [1e-3, 1e-2])
def test_held_torques_match_an_independent_integration(servicer, H):
    """Against Pinocchio (tests/reference/generate_held_torque_reference.py): the same URDF, the
    same torques held over each communication step, the same RK4 step of 0.1 ms, 2 s of motion
    with joint rates up to 26 rad/s. Both integrate the same equations with the same scheme, so
    they differ by round-off amplified along the trajectory: measured 6e-10 rad in q and 1.2e-8
    rad/s in qd (5e-10 of the rates) at 1 ms, 3e-10 and 1.2e-9 at 10 ms. The bound is the issue's
    1e-6 on every quantity (q in rad, qd in rad/s, base position in m). The old one-period delay
    (the "late" reference) is 0.4 rad/s away, so the test tells the two semantics apart."""
    ref = json.loads(REFERENCE.read_text())
    worst, worst_late = held_torque_run(servicer, ref, H)
    print(f"H = {H:g} s: max |FMU - Pinocchio| q {worst[0]:.2e} rad, qd {worst[1]:.2e} rad/s, "
          f"base {worst[2]:.2e} m; |FMU - late reference| = {worst_late:.2e}")
    assert worst.max() < 1e-6
    assert worst_late > 1e-2


def test_an_input_set_at_tc_shows_in_tau_before_the_step(servicer):
    u = servicer
    s = u.slave()
    init(s, integers={"controller": 0}, vr=u.vr)
    tau1 = u.vr["tauCommand[1]"]
    # At t = 0, before the first step: the input set now is the torque applied from t = 0.
    s.setReal([tau1], [1.0])
    assert reals(s, u, ["tau[1]"]) == [1.0]
    s.doStep(0.0, 5e-4)  # half a control period: the sample at 0 holds
    assert reals(s, u, ["tau[1]"]) == [1.0]
    s.setReal([tau1], [2.0])  # not a control instant: applies from the next one (1 ms)
    assert reals(s, u, ["tau[1]"]) == [1.0]
    s.doStep(5e-4, 5e-4)
    # t = 1 ms is a control instant and a communication point: the value set before the step
    # that starts here is what the controller samples, and tau shows it at once.
    assert reals(s, u, ["tau[1]"]) == [2.0]
    s.setReal([tau1], [3.0])
    assert reals(s, u, ["tau[1]"]) == [3.0]
    s.doStep(1e-3, 1e-3)
    s.setReal([tau1], [4.0])
    assert reals(s, u, ["tau[1]"]) == [4.0]
    s.freeInstance()

    # With the built-in trajectory off, the reference is the target set at t_c.
    s = u.slave()
    init(s, integers={"trajectory": 0}, vr=u.vr)
    s.doStep(0.0, 1e-3)
    p = u.vr["target.position[1]"]
    s.setReal([p], [0.123])
    assert reals(s, u, ["reference.position[1]"]) == [0.123]
    ee = reals(s, u, ["ee.position[1]"])[0]
    assert reals(s, u, ["error.position[1]"])[0] == pytest.approx(ee - 0.123, abs=1e-15)
    s.freeInstance()


def test_the_first_period_uses_the_inputs_set_before_the_first_step(servicer):
    u = servicer
    s = u.initializing()
    s.setInteger([u.vr["controller"]], [0])
    s.setReal([u.vr["tauCommand[2]"]], [0.5])  # in initialization mode
    s.exitInitializationMode()
    assert reals(s, u, ["tau[2]"]) == [0.5]
    s.setReal([u.vr["tauCommand[3]"]], [-0.25])  # after initialization, before the first step
    assert reals(s, u, ["tau[2]", "tau[3]"]) == [0.5, -0.25]
    s.doStep(0.0, 1e-3)
    s.setReal([u.vr["tauCommand[2]"], u.vr["tauCommand[3]"]], [0.0, 0.0])
    # the joints moved under the torques of the first period
    qd = reals(s, u, ["qd[2]", "qd[3]"])
    assert qd[0] > 0 and qd[1] < 0, qd
    s.freeInstance()


def test_model_structure_declares_the_feedthrough(servicer):
    md = servicer.md
    index = {v.name: i + 1 for i, v in enumerate(md.modelVariables)}
    inputs = {i + 1 for i, v in enumerate(md.modelVariables) if v.causality == "input"}
    # The base actuation acts through the integration only (docs/model.md section 11).
    actuation = {index[n] for n in arr("actuation.force", 3) + arr("actuation.torque", 3)}
    deps = {u.variable.name: u for u in md.outputs}
    for name in arr("tau", 7) + arr("tauJoint", 7) + arr("tauApplied", 7):
        assert {index[d.name] for d in deps[name].dependencies} == inputs - actuation, name
    # A pending grasp's sample is taken after it: the reference is then the held grasp pose.
    assert [d.name for d in deps["error.position[1]"].dependencies] == arr("target.position", 3) + ["grasp"]
    assert [d.name for d in deps["reference.orientation[4]"].dependencies] == arr("target.orientation", 4) + ["grasp"]
    assert deps["grasped"].dependencies == [] and deps["impact.linear[1]"].dependencies == []
    for name in arr("q", 7) + arr("base.position", 3) + arr("momentum.angular", 3) + ["singularity.sigmaMin"]:
        assert deps[name].dependencies == [], name
    params = {i + 1 for i, v in enumerate(md.modelVariables) if v.causality == "parameter"}
    initial = {u.variable.name: u for u in md.initialUnknowns}
    assert {index[d.name] for d in initial["q[1]"].dependencies} == params
    assert {index[d.name] for d in initial["tau[1]"].dependencies} == params | (inputs - actuation)


PENDING = [
    ("jt.Kp[1]", 1000.0, 3000.0),
    ("nullSpaceDamping", 1.0, 7.0),
    ("Fe[1]", 0.0, 5.0),
    ("target.position[1]", None, 0.3),
    ("tauCommand[1]", 0.0, 2.0),
]


@pytest.mark.parametrize("name,old,new", PENDING)
def test_a_saved_state_holds_what_was_set(servicer, name, old, new):
    """Set a value, save the state, set the old value back, restore: the run continues with the
    value that was set when the state was saved (before, the state held an older copy)."""
    u = servicer
    controller = 0 if name.startswith("tauCommand") else (2 if name.startswith("Fe") else 1)
    trajectory = 0 if name.startswith("target") else 1

    def run(restore):
        s = u.slave()
        init(s, integers={"controller": controller, "trajectory": trajectory}, vr=u.vr)
        s.doStep(0.0, 0.5)
        old_value = reals(s, u, [name])[0] if old is None else old
        s.setReal([u.vr[name]], [new])
        if restore:
            state = s.getFMUstate()
            s.setReal([u.vr[name]], [old_value])
            s.setFMUstate(state)
            assert reals(s, u, [name]) == [new]
        t = 0.5
        for _ in range(100):
            s.doStep(t, 0.01)
            t += 0.01
        out = reals(s, u, arr("q", 7) + arr("tau", 7))
        s.freeInstance()
        return out

    assert run(True) == run(False)


def test_a_state_saved_before_initialization_keeps_its_parameters(servicer):
    u = servicer
    s = u.slave()
    s.setupExperiment(startTime=0.0)
    s.setReal([u.vr["q0[2]"], u.vr["controlPeriod"], u.vr["joint.stiffness[1]"]], [0.7, 2e-3, 9000.0])
    s.setInteger([u.vr["controller"]], [2])
    state = s.getFMUstate()
    s.setReal([u.vr["q0[2]"], u.vr["controlPeriod"], u.vr["joint.stiffness[1]"]], [0.1, 1e-3, 12000.0])
    s.setInteger([u.vr["controller"]], [0])
    s.setFMUstate(state)
    s.enterInitializationMode()
    assert reals(s, u, ["q0[2]", "controlPeriod", "joint.stiffness[1]"]) == [0.7, 2e-3, 9000.0]
    assert s.getInteger([u.vr["controller"]]) == [2]
    s.exitInitializationMode()
    assert reals(s, u, ["q[2]"]) == [0.7]
    s.freeInstance()
    # ... and in initialization mode too
    s = u.initializing()
    s.setReal([u.vr["q0[4]"]], [-1.0])
    state = s.getFMUstate()
    s.setReal([u.vr["q0[4]"]], [-1.5])
    s.setFMUstate(state)
    s.exitInitializationMode()
    assert reals(s, u, ["q[4]"]) == [-1.0]
    s.freeInstance()


def test_a_diverging_step_is_discarded_and_rolled_back(servicer):
    """Huge gains make the loop diverge: fmi2Discard, the last successful time is the start of
    the step, and a restored state goes on."""
    u = servicer
    s = u.slave()
    init(s, vr=u.vr)
    s.doStep(0.0, 0.1)
    state = s.getFMUstate()
    s.setReal([u.vr[f"jt.Kp[{i}]"] for i in range(1, 4)], [1e9] * 3)
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import fmi2LastSuccessfulTime
    t = 0.1
    with pytest.raises(FMICallException) as e:
        for _ in range(2000):
            s.doStep(t, 1e-3)
            t += 1e-3
    assert e.value.status == 2, "fmi2Discard"
    assert "diverged" in u.messages[-1][2] or "not finite" in u.messages[-1][2], u.messages[-1]
    assert s.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(t, abs=1e-12)
    s.setFMUstate(state)
    s.doStep(0.1, 1e-3)
    s.freeInstance()


def test_one_call_does_bounded_work(servicer):
    u = servicer
    s = u.slave()
    init(s, vr=u.vr)
    state = s.getFMUstate()
    from fmpy.fmi1 import FMICallException
    with pytest.raises(FMICallException) as e:
        s.doStep(0.0, 1e6)
    assert e.value.status == 2
    assert "more than the 1000000 one call may do" in u.messages[-1][2], u.messages[-1]
    s.setFMUstate(state)
    s.doStep(0.0, 1.0)
    s.freeInstance()


FMPY_LOGGER = """
import gc, sys
from fmpy import simulate_fmu
from ffs.fmus import restore_fmpy_logger
fmu, restore = sys.argv[1], sys.argv[2] == "restore"
messages = []
for _ in range(3):
    simulate_fmu(fmu, stop_time=0.01, logger=lambda *a: messages.append(a[-1]), debug_logging=True)
if restore:
    restore_fmpy_logger()
gc.collect()
reuse = [bytearray(64) for _ in range(100000)]  # the freed callbacks' memory is reused
# Friction on rigid joints at the automatic step: the FMU warns, through fmpy's default logger.
simulate_fmu(fmu, stop_time=0.01, start_values={"flexibleJoints": False, "friction.coulomb[1]": 1.0})
print("logged", len(messages))
"""


def test_a_run_without_a_logger_after_one_with_a_logger_does_not_crash(servicer_fmu):
    """fmpy 0.3.32's native logger proxy keeps the callback of the last run with a logger, freed
    when that run returns: a later run without one calls freed memory at its first message
    (a segmentation fault, seen in the arms' campaign test). ffs.fmus.restore_fmpy_logger points
    the proxy back at fmpy's own logger; without it the same script crashes (shown, not
    asserted: it is fmpy's bug)."""
    import subprocess
    import sys

    runs = {mode: subprocess.run([sys.executable, "-c", FMPY_LOGGER, str(servicer_fmu), mode], capture_output=True,
                                 text=True, timeout=300) for mode in ("restore", "no-restore")}
    print("without the restore the script exits with", runs["no-restore"].returncode)
    assert runs["restore"].returncode == 0, runs["restore"].stderr[-2000:]
    assert "friction on rigid joints" in runs["restore"].stdout + runs["restore"].stderr
