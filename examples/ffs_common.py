"""Shared helpers of the examples: FMU paths, quiet fmpy runs, quaternion / Euler 321 algebra.

Everything here works on the packaged FMUs (`target/fmu/*.fmu`, built by
`cargo run --release -p fmu-build`), never on the Rust library directly.
"""

from __future__ import annotations

import math
import os
import pathlib
import shutil
import tempfile

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[1]


def fmu_dir() -> pathlib.Path:
    """`$CARGO_TARGET_DIR/fmu` (relative paths taken from the repo root), else `target/fmu`."""
    d = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target")) / "fmu"
    return d if d.is_absolute() else REPO / d


def fmu_path(name: str, directory: pathlib.Path | None = None) -> pathlib.Path:
    p = (directory or fmu_dir()) / f"{name}.fmu"
    if not p.is_file():
        raise SystemExit(f"{p} does not exist: run `cargo run --release -p fmu-build` first")
    return p


class Extracted:
    """An FMU unzipped once into a temporary directory, reused by every run of a process."""

    def __init__(self, fmu: pathlib.Path):
        from fmpy import extract, read_model_description

        self.fmu = pathlib.Path(fmu)
        self.dir = tempfile.mkdtemp(prefix=f"{self.fmu.stem}-")
        extract(str(self.fmu), self.dir)
        self.md = read_model_description(self.dir)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}

    def close(self):
        shutil.rmtree(self.dir, ignore_errors=True)


def start_values(md) -> dict:
    """Start value of every variable that has one, from the FMU's modelDescription.xml (the
    examples never copy a default by hand), as Python numbers / bools / strings."""
    out = {}
    for v in md.modelVariables:
        if v.start is None:
            continue
        if v.type == "Real":
            out[v.name] = float(v.start)
        elif v.type == "Integer":
            out[v.name] = int(v.start)
        elif v.type == "Boolean":
            out[v.name] = v.start in (True, "true", "1", 1)
        else:
            out[v.name] = v.start
    return out


def servicer_description():
    """The checked-in modelDescription.xml of FreeFloatingServicer (generated from the variable
    table; the packaging refuses an FMU whose copy differs), read without building anything."""
    from fmpy import read_model_description

    return read_model_description(str(REPO / "modelDescription" / "modelDescription.xml"))


def default_experiment(md) -> tuple[float, float]:
    """(stop time, step size) of the FMU's <DefaultExperiment>."""
    d = md.defaultExperiment
    return float(d.stopTime), float(d.stepSize)


def quiet_logger(env, name, status, category, message):
    """Prints warnings and errors, drops events."""
    text = message.decode(errors="replace") if isinstance(message, bytes) else str(message)
    if status >= 1:
        print(f"[{name.decode() if isinstance(name, bytes) else name}] {text}")


def simulate(fmu, start_values: dict, outputs: list[str], stop_time=12.0, output_interval=1e-3):
    """fmpy.simulate_fmu with the quiet logger; `fmu` is a path or an `Extracted`."""
    from fmpy import simulate_fmu

    target = fmu.dir if isinstance(fmu, Extracted) else str(fmu)
    md = fmu.md if isinstance(fmu, Extracted) else None
    return simulate_fmu(
        target,
        model_description=md,
        stop_time=stop_time,
        output_interval=output_interval,
        start_values=start_values,
        output=outputs,
        logger=quiet_logger,
    )


def names(prefix: str, n: int) -> list[str]:
    return [f"{prefix}[{i}]" for i in range(1, n + 1)]


def columns(result, prefix: str, n: int) -> np.ndarray:
    return np.stack([np.asarray(result[c], float) for c in names(prefix, n)], axis=1)


# ---------------------------------------------------------------- rotations (scalar-first quaternions)


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """(N, 4) unit quaternions (w, x, y, z) -> (N, 3, 3) rotation matrices (normalized on input)."""
    q = np.asarray(q, float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    R = np.empty(q.shape[:-1] + (3, 3))
    R[..., 0, 0] = 1 - 2 * (y * y + z * z)
    R[..., 0, 1] = 2 * (x * y - w * z)
    R[..., 0, 2] = 2 * (x * z + w * y)
    R[..., 1, 0] = 2 * (x * y + w * z)
    R[..., 1, 1] = 1 - 2 * (x * x + z * z)
    R[..., 1, 2] = 2 * (y * z - w * x)
    R[..., 2, 0] = 2 * (x * z - w * y)
    R[..., 2, 1] = 2 * (y * z + w * x)
    R[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return R


def euler321(R: np.ndarray) -> np.ndarray:
    """Euler 321 (z-y-x) angles [psi, theta, phi] in rad of R = Rz(psi) Ry(theta) Rx(phi)."""
    psi = np.arctan2(R[..., 1, 0], R[..., 0, 0])
    theta = -np.arcsin(np.clip(R[..., 2, 0], -1.0, 1.0))
    phi = np.arctan2(R[..., 2, 1], R[..., 2, 2])
    return np.stack([psi, theta, phi], axis=-1)


def rotation_angle(R: np.ndarray) -> np.ndarray:
    """Angle (rad) of rotation matrices, robust near 0 (uses the skew part as well as the trace)."""
    skew = np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]], axis=-1)
    s = 0.5 * np.linalg.norm(skew, axis=-1)
    c = 0.5 * (np.trace(R, axis1=-2, axis2=-1) - 1.0)
    return np.arctan2(s, c)


def error_rotation(q_current: np.ndarray, q_target: np.ndarray) -> np.ndarray:
    """R_c R_t^T: the rotation from the target to the current frame (docs/model.md §3: Δφ ≈ its rotation vector)."""
    Rc = quat_to_matrix(q_current)
    Rt = quat_to_matrix(q_target)
    return Rc @ np.swapaxes(Rt, -1, -2)


def deg(x):
    return np.degrees(x)


def fmt(x: float) -> str:
    return "nan" if not math.isfinite(x) else f"{x:.3g}"


def callbacks():
    """fmi2CallbackFunctions with `quiet_logger` (formatted by fmpy's C logger proxy)."""
    from ctypes import byref

    from fmpy.fmi1 import calloc, free
    from fmpy.fmi2 import (
        fmi2CallbackAllocateMemoryTYPE,
        fmi2CallbackFreeMemoryTYPE,
        fmi2CallbackFunctions,
        fmi2CallbackLoggerTYPE,
    )
    from fmpy.logging import addLoggerProxy

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(quiet_logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(byref(cb))
    return cb


def plot_base_motion(plt, times, base_position, base_orientation, title, path, figsize=(7, 6), shade=None):
    """Relative motion of the satellite base: COM displacement from its start (m) and attitude as
    Euler 321 (deg), one panel each; `shade(ax)` marks the manoeuvre where given."""
    eul = deg(euler321(quat_to_matrix(base_orientation)))
    fig, ax = plt.subplots(2, 1, figsize=figsize, sharex=True)
    if shade:
        shade(ax[0])
    for i, c in enumerate("xyz"):
        ax[0].plot(times, base_position[:, i] - base_position[0, i], label=c)
    ax[0].set_ylabel("base COM displacement (m)")
    ax[0].legend(loc="best")
    if shade:
        shade(ax[1])
    for i, c in enumerate(["ψ (yaw)", "θ (pitch)", "φ (roll)"]):
        ax[1].plot(times, eul[:, i], label=c)
    ax[1].set_ylabel("base attitude, Euler 321 (deg)")
    ax[1].set_xlabel("time (s)")
    ax[1].legend(loc="best")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
