"""The campaign runner (python/ffs_campaign, command `ffs-campaign`) on the packaged FMUs.

Every campaign here is short (1.5–3 s simulated, a few cases), so the whole file runs in about a
minute on two cores. Tables are compared exactly (the FMU is deterministic and every case's inputs
come from the seed and the case index), except the wall-time and worker columns.
"""

from __future__ import annotations

import json
import math
import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import ffs_campaign
from ffs_campaign import simulate

from conftest import FMU_DIR, REPO

BIN = pathlib.Path(sys.executable).parent
CLI = [str(BIN / "ffs-campaign")]
VOLATILE = ("wall_time_s", "worker")

SHORT = """
name = "short"
seed = 11
runs = 3
stop_time = 1.5
step = 0.01

[start]
flexibleJoints = true
"maneuver.start" = 0.1
"maneuver.duration" = 1.0

[parameters.controller]
distribution = "grid"
values = [1, 2]

[parameters.stiffness]
distribution = "log-uniform"
low = 0.5
high = 2.0
relative = true
variables = ["joint.stiffness[*]"]

[parameters.kp_x]
distribution = "normal"
mean = 1000.0
std = 100.0
low = 700.0
variables = ["jt.Kp[1]"]

[metrics.pos_track_max]
signal = "|error.position|"
reduce = "max"
window = ["maneuver.start", "maneuver.start + maneuver.duration"]

[metrics.pos_rms]
signal = "|error.position|"
reduce = "rms"

[metrics.ang_max_deg]
signal = "angle(ee.orientation, reference.orientation)"
reduce = "max"
scale = 57.29577951308232

[metrics.q2_final]
signal = "q[2]"
reduce = "final"

[metrics.tau1_peak]
signal = "tau[1]"
reduce = "max-abs"

[metrics.t_1e-5]
signal = "|error.position|"
reduce = "crossing"
threshold = 1e-5
"""


def write(tmp_path, text, name="c.toml") -> pathlib.Path:
    p = tmp_path / name
    p.write_text(textwrap.dedent(text))
    return p


def table(out: pathlib.Path) -> list[dict]:
    import pyarrow.parquet as pq

    return pq.read_table(out / "results.parquet").to_pylist()


def stable(rows) -> str:
    """The table without the wall-time and worker columns, as text (NaN-safe equality)."""
    return json.dumps([{k: v for k, v in r.items() if k not in VOLATILE} for r in rows])


def env():
    e = dict(os.environ)
    e["CARGO_TARGET_DIR"] = str(FMU_DIR.parent)
    return e


@pytest.fixture(scope="module")
def fmus(fmu_dir):
    return fmu_dir


@pytest.fixture(scope="module")
def client(fmus):
    with ffs_campaign.cluster(workers=2) as c:
        yield c


@pytest.fixture(scope="module")
def short_file(tmp_path_factory):
    return write(tmp_path_factory.mktemp("short"), SHORT)


@pytest.fixture(scope="module")
def reference(short_file, client, fmus, tmp_path_factory):
    """The short campaign, uninterrupted, on the 2-worker cluster."""
    out = tmp_path_factory.mktemp("reference")
    o = ffs_campaign.run(ffs_campaign.load(short_file, fmu_dir=fmus), out, client=client, progress=False)
    return out, o


# ----------------------------------------------------------------------------- a local campaign


