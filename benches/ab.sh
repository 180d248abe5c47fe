#!/usr/bin/env bash
# Before/after timing on a noisy machine: this tree's kernel benchmark and FMU against those of a
# git revision, run alternately in one session, so that a slow minute hits both:
#
#     bash benches/ab.sh REV [ROUNDS]      # default 10 rounds
#
# Builds REV in a temporary worktree (target directory target/ab-base), then alternates the two
# `benches/kernels.rs` binaries ROUNDS times and the two FMUs' bare fmpy loop (the default 12 s
# run, 10 ms and 1 ms steps, one output; benches/compare.py's Slave) 3 × ROUNDS times. Prints,
# per row, the fastest time of each side and their ratio (fastest: the least disturbed run of
# each), and the median ratio. A revision older than benches/kernels.rs has no kernel binary to
# run, so it is compared end to end and by the one period both trees' criterion bench
# `benches/closed_loop.rs` times (Jacobian transpose, flexible). Needs the bench venv
# (`bash benches/compare.sh --quick` sets it up).
#
# The table is also written to benches/results/<UTC date>-<base>-vs-<this tree>.md (this tree:
# the short rev of HEAD, or `worktree` when tracked files have uncommitted changes), with the
# command line, nproc and the load average, so measurements are kept as data
# (benches/results/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."
rev=${1:?usage: bash benches/ab.sh REV [ROUNDS]}
rounds=${2:-10}
cmdline="bash benches/ab.sh $*"
base_short=$(git rev-parse --short "$rev^{commit}")
if [ -z "$(git status --porcelain --untracked-files=no)" ]; then head_short=$(git rev-parse --short HEAD); else head_short=worktree; fi
load_start=$(cut -d' ' -f1-3 /proc/loadavg)
started=$(date -u '+%Y-%m-%d %H:%M')
[ -x .venv-bench/bin/python ] || { echo "run bash benches/compare.sh --quick first (it sets up .venv-bench)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'git worktree remove --force "$tmp/base" >/dev/null 2>&1 || true; rm -rf "$tmp"' EXIT
git worktree add -q --detach "$tmp/base" "$rev"
# A fix of the benchmark harness made after REV (benches/base-patches/REV.patch, which may change
# benches/ only) is applied to REV's copy, so that both sides time the same work.
base_patch=benches/base-patches/$base_short.patch
patched=""
if [ -f "$base_patch" ]; then
  if grep -E '^\+\+\+ ' "$base_patch" | grep -qvE '^\+\+\+ b/benches/'; then
    echo "$base_patch may change benches/ only" >&2
    exit 1
  fi
  git -C "$tmp/base" apply "$PWD/$base_patch"
  patched=" (its benches/ patched with $base_patch)"
fi
base_target=$PWD/target/ab-base
kernels_too=$([ -f "$tmp/base/benches/kernels.rs" ] && echo 1 || echo 0)
(cd "$tmp/base" && { [ "$kernels_too" = 0 ] || CARGO_TARGET_DIR=$base_target cargo bench --bench kernels --no-run 2>/dev/null; } \
  && CARGO_TARGET_DIR=$base_target cargo run -q --release -p fmu-build >/dev/null)
cargo bench --bench kernels --no-run 2>/dev/null
cargo run -q --release -p fmu-build >/dev/null
newest() { ls -t "$1"/release/deps/kernels-* | grep -v '\.d$' | head -1; }
[ "$kernels_too" = 1 ] && kernels=("$(newest "$base_target")" "$(newest target)")
if [ "$kernels_too" = 0 ]; then
  (cd "$tmp/base" && CARGO_TARGET_DIR=$base_target cargo bench --bench closed_loop --no-run 2>/dev/null)
  cargo bench --bench closed_loop --no-run 2>/dev/null
  newest_loop() { ls -t "$1"/release/deps/closed_loop-* | grep -v '\.d$' | head -1; }
  loops=("$(newest_loop "$base_target")" "$(newest_loop "$PWD/target")")
  dirs=("$tmp/base" "$PWD")
  for _ in $(seq "$rounds"); do
    for side in 0 1; do
      # criterion's "time: [low estimate high]", the estimate in µs.
      (cd "${dirs[$side]}" && "${loops[$side]}" --bench "control_period JacobianTranspose flexible" --noplot \
        --measurement-time 2 --warm-up-time 1 2>/dev/null) | awk -v s="$side" '/time:/ {
          v = $4; u = $5; if (u == "ns") v /= 1000; if (u == "ms") v *= 1000
          print s, "criterion_period_jt_flexible", v }' >> "$tmp/times"
    done
  done
