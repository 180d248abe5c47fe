"""FMUs built for other arms by `fmu-build --urdf` (docs/arms.md): their interface is sized by
the arm, their closed loop matches Pinocchio's, the Cartesian laws track the manoeuvre scaled to
the arm's reach with momentum conserved, and what cannot be built or run is refused clearly."""

import json
import os
import re
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from ffs.fmus import restore_fmpy_logger

from conftest import FMU_DIR, REPO

ARMS = REPO / "tests" / "reference" / "arms"
REFERENCE = json.loads((ARMS / "closed_loop.json").read_text())["arms"]
# FFS_ARMS_LONG=1 adds the Panda, the iiwa, the UR10 and the 9-joint chain (four more builds) to
# every per-arm test, and the runs with the URDFs' friction (minutes each): README, "Slow checks".
LONG = os.environ.get("FFS_ARMS_LONG") == "1"
# The arms every per-arm test runs on.
TEST_ARMS = ["ur5", "xarm7", "rail_ur5", "chain12"] + (["panda", "iiwa", "ur10", "chain9"] if LONG else [])


def fmu_build(*args):
    # The arms' libraries with the ci profile: the release profile's code without its fat LTO
    # (Cargo.toml), a third of the build time; the shipped FMUs the tests load are release builds.
    return subprocess.run(
        ["cargo", "run", "--quiet", "--release", "-p", "fmu-build", "--", *map(str, args)],
        cwd=REPO, capture_output=True, text=True, timeout=1800, env={**os.environ, "FFS_ARM_PROFILE": "ci"},
    )


def build(urdf, name, *extra):
    r = fmu_build("--urdf", urdf, "--name", name, *extra)
    assert r.returncode == 0, r.stderr[-3000:]
    return FMU_DIR / f"{name}.fmu"


@pytest.fixture(scope="module")
def arm_fmus():
    """The FMUs of the reference arms (the first build compiles the dependencies for the arms'
    target folder, minutes; each later one one to three). The default run builds one arm of each
    kind: six revolute joints (UR5), seven (xArm7), a prismatic joint (the UR5 on a rail) and
    twelve (the test chain); FFS_ARMS_LONG=1 adds the Panda, the iiwa, the UR10 and the 9-joint
    chain."""
    built = {"ur5": build(ARMS / "ur5.urdf", "Ur5Servicer", "--parameters", REPO / "tests" / "arms" / "ur5.toml")}
    for name, model in (("xarm7", "Xarm7Servicer"), ("rail_ur5", "RailUr5Servicer")):
        built[name] = build(ARMS / f"{name}.urdf", model)
    if LONG:
        for name, model in (("panda", "PandaServicer"), ("iiwa", "IiwaServicer"), ("ur10", "Ur10Servicer")):
            built[name] = build(ARMS / f"{name}.urdf", model)
        built["chain9"] = build(REPO / "tests" / "arms" / "chain9.urdf", "Chain9Servicer")
    built["chain12"] = build(REPO / "tests" / "arms" / "chain12.urdf", "Chain12Servicer")
    return built


def joint_values(name, values):
    return {f"{name}[{i + 1}]": v for i, v in enumerate(values)}


def test_the_interface_is_sized_by_the_arm(arm_fmus, servicer_fmu):
    md = read_model_description(str(arm_fmus["ur5"]))
    names = {v.name for v in md.modelVariables}
    for var in ("q", "qd", "tau", "tauJoint", "tauCommand", "joint.stiffness", "motor.inertia", "q0"):
        assert f"{var}[6]" in names and f"{var}[7]" not in names, var
    assert md.coSimulation.modelIdentifier == "Ur5Servicer"
    assert md.guid != read_model_description(str(servicer_fmu)).guid
    with zipfile.ZipFile(arm_fmus["ur5"]) as z:
        assert z.read("resources/ur5.urdf") == (ARMS / "ur5.urdf").read_bytes()
        assert "binaries/linux64/Ur5Servicer.so" in z.namelist()
    start = {v.name: v.start for v in md.modelVariables}
    assert start["urdf"] == "ur5.urdf"
    # The TOML's q0, as the FMU's start value.
    assert [float(start[f"q0[{i}]"]) for i in range(1, 7)] == [0.0, -2.0, 1.8, -1.4, -1.57, 0.0]


