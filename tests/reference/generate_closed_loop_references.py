#!/usr/bin/env python3
"""Pinocchio's closed loop of arms built into FMUs (tests/python/test_arms.py).

For each arm of tests/reference/arms/ (a satellite base whose COM is the root link origin, so
that Pinocchio's free-flyer frame is our base frame: generate_arm_references.py), integrates
the flexible-joint servicer under held motor torques, as the FMU does with controller 0 and
integrator 1 (classical RK4, 1 ms, quaternion re-normalized after each step, docs/model.md §3):

    state  [c, quaternion w,x,y,z, q, theta, nu, theta_dot], nu = [v_com; omega; qd] inertial
    tau_J  = K (theta - q) + D (theta_dot - qd)
    nu_dot = Pinocchio's aba with tau_J at the joints, converted to our coordinates
    theta_ddot = (tau_m - tau_J) / B

and writes tests/reference/arms/closed_loop.json: the parameters and the joint angles every
10 ms over 2 s.

    /tmp/venv-pin/bin/python tests/reference/generate_closed_loop_references.py
"""

import json
import os

import numpy as np
import pinocchio as pin
from quaternion import to_pinocchio

HERE = os.path.dirname(os.path.abspath(__file__))
ARMS = os.path.join(HERE, "arms")
H = 1e-3
STEPS = 2000
EVERY = 10

# name: q0, and the signs of the held motor torques. The joint parameters are set per joint from
# the arm's inertia H_m,ii at q0 on a fixed base (the rule of docs/arms.md, written out here so
# that the reference does not depend on fmu-build): B = max(H_ii, 0.1 kg m^2, or 0.625 kg for a
# prismatic joint), K and D a 30 Hz, 10 % joint mode; the torque moves each joint by about
# 0.5 rad (0.5 m) in 2 s.
CASES = {
    "ur5": dict(q0=[0.0, -2.0, 1.8, -1.4, -1.57, 0.0], signs=[1, -1, 1, 1, -1, 1]),
    "xarm7": dict(q0=[0.0, -0.5, 0.0, 1.0, 0.0, 1.2, 0.0], signs=[1, -1, 1, 1, 1, -1, 1]),
    "panda": dict(q0=[0.0, -0.6, 0.0, -2.2, 0.0, 1.6, 0.8], signs=[-1, 1, 1, -1, 1, 1, -1]),
    # The rail (prismatic, m and N) carrying the UR5.
    "rail_ur5": dict(q0=[0.0, 0.0, -2.0, 1.8, -1.4, -1.57, 0.0], signs=[1, 1, -1, 1, 1, -1, 1]),
    "iiwa": dict(q0=[0.0, 0.6, 0.0, -1.2, 0.0, 0.6, 0.0], signs=[1, -1, 1, 1, -1, 1, -1]),
}


def joint_parameters(model, q0):
    fixed = pin.buildModelFromXML(open(model).read())
    hii = np.diag(pin.crba(fixed, fixed.createData(), np.array(q0, float)))
    w = 2 * np.pi * 30.0
    prismatic = np.array(["P" in fixed.joints[i + 1].shortname() for i in range(fixed.nv)])
    B = np.maximum(hii, np.where(prismatic, 0.625, 0.1))
    series = B * hii / (B + hii)
    return dict(K=(series * w * w).tolist(), D=(0.2 * series * w).tolist(), B=B.tolist(),
                tau=(0.25 * (B + hii)).tolist())


def simulate(name, c):
    path = os.path.join(ARMS, f"{name}.urdf")
    text = open(path).read()
    c = dict(c, **joint_parameters(path, c["q0"]))
    c["tau"] = [s * t for s, t in zip(c.pop("signs"), c["tau"])]
    model = pin.buildModelFromXML(text, pin.JointModelFreeFlyer())
    data = model.createData()
    n = model.nv - 6
    K, D, B, tau_m = (np.array(c[k], float) for k in ("K", "D", "B", "tau"))
    assert len(K) == n

    def split(x):
        return x[0:3], x[3:7], x[7:7 + n], x[7 + n:7 + 2 * n], x[7 + 2 * n:13 + 3 * n], x[13 + 3 * n:]

    def derivative(x):
        cc, quat, q, th, nu, thd = split(x)
        qp, vp, P, corr = to_pinocchio(cc, quat / np.linalg.norm(quat), q, nu)
        tau_j = K * (th - q) + D * (thd - nu[6:])
        ap = pin.aba(model, data, qp, vp, np.concatenate([np.zeros(6), tau_j]))
        nu_dot = P.T @ (ap - corr)
        om = nu[3:6]
        # 1/2 [0; omega] (x) quat, with the stored quaternion (as the plant does)
        a0, av = quat[0], quat[1:]
        dquat = 0.5 * np.concatenate([[-om @ av], a0 * om + np.cross(om, av)])
        return np.concatenate([nu[0:3], dquat, nu[6:], thd, nu_dot, (tau_m - tau_j) / B])

    q0 = np.array(c["q0"], float)
    x = np.concatenate([np.zeros(3), [1, 0, 0, 0], q0, q0, np.zeros(6 + n), np.zeros(n)])
    out = [x[7:7 + n].tolist()]
    for k in range(1, STEPS + 1):
        k1 = derivative(x)
        k2 = derivative(x + 0.5 * H * k1)
        k3 = derivative(x + 0.5 * H * k2)
        k4 = derivative(x + H * k3)
        x = x + H / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        x[3:7] /= np.linalg.norm(x[3:7])
        if k % EVERY == 0:
            out.append(x[7:7 + n].tolist())
    travel = np.max(np.abs(np.array(out[-1]) - q0))
    print(f"{name}: {n} joints, largest joint travel over 2 s {travel:.3f} rad")
    return dict(c, step=H, every=EVERY, q=out)


def main():
    result = {name: simulate(name, c) for name, c in CASES.items()}
    with open(os.path.join(ARMS, "closed_loop.json"), "w") as f:
        json.dump(dict(generator="generate_closed_loop_references.py", pinocchio=pin.__version__, arms=result), f)


if __name__ == "__main__":
    main()
