"""FMUs built for other arms by `fmu-build --urdf` (docs/arms.md): their interface is sized by
the arm, their closed loop matches Pinocchio's, the Cartesian laws track the manoeuvre scaled to
the arm's reach with momentum conserved, and what cannot be built or run is refused clearly."""

import json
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


def fmu_build(*args):
    return subprocess.run(
        ["cargo", "run", "--quiet", "--release", "-p", "fmu-build", "--", *map(str, args)],
        cwd=REPO, capture_output=True, text=True, timeout=1800,
    )


def build(urdf, name, *extra):
    r = fmu_build("--urdf", urdf, "--name", name, *extra)
    assert r.returncode == 0, r.stderr[-3000:]
    return FMU_DIR / f"{name}.fmu"


@pytest.fixture(scope="module")
def arm_fmus():
    """The FMUs of the reference arms (the first build compiles the dependencies for the arms'
    target folder, minutes; each later one about 15 s)."""
    built = {"ur5": build(ARMS / "ur5.urdf", "Ur5Servicer", "--parameters", REPO / "tests" / "arms" / "ur5.toml")}
    for name, model in (("xarm7", "Xarm7Servicer"), ("panda", "PandaServicer"), ("rail_ur5", "RailUr5Servicer"),
                        ("iiwa", "IiwaServicer")):
        built[name] = build(ARMS / f"{name}.urdf", model)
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


@pytest.mark.parametrize("arm", ["ur5", "xarm7", "panda", "rail_ur5", "iiwa"])
def test_held_torques_match_pinocchio(arm_fmus, arm):
    """External torques held on flexible joints, classical RK4 at 1 ms for 2 s: the joint angles
    against Pinocchio's aba in the same integration (generate_closed_loop_references.py). Both
    sides take the same steps, so they differ only by rounding grown by the dynamics; 1e-6 rad
    is the issue's bound, far above that and far below any modelling difference."""
    ref = REFERENCE[arm]
    n = len(ref["q0"])
    start = {"controller": 0, "flexibleJoints": True, "integrator": 1, "integrationStep": ref["step"]}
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
@pytest.mark.parametrize("arm", ["ur5", "xarm7", "panda", "rail_ur5", "iiwa", "chain12"])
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
    # Measured (mm, max / final): JT UR5 1.9 / 0.17, xArm7 2.4 / 2.3, Panda 1.3 / 0.25, rail
    # 6.6 / 3.3, chain 1.3 / 0.57; ID 2.4 / 0.02, 2.4 / 0.51, 1.4 / 0.17, 2.2 / 0.04, 0.57 / 0.06. JT has no model feedforward
    # and, with gains scaled down for a light flange, settles slowly: its bounds are 1 cm and 5 mm,
    # ID's 5 mm and 1 mm; a diverging or singular loop is off by metres.
    worst, final = (10e-3, 5e-3) if controller == 1 else (5e-3, 1e-3)
    assert e.max() < worst and e[-1] < final, (e.max(), e[-1])
    momentum = max(np.max(np.abs(r[k])) for k in out[3:])
    # Zero to rounding: the arm's torques are internal (a drift would be a dynamics bug).
    assert momentum < 1e-9, momentum
    assert np.min(r["singularity.sigmaMin"]) > 0.05


def test_an_arm_of_fewer_than_six_joints_runs_external_torques_only(tmp_path):
    """The chain to the UR5's wrist_2_link has 5 joints (--end-effector): the Cartesian laws are
    refused at initialization, naming why; external torques run."""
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
