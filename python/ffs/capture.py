"""The capture co-simulation: approach -> grasp -> detumble (docs/model.md section 11).

    python examples/capture_cosim.py --out DIR [--grasp-time 3] [--stop 40] [--step 0.01]
                                     [--no-engine] [--sweep] [--scheduler ADDRESS]
                                     [--fmu-dir DIR] [--fmi3]

The system is `examples/capture.ssd` (SSP 1.0): TumblingTarget.fmu drives the servicer's target
inputs, AttitudeControl.fmu holds the base attitude through the servicer's `actuation.torque`.
The servicer closes the 2 cm gap to the grasp point and follows it; at the grasp time the
servicer's Boolean input `grasp` is set to true (an event: ffs.cosim's `events`, libcosim's
override manipulator, both before the step from that communication point), the target becomes
the payload on the flange, and the servicer holds the grasp pose while the wheels take the
momentum.

It runs in the fmpy master of `ffs.cosim` and in libcosim (the same Jacobi scheme and time
arithmetic: the two agree bit for bit), and writes DIR/rates.png (target angular rate and base
attitude), DIR/wrench.png (grasp force and torque), DIR/torques.png (joint torques against the
URDF's effort limits), DIR/wheels.png (wheel momentum), DIR/capture.csv, DIR/results.md and the 3D
replay DIR/replay.html with its film strip DIR/replay_strip.png (docs/replay.md).
--sweep adds a campaign over tumble rate and target inertia on Dask (a LocalCluster, or the
scheduler at --scheduler): DIR/sweep.md and DIR/sweep.csv.

FMI 3.0: `--fmu-dir target/fmu/fmi3` runs the whole pipeline on the FMI 3.0 FMUs (libcosim
refuses them: its line in results.md says so); `--fmi3` adds, beside the FMI 2.0 run, the same
capture on FMU-DIR/fmi3 through the fmpy master and a results.md line saying whether every
traced output is bit-identical (scripts/run.sh does).
"""

from __future__ import annotations

import argparse
import csv
import pathlib
import time

import numpy as np

from . import libcosim, replay, ssp
from .fmus import REPO, names
from .plotting import plt, save
from .rotations import error_rotation, rotation_angle
from .variables import start_values

SSD = REPO / "examples" / "capture.ssd"
GRASP_TIME = 3.0
JOINTS = 7
TRACE = {
    "servicer": names("ee.position", 3) + names("ee.orientation", 4) + names("base.orientation", 4)
    + names("base.angularVelocity", 3) + names("graspWrench.force", 3) + names("graspWrench.torque", 3)
    + names("combinedMomentum.linear", 3) + names("combinedMomentum.angular", 3) + names("impact.linear", 3)
    + names("impact.angular", 3) + names("qd", JOINTS) + names("tau", JOINTS),
    "attitude": names("wheel.momentum", 3) + names("actuation.torque", 3),
    "target": names("grasp.angularVelocity", 3),
}
#: The target is at rest when its angular rate stays below this fraction of its tumble rate.
REST_FRACTION = 0.01
AGREE_TOL = 1e-9


def col(out, comp, prefix, n):
    i = TRACE[comp].index(f"{prefix}[1]")
    return out[comp][:, i:i + n]


def events(grasp_time):
    return [(grasp_time, "servicer", "grasp", True)]


def run_fmpy(stop, step, grasp_time, overrides=None, fmu_dir=None, ssd=SSD, record=TRACE):
    system = ssp.System(ssd, fmu_dir)
    try:
        return system.run(stop, step, record, overrides=overrides, events=events(grasp_time))
    finally:
        system.close()


def angular_rate(times, quaternions):
    """|ω| (rad/s) from successive attitudes (w, x, y, z): the rotation angle between samples / h."""
    angle = rotation_angle(error_rotation(quaternions[1:], quaternions[:-1]))
    rate = angle / np.diff(times)
    return np.concatenate([rate[:1], rate])


def effort_limits():
    """The shipped URDF's <limit effort> per joint (N·m)."""
    import xml.etree.ElementTree as ET

    root = ET.parse(REPO / "resources" / "servicer.urdf").getroot()
    return np.array([float(j.find("limit").get("effort")) for j in root.iter("joint") if j.get("type") != "fixed"])


