#!/usr/bin/env bash
# The cost side of the error–cost curve of docs/model.md §3 (*The linearly implicit method*):
# callgrind instructions per 1 ms control period of the default JT loop, flexible joints, for
# the integrators 0 (automatic), 1 (RK4), 4 (RK4 with the joint-mode term), 5 (the exponential
# term, no guard) and 6 (the linearly implicit method) at the steps of the curve, and rigid
# joints for the ratio. The error side is the test `error_cost_curve` of
# tests/exponential_modes.rs (same integrators and steps):
#
#     bash scripts/integrator_cost.sh                 # the arm of the build (the shipped arm)
#     FFS_ARM=target/arms/Chain12Servicer/arm.rs bash scripts/integrator_cost.sh
#     cargo test --release --test exponential_modes error_cost_curve -- --nocapture
#
# Prints "integrator step instructions-per-period" (step 0: the method's automatic step; a
# method the arm refuses, integrator 4 with the joint torque controller, or a step at which the
# loop diverges, prints "refused or diverged").
set -euo pipefail
cd "$(dirname "$0")/.."
rows=(
  "rigid 0 period_jt_rigid"
  "0 0 period_jt_flexible"
  "1 1e-4 period_jt_flexible_rk4"
  "1 2.5e-4 period_jt_flexible_rk4"
  "1 5e-4 period_jt_flexible_rk4"
  "1 1e-3 period_jt_flexible_rk4"
  "4 1e-3 period_jt_flexible_joint_modes"
  "5 1e-3 period_jt_flexible_exponential_unguarded"
  "6 2.5e-4 period_jt_flexible_rosenbrock_w"
  "6 5e-4 period_jt_flexible_rosenbrock_w"
  "6 1e-3 period_jt_flexible_rosenbrock_w"
)
# The kernels binary of benches/profile.sh, built once here.
if [ -n "${FFS_ARM:-}" ]; then export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-target/arms/target}; fi
cargo bench --bench kernels --no-run 2>/dev/null
bin=$(ls -t "${CARGO_TARGET_DIR:-target}"/release/deps/kernels-* | grep -v '\.d$' | head -1)
for row in "${rows[@]}"; do
  read -r integrator step workload <<<"$row"
  if [ "$step" = 0 ]; then unset FFS_BENCH_STEP; else export FFS_BENCH_STEP=$step; fi
  # A method the arm refuses, or a step at which the loop diverges, fails its first periods.
  if ! "$bin" --run "$workload" 300 >/dev/null 2>&1; then
    echo "$integrator $step refused or diverged"
  else
    out=$(bash benches/profile.sh "$workload" 2>/dev/null)
    echo "$integrator $step ${out##* }"
  fi
done
