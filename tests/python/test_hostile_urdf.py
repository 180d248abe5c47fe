"""Hostile `urdf` values through the packaged FreeFloatingServicer.fmu (issue 10, items 1, 2, 4).

Each case runs in a child process, on a thread with a 256 KB stack (as masters that run FMUs
on worker threads do), with a timeout: a stack overflow shows as a dead child, a hang as a
timeout, instead of taking pytest down with it."""

import json
import os
import pathlib
import subprocess
import sys

import pytest

CHILD = r"""
import json, sys, threading
sys.path.insert(0, sys.argv[1])
from conftest import Unpacked
from fmpy.fmi1 import FMICallException

fmu, unzipped, cases = sys.argv[2], sys.argv[3], json.loads(sys.argv[4])
u = Unpacked(fmu, unzipped)
results = {}

def run():
    for name in cases:
        s = u.initializing("hostile")
        s.setString([u.vr["urdf"]], [name])
        try:
            s.exitInitializationMode()
            s.doStep(0.0, 1e-2)
            results[name] = {"status": 0, "q2": s.getReal([u.vr["q[2]"]])[0]}
        except FMICallException as e:
            results[name] = {"status": e.status, "error": u.last_error()}
        s.freeInstance()

threading.stack_size(256 * 1024)
t = threading.Thread(target=run)
t.start()
t.join()
print("RESULTS " + json.dumps(results))
"""


def run_cases(u, names, timeout=120):
    proc = subprocess.run(
        [sys.executable, "-c", CHILD, str(pathlib.Path(__file__).parent), str(u.fmu), u.dir, json.dumps(names)],
        capture_output=True, text=True, timeout=timeout,
    )
    assert proc.returncode == 0, f"the importer process died ({proc.returncode}):\n{proc.stderr[-3000:]}"
    line = [l for l in proc.stdout.splitlines() if l.startswith("RESULTS ")][-1]
    return json.loads(line[len("RESULTS "):])


def test_deep_nesting_is_an_error_not_a_crash(servicer):
    res = pathlib.Path(servicer.dir) / "resources"
    good = (res / "servicer.urdf").read_text()
    for depth in (500, 20000):
        nest = "<n>" * depth + "</n>" * depth
        (res / f"deep{depth}.urdf").write_text(good.replace('<link name="link3">', '<link name="link3">' + nest, 1))
    r = run_cases(servicer, ["deep500.urdf", "deep20000.urdf", "servicer.urdf"])
    for name in ("deep500.urdf", "deep20000.urdf"):
        assert r[name]["status"] == 3 and "nested deeper than 32 levels" in r[name]["error"], r[name]
    assert r["servicer.urdf"]["status"] == 0, "the default loads and steps on a 256 KB thread"


def test_special_files_fail_fast(servicer, tmp_path):
    fifo = tmp_path / "robot.fifo"
    os.mkfifo(fifo)
    os.mkfifo(pathlib.Path(servicer.dir) / "resources" / "pipe.urdf")
    cases = {
        str(fifo): "FIFO",
        "pipe.urdf": "FIFO",
        "/dev/zero": "character device",
        "/dev/urandom": "character device",
        str(tmp_path): "directory",
        "missing.urdf": "cannot be read",
    }
    r = run_cases(servicer, list(cases), timeout=60)
    for name, needle in cases.items():
        assert r[name]["status"] == 3 and needle in r[name]["error"], (name, r[name])


def test_the_path_rule_through_the_fmu(servicer, tmp_path):
    res = pathlib.Path(servicer.dir) / "resources"
    good = (res / "servicer.urdf").read_text()
    mine = tmp_path / "my robot.urdf"
    mine.write_text(good)
    (tmp_path / "outside.urdf").write_text(good)
    (res / "escape.urdf").symlink_to(tmp_path / "outside.urdf")
    (res / "notes.txt").write_text("root:$6$secretsalt$secrethash:19000:0:99999:7:::\n")
    r = run_cases(servicer, [str(mine), "../../etc/shadow", "a/../../x", "escape.urdf", "notes.txt", "/etc/passwd"])
    assert r[str(mine)]["status"] == 0 and r[str(mine)]["q2"] == pytest.approx(0.6, abs=1e-3), r[str(mine)]
    assert r["../../etc/shadow"]["status"] == 3 and "'..' is not allowed" in r["../../etc/shadow"]["error"]
    assert r["a/../../x"]["status"] == 3 and "'..' is not allowed" in r["a/../../x"]["error"]
    assert r["escape.urdf"]["status"] == 3 and "outside the FMU's resources/ folder" in r["escape.urdf"]["error"]
    for name in ("notes.txt", "/etc/passwd"):
        err = r[name]["error"]
        assert r[name]["status"] == 3 and "not a URDF" in err, r[name]
    assert "secret" not in r["notes.txt"]["error"]
    assert "root:" not in r["/etc/passwd"]["error"], "the file's content is not echoed"