def summary(times, out, grasp_time, tumble_rate):
    """The capture's figures: impact, time to rest, peak loads, base excursion, momentum."""
    k_g = int(np.searchsorted(times, grasp_time - 5e-10))
    after = slice(k_g + 1, None)
    flange_rate = angular_rate(times, col(out, "servicer", "ee.orientation", 4))
    rest = flange_rate < REST_FRACTION * tumble_rate
    moving = np.nonzero(~rest[after])[0]
    t_rest = float(times[after][moving[-1] + 1] - grasp_time) if len(moving) and moving[-1] + 1 < len(rest[after]) else (
        0.0 if not len(moving) else float("nan"))
    base = col(out, "servicer", "base.orientation", 4)
    # What the base does while the target is brought to rest: from its attitude at the grasp.
    excursion = rotation_angle(error_rotation(base[after], np.repeat(base[k_g:k_g + 1], len(base[after]), axis=0)))
    force = np.linalg.norm(col(out, "servicer", "graspWrench.force", 3), axis=1)
    torque = np.linalg.norm(col(out, "servicer", "graspWrench.torque", 3), axis=1)
    tau = np.abs(col(out, "servicer", "tau", JOINTS))[after]
    limits = effort_limits()
    impulse = col(out, "servicer", "impact.linear", 3)[k_g + 1]
    angular_impulse = col(out, "servicer", "impact.angular", 3)[k_g + 1]
    wheels = np.linalg.norm(col(out, "attitude", "wheel.momentum", 3), axis=1)
    p = col(out, "servicer", "combinedMomentum.linear", 3)
    # Servicer + target + wheels: the wheels' momentum turned into the inertial frame.
    from .rotations import rotate

    total = col(out, "servicer", "combinedMomentum.angular", 3) + rotate(base, col(out, "attitude", "wheel.momentum", 3))
    return dict(
        impulse=float(np.linalg.norm(impulse)), angular_impulse=float(np.linalg.norm(angular_impulse)),
        time_to_rest=t_rest, peak_force=float(force[after].max()), peak_torque=float(torque[after].max()),
        peak_joint_torque=float(tau.max()), peak_joint_torque_of_limit=float((tau / limits).max()),
        base_excursion_deg=float(np.degrees(excursion.max())), peak_wheel_momentum=float(wheels[after].max()),
        # Across the grasp: the target's momentum from its inputs' pose vs the flange's (the snap
        # of docs/model.md section 11); after it: no force acts, and the wheels keep the rest.
        grasp_linear_momentum_jump=float(np.linalg.norm(p[k_g + 1] - p[k_g])),
        linear_momentum_drift=float(np.abs(p[k_g + 1:] - p[k_g + 1]).max()),
        angular_momentum_drift=float(np.abs(total[k_g + 1:] - total[k_g + 1]).max()),
        target_angular_momentum=float(np.linalg.norm(col(out, "servicer", "combinedMomentum.angular", 3)[1])),
    )


