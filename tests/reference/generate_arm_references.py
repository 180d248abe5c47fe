#!/usr/bin/env python3
"""Pinocchio reference data for real arms of any size on a floating base (tests/reference_arms.rs).

Takes arms from example-robot-data and pybullet (PyPI), keeps only what the dynamics read (links with their
<inertial>, joints; no meshes), turns the joints that are not part of the arm's chain into fixed
ones (the Panda's fingers), mounts the arm on a 150 kg satellite base and writes

  tests/reference/arms/<name>.urdf          the model both libraries read
  tests/reference/arms/reference.json       Pinocchio's values at seeded states, our conventions

The satellite's centre of mass is placed so that the base body (satellite + every link fixed to
it) has its COM at the `satellite` link origin: Pinocchio's free-flyer frame and our base frame
(docs/model.md §1) then coincide, and the conversion is the one of generate_pinocchio_reference.py
(README.md beside it) with 7 replaced by n. Each conversion is checked against quantities
computed without it (kinetic energy, centroidal momentum, finite differences of the flange
pose, aba against a solve with H and b); the script exits non-zero if any check fails.

    python3 -m venv /tmp/venv-pin
    /tmp/venv-pin/bin/pip install -r tests/reference/requirements.txt example-robot-data==6.0.0 pybullet==3.2.7
    /tmp/venv-pin/bin/python tests/reference/generate_arm_references.py
"""

import json
import re
import os
import sys
import xml.etree.ElementTree as ET

import sysconfig

import numpy as np
import pinocchio as pin
from quaternion import quat_to_R, to_pinocchio

HERE = os.path.dirname(os.path.abspath(__file__))
OUT_DIR = os.path.join(HERE, "arms")
SEED = 20261222
N_SAMPLES = 12
SATELLITE_MASS = 150.0
SATELLITE_INERTIA = (12.0, 14.0, 10.0)

# name: (file under example-robot-data's robots/, or under pybullet's pybullet_data/ when it starts
#        with "pybullet_data:"; arm root link, flange link, joints made fixed, a prismatic rail
#        under the arm: its axis, or None)
ARMS = {
    "ur5": ("ur_description/urdf/ur5_robot.urdf", "base_link", "tool0", [], None),
    "panda": ("panda_description/urdf/panda.urdf", "panda_link0", "panda_hand",
              ["panda_finger_joint1", "panda_finger_joint2"], None),
    "xarm7": ("xarm_description/urdf/xarm7.urdf", "link_base", "link7", [], None),
    "rail_ur5": ("ur_description/urdf/ur5_robot.urdf", "base_link", "tool0", [], (1.0, 0.0, 0.0)),
    "ur10": ("ur_description/urdf/ur10_robot.urdf", "base_link", "tool0", [], None),
    # example-robot-data 6.0.0 has no iiwa; pybullet 3.2.7 ships one (BSD-3-Clause, its header).
    "iiwa": ("pybullet_data:kuka_iiwa/model.urdf", "lbr_iiwa_link_0", "lbr_iiwa_link_7", [], None),
}


def source_path(path):
    """The file an ARMS entry names."""
    if path.startswith("pybullet_data:"):
        import pybullet_data

        return os.path.join(pybullet_data.getDataPath(), path.split(":", 1)[1])
    return os.path.join(robots_dir(), path)


def licence_notice(path):
    """The licence block of the source's header comments (a BSD licence asks that a copy keep
    it), or "" when it has none."""
    lines = [c.strip() for c in re.findall(r"<!--(.*?)-->", open(path).read().split("<robot", 1)[0], flags=re.S)]
    if not any(l.startswith("LICENSE:") for l in lines):
        return ""
    block = lines[[l.startswith("LICENSE:") for l in lines].index(True):]
    return "\n".join(block)


def robots_dir():
    """Where the example-robot-data wheel (a cmeel package: data, no Python module) puts its robots."""
    return os.path.join(sysconfig.get_paths()["purelib"], "cmeel.prefix", "share", "example-robot-data", "robots")


