#!/usr/bin/env bash
# Sets up everything and runs every test: Rust (cargo test) and Python (pytest on the packaged FMU).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo test --workspace --release
if compgen -G "tests/python/test_*.py" >/dev/null; then
  cargo run --release -p fmu-build
  .venv/bin/python -m pytest -q -rs tests/python  # -rs: every skipped test says why
fi
