"""Mesh files as triangles: STL (binary and ASCII) and Wavefront OBJ (positions and faces; a
polygon is fanned). Each reader returns a (T, 3, 3) float32 array of vertex positions in the
file's units and raises ValueError on a file it cannot read; COLLADA (.dae) is not read."""

from __future__ import annotations

import struct

import numpy as np

MAX_TRIANGLES = 2_000_000


def read(raw: bytes, name: str) -> np.ndarray:
    ext = name.rsplit(".", 1)[-1].lower()
    if ext == "stl":
        return read_stl(raw)
    if ext == "obj":
        return read_obj(raw)
    raise ValueError(f".{ext} is not read (STL and OBJ are)")


def read_stl(raw: bytes) -> np.ndarray:
    if len(raw) >= 84:
        (n,) = struct.unpack_from("<I", raw, 80)
        if n <= MAX_TRIANGLES and len(raw) == 84 + 50 * n:
            rec = np.frombuffer(raw, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]), count=n, offset=84)
            return _finite(np.array(rec["v"], dtype=np.float32))
    text = raw.decode("ascii", errors="replace")
    if not text.lstrip().startswith("solid"):
        raise ValueError("neither a binary STL (size does not match its triangle count) nor an ASCII one")
    verts = [line.split()[1:4] for line in text.splitlines() if line.strip().startswith("vertex")]
    if len(verts) % 3 or len(verts) // 3 > MAX_TRIANGLES:
        raise ValueError("an ASCII STL whose vertices are not whole triangles, or too many of them")
    try:
        return _finite(np.array(verts, dtype=np.float32).reshape(-1, 3, 3))
    except ValueError as e:
        raise ValueError(f"an ASCII STL with a vertex that is not three numbers ({e})") from None


def read_obj(raw: bytes) -> np.ndarray:
    vs, faces = [], []
    for line in raw.decode("utf-8", errors="replace").splitlines():
        parts = line.split()
        if not parts:
            continue
        if parts[0] == "v" and len(parts) >= 4:
            vs.append([float(x) for x in parts[1:4]])
        elif parts[0] == "f" and len(parts) >= 4:
            idx = []
            for p in parts[1:]:
                i = int(p.split("/")[0])
                idx.append(i - 1 if i > 0 else len(vs) + i)
            faces.extend([idx[0], idx[k], idx[k + 1]] for k in range(1, len(idx) - 1))
            if len(faces) > MAX_TRIANGLES:
                raise ValueError(f"an OBJ of more than {MAX_TRIANGLES} triangles")
    if not faces:
        raise ValueError("an OBJ without faces")
    v, f = np.array(vs, dtype=np.float32), np.array(faces)
    if f.min() < 0 or f.max() >= len(v):
        raise ValueError("an OBJ face names a vertex it does not have")
    return _finite(v[f])


def _finite(t: np.ndarray) -> np.ndarray:
    if not np.isfinite(t).all():
        raise ValueError("a vertex that is not finite")
    return t


def write_stl(path, triangles: np.ndarray, name: str = "mesh"):
    """A binary STL of (T, 3, 3) triangles (normals from the winding)."""
    t = np.asarray(triangles, dtype=np.float32)
    n = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)
    rec = np.zeros(len(t), dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]))
    rec["n"], rec["v"] = n, t
    with open(path, "wb") as f:
        f.write(name.encode()[:80].ljust(80, b" "))
        f.write(struct.pack("<I", len(t)))
        f.write(rec.tobytes())
