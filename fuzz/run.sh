#!/usr/bin/env bash
# Coverage-guided fuzzing of the exported FMI 2.0 functions with cargo-fuzz / libFuzzer.
#
#   bash fuzz/run.sh [TARGET|all] [RUNS] [-- extra libFuzzer options]
#
# TARGET: call_sequence, call_sequence3, urdf_text, state_bytes, or all (default: all, one after the other).
# RUNS:   executions per target (default 1000000). Each input may run at most 10 s (-timeout).
# Prints libFuzzer's final statistics per target (executions, edges covered "cov", features "ft",
# corpus size) and a summary line. New inputs go to fuzz/corpus/TARGET (seeds: fuzz/seeds/TARGET);
# crashes and timeouts to fuzz/artifacts/TARGET. Minimize the corpus before committing it:
#   bash fuzz/run.sh cmin TARGET
#
# cargo-fuzz needs nightly compiler features (-Zsanitizer=address, sanitizer coverage). This
# script uses the stable toolchain with RUSTC_BOOTSTRAP=1, which unlocks them; it installs
# cargo-fuzz 0.13.2 into .tools/cargo-fuzz (git-ignored) on first use.
# FFS_FUZZ_UNBOUNDED=1 lifts the harness's bounds on step sizes and periods (fuzz/README.md).
# FUZZ_SANITIZER=none builds without AddressSanitizer (faster; the library's unsafe code is only
# the C boundary in src/fmi2/, which the default AddressSanitizer build checks).
set -euo pipefail
cd "$(dirname "$0")/.."

if [ ! -x .tools/cargo-fuzz/bin/cargo-fuzz ]; then
  cargo install --locked --root .tools/cargo-fuzz cargo-fuzz --version 0.13.2
fi
export PATH="$PWD/.tools/cargo-fuzz/bin:$PATH"
export RUSTC_BOOTSTRAP=1

TARGETS=(call_sequence call_sequence3 urdf_text state_bytes)

if [ "${1:-}" = cmin ]; then
  t="${2:?usage: bash fuzz/run.sh cmin TARGET}"
  exec cargo fuzz cmin --fuzz-dir fuzz -s "${FUZZ_SANITIZER:-address}" "$t" "fuzz/corpus/$t"
fi

what="${1:-all}"
runs="${2:-1000000}"
shift $(( $# > 2 ? 2 : $# ))
[ "${1:-}" = "--" ] && shift
if [ "$what" = all ]; then set -- "${TARGETS[@]}" -- "$@"; else set -- "$what" -- "$@"; fi

targets=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do targets+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift

summary=()
for t in "${targets[@]}"; do
  mkdir -p "fuzz/corpus/$t" "fuzz/artifacts/$t"
  dict=()
  [ -f "fuzz/dict/$t.dict" ] && dict=("-dict=fuzz/dict/$t.dict")
  log="fuzz/artifacts/$t/last-run.log"
  start=$(date +%s)
  cargo fuzz run --fuzz-dir fuzz -s "${FUZZ_SANITIZER:-address}" "$t" "fuzz/corpus/$t" "fuzz/seeds/$t" -- \
    -runs="$runs" -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="fuzz/artifacts/$t/" "${dict[@]}" "$@" 2>&1 | tee "$log"
  secs=$(( $(date +%s) - start ))
  modules=$(grep -m1 -o 'Loaded 1 modules *([0-9]* inline 8-bit counters)' "$log" | grep -o '[0-9]* inline' | grep -o '[0-9]*' || true)
  done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1 || true)
  execs=$(grep -m1 'stat::number_of_executed_units' "$log" | grep -o '[0-9]*$' || true)
  summary+=("$t: ${execs:-?} executions in ${secs} s; ${done_line#* DONE   }; instrumented edges ${modules:-?}")
done
printf '%s\n' "fuzz summary:" "${summary[@]}"
