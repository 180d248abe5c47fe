"""Bit identity of the FMUs of two builds (scripts/bit_identity.sh builds them).

    .venv/bin/python scripts/bit_identity BASE_FMU_DIR CURRENT_FMU_DIR [--diffs N] [--only NAME ...]
                     [--list] [--strict] [--common]

Runs the same deterministic scenarios on FreeFloatingServicer.fmu, TumblingTarget.fmu,
BaseEmulator.fmu and AttitudeControl.fmu of both directories and compares every output variable
(Real, Integer, Boolean, as declared in each modelDescription.xml) after exitInitializationMode,
after the inputs of every step are set (the direct-feedthrough outputs such as tau at t_k) and
after every fmi2DoStep, bit for bit: Reals as their float64 bit patterns (so -0.0 vs 0.0 and NaN
payloads count as differences). Also compares the two modelDescriptions (GUID, variables, value
references, types, causality, variability, start values, output dependencies) and the bytes of
the serialized FMU states. Prints one line per scenario and exits 1 on any difference; the first
N differences of every failing scenario are printed with both values in hex (--diffs, default 1).

Each side runs in its own process (the two shared libraries never share an address space), the
two at once. docs/bit_identity.md lists the scenarios. The modules, one job each:

    signals    the input signals (smooth part plus step-to-step jitter)
    scenarios  the scenario definitions (SCENARIOS)
    runner     one side: the fmpy runs recording outputs and FMU states
    compare    bit comparison, the excuses of FIXED, the report
    cli        the command line (also `python -m bit_identity` with scripts/ on the path)
"""

from .compare import FIXED, compare_bits, excuse_fixed, hexval  # noqa: F401  (tests use these)
from .scenarios import MODELS, SCENARIOS  # noqa: F401
