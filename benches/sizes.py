#!/usr/bin/env python3
"""Speed by arm size: servicer FMUs built by `fmu-build --urdf` for n = 6, 7, 9 and 12 joints,
against MuJoCo's RK4 on the same model, in one run.

    bash benches/sizes.sh              (sets up .venv-bench, builds the FMUs, runs this)
    .venv-bench/bin/python benches/sizes.py [--out out/bench-sizes] [--repeat 3]

The arms (issue 34): the shipped 7-joint arm, the UR5 (6) and xArm7 (7) of tests/reference/arms/,
and the synthetic chains of 9 and 12 revolute joints of tests/arms/ (written by
tests/arms/chain.py); with --all also the UR10 (6), Panda, iiwa and the UR5 on a rail (7, one
prismatic). Each is built into an FMU with the defaults rule of docs/arms.md, the integrator
left automatic (0). For each arm, in the same run:
  - the control period: one 1 ms fmi2DoStep (controller + plant), called from C on the unzipped
    shared library (benches/compare/period.c, the fastest block of 1000 steps of the default
    12 s run), for the default Jacobian transpose law (JT) and for external torques (the plant
    alone: what MuJoCo computes), each on rigid and on flexible joints;
  - the fmpy loop: simulated s per wall s of that loop at 1 ms and 10 ms communication steps;
  - MuJoCo mj_step with RK4 at 1 ms (mujoco.rollout, fastest 1 s chunk) on an MJCF generated
    from the same URDF (benches/compare.py's converter).
Each period is also given as k × MuJoCo = MuJoCo's step / our period (bigger is faster), against
the goals of issue 34: rigid ≥ 3 × at n = 7 and ≥ 2 × at every n, flexible ≥ 1.5 × at every n.
Friction is set to zero (MuJoCo's model has none). Times are the best of --repeat; read the
ratios, which are of the same run. Writes results.md and raw.json into --out and the tables to
benches/results/DATE-sizes-REV.md.
"""

import argparse
import datetime
import json
import os
import pathlib
import subprocess
import sys
import tempfile

import numpy as np

from compare import HERE, REPO, Slave, best_of, urdf_to_mjcf

ARMS = REPO / "tests" / "reference" / "arms"
FMU_DIR = REPO / "target" / "fmu"
STOP = 12.0
# The configurations timed: the law (controller 1 = Jacobian transpose, 0 = external torques)
# on rigid and on flexible joints.
CONFIGS = {"JT, rigid": {"controller": 1, "flexibleJoints": False},
           "JT, flexible": {"controller": 1, "flexibleJoints": True},
           "external, rigid": {"controller": 0, "flexibleJoints": False},
           "external, flexible": {"controller": 0, "flexibleJoints": True}}
ISSUE_ARMS = ("shipped arm", "UR5", "xArm7", "chain 9", "chain 12")  # issue 34's sizes


def goal(n, flexible):
    """Issue 34's goal in k × MuJoCo: rigid ≥ 3 at n = 7 and ≥ 2 at every n; flexible ≥ 1.5."""
    return 1.5 if flexible else (3.0 if n == 7 else 2.0)


def build(urdf, name, *extra):
    """The arm's FMU (fmu-build --urdf), its modelDescription's joint count checked."""
    r = subprocess.run(["cargo", "run", "--quiet", "--release", "-p", "fmu-build", "--", "--urdf", str(urdf),
                        "--name", name, *map(str, extra)], cwd=REPO, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"fmu-build --urdf {urdf} failed:\n{r.stderr[-3000:]}")
    return FMU_DIR / f"{name}.fmu"


def joints_of(fmu):
    from fmpy import read_model_description
    return sum(1 for v in read_model_description(str(fmu)).modelVariables if v.name.startswith("q0["))


def period_harness(work):
    """benches/compare/period.c, compiled."""
    exe = work / "period"
    subprocess.run(["gcc", "-O2", "-o", str(exe), str(HERE / "compare" / "period.c"), "-ldl"], check=True)
    return exe