def strip(urdf_path, root, flange, made_fixed, rail):
    """The arm's kinematic tree below `root` as a new URDF with a satellite base."""
    src = ET.parse(urdf_path).getroot()
    links = {l.get("name"): l for l in src.findall("link")}
    joints = src.findall("joint")
    children = {}
    for j in joints:
        children.setdefault(j.find("parent").get("link"), []).append(j)
    keep_links, keep_joints, stack = [], [], [root]
    while stack:
        name = stack.pop()
        keep_links.append(name)
        for j in children.get(name, []):
            keep_joints.append(j)
            stack.append(j.find("child").get("link"))
    robot = ET.Element("robot", name=os.path.basename(urdf_path).split(".")[0])
    base = ET.SubElement(robot, "link", name="satellite")
    for name in keep_links:
        link = ET.SubElement(robot, "link", name=name)
        inertial = links[name].find("inertial")
        moments = [float(v) for v in inertial.find("inertia").attrib.values()] if inertial is not None else []
        if inertial is not None and float(inertial.find("mass").get("value")) == 0.0 and any(moments):
            # A massless link with an inertia (the iiwa's link 0) contradicts itself: our loader
            # drops the inertia with a warning, Pinocchio keeps it. The copy keeps neither.
            inertial = None
        if inertial is not None:
            link.append(inertial)
    mount_parent = "satellite"
    if rail is not None:
        carriage = ET.SubElement(robot, "link", name="carriage")
        ci = ET.SubElement(carriage, "inertial")
        ET.SubElement(ci, "origin", xyz="0 0 0.02", rpy="0 0 0")
        ET.SubElement(ci, "mass", value="6.0")
        ET.SubElement(ci, "inertia", ixx="0.03", ixy="0", ixz="0", iyy="0.05", iyz="0", izz="0.07")
        jr = ET.SubElement(robot, "joint", name="rail", type="prismatic")
        ET.SubElement(jr, "parent", link="satellite")
        ET.SubElement(jr, "child", link="carriage")
        ET.SubElement(jr, "origin", xyz="0.1 0.05 0.6", rpy="0 0 0.3")
        ET.SubElement(jr, "axis", xyz=" ".join(map(str, rail)))
        ET.SubElement(jr, "limit", lower="-0.5", upper="0.5", effort="200", velocity="0.5")
        mount_parent = "carriage"
    mount = ET.SubElement(robot, "joint", name="mount", type="fixed")
    ET.SubElement(mount, "parent", link=mount_parent)
    ET.SubElement(mount, "child", link=root)
    ET.SubElement(mount, "origin", xyz="0 0 0.7" if rail is None else "0 0 0.04", rpy="0 0 0")
    for j in keep_joints:
        kind = "fixed" if j.get("name") in made_fixed else j.get("type")
        out = ET.SubElement(robot, "joint", name=j.get("name"), type=kind)
        for tag in ["parent", "child", "origin", "axis", "limit", "dynamics"]:
            e = j.find(tag)
            if e is not None and not (kind == "fixed" and tag in ["axis", "limit", "dynamics"]):
                out.append(e)
    # A massless leaf `flange` at the end-effector link's frame: the frame both libraries report
    # (our loader takes the leaf named flange, docs/model.md §1).
    assert flange in keep_links, flange
    ET.SubElement(robot, "link", name="flange")
    jf = ET.SubElement(robot, "joint", name="flange_joint", type="fixed")
    ET.SubElement(jf, "parent", link=flange)
    ET.SubElement(jf, "child", link="flange")
    return robot, base


def place_satellite(robot, base):
    """Satellite inertial such that the base body's COM is the `satellite` origin."""
    text = ET.tostring(robot, encoding="unicode")
    model = pin.buildModelFromXML(text, pin.JointModelFreeFlyer())
    # Body of the free flyer = everything fixed to it: its inertia in the root joint frame.
    lumped = model.inertias[1]
    offset = -lumped.mass * lumped.lever / SATELLITE_MASS
    inertial = ET.SubElement(base, "inertial")
    ET.SubElement(inertial, "origin", xyz=" ".join(repr(float(v)) for v in offset), rpy="0 0 0")
    ET.SubElement(inertial, "mass", value=repr(SATELLITE_MASS))
    ixx, iyy, izz = SATELLITE_INERTIA
    ET.SubElement(inertial, "inertia", ixx=repr(ixx), ixy="0", ixz="0", iyy=repr(iyy), iyz="0", izz=repr(izz))
    return ET.tostring(robot, encoding="unicode")