def test_a_prismatic_joint_has_lengths_and_forces_for_units(arm_fmus):
    """The rail of rail_ur5 (joint 1) is prismatic: its elements of every joint array carry
    metres and newtons; the UR5's revolute joints keep radians and newton-metres."""
    md = read_model_description(str(arm_fmus["rail_ur5"]))
    unit = {v.name: v.unit for v in md.modelVariables}
    expected = {"q": ("m", "rad"), "q0": ("m", "rad"), "qd": ("m/s", "rad/s"), "tau": ("N", "N.m"),
                "tauJoint": ("N", "N.m"), "tauCommand": ("N", "N.m"), "joint.stiffness": ("N/m", "N.m/rad"),
                "joint.damping": ("N.s/m", "N.m.s/rad"), "motor.inertia": ("kg", "kg.m2"),
                "friction.coulomb": ("N", "N.m"), "friction.viscous": ("N.s/m", "N.m.s/rad")}
    for var, (rail, arm) in expected.items():
        assert unit[f"{var}[1]"] == rail and all(unit[f"{var}[{i}]"] == arm for i in range(2, 8)), var
    declared = {u.name for u in md.unitDefinitions}
    assert {"m", "N", "N/m", "N.s/m", "kg"} <= declared


@pytest.mark.parametrize("arm", [a for a in TEST_ARMS if a in REFERENCE])
def test_held_torques_match_pinocchio(arm_fmus, arm):
    """External torques held on flexible joints, classical RK4 at 1 ms for 2 s: the joint angles
    against Pinocchio's aba in the same integration (generate_closed_loop_references.py). Both
    sides take the same steps, so they differ only by rounding grown by the dynamics; 1e-6 rad
    is the issue's bound, far above that and far below any modelling difference."""
    ref = REFERENCE[arm]
    n = len(ref["q0"])
    # The reference is the passive joint: the built arms' torque controller is switched off.
    start = {"controller": 0, "flexibleJoints": True, "jointTorqueControl": False, "integrator": 1,
             "integrationStep": ref["step"]}
    for var, key in [("q0", "q0"), ("joint.stiffness", "K"), ("joint.damping", "D"), ("motor.inertia", "B"),
                     ("tauCommand", "tau")]:
        start.update(joint_values(var, ref[key]))
    start.update(joint_values("friction.coulomb", [0.0] * n))
    start.update(joint_values("friction.viscous", [0.0] * n))
    r = simulate_fmu(str(arm_fmus[arm]), stop_time=2.0, step_size=ref["step"], output_interval=ref["step"],
                     start_values=start, output=[f"q[{i + 1}]" for i in range(n)])
    q = np.array([[row[f"q[{i + 1}]"] for i in range(n)] for row in r])[:: ref["every"]]
    expected = np.array(ref["q"])
    assert q.shape == expected.shape
    worst = np.max(np.abs(q - expected))
    print(f"{arm}: joints differ from Pinocchio by {worst:.1e} rad at most")  # shown with pytest -s
    assert worst < 1e-6, f"{arm}: joints differ from Pinocchio by {worst:e} rad"
    assert np.max(np.abs(expected[-1] - expected[0])) > 0.3  # the arm really moved


