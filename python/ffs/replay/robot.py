"""The robot as a replay draws it, read from the URDF inside the FMU: every link's frame through
the tree (the chain's joints move, fixed joints and joints off the chain stay at q = 0), the
chain and its flange chosen as the FMU's loader chooses them (docs/model.md §1), the base's
centre of mass in its root link, and what to draw of each link: its `<visual>` (else
`<collision>`) primitives and meshes, else a capsule between joint origins; the base without
either, the equivalent box of its inertia.

Meshes come from the FMU's `resources/meshes.tsv` (written by `fmu-build --urdf`: the URDF's
mesh reference, then the file it packed under resources/); a reference it does not list, or a
file that cannot be read, is drawn as the capsule, and one warning names them all."""

from __future__ import annotations

import json
import math
import pathlib
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass, field

import numpy as np

from . import meshes as mesh_io

#: Bounds on what is read from an FMU (it may come from anyone): the URDF's and one mesh's bytes,
#: and the triangles one page embeds (beyond them, links are drawn as capsules, with a warning).
MAX_URDF_BYTES = 16 << 20
MAX_MESH_BYTES = 32 << 20
MAX_PAGE_TRIANGLES = 400_000
MOVABLE = ("revolute", "continuous", "prismatic")


def rpy_matrix(rpy) -> np.ndarray:
    """URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


def _floats(text, n, default):
    if text is None:
        return list(default)
    v = [float(x) for x in text.split()]
    if len(v) != n or not all(math.isfinite(x) for x in v):
        raise ValueError(f"expected {n} finite numbers, got {text!r}")
    return v


def _origin(el):
    o = el.find("origin") if el is not None else None
    if o is None:
        return [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]
    return _floats(o.get("xyz"), 3, (0, 0, 0)), _floats(o.get("rpy"), 3, (0, 0, 0))


@dataclass
class Link:
    name: str
    mass: float = 0.0
    com: list = field(default_factory=lambda: [0.0, 0.0, 0.0])
    inertia: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))  # about the COM, link axes
    shapes: list = field(default_factory=list)  # what to draw, in the link frame (dicts, see `_geometry`)


@dataclass
class Joint:
    name: str
    type: str
    parent: str
    child: str
    xyz: list
    rpy: list
    axis: list
    q_index: int = -1  # its column of q, -1 off the chain (held at 0) or fixed


@dataclass
class Robot:
    """The tree of the FMU's URDF (links in topological order from the root), the chain's
    joints, the flange link and the base's centre of mass in the root link frame."""

    name: str
    links: list
    joints: list  # in topological order: a joint's parent link is placed before it
    root: str
    chain: list  # names of the movable joints of q, in order
    flange: str
    base_com: list
    root_members: list = field(default_factory=list)  # the links lumped into the base (itself first)
    warnings: list = field(default_factory=list)

    def page_data(self) -> dict:
        """What the page's kinematics and scene are made from (JSON-able)."""
        index = {l.name: i for i, l in enumerate(self.links)}
        return dict(
            name=self.name,
            links=[dict(name=l.name, shapes=l.shapes) for l in self.links],
            joints=[dict(name=j.name, type=j.type, parent=index[j.parent], child=index[j.child], xyz=j.xyz, rpy=j.rpy,
                         axis=j.axis, q=j.q_index) for j in self.joints],
            root=index[self.root], flange=index[self.flange], base_com=self.base_com, dof=len(self.chain),
        )


def _geometry(el, origin):
    """One <visual>/<collision>'s shape as a dict, or ('mesh', reference, scale) to read later."""
    g = el.find("geometry")
    if g is None or len(g) == 0:
        return None
    shape = g[0]
    xyz, rpy = origin
    if shape.tag == "box":
        return dict(kind="box", size=_floats(shape.get("size"), 3, (0, 0, 0)), xyz=xyz, rpy=rpy)
    if shape.tag == "cylinder":
        return dict(kind="cylinder", radius=float(shape.get("radius", 0)), length=float(shape.get("length", 0)), xyz=xyz, rpy=rpy)
    if shape.tag == "sphere":
        return dict(kind="sphere", radius=float(shape.get("radius", 0)), xyz=xyz, rpy=rpy)
    if shape.tag == "capsule":
        return dict(kind="capsule", radius=float(shape.get("radius", 0)), length=float(shape.get("length", 0)), xyz=xyz, rpy=rpy)
    if shape.tag == "mesh":
        return ("mesh", shape.get("filename", ""), _floats(shape.get("scale"), 3, (1, 1, 1)), origin)
    return None


