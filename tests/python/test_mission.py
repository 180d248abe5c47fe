"""Mission-level co-simulation (ffs.mission, examples/mission_cosim.py, system examples/mission.ssd):
TumblingTarget.fmu drives FreeFloatingServicer.fmu (trajectory = 0) at a 10 ms communication step,
once with fmpy as the master and once in libcosim (libcosimpy) from an SSP archive."""

import numpy as np
import pytest

from ffs import mission as mc

STOP, STEP = 12.0, 0.01


@pytest.fixture(scope="module")
def fmpy_run(fmu_dir):
    return mc.run_fmpy(STOP, STEP, fmu_dir)


@pytest.fixture(scope="module")
def libcosim_run(fmu_dir, tmp_path_factory):
    # libcosimpy is a declared dependency: if it is missing this fails (ImportError), it does not skip
    ssp = mc.pack_ssp(tmp_path_factory.mktemp("ssp"), fmu_dir)
    times, out, status = mc.run_libcosim(ssp, STOP, STEP)
    return times, out, status


def test_the_ssd_wires_every_grasp_output_to_the_servicer_target_input(fmu_dir):
    from fmpy import read_model_description

    comps, conns = mc.read_ssd()
    assert set(comps) == {"target", "servicer"}
    assert comps["servicer"][1]["trajectory"] == 0
    tgt = read_model_description(str(fmu_dir / "TumblingTarget.fmu"))
    srv = read_model_description(str(fmu_dir / "FreeFloatingServicer.fmu"))
    outs = {v.name for v in tgt.modelVariables if v.causality == "output"}
    ins = {v.name for v in srv.modelVariables if v.causality == "input" and v.name.startswith("target.")}
    assert {(c[1], c[3]) for c in conns} == {(o, "target." + o[len("grasp."):]) for o in outs}
    assert {c[3] for c in conns} == ins
    params = {v.name for v in tgt.modelVariables if v.causality == "parameter"}
    assert set(comps["target"][1]) <= params


def test_the_grasp_point_starts_2_cm_from_the_flange(fmpy_run):
    """The SSD's target centre puts the grasp point 2 cm along +x from the initial flange (the
    servicer's start values), same orientation: a feasible first target, not a jump."""
    _, out = fmpy_run
    dp, ang, _ = mc.approach(out)
    np.testing.assert_allclose(-dp[0], [0.02, 0, 0], atol=1e-5)
    assert ang[0] < 1e-9


def test_fmpy_and_libcosim_agree(fmpy_run, libcosim_run):
    """Same FMUs, same inputs, same (Jacobi) order, same time arithmetic: bit-identical in practice
    (measured 0); 1e-9 allows an ulp-level difference in how a master represents time, which the
    closed loop amplifies to ~1e-12 (measured 9e-13 with t_k = k·h)."""
    t1, a = fmpy_run
    t2, b, status = libcosim_run
    np.testing.assert_allclose(t1, t2, rtol=0, atol=1e-12)
    assert status.current_time == pytest.approx(STOP * 1e9)
    for name in mc.TRACE:
        assert np.all(np.isfinite(b[name][1:]))
    assert mc.compare(a, b) <= mc.AGREE_TOL


def test_the_comparison_can_tell_a_different_run(fmpy_run, fmu_dir):
    """The agreement check is not vacuous: the same system at a 5 ms communication step (the servicer
    then samples the target twice as often) differs from the 10 ms run by far more than 1e-9."""
    _, a = fmpy_run
    t, c = mc.run_fmpy(STOP, STEP / 2, fmu_dir)
    sub = {n: c[n][::2] for n in c}
    assert mc.compare(a, sub) > 1e3 * mc.AGREE_TOL


def test_final_approach_error_is_below_the_physical_bound(fmpy_run, libcosim_run):
    """After closing the 2 cm gap the flange follows the tumbling grasp point. The master holds the
    target read at t_k over the 10 ms step and the servicer samples it at t_k (no extra control
    period), so the reference lags the grasp point by a sawtooth of 0 to |v_g|·h; the impedance
    loop (natural period ≈ 1 s) follows its mean, |v_g|·h/2 ≈ 0.09 mm, plus the steady error to
    the centripetal acceleration, ≤ 3e-5 m: bound ≈ 0.12 mm (mission_cosim.final_bound); measured
    0.111 mm over the last second, 0.099 mm at the end — a 200× reduction of the initial gap
    (0.117 mm at the end with the old one-period delay). Orientation: the grasp frame turns at
    2°/s, i.e. 0.02° per step; bound 0.05°."""
    for out in (fmpy_run[1], libcosim_run[1]):
        dp, ang, _ = mc.approach(out)
        bound = mc.final_bound(out, STEP)
        assert 1e-4 < bound < 1.5e-4
        final = np.linalg.norm(dp[-100:], axis=1).max()  # the whole last second, not one sample
        assert final < bound, (final, bound)
        assert np.degrees(ang[-100:]).max() < 0.05


def test_momentum_is_conserved_and_the_base_reacts(fmpy_run):
    """The target only sends poses: the servicer stays free floating with zero momentum (1e-9 kg·m/s
    and N·m·s: round-off), and its base moves in reaction to the arm."""
    _, out = fmpy_run
    P = mc.col(out, "servicer", "momentum.linear", 3)
    L = mc.col(out, "servicer", "momentum.angular", 3)
    assert np.abs(P).max() < 1e-9 and np.abs(L).max() < 1e-9
    pb = mc.col(out, "servicer", "base.position", 3)
    assert np.linalg.norm(pb - pb[0], axis=1).max() > 1e-4


def test_the_example_writes_its_figures_and_table(fmu_dir, tmp_path):
    s = mc.main(["--out", str(tmp_path), "--fmu-dir", str(fmu_dir)])
    for f in ("approach.png", "base.png"):
        assert (tmp_path / f).read_bytes()[:4] == b"\x89PNG"
    lines = (tmp_path / "mission.csv").read_text().splitlines()
    assert len(lines) == int(STOP / STEP) + 2
    assert s["max_diff"] <= mc.AGREE_TOL and s["final_pos"] < s["bound"]
    assert "final approach error" in (tmp_path / "mission.md").read_text()
