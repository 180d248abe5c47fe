"""The paper's scenarios on any arm: build its servicer FMU from a URDF (`fmu-build --urdf`,
docs/arms.md) or take a built .fmu, run §4.1–4.3 and the §5 configuration with the manoeuvre
scaled to its reach through fmpy, and write plots and a results table.

    python examples/arm_scenarios.py --urdf tests/reference/arms/ur10.urdf --name Ur10Servicer --out out/ur10
    python examples/arm_scenarios.py --fmu target/fmu/Ur5Servicer.fmu --out out/ur5

Names, sizes and defaults come from the FMU's modelDescription.xml (n joints: `tau[1..n]`, the
arm's q0, gains and manoeuvre), so the same code runs every built arm. Writes DIR/errors.png
(flange position and orientation error of every scenario), DIR/torques.png (the motor torques of
the §5 configuration), DIR/base.png (its base reaction), DIR/results.csv, DIR/results.md and the
3D replay of the §5 configuration, DIR/replay.html (docs/replay.md).
"""

from __future__ import annotations

import argparse
import csv
import pathlib
import subprocess
import time

import numpy as np
from fmpy import read_model_description

from . import replay
from .cosim import Fmu
from .fmus import REPO, columns, default_experiment, fmt, names, simulate, start_values
from .paper.scenarios import SCENARIOS
from .plotting import plot_base_motion, plt, save
from .rotations import deg, quat_to_matrix, rotation_angle
from .variables import scalars

#: The scenario of the 3D replay (DIR/replay.html): the §5 configuration, JT on flexible joints.
REPLAYED = "jt_flexible"


def build(urdf: pathlib.Path, name: str, *extra: str) -> pathlib.Path:
    """`cargo run --release -p fmu-build -- --urdf URDF --name NAME ...`: the arm's .fmu."""
    subprocess.run(["cargo", "run", "--quiet", "--release", "-p", "fmu-build", "--", "--urdf", str(urdf), "--name", name,
                    *extra], cwd=REPO, check=True)
    return REPO / "target" / "fmu" / f"{name}.fmu"


def joints(md) -> int:
    """The arm's number of joints, from its modelDescription (the elements of q0)."""
    return sum(1 for n in scalars(md) if n.startswith("q0["))


def outputs(n: int) -> list[str]:
    return (names("error.position", 3) + names("error.orientation", 3) + names("base.position", 3)
            + names("base.orientation", 4) + names("momentum.linear", 3) + names("momentum.angular", 3)
            + ["singularity.sigmaMin"] + names("tau", n))


def metrics(r, n: int, stop: float) -> dict:
    """Per-run figures of the results table."""
    t = np.asarray(r["time"])
    e_pos = np.linalg.norm(columns(r, "error.position", 3), axis=1)
    e_ang = np.linalg.norm(columns(r, "error.orientation", 3), axis=1)
    pb = columns(r, "base.position", 3)
    rb = quat_to_matrix(columns(r, "base.orientation", 4))
    momentum = np.hstack([columns(r, "momentum.linear", 3), columns(r, "momentum.angular", 3)])
    return {
        "reached_s": float(t[-1]), "diverged": bool(t[-1] < stop - 1e-9),
        "max_position_error_mm": float(e_pos.max() * 1e3), "final_position_error_mm": float(e_pos[-1] * 1e3),
        "max_orientation_error_deg": float(deg(e_ang.max())),
        "base_displacement_mm": float(np.linalg.norm(pb - pb[0], axis=1).max() * 1e3),
        "base_rotation_deg": float(deg(rotation_angle(rb @ np.swapaxes(rb[:1], -1, -2)).max())),
        "max_momentum": float(np.abs(momentum).max()), "min_sigma": float(np.min(r["singularity.sigmaMin"])),
        "peak_torque": float(np.abs(columns(r, "tau", n)).max()),
    }


