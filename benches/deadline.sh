#!/usr/bin/env bash
# The worst case of one 1 ms fmi2DoStep (docs/realtime.md): benches/deadline/deadline.c over the
# release library of FreeFloatingServicer, default closed loop, logging off.
#
#   bash benches/deadline.sh [--steps N] [--rt]
#
# 1. callgrind, the gate a shared machine cannot disturb: instructions of every step of 10 000
#    consecutive steps of the default loop (one restart of the manoeuvre among them) and of 4000
#    steps of the capture with the grasp at step 2000. Gate: the largest step ≤ 1.5 × the median
#    step; the grasp step is reported on its own.
# 2. heap calls and system calls inside fmi2DoStep (the program's counting malloc; strace between
#    two markers). Gate: zero of each.
# 3. wall-clock percentiles of N (default 10⁶) consecutive steps after a warm-up, page faults;
#    with --rt also under mlockall and SCHED_FIFO where the machine grants them.
# Writes benches/results/DATE-deadline-REV.md and exits 1 if a gate fails.
set -euo pipefail
cd "$(dirname "$0")/.."
steps=1000000 rt=0
while [ $# -gt 0 ]; do
  case $1 in
    --steps) steps=$2; shift 2 ;;
    --rt) rt=1; shift ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
for tool in valgrind strace gcc; do
  command -v $tool >/dev/null || { echo "$tool is needed (apt-get install -y $tool)" >&2; exit 1; }
done
[ -f /usr/include/valgrind/callgrind.h ] || { echo "valgrind's headers are needed (apt-get install -y valgrind)" >&2; exit 1; }
guid=$(grep -o 'guid="[^"]*"' modelDescription/modelDescription.xml | head -1 | cut -d'"' -f2)
cargo build --release --lib -q
target=$(cargo metadata --format-version 1 --no-deps | python3 -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$target/release/libfree_floating_servicer.so" "$work/lib.so"
gcc -O2 -g -rdynamic -o "$work/deadline" benches/deadline/deadline.c -ldl
uri="file://$PWD/resources"
run() { "$work/deadline" "$work/lib.so" "$guid" "$uri" "$@"; }

# Instructions per step, one callgrind part per step (--combine-dumps: one file).
per_step() { # out-file steps [grasp-step] -> one count per line, in step order
  valgrind --tool=callgrind --collect-atstart=no --combine-dumps=yes --callgrind-out-file="$1" \
    "$work/deadline" "$work/lib.so" "$guid" "$uri" callgrind "${@:2}" >/dev/null 2>"$work/valgrind.log" \
    || { cat "$work/valgrind.log" >&2; exit 1; }
  # one part per step, then the part dumped at exit (collection off: not a step)
  grep '^summary:' "$1" | awk '{print $2}' | head -n "$2" > "$1.steps"
  rm -f "$1"
}
stats() { # file [skip-line] -> "median max argmax"
  awk -v skip="${2:-0}" 'NR != skip {print NR, $1}' "$1" | sort -k2,2n | awk '{l[NR] = $0} END {
    split(l[int((NR + 1) / 2)], m, " "); split(l[NR], x, " "); printf "%d %d %d\n", m[2], x[2], x[1]}'
}
per_step "$work/loop.cg" 10000
per_step "$work/capture.cg" 4000 2000
n_loop=$(wc -l < "$work/loop.cg.steps") n_cap=$(wc -l < "$work/capture.cg.steps")
read -r lm lx la < <(stats "$work/loop.cg.steps")
grasp_ir=$(sed -n 2001p "$work/capture.cg.steps")
read -r cm cx ca < <(stats "$work/capture.cg.steps" 2001)
first=$(sed -n 1p "$work/loop.cg.steps") restart=$(sed -n 8001p "$work/loop.cg.steps")

