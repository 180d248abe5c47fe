"""The importer matrix: FreeFloatingServicer.fmu in importers other than fmpy, each installed from
the package registries by scripts/setup.sh.

- fmutool -check (fmu-manipulation-toolbox): the FMU is compliant (XSD and semantic checks),
  and a broken copy is reported as not compliant (the check can fail).
- ecospy (Ecos) and fmi-sim (rust-fmi, co-simulation, --output-interval): each runs the
  default experiment (12 s at 1 ms communication steps) and reproduces fmpy's run on every
  output, at every one of the 12,001 points, to 1e-12 (relative to max(1, |value|)).

Why 1e-12 holds: every importer drives the same binary through the same call sequence at the
same step size; they differ only in how they form the communication points (k·h or a running
sum), i.e. by a few ulp of t (Ecos's running sum is 6e-13 s off k·h at t = 6.8 s), and the
FMU serves an off-grid point by a partial step on its own absolute grid. Measured: Ecos and
fmi-sim both 3.2e-14 from fmpy (error.orientation[2] at t = 6.763 s); 1e-12 leaves that margin
and still catches any real difference (another step, input or start value changes outputs by
far more than 1e-9).

With FFS_FMI_SIM=1 fmi-sim also meets the FMI 3.0 FMUs (target/fmu/fmi3/): 0.7.0 runs none of
them, for the two reasons test_fmi_sim_on_the_fmi3_fmus pins as xfail (docs/verification.md).

fmi-sim is compiled by `cargo install` (554 s of CPU time; 28 min wall measured on a loaded
2-core machine), so it is installed and
tested only with FFS_FMI_SIM=1 (README, "Importer matrix"); without it its test is skipped and
says so. With FFS_FMI_SIM=1 a missing fmi-sim fails the test.
"""

import csv
import json
import os
import pathlib
import subprocess
import sys
import time
import zipfile

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

REPO = pathlib.Path(__file__).resolve().parents[2]
BIN = pathlib.Path(sys.executable).parent
FMI_SIM = pathlib.Path(os.environ.get("FFS_FMI_SIM_BIN", REPO / ".tools" / "fmi-sim" / "bin" / "fmi-sim"))
STOP, STEP = 12.0, 1e-3
TOL = 1e-12


@pytest.fixture(scope="module")
def outputs(servicer_fmu):
    md = read_model_description(str(servicer_fmu))
    de = md.defaultExperiment
    assert (float(de.startTime), float(de.stopTime), float(de.stepSize)) == (0.0, STOP, STEP), "the default experiment"
    names = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    assert len(names) >= 68 and "q[1]" in names and "singularity.sigmaMin" in names
    return names


@pytest.fixture(scope="module")
def fmpy_run(servicer_fmu, outputs):
    t0 = time.perf_counter()
    r = simulate_fmu(str(servicer_fmu), stop_time=STOP, output_interval=STEP, output=outputs)
    print(f"fmpy: default run in {time.perf_counter() - t0:.1f} s")
    assert len(r) == 12001
    return r


def compare(name, fmpy_run, outputs, times, columns):
    """Max deviation of another importer's run from fmpy's, over every output and point."""
    assert len(times) == len(fmpy_run), f"{name}: {len(times)} points, fmpy {len(fmpy_run)}"
    np.testing.assert_allclose(times, fmpy_run["time"], rtol=0, atol=1e-9)
    worst, where = 0.0, None
    for out in outputs:
        ref = fmpy_run[out]
        got = np.asarray(columns[out], dtype=float)
        dev = np.abs(got - ref) / np.maximum(1.0, np.abs(ref))
        k = int(np.argmax(dev))
        if dev[k] > worst:
            worst, where = float(dev[k]), (out, float(times[k]))
    identical = all(np.array_equal(np.asarray(columns[o], dtype=float), fmpy_run[o]) for o in outputs)
    print(f"{name} vs fmpy: {len(outputs)} outputs x {len(times)} points, largest deviation {worst:.2e}"
          f" (at {where}); bit for bit: {identical}")
    assert worst <= TOL, f"{name} differs from fmpy by {worst:e} at {where}"


# ----- fmutool -check ------------------------------------------------------------------------------