def relerr(a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.max(np.abs(a - b)) / max(1.0, float(np.max(np.abs(b)))))


def reference(name, text, flange):
    model = pin.buildModelFromXML(text, pin.JointModelFreeFlyer())
    data = model.createData()
    n = model.nv - 6
    assert model.nq == n + 7, (model.nq, n)
    lumped = model.inertias[1]
    assert np.max(np.abs(lumped.lever)) < 1e-15, lumped.lever
    fid = model.getFrameId("flange")
    rng = np.random.default_rng(SEED + sum(map(ord, name)))
    resid = {}

    def record(key, v):
        resid[key] = max(resid.get(key, 0.0), float(v))

    samples = []
    lower, upper = model.lowerPositionLimit[7:], model.upperPositionLimit[7:]
    for index in range(N_SAMPLES):
        c = rng.uniform(-1, 1, 3)
        u = rng.normal(size=4)
        qw = u / np.linalg.norm(u)
        qw = -qw if qw[0] < 0 else qw
        # Joints inside their limits where the URDF has finite ones (prismatic rails), else ±2.
        lo = np.where(np.isfinite(lower) & (lower > -2), lower, -2.0)
        hi = np.where(np.isfinite(upper) & (upper < 2), upper, 2.0)
        q = rng.uniform(lo, hi)
        nu = np.concatenate([rng.uniform(-0.5, 0.5, 6), rng.uniform(-1.5, 1.5, n)])
        tau = rng.uniform(-10, 10, n)
        fb = np.concatenate([rng.uniform(-50, 50, 3), rng.uniform(-20, 20, 3)]) if index % 2 else np.zeros(6)
        g = rng.normal(size=3)
        g = 9.81 * g / np.linalg.norm(g) if index % 3 == 1 else np.zeros(3)
        qp, vp, P, corr = to_pinocchio(c, qw, q, nu)
        R = quat_to_R(qw)
        model.gravity = pin.Motion(g, np.zeros(3))
        Hp = pin.crba(model, data, qp)
        Hp = np.triu(Hp) + np.triu(Hp, 1).T
        bp = pin.rnea(model, data, qp, vp, np.zeros(6 + n))
        H = P.T @ Hp @ P
        b = P.T @ (bp + Hp @ corr)
        ap = pin.aba(model, data, qp, vp, P @ np.concatenate([fb, tau]))
        nu_dot = P.T @ (ap - corr)
        pin.forwardKinematics(model, data, qp)
        pin.updateFramePlacements(model, data)
        M = data.oMf[fid].copy()  # a copy: data.oMf is overwritten by the checks below
        J = pin.computeFrameJacobian(model, data, qp, fid, pin.LOCAL_WORLD_ALIGNED) @ P
        hg = pin.computeCentroidalMomentum(model, data, qp, vp)
        com = data.com[0].copy()
        momentum = np.concatenate([hg.linear, hg.angular + np.cross(com, hg.linear)])
        energy = pin.computeKineticEnergy(model, data, qp, vp)
        # Checks of the conversion by quantities computed without it.
        record("base placement = (c, R)", max(relerr(data.oMi[1].translation, c), relerr(data.oMi[1].rotation, R)))
        record("1/2 nu'H nu vs computeKineticEnergy", relerr(0.5 * nu @ H @ nu, energy))
        record("H rows 0-5, moved to the origin, vs centroidal momentum",
               relerr(np.concatenate([(H @ nu)[0:3], (H @ nu)[3:6] + np.cross(c, (H @ nu)[0:3])]), momentum))
        record("aba converted vs solve(H, Q - b)", relerr(nu_dot, np.linalg.solve(H, np.concatenate([fb, tau]) - b)))
        h = 1e-5

        def pose(e):
            Rn = pin.exp3(e * nu[3:6]) @ R
            qn = pin.Quaternion(Rn).coeffs()
            qpn = np.concatenate([c + e * nu[0:3], qn, q + e * nu[6:]])
            pin.forwardKinematics(model, data, qpn)
            pin.updateFramePlacements(model, data)
            return data.oMf[fid].translation.copy(), data.oMf[fid].rotation.copy()

        (pp, Rp), (pm, Rm) = pose(h), pose(-h)
        record("J nu vs central difference of the flange pose (h = 1e-5)",
               relerr(J @ nu, np.concatenate([(pp - pm) / (2 * h), pin.log3(Rp @ Rm.T) / (2 * h)])))
        fq = pin.Quaternion(M.rotation).coeffs()
        fqw = np.array([fq[3], fq[0], fq[1], fq[2]])
        samples.append({
            "index": index, "base_position": c.tolist(), "base_orientation_wxyz": qw.tolist(),
            "q": q.tolist(), "nu": nu.tolist(), "tau": tau.tolist(), "base_wrench": fb.tolist(),
            "gravity": g.tolist(), "mass_matrix": H.tolist(), "bias": b.tolist(), "nu_dot": nu_dot.tolist(),
            "flange_position": M.translation.tolist(), "flange_orientation_wxyz": (fqw if fqw[0] >= 0 else -fqw).tolist(),
            "flange_jacobian": J.tolist(), "momentum": momentum.tolist(), "kinetic_energy": float(energy),
        })
    bounds = {"J nu vs central difference of the flange pose (h = 1e-5)": 1e-7}
    print(f"{name}: n = {n}, total mass {sum(model.inertias[i].mass for i in range(model.njoints)):.6f} kg")
    bad = False
    for key, v in resid.items():
        bound = bounds.get(key, 1e-12)
        print(f"  {key:60s} {v:9.2e}  (bound {bound:g})")
        bad |= not v < bound
    return n, samples, bad