# Heap calls (the wall run counts them too) and system calls.
strace -f -o "$work/strace" "$work/deadline" "$work/lib.so" "$guid" "$uri" syscalls 20000 >/dev/null 2>&1
# in_steps: 1 between the step markers outside a restore, 2 inside a restore (fmi2SetFMUstate).
calls() { # which -> "count name..." of the system calls there
  awk -v which="$1" '/deadline: steps begin/ {s = 1; next} /deadline: steps end/ {s = 0}
    /deadline: restore begin/ {r = 1; next} /deadline: restore end/ {r = 0; next}
    s && (r ? 2 : 1) == which {sub(/\(.*/, "", $2); print $2}' "$work/strace" | sort | uniq -c | awk '
    {n += $1; l = l " " $1 " " $2} END {print n + 0 l}'
}
read -r sys_calls sys_list < <(calls 1)
read -r restore_calls restore_list < <(calls 2)

wall=$(run wall "$steps")
wall_rt=""
[ $rt = 1 ] && wall_rt=$(run wall "$steps" --rt 2>&1)
heap=$(echo "$wall" | sed -n 's/.*in [0-9]* fmi2DoStep \([0-9]*\)$/\1/p')
heap_check=$(echo "$wall" | sed -n 's/heap calls: in fmi2Instantiate \([0-9]*\).*/\1/p')

ratio=$(awk -v a="$lx" -v b="$lm" 'BEGIN {printf "%.3f", a / b}')
cratio=$(awk -v a="$cx" -v b="$cm" 'BEGIN {printf "%.3f", a / b}')
gratio=$(awk -v a="$grasp_ir" -v b="$cm" 'BEGIN {printf "%.2f", a / b}')
rev=$(git rev-parse --short HEAD)$(git diff --quiet HEAD -- src build.rs Cargo.toml || echo "+dirty")
out=benches/results/$(date +%F)-deadline-$rev.md
load=$(cut -d' ' -f1-3 /proc/loadavg)
pass=1
awk -v r="$ratio" -v c="$cratio" 'BEGIN {exit !(r <= 1.5 && c <= 1.5)}' || pass=0
[ "$heap" = 0 ] && [ "$sys_calls" = 0 ] && [ "${heap_check:-0}" -gt 0 ] || pass=0
{
  echo "# The worst case of one 1 ms fmi2DoStep ($(date +%F))"
  echo
  echo "\`bash benches/deadline.sh --steps $steps$([ $rt = 1 ] && echo ' --rt')\` on $rev, $(nproc) cores, load $load."
  echo "Default closed loop (JT law, flexible joints, built-in manoeuvre restarted every 8 s), logging off."
  echo
  echo "| figure | value | gate |"
  echo "|---|---|---|"
  echo "| instructions per step, default loop ($n_loop steps): median | $lm | |"
  echo "| largest step (step $la) | $lx = $ratio × median | ≤ 1.5 × |"
  echo "| first step after initialization; first after the restart | $first; $restart | |"
  echo "| capture ($n_cap steps, grasp before step 2001): median of the others | $cm | |"
  echo "| largest other step (step $ca) | $cx = $cratio × median | ≤ 1.5 × |"
  echo "| the grasp step | $grasp_ir = $gratio × median | reported |"
  echo "| heap calls in $steps fmi2DoStep (counter's check: $heap_check in fmi2Instantiate) | $heap | 0 |"
  echo "| system calls in 20 000 fmi2DoStep (strace) | $sys_calls ${sys_list:-} | 0 |"
  echo "| system calls in the 2 restores (fmi2SetFMUstate, outside the steps) | $restore_calls ${restore_list:-} | reported |"
  echo
  echo "Wall clock (CLOCK_MONOTONIC around each call; the machine's noise, not a gate):"
  echo
  echo '```'
  echo "$wall"
  [ -n "$wall_rt" ] && { echo "--- with --rt:"; echo "$wall_rt"; }
  echo '```'
  echo
  echo "Gates: $([ $pass = 1 ] && echo met || echo FAILED)."
} > "$out"
cat "$out"
[ $pass = 1 ]
