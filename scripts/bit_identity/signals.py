"""The scenarios' input signals: deterministic and different at every communication point.

A smooth part (so the closed loop stays sane) plus a small step-to-step jitter (so an input read
one step early or late changes the result). Pure functions of (step k, time t), the same on both
sides; `channel` numbers keep the jitters of different inputs apart.
"""

from __future__ import annotations

import math


def jitter(channel: int, k: int) -> float:
    """A deterministic value in [-1, 1) that changes at every step k (channel: an integer)."""
    x = math.sin((k + 1) * 12.9898 + channel * 78.233) * 43758.5453
    return 2.0 * (x - math.floor(x)) - 1.0


def wave(channel: int, t: float, k: int, amp: float, jit: float, w: float = 1.3) -> float:
    return amp * math.sin(w * (1.0 + 0.17 * channel) * t + 0.7 * channel) + jit * jitter(channel, k)


def quat_about(axis, angle):
    n = math.sqrt(sum(a * a for a in axis))
    s = math.sin(angle / 2) / n
    return [math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s]


def names(prefix: str, n: int) -> list[str]:
    return [f"{prefix}[{i}]" for i in range(1, n + 1)]


def wrench_inputs(k, t, force=2.0, torque=0.3, base=0):
    """Fe[1..6]: a small varying flange wrench (N, N·m)."""
    return {f"Fe[{i + 1}]": wave(base + i, t, k, force if i < 3 else torque, 0.05 * (force if i < 3 else torque))
            for i in range(6)}


def tau_inputs(k, t):
    return {f"tauCommand[{i + 1}]": wave(20 + i, t, k, 1.5 / (1 + 0.3 * i), 0.02) for i in range(7)}


P0 = (0.005646424733950392, 0.0, 1.6400151357786457)  # the default flange position (target start)


def target_inputs(k, t):
    """target.* : a pose moving around the initial flange pose, its twist and acceleration (the
    derivatives of the smooth part), each with its own small jitter."""
    w = 1.1
    out = {}
    for i in range(3):
        a, ph = 0.04 * (1 + 0.2 * i), 0.5 * i
        out[f"target.position[{i + 1}]"] = P0[i] + a * math.sin(w * t + ph) - a * math.sin(ph) + 1e-5 * jitter(40 + i, k)
        out[f"target.velocity[{i + 1}]"] = a * w * math.cos(w * t + ph) + 1e-4 * jitter(43 + i, k)
        out[f"target.acceleration[{i + 1}]"] = -a * w * w * math.sin(w * t + ph) + 1e-3 * jitter(46 + i, k)
    axis = (0.3, 1.0, -0.2)
    n = math.sqrt(sum(a * a for a in axis))
    th, thd, thdd = 0.15 * math.sin(w * t), 0.15 * w * math.cos(w * t), -0.15 * w * w * math.sin(w * t)
    th += 1e-5 * jitter(49, k)
    q = quat_about(axis, th)
    for i in range(4):
        out[f"target.orientation[{i + 1}]"] = q[i]
    for i in range(3):
        out[f"target.angularVelocity[{i + 1}]"] = axis[i] / n * thd + 1e-4 * jitter(50 + i, k)
        out[f"target.angularAcceleration[{i + 1}]"] = axis[i] / n * thdd + 1e-3 * jitter(53 + i, k)
    return out


