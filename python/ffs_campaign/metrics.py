"""A metric of one case (worker side): its signal from the recorded outputs (a variable, a norm,
the norm of a difference, the angle between two quaternions), reduced over its time window."""

from __future__ import annotations

import math

import numpy as np

from .common import WINDOW_EPS


def signal(kind: str, refs, traces) -> np.ndarray:
    def cols(operand):
        out = []
        for inst, var in operand:
            names, arr = traces[inst]
            out.append(arr[:, names.index(var)])
        return np.stack(out, axis=1)

    if kind == "scalar":
        return cols(refs[0])[:, 0]
    if kind == "norm":
        return np.linalg.norm(cols(refs[0]), axis=1)
    if kind == "norm-diff":
        return np.linalg.norm(cols(refs[0]) - cols(refs[1]), axis=1)
    if kind == "angle":  # rotation angle of q1⁻¹ ⊗ q2 (scalar-first), hemisphere-safe, accurate near 0
        q1, q2 = cols(refs[0]), cols(refs[1])
        q1 = q1 / np.linalg.norm(q1, axis=1, keepdims=True)
        q2 = q2 / np.linalg.norm(q2, axis=1, keepdims=True)
        w1, v1, w2, v2 = q1[:, :1], q1[:, 1:], q2[:, :1], q2[:, 1:]
        w = (w1 * w2 + np.sum(v1 * v2, axis=1, keepdims=True))[:, 0]
        v = w1 * v2 - w2 * v1 - np.cross(v1, v2)
        return 2.0 * np.arctan2(np.linalg.norm(v, axis=1), np.abs(w))
    raise ValueError(kind)


def reduce(m: dict, times: np.ndarray, x: np.ndarray) -> float:
    sel = (times >= m["t0"] - WINDOW_EPS) & (times <= m["t1"] + WINDOW_EPS)
    t, x = times[sel], x[sel]
    if len(x) == 0:
        return math.nan
    r = m["reduce"]
    if r == "max":
        v = np.max(x)
    elif r == "min":
        v = np.min(x)
    elif r == "max-abs":
        v = np.max(np.abs(x))
    elif r == "final":
        v = x[-1]
    elif r == "mean":
        v = np.mean(x)
    elif r == "rms":
        v = np.sqrt(np.mean(x * x))
    elif r == "crossing":
        d = x - m["threshold"]
        up = (d[:-1] < 0) & (d[1:] >= 0)
        down = (d[:-1] > 0) & (d[1:] <= 0)
        hit = {"up": up, "down": down, "any": up | down}[m["direction"]]
        ks = np.nonzero(hit)[0]
        if len(ks) == 0:
            return math.nan  # never crossed inside the window
        k = ks[0] if m["occurrence"] == "first" else ks[-1]
        frac = (m["threshold"] - x[k]) / (x[k + 1] - x[k]) if x[k + 1] != x[k] else 1.0
        return float((t[k] + frac * (t[k + 1] - t[k])))  # time: not scaled
    else:
        raise ValueError(r)
    return float(v) * m["scale"]
