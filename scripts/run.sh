#!/usr/bin/env bash
# Sets up everything and runs the main job: build the FMU, simulate the paper's scenarios with fmpy,
# write plots and a results table into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo run --release -p fmu-build
.venv/bin/python examples/facility_cosim.py --out out/facility
# the capture: approach, grasp and detumble with the attitude control, in fmpy and libcosim, and
# its sweep over tumble rate and target inertia on Dask (docs/cosim.md); its rows go into
# out/results.md with the facility's
# --fmi3: the capture again on the FMI 3.0 FMUs (target/fmu/fmi3/), compared bit for bit (a
# line of out/results.md)
.venv/bin/python examples/capture_cosim.py --out out/capture --sweep --fmi3
.venv/bin/python examples/paper_scenarios.py --out out
# the example campaigns (issue 11) in a short form: a few draws each, on the embedded Dask cluster
.venv/bin/ffs-campaign run examples/campaigns/stiffness_dispersion.toml --runs 6 --out out/campaigns/stiffness_dispersion --fresh
.venv/bin/ffs-campaign run examples/campaigns/mission_dispersion.toml --runs 8 --out out/campaigns/mission_dispersion --fresh
