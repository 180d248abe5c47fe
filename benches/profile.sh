#!/usr/bin/env bash
# Instruction counts per call (valgrind --tool=callgrind; repeatable on a noisy machine) of the
# kernels and control periods of benches/kernels.rs:
#
#     bash benches/profile.sh [WORKLOAD ...]      # default: all of them
#
# Each workload runs twice, N1 and N2 times, in a fresh process; (Ir(N2) − Ir(N1)) / (N2 − N1) is
# the count of one call, without the set-up. Prints "name instructions-per-call".
set -euo pipefail
cd "$(dirname "$0")/.."
command -v valgrind >/dev/null || { echo "valgrind is needed (apt-get install valgrind)" >&2; exit 1; }
# FFS_ARM=target/arms/NAME/arm.rs (an arm file of fmu-build --urdf): the kernels of that arm,
# built in its own target folder (CARGO_TARGET_DIR, default target/arms/target).
if [ -n "${FFS_ARM:-}" ]; then export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-target/arms/target}; fi
cargo bench --bench kernels --no-run 2>/dev/null
bin=$(ls -t "${CARGO_TARGET_DIR:-target}"/release/deps/kernels-* | grep -v '\.d$' | head -1)
all=(forward_kinematics forward_dynamics aba crba rnea jacobian reduced operational_space
     plant_step_flexible plant_1ms_rk4_2x plant_1ms_rk4_1x plant_1ms_rk5_1x plant_1ms_rk4_5stage_1x plant_1ms_rk4_joint_modes_1x
     period_external_rigid period_external_flexible period_jt_rigid period_jt_flexible
     period_jt_flexible_exponential period_jt_flexible_exponential_unguarded period_jt_flexible_rk4 period_jt_flexible_joint_modes
     period_jt_flexible_rosenbrock_w period_jt_rigid_guarded
     period_id_rigid period_id_flexible outputs do_step_1ms do_step_1ms_new_torque)
[ $# -gt 0 ] && all=("$@")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
ir() { # workload n -> total instructions
  valgrind --tool=callgrind --callgrind-out-file="$tmp/out" "$bin" --run "$1" "$2" >/dev/null 2>"$tmp/log"
  grep -E '^summary:|^totals:' "$tmp/out" | head -1 | awk '{print $2}'
}
for w in "${all[@]}"; do
  case $w in period_*|outputs|do_step_*) n1=50; n2=250 ;; plant_*) n1=100; n2=500 ;; *) n1=500; n2=2500 ;; esac
  a=$(ir "$w" $n1); b=$(ir "$w" $n2)
  echo "$w $(( (b - a) / (n2 - n1) ))"
done
