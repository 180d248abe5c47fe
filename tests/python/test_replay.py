"""The 3D replay page (ffs.replay, docs/replay.md), checked in a real browser: headless
Chromium (Debian's, through Playwright) opens the pages from file:// with the network off, in
one session for the module. FFS_ARMS_LONG=1 adds an arm built by `fmu-build --urdf` with STL
meshes, two of them missing."""

import io
import os
import sys

import numpy as np
import pytest

from conftest import FMU_DIR, REPO

sys.path.insert(0, str(REPO / "tests" / "replay"))
import make_arms  # noqa: E402

LONG = os.environ.get("FFS_ARMS_LONG") == "1"
FK_TIMES = 20
TOL_POSITION, TOL_ANGLE = 1e-6, 1e-6  # m, rad (issue 33)


@pytest.fixture(scope="module")
def chromium():
    from ffs.replay import browser

    try:
        with browser.session() as b:
            yield b
    except browser.Unavailable as e:
        pytest.skip(f"no headless Chromium: {e} (scripts/setup.sh installs Debian's chromium)")


@pytest.fixture(scope="module")
def capture(tmp_path_factory):
    """The default capture (40 s at 10 ms, grasp at 3 s) through the fmpy master, and its page."""
    from ffs import capture, replay

    out = tmp_path_factory.mktemp("capture")
    record = replay.system_record(capture.TRACE, capture.SSD)
    times, traces = capture.run_fmpy(40.0, 0.01, capture.GRASP_TIME, record=record)
    info = replay.write_system(out / "replay.html", capture.SSD, times, traces, record, strip=False,
                               grasp_time=capture.GRASP_TIME)
    sig = replay.trace_signals(record["servicer"], traces["servicer"])
    return dict(info=info, times=times, signals=sig)


def rotation_angle(Ra, Rb):
    from ffs.rotations import rotation_angle as angle

    return float(angle(Ra @ Rb.T))


def fk_agreement(page, times, signals, k_rows):
    """Max |page flange − ee.position| (m) and angle to ee.orientation (rad) over `k_rows`
    (indices of the run's rows, equal to the page's samples when it keeps every row)."""
    from ffs import replay
    from ffs.rotations import quat_to_matrix

    p_fmu = replay.vector(signals, "ee.position", 3)
    R_fmu = quat_to_matrix(replay.vector(signals, "ee.orientation", 4))
    page_t = np.array(page.js("Array.from(window.replay.times)"))
    ks = [int(np.searchsorted(page_t, times[row])) for row in k_rows]
    assert all(page_t[k] == times[row] for k, row in zip(ks, k_rows))
    dp, da = 0.0, 0.0
    for row, f in zip(k_rows, page.js("ks => ks.map(k => window.replay.fk(k))", ks)):
        dp = max(dp, float(np.linalg.norm(np.array(f["p"]) - p_fmu[row])))
        da = max(da, rotation_angle(np.array(f["R"]).reshape(3, 3), R_fmu[row]))
    return dp, da


def picture(png: bytes):
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)


def test_the_capture_page_is_one_file_within_the_size_bound(capture):
    """40 s at 10 ms: every sample kept, the grasp found, at most 5 MB, nothing fetched."""
    from ffs import replay

    info = capture["info"]
    print(f"\ncapture replay: {info['bytes']} bytes, {info['samples']} samples")
    assert info["rows"] == info["samples"] == 4001
    assert info["bytes"] <= replay.SIZE_LIMIT
    assert info["grasp_time"] == pytest.approx(3.01)
    text = info["path"].read_text()
    assert "default-src 'none'" in text and "<script src" not in text and "import(" not in text