def fmutool(fmu):
    exe = BIN / "fmutool"
    assert exe.is_file(), f"{exe} missing: bash scripts/setup.sh installs requirements-importers.txt"
    t0 = time.perf_counter()
    p = subprocess.run([str(exe), "-input", str(fmu), "-check"], capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout + p.stderr, time.perf_counter() - t0


def test_fmutool_check_reports_the_fmu_compliant(servicer_fmu, tumbling_fmu):
    for fmu in (servicer_fmu, tumbling_fmu):
        rc, out, dt = fmutool(fmu)
        print(f"fmutool -check {fmu.name}: {dt:.1f} s")
        assert rc == 0, out
        assert "This FMU seems to be compliant with FMI-2.0." in out, out
        assert "No semantic error against the FMI-2 standard." in out, out
        assert "ERROR" not in out and "does not validate" not in out, out


def test_fmutool_check_can_fail(servicer_fmu, tmp_path):
    # A copy whose modelDescription.xml breaks the schema and a semantic rule: the same check
    # must say so, or its "compliant" above would mean nothing.
    broken = tmp_path / "Broken.fmu"
    with zipfile.ZipFile(servicer_fmu) as src, zipfile.ZipFile(broken, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                text = text.replace('causality="output"', 'causality="outputs"', 1)
                text = text.replace('variability="fixed"', 'variability="continuous"', 1)
                data = text.encode()
            dst.writestr(item, data)
    rc, out, _ = fmutool(broken)
    assert "This FMU seems to be compliant" not in out, out
    assert "does not validate with FMI standard" in out, out


# ----- ecospy ----------------------------------------------------------------------------------------

ECOS = r"""
import json, sys
import numpy as np
from ecospy import EcosSimulation, EcosSimulationStructure
fmu, names, stop, step, out = sys.argv[1], json.loads(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
ss = EcosSimulationStructure()
ss.add_model("servicer", fmu)
ids = ["servicer::" + n for n in names]
n = int(round(stop / step))
rows = np.empty((n + 1, len(names) + 1))
with EcosSimulation(structure=ss, step_size=step) as sim:
    sim.init()
    for k in range(n + 1):
        if k:
            sim.step()
        rows[k, 0] = sim.get_time()
        rows[k, 1:] = [sim.get_real(i) for i in ids]
    sim.terminate()
np.save(out, rows)
"""


def test_ecospy_reproduces_fmpy(servicer_fmu, outputs, fmpy_run, tmp_path):
    out = tmp_path / "ecos.npy"
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-c", ECOS, str(servicer_fmu), json.dumps(outputs), repr(STOP), repr(STEP),
                        str(out)], capture_output=True, text=True, timeout=900)
    assert p.returncode == 0, p.stderr[-3000:]
    print(f"ecospy: default run in {time.perf_counter() - t0:.1f} s")
    rows = np.load(out)
    compare("ecospy 0.7.2", fmpy_run, outputs, rows[:, 0], {n: rows[:, i + 1] for i, n in enumerate(outputs)})


# ----- fmi-sim ---------------------------------------------------------------------------------------

def need_fmi_sim():
    if not FMI_SIM.is_file():
        if os.environ.get("FFS_FMI_SIM") == "1":
            pytest.fail(f"FFS_FMI_SIM=1 but {FMI_SIM} is missing: run FFS_FMI_SIM=1 bash scripts/setup.sh")
        pytest.skip("fmi-sim is not installed: it takes a long cargo install; run with FFS_FMI_SIM=1 "
                    "(FFS_FMI_SIM=1 bash scripts/test.sh installs and tests it; README, Importer matrix)")