def base_motion_inputs(k, t):
    """baseMotion.* : a base (COM) swaying and rocking consistently (pose, twist, acceleration)
    plus jitter, as a facility robot would move it."""
    out = {}
    w = 2.0
    for i in range(3):
        a, ph = 0.01 * (1 + 0.5 * i), 0.9 * i
        out[f"baseMotion.position[{i + 1}]"] = a * math.sin(w * t + ph) + 1e-6 * jitter(60 + i, k)
        out[f"baseMotion.velocity[{i + 1}]"] = a * w * math.cos(w * t + ph) + 1e-5 * jitter(63 + i, k)
        out[f"baseMotion.acceleration[{i + 1}]"] = -a * w * w * math.sin(w * t + ph) + 1e-4 * jitter(66 + i, k)
    axis = (0.2, -0.4, 1.0)
    n = math.sqrt(sum(a * a for a in axis))
    th, thd, thdd = 0.02 * math.sin(w * t), 0.02 * w * math.cos(w * t), -0.02 * w * w * math.sin(w * t)
    q = quat_about(axis, th + 1e-6 * jitter(69, k))
    for i in range(4):
        out[f"baseMotion.orientation[{i + 1}]"] = q[i]
    for i in range(3):
        out[f"baseMotion.angularVelocity[{i + 1}]"] = axis[i] / n * thd + 1e-5 * jitter(70 + i, k)
        out[f"baseMotion.angularAcceleration[{i + 1}]"] = axis[i] / n * thdd + 1e-4 * jitter(73 + i, k)
    return out


def base_sway_inputs(k, t):
    """Exactly three baseMotion.* inputs, no jitter: the base moving along x, x = 0.01 sin 2t,
    with its velocity 0.02 cos 2t, and the identity attitude (w first); the other baseMotion.*
    keep their start values (zero)."""
    return {"baseMotion.position[1]": 0.01 * math.sin(2 * t), "baseMotion.velocity[1]": 0.02 * math.cos(2 * t),
            "baseMotion.orientation[1]": 1.0}


def actuation_inputs(k, t):
    """actuation.force/torque: a small varying wrench on a free-floating base (thrusters, wheels)."""
    out = {f"actuation.force[{i + 1}]": wave(100 + i, t, k, 0.5, 0.02) for i in range(3)}
    out.update({f"actuation.torque[{i + 1}]": wave(103 + i, t, k, 0.05, 0.002) for i in range(3)})
    return out


def grasp_at(t_grasp):
    """grasp: false before t_grasp, true from then on (the servicer takes the target at the first
    communication point sampled with it, with the twist of the target.* inputs there)."""
    def f(k, t):
        return {"grasp": t >= t_grasp - 1e-9}
    return f


Q0 = (0.0, 0.6, 0.0, -1.2, 0.0, 0.6, 0.0)


def joint_inputs(k, t):
    """BaseEmulator q, qd: the arm moving (consistent q and qd) plus jitter, from rest at t = 0:
    the emulated system starts at rest with zero momentum and refuses joints already moving
    (docs/model.md section 11)."""
    out = {}
    moving = 1.0 if k > 0 else 0.0
    for i in range(7):
        a, w, ph = 0.15 / (1 + 0.2 * i), 1.2 + 0.3 * i, 0.4 * i
        out[f"q[{i + 1}]"] = Q0[i] + a * math.sin(w * t + ph) - a * math.sin(ph) + 1e-6 * jitter(80 + i, k)
        out[f"qd[{i + 1}]"] = moving * (a * w * math.cos(w * t + ph) + 1e-4 * jitter(87 + i, k))
    return out


def attitude_inputs(rate=0.05, swing=0.3, w=0.8):
    """AttitudeControl base.orientation and base.angularVelocity (inertial, as the servicer
    outputs them): a base turning about a fixed axis at `rate` rad/s plus a swing of `swing` rad,
    the rate the attitude's derivative, each with its own jitter."""
    axis = (0.4, -0.3, 1.0)
    n = math.sqrt(sum(a * a for a in axis))

    def f(k, t):
        th = rate * t + swing * math.sin(w * t) + 1e-6 * jitter(110, k)
        thd = rate + swing * w * math.cos(w * t)
        q = quat_about(axis, th)
        out = {f"base.orientation[{i + 1}]": q[i] for i in range(4)}
        out.update({f"base.angularVelocity[{i + 1}]": axis[i] / n * thd + 1e-4 * jitter(111 + i, k) for i in range(3)})
        return out
    return f


def combined(*parts):
    """The inputs of several signals at once."""
    def f(k, t):
        d = {}
        for p in parts:
            d.update(p(k, t))
        return d
    return f


def no_inputs(k, t):
    return {}