def plots(times, out, grasp_time, directory: pathlib.Path, label):
    pyplot = plt()
    fig, ax = pyplot.subplots(2, 1, figsize=(7.5, 6), sharex=True)
    ax[0].plot(times, np.degrees(angular_rate(times, col(out, "servicer", "ee.orientation", 4))), label="flange (target once grasped)")
    ax[0].plot(times, np.degrees(np.linalg.norm(col(out, "target", "grasp.angularVelocity", 3), axis=1)), "--",
               label="TumblingTarget (ignored after the grasp)")
    ax[0].set_ylabel("angular rate (deg/s)")
    ax[0].legend(fontsize=8)
    base = col(out, "servicer", "base.orientation", 4)
    ax[1].plot(times, np.degrees(rotation_angle(error_rotation(base, np.repeat(base[:1], len(base), axis=0)))))
    ax[1].set_ylabel("base attitude change (deg)")
    ax[1].set_xlabel("time (s)")
    for a in ax:
        a.axvline(grasp_time, color="k", lw=0.8, ls=":")
    save(fig, directory / "rates.png", f"Target rate and base attitude through the capture ({label})", 10)

    fig, ax = pyplot.subplots(2, 1, figsize=(7.5, 6), sharex=True)
    for i, c in enumerate("xyz"):
        ax[0].plot(times, col(out, "servicer", "graspWrench.force", 3)[:, i], label=f"F{c}")
        ax[1].plot(times, col(out, "servicer", "graspWrench.torque", 3)[:, i], label=f"M{c}")
    ax[0].set_ylabel("grasp force (N, flange frame)")
    ax[1].set_ylabel("grasp torque (N·m)")
    ax[1].set_xlabel("time (s)")
    for a in ax:
        a.legend(fontsize=8)
    save(fig, directory / "wrench.png", f"Wrist force-torque sensor between flange and target ({label})", 10)

    fig, ax = pyplot.subplots(figsize=(7.5, 4.5))
    tau, limits = col(out, "servicer", "tau", JOINTS), effort_limits()
    for i in range(JOINTS):
        ax.plot(times, tau[:, i] / limits[i], label=f"joint {i + 1}")
    ax.set_ylabel("τ / effort limit")
    ax.set_xlabel("time (s)")
    ax.legend(fontsize=7, ncol=4)
    save(fig, directory / "torques.png", f"Joint torques against the URDF's effort limits ({label})", 10)

    fig, ax = pyplot.subplots(figsize=(7.5, 4.5))
    for i, c in enumerate("xyz"):
        ax.plot(times, col(out, "attitude", "wheel.momentum", 3)[:, i], label=f"h{c}")
    ax.set_ylabel("wheel momentum (N·m·s, base frame)")
    ax.set_xlabel("time (s)")
    ax.legend(fontsize=8)
    save(fig, directory / "wheels.png", f"Reaction-wheel momentum ({label})", 10)


ROWS = [
    ("impact impulse ‖Λ‖", "impulse", "N·s", ".4g"),
    ("impact angular impulse (about the flange)", "angular_impulse", "N·m·s", ".4g"),
    ("time to rest after the grasp", "time_to_rest", "s", ".3g"),
    ("peak grasp force (after the grasp, as every row below)", "peak_force", "N", ".4g"),
    ("peak grasp torque", "peak_torque", "N·m", ".4g"),
    ("peak joint torque", "peak_joint_torque", "N·m", ".4g"),
    ("peak joint torque / effort limit", "peak_joint_torque_of_limit", "", ".3g"),
    ("base attitude excursion from its attitude at the grasp", "base_excursion_deg", "deg", ".3g"),
    ("peak wheel momentum", "peak_wheel_momentum", "N·m·s", ".3g"),
    ("linear momentum jump at the grasp (target snapped to the flange)", "grasp_linear_momentum_jump", "N·s", ".1e"),
    ("linear momentum drift after the grasp", "linear_momentum_drift", "N·s", ".1e"),
    ("angular momentum of servicer and target at t = 0.01 s", "target_angular_momentum", "N·m·s", ".4g"),
    ("drift of servicer + target + wheels angular momentum after the grasp", "angular_momentum_drift", "N·m·s", ".1e"),
]


def configuration(fmu_dir=None, ssd=SSD) -> dict:
    """What the results table says of the system: from the SSD and the servicer's start values."""
    from fmpy import read_model_description

    from .fmus import fmu_path

    comps, _ = ssp.read_ssd(ssd)
    md = read_model_description(str(fmu_path("FreeFloatingServicer", fmu_dir)))
    start = start_values(md)
    servicer, attitude = comps["servicer"][1], comps["attitude"][1]
    return dict(
        rate_deg=float(np.degrees(comps["target"][1]["tumble.rate"])),
        controller=servicer.get("controller", start["controller"]),
        mass=float(servicer.get("payload.mass", start["payload.mass"])),
        torque=attitude["wheel.maxTorque"], momentum=attitude["wheel.maxMomentum"],
    )


def fmi3_line(a, fm, times, fmu_dir=None) -> str:
    """The same capture on the FMI 3.0 FMUs (FMU-DIR/fmi3, the same shared library) through the
    fmpy master: how far its traced outputs are from the FMI 2.0 run's (0: bit for bit)."""
    from .fmus import fmu_dir as default_dir

    d3 = pathlib.Path(fmu_dir or default_dir()) / "fmi3"
    t0 = time.perf_counter()
    times3, out3 = run_fmpy(a.stop, a.step, a.grasp_time, fmu_dir=d3)
    dt = time.perf_counter() - t0
    same = np.array_equal(times, times3) and all(
        np.array_equal(np.ascontiguousarray(fm[c]).view(np.uint64), np.ascontiguousarray(out3[c]).view(np.uint64)) for c in TRACE)
    diff = max(float(np.max(np.abs(fm[c] - out3[c]))) for c in TRACE)
    n = sum(len(v) for v in TRACE.values())
    line = (f"FMI 3.0 FMUs ({d3.relative_to(REPO) if d3.is_relative_to(REPO) else d3}), fmpy master: max |FMI 3.0 − FMI 2.0| "
            f"over the {n} traced outputs × {len(times)} points = {diff:.1e}, "
            f"{'bit-identical' if same else 'NOT bit-identical'}  ({dt:.1f} s)")
    print(f"[capture]  {line}", flush=True)
    return line