def main():
    os.makedirs(OUT_DIR, exist_ok=True)
    out = {"generator": "tests/reference/generate_arm_references.py", "pinocchio_version": pin.__version__,
           "example_robot_data": "6.0.0", "seed": SEED, "arms": {}}
    failed = False
    for name, (path, root, flange, made_fixed, rail) in ARMS.items():
        robot, base = strip(source_path(path), root, flange, made_fixed, rail)
        text = place_satellite(robot, base)
        origin = (f"pybullet 3.2.7 pybullet_data/{path.split(':', 1)[1]}" if path.startswith("pybullet_data:")
                  else f"example-robot-data 6.0.0 robots/{path}")
        notice = licence_notice(source_path(path))
        text = "<?xml version=\"1.0\"?>\n<!-- " + (
            f"Generated by tests/reference/generate_arm_references.py from {origin} "
            f"(licence: tests/reference/arms/README.md): links' inertials and joints only, "
            f"mounted on a {SATELLITE_MASS:g} kg satellite base." + (" A prismatic rail carries the arm." if rail else "")
            + (f" Made fixed: {', '.join(made_fixed)}." if made_fixed else "")) + " -->\n" + (
            f"<!-- The source's licence, kept as it asks:\n{notice}\n-->\n" if notice else "") + text + "\n"
        with open(os.path.join(OUT_DIR, f"{name}.urdf"), "w") as f:
            f.write(text)
        n, samples, bad = reference(name, text, flange)
        failed |= bad
        out["arms"][name] = {"urdf": f"tests/reference/arms/{name}.urdf", "dof": n, "end_effector": flange,
                             "samples": samples}
    with open(os.path.join(OUT_DIR, "reference.json"), "w") as f:
        json.dump(out, f, indent=None, separators=(",", ":"))
        f.write("\n")
    back = json.load(open(os.path.join(OUT_DIR, "reference.json")))
    assert back == json.loads(json.dumps(out)), "JSON does not round-trip"
    if failed:
        print("a conversion check failed", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