def _color(el, materials):
    m = el.find("material")
    if m is None:
        return None
    c = m.find("color")
    rgba = c.get("rgba") if c is not None else materials.get(m.get("name"))
    try:
        v = _floats(rgba, 4, (0.7, 0.7, 0.7, 1)) if rgba else None
    except ValueError:
        return None
    return v


def parse(text: str, end_effector: str | None = None) -> Robot:
    """The tree of URDF `text`; the chain to `end_effector` (a link), else the loader's rule: one
    movable joint per body, and the flange is the link named 'flange' fixed to the last body, else
    its single leaf link, else the last link."""
    root_el = ET.fromstring(text)
    materials = {}
    for m in root_el.findall("material"):
        c = m.find("color")
        if c is not None and c.get("rgba"):
            materials[m.get("name")] = c.get("rgba")
    links = {}
    for el in root_el.findall("link"):
        l = Link(el.get("name"))
        inertial = el.find("inertial")
        if inertial is not None:
            mass = inertial.find("mass")
            l.mass = float(mass.get("value", 0)) if mass is not None else 0.0
            xyz, rpy = _origin(inertial)
            l.com = xyz
            i = inertial.find("inertia")
            if i is not None:
                g = {k: float(i.get(k, 0)) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}
                I = np.array([[g["ixx"], g["ixy"], g["ixz"]], [g["ixy"], g["iyy"], g["iyz"]], [g["ixz"], g["iyz"], g["izz"]]])
                R = rpy_matrix(rpy)
                l.inertia = R @ I @ R.T
        for tag in ("visual", "collision"):
            for v in el.findall(tag):
                shape = _geometry(v, _origin(v))
                if shape is None:
                    continue
                if isinstance(shape, tuple):
                    _, ref, scale, origin = shape
                    shape = dict(kind="mesh", ref=ref, scale=scale, xyz=origin[0], rpy=origin[1])
                color = _color(v, materials)
                if color:
                    shape["color"] = color
                l.shapes.append(shape)
            if l.shapes:
                break  # <collision> only where there is no <visual>
        links[l.name] = l
    joints = []
    for el in root_el.findall("joint"):
        parent, child = el.find("parent"), el.find("child")
        xyz, rpy = _origin(el)
        axis = el.find("axis")
        a = _floats(axis.get("xyz") if axis is not None else None, 3, (1, 0, 0))
        n = math.sqrt(sum(x * x for x in a)) or 1.0
        joints.append(Joint(el.get("name"), el.get("type", "fixed"), parent.get("link"), child.get("link"), xyz, rpy,
                            [x / n for x in a]))
    by_child = {j.child: j for j in joints}
    children = {}
    for j in joints:
        children.setdefault(j.parent, []).append(j)
    roots = [n for n in links if n not in by_child]
    if len(roots) != 1:
        raise ValueError(f"the URDF has {len(roots)} root links: not one tree")
    root = roots[0]
    order, stack = [], [root]
    while stack:
        name = stack.pop()
        order.append(name)
        for j in reversed(children.get(name, [])):
            stack.append(j.child)
    topo = [j for name in order for j in children.get(name, [])]

    path = None
    if end_effector:
        if end_effector not in links:
            raise ValueError(f"end effector {end_effector!r} is not a link of the URDF")
        path, at = {end_effector}, end_effector
        while at in by_child:
            at = by_child[at].parent
            path.add(at)

    def body(link):
        """The links fixed to `link` (itself first: fixed joints and joints off the chain), and
        the movable joints out of them on the chain."""
        members, movable, stack = [], [], [link]
        while stack:
            name = stack.pop()
            members.append(name)
            for j in children.get(name, []):
                off_path = path is not None and j.child not in path
                if j.type in MOVABLE and not off_path:
                    movable.append(j)
                else:
                    stack.append(j.child)
        return members, movable

    chain, link = [], root
    root_members = None
    while True:
        members, movable = body(link)
        if root_members is None:
            root_members = members
        if not movable:
            break
        if len(movable) > 1:
            raise ValueError(f"branching tree at link {link!r}: movable joints {[j.name for j in movable]}")
        movable[0].q_index = len(chain)
        chain.append(movable[0].name)
        link = movable[0].child
    if end_effector:
        flange = end_effector
    else:
        leaves = [m for m in members if m != link and not children.get(m)]
        flange = "flange" if "flange" in leaves else (leaves[0] if len(leaves) == 1 else link)

    robot = Robot(root_el.get("name", ""), [links[n] for n in order], topo, root, chain, flange, [0.0, 0.0, 0.0],
                  root_members)
    # The base's centre of mass: the root link's and everything lumped into it, in its frame.
    poses = static_poses(robot)
    m_sum, c_sum = 0.0, np.zeros(3)
    for name in root_members:
        l = links[name]
        if l.mass > 0:
            R, p = poses[name]
            m_sum += l.mass
            c_sum += l.mass * (R @ np.array(l.com) + p)
    robot.base_com = list(c_sum / m_sum) if m_sum > 0 else [0.0, 0.0, 0.0]
    return robot


