"""The paper's simulation study (§4), run by ffs.paper (examples/paper_scenarios.py) through the packaged FMU.

The results-table numbers are produced here, in the test run, by the example's own code (quick
mode: 1e-2 s output interval, five sweep points), and the tests check the paper's ranking on them.
No tolerance is one of the paper's numbers (docs/model.md §4): each is a physical or numerical bound,
justified where it is used.
"""

import csv
import math

import numpy as np
import pytest

from ffs import paper as ps
from ffs import rotations as rot


@pytest.fixture(scope="module")
def main_job(servicer_fmu, tmp_path_factory):
    """The README's main job in quick mode (no mission: test_mission.py runs it)."""
    out = tmp_path_factory.mktemp("paper")
    ps.main(["--out", str(out), "--quick", "--no-mission", "--fmu-dir", str(servicer_fmu.parent)])
    with open(out / "results.csv") as f:
        rows = list(csv.DictReader(f))
    table = {(r["scenario"], float(r["duration_s"])): r for r in rows}
    with open(out / "stiffness_sweep.csv") as f:
        sweep = list(csv.DictReader(f))
    return out, table, sweep


def val(table, key, duration, col):
    return float(table[(key, duration)][col])


def test_every_scenario_ran_and_every_figure_was_written(main_job):
    out, table, _ = main_job
    assert set(table) == {(k, d) for k in ps.SCENARIOS for d in ps.DURATIONS}
    for (k, d), r in table.items():
        assert r["failed"] == "", (k, d, r["failed"])
        tag = f"T{d:g}s"
        for fig in ps.SCENARIOS[k]["figs"]:
            (png,) = out.glob(f"{fig}_{k}_*_{tag}.png")
            assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    for d in ps.DURATIONS:
        assert (out / f"fig02_reference_T{d:g}s.png").stat().st_size > 10_000
    assert (out / "stiffness_sweep.png").stat().st_size > 10_000
    md = (out / "results.md").read_text()
    assert "Where we differ from the paper" in md and "| id_flexible | 2 |" in md


@pytest.mark.parametrize("duration", ps.DURATIONS)
def test_ranking_id_rigid_tracks_better_than_jt_rigid(main_job, duration):
    """§4.1 vs §4.2: the inverse-dynamics law (exact model, feed-forward of ẍ_t) beats the
    regulation-only Jacobian transpose. Required by a factor 10: measured ~1000× at both speeds,
    and a mere "<" would also pass if both were equally bad."""
    _, t, _ = main_job
    id_, jt = val(t, "id_rigid", duration, "pos_track_max_m"), val(t, "jt_rigid", duration, "pos_track_max_m")
    assert 0 < id_ < jt / 10, (id_, jt)


@pytest.mark.parametrize("duration", ps.DURATIONS)
def test_id_rigid_steady_state_below_1e_6(main_job, duration):
    """§4.2: ‖Δp‖ ≤ 1e-6 m in the steady state (last second of the run), orientation well below the
    paper's 0.001°."""
    _, t, _ = main_job
    assert val(t, "id_rigid", duration, "pos_steady_m") <= 1e-6
    assert val(t, "id_rigid", duration, "ang_steady_deg") <= 1e-3


@pytest.mark.parametrize("duration", ps.DURATIONS)
def test_id_with_flexible_joints_is_much_worse_than_rigid(main_job, duration):
    """§4.3: the same law on flexible joints degrades: > 10× the rigid error while tracking, and
    a steady-state error > 1e-6 m (it rings on after the manoeuvre)."""
    _, t, _ = main_job
    flex, rigid = val(t, "id_flexible", duration, "pos_track_max_m"), val(t, "id_rigid", duration, "pos_track_max_m")
    assert flex > 10 * rigid, (flex, rigid)
    assert val(t, "id_flexible", duration, "pos_steady_m") > 1e-6


@pytest.mark.parametrize("duration", ps.DURATIONS)
def test_faster_manoeuvre_is_harder(main_job, duration):
    """Tracking error grows with the trajectory's acceleration (∝ 1/T²): the 2 s variant must give
    a larger JT error than the 8 s default, by more than 4× (16× in acceleration)."""
    _, t, _ = main_job
    assert val(t, "jt_rigid", 2.0, "pos_track_max_m") > 4 * val(t, "jt_rigid", 8.0, "pos_track_max_m")


