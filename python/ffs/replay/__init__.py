"""A 3D replay of a run as one self-contained HTML page (docs/replay.md).

    from ffs import replay
    r = simulate_fmu("FreeFloatingServicer.fmu", ..., output=replay.outputs(7))
    replay.write("out/replay.html", None, r, "FreeFloatingServicer.fmu")

    times, traces = ffs.cosim.simulate(...)            # or ffs.ssp.System(...).run(...)
    replay.write("out/capture/replay.html", times,
                 replay.trace_signals(record["servicer"], traces["servicer"]), servicer_fmu,
                 extra=replay.trace_signals(record["attitude"], traces["attitude"]))

The page draws the servicer's base (its URDF geometry, else the equivalent box of its inertia),
the arm's links (URDF primitives or meshes, else capsules between joint origins), the flange's
axes and trail, the target (the equivalent box of payload.inertia at targetBody.position, with its
grasp frame), the system's centre of mass, and the grasp force, base actuation torque and angular
momentum as arrows. Outputs are read by name, as `q[1]`… or as an FMI 3.0 array `q`. The page
computes the kinematics itself from the stored samples (base pose and q in float64): its flange
is the FMU's to round-off. Runs longer than MAX_SAMPLES rows are decimated evenly, keeping the
last sample and the two around the grasp. With headless Chromium (Debian's `chromium`), `write`
also draws `replay_strip.png` beside `replay.html`: six frames across the run, by the page itself.
"""

from __future__ import annotations

import os
import pathlib

import numpy as np

from . import page as _page
from .robot import Robot, from_fmu, inertia_box, rpy_matrix, rpy_of  # noqa: F401  (the API)

#: At most this many samples go into a page (3.3 MB for 7 joints with every channel).
MAX_SAMPLES = 6000
#: The page size the default capture must stay within (40 s at 10 ms, issue 33).
SIZE_LIMIT = 5_000_000


def outputs(joints: int) -> list[str]:
    """The servicer outputs a replay reads (the ones an FMU lacks are left out of the page)."""
    vec = lambda name, n: [f"{name}[{i}]" for i in range(1, n + 1)]  # noqa: E731
    return (vec("q", joints) + vec("base.position", 3) + vec("base.orientation", 4) + vec("ee.position", 3)
            + vec("ee.orientation", 4) + vec("centerOfMass", 3) + vec("targetBody.position", 3)
            + vec("targetBody.orientation", 4) + vec("error.position", 3) + vec("momentum.linear", 3)
            + vec("momentum.angular", 3) + vec("combinedMomentum.linear", 3) + vec("combinedMomentum.angular", 3)
            + vec("graspWrench.force", 3) + ["grasped"])


def signals(result) -> dict:
    """{name: 1-D array} of an fmpy result (a structured array) or of a mapping."""
    if hasattr(result, "dtype") and result.dtype.names:
        return {n: np.asarray(result[n]) for n in result.dtype.names}
    return dict(result)


def trace_signals(names, array) -> dict:
    """{name: column} of a trace of ffs.cosim (the recorded names and their (N, len) array)."""
    a = np.asarray(array)
    return {n: a[:, i] for i, n in enumerate(names)}


def vector(sig: dict, name: str, n: int):
    """(N, n) array of output `name`: an FMI 3.0 array `name` or the scalars `name[1]`… `name[n]`;
    None when the run has neither."""
    if name in sig:
        a = np.asarray(sig[name], float)
        if a.ndim == 2 and a.shape[1] == n:
            return a
        if a.ndim == 1 and n == 1:
            return a[:, None]
    cols = [f"{name}[{i}]" for i in range(1, n + 1)]
    if all(c in sig for c in cols):
        return np.stack([np.asarray(sig[c], float) for c in cols], axis=1)
    return None


def decimate(rows: int, keep=(), limit: int = MAX_SAMPLES) -> np.ndarray:
    """Indices of at most `limit` (+ len(keep)) rows, evenly spread, with the first, the last and
    those of `keep`."""
    if rows <= limit:
        return np.arange(rows)
    idx = np.unique(np.round(np.linspace(0, rows - 1, limit)).astype(int))
    keep = [k for k in keep if 0 <= k < rows]
    return np.unique(np.concatenate([idx, np.array(keep, dtype=int)]))


def describe(info: dict) -> str:
    """One line on a page `write` wrote: where, its size, its samples, its film strip."""
    strip = f", film strip {info['strip'].name}" if info["strip"] else (
        f", no film strip ({info['strip_reason']})" if info["strip_reason"] else "")
    kept = "" if info["samples"] == info["rows"] else f" of {info['rows']}"
    return f"replay: {info['path']} ({info['bytes'] / 1e6:.2f} MB, {info['samples']}{kept} samples{strip})"


def _start_values(fmu) -> dict:
    from fmpy import read_model_description

    from ..fmus import start_values

    return start_values(read_model_description(str(fmu)))


