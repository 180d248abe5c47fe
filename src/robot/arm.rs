//! The arm this build of the crate is for: its number of joints, its URDF, and the defaults that
//! a URDF does not carry (`docs/arms.md`). Sizes are compile-time constants, so every type of the
//! plant, the controllers and the FMI interface is monomorphized for this arm and the step loop
//! keeps fixed-size, stack-allocated vectors.
//!
//! `build.rs` copies the arm file named by the environment variable `FFS_ARM` (which
//! `fmu-build --urdf` writes) to `$OUT_DIR/arm.rs`, or else `shipped_arm.rs`, the paper's arm.
//! The file defines [`NJ`] and [`ARM`].

/// What a build knows of its arm. Joint-sized arrays are in chain order, base outwards.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arm {
    /// The servicer model's name: its `modelIdentifier` and the name of its .fmu.
    pub model_name: &'static str,
    /// One line on the model, for the modelDescription.
    pub description: &'static str,
    /// The URDF's file name in the FMU's `resources/` (the `urdf` parameter's start value).
    pub urdf_file: &'static str,
    /// The URDF text, embedded (used without a resources folder).
    pub urdf: &'static str,
    /// The link whose frame is the flange, or "" for the rule of [`super::urdf::Chain`].
    pub end_effector: &'static str,
    /// Which joints are prismatic (q in m, τ in N) rather than revolute (rad, N·m).
    pub prismatic: [bool; NJ],
    /// Joint stiffness K (N·m/rad or N/m), damping D (N·m·s/rad or N·s/m) and motor inertia B
    /// (kg·m² or kg).
    pub stiffness: [f64; NJ],
    pub damping: [f64; NJ],
    pub motor_inertia: [f64; NJ],
    /// Initial joint positions q0 (rad or m).
    pub q0: [f64; NJ],
    /// Coulomb friction F_c (N·m or N) and viscous friction F_v, from the URDF's `<dynamics>`.
    pub coulomb: [f64; NJ],
    pub viscous: [f64; NJ],
    /// Jacobian-transpose stiffness and damping, [linear x3; angular x3] (eq. 11).
    pub jt_kp: [f64; 6],
    pub jt_kd: [f64; 6],
    /// Inverse-dynamics gains per unit mass and acceleration weight (eq. 15).
    pub id_kp: [f64; 6],
    pub id_kd: [f64; 6],
    pub id_m: [f64; 6],
    /// Null-space damping D_n (N·m·s/rad).
    pub null_space_damping: f64,
    /// The built-in manoeuvre: flange displacement (m, inertial) and rotation about inertial y
    /// (rad), started at `maneuver_start` for `maneuver_duration` (s).
    pub maneuver_displacement: [f64; 3],
    pub maneuver_rotation: f64,
    pub maneuver_start: f64,
    pub maneuver_duration: f64,
    /// The longest integration step that resolves the joint modes of the defaults (the highest
    /// at ω h ≤ 0.9, docs/arms.md): the automatic step with flexible joints is at most this.
    pub joint_mode_step: f64,
    /// Whether the joint torque controller is on by default, its shaped motor inertia B_θ and
    /// injected damping D_θ (`docs/model.md` §3), and the step bound of the joint modes it
    /// shapes (as [`Arm::joint_mode_step`]).
    pub torque_control: bool,
    pub shaped_inertia: [f64; NJ],
    pub torque_damping: [f64; NJ],
    pub torque_control_step: f64,
}

include!(concat!(env!("OUT_DIR"), "/arm.rs"));
