"""The facility twin (examples/facility.ssd, docs/model.md §8–10): `twin` (runs and metrics),
`figures`, `report` (results.md / results.csv) and `pipeline.main` (the command line of
examples/facility_cosim.py)."""

from .pipeline import main
from .twin import (
    AGREE_TOL, COULOMB, COULOMB_QUICK, DELAYS, DELAYS_QUICK, SSD, STEP, STOP, TRACE, Masters, agreement, base_error, col,
    compare, pack_ssp, run_fmpy, run_free_floating, run_libcosim, twin_metrics,
)

__all__ = [
    "AGREE_TOL", "COULOMB", "COULOMB_QUICK", "DELAYS", "DELAYS_QUICK", "SSD", "STEP", "STOP", "TRACE", "Masters", "agreement",
    "base_error", "col", "compare", "main", "pack_ssp", "run_fmpy", "run_free_floating", "run_libcosim", "twin_metrics",
]