def write(path, times, outputs, fmu, parameters=None, extra=None, title=None, strip=None, urdf=None,
          grasp_time=None, log=print) -> dict:
    """Writes the replay page of a run of the servicer FMU `fmu` to `path`; returns what it wrote
    (path, bytes, samples, rows, warnings, and the film strip's path or why there is none).

    times: the output times (None: `outputs["time"]`); outputs: the servicer's outputs by name (an
    fmpy result or a mapping, `signals`, `trace_signals`); parameters: the start values the run
    gave the servicer (its defaults otherwise: `trajectory`, `payload.*`); extra: other signals
    by name, e.g. AttitudeControl's `actuation.torque[1..3]` (base frame); urdf: the `urdf`
    parameter if the run set one; grasp_time: when the `grasp` input was set, for a run that did
    not record `grasped` (a Boolean: ffs.cosim records Reals); strip: also draw the film strip
    `<page>_strip.png` beside the page (needs Chromium; default: unless FFS_REPLAY_STRIP=0, which
    the tests set for the main jobs they run)."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    sig = signals(outputs)
    extra = signals(extra) if extra is not None else {}
    t = np.asarray(times if times is not None else sig["time"], float)
    params = dict(_start_values(fmu), **(parameters or {}))
    robot = from_fmu(fmu, urdf or params.get("urdf"), log=log)
    n = len(robot.chain)
    required = {"base_p": ("base.position", 3), "base_q": ("base.orientation", 4), "q": ("q", n)}
    channels = {}
    for key, (name, width) in required.items():
        a = vector(sig, name, width)
        if a is None:
            raise ValueError(f"the run has no output {name} ({name}[1..{width}]): a replay needs it")
        channels[key] = ("f64", a)
    optional = {
        "com": (sig, "centerOfMass", 3), "target_p": (sig, "targetBody.position", 3),
        "target_q": (sig, "targetBody.orientation", 4), "err": (sig, "error.position", 3),
        "grasp_force": (sig, "graspWrench.force", 3), "actuation": (extra, "actuation.torque", 3),
        "grasped": (sig, "grasped", 1),
    }
    for key, (src, name, width) in optional.items():
        a = vector(src, name, width)
        if a is not None:
            channels[key] = ("f32", a)
    for key, group in (("L", "angular"), ("P", "linear")):
        a = vector(sig, f"combinedMomentum.{group}", 3)
        a = a if a is not None else vector(sig, f"momentum.{group}", 3)
        if a is not None:
            channels[key] = ("f32", a)
    rows = len(t)
    if "grasped" not in channels and grasp_time is not None:
        # set before the step from the first communication point at or after it: taken at the next
        channels["grasped"] = ("f32", (t > t[np.searchsorted(t, grasp_time - 5e-10)] + 5e-10)[:, None] * 1.0)
    if any(len(a) != rows for _, a in channels.values()):
        raise ValueError("the outputs and the times differ in length")

    grasp_row = None
    if "grasped" in channels:
        g = np.nonzero(channels["grasped"][1][:, 0] > 0.5)[0]
        grasp_row = int(g[0]) if len(g) else None
    keep = [grasp_row - 1, grasp_row] if grasp_row is not None else []
    idx = decimate(rows, keep)
    grasp_index = None if grasp_row is None else int(np.searchsorted(idx, grasp_row)) - 1

    # the target: only where there is one (the target.* inputs or a grasp)
    target = None
    if "target_p" in channels and "target_q" in channels and (
            grasp_row is not None or int(params.get("trajectory", 1)) == 0):
        I = np.array([params[f"payload.inertia[{i}]"] for i in range(1, 7)], float)
        inertia = np.array([[I[0], I[3], I[4]], [I[3], I[1], I[5]], [I[4], I[5], I[2]]])
        edges, axes = inertia_box(float(params["payload.mass"]), inertia)
        target = dict(size=edges, rpy=rpy_of(axes), com=[float(params[f"payload.com[{i}]"]) for i in (1, 2, 3)],
                      mass=float(params["payload.mass"]))
    else:
        channels.pop("target_p", None)
        channels.pop("target_q", None)

    # sizes: axes and arrows in proportion to the arm
    reach = sum(np.linalg.norm(j.xyz) for j in robot.joints)
    scale = float(np.clip(reach / 1.3, 0.25, 4.0))
    gains = {}
    legend = []
    for key, label, unit, colour in (("grasp_force", "grasp force", "N", "#ffb040"),
                                     ("actuation", "base actuation torque", "N·m", "#c070ff"),
                                     ("L", "angular momentum", "N·m·s", "#40c0ff")):
        if key in channels:
            peak = float(np.nanmax(np.linalg.norm(channels[key][1][idx], axis=1)))
            if peak > 0:
                gains[key] = 0.6 * scale / peak
                legend.append(f"<span style=\"color:{colour}\">➜ {label}</span> ({0.6 * scale:.2g} m = {peak:.3g} {unit})")
            else:
                channels.pop(key)
    if "com" in channels:
        legend.append("<span style=\"color:#ff4a4a\">●</span> centre of mass")
    legend.append("<span style=\"color:#5fe0c0\">—</span> flange trail")
    if target:
        legend.append("<span style=\"color:#3f78c0\">■</span> target and its grasp frame")
    note = f"{len(idx)} of {rows} samples" if len(idx) < rows else f"{rows} samples"
    legend.append(f"{note}; drag: orbit, shift-drag: pan, wheel: zoom, space: play")

    title = title or f"{robot.name or pathlib.Path(fmu).stem}: replay"
    data = dict(
        meta=dict(title=title, fmu=pathlib.Path(fmu).name, rows=rows, samples=len(idx), joints=n, flange=robot.flange,
                  warnings=robot.warnings),
        robot=robot.page_data(), target=target, grasp_index=grasp_index, scale=scale, vectors=gains,
        channels={"t": dict(dtype="f64", width=1, data=_page.b64(t[idx], "f64"))},
    )
    for key, (dtype, a) in channels.items():
        data["channels"][key] = dict(dtype=dtype, width=a.shape[1], data=_page.b64(a[idx], dtype))
    for link in data["robot"]["links"]:
        for s in link["shapes"]:
            if "triangles" in s:
                s["triangles"] = _page.b64(s["triangles"].reshape(-1), "f32")
    text = _page.render(title, data, " · ".join(legend))
    path.write_text(text)
    info = dict(path=path, bytes=len(text.encode()), samples=len(idx), rows=rows, warnings=robot.warnings,
                grasp_time=None if grasp_row is None else float(t[grasp_row]), strip=None, strip_reason=None)
    if strip is None:
        strip = os.environ.get("FFS_REPLAY_STRIP", "1") != "0"
    if strip:
        from . import browser

        png = path.with_name(f"{path.stem}_strip.png")
        try:
            browser.film_strip(path, png)
            info["strip"] = png
        except browser.Unavailable as e:
            info["strip_reason"] = str(e)
            log(f"replay: {path.name} written without its film strip: {e}")
    return info


# ----------------------------------------------------------------------------- co-simulated systems


def _reals(fmu) -> set:
    """The names of the FMU's Real variables (what ffs.cosim records)."""
    from fmpy import read_model_description

    from ..variables import scalars

    return {n for n, e in scalars(read_model_description(str(fmu))).items() if e.type == "Real"}


