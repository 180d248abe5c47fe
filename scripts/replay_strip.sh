#!/usr/bin/env bash
# Regenerates docs/replay_strip.png (the capture's film strip, shown in the README) and
# docs/replay_grasp.png (its page at the grasp, 1280 x 800): runs the capture with the fmpy master
# only into target/replay-docs and copies them (docs/replay.md). Needs the FMUs and Chromium.
set -euo pipefail
cd "$(dirname "$0")/.."
if ! .venv/bin/python -c 'import fmpy, playwright' 2>/dev/null; then bash scripts/setup.sh; fi
out=target/replay-docs
FFS_REPLAY_STRIP=1 .venv/bin/python examples/capture_cosim.py --out "$out" --no-engine
cp "$out/replay_strip.png" docs/replay_strip.png
.venv/bin/python - "$out/replay.html" docs/replay_grasp.png <<'PY'
import sys

from ffs.capture import GRASP_TIME
from ffs.replay import browser

with browser.session() as b:
    page = browser.Page(b, sys.argv[1]).open(t=GRASP_TIME + 0.01)
    open(sys.argv[2], "wb").write(page.screenshot())
    assert not page.errors, page.errors
PY
echo "replay_strip: wrote docs/replay_strip.png and docs/replay_grasp.png"
