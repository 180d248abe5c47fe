"""Campaign files: reading, validation against the FMUs' modelDescription.xml, and the cases.

A campaign file (TOML, read with `tomllib`) is validated as a whole before anything runs; every
problem is reported with the key it concerns (`parameters.stiffness.low: expected a number, got
"abc"`), and an unknown FMU variable is reported with the FMU's own list of variables. Start values,
variable types and the default experiment come from the FMUs' modelDescription.xml, never from
numbers typed into this package.

The cases are a pure function of the campaign: case i is draw r = i // (grid points × explicit
cases) of the random parameters (each parameter's draw comes from its own random stream, seeded by
(seed, r, the parameter's name)), combined with one grid point and one explicit case. So the same
seed gives the same cases whatever runs them, and the first k·(grid × explicit) cases of a campaign
with more runs are the cases of the campaign with k runs.

The jobs live in their own modules: `fmu` (FMU facts), `expressions` (window ends),
`distributions` (parameters and draws), `campaign` (the Campaign and its cases), `checks` and
`validate` (reading and validation), `metrics` (signals and reductions, worker side). This module
gathers their public names.
"""

from .campaign import Campaign, Metric, Signal
from .common import CampaignError, SERVICER, TARGET
from .distributions import Parameter
from .expressions import eval_expression, parse_expression
from .fmu import FmuInfo, Variable, fold_names, packaged_fmu_dir, read_fmu_info
from .validate import from_dict, load

__all__ = [
    "Campaign", "CampaignError", "FmuInfo", "Metric", "Parameter", "SERVICER", "Signal", "TARGET", "Variable", "eval_expression",
    "fold_names", "from_dict", "load", "packaged_fmu_dir", "parse_expression", "read_fmu_info",
]
