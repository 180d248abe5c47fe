"""Test arms for the replay (docs/replay.md), the shipped arm's kinematics and inertias with
geometry added:

    python tests/replay/make_arms.py --visual tests/replay/visual_arm.urdf   # the checked-in one
    python tests/replay/make_arms.py --meshes DIR [--missing link2 link5]

--visual writes the arm with <visual> primitives (box, cylinder, sphere, colours); --meshes
writes the ROS-style package DIR/ffs_mesh_arm: urdf/mesh_arm.urdf referencing
package://ffs_mesh_arm/meshes/<link>.stl (link6 as an OBJ) and the mesh files, made here, less
those of the links named by --missing. `fmu_like_fmu_build` packs such a URDF into a copy of the
shipped FMU the way `fmu-build --urdf` does (resources/meshes.tsv, resources/meshes/)."""

from __future__ import annotations

import argparse
import math
import pathlib
import sys
import xml.etree.ElementTree as ET
import zipfile

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[2]
SHIPPED = REPO / "resources" / "servicer.urdf"
# link: (length along z of the link frame, radius): the next joint's offset, as in servicer.urdf
LINKS = {"link1": (0.31, 0.065), "link2": (0.2, 0.06), "link3": (0.2, 0.06), "link4": (0.2, 0.055),
         "link5": (0.19, 0.05), "link6": (0.0, 0.055), "link7": (0.078, 0.045)}


def _visual(link, kind: str, attrs: dict, xyz=(0, 0, 0), rgba=None):
    v = ET.SubElement(link, "visual")
    ET.SubElement(v, "origin", xyz=" ".join(f"{x:g}" for x in xyz), rpy="0 0 0")
    g = ET.SubElement(v, "geometry")
    ET.SubElement(g, kind, {k: str(x) for k, x in attrs.items()})
    if rgba:
        m = ET.SubElement(v, "material", name=f"{link.get('name')}_colour")
        ET.SubElement(m, "color", rgba=rgba)


def visual_arm() -> str:
    root = ET.parse(SHIPPED).getroot()
    links = {l.get("name"): l for l in root.findall("link")}
    _visual(links["base"], "box", {"size": "0.9 0.9 1.1"}, rgba="0.8 0.65 0.25 1")
    for i, (name, (length, r)) in enumerate(LINKS.items()):
        if length == 0:
            _visual(links[name], "sphere", {"radius": r}, rgba="0.85 0.85 0.9 1")
        elif i % 2:
            _visual(links[name], "box", {"size": f"{2 * r} {2 * r} {length}"}, xyz=(0, 0, length / 2), rgba="0.55 0.65 0.8 1")
        else:
            _visual(links[name], "cylinder", {"radius": r, "length": length}, xyz=(0, 0, length / 2))
    _visual(links["flange"], "sphere", {"radius": 0.03}, rgba="0.9 0.3 0.2 1")
    ET.indent(root)
    return "<?xml version=\"1.0\"?>\n" + ET.tostring(root, encoding="unicode") + "\n"


def cylinder(radius, length, n=24) -> np.ndarray:
    """Triangles of a closed cylinder along z from 0 to `length`."""
    a = np.linspace(0, 2 * math.pi, n + 1)
    ring = np.stack([radius * np.cos(a), radius * np.sin(a)], axis=1)
    tris = []
    for i in range(n):
        (x0, y0), (x1, y1) = ring[i], ring[i + 1]
        tris += [[[x0, y0, 0], [x1, y1, 0], [x1, y1, length]], [[x0, y0, 0], [x1, y1, length], [x0, y0, length]],
                 [[0, 0, 0], [x1, y1, 0], [x0, y0, 0]], [[0, 0, length], [x0, y0, length], [x1, y1, length]]]
    return np.array(tris, dtype=np.float32)


def box(sx, sy, sz) -> np.ndarray:
    c = np.array([[x, y, z] for x in (-sx / 2, sx / 2) for y in (-sy / 2, sy / 2) for z in (-sz / 2, sz / 2)])
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    return np.array([[c[a], c[p], c[q]] for a, b, e, d in faces for p, q in ((b, e), (e, d))], dtype=np.float32)


def write_obj(path, triangles):
    lines = [f"v {x:g} {y:g} {z:g}" for t in triangles for x, y, z in t]
    lines += [f"f {3 * i + 1} {3 * i + 2} {3 * i + 3}" for i in range(len(triangles))]
    pathlib.Path(path).write_text("\n".join(lines) + "\n")


def mesh_arm(directory, missing=()) -> pathlib.Path:
    """The package DIR/ffs_mesh_arm; returns its URDF."""
    sys.path.insert(0, str(REPO / "python"))
    from ffs.replay.meshes import write_stl

    pkg = pathlib.Path(directory) / "ffs_mesh_arm"
    (pkg / "urdf").mkdir(parents=True, exist_ok=True)
    (pkg / "meshes").mkdir(exist_ok=True)
    root = ET.parse(SHIPPED).getroot()
    links = {l.get("name"): l for l in root.findall("link")}
    shapes = {"base": box(0.9, 0.9, 1.1)}
    for name, (length, r) in LINKS.items():
        shapes[name] = cylinder(r, max(length, 2 * r)) if name != "link6" else box(2 * r, 2 * r, 2 * r)
    for name, tris in shapes.items():
        ext = "obj" if name == "link6" else "stl"
        v = ET.SubElement(links[name], "visual")
        g = ET.SubElement(v, "geometry")
        ET.SubElement(g, "mesh", filename=f"package://ffs_mesh_arm/meshes/{name}.{ext}", scale="1 1 1")
        if name in missing:
            continue
        if ext == "obj":
            write_obj(pkg / "meshes" / f"{name}.obj", tris)
        else:
            write_stl(pkg / "meshes" / f"{name}.stl", tris, name)
    ET.indent(root)
    urdf = pkg / "urdf" / "mesh_arm.urdf"
    urdf.write_text("<?xml version=\"1.0\"?>\n" + ET.tostring(root, encoding="unicode") + "\n")
    return urdf


def fmu_like_fmu_build(fmu, urdf, out) -> pathlib.Path:
    """A copy of `fmu` whose resources/servicer.urdf is `urdf`, with the meshes that its
    package://ffs_mesh_arm references name packed as fmu-build packs them (the same kinematics:
    the FMU's run stays valid)."""
    urdf = pathlib.Path(urdf)
    text = urdf.read_text()
    refs = list(dict.fromkeys(m.get("filename") for m in ET.fromstring(text).iter("mesh")))
    table, files = ["# the URDF's mesh reference, then the file packed under resources/"], {}
    for ref in refs:
        f = urdf.parent.parent / ref.split("/", 3)[3]
        if f.is_file():
            packed = f"meshes/{len(files)}-{f.name}"
            files[packed] = f.read_bytes()
            table.append(f"{ref}\t{packed}")
    with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            if item.filename != "resources/servicer.urdf":
                dst.writestr(item, src.read(item))
        dst.writestr("resources/servicer.urdf", text)
        if files:
            dst.writestr("resources/meshes.tsv", "\n".join(table) + "\n")
            for packed, data in files.items():
                dst.writestr(f"resources/{packed}", data)
    return pathlib.Path(out)


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--visual", type=pathlib.Path)
    ap.add_argument("--meshes", type=pathlib.Path)
    ap.add_argument("--missing", nargs="*", default=())
    a = ap.parse_args()
    if a.visual:
        a.visual.write_text(visual_arm())
    if a.meshes:
        print(mesh_arm(a.meshes, a.missing))