@pytest.mark.parametrize("controller", [1, 2])
@pytest.mark.parametrize("arm", TEST_ARMS)
def test_cartesian_laws_track_the_scaled_manoeuvre(arm_fmus, arm, controller):
    """Each arm with the rule's defaults (q0, joint parameters, JT gains, the automatic step's
    bound; the UR5's q0 from its TOML) tracks the default manoeuvre scaled to its reach, and the
    momentum of the free-floating system stays at its initial zero. Friction is off: the URDFs'
    <dynamics> friction (xArm7) leaves a static error of its own, which is physics, not
    tracking. The 12-joint chain's joint modes reach 380 Hz: without the step bound of its arm
    file (1/3 ms) its loop diverges at 1 ms."""
    md = read_model_description(str(arm_fmus[arm]))
    n = sum(1 for v in md.modelVariables if v.name.startswith("q0["))
    out = [f"error.position[{i}]" for i in (1, 2, 3)] + [f"momentum.{k}[{i}]" for k in ("linear", "angular")
                                                          for i in (1, 2, 3)]
    start = {"controller": controller, **joint_values("friction.coulomb", [0.0] * n),
             **joint_values("friction.viscous", [0.0] * n)}
    r = simulate_fmu(str(arm_fmus[arm]), stop_time=12.0, output_interval=1e-3, start_values=start,
                     output=out + ["singularity.sigmaMin"])
    e = np.sqrt(sum(r[f"error.position[{i}]"] ** 2 for i in (1, 2, 3)))
    # JT has no model feedforward and, with gains scaled down for a light flange, lags the most:
    # its bounds are 1 cm and 5 mm, ID's 5 mm and 1 mm; a diverging or singular loop is off by
    # metres. How far below them each arm settles is the 30 s test's
    # (test_every_loop_of_every_arm_settles_with_its_defaults).
    worst, final = (10e-3, 5e-3) if controller == 1 else (5e-3, 1e-3)
    assert e.max() < worst and e[-1] < final, (e.max(), e[-1])
    momentum = max(np.max(np.abs(r[k])) for k in out[3:])
    # Zero to rounding: the arm's torques are internal (a drift would be a dynamics bug).
    assert momentum < 1e-9, momentum
    assert np.min(r["singularity.sigmaMin"]) > 0.05


@pytest.mark.skipif(not LONG, reason="a build for a new arm size (minutes): FFS_ARMS_LONG=1")
def test_an_arm_of_fewer_than_six_joints_runs_external_torques_only(tmp_path):
    """The chain to the UR5's wrist_2_link has 5 joints (--end-effector): the Cartesian laws are
    refused at initialization, naming why; external torques run. A size of its own is a build
    of the whole crate for it, so the default run leaves it to FFS_ARMS_LONG=1."""
    fmu = build(ARMS / "ur5.urdf", "Ur5FiveJoints", "--end-effector", "wrist_2_link")
    md = read_model_description(str(fmu))
    names = {v.name for v in md.modelVariables}
    assert "q[5]" in names and "q[6]" not in names
    start = {v.name: v.start for v in md.modelVariables}
    assert start["controller"] == "0"
    with pytest.raises(Exception):
        simulate_fmu(str(fmu), stop_time=0.01, start_values={"controller": 1})
    messages = []
    try:
        simulate_fmu(str(fmu), stop_time=0.01, start_values={"controller": 1},
                     logger=lambda *a: messages.append(a[-1].decode() if isinstance(a[-1], bytes) else str(a[-1])),
                     debug_logging=True)
    except Exception:
        pass
    restore_fmpy_logger()  # the lambda's callback is freed now: fmpy's proxy must not call it
    assert any("6-dof task" in m and "5 joints" in m for m in messages), messages[-5:]
    r = simulate_fmu(str(fmu), stop_time=0.5, start_values=joint_values("tauCommand", [0.5, 0, 0, 0, 0]),
                     output=["q[1]"])
    assert np.isfinite(r["q[1]"]).all() and abs(r["q[1]"][-1]) > 1e-4


@pytest.mark.parametrize(
    "edit, expected",
    [
        # A moving link without <inertial> has no mass (URDF).
        (lambda t: re.sub(r'(<link name="forearm_link">)<inertial>.*?</inertial>', r"\1", t, flags=re.S),
         "link 'forearm_link'"),
        (lambda t: t.replace('<mass value="2.275" />', '<mass value="0" />', 1), "link 'forearm_link'"),
        (lambda t: t.replace('ixx="0.049443313556"', 'ixx="-1"', 1), "link 'forearm_link'"),
        (lambda t: t.replace('<axis xyz="0 1 0" />', '<axis xyz="0 0 0" />', 1), "joint 'shoulder_lift_joint'"),
    ],
    ids=["missing inertia", "zero mass", "not positive definite", "zero axis"],
)
def test_a_bad_urdf_gets_a_clear_error_and_no_fmu(tmp_path, edit, expected):
    text = (ARMS / "ur5.urdf").read_text()
    bad = edit(text)
    assert bad != text
    path = tmp_path / "bad.urdf"
    path.write_text(bad)
    r = fmu_build("--urdf", path, "--name", "BadArm")
    assert r.returncode != 0
    last = r.stderr.strip().splitlines()[-1]
    assert "error" in last and expected in last, last
    assert not (FMU_DIR / "BadArm.fmu").exists()


