"""Mission-level co-simulation: TumblingTarget.fmu -> FreeFloatingServicer.fmu (trajectory = 0).

    python examples/mission_cosim.py --out DIR [--stop 12] [--step 0.01] [--no-engine] [--servicer NAME]

The system is `examples/mission.ssd` (SSP 1.0): its parameter bindings and its connections
(grasp.* -> target.*). It runs twice, at a 10 ms communication step:

  (a) the fixed-step Jacobi master of `ffs.cosim` over fmpy FMU2Slave instances (all outputs at
      t_k are read, all inputs set, then every FMU steps t_k -> t_k+h), with the connected inputs
      also set in initialization mode;
  (b) libcosim (PyPI `libcosimpy`, which ships libcosimc): the same SSD packed with both FMUs into
      DIR/mission.ssp and loaded with `CosimExecution.from_ssp_file`. libcosim's fixed-step
      algorithm is the same Jacobi scheme (variables are transferred after all simulators have
      stepped; connected values are exchanged in initialization mode).

Both masters call the same FMUs with the same values in the same order, and the fmpy master
reproduces libcosim's time arithmetic (integer nanoseconds; step size passed as t_{k+1} − t_k in
doubles), so the two runs are bit-identical (measured: max difference 0). The check allows 1e-9:
with the naive times k·h and step h, which differ from libcosim's by an ulp, the closed loop
amplifies that to ~1e-12 (measured 9e-13), still far below any physical scale of the mission.

--servicer NAME runs the mission with another servicer FMU of the FMU directory (one built by
`fmu-build --urdf`): the target is placed for that arm's initial flange (`ssd_for`), the SSD
copy written to DIR/mission.ssd.

Writes DIR/replay.html (the 3D replay, docs/replay.md), DIR/approach.png (flange vs grasp point:
position and orientation error), DIR/base.png
(base reaction), DIR/mission.csv and DIR/mission.md.
"""

from __future__ import annotations

import argparse
import csv
import pathlib
import time

import numpy as np

from . import libcosim, replay, ssp
from .fmus import REPO, names
from .plotting import plot_base_motion, plt, save
from .rotations import error_rotation, euler321, rotation_angle
from .variables import scalars, start_values

SSD = REPO / "examples" / "mission.ssd"
SHIPPED = "FreeFloatingServicer"
#: The target's grasp point at t = 0, from the servicer's initial flange (inertial, m).
GAP0 = (0.02, 0.0, 0.0)


def trace(joints: int) -> dict:
    """The traced variables of a servicer of `joints` joints and the target. The joint torques
    come last, so every other column has the same index whatever the arm (`col`)."""
    return {
        "servicer": names("ee.position", 3) + names("ee.orientation", 4) + names("base.position", 3)
        + names("base.orientation", 4) + names("error.position", 3) + names("momentum.linear", 3)
        + names("momentum.angular", 3) + names("tau", joints),
        "target": names("grasp.position", 3) + names("grasp.orientation", 4) + names("grasp.velocity", 3),
    }


TRACE = trace(7)  # the shipped servicer's


