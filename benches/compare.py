#!/usr/bin/env python3
"""Side-by-side speed of FreeFloatingServicer, MuJoCo and Pinocchio on resources/servicer.urdf.

    bash benches/compare.sh            (sets up .venv-bench, builds the FMUs, runs this)
    .venv-bench/bin/python benches/compare.py [--out out/bench] [--quick]

In one run it measures
  - ours: kernels, plant steps, one 1 ms control period per controller (benches/kernels.rs);
  - Pinocchio's aba from C++ (g++ against the headers and libraries of the pin wheels);
  - MuJoCo mj_step, RK4 and Euler at 1 ms, through mujoco.rollout, on an MJCF generated here from
    the same URDF (free joint on the base, zero gravity, balanceinertia for link 4);
  - end to end through fmpy: simulated s per wall s of the default 12 s run at 1 ms and 10 ms
    communication steps, and the share of the wall time spent inside the FMU;
  - scaling: 1 and 2 instances on parallel threads, and the communication step (plot).
It prints one table and writes it as results.csv / results.md, with scaling.png, the generated
MJCF and the raw figures (raw.json), into --out. Kernel times (ours, Pinocchio, MuJoCo's chunks) are the
fastest of several ~10 ms batches; the fmpy figures are whole runs (best of --repeat), which on a
shared, loaded machine can be ~2× slower than the fastest batch. Compare ratios of the same run
rather than absolute figures.
"""

import argparse
import csv
import json
import math
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile
import threading
import time
import xml.etree.ElementTree as ET

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[1]
URDF = REPO / "resources" / "servicer.urdf"
FMU = REPO / "target" / "fmu" / "FreeFloatingServicer.fmu"
HERE = pathlib.Path(__file__).resolve().parent

# The dynamics benches' state (benches/kernels.rs): base COM, attitude (x-y-z Euler 0.1, 0.2,
# 0.3 as nalgebra's from_euler_angles), joints, ν = [v_com; ω (inertial); q̇].
BASE_POS = np.array([0.1, -0.2, 0.3])
EULER = (0.1, 0.2, 0.3)
Q = np.array([0.1, 0.6, -0.2, -1.2, 0.3, 0.6, -0.1])
NU = np.array([0.02, -0.01, 0.015, 0.05, -0.03, 0.04, 1.0, -0.8, 1.2, 0.9, -1.1, 1.0, -0.7])


def rot_euler(roll, pitch, yaw):
    """R = Rz(yaw) Ry(pitch) Rx(roll) (nalgebra's from_euler_angles, URDF's rpy)."""
    cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), math.sin(yaw)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def quat_wxyz(r):
    """Unit quaternion (w, x, y, z) of a rotation matrix."""
    w = math.sqrt(max(0.0, 1.0 + r[0, 0] + r[1, 1] + r[2, 2])) / 2.0
    if w > 1e-6:
        return np.array([w, (r[2, 1] - r[1, 2]) / (4 * w), (r[0, 2] - r[2, 0]) / (4 * w), (r[1, 0] - r[0, 1]) / (4 * w)])
    i = int(np.argmax(np.diag(r)))
    j, k = (i + 1) % 3, (i + 2) % 3
    s = math.sqrt(max(0.0, 1.0 + r[i, i] - r[j, j] - r[k, k])) * 2.0
    q = np.zeros(4)
    q[0] = (r[k, j] - r[j, k]) / s
    q[1 + i] = s / 4.0
    q[1 + j] = (r[j, i] + r[i, j]) / s
    q[1 + k] = (r[k, i] + r[i, k]) / s
    return q


def best_of(fn, repeat):
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


# ---------------------------------------------------------------------------------------- ours
def ours():
    out = subprocess.run(["cargo", "bench", "--bench", "kernels", "--", "--json"], cwd=REPO, check=True,
                         capture_output=True, text=True).stdout
    return json.loads(out[out.index("{"):])


