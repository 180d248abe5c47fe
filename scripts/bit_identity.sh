#!/usr/bin/env bash
# Every output bit of the four FMUs, after every step, against those of a git revision
# (docs/bit_identity.md):
#
#     bash scripts/bit_identity.sh [REV] [--diffs N] [--only SCENARIO ...] [--list] [--strict] [--common]
#
# REV defaults to 5e49c6c, against which every bit must hold (--strict; docs/bit_identity.md:
# against bec9f80, the tree before the restructuring, pass --common). Builds REV's FMUs in a git
# worktree kept at target/bit-identity-src (checked out to REV on every run) with its own target
# directory target/bit-identity-base, both reused so that a second run only rebuilds what
# changed; builds this tree's FMUs (`cargo run --release -p fmu-build`, uncommitted changes
# included); then runs scripts/bit_identity/ (the Python package: scenarios, runner, compare)
# on the two sets. Exits non-zero on any difference. The remaining arguments go to it.
set -euo pipefail
cd "$(dirname "$0")/.."
rev=5e49c6c
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then rev=$1; shift; fi
sha=$(git rev-parse --verify --quiet "$rev^{commit}") || { echo "bit_identity: unknown revision $rev" >&2; exit 2; }

if ! .venv/bin/python -c 'import fmpy, numpy' 2>/dev/null; then bash scripts/setup.sh; fi
if [ "${1:-}" = --list ]; then exec .venv/bin/python scripts/bit_identity . . --list; fi

repo=$(pwd -P)
src=$repo/target/bit-identity-src
base_target=$repo/target/bit-identity-base
cur_target=${CARGO_TARGET_DIR:-target}
case $cur_target in /*) ;; *) cur_target=$repo/$cur_target ;; esac
mkdir -p "$repo/target"

now() { date +%s.%N; }
t0=$(now)
git worktree prune
if [ -d "$src" ] && [ "$(git -C "$src" rev-parse --show-toplevel 2>/dev/null)" = "$src" ]; then
  # the kept worktree: same path every run, so cargo's fingerprints stay valid
  git -C "$src" checkout -q --force --detach "$sha"
  git -C "$src" clean -fdq
else
  rm -rf "$src"
  git worktree add -q --force --detach "$src" "$sha"
fi
echo "bit_identity: building $rev ($(git -C "$src" log -1 --format='%h %s' | cut -c1-60)) in target/bit-identity-src" >&2
# `cargo run -p fmu-build` builds the library twice over: once for the fmu-build binary (LTO
# bitcode) and once, from inside the binary, as the FMU's cdylib; each invalidates the other, so
# every `cargo run` recompiles the crate. When REV's fmu-build binary is already there (stamp),
# run it directly: only its inner `cargo build --lib` runs, a no-op when nothing changed.
stamp=$base_target/bit-identity.rev
if [ -x "$base_target/release/fmu-build" ] && [ "$(cat "$stamp" 2>/dev/null)" = "$sha" ]; then
  (cd "$src" && CARGO_TARGET_DIR="$base_target" "$base_target/release/fmu-build")
else
  rm -f "$stamp"
  (cd "$src" && env -u CARGO_TARGET_DIR CARGO_TARGET_DIR="$base_target" cargo run -q --release -p fmu-build)
  echo "$sha" > "$stamp"
fi
t1=$(now)
echo "bit_identity: building this tree ($(git log -1 --format=%h)$(git diff --quiet HEAD -- . && echo '' || echo ', with uncommitted changes'))" >&2
cargo run -q --release -p fmu-build
t2=$(now)
rc=0
.venv/bin/python scripts/bit_identity "$base_target/fmu" "$cur_target/fmu" "$@" || rc=$?
t3=$(now)
awk -v a="$t0" -v b="$t1" -v c="$t2" -v d="$t3" -v r="$rev" 'BEGIN {
  printf "timings: base build (%s) %.1f s, current build %.1f s, scenarios %.1f s\n", r, b - a, c - b, d - c }'
exit "$rc"