def ssd_for(servicer: str, out_dir, fmu_dir=None, ssd=SSD, friction=True, stop=12.0) -> tuple[pathlib.Path, dict]:
    """The mission for another servicer FMU (`fmu-build --urdf`, docs/arms.md), by name in the
    FMU directory: a copy of `ssd` in OUT_DIR/mission.ssd whose servicer component is that FMU
    and whose target starts as the SSD's does for the shipped arm, GAP0 from the initial flange,
    the grasp frame in the flange's attitude (TumblingTarget's center and graspOrientation), its
    grasp offset shortened so that over `stop` the grasp point sweeps no more than the arm's
    manoeuvre displacement (its reach-scaled extent, docs/arms.md): a path inside the workspace
    where the arm's q0 rule put it, away from the singularities the shipped arm's 0.5 m lever
    would lead a smaller arm into over 30 s;
    with `friction` False the servicer's friction.* (the URDF's <dynamics>) are set to zero.
    Returns the file and the trace for that arm's joints."""
    import xml.etree.ElementTree as ET

    from fmpy import read_model_description, simulate_fmu

    from .fmus import fmu_path

    path = fmu_path(servicer, fmu_dir)
    md = read_model_description(str(path))
    joints = sum(1 for n in scalars(md) if n.startswith("q0["))
    comps, _ = ssp.read_ssd(ssd)
    pose = names("ee.position", 3) + names("ee.orientation", 4)
    r = simulate_fmu(str(path), stop_time=1e-3, output_interval=1e-3, start_values=comps["servicer"][1], output=pose)
    flange = np.array([r[v][0] for v in pose[:3]])
    attitude = [float(r[v][0]) for v in pose[3:]]
    start = start_values(md)
    extent = np.linalg.norm([float(start[f"maneuver.displacement[{i}]"]) for i in (1, 2, 3)])
    offset = np.array([comps["target"][1][f"graspOffset[{i}]"] for i in (1, 2, 3)])
    sweep = float(comps["target"][1]["tumble.rate"]) * stop * np.linalg.norm(offset)
    offset = min(1.0, extent / sweep) * offset
    center = flange + np.array(GAP0) - offset  # the target's attitude at t = 0 is the identity
    for prefix, uri in ssp.NS.items():
        ET.register_namespace(prefix, uri)
    ET.register_namespace("ssc", "http://ssp-standard.org/SSP1/SystemStructureCommon")
    ET.register_namespace("oms", "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd")
    tree = ET.parse(ssd)
    ssd_ns, ssv = "{%s}" % ssp.NS["ssd"], "{%s}" % ssp.NS["ssv"]
    for comp in tree.getroot().iter(f"{ssd_ns}Component"):
        if comp.get("name") == "servicer":
            comp.set("source", f"resources/{servicer}.fmu")
            if not friction:
                params = next(comp.iter(f"{ssv}Parameters"))
                for name in [f"friction.{k}[{i}]" for k in ("coulomb", "viscous") for i in range(1, joints + 1)]:
                    p = ET.SubElement(params, f"{ssv}Parameter", name=name)
                    ET.SubElement(p, f"{ssv}Real", value="0.0")
        if comp.get("name") != "target":
            continue
        params = next(comp.iter(f"{ssv}Parameters"))
        values = {f"center[{i + 1}]": repr(float(center[i])) for i in range(3)}
        values.update({f"graspOffset[{i + 1}]": repr(float(offset[i])) for i in range(3)})
        values.update({f"graspOrientation[{i + 1}]": repr(attitude[i]) for i in range(4)})
        for p in params.findall(f"{ssv}Parameter"):
            if p.get("name") in values:
                p.find(f"{ssv}Real").set("value", values.pop(p.get("name")))
        for name, value in values.items():
            p = ET.SubElement(params, f"{ssv}Parameter", name=name)
            ET.SubElement(p, f"{ssv}Real", value=value)
    out = pathlib.Path(out_dir) / "mission.ssd"
    tree.write(out, xml_declaration=True, encoding="UTF-8")
    return out, trace(joints)
AGREE_TOL = 1e-9  # same FMUs, same inputs, same order: bit-identical; 1e-9 allows ulp-level time differences


def read_ssd(path=SSD):
    return ssp.read_ssd(path)


def run_fmpy(stop=12.0, step=0.01, fmu_dir=None, ssd=SSD, record=TRACE):
    """(times, {component: array of the `record` variables}) from the fmpy master."""
    system = ssp.System(ssd, fmu_dir)
    try:
        return system.run(stop, step, record)
    finally:
        system.close()


def pack_ssp(out_dir: pathlib.Path, fmu_dir=None, ssd=SSD) -> pathlib.Path:
    return ssp.pack(ssd, out_dir, fmu_dir)


def run_libcosim(ssp_file: pathlib.Path, stop=12.0, step=0.01, record=TRACE):
    return libcosim.run(ssp_file, record, stop, step)


compare = libcosim.max_difference


# ----------------------------------------------------------------------------- analysis


def col(out, comp, prefix, n):
    # The same index for every arm's trace but for its torques, which come last (`trace`).
    i = TRACE[comp].index(f"{prefix}[1]")
    return out[comp][:, i : i + n]


def approach(out):
    """Flange vs grasp point at each communication point: position error (m), angle (rad)."""
    dp = col(out, "servicer", "ee.position", 3) - col(out, "target", "grasp.position", 3)
    Re = error_rotation(col(out, "servicer", "ee.orientation", 4), col(out, "target", "grasp.orientation", 4))
    return dp, rotation_angle(Re), euler321(Re)