def test_momentum_is_conserved_and_the_base_reacts(main_job):
    """Zero initial momentum, no external force: P and L stay 0 up to round-off (1e-9 kg·m/s is
    ~1e-9 of the arm's momentum scale, 150 kg base × cm/s); and the base does move (free floating)."""
    _, t, _ = main_job
    for r in t.values():
        assert float(r["P_drift_kg_m_s"]) < 1e-9 and float(r["L_drift_N_m_s"]) < 1e-9, r
        assert float(r["base_disp_max_m"]) > 1e-3 and float(r["base_rot_max_deg"]) > 0.1, r


def test_stiffness_sweep_soft_joints_lose_tracking_and_stiff_ones_do_not(main_job):
    """§4.3 sweep (quick grid): at 100 N·m/rad, far below the defaults, ID cannot track (the run
    diverges or the error exceeds 0.1 m); at 1e6 N·m/rad both laws track (error < 0.1 m)."""
    _, _, sweep = main_job
    pick = {(int(r["controller"]), float(r["K"]), float(r["duration"])): r for r in sweep if float(r["b_scale"]) == 1.0}
    for d in ps.DURATIONS:
        assert not float(pick[(2, 100.0, d)]["pos_run_max"]) < 0.1
        for c in (1, 2):
            assert float(pick[(c, 1e6, d)]["pos_run_max"]) < 0.1


def test_sweep_step_rule_is_accurate_at_the_stiffest_point(servicer_fmu):
    """The sweep's integration-step rule (n substeps per ms) against 2n at K = 1e6 N·m/rad: the max
    error changes by < 1e-9 m, i.e. < 1e-6 of the error itself (≈ 4e-3 m at T = 2 s)."""
    ps.init_worker(str(servicer_fmu))
    msg, diffs = ps.step_check(1e6, ps.sweep_settings(1e6)[1], 1e-2)
    assert all(math.isfinite(d) and d < 1e-9 for d in diffs), msg


# ----------------------------------------------------------------------------- the algebra


def test_euler321_and_error_rotation_against_a_known_rotation():
    """R_c R_tᵀ of a current frame rotated by Rz(ψ)Ry(θ)Rx(φ) from the target gives back (ψ, θ, φ)."""
    rng = np.random.default_rng(3)
    for _ in range(20):
        psi, th, phi = rng.uniform(-1.2, 1.2, 3)
        qt = rng.normal(size=4)
        qt /= np.linalg.norm(qt)
        Rt = rot.quat_to_matrix(qt[None])[0]
        c, s = np.cos, np.sin
        Rz = np.array([[c(psi), -s(psi), 0], [s(psi), c(psi), 0], [0, 0, 1]])
        Ry = np.array([[c(th), 0, s(th)], [0, 1, 0], [-s(th), 0, c(th)]])
        Rx = np.array([[1, 0, 0], [0, c(phi), -s(phi)], [0, s(phi), c(phi)]])
        Rc = Rz @ Ry @ Rx @ Rt
        qc = _matrix_to_quat(Rc)
        Re = rot.error_rotation(qc[None], -qt[None])[0]  # hemisphere: -q is the same rotation
        np.testing.assert_allclose(rot.euler321(Re[None])[0], [psi, th, phi], atol=1e-12)
        ang = rot.rotation_angle(Re[None])[0]
        assert ang == pytest.approx(np.arccos((np.trace(Rz @ Ry @ Rx) - 1) / 2), abs=1e-9)


def test_reconstructed_orientation_error_matches_the_fmu_delta_phi(servicer_fmu):
    """Our angle a of R_c R_tᵀ (rebuilt from ee.orientation and reference.orientation) against the
    FMU's own `error.orientation` Δφ = −2ηê, whose norm is 2 cos(a/2) sin(a/2) = sin(a): equal to
    round-off (1e-9 rad allowed; a sign or frame mix-up in either would show at the 0.67° of ID with
    flexible joints, i.e. 1e-2 rad)."""
    ps.init_worker(str(servicer_fmu))
    r = ps.scenario_task("id_flexible", 8.0, 1e-2, None)
    assert r["failed"] == "" and r["ang_track_max"] > 0.1
    assert r["dphi_vs_angle"] < 1e-9


def _matrix_to_quat(R):
    w = math.sqrt(max(0.0, 1 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
    x = math.copysign(math.sqrt(max(0.0, 1 + R[0, 0] - R[1, 1] - R[2, 2])) / 2, R[2, 1] - R[1, 2])
    y = math.copysign(math.sqrt(max(0.0, 1 - R[0, 0] + R[1, 1] - R[2, 2])) / 2, R[0, 2] - R[2, 0])
    z = math.copysign(math.sqrt(max(0.0, 1 - R[0, 0] - R[1, 1] + R[2, 2])) / 2, R[1, 0] - R[0, 1])
    return np.array([w, x, y, z])
