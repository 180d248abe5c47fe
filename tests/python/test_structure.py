"""The layers' rules (scripts/import_graph.py): the physics never names the FMI layer, no two
modules name each other, the layers form no cycle."""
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
    assert "rule 2: layer cycle" in r.stderr and "rule 3: plant and robot name each other" in r.stderr
