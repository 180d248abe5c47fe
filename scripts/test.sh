#!/usr/bin/env bash
# Sets up everything and runs every test: Rust (cargo test) and Python (pytest on the packaged FMU).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
# The ci profile is the release profile without fat LTO (Cargo.toml): the same code, a fraction
# of the link time of some thirty test binaries. The FMUs are built with --release.
cargo test --workspace --profile ci
if compgen -G "tests/python/test_*.py" >/dev/null; then
  cargo run --release -p fmu-build
  .venv/bin/python -m pytest -q -rs --durations=15 tests/python  # -rs: every skipped test says why
fi
# Integrator 5's accuracy gate and error guard on the other test arms (n = 6, 9, 12; one build
# each, minutes): with the slow arm checks.
if [ "${FFS_ARMS_LONG:-0}" = 1 ]; then
  bash scripts/integrator_gate.sh
fi
# The three-platform FMU (docs/platforms.md): win64 under Wine, linux-aarch64 under QEMU, each
# compared with linux64. Only on request: the cross builds take many minutes.
if [ "${FFS_PLATFORMS:-0}" = 1 ]; then
  bash scripts/setup-platforms.sh
  cargo test --release -p fmu-build --test platforms
fi