def static_poses(robot: Robot, q=None) -> dict:
    """{link: (R, p)} in the root link frame at joint angles q (default 0)."""
    poses = {robot.root: (np.eye(3), np.zeros(3))}
    for j in robot.joints:
        R, p = poses[j.parent]
        Ro, po = rpy_matrix(j.rpy), np.array(j.xyz)
        Rj, pj = R @ Ro, R @ po + p
        angle = 0.0 if q is None or j.q_index < 0 else float(q[j.q_index])
        if j.type in ("revolute", "continuous") and angle:
            Rj = Rj @ axis_angle(j.axis, angle)
        elif j.type == "prismatic" and angle:
            pj = pj + Rj @ (np.array(j.axis) * angle)
        poses[j.child] = (Rj, pj)
    return poses


def axis_angle(axis, angle) -> np.ndarray:
    x, y, z = axis
    c, s = math.cos(angle), math.sin(angle)
    C = 1 - c
    return np.array([
        [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
        [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
        [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
    ])


def inertia_box(mass: float, inertia: np.ndarray):
    """The box of uniform density with this mass and rotational inertia (about its centre):
    its edge lengths along the principal axes, and those axes (columns). A moment that breaks
    the triangle inequality (the shipped link 4) gives a thin edge rather than an imaginary one."""
    I, axes = np.linalg.eigh(0.5 * (inertia + inertia.T))
    if np.linalg.det(axes) < 0:
        axes[:, 2] = -axes[:, 2]
    total = I.sum()
    edges = [math.sqrt(max(6.0 * (total - 2 * I[i]) / mass, 1e-6)) if mass > 0 else 0.05 for i in range(3)]
    return edges, axes


def rpy_of(R: np.ndarray):
    """rpy (URDF convention) of a rotation matrix."""
    pitch = -math.asin(max(-1.0, min(1.0, R[2, 0])))
    if abs(R[2, 0]) < 1 - 1e-12:
        roll, yaw = math.atan2(R[2, 1], R[2, 2]), math.atan2(R[1, 0], R[0, 0])
    else:
        roll, yaw = 0.0, math.atan2(-R[0, 1], R[1, 1])
    return [roll, pitch, yaw]


def add_fallbacks(robot: Robot, radius: float = 0.05):
    """Shapes for the links that have none: the base the equivalent box of its inertia (lumped,
    about its centre of mass), each chain link a capsule of `radius` (m) from its joint's origin
    to the next one's (the last to the flange)."""
    by_name = {l.name: l for l in robot.links}
    root = by_name[robot.root]
    drawn = any(by_name[m].shapes for m in robot.root_members)
    if not drawn:
        poses = static_poses(robot)
        m, com = 0.0, np.array(robot.base_com)
        inertia = np.zeros((3, 3))
        for name in robot.root_members:
            l = by_name[name]
            if l.mass <= 0:
                continue
            R, p = poses[name]
            c = R @ np.array(l.com) + p - com
            inertia += R @ l.inertia @ R.T + l.mass * (np.dot(c, c) * np.eye(3) - np.outer(c, c))
            m += l.mass
        edges, axes = inertia_box(m, inertia)
        root.shapes.append(dict(kind="box", size=edges, xyz=list(com), rpy=rpy_of(axes), role="base"))
    poses = static_poses(robot)
    chain = {j.name: j for j in robot.joints if j.q_index >= 0}
    ordered = sorted(chain.values(), key=lambda j: j.q_index)
    for i, j in enumerate(ordered):
        link = by_name[j.child]
        if link.shapes:
            continue
        end = ordered[i + 1].child if i + 1 < len(ordered) else robot.flange
        Rj, pj = poses[j.child]
        Re, pe = poses[end]
        d = Rj.T @ (pe - pj)  # the next origin in this link's frame
        link.shapes.append(dict(kind="segment", a=[0.0, 0.0, 0.0], b=list(d), radius=radius, role="capsule"))


# ----------------------------------------------------------------------------- the FMU


def _mesh_table(z: zipfile.ZipFile) -> dict:
    try:
        text = z.read("resources/meshes.tsv").decode()
    except KeyError:
        return {}
    table = {}
    for line in text.splitlines():
        if line and not line.startswith("#") and "\t" in line:
            ref, packed = line.split("\t", 1)
            table[ref] = packed
    return table


def _safe_member(z: zipfile.ZipFile, name: str, limit: int) -> bytes | None:
    """The bytes of resources/NAME if NAME is a plain relative path inside resources/ and the
    entry is no larger than `limit`."""
    parts = pathlib.PurePosixPath(name).parts
    if not parts or name.startswith("/") or any(p in ("..", "") for p in parts):
        return None
    try:
        info = z.getinfo(f"resources/{name}")
    except KeyError:
        return None
    if info.file_size > limit:
        return None
    return z.read(info)


def from_fmu(fmu, urdf: str | None = None, log=print) -> Robot:
    """The robot of the servicer FMU `fmu` (a path), its meshes read and its fallbacks added;
    `urdf` is the `urdf` parameter's value (default: its start value, or arm.json's)."""
    from fmpy import read_model_description

    from ..variables import start_values

    md = read_model_description(str(fmu))
    start = start_values(md)
    with zipfile.ZipFile(fmu) as z:
        arm = {}
        if "resources/arm.json" in z.namelist():
            arm = json.loads(z.read("resources/arm.json"))
        name = urdf or start.get("urdf") or arm.get("urdf") or "servicer.urdf"
        data = _safe_member(z, name, MAX_URDF_BYTES)
        if data is None:
            raise ValueError(f"{fmu}: no URDF resources/{name} (or larger than {MAX_URDF_BYTES} bytes)")
        robot = parse(data.decode(), arm.get("end_effector") or None)
        table = _mesh_table(z)
        missing, budget = [], [MAX_PAGE_TRIANGLES]
        for link in robot.links:
            kept = []
            for s in link.shapes:
                if s["kind"] != "mesh":
                    kept.append(s)
                    continue
                reason = None
                packed = table.get(s["ref"])
                raw = _safe_member(z, packed, MAX_MESH_BYTES) if packed else None
                if raw is None:
                    reason = "not packed" if not packed else "unreadable"
                else:
                    try:
                        tris = mesh_io.read(raw, packed)
                    except ValueError as e:
                        tris, reason = None, str(e)
                    if tris is not None and len(tris) > budget[0]:
                        tris, reason = None, f"over the page's {MAX_PAGE_TRIANGLES} triangles"
                if reason:
                    missing.append(f"{s['ref']} ({reason})")
                    continue
                budget[0] -= len(tris)
                s = dict(s, triangles=tris)
                kept.append(s)
            link.shapes = kept
        if missing:
            w = (f"replay: {len(missing)} mesh file(s) of {name} not drawn, their links drawn as capsules: "
                 + ", ".join(missing))
            robot.warnings.append(w)
            log(w)
    reach = sum(float(np.linalg.norm(j.xyz)) for j in robot.joints)
    add_fallbacks(robot, radius=float(np.clip(0.045 * reach, 0.01, 0.2)))
    return robot