def actuation_sources(connections, servicer="servicer") -> dict:
    """{servicer input actuation.torque[i]: (component, output)} of a system's connections
    [(source, output, destination, input)]."""
    return {dc: (a, ac) for a, ac, d, dc in connections if d == servicer and dc.startswith("actuation.torque[")}


def record_for(record: dict, fmu, connections, servicer="servicer") -> dict:
    """`record` ({component: [names]}) with what a replay of the system needs appended: the
    servicer's Real outputs of `outputs` that its FMU (a path) has (the master records Reals:
    `grasped` comes from `write`'s grasp_time), and the outputs wired to its `actuation.torque`.
    The names already recorded keep their columns."""
    names = _reals(fmu)
    joints = sum(1 for n in names if n.startswith("q0["))
    out = {c: list(v) for c, v in record.items()}
    mine = out.setdefault(servicer, [])
    mine += [n for n in outputs(joints) if n in names and n not in mine]
    for comp, name in actuation_sources(connections, servicer).values():
        lst = out.setdefault(comp, [])
        if name not in lst:
            lst.append(name)
    return out


def write_traces(path, times, traces, record, fmu, connections=(), servicer="servicer", **kw) -> dict:
    """`write` for a run of a system by ffs.cosim recorded with `record_for`: {component: (N,
    len(record[component])) array}, the base actuation torque from what is wired to it."""
    extra = {}
    for name, (comp, out) in actuation_sources(connections, servicer).items():
        if comp in traces and out in record.get(comp, []):
            extra[name] = np.asarray(traces[comp])[:, record[comp].index(out)]
    return write(path, times, trace_signals(record[servicer], traces[servicer]), fmu, extra=extra, **kw)


def system_record(record: dict, ssd, servicer="servicer", fmu_dir=None) -> dict:
    """`record_for` an SSD's system (its servicer FMU and connections)."""
    from .. import ssp

    comps, conns = ssp.read_ssd(ssd)
    return record_for(record, ssp.component_fmu(comps[servicer][0], fmu_dir), conns, servicer)


def write_system(path, ssd, times, traces, record, fmu_dir=None, overrides=None, servicer="servicer", **kw) -> dict:
    """`write_traces` for a run of an SSD's system (ffs.ssp.System.run) recorded with
    `system_record`: the servicer's FMU and parameters from the SSD (and `overrides`)."""
    from .. import ssp

    comps, conns = ssp.read_ssd(ssd)
    source, params = comps[servicer]
    params = {**params, **(overrides or {}).get(servicer, {})}
    return write_traces(path, times, traces, record, ssp.component_fmu(source, fmu_dir), conns, servicer,
                        parameters=params, **kw)