# ----------------------------------------------------------------------------------- Pinocchio
def pinocchio(work, seconds):
    import pinocchio as pin
    model = pin.buildModelFromUrdf(str(URDF), pin.JointModelFreeFlyer())
    model.gravity.linear[:] = 0.0
    lines = []
    for j in range(1, model.njoints):
        kind = model.joints[j].shortname().replace("JointModel", "")
        m = model.joints[j]
        placement, inertia = model.jointPlacements[j], model.inertias[j]
        nums = list(placement.rotation.flatten()) + list(placement.translation) + [inertia.mass] + \
            list(inertia.lever) + list(inertia.inertia.flatten())
        lines.append(f"{model.names[j]} {model.parents[j]} {kind} " + " ".join(repr(float(x)) for x in nums))
        assert m.nv in (1, 6)
    (work / "pin_model.txt").write_text("\n".join(lines) + "\n")
    # The benchmark state in Pinocchio's free-flyer coordinates: q = [c; (x,y,z,w); q],
    # v = [Rᵀ v_c; Rᵀ ω; q̇] (tests/reference/README.md).
    r = rot_euler(*EULER)
    w, x, y, z = quat_wxyz(r)
    qpin = np.concatenate([BASE_POS, [x, y, z, w], Q])
    vpin = np.concatenate([r.T @ NU[:3], r.T @ NU[3:6], NU[6:]])
    tau = np.concatenate([np.zeros(6), np.ones(7)])
    (work / "pin_state.txt").write_text(" ".join(repr(float(v)) for v in np.concatenate([qpin, vpin, tau])))
    prefix = pathlib.Path(pin.__file__).resolve()
    while not (prefix / "cmeel.prefix").exists():
        prefix = prefix.parent
    prefix = prefix / "cmeel.prefix"
    exe = work / "pinocchio_aba"
    cmd = ["g++", "-w", "-O3", "-march=native", "-DNDEBUG", "-std=c++17", "-DBOOST_MPL_LIMIT_LIST_SIZE=30",
           "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30", "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS",
           f"-I{prefix}/include", f"-I{prefix}/include/eigen3", str(HERE / "compare" / "pinocchio_aba.cpp"),
           "-o", str(exe), f"-L{prefix}/lib", "-lpinocchio_default", f"-Wl,-rpath,{prefix}/lib"]
    subprocess.run(cmd, check=True)
    res = json.loads(subprocess.run([str(exe), str(work / "pin_model.txt"), str(work / "pin_state.txt"),
                                     str(seconds)], check=True, capture_output=True, text=True).stdout)
    data = model.createData()
    ddq_py = pin.aba(model, data, qpin, vpin, tau)
    res["max_diff_cpp_vs_python_aba"] = float(np.max(np.abs(np.array(res["ddq"]) - ddq_py)))
    assert res["max_diff_cpp_vs_python_aba"] < 1e-9 * max(1.0, np.max(np.abs(ddq_py))), res
    # Python call cost, for the record (what a Python loop on Pinocchio pays per call).
    n = 2000
    t = best_of(lambda: [pin.aba(model, data, qpin, vpin, tau) for _ in range(n)], 3)
    res["aba_python_us"] = t / n * 1e6
    res["version"] = pin.__version__
    return res


# -------------------------------------------------------------------------------------- MuJoCo
def urdf_to_mjcf(urdf_path):
    """MJCF of a URDF tree: one body per link, hinge per revolute joint, slide per prismatic joint,
    a free joint on the root,
    fixed joints as welded bodies, no geometry, zero gravity, contacts off, balanceinertia on."""
    robot = ET.parse(urdf_path).getroot()
    links = {l.get("name"): l for l in robot.findall("link")}
    joints = robot.findall("joint")
    children = {}
    for j in joints:
        children.setdefault(j.find("parent").get("link"), []).append(j)
    root = (set(links) - {j.find("child").get("link") for j in joints}).pop()

    def origin(el):
        o = el.find("origin") if el is not None else None
        xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
        rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
        return np.array(xyz), rot_euler(*rpy)

    def fmt(v):
        return " ".join(repr(float(x)) for x in v)

    def body(name, pos, rot, joint):
        b = ET.Element("body", name=name, pos=fmt(pos), quat=fmt(quat_wxyz(rot)))
        if joint is None:
            ET.SubElement(b, "freejoint", name="root")
        elif joint.get("type") in ("revolute", "continuous"):
            axis = joint.find("axis").get("xyz") if joint.find("axis") is not None else "1 0 0"
            ET.SubElement(b, "joint", name=joint.get("name"), type="hinge", axis=axis, limited="false")
        elif joint.get("type") == "prismatic":
            axis = joint.find("axis").get("xyz") if joint.find("axis") is not None else "1 0 0"
            ET.SubElement(b, "joint", name=joint.get("name"), type="slide", axis=axis, limited="false")
        elif joint.get("type") != "fixed":
            raise SystemExit(f"joint type {joint.get('type')} not handled")
        inertial = links[name].find("inertial")
        # A massless link (a URDF's frame marker) is welded with no inertia of its own.
        if inertial is not None and float(inertial.find("mass").get("value")) > 0:
            p, r = origin(inertial)
            i = inertial.find("inertia")
            ic = np.array([[float(i.get("ixx")), float(i.get("ixy")), float(i.get("ixz"))],
                           [float(i.get("ixy")), float(i.get("iyy")), float(i.get("iyz"))],
                           [float(i.get("ixz")), float(i.get("iyz")), float(i.get("izz"))]])
            full = r @ ic @ r.T  # inertia axes of the inertial frame rotated into the body frame
            ET.SubElement(b, "inertial", pos=fmt(p), mass=inertial.find("mass").get("value"),
                          fullinertia=fmt([full[0, 0], full[1, 1], full[2, 2], full[0, 1], full[0, 2], full[1, 2]]))
        for j in children.get(name, []):
            p, r = origin(j)
            b.append(body(j.find("child").get("link"), p, r, j))
        return b

    mj = ET.Element("mujoco", model=robot.get("name"))
    ET.SubElement(mj, "compiler", angle="radian", balanceinertia="true", boundmass="0", boundinertia="0")
    opt = ET.SubElement(mj, "option", timestep="0.001", gravity="0 0 0", integrator="RK4")
    ET.SubElement(opt, "flag", contact="disable", gravity="disable")
    world = ET.SubElement(mj, "worldbody")
    world.append(body(root, np.zeros(3), np.eye(3), None))
    ET.indent(mj)
    return ET.tostring(mj, encoding="unicode"), links


