//! The default rules of `fmu-build --urdf` for the gains and the joints (docs/arms.md,
//! "Defaults"): what a URDF does not carry, chosen so that every loop the FMU offers (JT and ID,
//! rigid and flexible joints) is stable and well damped at q0, as the closed-loop check
//! ([`crate::closed_loop`]) measures it.

use free_floating_servicer::control::linearized::{
    closed_loop_matrix, margins, LinearJoints, LinearLaw, LinearLawKind, Margins,
};

use crate::closed_loop::CONTROL_PERIOD;
use crate::posture::Posture;

/// The shipped arm's Cartesian gains (the paper's tables).
pub const JT_KP: [f64; 6] = [1000.0, 1000.0, 1000.0, 200.0, 200.0, 200.0];
pub const JT_KD: [f64; 6] = [25.0, 25.0, 25.0, 4.0, 4.0, 4.0];
/// The paper's null-space damping D_n (N·m·s/rad).
pub const NULL_SPACE_DAMPING: f64 = 1.0;
/// The joint mode's frequency (Hz): the motor against its link, the other joints held.
pub const JOINT_MODE_FREQUENCY_HZ: f64 = 30.0;
/// The joint mode's damping ratio (passive: the gear's and the motor's damping).
pub const JOINT_MODE_DAMPING_RATIO: f64 = 0.3;
/// The least ratio of a joint's stiffness to the stiffness the JT law puts on it, diag(J*ᵀ K_p J*).
pub const STIFFNESS_OVER_LAW: f64 = 10.0;
/// The motor inertia in control periods of the damping the JT law puts on the joint: B ≥ 5 h d,
/// so the law's sampled damping moves the motor by at most d h / B = 0.2 of its velocity per
/// period.
pub const MOTOR_DAMPING_PERIODS: f64 = 5.0;
/// Whether built arms have the joint torque controller on by default.
pub const TORQUE_CONTROL: bool = true;
/// The torque controller's shaped inertia as a fraction of B (the LWR's shapes its motors to
/// about a fifth), at least [`MOTOR_DAMPING_PERIODS`] h d like B.
pub const SHAPED_INERTIA_RATIO: f64 = 0.2;
/// The damping ratio the torque controller gives the shaped joint mode.
pub const TORQUE_CONTROL_DAMPING_RATIO: f64 = 0.7;
/// The factors the JT damping rule tries on the scaled paper's K_d, per block.
pub const JT_DAMPING_FACTORS: [f64; 10] = [1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 24.0];
/// The least damping ratio the JT damping rule accepts of a mode of the JT loops.
pub const JT_DAMPING_RULE_ZETA: f64 = 0.1;

/// The Cartesian JT gains of the rule.
#[derive(Clone, Debug, PartialEq)]
pub struct JtGains {
    pub kp: Vec<f64>,
    pub kd: Vec<f64>,
}

/// The joint values of the rule, per joint.
#[derive(Clone, Debug, PartialEq)]
pub struct JointValues {
    pub stiffness: Vec<f64>,
    pub damping: Vec<f64>,
    pub motor_inertia: Vec<f64>,
    pub shaped_inertia: Vec<f64>,
    pub torque_damping: Vec<f64>,
}

impl JointValues {
    /// The joints as the law sees them, with or without the torque controller.
    pub fn linear(&self, torque_control: bool) -> LinearJoints {
        let n = self.stiffness.len();
        LinearJoints {
            stiffness: self.stiffness.clone(),
            damping: self.damping.clone(),
            motor_inertia: if torque_control { self.shaped_inertia.clone() } else { self.motor_inertia.clone() },
            motor_damping: if torque_control { self.torque_damping.clone() } else { vec![0.0; n] },
        }
    }
}

fn six(v: &[f64]) -> [f64; 6] {
    std::array::from_fn(|i| v[i])
}

fn loop_margins(
    posture: &Posture,
    joints: Option<&LinearJoints>,
    kind: LinearLawKind,
    kp: &[f64],
    kd: &[f64],
    null_space_damping: f64,
) -> Result<Margins, String> {
    let law = LinearLaw { kind, kp: six(kp), kd: six(kd), null_space_damping };
    let phi = closed_loop_matrix(&posture.h_star, &posture.j_star, joints, &law, CONTROL_PERIOD)
        .map_err(|e| format!("the gain rule: {e}"))?;
    margins(&phi, &posture.j_star, CONTROL_PERIOD).map_err(|e| format!("the gain rule: {e}"))
}