fi
fmus=("$base_target/fmu/FreeFloatingServicer.fmu" "target/fmu/FreeFloatingServicer.fmu")
rows="forward_dynamics|period_jt_rigid|period_jt_flexible|period_id_flexible|do_step_1ms|run_default_10ms"
for _ in $(seq "$((rounds * kernels_too))"); do
  for side in 0 1; do
    "${kernels[$side]}" 2>/dev/null | grep -E "^($rows) " | awk -v s="$side" '{print s, $1, $2}' >> "$tmp/times"
  done
done
for _ in $(seq "$rounds"); do
  for side in 0 1; do
    .venv-bench/bin/python - "${fmus[$side]}" "$side" >> "$tmp/times" <<'EOF'
import pathlib, sys
sys.path.insert(0, "benches")
import compare
fmu, side = pathlib.Path(sys.argv[1]), sys.argv[2]
for _ in range(3):
    for step, name in [(1e-2, "fmpy_loop_10ms_one_output"), (1e-3, "fmpy_loop_1ms_one_output")]:
        wall, _inside = compare.Slave(fmu=fmu, outputs="one").run(12.0, step)
        print(side, name, wall / 12.0 * 1e3)
EOF
  done
done
mkdir -p benches/results
result=benches/results/$(date -u +%Y-%m-%d)-$base_short-vs-$head_short.md
n=2
while [ -e "$result" ]; do result=benches/results/$(date -u +%Y-%m-%d)-$base_short-vs-$head_short-$n.md; n=$((n + 1)); done
python3 - "$tmp/times" "$result" "$base_short" "$head_short" "$cmdline" "$(nproc)" "$load_start" \
  "$(cut -d' ' -f1-3 /proc/loadavg)" "$started" "$rounds" "$patched" <<'EOF'
import collections, statistics, sys
times_file, result, base, head, cmdline, nproc, load_start, load_end, started, rounds, patched = sys.argv[1:]
times = collections.defaultdict(lambda: ([], []))
for line in open(times_file):
    side, name, us = line.split()
    times[name][int(side)].append(float(us))
rows = [(name, min(b), min(a), min(a) / min(b), statistics.median(a) / statistics.median(b))
        for name, (b, a) in times.items()]
print(f"{'µs (per simulated ms for the runs)':38s} {base:>12s} {'this tree':>10s} {'ratio':>7s} {'median ratio':>13s}")
for name, before, after, ratio, median in rows:
    print(f"{name:38s} {before:12.3f} {after:10.3f} {ratio:7.3f} {median:13.3f}")
this = "uncommitted changes (worktree)" if head == "worktree" else head
with open(result, "w") as f:
    f.write(f"# {base} vs {head}\n\n")
    f.write(f"- started: {started} UTC\n- command: `{cmdline}`\n- base: {base}{patched}; this tree: {this}\n")
    f.write(f"- machine: nproc {nproc}; load average (1, 5, 15 min) {load_start} at the start, {load_end} at the end\n")
    f.write(f"- fastest of {rounds} kernel runs and of {3 * int(rounds)} fmpy runs per side, "
            "and the ratio of the medians\n\n")
    f.write(f"| µs (per simulated ms for the runs) | {base} | {head} | ratio | median ratio |\n|---|---|---|---|---|\n")
    for name, before, after, ratio, median in rows:
        f.write(f"| {name} | {before:.3f} | {after:.3f} | {ratio:.3f} | {median:.3f} |\n")
print(f"written to {result}")
EOF
