"""The scenarios (docs/bit_identity.md, *Scenarios*): which model, its parameters, the
communication steps, the inputs at every step, tunables changed mid-run and the state round trips.
"""

from __future__ import annotations

from .signals import (actuation_inputs, attitude_inputs, base_motion_inputs, base_sway_inputs, combined, grasp_at,
                      joint_inputs, names, no_inputs, quat_about, tau_inputs, target_inputs, wrench_inputs)

MODELS = ("FreeFloatingServicer", "TumblingTarget", "BaseEmulator", "AttitudeControl")


class Scenario:
    """One run: `model`, fixed parameters set before initialization, `steps` communication step
    sizes, `inputs(k, t)` set before the k-th fmi2DoStep (and in initialization mode for k = 0),
    `tune` {k: {tunable: value}} set before the k-th step, and `state_at`: save the FMU state
    before that step (after its inputs), run `state_len` steps, restore and run them again, then
    serialize the state, deserialize it into a fresh instance and run them a third time."""

    def __init__(self, name, model, params=None, h=1e-3, stop=3.0, steps=None, inputs=no_inputs, tune=None,
                 state_at=None, state_len=100):
        self.name, self.model, self.params = name, model, dict(params or {})
        self.steps = steps if steps is not None else [h] * int(round(stop / h))
        self.inputs, self.tune = inputs, dict(tune or {})
        self.state_at, self.state_len = state_at, state_len

    @property
    def models(self):
        """The FMUs the scenario runs."""
        return (self.model,)


class Facility(Scenario):
    """The facility twin (examples/facility.ssd): FreeFloatingServicer on a prescribed base in 1 g
    and BaseEmulator, a Jacobi loop (q, qd to the emulator, base.* to baseMotion.*), the outputs of
    both recorded (servicer's first). The number of joints n is the servicer's (its q[k] outputs),
    so that it runs on any built arm; `joint_params(n)` gives the servicer's per-joint parameters."""

    BACK = [(f"base.{g}[{i}]", f"baseMotion.{g}[{i}]") for g, n in (("position", 3), ("orientation", 4),
            ("velocity", 3), ("angularVelocity", 3), ("acceleration", 3), ("angularAcceleration", 3))
            for i in range(1, n + 1)]

    def __init__(self, name, servicer_params, emulator_params, h=1e-3, stop=2.0, inputs=no_inputs,
                 joint_params=lambda n: {}):
        super().__init__(name, "facility", servicer_params, h, stop, inputs=inputs)
        self.emulator_params = dict(emulator_params)
        self.joint_params = joint_params

    @property
    def models(self):
        return ("FreeFloatingServicer", "BaseEmulator")

    @staticmethod
    def links(n):
        """Servicer output -> emulator input: q[1..n], qd[1..n]."""
        return [(x, x) for g in ("q", "qd") for x in names(g, n)]


def irregular_steps(total: float) -> list[float]:
    """Communication steps between and across the 1 ms control grid, a fixed pattern."""
    pattern = [1e-3, 3.7e-4, 2.5e-3, 6.3e-4, 1e-2, 1.37e-3, 5e-4, 7.77e-3, 1e-3, 2e-4]
    out, t, i = [], 0.0, 0
    while t < total - 1e-12:
        out.append(pattern[i % len(pattern)])
        t += out[-1]
        i += 1
    return out


FLEX = {"flexibleJoints": True}
RIGID = {"flexibleJoints": False}
JT, ID, EXT = {"controller": 1}, {"controller": 2}, {"controller": 0}
FE = combined(wrench_inputs)
ALL_SERVICER_INPUTS = combined(wrench_inputs, tau_inputs, target_inputs)
FRICTION = {**{f"friction.coulomb[{i}]": 0.3 + 0.05 * i for i in range(1, 8)},
            **{f"friction.viscous[{i}]": 0.2 + 0.1 * i for i in range(1, 8)},
            "friction.smoothingVelocity": 0.005}
GRAVITY = {"gravity[1]": 0.0, "gravity[2]": 0.0, "gravity[3]": -9.81}
SHORT_MANEUVER = {"maneuver.start": 0.2, "maneuver.duration": 2.5}
STATE_TUNE = {**{f"jt.Kp[{i}]": v for i, v in zip(range(1, 7), (1500.0, 800.0, 1200.0, 250.0, 150.0, 220.0))},
              **{f"jt.Kd[{i}]": v for i, v in zip(range(1, 7), (30.0, 20.0, 28.0, 5.0, 3.0, 4.5))},
              "nullSpaceDamping": 1.7}