def test_local_campaign_writes_table_summary_and_plots(reference, short_file, fmus):
    out, o = reference
    camp = ffs_campaign.load(short_file, fmu_dir=fmus)
    assert (o.total, o.ok, o.failed, o.missing) == (6, 6, 0, 0)
    rows = table(out)
    assert [r["case"] for r in rows] == list(range(6))
    metric_names = ["pos_track_max", "pos_rms", "ang_max_deg", "q2_final", "tau1_peak", "t_1e-5"]
    assert list(rows[0]) == ["case", "controller", "stiffness", "kp_x"] + metric_names + ["status", "error", "t_end", "wall_time_s", "worker"]
    for i, r in enumerate(rows):
        assert r["status"] == "ok" and r["error"] == "" and r["t_end"] == 1.5
        assert r == {**r, **camp.case_inputs(i)}  # the inputs of the table are the campaign's cases
        assert 0.5 <= r["stiffness"] <= 2.0 and r["kp_x"] >= 700.0
        assert all(math.isfinite(r[m]) for m in metric_names), r
        # the error first reaches 10 µm during the manoeuvre (it starts at 0.1 s)
        assert 0.1 < r["t_1e-5"] < 1.1
    assert {r["controller"] for r in rows} == {1, 2}
    # CSV: the same table
    import csv

    with open(out / "results.csv") as f:
        csv_rows = list(csv.DictReader(f))
    assert len(csv_rows) == 6 and float(csv_rows[3]["pos_rms"]) == rows[3]["pos_rms"]
    md = (out / "summary.md").read_text()
    assert "**6 ok, 0 failed**" in md and "| p5 | p50 | p95 |" in md
    for m in metric_names:
        assert f"| {m} |" in md
    assert "| controller = 1 | pos_track_max |" in md  # per grid point
    for name in ["hist_pos_track_max.png", "pos_track_max_vs_inputs.png", "failure_rate.png"]:
        png = out / "plots" / name
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 5_000, name


def test_metrics_equal_an_independent_fmpy_run(reference, short_file, fmus):
    """Case 3 redone with fmpy.simulate_fmu (its own master loop) and numpy: same numbers. The
    FMU's results do not depend on the master (same communication points), so agreement is to
    round-off; 1e-12 relative allows a different summation order in the norms."""
    from fmpy import simulate_fmu

    from ffs import rotations as rot
    from ffs.fmus import columns, names, quiet_logger

    out, _ = reference
    camp = ffs_campaign.load(short_file, fmu_dir=fmus)
    row = table(out)[3]
    sv = {var: v for (_, var), v in camp.case_start(3).items()}
    assert sv["jt.Kp[1]"] == row["kp_x"] and sv["joint.stiffness[4]"] == pytest.approx(10000 * row["stiffness"], rel=1e-15)
    r = simulate_fmu(
        str(fmus / "FreeFloatingServicer.fmu"), start_values=sv, stop_time=1.5, output_interval=0.01,
        output=names("error.position", 3) + names("ee.orientation", 4) + names("reference.orientation", 4) + ["q[2]", "tau[1]"],
        logger=quiet_logger,
    )
    t = r["time"]
    e = np.linalg.norm(columns(r, "error.position", 3), axis=1)
    win = (t >= 0.1 - 1e-9) & (t <= 1.1 + 1e-9)
    ang = rot.deg(rot.rotation_angle(rot.error_rotation(columns(r, "ee.orientation", 4), columns(r, "reference.orientation", 4))))
    assert row["pos_track_max"] == pytest.approx(e[win].max(), rel=1e-12)
    assert row["pos_rms"] == pytest.approx(np.sqrt(np.mean(e**2)), rel=1e-12)
    assert row["ang_max_deg"] == pytest.approx(ang.max(), rel=1e-9)  # matrix vs quaternion formula
    assert row["q2_final"] == r["q[2]"][-1]
    assert row["tau1_peak"] == pytest.approx(np.abs(r["tau[1]"]).max(), rel=1e-15)
    k = int(np.argmax(e >= 1e-5))
    assert t[k - 1] < row["t_1e-5"] <= t[k]


def test_fmu_is_extracted_once_per_worker(reference, client):
    out, _ = reference
    info = client.run(simulate.cache_info)
    used = {r["worker"] for r in table(out)}
    assert used <= set(info)
    for addr in used:
        assert info[addr]["extractions"] == 1, info  # 3 cases on it, one unzip


# ----------------------------------------------------------------------------- determinism


