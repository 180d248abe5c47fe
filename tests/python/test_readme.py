"""The README's fmpy example runs as printed, on the packaged FMU, and says what it claims."""
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_the_readme_example_runs():
    blocks = re.findall(r"```python\n(.*?)```", (ROOT / "README.md").read_text(), flags=re.S)
    assert blocks, "the README has no python example"
    r = subprocess.run([sys.executable, "-c", blocks[0]], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    lz = float(re.search(r"max \|L_z\| (\S+)", r.stdout).group(1))
    error = float(re.search(r"max \|x error\| (\S+)", r.stdout).group(1))
    # Free floating from rest, the angular momentum stays at round-off (the conservation tests
    # bound it far tighter); inverse dynamics tracks the 2 s manoeuvre to millimetres.
    assert lz < 1e-9, r.stdout
    assert 0 < error < 1e-2, r.stdout