def write_results(path, a, s, t_fmpy, engine_line, c):
    lines = [
        "## Capture: approach → grasp → detumble (`out/capture/`)",
        "",
        f"System `capture.ssd`: TumblingTarget ({c['rate_deg']:g}°/s), FreeFloatingServicer (controller {c['controller']}, "
        f"payload {c['mass']:g} kg), AttitudeControl (PD, wheels {c['torque']:g} N·m, {c['momentum']:g} N·m·s); grasp at",
        f"t = {a.grasp_time:g} s, communication step {a.step:g} s, {a.stop:g} s. Rest: flange rate below "
        f"{REST_FRACTION:g} of the tumble rate.",
        "",
        "| quantity | value | unit |",
        "|---|---|---|",
    ]
    lines += [f"| {label} | {s[key]:{fmt}} | {unit} |" for label, key, unit, fmt in ROWS]
    lines += ["", f"- fmpy master: {t_fmpy:.1f} s; {engine_line}", ""]
    path.write_text("\n".join(lines))


def write_csv(path, times, out):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s"] + [f"{c}.{v}" for c in TRACE for v in TRACE[c]])
        for k in range(len(times)):
            w.writerow([f"{times[k]:.6f}"] + [f"{x:.12g}" for c in TRACE for x in out[c][k]])


# ----------------------------------------------------------------------------- the sweep

TUMBLE_RATES_DEG = (1.0, 2.0, 4.0)
INERTIA_SCALES = (0.5, 1.0, 2.0)


def sweep_case(args):
    """One capture of the sweep (run in a Dask worker): tumble rate (deg/s) and target inertia
    scale (payload inertia and mass scaled together, the geometry kept)."""
    rate_deg, scale, stop, step, grasp_time, fmu_dir = args
    from fmpy import read_model_description

    from .fmus import fmu_path

    md = read_model_description(str(fmu_path("FreeFloatingServicer", fmu_dir)))
    start = {n: float(v) for n, v in start_values(md).items() if n.startswith("payload.")}
    payload = {n: v * scale for n, v in start.items() if n == "payload.mass" or n.startswith("payload.inertia")}
    overrides = {"target": {"tumble.rate": np.radians(rate_deg)}, "servicer": payload}
    times, out = run_fmpy(stop, step, grasp_time, overrides, fmu_dir)
    return dict(rate_deg=rate_deg, inertia_scale=scale, **summary(times, out, grasp_time, np.radians(rate_deg)))


def sweep(stop, step, grasp_time, fmu_dir=None, scheduler=None, rates=TUMBLE_RATES_DEG, scales=INERTIA_SCALES):
    """The capture for every tumble rate (deg/s) and inertia scale, on Dask (`ffs_campaign.cluster`)."""
    from ffs_campaign import cluster

    cases = [(r, s, stop, step, grasp_time, str(fmu_dir) if fmu_dir else None) for r in rates for s in scales]
    with cluster(scheduler=scheduler) as client:
        return client.gather(client.map(sweep_case, cases, pure=False))


