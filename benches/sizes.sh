#!/usr/bin/env bash
# Speed by arm size in one command: servicer FMUs for n = 6, 7, 9 and 12 joints (fmu-build
# --urdf) against MuJoCo's RK4 on the same models, in one run. Sets up .venv-bench as
# compare.sh does and runs benches/sizes.py, which prints the table and writes it into
# out/bench-sizes/ and benches/results/DATE-sizes-REV.md. Arguments go to sizes.py.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh   # system packages and the main venv, as the main job
source benches/venv.sh
.venv-bench/bin/python benches/sizes.py "$@"