def ours(fmu, n, repeat, harness, work):
    """The control period (µs, from C) and the fmpy loop's throughput of the arm's FMU, per
    configuration."""
    from fmpy import extract, read_model_description
    md = read_model_description(str(fmu))
    vr = {v.name: v for v in md.modelVariables}
    unzipped = pathlib.Path(extract(str(fmu), unzipdir=str(work / fmu.stem)))
    lib = unzipped / "binaries" / "linux64" / f"{md.coSimulation.modelIdentifier}.so"
    no_friction = {f"friction.{k}[{i}]": 0.0 for k in ("coulomb", "viscous") for i in range(1, n + 1)}
    res = {}
    for label, start in CONFIGS.items():
        start = {**start, **no_friction}
        sets = [f"{vr[k].valueReference}:{vr[k].type[0].lower()}:{float(v)}" for k, v in start.items()]
        run = subprocess.run([str(harness), str(lib), md.guid, (unzipped / "resources").as_uri(), str(int(STOP * 1e3)),
                              str(repeat), *sets], capture_output=True, text=True)
        if run.returncode != 0:  # a loop that fails is reported, not timed
            res[label] = {"failed": run.stderr.strip()[-300:]}
            continue
        wall = min(Slave(fmu, outputs="one", start=start).run(STOP, 1e-3)[0] for _ in range(repeat))
        wall10 = min(Slave(fmu, outputs="one", start=start).run(STOP, 1e-2)[0] for _ in range(repeat))
        res[label] = {"period_us": float(run.stdout), "loop_1ms_sim_s_per_wall_s": STOP / wall,
                      "loop_10ms_sim_s_per_wall_s": STOP / wall10}
    return res