def write_sweep(directory: pathlib.Path, rows):
    keys = ["rate_deg", "inertia_scale", "time_to_rest", "peak_force", "peak_torque", "peak_joint_torque", "base_excursion_deg",
            "peak_wheel_momentum"]
    with open(directory / "sweep.csv", "w", newline="") as f:
        w = csv.DictWriter(f, keys, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    lines = ["### Capture sweep: tumble rate × target inertia (after the grasp)", "",
             "| tumble (deg/s) | inertia × | time to rest (s) | peak grasp force (N) | peak grasp torque (N·m) | "
             "peak joint torque (N·m) | base excursion (deg) | peak wheel momentum (N·m·s) |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['rate_deg']:g} | {r['inertia_scale']:g} | {r['time_to_rest']:.3g} | {r['peak_force']:.4g} | "
                     f"{r['peak_torque']:.4g} | {r['peak_joint_torque']:.4g} | {r['base_excursion_deg']:.3g} | "
                     f"{r['peak_wheel_momentum']:.3g} |")
    (directory / "sweep.md").write_text("\n".join(lines) + "\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--stop", type=float, default=40.0)
    ap.add_argument("--step", type=float, default=0.01, help="communication step (s), default 0.01")
    ap.add_argument("--grasp-time", type=float, default=GRASP_TIME)
    ap.add_argument("--no-engine", action="store_true", help="fmpy master only")
    ap.add_argument("--sweep", action="store_true", help="also the sweep over tumble rate and target inertia (Dask)")
    ap.add_argument("--scheduler", default=None, help="Dask scheduler address for the sweep (default: a LocalCluster)")
    ap.add_argument("--fmu-dir", default=None, help="the FMUs' folder (default target/fmu; target/fmu/fmi3 for FMI 3.0)")
    ap.add_argument("--fmi3", action="store_true",
                    help="also run the FMI 3.0 FMUs (FMU-DIR/fmi3) through the fmpy master and compare them bit for bit")
    a = ap.parse_args(argv)
    out_dir = pathlib.Path(a.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    fmu_dir = pathlib.Path(a.fmu_dir) if a.fmu_dir else None
    tumble_rate = ssp.read_ssd(SSD)[0]["target"][1]["tumble.rate"]

    t0 = time.perf_counter()
    # the trace and, after its columns, what the replay draws
    record = replay.system_record(TRACE, SSD, fmu_dir=fmu_dir)
    times, traced = run_fmpy(a.stop, a.step, a.grasp_time, fmu_dir=fmu_dir, record=record)
    fm = {c: traced[c][:, :len(TRACE[c])] for c in TRACE}
    t_fmpy = time.perf_counter() - t0
    s = summary(times, fm, a.grasp_time, tumble_rate)
    print("[capture]  fmpy master: " + ", ".join(f"{k} {v:.4g}" for k, v in s.items()) + f"  ({t_fmpy:.1f} s)", flush=True)
    engine_line = "libcosim: not run (--no-engine)"
    if not a.no_engine:
        ssp_file = ssp.pack(SSD, out_dir, fmu_dir)
        t1 = time.perf_counter()
        try:
            times2, lc, _ = libcosim.run(ssp_file, TRACE, a.stop, a.step, events=events(a.grasp_time))
        except RuntimeError as e:  # FMI 3.0 FMUs: libcosim refuses them (docs/verification.md)
            engine_line = f"libcosim: not run ({e})"
        else:
            t_lc = time.perf_counter() - t1
            diff = libcosim.max_difference(fm, lc)
            s.update(max_diff=diff, libcosim_seconds=t_lc)
            engine_line = (f"libcosim (from {ssp_file.name}): max |fmpy − libcosim| over all traced outputs = {diff:.1e} "
                           f"(tolerance {AGREE_TOL:g})  ({t_lc:.1f} s)")
        print(f"[capture]  {engine_line}", flush=True)
    if a.fmi3:
        engine_line += "\n- " + fmi3_line(a, fm, times, fmu_dir)
    plots(times, fm, a.grasp_time, out_dir, "fmpy master" + ("" if a.no_engine else "; libcosim identical"))
    write_csv(out_dir / "capture.csv", times, fm)
    shown = replay.write_system(out_dir / "replay.html", SSD, times, traced, record, fmu_dir, grasp_time=a.grasp_time,
                                title=f"Capture: approach, grasp at {a.grasp_time:g} s, detumbling")
    print(f"[capture]  {replay.describe(shown)}", flush=True)
    write_results(out_dir / "results.md", a, s, t_fmpy, engine_line, configuration(fmu_dir))
    if a.sweep:
        rows = sweep(a.stop, a.step, a.grasp_time, fmu_dir, a.scheduler)
        write_sweep(out_dir, rows)
        table = (out_dir / "sweep.md").read_text()
        with open(out_dir / "results.md", "a") as f:
            f.write("\n" + table)
        print(table, flush=True)
    return s
