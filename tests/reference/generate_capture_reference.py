#!/usr/bin/env python3
"""Independent reference for the grasp (docs/model.md section 9): the default robot
(resources/servicer.urdf on its free-floating base) with a payload fixed to its flange, from
Pinocchio. The payload is appended with Pinocchio's own appendBodyToJoint at the flange frame's
placement, so the combined model is Pinocchio's, not ours.

- samples: random states; for each, the combined model's mass matrix (CRBA) and forward dynamics
  (ABA) in our coordinates, and the impact of grasping the payload moving with a random twist:
  the velocities after it, solved from the constrained momentum balance with Pinocchio's
  matrices, H_c v+ = H_s v- + J^T h_t (J the last joint's Jacobian in the WORLD frame, h_t the
  payload's spatial momentum at the world origin), in Pinocchio's free-flyer velocity, then
  converted to ours. The kinetic energies before and after.
- closed_loop: the grasp at t = 0 of the payload moving with TWIST, the robot at rest at q0 with
  rigid joints, then joint torques tau_i(t_c) = A_i sin(2 pi f_i t_c + phi_i) held over each
  1 ms communication step, integrated for 2 s with RK4 at 1e-4 s on the combined model.

Usage:  python generate_capture_reference.py   (requirements.txt of this folder)
"""

import json
import os

import numpy as np
import pinocchio as pin
from quaternion import quat_mul, rk4_step, to_pinocchio

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
URDF = os.path.join(REPO, "resources", "servicer.urdf")
OUT = os.path.join(HERE, "capture_reference.json")

SEED = 20261222
N_SAMPLES = 8
# A general payload (off-diagonal inertia, centre of mass off every axis of the flange frame).
PAYLOAD = {"mass": 30.0, "com": [0.5, 0.05, -0.2], "inertia": [1.2, 1.5, 0.9, 0.05, -0.03, 0.02]}
Q0 = np.array([0.0, 0.6, 0.0, -1.2, 0.0, 0.6, 0.0])
# The target's grasp frame twist at the grasp: [velocity of the grasp point; angular velocity].
TWIST = np.array([0.01, -0.02, 0.005, 0.02, 0.035, -0.03])
AMPLITUDE = np.array([4.0, 4.0, 2.5, 2.5, 1.0, 0.6, 0.4])  # N.m
FREQUENCY = np.array([0.7, 1.1, 1.7, 0.9, 2.3, 1.3, 3.1])  # Hz
PHASE = np.array([0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0])  # rad
DT = 1e-4  # s, RK4 step
COMMUNICATION_STEP = 1e-3  # s
HORIZON = 2.0  # s
RECORD_EVERY = 0.1  # s


def inertia_matrix(m):
    ixx, iyy, izz, ixy, ixz, iyz = m
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


free = pin.buildModelFromUrdf(URDF, pin.JointModelFreeFlyer())
free.gravity = pin.Motion(np.zeros(3), np.zeros(3))
FLANGE = free.getFrameId("flange")
LAST = free.getJointId("joint7")
frame = free.frames[FLANGE]
assert frame.parentJoint == LAST, "the flange is fixed to the last joint"
PAYLOAD_INERTIA = pin.Inertia(PAYLOAD["mass"], np.array(PAYLOAD["com"]), inertia_matrix(PAYLOAD["inertia"]))
combined = free.copy()
combined.appendBodyToJoint(LAST, PAYLOAD_INERTIA, frame.placement)
free_data, combined_data = free.createData(), combined.createData()


def symmetric(m):
    return np.triu(m) + np.triu(m, 1).T


def impact(c, qw, q, nu, twist):
    """nu+ (ours) from Pinocchio's matrices, and the kinetic energies before and after."""
    qp, vp, P, _ = to_pinocchio(c, qw, q, nu)
    h_s = symmetric(pin.crba(free, free_data, qp))
    h_c = symmetric(pin.crba(combined, combined_data, qp))
    pin.computeJointJacobians(free, free_data, qp)
    pin.updateFramePlacements(free, free_data)
    jac = pin.getJointJacobian(free, free_data, LAST, pin.WORLD)
    flange = free_data.oMf[FLANGE]
    payload_world = flange.act(PAYLOAD_INERTIA)
    v_g, w = twist[:3], twist[3:]
    target = pin.Motion(v_g - np.cross(w, flange.translation), w)  # at the world origin
    h_t = (payload_world * target).vector
    vp_plus = np.linalg.solve(h_c, h_s @ vp + jac.T @ h_t)
    before = pin.computeKineticEnergy(free, free_data, qp, vp) + 0.5 * target.vector @ h_t
    after = pin.computeKineticEnergy(combined, combined_data, qp, vp_plus)
    return P.T @ vp_plus, before, after


