"""Rotations of scalar-first quaternions (w, x, y, z) and Euler 321 angles, vectorized."""

from __future__ import annotations

import numpy as np


def quat_to_matrix(q: np.ndarray) -> np.ndarray:
    """(N, 4) unit quaternions (w, x, y, z) -> (N, 3, 3) rotation matrices (normalized on input)."""
    q = np.asarray(q, float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    R = np.empty(q.shape[:-1] + (3, 3))
    R[..., 0, 0] = 1 - 2 * (y * y + z * z)
    R[..., 0, 1] = 2 * (x * y - w * z)
    R[..., 0, 2] = 2 * (x * z + w * y)
    R[..., 1, 0] = 2 * (x * y + w * z)
    R[..., 1, 1] = 1 - 2 * (x * x + z * z)
    R[..., 1, 2] = 2 * (y * z - w * x)
    R[..., 2, 0] = 2 * (x * z - w * y)
    R[..., 2, 1] = 2 * (y * z + w * x)
    R[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return R


def euler321(R: np.ndarray) -> np.ndarray:
    """Euler 321 (z-y-x) angles [psi, theta, phi] in rad of R = Rz(psi) Ry(theta) Rx(phi)."""
    psi = np.arctan2(R[..., 1, 0], R[..., 0, 0])
    theta = -np.arcsin(np.clip(R[..., 2, 0], -1.0, 1.0))
    phi = np.arctan2(R[..., 2, 1], R[..., 2, 2])
    return np.stack([psi, theta, phi], axis=-1)


def rotation_angle(R: np.ndarray) -> np.ndarray:
    """Angle (rad) of rotation matrices, robust near 0 (uses the skew part as well as the trace)."""
    skew = np.stack([R[..., 2, 1] - R[..., 1, 2], R[..., 0, 2] - R[..., 2, 0], R[..., 1, 0] - R[..., 0, 1]], axis=-1)
    s = 0.5 * np.linalg.norm(skew, axis=-1)
    c = 0.5 * (np.trace(R, axis1=-2, axis2=-1) - 1.0)
    return np.arctan2(s, c)


def error_rotation(q_current: np.ndarray, q_target: np.ndarray) -> np.ndarray:
    """R_c R_t^T: the rotation from the target to the current frame (docs/model.md §3: Δφ ≈ its rotation vector)."""
    Rc = quat_to_matrix(q_current)
    Rt = quat_to_matrix(q_target)
    return Rc @ np.swapaxes(Rt, -1, -2)


def deg(x):
    return np.degrees(x)


def rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(N, 3) vectors v turned by the (N, 4) quaternions q (w, x, y, z): R(q) v, e.g. base frame -> inertial."""
    return np.einsum("nij,nj->ni", quat_to_matrix(q), np.asarray(v, float))