def test_same_seed_same_table_with_one_worker_in_reverse_order_and_another_seed_differs(reference, short_file, fmus, tmp_path):
    """One worker instead of two, and the cases run last-first: the same table. Another seed: another table."""
    out, _ = reference
    camp = ffs_campaign.load(short_file, fmu_dir=fmus)
    with ffs_campaign.cluster(workers=1) as one:
        o1 = ffs_campaign.run(camp, tmp_path / "one", client=one, progress=False, priority=lambda c: c["case"])
        other = ffs_campaign.from_dict({**camp.raw, "seed": 12}, base_dir=short_file.parent, fmu_dir=fmus)
        ffs_campaign.run(other, tmp_path / "seed12", client=one, progress=False, plots=False)
    assert o1.complete and len({r["worker"] for r in o1.rows}) == 1
    order = [json.loads(x)["case"] for x in (tmp_path / "one" / "journal.jsonl").read_text().splitlines()[1:]]
    assert order[0] == 5 and order != sorted(order), order  # it did run in another order
    assert stable(table(tmp_path / "one")) == stable(table(out))
    assert stable(table(tmp_path / "seed12")) != stable(table(out))


def test_cases_come_from_seed_and_case_index(short_file, fmus):
    three = ffs_campaign.load(short_file, fmu_dir=fmus)
    five = ffs_campaign.load(short_file, runs=5, fmu_dir=fmus)
    assert five.n_cases == 10
    assert [three.case_inputs(i) for i in range(6)] == [five.case_inputs(i) for i in range(6)]
    # the draw r is shared by the grid points (both controllers see the same plant)
    assert {k: v for k, v in five.case_inputs(8).items() if k != "controller"} == {k: v for k, v in five.case_inputs(9).items() if k != "controller"}
    # the draws follow their distributions: 4000 log-uniform factors on [0.5, 2] have a uniform log
    big = ffs_campaign.load(short_file, runs=4000, fmu_dir=fmus)
    x = np.log([big.case_inputs(2 * r)["stiffness"] for r in range(4000)])
    assert x.min() >= math.log(0.5) and x.max() <= math.log(2.0)
    sd = (math.log(2) - math.log(0.5)) / math.sqrt(12) / math.sqrt(4000)
    assert abs(x.mean() - 0.0) < 4 * sd
    kp = np.array([big.case_inputs(2 * r)["kp_x"] for r in range(4000)])
    assert kp.min() >= 700.0 and abs(np.median(kp) - 1000.0) < 10.0  # truncated at 3σ below only


# ----------------------------------------------------------------------------- failures


FAILING = """
name = "failing"
stop_time = 1.5
step = 0.01

[[cases]]
what = "default"

[[cases]]
what = "NaN rejected when set"
start = { "joint.damping[2]" = nan }

[[cases]]
what = "controller 7 rejected"
start = { controller = 7 }

[[cases]]
what = "diverges"
start = { "joint.stiffness[*]" = 1e6, integrationStep = 1e-3 }

[metrics.e_max]
signal = "|error.position|"
reduce = "max"
"""


def test_failing_cases_are_recorded_not_fatal(tmp_path, fmus):
    f = write(tmp_path, FAILING)
    p = subprocess.run(CLI + ["run", str(f), "--out", str(tmp_path / "out"), "--workers", "2", "--no-plots"], env=env(), capture_output=True, text=True, timeout=180)
    assert p.returncode == 0, p.stderr
    rows = table(tmp_path / "out")
    assert [r["status"] for r in rows] == ["ok", "failed", "failed", "failed"]
    assert math.isfinite(rows[0]["e_max"]) and all(math.isnan(r["e_max"]) for r in rows[1:])
    assert "setting joint.damping[2] = nan" in rows[1]["error"] and "finite" in rows[1]["error"]
    assert "setting controller = 7" in rows[2]["error"] and "`controller` must be in [0, 2], received 7" in rows[2]["error"]
    assert "diverged" in rows[3]["error"]
    # it diverges when the manoeuvre starts (t = 1 s, the default maneuver.start), not at t = 0
    assert 0.5 <= rows[3]["t_end"] <= 1.5 and rows[3]["error"].startswith(f"t = {rows[3]['t_end']:g} s")
    assert "1 ok, 3 failed of 4 cases" in p.stdout
    md = (tmp_path / "out" / "summary.md").read_text()
    assert "**1 ok, 3 failed**" in md and "## Failures, by message" in md


