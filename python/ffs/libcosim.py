"""libcosim (PyPI `libcosimpy`, which ships libcosimc) as the second master: an .ssp archive
(`ffs.ssp.pack`) run by `CosimExecution.from_ssp_file` with libcosim's fixed-step (Jacobi)
algorithm, the same scheme and time arithmetic as `ffs.cosim.simulate`."""

from __future__ import annotations

import numpy as np


def run(ssp, trace: dict, stop: float, step: float, events=()):
    """Returns (times, {instance: array (N + 1, len(trace[instance]))}, execution status). Row 0 is
    NaN: libcosim initializes on its first step and gives no access before it. `events` [(time,
    instance, input, value)] (Real or Boolean) are overrides from the first communication point
    t_k >= time on, applied before the step from t_k (`ffs.cosim.simulate` does the same)."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    # libcosim unpacks the archive itself
    try:
        execution = CosimExecution.from_ssp_file(str(ssp), step_size=int(round(step * 1e9)))
    except AssertionError:  # libcosimpy asserts on a null execution; libcosim says why
        from libcosimpy.CosimExecution import get_last_error_message

        # libcosimpy 0.0.6's libcosim refuses FMI 3.0 FMUs: "Unsupported FMI version for FMU ..."
        raise RuntimeError(f"libcosim cannot run {ssp}: {get_last_error_message()}") from None
    idx = {n: execution.slave_index_from_instance_name(n) for n in trace}
    vrs = {}
    for n, i in idx.items():
        byname = {v.name.decode(): v.reference for v in execution.slave_variables(i)}
        vrs[n] = [byname[v] for v in trace[n]]
    obs = CosimObserver.create_last_value()
    execution.add_observer(obs)
    nsteps = int(round(stop / step))
    out = {n: np.full((nsteps + 1, len(trace[n])), np.nan) for n in trace}
    at = {}
    if events:
        from libcosimpy.CosimManipulator import CosimManipulator

        from .cosim import event_steps, time_points

        manipulator = CosimManipulator.create_override()
        execution.add_manipulator(manipulator)
        at = event_steps(events, time_points(stop, step))
    for k in range(nsteps):
        for inst, name, value in at.get(k, ()):
            i = execution.slave_index_from_instance_name(inst)
            ref = {v.name.decode(): v.reference for v in execution.slave_variables(i)}[name]
            if isinstance(value, bool):
                manipulator.slave_boolean_values(i, [ref], [value])
            else:
                manipulator.slave_real_values(i, [ref], [float(value)])
        if not execution.step(1):
            raise RuntimeError(f"libcosim step {k} failed")
        for n in trace:
            out[n][k + 1] = obs.last_real_values(idx[n], vrs[n])
    return np.arange(nsteps + 1) * step, out, execution.status()


def max_difference(a: dict, b: dict) -> float:
    """Max abs difference over every traced variable of both runs after t = 0."""
    return max(float(np.max(np.abs(a[n][1:] - b[n][1:]))) for n in a)