def fmi_sim(fmu, csv_path, stop):
    """fmi-sim's co-simulation of `fmu` to `stop`: (completed process, header, data or None)."""
    # fmi-sim ignores --step in co-simulation: --output-interval is its communication step.
    p = subprocess.run([str(FMI_SIM), "--model", str(fmu), "--output-file", str(csv_path),
                        "co-simulation", "--output-interval", repr(STEP), "-f", repr(stop)],
                       capture_output=True, text=True, timeout=900)
    if p.returncode != 0 or not csv_path.is_file():
        return p, [], None
    with open(csv_path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        # Boolean outputs are written true / false
        data = np.array([[{"true": 1.0, "false": 0.0}.get(x) if x in ("true", "false") else float(x) for x in row]
                         for row in reader])
    return p, header, data


def test_fmi_sim_reproduces_fmpy(servicer_fmu, outputs, fmpy_run, tmp_path):
    need_fmi_sim()
    t0 = time.perf_counter()
    p, header, data = fmi_sim(servicer_fmu, tmp_path / "fmi-sim.csv", STOP)
    assert p.returncode == 0, (p.stdout + p.stderr)[-3000:]
    print(f"fmi-sim 0.7.0: default run in {time.perf_counter() - t0:.1f} s")
    col = {name: i for i, name in enumerate(header)}
    missing = [o for o in outputs if o not in col]
    assert not missing, f"fmi-sim did not record {missing[:5]} (header {header[:5]}...)"
    compare("fmi-sim 0.7.0", fmpy_run, outputs, data[:, col["time"]], {o: data[:, col[o]] for o in outputs})


FMI3_DIR = REPO / "target" / "fmu" / "fmi3"
FMI3_MODELS = ("FreeFloatingServicer", "TumblingTarget", "BaseEmulator", "AttitudeControl")


def without_units(fmu, out):
    """A copy of `fmu` whose modelDescription.xml has no unit or displayUnit attributes."""
    import re

    with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(out, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "modelDescription.xml":
                data = re.sub(rb' (unit|displayUnit)="[^"]*"', b"", data)
            dst.writestr(item, data)
    return out


@pytest.mark.parametrize("model", FMI3_MODELS)
def test_fmi_sim_on_the_fmi3_fmus(model, tmp_path):
    """fmi-sim 0.7.0 on the FMI 3.0 FMUs (1 s). Should it run one, every column it records must
    equal fmpy's run of the FMI 2.0 FMU (an array's elements by their FMI 2.0 names) to 1e-12;
    0.7.0 runs none, for two reasons this test pins (docs/verification.md, importer matrix): its
    modelDescription reader rejects the `unit` attribute of <Float64> (valid FMI 3.0), and, on a
    copy without units, it reads an array output with nValues = 1, which the FMU refuses (nValues
    must count the array's elements). Those are reported as xfail; anything else fails."""
    need_fmi_sim()
    fmu3 = FMI3_DIR / f"{model}.fmu"
    if not fmu3.is_file():
        pytest.fail(f"{fmu3} missing: cargo run --release -p fmu-build")
    stop = 1.0
    p, header, data = fmi_sim(fmu3, tmp_path / "fmi3.csv", stop)
    if p.returncode == 0:
        md2 = read_model_description(str(REPO / "target" / "fmu" / f"{model}.fmu"))
        names2 = {v.name for v in md2.modelVariables}
        ref = simulate_fmu(str(REPO / "target" / "fmu" / f"{model}.fmu"), stop_time=stop, output_interval=STEP,
                           output=[h for h in header if h in names2])
        recorded = [h for h in header if h in names2]
        assert recorded, f"fmi-sim recorded none of the FMI 2.0 names: {header[:8]}"
        col = {n: i for i, n in enumerate(header)}
        compare(f"fmi-sim 0.7.0 ({model}, FMI 3.0)", ref, recorded, data[:, col["time"]], {o: data[:, col[o]] for o in recorded})
        return
    out = p.stdout + p.stderr
    assert 'unknown field "unit" in element "FmiFloat64"' in out, out[-3000:]
    env = dict(os.environ, RUST_LOG="info")
    q = subprocess.run([str(FMI_SIM), "--model", str(without_units(fmu3, tmp_path / f"{model}-nounits.fmu")),
                        "--output-file", str(tmp_path / "nounits.csv"), "co-simulation", "--output-interval", repr(STEP),
                        "-f", repr(stop)], capture_output=True, text=True, timeout=900, env=env)
    log = q.stdout + q.stderr
    if q.returncode == 0:
        pytest.xfail(f"fmi-sim 0.7.0 rejects the `unit` attribute of <Float64>; without units it runs {model}")
    assert "but nValues = 1" in log and "exited initialization mode" in log, log[-3000:]
    pytest.xfail(f"fmi-sim 0.7.0 runs no FMI 3.0 FMU: it rejects <Float64 unit=...>, and without units it reads "
                 f"arrays with nValues = 1 ({model})")
