"""The facility twin through the packaged FMUs (ffs.facility, examples/facility_cosim.py, system
examples/facility.ssd, docs/model.md §8–10): BaseEmulator.fmu on its own, and in the loop with
FreeFloatingServicer.fmu on a prescribed base, in fmpy and in libcosim."""

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from ffs import facility as fac
from ffs.cosim import Fmu, callbacks
from ffs.fmus import names
from ffs.rotations import error_rotation, rotation_angle
from ffs.ssp import read_ssd


@pytest.fixture(scope="module")
def masters(fmu_dir):
    m = fac.Masters(fmu_dir)
    yield m
    m.close()


@pytest.fixture(scope="module")
def twin(masters):
    return fac.run_fmpy(masters)


@pytest.fixture(scope="module")
def free_floating(masters):
    return fac.run_free_floating(masters, 8.0)


def test_base_emulator_validates_and_declares_no_feedthrough(fmu_dir):
    fmu = fmu_dir / "BaseEmulator.fmu"
    assert validate_fmu(str(fmu)) == []
    md = read_model_description(str(fmu))
    assert md.coSimulation.modelIdentifier == "BaseEmulator"
    v = {x.name: x for x in md.modelVariables}
    assert {n for n, x in v.items() if x.causality == "input"} == set(names("q", 7) + names("qd", 7))
    for g, n in [("position", 3), ("orientation", 4), ("velocity", 3), ("angularVelocity", 3), ("acceleration", 3), ("angularAcceleration", 3)]:
        for name in names(f"base.{g}", n):
            assert v[name].causality == "output", name
    # the outputs depend on the state only: the loop with the servicer has no algebraic part
    assert all(u.dependencies == [] for u in md.outputs)
    assert v["urdf"].start == "servicer.urdf" and v["tracking.bandwidth"].unit == "Hz"
    # the servicer's side of the loop: q, qd on the state only; the base inputs reach tau and baseWrench
    srv = read_model_description(str(fmu_dir / "FreeFloatingServicer.fmu"))
    deps = {u.variable.name: [d.name for d in u.dependencies] for u in srv.outputs}
    assert deps["q[1]"] == [] and deps["qd[7]"] == []
    assert "baseMotion.acceleration[1]" in deps["tau[1]"] and "baseMotion.angularAcceleration[3]" in deps["baseWrench.torque[2]"]


def test_bad_emulator_parameters_are_refused_by_name(emulator):
    """A delay that is not a whole number of sample periods, or a zero initial attitude, is an
    fmi2Error at initialization whose message names the parameter."""
    from fmpy.fmi1 import FMICallException

    for name, value in [("tracking.delay", 0.0015), ("initial.orientation[1]", 0.0)]:
        s = emulator.initializing("bad")
        s.setReal([emulator.vr[name]], [value])
        with pytest.raises(FMICallException):
            s.exitInitializationMode()
        assert any(name.split("[")[0] in m for _, _, m in emulator.messages), (name, emulator.messages[-3:])
        s.freeInstance()


def test_the_ssd_closes_the_loop(fmu_dir):
    comps, conns = read_ssd(fac.SSD)
    assert set(comps) == {"servicer", "emulator"}
    assert comps["servicer"][1]["baseMode"] == 1 and comps["servicer"][1]["gravity[3]"] == -9.81
    emu = read_model_description(str(fmu_dir / "BaseEmulator.fmu"))
    srv = read_model_description(str(fmu_dir / "FreeFloatingServicer.fmu"))
    base_out = {v.name for v in emu.modelVariables if v.causality == "output" and v.name.startswith("base.")}
    wires = {(c[0], c[1], c[2], c[3]) for c in conns}
    assert {("emulator", o, "servicer", "baseMotion." + o[len("base."):]) for o in base_out} <= wires
    assert {("servicer", n, "emulator", n) for n in names("q", 7) + names("qd", 7)} <= wires
    assert len(wires) == len(base_out) + 14
    srv_inputs = {v.name for v in srv.modelVariables if v.causality == "input" and v.name.startswith("baseMotion.")}
    assert {c[3] for c in conns if c[2] == "servicer"} == srv_inputs
    for name, md in (("servicer", srv), ("emulator", emu)):
        params = {v.name for v in md.modelVariables if v.causality == "parameter"}
        assert set(comps[name][1]) <= params


def test_fmpy_and_libcosim_agree(twin, fmu_dir, tmp_path_factory):
    """Same FMUs, same values, same Jacobi order, same time arithmetic, and no feedthrough on the
    loop: bit-identical (measured 0); 1e-9 allows an ulp of time representation, amplified."""
    ssp = fac.pack_ssp(tmp_path_factory.mktemp("ssp"), fmu_dir)
    times, lc, status = fac.run_libcosim(ssp)
    assert status.current_time == pytest.approx(fac.STOP * 1e9)
    for n in fac.TRACE:
        assert np.all(np.isfinite(lc[n][1:]))
    assert fac.compare(twin[1], lc) <= fac.AGREE_TOL


def test_the_twin_agrees_with_the_free_floating_run(twin, free_floating):
    """Point 1 (docs/model.md §10): ideal tracking, no friction, exact g(q) in 1 g against the
    free-floating run in orbit: every difference is below what a two-period lag of the base would
    cause (the loop's own delay; tests/facility.rs shows they are first order in the period).
    Measured 9.5e-6 m (flange error), 2.7e-6 m (base), 1.4e-5 rad against 6.9e-5 m, 5.3e-6 m,
    3.9e-5 rad."""
    times, out = twin
    d, bounds = fac.agreement(times, out, free_floating)
    for k in ("error", "position", "attitude"):
        assert d[k].max() < bounds[k], (k, d[k].max(), bounds[k])
    # the base does move: the agreement is not that of two resting bases
    _, _, exc_p, exc_a = fac.base_error(out, free_floating)
    assert exc_p > 1e-2 and exc_a > 0.05
    # faithful emulation: the emulated system keeps (nearly) the zero momentum of the free robot,
    # against 150 kg · 2.7 mm/s ≈ 0.4 kg·m/s of base momentum during the manoeuvre
    m = fac.twin_metrics(times, out, 8.0)
    assert m["P_max"] < 1e-2 * 0.4


