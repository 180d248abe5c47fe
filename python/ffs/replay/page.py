"""The replay page: one HTML file that holds the viewer library, the viewer, the robot and the
samples (base64 of little-endian float64 and float32 arrays), with a Content-Security-Policy
that allows no request at all: it opens from file:// with the network off."""

from __future__ import annotations

import base64
import html
import json
import pathlib

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
THREE = HERE / "vendor" / "three.min.js"
VIEWER = HERE / "viewer.js"

STYLE = """
html, body { margin: 0; height: 100%; overflow: hidden; background: #0d1424; color: #e8edf5;
  font: 13px/1.35 system-ui, sans-serif; }
#view { display: block; width: 100vw; height: 100vh; }
#panel { position: absolute; top: 8px; left: 10px; right: 10px; pointer-events: none; }
#panel h1 { font-size: 15px; margin: 0 0 2px; font-weight: 600; }
#readout { font-variant-numeric: tabular-nums; white-space: pre; }
#legend { opacity: 0.75; font-size: 12px; }
#bar { position: absolute; left: 0; right: 0; bottom: 0; padding: 6px 10px; display: flex; gap: 10px;
  align-items: center; background: rgba(8, 12, 22, 0.78); }
#slider { flex: 1; }
button, select { font: inherit; }
"""

BODY = """<canvas id="view"></canvas>
<div id="panel"><h1>{title}</h1><div id="readout"></div><div id="legend">{legend}</div></div>
<div id="bar">
  <button id="play">▶ play</button>
  <input id="slider" type="range" min="0" max="0" step="1" value="0">
  <label>speed <select id="speed">
    <option value="0.25">¼×</option><option value="0.5">½×</option><option value="1" selected>1×</option>
    <option value="2">2×</option><option value="4">4×</option><option value="8">8×</option></select></label>
  <label><input id="follow" type="checkbox" checked> follow</label>
  <label><input id="trail" type="checkbox" checked> trail</label>
  <label><input id="vectors" type="checkbox" checked> vectors</label>
  <button id="reset">reset view</button>
</div>"""

CSP = "default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:"


def b64(a: np.ndarray, dtype: str) -> str:
    return base64.b64encode(np.ascontiguousarray(a, dtype="<f8" if dtype == "f64" else "<f4").tobytes()).decode()


def _script(text: str) -> str:
    if "</script" in text.lower():
        raise ValueError("a script of the page holds '</script'")
    return text


def render(title: str, data: dict, legend: str) -> str:
    """The page's HTML. `data` is what the viewer reads (JSON-able: see ffs.replay.write)."""
    payload = json.dumps(data, separators=(",", ":"), allow_nan=False).replace("</", "<\\/")
    return "".join([
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">",
        f"<meta http-equiv=\"Content-Security-Policy\" content=\"{CSP}\">",
        f"<title>{html.escape(title)}</title><style>{STYLE}</style></head><body>\n",
        BODY.format(title=html.escape(title), legend=legend),
        f"\n<script type=\"application/json\" id=\"replay-data\">{payload}</script>\n",
        f"<script>{_script(THREE.read_text())}</script>\n",
        f"<script>{_script(VIEWER.read_text())}</script>\n</body></html>\n",
    ])
