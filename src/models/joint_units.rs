//! The unit of each element of a joint-sized variable: a revolute joint's quantity is an angle
//! (rad, N·m, N·m/rad, kg·m²), a prismatic joint's a length (m, N, N/m, kg), by the arm this build
//! is for (`ARM.prismatic`, docs/arms.md).

use crate::robot::arm::ARM;
use crate::robot::NJ;

/// `revolute` for each revolute joint of the arm, `prismatic` for each prismatic one.
const fn per_joint(revolute: &'static str, prismatic: &'static str) -> [&'static str; NJ] {
    let mut units = [revolute; NJ];
    let mut i = 0;
    while i < NJ {
        if ARM.prismatic[i] {
            units[i] = prismatic;
        }
        i += 1;
    }
    units
}

/// q, q0, θ.
pub(crate) const POSITION: [&str; NJ] = per_joint("rad", "m");
/// q̇.
pub(crate) const RATE: [&str; NJ] = per_joint("rad/s", "m/s");
/// τ, τ_J, the commanded torque and the Coulomb friction.
pub(crate) const TORQUE: [&str; NJ] = per_joint("N.m", "N");
/// The joint stiffness K.
pub(crate) const STIFFNESS: [&str; NJ] = per_joint("N.m/rad", "N/m");
/// The joint damping D and the viscous friction.
pub(crate) const DAMPING: [&str; NJ] = per_joint("N.m.s/rad", "N.s/m");
/// The motor inertia B.
pub(crate) const INERTIA: [&str; NJ] = per_joint("kg.m2", "kg");

/// The units of a joint quantity of the physics ([`crate::servicer::JointUnit`]).
pub(crate) const fn of(unit: crate::servicer::JointUnit) -> &'static [&'static str; NJ] {
    use crate::servicer::JointUnit;
    match unit {
        JointUnit::Position => &POSITION,
        JointUnit::Rate => &RATE,
        JointUnit::Torque => &TORQUE,
        JointUnit::Stiffness => &STIFFNESS,
        JointUnit::Damping => &DAMPING,
        JointUnit::Inertia => &INERTIA,
    }
}