def test_the_comparison_can_tell_a_delayed_emulation(masters, free_floating):
    """The agreement check is not vacuous: with a 20 ms delay of the emulating robot the base
    misses the free-floating base by more than the two-period-lag bound."""
    times, out = fac.run_fmpy(masters, {"emulator": {"tracking.delay": 0.02}})
    d, bounds = fac.agreement(times, out, free_floating)
    assert d["position"].max() > 5 * bounds["position"]


def test_the_emulator_fmu_follows_a_free_floating_run(fmu_dir):
    """BaseEmulator.fmu fed with FreeFloatingServicer.fmu's joints (free floating, 1 ms) gives that
    run's base pose to 2e-9 m and 1e-8 rad (the Rust test's tolerance: second-order hold)."""
    ex = {n: Fmu.extract(fmu_dir / f"{n}.fmu") for n in ("FreeFloatingServicer", "BaseEmulator")}
    cb = callbacks()
    try:
        s = {}
        for n, e in ex.items():
            s[n] = FMU2Slave(guid=e.md.guid, unzipDirectory=e.dir, modelIdentifier=e.md.coSimulation.modelIdentifier, instanceName=n)
            s[n].instantiate(callbacks=cb)
            s[n].setupExperiment(startTime=0.0)
            s[n].enterInitializationMode()
            s[n].exitInitializationMode()
        srv, emu = s["FreeFloatingServicer"], s["BaseEmulator"]
        vs, ve = ex["FreeFloatingServicer"].vr, ex["BaseEmulator"].vr
        joints = [vs[n] for n in names("q", 7) + names("qd", 7)]
        ff_pose = [vs[n] for n in names("base.position", 3) + names("base.orientation", 4)]
        emu_in = [ve[n] for n in names("q", 7) + names("qd", 7)]
        emu_pose = [ve[n] for n in names("command.position", 3) + names("command.orientation", 4)]
        dp = da = 0.0
        for k in range(12000):
            emu.setReal(emu_in, srv.getReal(joints))
            t, h = k * 1e-3, 1e-3
            srv.doStep(t, h)
            emu.doStep(t, h)
            a, b = np.array(srv.getReal(ff_pose)), np.array(emu.getReal(emu_pose))
            dp = max(dp, float(np.linalg.norm(a[:3] - b[:3])))
            da = max(da, float(rotation_angle(error_rotation(b[None, 3:], a[None, 3:]))[0]))
        assert dp < 2e-9 and da < 1e-8, (dp, da)
        # the FMU state of the emulator restores its future bit for bit
        st = emu.getFMUstate()
        ref = []
        for k in range(12000, 12050):
            emu.doStep(k * 1e-3, 1e-3)
            ref.append(emu.getReal(emu_pose))
        emu.setFMUstate(st)
        for k, r in zip(range(12000, 12050), ref):
            emu.doStep(k * 1e-3, 1e-3)
            assert emu.getReal(emu_pose) == r
        emu.freeFMUstate(st)
        for x in s.values():
            x.terminate()
            x.freeInstance()
    finally:
        for e in ex.values():
            e.close()


def test_the_example_writes_its_figures_and_table(fmu_dir, tmp_path):
    summary, rows = fac.main(["--out", str(tmp_path), "--fmu-dir", str(fmu_dir), "--quick", "--jobs", "2"])
    for f in ("fig09_facility_reference.png", "fig10_facility_error.png", "fig11_facility_base.png",
              "facility_agreement.png", "coulomb_sweep.png", "delay_sweep.png"):
        assert (tmp_path / f).read_bytes()[:4] == b"\x89PNG", f
    text = (tmp_path / "results.md").read_text()
    assert "Facility twin" in text and "paper, measured" in text
    assert float(summary["engine_diff"]) <= fac.AGREE_TOL
    # friction raises the error monotonically from the frictionless twin (the sweep is physical)
    cs = sorted([r for r in rows if r["kind"] == "coulomb" and not r["failed"]], key=lambda r: r["value"])
    assert all(b["pos_track"] > a["pos_track"] for a, b in zip(cs, cs[1:]))
    assert len(rows) == len(fac.COULOMB_QUICK) + 2 * len(fac.DELAYS_QUICK)


def test_the_master_routes_one_output_to_two_fmus(masters):
    """ffs.cosim with a source that feeds two FMUs, so that its links sit apart in the master's
    value buffer (read into their own buffer, then scattered): the servicer's q[1] drives the
    emulator's q[1] (the SSD) and, added here, its own tauCommand[1] (not used by the JT
    controller). Read back after step k, each of the two inputs holds q[1] at t_k, bit for bit."""
    from ffs.cosim import simulate

    conns = masters.connections + [("servicer", "q[1]", "servicer", "tauCommand[1]")]
    record = {"servicer": ["q[1]", "tauCommand[1]"], "emulator": ["q[1]"]}
    _, tr = simulate(masters.fmus, 1.5, 1e-3, start=masters.params, connections=conns, record=record)
    q = tr["servicer"][:, 0]
    assert np.ptp(q) > 1e-5  # the joint moves: a wrong route would not go unnoticed
    assert np.array_equal(tr["servicer"][1:, 1], q[:-1])
    assert np.array_equal(tr["emulator"][1:, 0], q[:-1])
