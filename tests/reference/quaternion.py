"""Quaternion algebra (scalar first, w x y z) and the conversion of our coordinates to
Pinocchio's, shared by the reference-data generators of this folder (imported as `quaternion`
when a generator runs as a script from here)."""

import numpy as np


def quat_to_R(qw):
    w, x, y, z = qw / np.linalg.norm(qw)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def quat_mul(a, b):  # wxyz Hamilton product
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return np.array([
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ])


def to_pinocchio(c, qw, q, nu):
    """Our state in Pinocchio's free-flyer coordinates (README.md): base COM c, unit attitude qw
    (w x y z), joints q and nu = [v_com; omega; qd] (inertial) become the configuration
    [c; x y z w; q] and the velocity P nu, P = diag(Rᵀ, Rᵀ, 1). Also returns P and the term
    corr with which accelerations convert back: nu_dot = Pᵀ (a_pinocchio − corr)."""
    n = len(q)
    R = quat_to_R(qw)
    P = np.eye(6 + n)
    P[0:3, 0:3] = R.T
    P[3:6, 3:6] = R.T
    w, x, y, z = qw
    qp = np.concatenate([c, [x, y, z, w], q])
    vp = P @ nu
    corr = np.zeros(6 + n)
    corr[0:3] = -np.cross(vp[3:6], vp[0:3])
    return qp, vp, P, corr


def rk4_step(rhs, x, u, dt):
    """One classical RK4 step of x' = rhs(x, u) with u held, for x = (c, quaternion w x y z, ...):
    the base quaternion x[3:7] is re-normalized after the step, as the plant does."""
    k1 = rhs(x, u)
    k2 = rhs(x + 0.5 * dt * k1, u)
    k3 = rhs(x + 0.5 * dt * k2, u)
    k4 = rhs(x + dt * k3, u)
    x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    x[3:7] /= np.linalg.norm(x[3:7])
    return x