def mujoco_step_us(urdf, out, name):
    """MuJoCo's RK4 step at 1 ms on the URDF's model (µs, fastest 1 s chunk of a rollout)."""
    import mujoco
    from mujoco import rollout
    xml, _ = urdf_to_mjcf(urdf)
    (out / f"{name}.xml").write_text(xml)
    model = mujoco.MjModel.from_xml_string(xml)
    model.opt.integrator = mujoco.mjtIntegrator.mjINT_RK4
    data = mujoco.MjData(model)
    rng = np.random.default_rng(1)
    data.qvel[:] = 0.1 * rng.standard_normal(model.nv)  # moving, so that nothing is trivially zero
    mujoco.mj_forward(model, data)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state0 = np.empty(mujoco.mj_stateSize(model, spec))
    mujoco.mj_getState(model, data, state0, spec)
    rollout.rollout(model, data, state0, nstep=100)  # warm-up
    chunk = min(best_of(lambda: rollout.rollout(model, data, state0, nstep=1000), 1) for _ in range(12))
    return chunk / 1000 * 1e6, model.nv - 6, mujoco.__version__


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(REPO / "out" / "bench-sizes"))
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--all", action="store_true", help="every test arm, not only issue 34's five")
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    # The tree measured: the short revision of HEAD, or `worktree` with uncommitted changes, at
    # the start (what the FMUs are built from).
    rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=REPO, capture_output=True, text=True).stdout.strip()
    dirty = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=REPO, capture_output=True,
                           text=True).stdout.strip()
    rev = "worktree" if dirty else rev
    chains = {n: REPO / "tests" / "arms" / f"chain{n}.urdf" for n in (9, 12)}
    arms = [("shipped arm", REPO / "resources" / "servicer.urdf", FMU_DIR / "FreeFloatingServicer.fmu"),
            ("UR5", ARMS / "ur5.urdf", ("Ur5Servicer", "--parameters", REPO / "tests" / "arms" / "ur5.toml")),
            ("xArm7", ARMS / "xarm7.urdf", ("Xarm7Servicer",)),
            ("Panda", ARMS / "panda.urdf", ("PandaServicer",)),
            ("UR5 on a rail", ARMS / "rail_ur5.urdf", ("RailUr5Servicer",)),
            ("UR10", ARMS / "ur10.urdf", ("Ur10Servicer",)),
            ("iiwa", ARMS / "iiwa.urdf", ("IiwaServicer",)),
            ("chain 9", chains[9], ("Chain9Servicer",)),
            ("chain 12", chains[12], ("Chain12Servicer",))]
    print("building the FMUs ...", flush=True)
    subprocess.run(["cargo", "run", "--quiet", "--release", "-p", "fmu-build"], cwd=REPO, check=True,
                   stdout=subprocess.DEVNULL)
    built = []
    for label, urdf, fmu in (x for x in arms if a.all or x[0] in ISSUE_ARMS):
        if isinstance(fmu, tuple):
            fmu = build(urdf, fmu[0], *fmu[1:])
        built.append((label, urdf, fmu))
    rows, raw = [], {}
    with tempfile.TemporaryDirectory() as tmp:
        work = pathlib.Path(tmp)
        harness = period_harness(work)
        for label, urdf, fmu in built:
            print(f"{label} ...", flush=True)
            n = joints_of(fmu)
            mj_us, mj_n, mj_version = mujoco_step_us(urdf, out, fmu.stem)
            assert mj_n == n, (label, mj_n, n)
            r = ours(fmu, n, a.repeat, harness, work)
            raw[label] = {"n": n, "mujoco_rk4_us": mj_us, **r}
            rows.append((label, n, mj_us, r))
    load = os.getloadavg()
    lines = [f"`{' '.join(['.venv-bench/bin/python', 'benches/sizes.py'] + sys.argv[1:])}` on {rev}, "
             f"{os.cpu_count()} cores, load {load[0]:.1f} / {load[1]:.1f} / {load[2]:.1f}, MuJoCo {mj_version}. "
             f"Periods in µs per simulated ms (one 1 ms fmi2DoStep called from C, integrator automatic); "
             f"k × MuJoCo = MuJoCo's RK4 1 ms step / our period (bigger is faster); loops in simulated s "
             f"per wall s (fmpy FMU2Slave, one output read per step, default 12 s run, friction off).",
             "",
             "| arm | n | MuJoCo RK4 1 ms step | " + " | ".join(f"{k}: period | × MuJoCo" for k in CONFIGS)
             + " | goal rigid | goal flexible |",
             "|---|---|---|" + "---|---|" * len(CONFIGS) + "---|---|"]
    met = []
    for label, n, mj_us, r in rows:
        cells, miss = [], {False: [], True: []}
        for key, start in CONFIGS.items():
            c, flex = r[key], start["flexibleJoints"]
            if "failed" in c:
                cells += ["failed", ""]
                miss[flex].append(key.split(",")[0])
                continue
            k = mj_us / c["period_us"]
            cells += [f"{c['period_us']:.2f}", f"{k:.2f}"]
            if k < goal(n, flex):
                miss[flex].append(key.split(",")[0])
        for flex in (False, True):
            met.append(not miss[flex])
            cells.append(f"≥ {goal(n, flex):g} ×: " + ("met" if not miss[flex] else f"**not met** ({', '.join(miss[flex])})"))
        lines.append(f"| {label} | {n} | {mj_us:.2f} | " + " | ".join(cells) + " |")
    lines += ["", f"Goals met: {sum(met)} of {len(met)} (per row, rigid and flexible; a goal is met when both laws meet it).",
              "", "fmpy loop, simulated s per wall s:", "",
              "| arm | n | " + " | ".join(f"{k}: 1 ms | 10 ms" for k in CONFIGS) + " |",
              "|---|---|" + "---|---|" * len(CONFIGS)]
    for label, n, mj_us, r in rows:
        cells = []
        for key in CONFIGS:
            c = r[key]
            cells += ["", ""] if "failed" in c else [f"{c['loop_1ms_sim_s_per_wall_s']:.0f}",
                                                     f"{c['loop_10ms_sim_s_per_wall_s']:.0f}"]
        lines.append(f"| {label} | {n} | " + " | ".join(cells) + " |")
    md = "\n".join(lines) + "\n"
    (out / "results.md").write_text(md)
    (out / "raw.json").write_text(json.dumps(raw, indent=1))
    day = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")
    kept = REPO / "benches" / "results" / f"{day}-sizes-{rev}.md"
    k = 2
    while kept.exists():
        kept = kept.with_name(f"{day}-sizes-{rev}-{k}.md")
        k += 1
    kept.write_text(f"# Speed by arm size against MuJoCo, issue 34 ({day})\n\n" + md)
    print()
    print(md)
    print(f"written: {out / 'results.md'}, {out / 'raw.json'}, {kept.relative_to(REPO)}")
    return 0 if not any("failed" in c for _, _, _, r in rows for c in r.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