ID_TUNE = {**{f"id.Kp[{i}]": 50.0 + 3 * i for i in range(1, 7)}, **{f"id.Kd[{i}]": 11.0 + 0.5 * i for i in range(1, 7)},
           **{f"id.M[{i}]": 0.8 + 0.05 * i for i in range(1, 7)}}
# The capture (docs/model.md section 11): the target inputs give the target's twist at the grasp;
# every other input varies too (Fe, tauCommand unused under JT, base actuation), and `grasp`
# turns true at 0.5 s, inside the state round trip (saved at 0.4 s, 300 steps).
CAPTURE_INPUTS = combined(wrench_inputs, tau_inputs, target_inputs, actuation_inputs, grasp_at(0.5))
ATTITUDE_GAINS = {"kp[1]": 30.0, "kp[2]": 25.0, "kp[3]": 15.0, "kd[1]": 50.0, "kd[2]": 40.0, "kd[3]": 20.0,
                  **dict(zip(names("referenceAttitude", 4), quat_about((0.1, 1.0, 0.3), 0.2))),
                  "wheel.maxTorque": 0.5, "wheel.maxMomentum": 0.3}

S = "FreeFloatingServicer"
SCENARIOS = [
    # the default servicer (JT, flexible joints, built-in manoeuvre; its default start 1 s), Fe varying
    Scenario("servicer_jt_flexible_1ms", S, {**JT, **FLEX}, 1e-3, 3.0, inputs=ALL_SERVICER_INPUTS),
    Scenario("servicer_jt_flexible_10ms", S, {**JT, **FLEX}, 1e-2, 3.0, inputs=ALL_SERVICER_INPUTS),
    Scenario("servicer_id_flexible_1ms", S, {**ID, **FLEX, **SHORT_MANEUVER}, 1e-3, 3.0, inputs=ALL_SERVICER_INPUTS),
    Scenario("servicer_jt_rigid_1ms", S, {**JT, **RIGID, **SHORT_MANEUVER}, 1e-3, 3.0, inputs=ALL_SERVICER_INPUTS),
    Scenario("servicer_jt_rigid_10ms", S, {**JT, **RIGID, **SHORT_MANEUVER}, 1e-2, 3.0, inputs=ALL_SERVICER_INPUTS),
    Scenario("servicer_id_rigid_1ms", S, {**ID, **RIGID, **SHORT_MANEUVER}, 1e-3, 3.0, inputs=ALL_SERVICER_INPUTS,
             tune={1500: ID_TUNE}),
    Scenario("servicer_id_rigid_10ms", S, {**ID, **RIGID, **SHORT_MANEUVER}, 1e-2, 3.0, inputs=ALL_SERVICER_INPUTS),
    # external torques: tauCommand and the flange wrench Fe, both varying
    Scenario("servicer_external_torques_1ms", S, {**EXT, **FLEX}, 1e-3, 2.0,
             inputs=combined(tau_inputs, lambda k, t: wrench_inputs(k, t, 5.0, 0.8, 30))),
    Scenario("servicer_external_torques_rigid_1ms", S, {**EXT, **RIGID}, 1e-3, 2.0,
             inputs=combined(tau_inputs, lambda k, t: wrench_inputs(k, t, 5.0, 0.8, 30))),
    # targets from the inputs (pose, twist, acceleration), both Cartesian laws
    Scenario("servicer_targets_inputs_jt_10ms", S, {**JT, **FLEX, "trajectory": 0}, 1e-2, 3.0, inputs=ALL_SERVICER_INPUTS),
    Scenario("servicer_targets_inputs_id_1ms", S, {**ID, **FLEX, "trajectory": 0}, 1e-3, 3.0, inputs=ALL_SERVICER_INPUTS),
    # prescribed base in 1 g with friction, the base moved by baseMotion.*
    Scenario("servicer_prescribed_base_friction_1g_1ms", S, {**JT, **FLEX, "baseMode": 1, **GRAVITY, **FRICTION,
             **SHORT_MANEUVER}, 1e-3, 2.0, inputs=combined(wrench_inputs, base_motion_inputs)),
    Scenario("servicer_prescribed_base_friction_1g_rigid_id_1ms", S, {**ID, **RIGID, "baseMode": 1, **GRAVITY,
             **FRICTION, "friction.smoothingVelocity": 0.5, **SHORT_MANEUVER, "trajectory": 0}, 1e-3, 2.0,
             inputs=combined(wrench_inputs, base_motion_inputs, target_inputs)),
    # the same law on a base swaying along x only, friction on two joints, default manoeuvre, 2 ms
    # steps, exactly three inputs (no jitter, no Fe)
    Scenario("servicer_prescribed_base_moving_friction_1g_2ms", S,
             {**JT, **FLEX, "baseMode": 1, "trajectory": 1, "friction.coulomb[2]": 0.4, "friction.viscous[4]": 0.2,
              "gravity[3]": -9.81}, 2e-3, 3.0, inputs=base_sway_inputs),
    # communication points between and across grid points
    Scenario("servicer_jt_flexible_irregular_steps", S, {**JT, **FLEX, **SHORT_MANEUVER}, steps=irregular_steps(2.0),
             inputs=ALL_SERVICER_INPUTS),
    # tunable gains changed mid-run, an FMU state saved off the grid, restored, serialized
    Scenario("servicer_tunable_and_state_10ms", S, {**JT, **FLEX, **SHORT_MANEUVER},
             steps=[1e-2] * 120 + [3.7e-3] + [1e-2] * 130, inputs=ALL_SERVICER_INPUTS, tune={60: STATE_TUNE},
             state_at=121, state_len=100),
    Scenario("servicer_id_state_1ms", S, {**ID, **RIGID, **SHORT_MANEUVER}, 1e-3, 1.0, inputs=ALL_SERVICER_INPUTS,
             tune={300: ID_TUNE}, state_at=500, state_len=300),
    # the capture: a grasp at 0.5 s under the Jacobian transpose on flexible joints, the target's
    # twist from target.*, 3 s past it; the state round trip (0.4 s to 0.7 s) crosses the grasp
    Scenario("servicer_capture_grasp_jt_flexible_1ms", S, {**JT, **FLEX, "trajectory": 0}, 1e-3, 3.5,
             inputs=CAPTURE_INPUTS, state_at=400, state_len=300),
    # the emulator of the facility with a delay and a finite bandwidth, fed a moving arm
    Scenario("emulator_delay_bandwidth_1ms", "BaseEmulator",
             {"tracking.delay": 0.005, "tracking.bandwidth": 15.0, "tracking.damping": 0.7,
              "initial.position[1]": 0.1, "initial.position[2]": -0.05, "initial.position[3]": 0.2,
              **dict(zip(names("initial.orientation", 4), quat_about((1.0, 0.5, -0.3), 0.3)))},
             1e-3, 3.0, inputs=joint_inputs, state_at=1500, state_len=300),
    Scenario("emulator_ideal_irregular_steps", "BaseEmulator", {}, steps=irregular_steps(2.0), inputs=joint_inputs),
    Scenario("emulator_delay_bandwidth_10ms", "BaseEmulator",
             {"samplePeriod": 0.002, "tracking.delay": 0.01, "tracking.bandwidth": 5.0, "tracking.damping": 0.4},
             1e-2, 3.0, inputs=joint_inputs),
    # the facility twin: servicer on a prescribed base <-> emulator with delay and bandwidth
    Facility("facility_twin_1ms", {**JT, **FLEX, "baseMode": 1, **GRAVITY, **SHORT_MANEUVER,
             "friction.smoothingVelocity": 0.01},
             {"tracking.delay": 0.002, "tracking.bandwidth": 30.0, "tracking.damping": 0.8}, 1e-3, 2.0, inputs=FE,
             joint_params=lambda n: {f"friction.coulomb[{i}]": 0.2 for i in range(1, n + 1)}),
    # the base's attitude control: torque and momentum limits reached, a state round trip; then
    # the defaults at irregular steps
    Scenario("attitude_control_saturating_1ms", "AttitudeControl", ATTITUDE_GAINS, 1e-3, 3.0,
             inputs=attitude_inputs(), state_at=1500, state_len=300),
    Scenario("attitude_control_irregular_steps", "AttitudeControl", {}, steps=irregular_steps(3.0),
             inputs=attitude_inputs(rate=0.02, swing=0.05, w=1.5)),
    # the tumbling target
    Scenario("tumbling_target_10ms", "TumblingTarget", {}, 1e-2, 5.0, state_at=200, state_len=100),
    Scenario("tumbling_target_spin_irregular", "TumblingTarget",
             {"spin.rate": 0.2, "spin.axis[1]": 0.3, "spin.axis[2]": 0.1, "spin.axis[3]": 0.95, "tumble.rate": 0.05,
              "center[1]": 0.7, "graspOffset[3]": 0.25}, steps=irregular_steps(3.0)),
]