def test_the_capture_replay_draws_offline_in_chromium(chromium, capture):
    """At 1280 × 800 from file:// offline: no console error, a drawn canvas, three different
    pictures at t = 0, at the grasp and at the end, and the base box drawn where base.position
    puts it (projected with the page's camera, within 3 px)."""
    from ffs import replay
    from ffs.replay.browser import Page

    page = Page(chromium, capture["info"]["path"]).open(t=0.0)
    try:
        shots, centres = {}, []
        base = replay.vector(capture["signals"], "base.position", 3)
        for label, t in (("start", 0.0), ("grasp", capture["info"]["grasp_time"]), ("end", 40.0)):
            k = page.at(t)
            shots[label] = picture(page.screenshot())
            cam = page.js("window.replay.camera()")
            M = np.array(cam["matrix"]).reshape(4, 4).T  # column-major
            row = int(np.searchsorted(capture["times"], page.js("k => window.replay.times[k]", k)))
            clip = M @ np.append(base[row], 1.0)
            px = np.array([(clip[0] / clip[3] + 1) / 2 * cam["width"], (1 - clip[1] / clip[3]) / 2 * cam["height"]])
            drawn = np.array(page.js("window.replay.project(window.replay.baseBoxCenter())"))
            centres.append(float(np.linalg.norm(px - drawn)))
            x, y = np.round(px).astype(int)
            assert shots[label][y, x].tolist() != [13, 20, 36], f"{label}: no base at its centre {px}"
        assert not page.errors, page.errors
        assert page.js("window.replay.errors") == []
    finally:
        page.close()
    print(f"\nbase box centre vs base.position, projected: {max(centres):.2e} px")
    assert max(centres) <= 3.0
    for label, img in shots.items():
        assert img.shape == (800, 1280, 3), label
        assert img.reshape(-1, 3).std(axis=0).max() > 10, f"{label}: a blank canvas"
    for a, b in (("start", "grasp"), ("grasp", "end"), ("start", "end")):
        assert np.abs(shots[a] - shots[b]).sum(axis=2).astype(bool).mean() > 1e-3, f"{a} and {b} look the same"


def test_the_page_kinematics_are_the_fmus_for_the_shipped_arm(chromium, capture):
    """The page's forward kinematics of its stored samples at 20 times: the flange of
    ee.position to 1e-6 m and ee.orientation to 1e-6 rad."""
    from ffs.replay.browser import Page

    page = Page(chromium, capture["info"]["path"]).open(t=0.0)
    try:
        rows = np.linspace(0, len(capture["times"]) - 1, FK_TIMES).round().astype(int)
        dp, da = fk_agreement(page, capture["times"], capture["signals"], rows)
    finally:
        page.close()
    print(f"\nshipped arm, page FK vs FMU at {FK_TIMES} times: {dp:.2e} m, {da:.2e} rad")
    assert dp < TOL_POSITION and da < TOL_ANGLE


def test_the_film_strip_is_six_frames_drawn_by_the_page(chromium, capture, tmp_path):
    """replay_strip.png: six 400 × 300 frames across the run, one at the grasp, none alike."""
    from ffs.replay import browser

    png = browser.film_strip(capture["info"]["path"], tmp_path / "replay_strip.png", browser=chromium)
    img = picture(png.read_bytes())
    assert img.shape == (300, 2400, 3)
    frames = [img[:, 400 * i + 2:400 * (i + 1)] for i in range(6)]
    for i in range(5):
        assert np.abs(frames[i] - frames[i + 1]).sum() > 0, f"frames {i} and {i + 1} are the same"


def _ur5(tmp_path):
    """The UR5 servicer that test_arms.py builds; built here when it is not fresh."""
    fmu = FMU_DIR / "Ur5Servicer.fmu"
    shipped = FMU_DIR / "FreeFloatingServicer.fmu"
    if not fmu.is_file() or fmu.stat().st_mtime < shipped.stat().st_mtime:
        import test_arms

        test_arms.build(REPO / "tests" / "reference" / "arms" / "ur5.urdf", "Ur5Servicer", "--parameters",
                        REPO / "tests" / "arms" / "ur5.toml")
    return fmu


def test_the_page_kinematics_are_the_fmus_for_a_reference_arm(chromium, tmp_path):
    """The same for the UR5 of tests/reference/arms (6 joints, its own flange rule), over its
    Jacobian-transpose manoeuvre."""
    from ffs import replay
    from ffs.fmus import simulate
    from ffs.replay.browser import Page

    fmu = _ur5(tmp_path)
    r = simulate(fmu, {"controller": 1}, replay.outputs(6), stop_time=12.0, output_interval=0.01)
    info = replay.write(tmp_path / "replay.html", None, r, fmu, strip=False)
    sig = replay.signals(r)
    page = Page(chromium, info["path"]).open(t=0.0)
    try:
        rows = np.linspace(0, len(r) - 1, FK_TIMES).round().astype(int)
        dp, da = fk_agreement(page, np.asarray(r["time"]), sig, rows)
        assert not page.errors, page.errors
    finally:
        page.close()
    print(f"\nUR5, page FK vs FMU at {FK_TIMES} times: {dp:.2e} m, {da:.2e} rad ({info['bytes']} bytes)")
    assert dp < TOL_POSITION and da < TOL_ANGLE


