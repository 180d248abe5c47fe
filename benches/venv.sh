#!/usr/bin/env bash
# The benchmarks' git-ignored venv .venv-bench (requirements.txt + benches/requirements.txt:
# MuJoCo, Pinocchio), made or refreshed when the requirements change. Sourced by compare.sh and
# sizes.sh after scripts/setup.sh.
stamp=.venv-bench/.requirements.installed
if [ ! -x .venv-bench/bin/python ] || ! cat requirements.txt benches/requirements.txt | cmp -s - "$stamp"; then
  python3 -m venv .venv-bench
  .venv-bench/bin/python -m pip install -q --upgrade pip
  .venv-bench/bin/python -m pip install -q -r requirements.txt -r benches/requirements.txt
  cat requirements.txt benches/requirements.txt > "$stamp"
fi
