"""The layers' rules (scripts/import_graph.py): the physics never names the FMI layer, the
layers form no cycle, the modules (files) form no cycle, whatever its length."""
import pathlib
import shutil
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "scripts" / "import_graph.py"


def run(src: pathlib.Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, str(SCRIPT), "--src", str(src)], capture_output=True, text=True)


def test_the_source_tree_keeps_the_layer_rules():
    r = run(ROOT / "src")
    assert r.returncode == 0, r.stdout + r.stderr
    assert "no rule broken" in r.stdout


def test_each_rule_can_fail(tmp_path):
    src = tmp_path / "src"
    shutil.copytree(ROOT / "src", src)
    plant = src / "plant" / "mod.rs"
    text = plant.read_text()
    # Rule 1: the physics names the FMI layer.
    plant.write_text(text + "\nfn _f(_: crate::fmu::StateWriter) {}\n")
    assert "rule 1: src/plant/mod.rs names crate::fmu" in run(src).stderr
    # Rules 2 and 3: robot and plant name each other.
    plant.write_text(text)
    robot = src / "robot" / "mod.rs"
    robot.write_text(robot.read_text() + "\nfn _g(_: crate::plant::PlantState) {}\n")
    r = run(src)
    assert r.returncode == 1
    assert "rule 2: layer cycle plant -> robot -> plant" in r.stderr
    assert "rule 3: module cycle plant -> robot -> plant" in r.stderr


def write_tree(src: pathlib.Path, files: dict) -> pathlib.Path:
    """A synthetic crate: {path under src: the crate paths it names}."""
    (src).mkdir(parents=True, exist_ok=True)
    (src / "lib.rs").write_text("".join(f"pub mod {p.split('/')[0]};\n" for p in files if p.endswith("mod.rs")))
    for path, names in files.items():
        f = src / path
        f.parent.mkdir(parents=True, exist_ok=True)
        f.write_text("// a comment naming crate::nothing\n" + "".join(f"use crate::{n};\n" for n in names))
    return src


def test_a_cycle_of_three_layers_is_found_and_named(tmp_path):
    src = write_tree(tmp_path / "src", {"a/mod.rs": ["b::Thing"], "b/mod.rs": ["c::Thing"], "c/mod.rs": ["a::Thing"]})
    r = run(src)
    assert r.returncode == 1, r.stdout + r.stderr
    assert "rule 2: layer cycle a -> b -> c -> a" in r.stderr, r.stderr
    assert "rule 3: module cycle a -> b -> c -> a" in r.stderr, r.stderr
    # no pair names each other: the old pairwise check saw none of this
    assert "name each other" not in r.stderr


def test_a_cycle_of_three_files_inside_one_layer_is_found(tmp_path):
    src = write_tree(tmp_path / "src", {"x/mod.rs": [], "x/p.rs": ["x::q::f"], "x/q.rs": ["x::r::f"],
                                        "x/r.rs": ["x::p::f"], "y/mod.rs": ["x::p::f"]})
    r = run(src)
    assert r.returncode == 1, r.stdout + r.stderr
    assert "rule 3: module cycle x::p -> x::q -> x::r -> x::p" in r.stderr, r.stderr
    assert "rule 2" not in r.stderr  # the layers x and y form no cycle


def test_a_tree_without_cycles_passes(tmp_path):
    # a chain a -> b -> c, a -> c, and a layer's files naming their own layer's root
    src = write_tree(tmp_path / "src", {"a/mod.rs": ["b::Thing", "c::f"], "b/mod.rs": ["c::Thing"], "c/mod.rs": [],
                                        "c/leaf.rs": ["c::Thing"]})
    r = run(src)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "no rule broken" in r.stdout and "a -> b, c" in r.stdout
