"""The packaged FMUs (`target/fmu/*.fmu`, built by `cargo run --release -p fmu-build`): where they
are, their defaults from modelDescription.xml, and single-FMU runs through `fmpy.simulate_fmu`."""

from __future__ import annotations

import math
import os
import pathlib

import numpy as np

REPO = pathlib.Path(__file__).resolve().parents[2]


def fmu_dir() -> pathlib.Path:
    """`$CARGO_TARGET_DIR/fmu` (relative paths taken from the repo root), else `target/fmu`."""
    d = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target")) / "fmu"
    return d if d.is_absolute() else REPO / d


def fmu_path(name: str, directory: pathlib.Path | None = None) -> pathlib.Path:
    p = pathlib.Path(directory or fmu_dir()) / f"{name}.fmu"
    if not p.is_file():
        raise SystemExit(f"{p} does not exist: run `cargo run --release -p fmu-build` first")
    return p


def start_values(md) -> dict:
    """Start value of every variable that has one, from the FMU's modelDescription.xml (nothing
    here copies a default by hand), as Python numbers / bools / strings, by FMI 2.0 names for
    both versions (`q0[2]` of the FMI 3.0 array `q0`: ffs.variables)."""
    from .variables import start_values as of

    return of(md)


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


_DEFAULT_LOGGER = []


def restore_fmpy_logger():
    """Points fmpy's native logger proxy back at fmpy's own printing logger, kept alive here.

    fmpy formats an FMU's log messages in a native proxy (its `logging` library) that forwards
    them to one process-wide callback: the logger of the last `simulate_fmu(logger=...)`. That
    call's ctypes callback is freed when it returns, so a later run without a logger (fmpy's
    default callbacks, which go through the same proxy) calls freed memory at its first log
    message: a segmentation fault (fmpy 0.3.32). Call this after any run with a logger of its
    own; `simulate` does."""
    from ctypes import byref

    from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, printLogMessage
    from fmpy.logging import addLoggerProxy

    if not _DEFAULT_LOGGER:
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(printLogMessage)
        _DEFAULT_LOGGER.append(callbacks)
    # addLoggerProxy stores the logger it finds and puts the proxy in its place: hand it a copy
    # whose logger is fmpy's printing one, whose callback the kept structure holds alive.
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _DEFAULT_LOGGER[0].logger
    addLoggerProxy(byref(callbacks))


def simulate(fmu, start_values: dict, outputs: list[str], stop_time=12.0, output_interval=1e-3, **kw):
    """fmpy.simulate_fmu with the quiet logger; `fmu` is a path or an unzipped `ffs.cosim.Fmu`.
    Start values and outputs have the FMI 2.0 names for both versions: on an FMI 3.0 FMU they are
    passed as its arrays and the result's columns are the FMI 2.0 names again (ffs.variables)."""
    from fmpy import read_model_description, simulate_fmu

    from .variables import by_fmi2_names, native_outputs, native_start

    unzipped = hasattr(fmu, "md")
    md = fmu.md if unzipped else read_model_description(str(fmu))
    try:
        r = simulate_fmu(
            fmu.dir if unzipped else str(fmu),
            model_description=md,
            stop_time=stop_time,
            output_interval=output_interval,
            start_values=native_start(md, start_values),
            output=native_outputs(md, outputs),
            logger=quiet_logger,
            **kw,
        )
    finally:
        restore_fmpy_logger()
    return by_fmi2_names(md, r, outputs)


def names(prefix: str, n: int) -> list[str]:
    return [f"{prefix}[{i}]" for i in range(1, n + 1)]


def columns(result, prefix: str, n: int) -> np.ndarray:
    """(N, n) array of `prefix[1..n]` from a structured result (simulate_fmu's)."""
    return np.stack([np.asarray(result[c], float) for c in names(prefix, n)], axis=1)


def fmt(x: float) -> str:
    return "nan" if not math.isfinite(x) else f"{x:.3g}"