def run(fmu_file: pathlib.Path, out: pathlib.Path) -> list[dict]:
    """The four scenarios on `fmu_file`; figures and tables into `out`. Returns the table rows."""
    out.mkdir(parents=True, exist_ok=True)
    md = read_model_description(str(fmu_file))
    n = joints(md)
    stop, _ = default_experiment(md)
    start = start_values(md)
    fmu = Fmu.extract(fmu_file)
    rows, results = [], {}
    for key, sc in SCENARIOS.items():
        t0 = time.perf_counter()
        reached = [0.0]

        def step_finished(t, recorder):
            reached[0] = t
            return True

        try:
            wanted = outputs(n) + ([x for x in replay.outputs(n) if x not in outputs(n)] if key == REPLAYED else [])
            r = simulate(fmu, sc["start"], wanted, stop_time=stop, output_interval=1e-3, step_finished=step_finished)
            m = metrics(r, n, stop)
            results[key] = r
        except Exception as e:  # the FMU refused to go on: a diverged run, reported as such
            m = {"reached_s": reached[0], "diverged": True, "error": str(e)}
        rows.append({"scenario": key, "title": sc["title"], "wall_s": time.perf_counter() - t0, **m})

    fig, (a, b) = plt().subplots(2, 1, figsize=(7.5, 6), sharex=True)
    for key, r in results.items():
        a.plot(r["time"], np.linalg.norm(columns(r, "error.position", 3), axis=1) * 1e3, label=SCENARIOS[key]["title"])
        b.plot(r["time"], deg(np.linalg.norm(columns(r, "error.orientation", 3), axis=1)))
    a.set_ylabel("|position error| (mm)")
    b.set_ylabel("|orientation error| (deg)")
    b.set_xlabel("time (s)")
    a.legend(fontsize=7)
    for ax in (a, b):
        ax.grid(alpha=0.3)
    save(fig, out / "errors.png", f"{md.modelName}: flange tracking, {n}-joint arm")
    if REPLAYED in results:
        info = replay.write(out / "replay.html", None, results[REPLAYED], fmu_file, parameters=SCENARIOS[REPLAYED]["start"],
                            title=f"{md.modelName}: {SCENARIOS[REPLAYED]['title']}")
        print(replay.describe(info), flush=True)
    if "jt_flexible" in results:
        r = results["jt_flexible"]
        fig, ax = plt().subplots(figsize=(7.5, 4))
        tau = columns(r, "tau", n)
        for i in range(n):
            ax.plot(r["time"], tau[:, i], label=f"tau[{i + 1}]")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("motor torque (N·m, N for a prismatic joint)")
        ax.legend(fontsize=7, ncol=min(n, 6))
        ax.grid(alpha=0.3)
        save(fig, out / "torques.png", f"{md.modelName}: {SCENARIOS['jt_flexible']['title']}")
        plot_base_motion(r["time"], columns(r, "base.position", 3), columns(r, "base.orientation", 4),
                         f"{md.modelName}: base reaction ({SCENARIOS['jt_flexible']['title']})", out / "base.png")

    fields = ["scenario", "title", "reached_s", "diverged", "max_position_error_mm", "final_position_error_mm",
              "max_orientation_error_deg", "base_displacement_mm", "base_rotation_deg", "max_momentum", "min_sigma",
              "peak_torque", "wall_s", "error"]
    with open(out / "results.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    q0 = ", ".join(fmt(float(start[f"q0[{i}]"])) for i in range(1, n + 1))
    disp = ", ".join(fmt(float(start[f"maneuver.displacement[{i}]"])) for i in range(1, 4))
    lines = [f"# The paper's scenarios on {md.modelName} ({n} joints)", "",
             f"`{fmu_file.name}`, its defaults (docs/arms.md): q0 = [{q0}] rad, manoeuvre displacement [{disp}] m, "
             f"rotation {fmt(float(start['maneuver.rotation']))} rad over {fmt(float(start['maneuver.duration']))} s "
             f"from t = {fmt(float(start['maneuver.start']))} s; {fmt(stop)} s runs, 1 ms outputs.", "",
             "| scenario | max / final position error (mm) | max orientation error (deg) | base displacement (mm) | "
             "base rotation (deg) | max momentum | min σ(J*) | peak torque | wall (s) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        if row["diverged"]:
            lines.append(f"| {row['title']} | diverged at t = {row['reached_s']:.3f} s: {row.get('error', '')} "
                         f"| | | | | | | {row['wall_s']:.2f} |")
            continue
        lines.append(f"| {row['title']} | {row['max_position_error_mm']:.3f} / {row['final_position_error_mm']:.4f} | "
                     f"{row['max_orientation_error_deg']:.3f} | {row['base_displacement_mm']:.1f} | "
                     f"{row['base_rotation_deg']:.3f} | {row['max_momentum']:.1e} | {row['min_sigma']:.3f} | "
                     f"{row['peak_torque']:.2f} | {row['wall_s']:.2f} |")
    lines += ["", "Figures: [errors.png](errors.png), [torques.png](torques.png), [base.png](base.png)."]
    (out / "results.md").write_text("\n".join(lines) + "\n")
    return rows


# The loops of the settling runs (docs/arms.md, "The closed-loop check"): (label, controller,
# flexibleJoints).
LOOPS = [("JT rigid", 1, False), ("ID rigid", 2, False), ("ID flexible", 2, True), ("JT flexible", 1, True)]
# Below these the pose error is the outputs' round-off (measured ~1e-14 m, ~1e-12 deg after 30 s):
# an error "smaller at 30 s than at 15 s" is asked only above them.
ROUND_OFF_M, ROUND_OFF_DEG = 1e-9, 1e-7


def settling(fmu_file: pathlib.Path, controller: int, flexible: bool, friction: bool = False, stop: float = 30.0,
             extra: dict | None = None) -> dict:
    """One run of `fmu_file` with its defaults and the built-in manoeuvre to `stop` (the URDF's
    friction on or off), and the figures of its settling: the worst pose error after 12 s and over
    20–30 s, the errors at 15 s and 30 s, whether it grew over 20–30 s, and the wall time."""
    md = read_model_description(str(fmu_file))
    n = joints(md)
    start = {"controller": controller, "flexibleJoints": flexible, **(extra or {})}
    if not friction:
        start.update({f"friction.{k}[{i}]": 0.0 for k in ("coulomb", "viscous") for i in range(1, n + 1)})
    t0 = time.perf_counter()
    r = simulate(Fmu.extract(fmu_file), start, names("error.position", 3) + names("error.orientation", 3),
                 stop_time=stop, output_interval=1e-2)
    t = np.asarray(r["time"])
    p = np.linalg.norm(columns(r, "error.position", 3), axis=1)
    o = deg(np.linalg.norm(columns(r, "error.orientation", 3), axis=1))
    at = lambda x, s: float(x[np.argmin(abs(t - s))])
    late, first, second = t >= 20 - 1e-9, (t >= 20 - 1e-9) & (t < 25), t >= 25
    return {
        "reached_s": float(t[-1]), "wall_s": time.perf_counter() - t0,
        "after_12_mm": float(p[t >= 12].max() * 1e3), "after_12_deg": float(o[t >= 12].max()),
        "late_mm": float(p[late].max() * 1e3), "late_deg": float(o[late].max()),
        "at_15_m": at(p, 15), "at_30_m": float(p[-1]), "at_15_deg": at(o, 15), "at_30_deg": float(o[-1]),
        # The worst error of 25–30 s over that of 20–25 s (1 when it holds still).
        "growth_position": float(p[second].max() / max(p[first].max(), ROUND_OFF_M)),
        "growth_orientation": float(o[second].max() / max(o[first].max(), ROUND_OFF_DEG)),
        "max_mm": float(p.max() * 1e3),
    }


# The --parameters keys of fmu-build --urdf that the closed-loop check reads (build/src/arm.rs),
# with their length: 0 = one per joint.
CHECK_KEYS = {"joint.stiffness": 0, "joint.damping": 0, "motor.inertia": 0, "q0": 0, "jt.Kp": 6, "jt.Kd": 6,
              "id.Kp": 6, "id.Kd": 6, "id.M": 6, "nullSpaceDamping": 1, "jointTorqueControl": 1,
              "torqueControl.motorInertia": 0, "torqueControl.damping": 0}


def closed_loop(fmu_file: pathlib.Path, values: dict | None = None, period: float | None = None) -> dict:
    """The closed-loop check of docs/arms.md for a built servicer FMU with its start values, each
    overridden by `values` (FMU variable names: a number for every element, or a list), sampled at
    `period` (default: the FMU's controlPeriod). Runs `fmu-build --urdf <its URDF> --check-loop`
    on the URDF in its resources/ and returns the check's JSON: per loop (JT and ID, rigid and
    flexible, and the flexible ones with jointTorqueControl switched) its stability and every
    mode (eigenvalue of the sampled loop, frequency, damping ratio, flange participation)."""
    import json
    import tempfile
    import zipfile

    md = read_model_description(str(fmu_file))
    n = joints(md)
    start = start_values(md)
    merged = {}
    for key, length in CHECK_KEYS.items():
        size = length or n
        v = (values or {}).get(key)
        if v is None:
            v = [start[key]] if size == 1 and key in start else [start[f"{key}[{i}]"] for i in range(1, size + 1)]
        v = [float(x) for x in (v if isinstance(v, (list, tuple, np.ndarray)) else [v] * size)]
        if len(v) != size:
            raise ValueError(f"{key}: {len(v)} values, expected {size}")
        merged[key] = v
    unknown = set(values or {}) - set(CHECK_KEYS)
    if unknown:
        raise ValueError(f"the closed-loop check does not read {sorted(unknown)}; it reads {sorted(CHECK_KEYS)}")
    with tempfile.TemporaryDirectory() as tmp, zipfile.ZipFile(fmu_file) as z:
        urdf = pathlib.Path(tmp) / str(start["urdf"])
        urdf.write_bytes(z.read(f"resources/{start['urdf']}"))
        arm = json.loads(z.read("resources/arm.json"))
        toml = pathlib.Path(tmp) / "values.toml"
        toml.write_text("".join(f'"{k}" = [{", ".join(repr(x) for x in v)}]\n' for k, v in merged.items()))
        args = ["--urdf", str(urdf), "--check-loop", "--parameters", str(toml),
                "--period", repr(float(period if period is not None else start["controlPeriod"]))]
        if arm.get("end_effector"):
            args += ["--end-effector", arm["end_effector"]]
        r = subprocess.run(["cargo", "run", "--quiet", "--release", "-p", "fmu-build", "--", *args], cwd=REPO,
                           capture_output=True, text=True, timeout=1800)
    if r.returncode != 0:
        raise RuntimeError(f"fmu-build --check-loop failed: {r.stderr.strip().splitlines()[-1:]}")
    return json.loads(r.stdout)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--urdf", type=pathlib.Path, help="build the FMU of this URDF's arm first (with --name)")
    src.add_argument("--fmu", type=pathlib.Path, help="a servicer FMU already built")
    ap.add_argument("--name", help="the model name of the FMU to build (with --urdf)")
    ap.add_argument("--parameters", type=pathlib.Path, help="the defaults TOML of fmu-build (with --urdf)")
    ap.add_argument("--out", type=pathlib.Path, required=True)
    a = ap.parse_args(argv)
    if a.urdf is not None:
        if not a.name:
            ap.error("--urdf needs --name")
        fmu = build(a.urdf.resolve(), a.name, *(["--parameters", str(a.parameters.resolve())] if a.parameters else []))
    else:
        fmu = a.fmu
    rows = run(fmu, a.out)
    print((a.out / "results.md").read_text())
    return 1 if any(r["diverged"] for r in rows) else 0