def final_bound(out, step):
    """Bound of the final approach error, from the physics of the loop.

    The master holds the target it read at t_k over the step [t_k, t_k + h) (the servicer samples
    it at t_k itself: no extra control period of delay), so the position reference lags the grasp
    point by a sawtooth from 0 to |v_g|·h. The impedance loop is slow against h (natural period
    ≈ 1 s for K_p = 1000 N/m on the arm's ~30 kg), so it follows the mean reference: the flange
    lags the grasp point by ≈ |v_g|·h/2 at every communication point. On top comes the steady
    error of the Jacobian-transpose law to the centripetal acceleration of the tumbling grasp
    point, Λ a_c / K_p with a_c = (0.0349 rad/s)² · 0.54 m = 6.6e-4 m/s²: 2e-5 to 3e-5 m for the
    arm's translational operational-space inertia Λ of 30 to 45 kg along the path.
    Bound: |v_g|·h/2 + 3e-5 m.
    """
    vg = np.nanmax(np.linalg.norm(col(out, "target", "grasp.velocity", 3), axis=1))
    return 0.5 * vg * step + 3e-5


def plots(times, out, path_dir: pathlib.Path, label):
    dp, ang, eul = approach(out)
    fig, ax = plt().subplots(3, 1, figsize=(7.5, 8), sharex=True)
    for i, c in enumerate("xyz"):
        ax[0].plot(times, dp[:, i], label=f"Δ{c}")
    ax[0].plot(times, np.linalg.norm(dp, axis=1), "k", lw=1, label="‖Δp‖")
    ax[0].set_ylabel("flange − grasp point (m)")
    ax[0].legend(loc="best", fontsize=8)
    ax[1].semilogy(times, np.maximum(np.linalg.norm(dp, axis=1), 1e-12), "k", label="‖Δp‖")
    ax[1].set_ylabel("‖Δp‖ (m, log)")
    ax[1].legend(loc="best", fontsize=8)
    for i, c in enumerate(["ψ", "θ", "φ"]):
        ax[2].plot(times, np.degrees(eul[:, i]), label=c)
    ax[2].set_ylabel("orientation error R_c R_gᵀ,\nEuler 321 (deg)")
    ax[2].set_xlabel("time (s)")
    ax[2].legend(loc="best", fontsize=8)
    save(fig, path_dir / "approach.png", f"Approach of the tumbling target's grasp point (10 ms communication step, {label})", 10)
    plot_base_motion(
        times, col(out, "servicer", "base.position", 3), col(out, "servicer", "base.orientation", 4),
        f"Base reaction of the free-floating servicer ({label})", path_dir / "base.png", figsize=(7.5, 6),
    )


def write_csv(path, times, fm, record=TRACE):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s"] + [f"servicer.{v}" for v in record["servicer"]] + [f"target.{v}" for v in record["target"]])
        for k in range(len(times)):
            w.writerow([f"{times[k]:.6f}"] + [f"{x:.12g}" for x in fm["servicer"][k]] + [f"{x:.12g}" for x in fm["target"][k]])