def forward_dynamics(c, qw, q, nu, tau):
    """nu_dot (ours) of the combined model under joint torques tau, from pin.aba."""
    qp, vp, P, corr = to_pinocchio(c, qw, q, nu)
    ap = pin.aba(combined, combined_data, qp, vp, np.concatenate([np.zeros(6), tau]))
    return P.T @ (ap - corr)


def mass_matrix(c, qw, q):
    qp, _, P, _ = to_pinocchio(c, qw, q, np.zeros(13))
    return P.T @ symmetric(pin.crba(combined, combined_data, qp)) @ P


def rhs(x, tau):
    c, qw, q, nu = x[0:3], x[3:7], x[7:14], x[14:27]
    nd = forward_dynamics(c, qw, q, nu, tau)
    qwd = 0.5 * quat_mul(np.concatenate([[0.0], nu[3:6]]), qw)
    return np.concatenate([nu[0:3], qwd, nu[6:13], nd])


def tau_command(t):
    return AMPLITUDE * np.sin(2 * np.pi * FREQUENCY * t + PHASE)


def closed_loop():
    c, qw = np.zeros(3), np.array([1.0, 0.0, 0.0, 0.0])
    nu_plus, before, after = impact(c, qw, Q0, np.zeros(13), TWIST)
    x = np.concatenate([c, qw, Q0, nu_plus])
    n_sub = round(COMMUNICATION_STEP / DT)
    records = []
    for k in range(round(HORIZON / COMMUNICATION_STEP)):
        tau = tau_command(k * COMMUNICATION_STEP)
        for _ in range(n_sub):
            x = rk4_step(rhs, x, tau, DT)
        if (k + 1) % round(RECORD_EVERY / COMMUNICATION_STEP) == 0:
            records.append({"time": (k + 1) * COMMUNICATION_STEP, "q": x[7:14].tolist(), "qd": x[20:27].tolist(),
                            "base_position": x[0:3].tolist(), "base_orientation_wxyz": x[3:7].tolist()})
    print(f"closed loop: nu+ after the grasp {np.round(nu_plus, 6).tolist()}, energy {before:.6e} -> {after:.6e} J")
    return {"nu_after_grasp": nu_plus.tolist(), "records": records}


def samples():
    rng = np.random.default_rng(SEED)
    out = []
    for i in range(N_SAMPLES):
        c = rng.uniform(-0.5, 0.5, 3)
        qw = rng.normal(size=4)
        qw /= np.linalg.norm(qw)
        q = Q0 + rng.uniform(-1.0, 1.0, 7)
        nu = rng.uniform(-0.3, 0.3, 13)
        twist = rng.uniform(-0.2, 0.2, 6)
        tau = rng.uniform(-5.0, 5.0, 7)
        nu_plus, before, after = impact(c, qw, q, nu, twist)
        assert after <= before, "the impact does not create energy"
        out.append({"base_position": c.tolist(), "base_orientation_wxyz": qw.tolist(), "q": q.tolist(),
                    "nu": nu.tolist(), "grasp_twist": twist.tolist(), "tau": tau.tolist(),
                    "mass_matrix": mass_matrix(c, qw, q).tolist(),
                    "nu_dot": forward_dynamics(c, qw, q, nu, tau).tolist(),
                    "nu_after_grasp": nu_plus.tolist(), "energy_before": before, "energy_after": after})
        print(f"sample {i}: energy {before:.6e} -> {after:.6e} J")
    return out


def main():
    out = {
        "generator": "tests/reference/generate_capture_reference.py",
        "pinocchio_version": pin.__version__,
        "urdf": "resources/servicer.urdf",
        "payload": PAYLOAD,
        "q0": Q0.tolist(),
        "grasp_twist": TWIST.tolist(),
        "tau_command": {"amplitude": AMPLITUDE.tolist(), "frequency_hz": FREQUENCY.tolist(), "phase": PHASE.tolist()},
        "communication_step": COMMUNICATION_STEP,
        "rk4_step": DT,
        "samples": samples(),
        "closed_loop": closed_loop(),
    }
    with open(OUT, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print("wrote", os.path.relpath(OUT, REPO))


if __name__ == "__main__":
    main()
