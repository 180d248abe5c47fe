#!/usr/bin/env python3
"""Independent reference for the FMU boundary: the default robot (resources/servicer.urdf, rigid
joints, free-floating base at rest, q0 of docs/model.md) driven by joint torques that a master
holds over each communication step, integrated with Pinocchio.

The torques are tau_i(t_c) = A_i sin(2 pi f_i t_c + phi_i), evaluated at each communication
point t_c and held over [t_c, t_c + H) -- exactly what FMI 2.0 Co-Simulation means by "the values
set before fmi2DoStep(t_c, H) are the inputs at t_c". Cases H = 1 ms and H = 10 ms. Each case
also gets a "late" variant, where the first control period (1 ms) of every communication step
still gets the previous step's value (zero at the start): the old one-period delay of the FMU.
The test shows that it tells the two apart.

Integration: classical RK4 in the project's coordinates (docs/model.md §2: x = (c, quaternion
wxyz, q), nu = [v_c; omega (world); qdot]) with step 1e-4 s and the base quaternion
re-normalized after each step, the forward dynamics from pin.aba converted to those coordinates
(the conversion is the one verified by generate_pinocchio_reference.py).

Usage:  python generate_held_torque_reference.py   (requirements.txt of this folder)
"""

import json
import os

import numpy as np
import pinocchio as pin
from quaternion import quat_mul, quat_to_R, rk4_step

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
URDF = os.path.join(REPO, "resources", "servicer.urdf")
OUT = os.path.join(HERE, "held_torque_reference.json")

Q0 = np.array([0.0, 0.6, 0.0, -1.2, 0.0, 0.6, 0.0])
AMPLITUDE = np.array([4.0, 4.0, 2.5, 2.5, 1.0, 0.6, 0.4])  # N.m
FREQUENCY = np.array([0.7, 1.1, 1.7, 0.9, 2.3, 1.3, 3.1])  # Hz
PHASE = np.array([0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0])  # rad
DT = 1e-4  # s, RK4 step (divides every communication step)
CONTROL_PERIOD = 1e-3  # s, the FMU's default controlPeriod
HORIZON = 2.0  # s
RECORD_EVERY = 0.1  # s

model = pin.buildModelFromUrdf(URDF, pin.JointModelFreeFlyer())
data = model.createData()
model.gravity = pin.Motion(np.zeros(3), np.zeros(3))


def tau_command(t):
    return AMPLITUDE * np.sin(2 * np.pi * FREQUENCY * t + PHASE)


def nu_dot(c, qw, q, nu, tau):
    """Forward dynamics in our coordinates from pin.aba (P = blockdiag(R^T, R^T, I7))."""
    R = quat_to_R(qw)
    P = np.eye(13)
    P[0:3, 0:3] = R.T
    P[3:6, 3:6] = R.T
    w, x, y, z = qw / np.linalg.norm(qw)
    qp = np.concatenate([c, [x, y, z, w], q])
    vp = P @ nu
    ap = pin.aba(model, data, qp, vp, np.concatenate([np.zeros(6), tau]))
    corr = np.zeros(13)
    corr[0:3] = -np.cross(vp[3:6], vp[0:3])  # a_pin = P nu_dot + corr
    return P.T @ (ap - corr)


def rhs(x, tau):
    c, qw, q, nu = x[0:3], x[3:7], x[7:14], x[14:27]
    nd = nu_dot(c, qw, q, nu, tau)
    qwd = 0.5 * quat_mul(np.concatenate([[0.0], nu[3:6]]), qw)
    return np.concatenate([nu[0:3], qwd, nu[6:13], nd])


def run(H, late):
    """RK4 with tau held per communication step of H seconds; records every RECORD_EVERY."""
    x = np.concatenate([np.zeros(3), [1.0, 0.0, 0.0, 0.0], Q0, np.zeros(13)])
    n_sub = round(H / DT)
    n_period = round(CONTROL_PERIOD / DT)
    n_comm = round(HORIZON / H)
    rec_every = round(RECORD_EVERY / H)
    records = []
    for k in range(n_comm):
        t_c = k * H
        for j in range(n_sub):
            # late: the first control period of each step still holds the previous step's value
            if late and j < n_period:
                tau = tau_command(t_c - H) if k > 0 else np.zeros(7)
            else:
                tau = tau_command(t_c)
            x = rk4_step(rhs, x, tau, DT)
        if (k + 1) % rec_every == 0:
            records.append({
                "time": (k + 1) * H,
                "q": x[7:14].tolist(),
                "qd": x[20:27].tolist(),
                "base_position": x[0:3].tolist(),
                "base_orientation_wxyz": x[3:7].tolist(),
            })
    return records


def main():
    out = {
        "generator": "tests/reference/generate_held_torque_reference.py",
        "pinocchio_version": pin.__version__,
        "urdf": "resources/servicer.urdf",
        "q0": Q0.tolist(),
        "tau_command": {"amplitude": AMPLITUDE.tolist(), "frequency_hz": FREQUENCY.tolist(), "phase": PHASE.tolist()},
        "rk4_step": DT,
        "horizon": HORIZON,
        "cases": {},
    }
    for H in (1e-3, 1e-2):
        key = f"{H:g}"
        on_time, late = run(H, False), run(H, True)
        gap = max(abs(a - b) for r, s in zip(on_time, late) for a, b in zip(r["q"], s["q"]))
        qd_max = max(abs(v) for r in on_time for v in r["qd"])
        print(f"H = {key} s: max |qd| = {qd_max:.3f} rad/s, max |q_on_time - q_late| = {gap:.3e} rad")
        assert gap > 1e-5, "the late variant must differ clearly from the on-time one"
        out["cases"][key] = {"communication_step": H, "on_time": on_time, "late": late}
    with open(OUT, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print("wrote", os.path.relpath(OUT, REPO))


if __name__ == "__main__":
    main()