def mujoco_bench(out, seconds_sim, repeat):
    import mujoco
    from mujoco import rollout
    xml, links = urdf_to_mjcf(URDF)
    (out / "servicer.xml").write_text(xml)
    model = mujoco.MjModel.from_xml_string(xml)
    # Masses and inertias as compiled, against the URDF (principal moments; link 4 is balanced).
    checks = []
    for b in range(1, model.nbody):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b)
        inertial = links[name].find("inertial")
        if inertial is None:
            continue
        i = inertial.find("inertia")
        ic = np.array([[float(i.get("ixx")), float(i.get("ixy")), float(i.get("ixz"))],
                       [float(i.get("ixy")), float(i.get("iyy")), float(i.get("iyz"))],
                       [float(i.get("ixz")), float(i.get("iyz")), float(i.get("izz"))]])
        urdf_moments = np.sort(np.linalg.eigvalsh(ic))
        mj_moments = np.sort(model.body_inertia[b])
        checks.append({"body": name, "mass_urdf": float(inertial.find("mass").get("value")),
                       "mass_mujoco": float(model.body_mass[b]),
                       "moments_urdf": urdf_moments.tolist(), "moments_mujoco": mj_moments.tolist(),
                       "max_moment_diff": float(np.max(np.abs(urdf_moments - mj_moments)))})
    for c in checks:
        assert abs(c["mass_urdf"] - c["mass_mujoco"]) < 1e-12, c
        if c["body"] != "link4":
            assert c["max_moment_diff"] < 1e-12, c
    data = mujoco.MjData(model)
    # The benchmark state: free joint qpos = [c; (w,x,y,z)], qvel = [v_c (world); ω (body)].
    r = rot_euler(*EULER)
    data.qpos[:] = np.concatenate([BASE_POS, quat_wxyz(r), Q])
    data.qvel[:] = np.concatenate([NU[:3], r.T @ NU[3:6], NU[6:]])
    mujoco.mj_forward(model, data)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state0 = np.empty(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, data, state0, spec)
    nstep = int(round(seconds_sim / model.opt.timestep))
    res = {"version": mujoco.__version__, "inertia_checks": checks, "nstep": nstep}
    for integ in ("RK4", "EULER"):
        model.opt.integrator = getattr(mujoco.mjtIntegrator, f"mjINT_{integ}")
        rollout.rollout(model, data, state0, nstep=100)  # warm-up
        # The whole rollout (best of `repeat`), and the fastest 1 s chunk: the latter is measured
        # like our kernels (fastest batch), the former like the fmpy runs (a whole run).
        wall = best_of(lambda: rollout.rollout(model, data, state0, nstep=nstep), repeat)
        chunk = min(best_of(lambda: rollout.rollout(model, data, state0, nstep=1000), 1)
                    for _ in range(max(3, nstep // 1000)))
        res[integ] = {"wall_s": wall, "us_per_step_whole_run": wall / nstep * 1e6,
                      "us_per_step": chunk / 1000 * 1e6, "sim_s_per_wall_s": seconds_sim / wall}
    return res


# ---------------------------------------------------------------------------------------- fmpy
_KEEP_ALIVE = []  # fmpy's native logger proxy keeps a pointer to the last logger: keep them all


class Slave:
    """A bare fmpy FMU2Slave loop timing the FMI calls; `outputs` "all" reads every Real output
    after each step, "one" reads error.position[1] (or, for TumblingTarget, grasp.position[1]).
    `start` maps variable names to start values, set before initialization."""

    unpacked = {}

    def __init__(self, fmu=FMU, name="a", outputs="all", start=None):
        from ctypes import byref
        from fmpy import calloc, extract, free, read_model_description
        from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
        from fmpy.logging import addLoggerProxy
        if fmu not in Slave.unpacked:
            Slave.unpacked[fmu] = (read_model_description(str(fmu)), extract(str(fmu)))
        md, unzipped = Slave.unpacked[fmu]
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        real_out = [v for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
        one = [v for v in real_out if v.name in ("error.position[1]", "grasp.position[1]")]
        self.outputs = [v.valueReference for v in (real_out if outputs == "all" else one)]
        by_name = {v.name: v for v in md.modelVariables}
        self.start = [(by_name[k].type, by_name[k].valueReference, v) for k, v in (start or {}).items()]
        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(lambda *args: None)  # the link-4 warning, every instance
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(cb))
        self.callbacks = cb
        _KEEP_ALIVE.append((cb, cb.logger))

    def run(self, stop, step):
        """Wall time of the loop and the part of it spent in doStep + getReal (s)."""
        f = self.fmu
        f.instantiate(callbacks=self.callbacks)
        f.setupExperiment(startTime=0.0)
        for kind, vr, value in self.start:
            {"Real": f.setReal, "Integer": f.setInteger, "Boolean": f.setBoolean}[kind]([vr], [value])
        f.enterInitializationMode()
        f.exitInitializationMode()
        inside, n = 0.0, int(round(stop / step))
        clock = time.perf_counter
        t0 = clock()
        for k in range(n):
            a = clock()
            f.doStep(currentCommunicationPoint=k * step, communicationStepSize=step)
            f.getReal(self.outputs)
            inside += clock() - a
        wall = clock() - t0
        f.terminate()
        f.freeInstance()
        return wall, inside


def end_to_end(repeat, stop=12.0):
    """The default run through fmpy. The FMI calls' own cost (fmpy's wrappers, ctypes) is measured
    on TumblingTarget.fmu (closed form, ~nothing to compute) with the same calls: what is left of
    the time inside the calls is the servicer's computation."""
    from fmpy import simulate_fmu
    tumbling = REPO / "target" / "fmu" / "TumblingTarget.fmu"
    res = {}
    for step in (1e-3, 1e-2):
        for outputs in ("all", "one"):
            wall, inside = min(Slave(outputs=outputs).run(stop, step) for _ in range(repeat))
            base_wall, base_inside = min(Slave(tumbling, outputs=outputs).run(stop, step) for _ in range(repeat))
            res[f"{step:g} {outputs}"] = {
                "loop_wall_s": wall, "inside_calls_s": inside, "share_inside_calls": inside / wall,
                "call_overhead_s": base_inside, "share_servicer_computation": max(0.0, inside - base_inside) / wall,
                "sim_s_per_wall_s": stop / wall}
        sim_wall = best_of(lambda: simulate_fmu(str(FMU), stop_time=stop, output_interval=step,
                                                output=["error.position[1]"], logger=lambda *a: None), repeat)
        res[f"{step:g} simulate_fmu"] = {"wall_s": sim_wall, "sim_s_per_wall_s": stop / sim_wall}
    return res


def scaling(repeat, stop=12.0):
    steps = [5e-4, 1e-3, 2e-3, 5e-3, 1e-2, 2e-2, 5e-2, 1e-1]
    per_step = {}
    for step in steps:
        per_step[step] = min(Slave(outputs="one").run(stop, step)[0] for _ in range(repeat)) / stop
    threads = {}
    for n in (1, 2):
        best = float("inf")
        for _ in range(repeat):
            slaves = [Slave(name=f"i{i}", outputs="one") for i in range(n)]
            ts = [threading.Thread(target=s.run, args=(stop, 1e-2)) for s in slaves]
            t = time.perf_counter()
            for th in ts:
                th.start()
            for th in ts:
                th.join()
            best = min(best, time.perf_counter() - t)
        threads[n] = {"wall_s": best, "wall_per_sim_s_per_instance": best / stop,
                      "aggregate_sim_s_per_wall_s": n * stop / best}
    return {"per_comm_step_wall_per_sim_s": {f"{k:g}": v for k, v in per_step.items()}, "threads": threads}


def plot(sc, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
    steps = sorted(float(k) for k in sc["per_comm_step_wall_per_sim_s"])
    a.loglog([s * 1e3 for s in steps], [sc["per_comm_step_wall_per_sim_s"][f"{s:g}"] * 1e3 for s in steps], "o-")
    a.set_xlabel("communication step (ms)")
    a.set_ylabel("wall time per simulated s (ms)")
    a.set_title("one instance, FMU2Slave loop, one output")
    a.grid(True, which="both", alpha=0.3)
    n = sorted(sc["threads"])
    b.bar([str(k) for k in n], [sc["threads"][k]["wall_per_sim_s_per_instance"] * 1e3 for k in n])
    b.set_xlabel("instances on parallel threads (10 ms steps)")
    b.set_ylabel("wall time per simulated s (ms)")
    b.set_title("threads (ctypes releases the GIL)")
    fig.suptitle("FreeFloatingServicer.fmu, default 12 s run (Jacobian transpose, flexible)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


# ---------------------------------------------------------------------------------------- main
def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(REPO / "out" / "bench"))
    ap.add_argument("--quick", action="store_true", help="fewer repetitions (a smoke run)")
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    repeat = 1 if a.quick else 3
    work = pathlib.Path(tempfile.mkdtemp())
    try:
        print("ours (cargo bench --bench kernels) ...", flush=True)
        k = ours()
        print("Pinocchio aba (C++) ...", flush=True)
        pin = pinocchio(work, 0.5 if a.quick else 2.0)
        print("MuJoCo rollout ...", flush=True)
        mj = mujoco_bench(out, 12.0 if a.quick else 60.0, repeat)
        print("fmpy end to end ...", flush=True)
        e2e = end_to_end(repeat)
        print("scaling ...", flush=True)
        sc = scaling(repeat)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    plot(sc, out / "scaling.png")
    load = os.getloadavg()
    raw = {"ours": k, "pinocchio": pin, "mujoco": mj, "end_to_end": e2e, "scaling": sc, "loadavg": load}
    (out / "raw.json").write_text(json.dumps(raw, indent=1, default=str))

    mj_rk4 = mj["RK4"]["us_per_step"]  # µs per simulated ms, the reference of the last column
    pin_us = pin["aba_us"]
    rows = []

    def row(what, us, per_ms=None, note=""):
        rows.append({"what": what, "time_us": us, "x_pinocchio_aba": us / pin_us,
                     "x_mujoco_rk4_per_sim_ms": (per_ms / mj_rk4) if per_ms is not None else None, "note": note})

    row("Pinocchio aba (C++, free flyer, FK included)", pin_us, None, f"pin {pin['version']}; from Python "
        f"{pin['aba_python_us']:.2f} µs per call")
    row("ours: forward dynamics, FK + ABA", k["forward_dynamics"]["us"])
    row("ours: ABA alone (FK given)", k["aba"]["us"])
    row("ours: forward kinematics", k["forward_kinematics"]["us"])
    row("ours: one RK4 plant step, rigid", k["plant_step_rigid"]["us"], k["plant_step_rigid"]["us"], "1 step per ms rigid")
    row("ours: one RK4 plant step, flexible", k["plant_step_flexible"]["us"])
    for key, note in [("plant_1ms_rk4_2x", "before: the automatic step"), ("plant_1ms_rk4_1x", "misses the accuracy criterion"),
                       ("plant_1ms_rk5_1x", "meets it, 6 evaluations"),
                       ("plant_1ms_rk4_5stage_1x", "meets it, 5 evaluations"),
                       ("plant_1ms_rk4_joint_modes_1x", "automatic with flexible joints: meets it, 4 evaluations and the "
                        "joint-mode term")]:
        row("ours: " + k[key]["label"], k[key]["us"], k[key]["us"], note)
    for key in ["period_external_rigid", "period_external_flexible", "period_jt_rigid", "period_jt_flexible",
                "period_id_rigid", "period_id_flexible"]:
        row("ours: " + k[key]["label"], k[key]["us"], k[key]["us"], "controller + plant")
    row("ours: all outputs (one Servicer::outputs)", k["outputs"]["us"])
    if "run_default_10ms" in k:  # the FMU's work without fmpy: compare with the fmpy rows below
        r = k["run_default_10ms"]["us"]
        row("ours: " + k["run_default_10ms"]["label"], r, r, f"{1e3 / r:.0f} sim s / wall s, a whole run")
    for integ in ("RK4", "EULER"):
        m = mj[integ]
        row(f"MuJoCo {mj['version']} mj_step {integ} 1 ms (mujoco.rollout, fastest 1 s chunk)",
            m["us_per_step"], m["us_per_step"],
            f"whole {mj['nstep'] / 1000:g} s rollout: {m['us_per_step_whole_run']:.2f} µs per step, "
            f"{m['sim_s_per_wall_s']:.0f} sim s / wall s; balanceinertia on link 4")
    for step in ("0.001", "0.01"):
        for outputs in ("all", "one"):
            e = e2e[f"{step} {outputs}"]
            what = "every Real output" if outputs == "all" else "one output"
            row(f"fmpy FMU2Slave loop, default 12 s run, {float(step) * 1e3:g} ms steps, {what} read per step",
                e["loop_wall_s"] / 12.0 * 1e3, e["loop_wall_s"] / 12.0 * 1e3,
                f"{e['sim_s_per_wall_s']:.0f} sim s / wall s; {100 * e['share_inside_calls']:.0f}% of the wall time in "
                f"doStep + getReal, of which the servicer's computation {100 * e['share_servicer_computation']:.0f}% "
                f"(the rest: fmpy/ctypes call cost, measured on TumblingTarget.fmu)")
        e = e2e[f"{step} simulate_fmu"]
        row(f"fmpy simulate_fmu, default 12 s run, {float(step) * 1e3:g} ms steps, one output recorded",
            e["wall_s"] / 12.0 * 1e3, e["wall_s"] / 12.0 * 1e3, f"{e['sim_s_per_wall_s']:.0f} sim s / wall s")
    for n, t in sorted(sc["threads"].items()):
        row(f"fmpy, {n} instance(s) on parallel threads, 10 ms steps", t["wall_per_sim_s_per_instance"] * 1e3,
            t["wall_per_sim_s_per_instance"] * 1e3, f"aggregate {t['aggregate_sim_s_per_wall_s']:.0f} sim s / wall s")

    with open(out / "results.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    lines = ["| what | time (µs; per simulated ms where it simulates) | × Pinocchio aba | × MuJoCo RK4 (per simulated ms) | note |",
             "|---|---|---|---|---|"]
    for r in rows:
        mjx = f"{r['x_mujoco_rk4_per_sim_ms']:.2f}" if r["x_mujoco_rk4_per_sim_ms"] is not None else ""
        lines.append(f"| {r['what']} | {r['time_us']:.3f} | {r['x_pinocchio_aba']:.2f} | {mjx} | {r['note']} |")
    checks = mj["inertia_checks"]
    l4 = next(c for c in checks if c["body"] == "link4")
    lines += ["", f"MuJoCo model: generated from the URDF ({out / 'servicer.xml'}), free joint on the base, zero "
              f"gravity, no contacts, no actuators (dynamics only). Masses and principal inertias match the URDF "
              f"to 1e-12 for every body but link 4, whose inertia {l4['moments_urdf']} violates the triangle "
              f"inequality and was changed by MuJoCo's balanceinertia to {l4['moments_mujoco']}.",
              f"Pinocchio: the model of its URDF parser (free flyer), rebuilt in C++; its C++ aba equals the Python "
              f"one to {pin['max_diff_cpp_vs_python_aba']:.1e}. Rows 'per simulated ms' divide by MuJoCo's RK4 step "
              f"at 1 ms ({mj_rk4:.2f} µs).",
              f"Machine: {os.cpu_count()} cores, load average {load[0]:.1f} / {load[1]:.1f} / {load[2]:.1f} "
              f"(1 / 5 / 15 min) at the end of the run: with other work on the cores, two instances on two threads "
              f"cannot run in parallel, and whole-run figures are slower than the fastest batches."]
    md = "\n".join(lines) + "\n"
    (out / "results.md").write_text(md)
    print()
    print(md)
    print(f"written: {out / 'results.md'}, {out / 'results.csv'}, {out / 'scaling.png'}, {out / 'raw.json'}")


if __name__ == "__main__":
    sys.exit(main())