def test_the_paper_scenarios_run_on_a_built_arm(arm_fmus, tmp_path):
    """examples/arm_scenarios.py (ffs.arms) reads the names and sizes of a built FMU from its
    modelDescription and runs the paper's four scenarios on it, figures and table included. The
    figures it reports are those of a direct run."""
    from ffs.arms import run

    rows = run(arm_fmus["ur5"], tmp_path)
    assert [r["scenario"] for r in rows] == ["jt_rigid", "id_rigid", "id_flexible", "jt_flexible"]
    assert not any(r["diverged"] for r in rows)
    for name in ("errors.png", "torques.png", "base.png", "results.csv", "results.md"):
        assert (tmp_path / name).stat().st_size > 0, name
    assert "(6 joints)" in (tmp_path / "results.md").read_text()
    r = simulate_fmu(str(arm_fmus["ur5"]), stop_time=12.0, output_interval=1e-3,
                     start_values={"controller": 1, "flexibleJoints": True}, output=["error.position[1]",
                                                                                     "error.position[2]",
                                                                                     "error.position[3]"])
    e = np.sqrt(sum(r[f"error.position[{i}]"] ** 2 for i in (1, 2, 3)))
    assert rows[3]["max_position_error_mm"] == pytest.approx(e.max() * 1e3, rel=1e-12)
    assert all(r["max_momentum"] < 1e-9 for r in rows)


def test_a_campaign_runs_on_a_built_arm(arm_fmus, tmp_path):
    """The campaign runner takes a built FMU by its `fmu` key and reads its names and sizes from
    its modelDescription: `joint.stiffness[*]` is the UR5's six joints and `|tau|` its six
    torques. A case's metrics equal an independent fmpy run of the same start values."""
    import ffs_campaign
    from ffs.fmus import columns

    path = tmp_path / "ur5.toml"
    path.write_text(f'''
name = "ur5_stiffness"
fmu = "{arm_fmus["ur5"]}"
seed = 3
runs = 2
stop_time = 1.5
step = 0.01

[start]
"maneuver.start" = 0.1
"maneuver.duration" = 1.0

[parameters.stiffness]
distribution = "log-uniform"
low = 0.5
high = 2.0
relative = true
variables = ["joint.stiffness[*]"]

[metrics.e_max]
signal = "|error.position|"
reduce = "max"

[metrics.tau_peak]
signal = "|tau|"
reduce = "max"
''')
    camp = ffs_campaign.load(path)
    with ffs_campaign.cluster(workers=1) as client:
        ffs_campaign.run(camp, tmp_path / "out", client=client, progress=False)
    import pyarrow.parquet as pq

    rows = pq.read_table(tmp_path / "out" / "results.parquet").to_pylist()
    assert [r["status"] for r in rows] == ["ok", "ok"]
    sv = {var: v for (_, var), v in camp.case_start(1).items()}
    assert sorted(k for k in sv if k.startswith("joint.stiffness")) == [f"joint.stiffness[{i}]" for i in range(1, 7)]
    r = simulate_fmu(str(arm_fmus["ur5"]), start_values=sv, stop_time=1.5, output_interval=0.01,
                     output=[f"error.position[{i}]" for i in (1, 2, 3)] + [f"tau[{i}]" for i in range(1, 7)])
    assert rows[1]["e_max"] == pytest.approx(np.linalg.norm(columns(r, "error.position", 3), axis=1).max(), rel=1e-12)
    assert rows[1]["tau_peak"] == pytest.approx(np.linalg.norm(columns(r, "tau", 6), axis=1).max(), rel=1e-12)


def test_the_mission_runs_with_a_built_servicer(arm_fmus, tmp_path):
    """examples/mission_cosim.py --servicer: the target is placed 2 cm from the built arm's own
    initial flange, in its attitude (TumblingTarget's graspOrientation), the torques traced are
    the arm's six, and fmpy and libcosim run the same system bit for bit."""
    from ffs import mission

    summary = mission.main(["--out", str(tmp_path), "--servicer", "Ur5Servicer"])
    assert summary["gap0"] == pytest.approx(0.02, abs=1e-12)
    assert summary["max_diff"] == 0.0
    header = (tmp_path / "mission.csv").read_text().splitlines()[0].split(",")
    assert "servicer.tau[6]" in header and "servicer.tau[7]" not in header
    # Measured at 12 s: 2.5 mm and 0.034 deg. The paper's JT gains on the UR5's lighter flange
    # (damping ratio ~0.13) close the 2 cm gap in a slowly decaying oscillation (0.85 s period,
    # 16 mm at 0.8 s); 5 mm and 0.1 deg say it has decayed and follows the grasp point.
    assert summary["final_pos"] < 5e-3 and summary["final_ang_deg"] < 0.1
    assert "Ur5Servicer" in (tmp_path / "mission.md").read_text()


