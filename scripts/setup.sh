#!/usr/bin/env bash
# Installs what the project needs on a fresh machine (idempotent; run as root or with sudo):
#  - libclang-dev (bindgen of fmi-sys), valgrind (C ABI memcheck), a C compiler
#  - chromium (Debian's): the replay's film strip and its browser tests drive it headless through
#    Playwright (requirements.txt), which cannot download a browser of its own here
#  - a Python venv in .venv with fmpy, pytest, numpy, matplotlib, dask, pyarrow from requirements.txt,
#    and the Python package of python/ (modules ffs and ffs_campaign, command ffs-campaign)
#  - the importers of the importer matrix: fmutool and ecospy (requirements-importers.txt, with
#    Debian's libtbb12 for ecospy), and with FFS_FMI_SIM=1 fmi-sim 0.7.0 (cargo install into
#    .tools/fmi-sim: 554 s of CPU time, 5-10 minutes on 2 idle cores)
set -euo pipefail
cd "$(dirname "$0")/.."

need_apt=()
for pkg in libclang-dev valgrind gcc python3-venv libtbb12 chromium; do
  dpkg -s "$pkg" >/dev/null 2>&1 || need_apt+=("$pkg")
done
if [ ${#need_apt[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${need_apt[@]}" || {
    # python3-venv is not needed where the Python already ships venv (pyenv builds do)
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq libclang-dev valgrind gcc libtbb12; }
  # the browser alone (a name other distributions spell chromium-browser): without it a replay
  # is written without its film strip, and the browser tests say why they skip
  dpkg -s chromium >/dev/null 2>&1 || DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq chromium \
    || echo "setup: chromium could not be installed: replays get no film strip, their browser tests skip" >&2
fi

if [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
fi
if ! .venv/bin/python -c 'import fmpy, pytest, numpy, matplotlib, distributed, pyarrow, playwright' 2>/dev/null \
   || ! cat requirements.txt requirements-importers.txt | cmp -s - .venv/.requirements.installed; then
  .venv/bin/python -m pip install -q --upgrade pip
  .venv/bin/python -m pip install -q -r requirements.txt -r requirements-importers.txt
  cat requirements.txt requirements-importers.txt > .venv/.requirements.installed
fi
# ecospy's bundled programs come without their run bit.
ecos_bin="$(.venv/bin/python -c 'import importlib.util as u; print(u.find_spec("ecospy").submodule_search_locations[0])')/binaries"
chmod +x "$ecos_bin/ecos" "$ecos_bin/proxyfmu"

# fmi-sim (rust-fmi) only on request: its cargo install compiles arrow and takes long.
if [ "${FFS_FMI_SIM:-0}" = 1 ] && [ ! -x .tools/fmi-sim/bin/fmi-sim ]; then
  cargo install --locked --root .tools/fmi-sim fmi-sim --version 0.7.0
fi
# the Python package (python/: ffs, ffs_campaign, console command .venv/bin/ffs-campaign), editable:
# no reinstall on edits
if ! .venv/bin/python -c 'import ffs.cosim, ffs_campaign' 2>/dev/null || [ ! -x .venv/bin/ffs-campaign ]; then
  .venv/bin/python -m pip install -q --no-deps -e python
fi
