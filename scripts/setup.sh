#!/usr/bin/env bash
# Installs what the project needs on a fresh machine (idempotent; run as root or with sudo):
#  - libclang-dev (bindgen of fmi-sys), valgrind (C ABI memcheck), a C compiler
#  - a Python venv in .venv with fmpy, pytest, numpy, matplotlib, dask, pyarrow from requirements.txt,
#    and the campaign runner of campaign/ (ffs-campaign)
set -euo pipefail
cd "$(dirname "$0")/.."

need_apt=()
for pkg in libclang-dev valgrind gcc python3-venv; do
  dpkg -s "$pkg" >/dev/null 2>&1 || need_apt+=("$pkg")
done
if [ ${#need_apt[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${need_apt[@]}" || {
    # python3-venv is not needed where the Python already ships venv (pyenv builds do)
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq libclang-dev valgrind gcc; }
fi

if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
if ! .venv/bin/python -c 'import fmpy, pytest, numpy, matplotlib, distributed, pyarrow' 2>/dev/null \
   || ! cmp -s requirements.txt .venv/.requirements.installed; then
  .venv/bin/python -m pip install -q --upgrade pip
  .venv/bin/python -m pip install -q -r requirements.txt
  cp requirements.txt .venv/.requirements.installed
fi
# the campaign runner (campaign/, console command .venv/bin/ffs-campaign), editable: no reinstall on edits
if ! .venv/bin/python -c 'import ffs_campaign' 2>/dev/null || [ ! -x .venv/bin/ffs-campaign ]; then
  .venv/bin/python -m pip install -q --no-deps -e campaign
fi