SERVICERS = {"ur5": "Ur5Servicer", "ur10": "Ur10Servicer", "xarm7": "Xarm7Servicer", "panda": "PandaServicer",
             "iiwa": "IiwaServicer", "rail_ur5": "RailUr5Servicer", "chain9": "Chain9Servicer",
             "chain12": "Chain12Servicer"}


@pytest.mark.parametrize("arm", TEST_ARMS)
def test_every_loop_of_every_arm_settles_with_its_defaults(arm_fmus, arm):
    """docs/arms.md, "The closed-loop check": each arm's defaults, friction off, the built-in
    manoeuvre (1 s to 9 s), 30 s: after 12 s the pose error is at most 1 mm and 0.1°, over
    20–30 s at most 0.1 mm and 0.01°, and the error at 30 s is below that at 15 s (unless both
    are at the outputs' round-off, 1 nm and 1e-7°). Each law on rigid and flexible joints (with
    the default joint torque controller). On 5e49c6c's defaults the xArm7's JT loop on flexible
    joints grew to 37 mm at 20 s and the ID loops of the UR10, iiwa and xArm7 wandered by 4–34°."""
    from ffs.arms import LOOPS, ROUND_OFF_DEG, ROUND_OFF_M, settling

    for label, controller, flexible in LOOPS:
        m = settling(arm_fmus[arm], controller, flexible)
        print(f"{arm} {label}: after 12 s {m['after_12_mm']:.4f} mm / {m['after_12_deg']:.4f}°, 20-30 s "
              f"{m['late_mm']:.5f} mm / {m['late_deg']:.5f}°")
        assert m["reached_s"] == pytest.approx(30.0), (label, m)
        assert m["after_12_mm"] <= 1.0 and m["after_12_deg"] <= 0.1, (label, m)
        assert m["late_mm"] <= 0.1 and m["late_deg"] <= 0.01, (label, m)
        assert m["at_30_m"] < m["at_15_m"] or m["at_30_m"] < ROUND_OFF_M, (label, m)
        assert m["at_30_deg"] < m["at_15_deg"] or m["at_30_deg"] < ROUND_OFF_DEG, (label, m)


@pytest.mark.skipif(not LONG, reason="the URDF friction runs (Panda, xArm7) need FFS_ARMS_LONG=1")
@pytest.mark.parametrize("arm", ["panda", "xarm7"])
@pytest.mark.parametrize("label, controller", [("JT flexible", 1), ("ID flexible", 2)])
def test_with_the_urdfs_friction_the_loops_stay_bounded(arm_fmus, arm, label, controller):
    """The URDF's <dynamics> friction on (the Panda's viscous 0.003 N.m.s/rad; the xArm7's 1 N.m
    Coulomb and 2-10 N.m.s/rad viscous, whose resolved step makes its runs minutes long: with
    FFS_ARMS_LONG=1), flexible joints, 30 s: the run completes and the worst error of 25–30 s is
    not above that of 20–25 s by more than 2 % (stiction holds a static error: it does not
    grow). The other test arms carry no friction in their URDFs. Rigid joints put the friction
    on the link's own inertia (0.001 kg.m2 at the xArm7's wrist): the FMU's warning asks for a
    step of ~3e-8 s there (docs/arms.md)."""
    from ffs.arms import settling

    m = settling(arm_fmus[arm], controller, True, friction=True)
    print(f"{arm} {label} with friction: after 12 s {m['after_12_mm']:.3f} mm / {m['after_12_deg']:.3f}°, "
          f"20-30 s {m['late_mm']:.3f} mm / {m['late_deg']:.3f}°, growth {m['growth_position']:.3f}")
    assert m["reached_s"] == pytest.approx(30.0), m
    assert np.isfinite(m["late_mm"]) and m["growth_position"] <= 1.02 and m["growth_orientation"] <= 1.02, m


