#!/usr/bin/env bash
# Installs the cross toolchains of the three-platform FMU (docs/platforms.md), all from Debian
# packages (idempotent; run as root or with sudo). The default `bash scripts/setup.sh` does not
# call this: only `fmu-build --platforms ...` and `FFS_PLATFORMS=1 bash scripts/test.sh` need it.
#  - rustc-web / cargo-web (a second Rust toolchain in /usr/bin, used only for the cross builds;
#    the rustup toolchain stays the default), its std for arm64 (libstd-rust-web-dev:arm64, with
#    dpkg's arm64 architecture) and its source (rust-web-src, for -Zbuild-std on Windows)
#  - linux-aarch64: gcc-aarch64-linux-gnu, libc6-dev-arm64-cross, lld, qemu-user (qemu-aarch64)
#  - win64: gcc-mingw-w64-x86-64 (linker, C harness), wine64 (Wine 8.0) to run the DLL
set -euo pipefail
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"

pkgs=(rustc-web cargo-web rust-web-src libstd-rust-web-dev:arm64
      gcc-aarch64-linux-gnu libc6-dev-arm64-cross lld qemu-user
      gcc-mingw-w64-x86-64 wine64 libclang-dev gcc binutils)
need=()
if ! dpkg --print-foreign-architectures | grep -qx arm64; then
  $SUDO dpkg --add-architecture arm64
  need=("${pkgs[@]}")
else
  for p in "${pkgs[@]}"; do
    dpkg -s "$p" >/dev/null 2>&1 || need+=("$p")
  done
fi
if [ ${#need[@]} -gt 0 ]; then
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${need[@]}"
fi