/// The JT gains: K_p the paper's scaled down, force and torque blocks apart, by how much lighter
/// this arm's flange is than the shipped arm's at q0 (so that K_d h / m stays where the paper has
/// it); K_d the scaled paper's times the factor per block of [`JT_DAMPING_FACTORS`] that makes
/// the JT loops at q0 settle fastest (the smallest largest |λ| at the flange, rigid and flexible
/// joints with the rule's joints for that K_d), among those whose every mode has ζ ≥ 0.1.
/// Scaling K_p and K_d alike would leave the heavy directions (the base's reaction) at a few
/// percent of critical. A given K_p or K_d wins.
pub fn jt_gains(
    posture: &Posture,
    shipped: &Posture,
    prismatic: &[bool],
    given_kp: Option<Vec<f64>>,
    given_kd: Option<Vec<f64>>,
    null_space_damping: f64,
    torque_control: bool,
) -> Result<JtGains, String> {
    let (m_lin, m_rot) = posture.flange_inertia();
    let (s_lin, s_rot) = shipped.flange_inertia();
    let scale = [(m_lin / s_lin).min(1.0), (m_rot / s_rot).min(1.0)];
    let kp = given_kp.unwrap_or_else(|| (0..6).map(|i| JT_KP[i] * scale[i / 3]).collect());
    if let Some(kd) = given_kd {
        return Ok(JtGains { kp, kd });
    }
    let scaled_kd: Vec<f64> = (0..6).map(|i| JT_KD[i] * scale[i / 3]).collect();
    if posture.h_star.nrows() < 6 {
        return Ok(JtGains { kp, kd: scaled_kd });
    }
    let mut best: Option<(f64, Vec<f64>)> = None;
    for a in JT_DAMPING_FACTORS {
        for b in JT_DAMPING_FACTORS {
            let kd: Vec<f64> = (0..6).map(|i| scaled_kd[i] * if i < 3 { a } else { b }).collect();
            let joints = joints(posture, prismatic, &kp, &kd, null_space_damping)?.linear(torque_control);
            let mut worst = 0.0_f64;
            for j in [None, Some(&joints)] {
                let m = loop_margins(posture, j, LinearLawKind::JacobianTranspose, &kp, &kd, null_space_damping)?;
                let ringing = m.least_damped().is_some_and(|x| x.damping_ratio < JT_DAMPING_RULE_ZETA);
                let slowest = m.slowest_at_flange().map_or(0.0, |x| x.magnitude());
                worst = if ringing || !m.is_stable() { f64::INFINITY } else { worst.max(slowest) };
            }
            if best.as_ref().is_none_or(|(w, _)| worst < *w) {
                best = Some((worst, kd));
            }
        }
    }
    let kd = match best {
        Some((w, kd)) if w.is_finite() => kd,
        _ => scaled_kd,
    };
    Ok(JtGains { kp, kd })
}

/// The joints of the rule, given the JT gains:
/// - B = max(H_m,ii(q0), 5 h d_i): the inertia the joint moves (arm on a fixed base), at least
///   [`MOTOR_DAMPING_PERIODS`] control periods of the damping d_i = (J*ᵀ K_d J* + N D_n)_ii the
///   JT law puts on the joint;
/// - K: the joint mode, its motor against its link (inertia B H/(B + H)), at
///   [`JOINT_MODE_FREQUENCY_HZ`], but at least [`STIFFNESS_OVER_LAW`] times diag(J*ᵀ K_p J*);
/// - D: [`JOINT_MODE_DAMPING_RATIO`] of critical on that mode;
/// - the torque controller: B_θ = max(B/5, 5 h d_i) and the damping D_θ that brings the shaped
///   mode (inertia B_θ H/(B_θ + H)) to [`TORQUE_CONTROL_DAMPING_RATIO`] with D.
pub fn joints(
    posture: &Posture,
    prismatic: &[bool],
    kp: &[f64],
    kd: &[f64],
    null_space_damping: f64,
) -> Result<JointValues, String> {
    let n = prismatic.len();
    let law = LinearLaw { kind: LinearLawKind::JacobianTranspose, kp: six(kp), kd: six(kd), null_space_damping };
    let (f_q, f_d) = free_floating_servicer::control::linearized::feedback(&posture.h_star, &posture.j_star, &law)
        .map_err(|e| format!("the joint rule: {e}"))?;
    let h = &posture.inertia_diagonal;
    let w = 2.0 * std::f64::consts::PI * JOINT_MODE_FREQUENCY_HZ;
    let mut v = JointValues {
        stiffness: Vec::with_capacity(n),
        damping: Vec::with_capacity(n),
        motor_inertia: Vec::with_capacity(n),
        shaped_inertia: Vec::with_capacity(n),
        torque_damping: Vec::with_capacity(n),
    };
    for i in 0..n {
        let floor = MOTOR_DAMPING_PERIODS * CONTROL_PERIOD * f_d[(i, i)];
        let b = h[i].max(floor);
        let series = b * h[i] / (b + h[i]);
        let k = (series * w * w).max(STIFFNESS_OVER_LAW * f_q[(i, i)]);
        let d = 2.0 * JOINT_MODE_DAMPING_RATIO * (k * series).sqrt();
        let (shaped, torque_damping) = torque_controller(h[i], b, k, d, floor);
        v.stiffness.push(k);
        v.damping.push(d);
        v.motor_inertia.push(b);
        v.shaped_inertia.push(shaped);
        v.torque_damping.push(torque_damping);
    }
    Ok(v)
}

/// The torque controller's rule for one joint of link inertia `h`, motor inertia `b`,
/// stiffness `k` and damping `d`: B_θ = max(b/5, `floor`), and the damping D_θ that, with D,
/// brings the shaped mode (inertia B_θ h/(B_θ + h)) to [`TORQUE_CONTROL_DAMPING_RATIO`].
pub fn torque_controller(h: f64, b: f64, k: f64, d: f64, floor: f64) -> (f64, f64) {
    let shaped = (SHAPED_INERTIA_RATIO * b).max(floor);
    let shaped_series = shaped * h / (shaped + h);
    (shaped, (2.0 * TORQUE_CONTROL_DAMPING_RATIO * (k * shaped_series).sqrt() - d).max(0.0))
}