@pytest.mark.parametrize("arm", TEST_ARMS)
def test_the_mission_with_each_arm_ends_within_the_approach_bound(arm_fmus, arm, tmp_path):
    """examples/mission_cosim.py --servicer NAME --stop 30 --no-engine --no-friction: the
    approach ends within the 1.2e-4 m bound the shipped arm meets (9.2e-5 m) and within the
    run's own bound (|v_grasp| h/2 + 3e-5 m, ffs.mission.final_bound). The grasp lever is
    shortened for built arms so that the grasp point sweeps no more than the arm's manoeuvre
    (ffs.mission.ssd_for): with the shipped 0.5 m lever the Panda and the xArm7 reach a
    singularity after 20 s, which no loop tuning can help."""
    from ffs import mission

    summary = mission.main(["--out", str(tmp_path), "--servicer", SERVICERS[arm], "--stop", "30", "--no-engine",
                            "--no-friction"])
    print(f"{arm}: final approach error {summary['final_pos']:.2e} m / {summary['final_ang_deg']:.2e}°")
    assert summary["final_pos"] < 1.2e-4 and summary["final_pos"] < summary["bound"], summary
    assert summary["final_ang_deg"] < 0.02, summary


def test_the_linearized_check_agrees_with_a_small_step_response(arm_fmus):
    """The closed-loop check's slowest mode at the flange (ffs.arms.closed_loop, fmu-build
    --check-loop) against the FMU itself: the xArm7, JT law, flexible joints with its torque
    controller, started 1 mrad off q0 on every joint with the target held at q0's flange pose.
    After 3 s (the next-slowest mode, 0.53 s, has decayed by e^-5.7) the error is that mode
    alone: a second-order autoregression fitted to 3–10 s of the six error components gives its
    frequency and decay rate, which agree with the prediction to 10 %."""
    from ffs.arms import closed_loop
    from ffs.fmus import columns

    fmu = arm_fmus["xarm7"]
    check = closed_loop(fmu)
    row = next(r for r in check["rows"] if r["loop"] == "JT flexible")
    flange = [m for m in row["modes"] if m["flange_participation"] > 1e-2]
    slowest = max(flange, key=lambda m: abs(complex(m["re"], m["im"])))
    s = np.log(complex(slowest["re"], slowest["im"])) / check["period"]
    md = read_model_description(str(fmu))
    n = sum(1 for v in md.modelVariables if v.name.startswith("q0["))
    start = {v.name: v.start for v in md.modelVariables}
    q0 = [float(start[f"q0[{i}]"]) for i in range(1, n + 1)]
    pose = [f"ee.position[{i}]" for i in (1, 2, 3)] + [f"ee.orientation[{i}]" for i in (1, 2, 3, 4)]
    nominal = simulate_fmu(str(fmu), stop_time=1e-3, output_interval=1e-3, output=pose)
    target = {f"target.position[{i}]": float(nominal[f"ee.position[{i}]"][0]) for i in (1, 2, 3)}
    target.update({f"target.orientation[{i}]": float(nominal[f"ee.orientation[{i}]"][0]) for i in (1, 2, 3, 4)})
    run = {"controller": 1, "flexibleJoints": True, "trajectory": 0, **target,
           **joint_values("q0", [q + 1e-3 for q in q0]),
           **joint_values("friction.coulomb", [0.0] * n), **joint_values("friction.viscous", [0.0] * n)}
    dt = 0.01
    r = simulate_fmu(str(fmu), stop_time=10.0, output_interval=dt, start_values=run,
                     output=[f"error.position[{i}]" for i in (1, 2, 3)] + [f"error.orientation[{i}]" for i in (1, 2, 3)])
    t = np.asarray(r["time"])
    y = np.hstack([columns(r, "error.position", 3), columns(r, "error.orientation", 3)])[t >= 3.0]
    # y_{k+1} = a1 y_k + a2 y_{k-1} over every component: z² − a1 z − a2 = 0 gives the mode.
    a = np.vstack([np.column_stack([y[1:-1, j], y[:-2, j]]) for j in range(6)])
    b = np.concatenate([y[2:, j] for j in range(6)])
    a1, a2 = np.linalg.lstsq(a, b, rcond=None)[0]
    z = np.roots([1.0, -a1, -a2])[0]
    measured = np.log(complex(z)) / dt
    print(f"predicted {abs(s.imag) / 2 / np.pi:.4f} Hz, decay {s.real:.4f} 1/s; measured "
          f"{abs(measured.imag) / 2 / np.pi:.4f} Hz, decay {measured.real:.4f} 1/s")
    assert abs(abs(measured.imag) - abs(s.imag)) <= 0.1 * abs(s.imag)
    assert abs(measured.real - s.real) <= 0.1 * abs(s.real)