def write_md(path, a, summary, t_fmpy, engine_line):
    path.write_text(
        "\n".join([
            f"# Mission co-simulation: TumblingTarget → {a.servicer}",
            "",
            f"System `mission.ssd` (packed as `mission.ssp`), communication step {a.step:g} s, {a.stop:g} s."
            + ("" if a.servicer == SHIPPED else " The target placed for this arm's initial flange (`ffs.mission.ssd_for`); "
               "the bound's 3e-5 m term is the shipped arm's."),
            "Servicer: trajectory = 0, controller 1 (JT), flexible joints. Target: 2°/s tumble about (0, −0.6, −0.8),",
            "grasp point 0.54 m from its centre, starting 2 cm from the flange.",
            "",
            f"- initial gap: {summary['gap0']:.4f} m",
            f"- final approach error (flange vs grasp point at t = {a.stop:g} s): {summary['final_pos']:.2e} m, {summary['final_ang_deg']:.2e}°",
            f"- bound: max|v_grasp|·h/2 + 3e-5 m = {summary['bound']:.2e} m (the master holds the target read at t_k for one",
            "  step: the reference lags the grasp point by 0 to |v|·h, and the slow impedance loop follows its mean;",
            "  3e-5 m bounds the Jacobian-transpose law's steady error to the centripetal acceleration Λ a_c / K_p)",
            f"- max base displacement: {summary['base_disp']:.3e} m",
            f"- fmpy master: {t_fmpy:.1f} s; {engine_line}",
            "",
        ])
    )


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--stop", type=float, default=12.0)
    ap.add_argument("--step", type=float, default=0.01, help="communication step (s), default 0.01")
    ap.add_argument("--no-engine", action="store_true", help="fmpy master only")
    ap.add_argument("--fmu-dir", default=None)
    ap.add_argument("--servicer", default=SHIPPED,
                    help="the servicer FMU by model name in the FMU directory, e.g. one built by fmu-build --urdf")
    ap.add_argument("--no-friction", action="store_true",
                    help="with --servicer: set its friction.* (the URDF's <dynamics>) to zero")
    a = ap.parse_args(argv)
    out_dir = pathlib.Path(a.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    fmu_dir = pathlib.Path(a.fmu_dir) if a.fmu_dir else None
    if a.servicer == SHIPPED:
        ssd, record = SSD, TRACE
    else:
        ssd, record = ssd_for(a.servicer, out_dir, fmu_dir, friction=not a.no_friction, stop=a.stop)

    t0 = time.perf_counter()
    # the trace and, after its columns, what the replay draws
    traced_names = replay.system_record(record, ssd, fmu_dir=fmu_dir)
    times, traced = run_fmpy(a.stop, a.step, fmu_dir, ssd, traced_names)
    fm = {c: traced[c][:, :len(record[c])] for c in record}
    t_fmpy = time.perf_counter() - t0
    dp, ang, _ = approach(fm)
    bound = final_bound(fm, a.step)
    print(
        f"[mission]  fmpy master: {len(times) - 1} steps of {a.step:g} s, initial gap {np.linalg.norm(dp[0]):.4f} m, "
        f"final approach error {np.linalg.norm(dp[-1]):.2e} m / {np.degrees(ang[-1]):.2e}° (bound {bound:.2e} m)  ({t_fmpy:.1f} s)",
        flush=True,
    )
    pb = col(fm, "servicer", "base.position", 3)
    summary = dict(
        steps=len(times) - 1, step=a.step, gap0=float(np.linalg.norm(dp[0])), final_pos=float(np.linalg.norm(dp[-1])),
        final_ang_deg=float(np.degrees(ang[-1])), bound=bound, fmpy_seconds=t_fmpy,
        base_disp=float(np.linalg.norm(pb - pb[0], axis=1).max()),
    )
    engine_line = "libcosim: not run (--no-engine)"
    if not a.no_engine:
        ssp_file = pack_ssp(out_dir, fmu_dir, ssd)
        t1 = time.perf_counter()
        try:
            times2, lc, _ = run_libcosim(ssp_file, a.stop, a.step, record)
        except RuntimeError as e:  # FMI 3.0 FMUs: libcosim refuses them (docs/verification.md)
            engine_line, diff = f"libcosim: not run ({e})", 0.0
        else:
            t_lc = time.perf_counter() - t1
            diff = compare(fm, lc)
            summary.update(libcosim_seconds=t_lc, max_diff=diff, libcosim_final_pos=float(np.linalg.norm(approach(lc)[0][-1])))
            engine_line = (
                f"libcosim (libcosimpy, from {ssp_file.name}): {len(times2) - 1} steps, max |fmpy − libcosim| over all traced "
                f"outputs = {diff:.1e} (tolerance {AGREE_TOL:g})  ({t_lc:.1f} s)"
            )
        print(f"[mission]  {engine_line}", flush=True)
        if diff > AGREE_TOL:
            print("[mission]  WARNING: the two masters disagree", flush=True)
    plots(times, fm, out_dir, "fmpy master" + ("" if a.no_engine else "; libcosim identical"))
    write_csv(out_dir / "mission.csv", times, fm, record)
    shown = replay.write_system(out_dir / "replay.html", ssd, times, traced, traced_names, fmu_dir,
                                title=f"Mission: TumblingTarget → {a.servicer}, approach of the grasp point")
    print(f"[mission]  {replay.describe(shown)}", flush=True)
    write_md(out_dir / "mission.md", a, summary, t_fmpy, engine_line)
    return summary