# ----------------------------------------------------------------------------- resume


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGKILL], ids=["ctrl-c", "killed"])
def test_interrupted_campaign_resumes_without_redoing_cases(sig, tmp_path, short_file, reference, fmus):
    """The CLI on one worker, interrupted once 2 cases are journaled (Ctrl-C: SIGINT to the whole
    process group, as a terminal does; or SIGKILL of the whole group, no clean-up at all), then
    started again: the journaled cases are kept as they were, the others are run once, and the
    table equals the uninterrupted run's."""
    out = tmp_path / "out"
    journal = out / "journal.jsonl"
    cmd = CLI + ["run", str(short_file), "--out", str(out), "--workers", "1", "--no-plots"]
    p = subprocess.Popen(cmd, env=env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and p.poll() is None:
            if journal.exists() and journal.read_text().count("\n") >= 3:  # header + 2 cases
                break
            time.sleep(0.02)
        assert p.poll() is None, "the campaign ended before it could be interrupted"
        os.killpg(p.pid, sig)
        _, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
    if sig == signal.SIGINT:
        assert p.returncode == 130, err
        assert "interrupted:" in err and "run the same command again to resume" in err
    before = journal.read_text()
    done = [json.loads(x) for x in before.splitlines()[1:] if x.strip() and x.endswith("}")]
    assert 2 <= len(done) < 6, before
    q = subprocess.run(cmd, env=env(), capture_output=True, text=True, timeout=180)
    assert q.returncode == 0, q.stderr
    assert f"resuming, {len(done)} of 6 cases already done" in q.stderr
    after = journal.read_text().splitlines()
    cases = [json.loads(x)["case"] for x in after[1:]]
    assert sorted(cases) == list(range(6))  # every case once: none redone
    kept = [json.loads(x) for x in after[1 : 1 + len(done)]]
    assert kept == done  # the journaled cases untouched (same wall times and workers)
    assert f"{6 - len(done)} run now" in q.stdout and f"{len(done)} resumed from the journal" in q.stdout
    assert stable(table(out)) == stable(table(reference[0]))
    # the progress bar of the second run: counts and ETA
    assert "done," in q.stderr and "failed," in q.stderr and "running" in q.stderr and "ETA" in q.stderr


def test_a_journal_of_another_campaign_is_refused(tmp_path, short_file, reference, fmus):
    out, _ = reference
    other = ffs_campaign.from_dict({**ffs_campaign.load(short_file, fmu_dir=fmus).raw, "seed": 99}, base_dir=short_file.parent, fmu_dir=fmus)
    with pytest.raises(ffs_campaign.JournalMismatch, match="journal of another campaign"):
        ffs_campaign.run(other, out, progress=False)


# ----------------------------------------------------------------------------- a real cluster


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture()
def dask_cluster(tmp_path, fmus):
    """`dask scheduler` and two `dask worker` processes on localhost, random free ports; every
    process group is ended at teardown, also when the test fails."""
    procs = []
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    logs = tmp_path / "dask-logs"
    logs.mkdir()

    def start(args, name):
        f = open(logs / f"{name}.log", "w")
        procs.append((subprocess.Popen([str(BIN / "dask")] + args, stdout=f, stderr=subprocess.STDOUT, start_new_session=True, env=env()), f))

    try:
        start(["scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"], "scheduler")
        for w in (1, 2):
            start(["worker", address, "--nthreads", "1", "--nworkers", "1", "--no-dashboard", "--name", f"w{w}",
                   "--local-directory", str(tmp_path / f"w{w}")], f"worker{w}")
        from distributed import Client

        deadline = time.monotonic() + 90
        while True:
            try:
                with Client(address, timeout="5s") as c:
                    c.wait_for_workers(2, timeout=5)
                    workers = {v["name"]: k for k, v in c.scheduler_info()["workers"].items()}
                    break
            except Exception:
                if time.monotonic() > deadline:
                    raise RuntimeError("dask scheduler/workers did not come up: " + " ".join((logs / n).read_text()[-500:] for n in sorted(os.listdir(logs))))
                time.sleep(0.5)
        yield address, workers, procs
    finally:
        for p, f in procs:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGTERM)
        for p, f in procs:
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
            f.close()


