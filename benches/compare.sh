#!/usr/bin/env bash
# The comparison benchmark in one command: FreeFloatingServicer against MuJoCo and Pinocchio on
# resources/servicer.urdf, end to end through fmpy, and scaling. Sets up the git-ignored venv
# .venv-bench (requirements.txt + benches/requirements.txt), builds the FMUs and runs
# benches/compare.py, which prints the table and writes it into out/bench/ (results.md,
# results.csv, scaling.png, servicer.xml, raw.json). Arguments go to compare.py (--quick, --out).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh   # system packages (gcc, ...) and the main venv, as the main job
command -v g++ >/dev/null || {
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq g++; }
source benches/venv.sh
cargo run --release -p fmu-build
.venv-bench/bin/python benches/compare.py "$@"