def test_a_run_of_1e5_rows_gives_a_page_within_the_bound(chromium, tmp_path):
    """100 s at 1 ms (100001 rows) with a grasp at 37.0125 s: decimated to MAX_SAMPLES, the rows
    around the grasp kept, within 5 MB, and the page's flange still the FMU's."""
    from ffs import cosim, replay
    from ffs.replay.browser import Page

    fmu = cosim.Fmu.extract(FMU_DIR / "FreeFloatingServicer.fmu")
    names = [n for n in replay.outputs(7) if fmu.types.get(n) == "Real"]
    try:
        times, traces = cosim.simulate({"servicer": fmu}, 100.0, 1e-3, record={"servicer": names},
                                       events=[(37.0125, "servicer", "grasp", True)])
    finally:
        fmu.close()
    sig = replay.trace_signals(names, traces["servicer"])
    info = replay.write(tmp_path / "replay.html", times, sig, FMU_DIR / "FreeFloatingServicer.fmu", strip=False,
                        grasp_time=37.0125)
    print(f"\n{info['rows']} rows: page of {info['bytes']} bytes, {info['samples']} samples")
    assert info["rows"] == 100_001
    assert info["samples"] <= replay.MAX_SAMPLES + 2 and info["bytes"] <= replay.SIZE_LIMIT
    page = Page(chromium, info["path"]).open(t=37.014)
    try:
        page_t = np.array(page.js("Array.from(window.replay.times)"))
        k_g = int(np.searchsorted(times, 37.0125 - 5e-10)) + 1  # grasped from the next row
        assert times[k_g - 1] in page_t and times[k_g] in page_t
        rows = [int(np.searchsorted(times, t)) for t in page_t[:: len(page_t) // 10]] + [k_g]
        dp, da = fk_agreement(page, times, sig, rows)
        assert not page.errors, page.errors
    finally:
        page.close()
    assert dp < TOL_POSITION and da < TOL_ANGLE


def test_visual_primitives_are_drawn(chromium, tmp_path):
    """The shipped arm with <visual> boxes, cylinders and spheres (tests/replay/visual_arm.urdf,
    the same kinematics): each is drawn, the base from its visual, no capsule; no error."""
    from ffs import replay
    from ffs.fmus import simulate
    from ffs.replay.browser import Page

    urdf = REPO / "tests" / "replay" / "visual_arm.urdf"
    assert urdf.read_text() == make_arms.visual_arm(), "regenerate: python tests/replay/make_arms.py --visual " + str(urdf)
    fmu = make_arms.fmu_like_fmu_build(FMU_DIR / "FreeFloatingServicer.fmu", urdf, tmp_path / "Visual.fmu")
    r = simulate(fmu, {}, replay.outputs(7), stop_time=4.0, output_interval=0.02)
    info = replay.write(tmp_path / "replay.html", None, r, fmu, strip=False)
    page = Page(chromium, info["path"]).open(t=2.0)
    try:
        drawn = page.js("window.replay.drawn")
        dp, da = fk_agreement(page, np.asarray(r["time"]), replay.signals(r), [0, 100, 200])
        assert not page.errors, page.errors
    finally:
        page.close()
    assert drawn == {"box": 3, "cylinder": 4, "sphere": 2}, drawn
    assert dp < TOL_POSITION and da < TOL_ANGLE


def test_meshes_are_drawn_and_missing_ones_give_capsules_and_one_warning(chromium, tmp_path):
    """STL and OBJ meshes written by tests/replay/make_arms.py, packed as fmu-build packs them,
    two of them missing: the others are drawn as meshes, the two links as capsules, and one
    warning names both files."""
    from ffs import replay
    from ffs.fmus import simulate
    from ffs.replay.browser import Page

    urdf = make_arms.mesh_arm(tmp_path, missing=("link2", "link5"))
    fmu = make_arms.fmu_like_fmu_build(FMU_DIR / "FreeFloatingServicer.fmu", urdf, tmp_path / "Meshes.fmu")
    r = simulate(fmu, {}, replay.outputs(7), stop_time=2.0, output_interval=0.02)
    said = []
    info = replay.write(tmp_path / "replay.html", None, r, fmu, strip=False, log=said.append)
    assert len(said) == 1 and len(info["warnings"]) == 1, said
    assert "link2.stl" in said[0] and "link5.stl" in said[0] and "capsules" in said[0], said
    page = Page(chromium, info["path"]).open(t=1.0)
    try:
        drawn = page.js("window.replay.drawn")
        assert not page.errors, page.errors
    finally:
        page.close()
    assert drawn == {"mesh": 6, "segment": 2}, drawn


@pytest.mark.skipif(not LONG, reason="an fmu-build --urdf run (about a minute): FFS_ARMS_LONG=1")
def test_fmu_build_packs_the_meshes_it_finds_and_names_the_missing(chromium, tmp_path):
    """`fmu-build --urdf` on the mesh arm, its package found above the URDF's folder: the meshes
    packed with their table, one warning naming the two missing files, and the replay of the
    built FMU draws the meshes it packed."""
    import zipfile

    import test_arms
    from ffs import replay
    from ffs.fmus import simulate
    from ffs.replay.browser import Page

    urdf = make_arms.mesh_arm(tmp_path, missing=("link2", "link5"))
    r = test_arms.fmu_build("--urdf", urdf, "--name", "MeshArmServicer")
    assert r.returncode == 0, r.stderr[-3000:]
    warnings = [line for line in r.stderr.splitlines() if "mesh file(s) not packed" in line]
    assert len(warnings) == 1 and "link2.stl" in warnings[0] and "link5.stl" in warnings[0], r.stderr[-3000:]
    assert "meshes: 6 packed" in r.stderr
    fmu = FMU_DIR / "MeshArmServicer.fmu"
    names = zipfile.ZipFile(fmu).namelist()
    assert "resources/meshes.tsv" in names and sum(n.startswith("resources/meshes/") and not n.endswith("/") for n in names) == 6
    r = simulate(fmu, {}, replay.outputs(7), stop_time=2.0, output_interval=0.02)
    info = replay.write(tmp_path / "replay.html", None, r, fmu, strip=False, log=lambda _: None)
    page = Page(chromium, info["path"]).open(t=1.0)
    try:
        assert page.js("window.replay.drawn")["mesh"] == 6
        assert not page.errors, page.errors
    finally:
        page.close()


def test_a_campaign_case_is_replayed_with_its_draw(tmp_path):
    """`ffs-campaign run … --replay CASE` runs that case again: the same draw as the campaign's
    row (the seed), so the same metrics as the campaign computes for it, and a page."""
    import ffs_campaign
    from ffs_campaign import replay_case
    from ffs_campaign.simulate import run_case

    camp = ffs_campaign.load(REPO / "examples" / "campaigns" / "mission_dispersion.toml", runs=4, fmu_dir=FMU_DIR)
    case = 2
    spec = camp.case_spec(case)
    row = run_case(spec, {inst: camp.fmus[inst].path.read_bytes() for inst in spec["start"]})
    info = replay_case.run(camp, case, tmp_path)
    assert info["inputs"] == spec["inputs"]
    assert info["metrics"] == {m["name"]: row[m["name"]] for m in spec["metrics"]}
    assert info["path"].name == "replay_case2.html" and info["bytes"] > 0
    with pytest.raises(ffs_campaign.common.CampaignError, match="cases 0 to"):
        replay_case.run(camp, camp.n_cases, tmp_path)


def test_outputs_are_read_as_fmi2_scalars_or_fmi3_arrays(tmp_path):
    """`q[1]`… `q[7]` or one (N, 7) array `q` (FMI 3.0), and the same for every vector: the
    same page."""
    from ffs import replay
    from ffs.fmus import simulate

    fmu = FMU_DIR / "FreeFloatingServicer.fmu"
    r = replay.signals(simulate(fmu, {}, replay.outputs(7), stop_time=1.0, output_interval=0.01))
    arrays = {"time": r["time"], "grasped": r["grasped"]}
    for name in {n.split("[")[0] for n in r if "[" in n}:
        arrays[name] = replay.vector(r, name, sum(1 for n in r if n.startswith(name + "[")))
    a = replay.write(tmp_path / "scalars.html", None, r, fmu, strip=False)
    b = replay.write(tmp_path / "arrays.html", None, arrays, fmu, strip=False)
    assert a["path"].read_text() == b["path"].read_text()


def test_a_mesh_table_that_points_outside_resources_is_not_followed(tmp_path):
    """resources/meshes.tsv naming `../modelDescription.xml` or an absolute path: not read, the
    links drawn as capsules, one warning."""
    import zipfile

    from ffs.replay.robot import from_fmu

    urdf = make_arms.mesh_arm(tmp_path)
    fmu = make_arms.fmu_like_fmu_build(FMU_DIR / "FreeFloatingServicer.fmu", urdf, tmp_path / "M.fmu")
    hostile = tmp_path / "Hostile.fmu"
    with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(hostile, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "resources/meshes.tsv":
                lines = data.decode().splitlines()
                lines[1] = lines[1].split("\t")[0] + "\t../modelDescription.xml"
                lines[2] = lines[2].split("\t")[0] + "\t/etc/passwd"
                data = "\n".join(lines).encode()
            dst.writestr(item, data)
    said = []
    robot = from_fmu(hostile, log=said.append)
    assert len(said) == 1 and "base.stl (unreadable)" in said[0] and "link1.stl (unreadable)" in said[0], said
    kinds = [s["kind"] for link in robot.links for s in link.shapes]
    assert kinds.count("mesh") == 6 and "segment" in kinds and any(s.get("role") == "base" for l in robot.links for s in l.shapes)