def test_a_deliberately_unstable_arm_is_refused_unless_allowed(tmp_path):
    """tests/arms/unstable_wrist.toml (the UR5 with a soft, barely damped wrist and twice the
    paper's JT gains, torque controller off): the build refuses it naming the unstable loops and
    writes no FMU (the check runs before anything is compiled). With FFS_ARMS_LONG=1 it is also
    built with --allow-unstable (a full build, about a minute), and its resources/closed_loop.md
    says UNSTABLE."""
    toml = REPO / "tests" / "arms" / "unstable_wrist.toml"
    r = fmu_build("--urdf", ARMS / "ur5.urdf", "--name", "UnstableUr5", "--parameters", toml)
    assert r.returncode != 0
    last = r.stderr.strip().splitlines()[-1]
    assert "unstable" in last and "JT flexible" in last and "--allow-unstable" in last, last
    assert not (FMU_DIR / "UnstableUr5.fmu").exists()
    if not LONG:
        return
    fmu = build(ARMS / "ur5.urdf", "UnstableUr5", "--parameters", toml, "--allow-unstable")
    with zipfile.ZipFile(fmu) as z:
        table = z.read("resources/closed_loop.md").decode()
    assert "| JT flexible |" in table and "UNSTABLE" in table
    fmu.unlink()


def test_a_built_fmu_carries_its_closed_loop_table(arm_fmus):
    """resources/closed_loop.md of a built FMU is the check of its defaults, the same as
    ffs.arms.closed_loop computes on demand from the FMU's URDF and start values, and a user's
    values change it: the xArm7 with its torque controller off shows the lighter damping of the
    passive joints."""
    from ffs.arms import closed_loop

    with zipfile.ZipFile(arm_fmus["xarm7"]) as z:
        table = z.read("resources/closed_loop.md").decode()
    default = closed_loop(arm_fmus["xarm7"])
    judged = [r for r in default["rows"] if r["judged"]]
    assert [r["loop"] for r in judged] == ["JT rigid", "JT flexible", "ID rigid", "ID flexible"]
    assert all(r["stable"] for r in judged)
    for r in judged:
        assert f"| {r['loop']} |" in table
    passive = closed_loop(arm_fmus["xarm7"], {"jointTorqueControl": 0})
    jt = lambda d: next(r for r in d["rows"] if r["loop"] == "JT flexible")
    least = lambda row: min(m["damping_ratio"] for m in row["modes"])
    assert least(jt(passive)) < least(jt(default))


@pytest.mark.parametrize("arm", TEST_ARMS)
def test_the_fmi3_fmu_of_each_arm_is_the_fmi2_one_bit_for_bit(arm_fmus, arm):
    """fmu-build --urdf packs the arm's library twice (docs/interface.md, FMI 3.0): the FMI 3.0
    FMU validates, and over 0.5 s of the default run every output of it, arrays taken element by
    element (the rail UR5's mixed-unit joint variables stay scalars), has the FMI 2.0 FMU's bits."""
    from fmpy.validation import validate_fmu

    fmu2 = arm_fmus[arm]
    fmu3 = fmu2.parent / "fmi3" / fmu2.name
    assert validate_fmu(str(fmu3)) == []
    a = simulate_fmu(str(fmu2), stop_time=0.5, output_interval=1e-3)
    b = simulate_fmu(str(fmu3), stop_time=0.5, output_interval=1e-3)
    compared = 0
    for name in a.dtype.names[1:]:
        base, _, index = name.partition("[")
        column = b[name] if name in b.dtype.names else b[base][:, int(index[:-1]) - 1]
        assert a[name].tobytes() == np.ascontiguousarray(column).tobytes(), name
        compared += 1
    assert compared == len(a.dtype.names) - 1 and compared > 100
