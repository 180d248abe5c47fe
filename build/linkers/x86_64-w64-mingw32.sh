#!/usr/bin/env bash
# Linker of the win64 FMU binary (set by fmu-build as CARGO_TARGET_<triple>_LINKER).
# rustc hands the MinGW linker a module-definition file (`*.def`) that exports every #[no_mangle]
# symbol of the crate graph, fmi-sys' `callback_log` included; GNU ld has no version scripts for PE
# and its --exclude-symbols only applies to automatic exports. So this keeps, in a copy of that
# file, the EXPORTS header and the fmi2* and fmi3* names only (the same rule as exports.map on
# Linux), then
# links with the mingw-w64 gcc. libgcc and winpthread are linked statically (-static-libgcc and
# the crt-static target feature set by fmu-build), so the DLL needs only system DLLs.
set -euo pipefail
# rustc passes the file as `-Wl,<dir>/list.def` (or, with other linker flavors, as a plain path).
args=()
for a in "$@"; do
  prefix=""; file="$a"
  if [[ "$a" == -Wl,* ]]; then prefix="-Wl,"; file="${a#-Wl,}"; fi
  if [[ "$file" == *.def && "$file" != *,* && -f "$file" ]]; then
    filtered="${file%.def}.fmi-only.def"
    # names may be quoted ("fmi2DoStep"); keep the EXPORTS / LIBRARY lines and fmi2*, fmi3* names
    awk '{ n = $1; gsub(/"/, "", n) } toupper(n) == "EXPORTS" || toupper(n) == "LIBRARY" || n ~ /^fmi[23]/' "$file" > "$filtered"
    for v in fmi2 fmi3; do
      if ! grep -q "^[[:space:]]*\"\{0,1\}$v" "$filtered"; then
        echo "win64 linker: no $v* export left in $file, which reads:" >&2; head -20 "$file" >&2; exit 1
      fi
    done
    args+=("$prefix$filtered")
  else
    args+=("$a")
  fi
done
exec x86_64-w64-mingw32-gcc -static-libgcc "${args[@]}"