def test_the_same_campaign_on_a_scheduler_with_two_workers(dask_cluster, short_file, reference, tmp_path):
    address, workers, _ = dask_cluster
    out = tmp_path / "out"
    p = subprocess.run(CLI + ["run", str(short_file), "--out", str(out), "--scheduler", address, "--no-plots"], env=env(), capture_output=True, text=True, timeout=180)
    assert p.returncode == 0, p.stderr
    rows = table(out)
    assert stable(rows) == stable(table(reference[0]))
    assert {r["worker"] for r in rows} == set(workers.values())  # both workers took cases


def test_a_killed_worker_loses_no_case(dask_cluster, tmp_path, fmus):
    """One of the two workers is killed (its whole process group) while the campaign runs: Dask
    reruns its case on the other worker, and every case is in the table once."""
    address, workers, procs = dask_cluster
    f = write(tmp_path, SHORT.replace("runs = 3", "runs = 6").replace("stop_time = 1.5", "stop_time = 3.0"))
    out = tmp_path / "out"
    p = subprocess.Popen(CLI + ["run", str(f), "--out", str(out), "--scheduler", address, "--no-plots"], env=env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        journal = out / "journal.jsonl"
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and p.poll() is None:
            if journal.exists() and journal.read_text().count("\n") >= 3:
                break
            time.sleep(0.02)
        assert p.poll() is None
        worker1 = procs[1][0]
        os.killpg(worker1.pid, signal.SIGKILL)
        worker1.wait()
        stdout, stderr = p.communicate(timeout=180)
    finally:
        if p.poll() is None:
            p.kill()
            p.wait()
    assert p.returncode == 0, stderr
    rows = table(out)
    assert [r["case"] for r in rows] == list(range(12)) and all(r["status"] == "ok" for r in rows)
    assert sorted(json.loads(x)["case"] for x in journal.read_text().splitlines()[1:]) == list(range(12))
    assert workers["w2"] in {r["worker"] for r in rows}


# ----------------------------------------------------------------------------- the second FMU


def test_mission_case_equals_the_mission_cosim_fmpy_master(fmus):
    """The nominal system of examples/mission.ssd as one campaign case against the example's own
    fmpy master: same FMUs, same Jacobi order, same time arithmetic, so the approach error is the
    same to the bit (asserted to 1e-12 m, far below the mission's 1e-5 m scales)."""
    from ffs import mission as mc

    comps, _ = mc.read_ssd()
    camp = ffs_campaign.from_dict(
        dict(
            stop_time=2.0, step=0.01, start=comps["servicer"][1], target=dict(start=comps["target"][1]),
            metrics=dict(
                gap=dict(signal="|ee.position - target:grasp.position|", reduce="final"),
                gap0=dict(signal="|ee.position - target:grasp.position|", reduce="max", window=[0, 0]),
                angle=dict(signal="angle(ee.orientation, target:grasp.orientation)", reduce="final"),
            ),
        ),
        fmu_dir=fmus,
    )
    assert {(c[1], c[3]) for c in camp.connections} == {(c[1], c[3]) for c in mc.read_ssd()[1]}
    spec = camp.case_spec(0)
    row = simulate.run_case(spec, {k: f.path.read_bytes() for k, f in camp.fmus.items()})
    assert row["status"] == "ok", row["error"]
    times, out = mc.run_fmpy(2.0, 0.01, fmus)
    dp, ang, _ = mc.approach(out)
    assert abs(row["gap"] - np.linalg.norm(dp[-1])) <= 1e-12
    assert abs(row["gap0"] - np.linalg.norm(dp[0])) <= 1e-12 and row["gap0"] == pytest.approx(0.02, abs=1e-5)
    assert abs(row["angle"] - ang[-1]) <= 1e-12


def test_the_example_campaigns_are_valid(fmus):
    s = ffs_campaign.load(REPO / "examples/campaigns/stiffness_dispersion.toml", fmu_dir=fmus)
    assert {p.name for p in s.grid} == {"controller"} and s.grid[0].values == [1, 2]
    assert len(s.parameters[1].variables) == 7 and s.parameters[1].relative
    m = ffs_campaign.load(REPO / "examples/campaigns/mission_dispersion.toml", fmu_dir=fmus)
    assert set(m.fmus) == {"servicer", "target"} and len(m.connections) == 19
    assert {"final_approach_error", "sigma_min"} <= {x.name for x in m.metrics}


def test_the_paper_sweep_campaign_equals_the_direct_sweep_run(fmus):
    """ffs.paper's sweep point (examples/paper_scenarios.py) through the campaign engine's worker equals the
    same point through its own single-run function (fmpy.simulate_fmu): same start values, same
    window, so the same maximum (1e-12 relative; the angle 1e-9, matrix vs quaternion formula)."""
    from ffs import paper as ps

    fmu = fmus / "FreeFloatingServicer.fmu"
    camp = ps.sweep_campaign(fmu, (3e4,), True, 0.01)
    assert camp.n_cases == 4
    spec = camp.case_spec(3)  # ID, K = 3e4, T = 2 s
    assert camp.case_inputs(3) == dict(controller=2, K=3e4, b_scale=1.0, duration=2.0, substeps=2)
    row = simulate.run_case(spec, {"servicer": fmu.read_bytes()})
    ps.init_worker(str(fmu))
    direct = ps.sweep_task(2, 3e4, 2.0, 0.01)
    assert row["status"] == "ok"
    assert row["pos_track_max"] == pytest.approx(direct["pos_track_max"], rel=1e-12)
    assert row["pos_run_max"] == pytest.approx(direct["pos_run_max"], rel=1e-12)
    assert row["ang_track_max"] == pytest.approx(direct["ang_track_max"], rel=1e-9)


# ----------------------------------------------------------------------------- bad files


HEAD = 'stop_time = 1.0\nstep = 0.01\n[metrics.e]\nsignal = "|error.position|"\nreduce = "max"\n'


@pytest.mark.parametrize(
    "text, expected",
    [
        (HEAD + '[parameters.stiffness]\ndistribution = "uniform"\nlow = "abc"\nhigh = 2.0\nvariables = ["joint.stiffness[1]"]\n',
         ['parameters.stiffness.low: expected a number, got "abc"']),
        (HEAD + '[parameters."joint.stiffness[1]"]\ndistribution = "uniform"\nlow = "abc"\nhigh = 2.0\n',
         ['parameters.joint.stiffness[1].low: expected a number, got "abc"']),
        (HEAD + '[start]\n"joint.stifness[1]" = 1.0\n',
         ["start.joint.stifness[1]: FreeFloatingServicer has no variable 'joint.stifness[1]'", "did you mean 'joint.stiffness[1]'",
          "joint.stiffness[1..7]", "maneuver.duration"]),
        (HEAD + '[start]\n"tau[1]" = 1.0\n', ["start.tau[1]: tau[1] is an output of FreeFloatingServicer"]),
        (HEAD + "[start]\ncontroller = 1.5\n", ["start.controller: controller is Integer: expected an integer, got 1.5"]),
        (HEAD + '[parameters.k]\ndistribution = "gauss"\n', ["parameters.k.distribution: expected one of grid, uniform, normal, log-uniform"]),
        (HEAD + '[parameters.k]\ndistribution = "log-uniform"\nlow = -1.0\nhigh = 2.0\nvariables = ["joint.stiffness[1]"]\n',
         ["parameters.k.low: expected a number > 0, got -1"]),
        (HEAD + '[parameters.k]\ndistribution = "uniform"\nlow = 0.0\nhigh = 2.0\nvariables = ["controller"]\n',
         ["parameters.k: controller is Integer: a uniform distribution draws real numbers; use a grid"]),
        (HEAD + '[metrics.f]\nsignal = "|error.pos|"\nreduce = "max"\n', ["metrics.f.signal: FreeFloatingServicer has no variable 'error.pos'", "error.position[1..3]"]),
        (HEAD + '[metrics.f]\nsignal = "q[1]"\nreduce = "median"\n', ["metrics.f.reduce: expected one of max, min, max-abs, final, mean, rms, crossing"]),
        (HEAD + '[metrics.f]\nsignal = "q[1]"\nreduce = "max"\nwindow = [0, "maneuver.stat"]\n', ["metrics.f.window[2]: FreeFloatingServicer has no variable 'maneuver.stat'"]),
        (HEAD + '[metrics.f]\nsignal = "q[1]"\nreduce = "max"\nwindow = [0, 20]\n', ["metrics.f.window: ", "stop_time = 1"]),
        (HEAD + '[metrics.f]\nsignal = "q[1]"\nreduce = "crossing"\n', ["metrics.f.threshold: expected a number, got"]),
        (HEAD + '[parameters.r]\ndistribution = "uniform"\nlow = 0.0\nhigh = 1.0\nvariables = ["target:tumble.rate"]\n',
         ["parameters.r.variables[1]: 'target:tumble.rate' names the target FMU, but the campaign has no [target] table"]),
        (HEAD + '[target]\n[target.start]\n"tumble.rat" = 0.1\n', ["target.start.tumble.rat: TumblingTarget has no variable 'tumble.rat'", "tumble.rate"]),
        (HEAD + "[target]\n", ["start.trajectory: with a [target] the servicer must follow its inputs: set trajectory = 0"]),
        ("runs = 4\n" + HEAD + "[start]\ncontroller = 2\n", ["runs: 4 runs would repeat identical cases: no parameter is random"]),
        ("stop_tme = 3\n" + HEAD, ["stop_tme: unknown key (did you mean 'stop_time'?)"]),
        (HEAD + '[start]\n"q0[1]" = 0.1\n[parameters.q]\nvalues = [0.1, 0.2]\nvariables = ["q0[1]"]\n', ["parameters.q: q0[1] is already set by start.q0[1]"]),
        ('stop_time = 1.0\nstep = 0.3\n', ["step: stop_time = 1 s is not a whole number of steps of 0.3 s", "metrics: missing"]),
        ("stop_time = = 1\n", ["not valid TOML"]),
    ],
)
def test_bad_campaign_files_get_a_clear_error_naming_the_key(tmp_path, fmus, text, expected):
    f = write(tmp_path, text)
    with pytest.raises(ffs_campaign.CampaignError) as e:
        ffs_campaign.load(f, fmu_dir=fmus)
    msg = str(e.value)
    for x in expected:
        assert x in msg, msg


def test_the_cli_rejects_a_bad_file_before_anything_runs(tmp_path, fmus):
    f = write(tmp_path, HEAD + '[start]\n"joint.stifness[1]" = 1.0\ncontroller = "two"\n')
    out = tmp_path / "out"
    p = subprocess.run(CLI + ["run", str(f), "--out", str(out)], env=env(), capture_output=True, text=True, timeout=60)
    assert p.returncode == 2
    assert "start.joint.stifness[1]: FreeFloatingServicer has no variable" in p.stderr
    assert 'start.controller: controller is Integer: expected an integer, got "two"' in p.stderr  # every problem at once
    assert not out.exists()
