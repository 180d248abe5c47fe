#!/usr/bin/env bash
# The accuracy gate and the error guard of integrator 5 (RK4 with the exponential joint-mode
# term, docs/model.md §3), and the gate of integrator 6 (the linearly implicit method with the
# momentum projection, the automatic choice on these arms) on the test arms:
# tests/exponential_modes.rs compiled for each arm.
# `cargo test` runs it on the shipped 7-joint arm; this runs it on the UR5 (6 joints, with
# tests/arms/ur5.toml) and the chains of 9 and 12 joints of tests/arms/. Each arm needs its own
# build (fmu-build --urdf writes its arm file; then the test is built in target/arms/target,
# about a minute per arm after the first). Run by scripts/test.sh with FFS_ARMS_LONG=1.
#
#     bash scripts/integrator_gate.sh [NAME ...]      # default: ur5 chain9 chain12
set -euo pipefail
cd "$(dirname "$0")/.."
target=${CARGO_TARGET_DIR:-target}
case $target in /*) ;; *) target=$PWD/$target ;; esac
arms=("$@")
[ ${#arms[@]} -gt 0 ] || arms=(ur5 chain9 chain12)
for arm in "${arms[@]}"; do
  case $arm in
    ur5) name=Ur5Servicer; args=(--urdf tests/reference/arms/ur5.urdf --parameters tests/arms/ur5.toml) ;;
    chain9) name=Chain9Servicer; args=(--urdf tests/arms/chain9.urdf) ;;
    chain12) name=Chain12Servicer; args=(--urdf tests/arms/chain12.urdf) ;;
    *) echo "unknown arm $arm (ur5, chain9, chain12)" >&2; exit 2 ;;
  esac
  cargo run --quiet --release -p fmu-build -- "${args[@]}" --name "$name"
  echo "== $arm"
  FFS_ARM="$target/arms/$name/arm.rs" CARGO_TARGET_DIR="$target/arms/target" \
    cargo test --quiet --release --test exponential_modes -- --nocapture --test-threads=1
done
