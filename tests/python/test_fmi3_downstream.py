"""Everything downstream of the FMUs on the FMI 3.0 FMUs (target/fmu/fmi3/, issue 32): the
`ffs.cosim` master, the campaign runner and the capture pipeline, with the FMI 2.0 names of
their user-facing APIs (`q[2]` is element 2 of the FMI 3.0 array `q`, ffs.variables), give the
same numbers to the bit as on the FMI 2.0 FMUs of the same build (one shared library: any
difference is a bug of the name -> (value reference, index) resolution or of the FMI 3.0 calls).

Needs `cargo run --release -p fmu-build` (both versions are built by default). About 15 s.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from conftest import FMU_DIR
from test_campaign import SHORT

FMU3_DIR = FMU_DIR / "fmi3"

pytestmark = pytest.mark.skipif(not (FMU3_DIR / "FreeFloatingServicer.fmu").is_file(),
                                reason="run `cargo run --release -p fmu-build` first")


def same_bits(a, b) -> bool:
    a, b = np.ascontiguousarray(a, dtype=np.float64), np.ascontiguousarray(b, dtype=np.float64)
    return a.shape == b.shape and np.array_equal(a.view(np.uint64), b.view(np.uint64))


@pytest.fixture(scope="module")
def unzipped():
    from ffs.cosim import Fmu

    out = {(v, m): Fmu.extract((FMU3_DIR if v == 3 else FMU_DIR) / f"{m}.fmu")
           for v in (2, 3) for m in ("FreeFloatingServicer", "TumblingTarget")}
    yield out
    for f in out.values():
        f.close()


def test_the_resolver_names_fmi3_array_elements_as_fmi2_scalars(unzipped):
    from ffs.variables import Layout

    f2, f3 = unzipped[(2, "FreeFloatingServicer")], unzipped[(3, "FreeFloatingServicer")]
    assert (f2.major, f3.major) == (2, 3)
    assert set(f3.elements) == set(f2.elements), "the same names in both versions"
    q, q3 = f3.elements["q[3]"], f3.elements["q[1]"]
    assert (q.vr, q.index, q.size, q.type, q.fmi_type) == (f2.vr["q[1]"], 2, 7, "Real", "Float64")
    assert q3.vr == q.vr and f3.elements["controller"].type == "Enumeration"
    assert {n: e.start for n, e in f3.elements.items()} == {n: e.start for n, e in f2.elements.items()}
    assert {n: e.type for n, e in f3.elements.items() if e.type != "Enumeration"} == {
        n: e.type for n, e in f2.elements.items() if n not in ("controller", "trajectory", "integrator", "baseMode")}
    # whole arrays in order: read in place; anything else gathered from the arrays read once each
    whole = Layout.of([f3.elements[f"q[{i}]"] for i in range(1, 8)] + [f3.elements["tau[1]"]])
    assert whole.vrs == [q.vr, f3.elements["tau[1]"].vr] and whole.n_values == 14 and whole.gather == list(range(8))
    assert Layout.of([f3.elements[f"q[{i}]"] for i in range(1, 8)]).gather is None
    mixed = Layout.of([f3.elements["tau[3]"], f3.elements["q[2]"], f3.elements["tau[1]"]])
    assert mixed.n_values == 14 and mixed.gather == [2, 8, 0]
    assert Layout.of([f2.elements["tau[3]"], f2.elements["q[2]"]]).gather is None  # FMI 2.0: always in place


def run_pair(unzipped, version, **kw):
    from ffs.cosim import simulate

    fmus = {"target": unzipped[(version, "TumblingTarget")], "servicer": unzipped[(version, "FreeFloatingServicer")]}
    return simulate(fmus, **kw)


def test_cosim_master_is_bit_identical_on_fmi2_and_fmi3(unzipped):
    """Two FMUs, connections of whole arrays and of single elements (the rest of the array kept
    as it stands), start values of elements, an enumeration and a Boolean, an event on a Boolean
    input, records out of order: the same bits from both versions, and from a mixed system."""
    from ffs import mission

    comps, links = mission.read_ssd()
    start = {"target": comps["target"][1], "servicer": {**comps["servicer"][1], "joint.stiffness[3]": 7000.0,
                                                        "controller": 2, "flexibleJoints": True}}
    # every link but one element of target.velocity: that input keeps its start value in both
    links = [c for c in links if c[3] != "target.velocity[2]"]
    record = {"servicer": ["tau[3]", "q[2]", "error.position[1]", "tau[1]", "graspWrench.force[2]"],
              "target": [f"grasp.position[{i}]" for i in (1, 2, 3)]}
    kw = dict(stop=0.5, step=0.01, start=start, connections=links, record=record,
              events=[(0.2, "servicer", "grasp", True), (0.3, "servicer", "jt.Kp[2]", 900.0)])
    t2, r2 = run_pair(unzipped, 2, **kw)
    t3, r3 = run_pair(unzipped, 3, **kw)
    assert same_bits(t2, t3)
    for inst in record:
        assert r3[inst].shape == (51, len(record[inst]))
        assert same_bits(r2[inst], r3[inst]), inst
    assert np.abs(r2["servicer"][-1, 4]) > 0, "the grasp took effect"
    from ffs.cosim import simulate

    mixed = {"target": unzipped[(3, "TumblingTarget")], "servicer": unzipped[(2, "FreeFloatingServicer")]}
    _, rm = simulate(mixed, **kw)
    assert all(same_bits(r2[i], rm[i]) for i in record)


def test_fmi3_failures_name_the_fmi3_call_and_keep_the_fmus_message(unzipped):
    from ffs.cosim import CosimError, simulate

    f = {"servicer": unzipped[(3, "FreeFloatingServicer")]}
    with pytest.raises(CosimError, match=r"setting joint\.stiffness\[3\] = -1\.0.*must be in \[1, 10000000000\]"):
        simulate(f, 0.1, 0.01, start={"servicer": {"joint.stiffness[3]": -1.0}}, record={"servicer": ["q[1]"]})
    with pytest.raises(CosimError, match=r"`controller` must be in \[0, 2\], received 7"):
        simulate(f, 0.1, 0.01, start={"servicer": {"controller": 7}})


# test_campaign.py's short campaign (6 cases, 1.5 s), with a line for the FMI version
SMALL = SHORT.replace("step = 0.01\n", "step = 0.01\n{fmi}\n", 1)


def test_the_same_campaign_on_fmi2_and_fmi3_gives_the_same_table(tmp_path):
    """The FMI 3.0 servicer by `fmi = 3` (the packaged target/fmu/fmi3/) and by detection (its
    path given): the same table as the FMI 2.0 one, every number bit for bit."""
    import ffs_campaign
    from ffs_campaign import simulate

    tables = {}
    for label, fmi in (("2", ""), ("3", "fmi = 3"), ("3-path", f'fmu = "{FMU3_DIR / "FreeFloatingServicer.fmu"}"')):
        p = tmp_path / f"c{label}.toml"
        p.write_text(SMALL.replace("{fmi}", fmi))
        camp = ffs_campaign.load(p, fmu_dir=FMU_DIR)
        assert camp.fmus["servicer"].fmi == (2 if label == "2" else 3)
        data = {k: f.path.read_bytes() for k, f in camp.fmus.items()}
        rows = [simulate.run_case(camp.case_spec(i), data) for i in range(camp.n_cases)]
        tables[label] = [{k: v for k, v in r.items() if k not in ("wall_time_s", "worker")} for r in rows]
    assert len(tables["2"]) == 6 and all(r["status"] == "ok" for r in tables["2"]), tables["2"]
    a = json.dumps(tables["2"])
    assert json.dumps(tables["3"]) == a and json.dumps(tables["3-path"]) == a  # repr of floats: exact
    # the campaign's own engine (table files) agrees too: a one-worker run of the FMI 3.0 campaign
    with ffs_campaign.cluster(workers=1) as client:
        out = tmp_path / "out3"
        o = ffs_campaign.run(ffs_campaign.load(tmp_path / "c3.toml", fmu_dir=FMU_DIR), out, client=client, progress=False,
                             plots=False)
    import pyarrow.parquet as pq

    assert (o.ok, o.failed) == (6, 0)
    assert "(FreeFloatingServicer, FMI 3.0, sha256" in (out / "summary.md").read_text()
    rows = [{k: v for k, v in r.items() if k not in ("wall_time_s", "worker")} for r in pq.read_table(out / "results.parquet").to_pylist()]
    assert json.dumps(rows) == a


def test_a_wrong_fmi_key_is_a_clear_error(tmp_path):
    import ffs_campaign

    p = tmp_path / "c.toml"
    p.write_text(SMALL.replace("{fmi}", f'fmi = 3\nfmu = "{FMU_DIR / "FreeFloatingServicer.fmu"}"'))
    with pytest.raises(ffs_campaign.CampaignError, match="is an FMI 2.0 FMU, but the campaign says fmi = 3"):
        ffs_campaign.load(p, fmu_dir=FMU_DIR)
    p.write_text(SMALL.replace("{fmi}", "fmi = 4"))
    with pytest.raises(ffs_campaign.CampaignError, match="fmi: expected 2 or 3"):
        ffs_campaign.load(p, fmu_dir=FMU_DIR)


def test_the_capture_on_fmi3_equals_the_capture_on_fmi2():
    """The capture system (three FMUs, the grasp event) through ffs.ssp.System with --fmu-dir
    target/fmu/fmi3: every traced output the same to the bit as with the FMI 2.0 FMUs."""
    from ffs import capture

    r2 = capture.run_fmpy(3.6, 0.01, 3.0, fmu_dir=FMU_DIR)
    r3 = capture.run_fmpy(3.6, 0.01, 3.0, fmu_dir=FMU3_DIR)
    assert same_bits(r2[0], r3[0])
    for c in capture.TRACE:
        assert same_bits(r2[1][c], r3[1][c]), c
    assert np.abs(capture.col(r3[1], "servicer", "graspWrench.force", 3)[-1]).max() > 0


def test_libcosim_refuses_the_fmi3_fmus_and_says_why(tmp_path):
    """libcosimpy 0.0.6's libcosim has no FMI 3.0 (docs/verification.md, importer matrix): the
    capture's .ssp of FMI 3.0 FMUs is refused with libcosim's own reason, which ffs.libcosim
    passes on (the capture pipeline writes it into its results.md). Should a later libcosim
    run it, this fails and the matrix is to be updated."""
    pytest.importorskip("libcosimpy")
    from ffs import capture, libcosim, ssp

    p = ssp.pack(capture.SSD, tmp_path, FMU3_DIR)
    with pytest.raises(RuntimeError, match="Unsupported FMI version for FMU"):
        libcosim.run(p, {"servicer": ["q[1]"]}, 0.02, 0.01)


def test_fmus_simulate_takes_fmi2_names_on_fmi3(unzipped):
    """ffs.fmus.simulate (fmpy's simulate_fmu, the facility's free-floating reference) with FMI
    2.0 names on the FMI 3.0 FMU: the same columns, bit for bit."""
    from ffs.fmus import simulate

    sv = {"controller": 2, "q0[2]": 0.5, "joint.stiffness[4]": 9000.0, "flexibleJoints": False}
    outs = ["tau[4]", "q[2]", "error.position[1]", "singularity.sigmaMin"]
    r2 = simulate(unzipped[(2, "FreeFloatingServicer")], sv, outs, stop_time=0.2, output_interval=0.01)
    r3 = simulate(unzipped[(3, "FreeFloatingServicer")], sv, outs, stop_time=0.2, output_interval=0.01)
    assert list(r3.dtype.names) == ["time"] + outs and len(r3) == len(r2) == 21
    for n in ["time"] + outs:
        assert same_bits(r2[n], r3[n]), n
    assert r3["q[2]"][0] == 0.5


def test_a_two_fmu_campaign_case_is_the_same_on_fmi3():
    """examples/mission.ssd's system as a campaign case ([target], its connections made from the
    FMI 2.0 names grasp.X -> target.X): the same row with fmi = 3 as with the FMI 2.0 FMUs."""
    import ffs_campaign
    from ffs import mission
    from ffs_campaign import simulate

    comps, _ = mission.read_ssd()
    rows = []
    for fmi in (2, 3):
        camp = ffs_campaign.from_dict(dict(
            fmi=fmi, stop_time=1.0, step=0.01, start=comps["servicer"][1], target=dict(start=comps["target"][1]),
            metrics=dict(gap=dict(signal="|ee.position - target:grasp.position|", reduce="final"),
                         angle=dict(signal="angle(ee.orientation, target:grasp.orientation)", reduce="max"))), fmu_dir=FMU_DIR)
        assert {f.fmi for f in camp.fmus.values()} == {fmi} and len(camp.connections) >= 12
        row = simulate.run_case(camp.case_spec(0), {k: f.path.read_bytes() for k, f in camp.fmus.items()})
        assert row["status"] == "ok", row["error"]
        rows.append(json.dumps({k: v for k, v in row.items() if k not in ("wall_time_s", "worker")}))
    assert rows[0] == rows[1]
