#!/usr/bin/env bash
# The time of fmi2Instantiate and fmi2Reset from C (benches/compare/instantiate.c): the median
# of N instances of one model of one loaded library, and callgrind's instructions per call.
#
#   benches/instantiate.sh [--model NAME] [--n N] [--base OTHER.so] [--callgrind] [--fmi3]
#
# --fmi3 times fmi3InstantiateCoSimulation and fmi3Reset of the same library instead
# (benches/compare/instantiate3.c, fmpy's official fmi3 headers; the token from
# modelDescription/fmi3/).
#
# NAME is a model of modelDescription/ (default FreeFloatingServicer, the top-level one);
# N defaults to 200. With --base, OTHER.so (e.g. the release library of another tree) is timed in
# the same run, instance by instance alternately, and the ratio of the medians is printed. With
# --callgrind, the instructions of the first call after loading (the library's once-per-load
# work) and of each later call, for this tree (and OTHER.so), from two callgrind runs of 1 and
# 11 instances.
set -euo pipefail
cd "$(dirname "$0")/.."
model=FreeFloatingServicer n=200 base="" callgrind=0 fmi3=0
while [ $# -gt 0 ]; do
  case $1 in
    --model) model=$2; shift 2 ;;
    --n) n=$2; shift 2 ;;
    --base) base=$2; shift 2 ;;
    --callgrind) callgrind=1; shift ;;
    --fmi3) fmi3=1; shift ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
md=modelDescription/$model/modelDescription.xml
[ "$model" = FreeFloatingServicer ] && md=modelDescription/modelDescription.xml
guid=$(grep -o 'guid="[^"]*"' "$md" | head -1 | cut -d'"' -f2)
cargo build --release --lib -q
target=$(cargo metadata --format-version 1 --no-deps | python3 -c 'import json,sys; print(json.load(sys.stdin)["target_directory"])')
lib=$target/release/libfree_floating_servicer.so
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$lib" "$work/this.so"   # a copy: another tree's library may have the same file name
if [ $fmi3 = 1 ]; then
  md3=modelDescription/fmi3/$model/modelDescription.xml
  [ "$model" = FreeFloatingServicer ] && md3=modelDescription/fmi3/modelDescription.xml
  token=$(grep -o 'instantiationToken="[^"]*"' "$md3" | head -1 | cut -d'"' -f2)
  headers=$(.venv/bin/python -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')
  gcc -O2 -g -I "$headers" -o "$work/instantiate3" benches/compare/instantiate3.c -ldl
  echo "$model ($token), FMI 3.0, $n instances"
  "$work/instantiate3" "$work/this.so" "$token" "$PWD/resources/" "$n"
  exit 0
fi
gcc -O2 -g -o "$work/instantiate" benches/compare/instantiate.c -ldl
uri="file://$PWD/resources"
libs=("$work/this.so")
if [ -n "$base" ]; then cp "$base" "$work/base.so"; libs+=("$work/base.so"); fi
echo "$model ($guid), $n instances"
if [ ${#libs[@]} -eq 2 ]; then
  "$work/instantiate" "${libs[0]}" "$guid" "$uri" "$n" "${libs[1]}"
else
  "$work/instantiate" "${libs[0]}" "$guid" "$uri" "$n"
fi
if [ $callgrind = 1 ]; then
  for l in "${libs[@]}"; do
    for k in 1 11; do
      valgrind --tool=callgrind --callgrind-out-file="$work/cg.$k" "$work/instantiate" "$l" "$guid" "$uri" $k >/dev/null 2>&1
    done
    ir() { callgrind_annotate --inclusive=yes "$work/cg.$1" | awk -v f="$2" '$0 ~ ":" f " "  && !done {gsub(",", "", $1); print $1; done = 1}'; }
    i1=$(ir 1 fmi2Instantiate) i11=$(ir 11 fmi2Instantiate) r1=$(ir 1 fmi2Reset) r11=$(ir 11 fmi2Reset)
    echo "$(basename "$l"): instructions (callgrind): fmi2Instantiate first $i1, then $(( (i11 - i1) / 10 )) each; fmi2Reset first $r1, then $(( (r11 - r1) / 10 )) each"
  done
fi
