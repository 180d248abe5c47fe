#!/usr/bin/env bash
# Linker of the linux-aarch64 FMU binary (set by fmu-build as CARGO_TARGET_AARCH64_UNKNOWN_LINUX_GNU_LINKER).
# build.rs asks for `-fuse-ld=lld` (the only linker that merges exports.map with rustc's own version
# script). A cross gcc looks for `ld.lld` only in its -B / program directories, never in PATH under
# that name, so this hands it a directory holding nothing but a link to the system ld.lld (Debian
# package lld).
set -euo pipefail
lld="$(command -v ld.lld)" || { echo "aarch64 linker: ld.lld not found (apt-get install lld)" >&2; exit 1; }
dir="${TMPDIR:-/tmp}/ffs-lld-$(id -u)"
mkdir -p "$dir"
[ "$(readlink "$dir/ld.lld" 2>/dev/null)" = "$lld" ] || ln -sfn "$lld" "$dir/ld.lld"
exec aarch64-linux-gnu-gcc -B "$dir/" "$@"
