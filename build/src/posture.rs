//! The arm at a posture, as the defaults rule and the closed-loop check see it (base free, at
//! rest, dynamic sizes): the joint-space inertia, J* and H* (eq. 5), and the q0 rule
//! (docs/arms.md).

use free_floating_servicer::dynamics::crba::crba;
use free_floating_servicer::dynamics::jacobian::flange_jacobian;
use free_floating_servicer::dynamics::kinematics::forward_kinematics;
use free_floating_servicer::robot::urdf::Chain;
use free_floating_servicer::robot::{Data, Model};
use nalgebra::{DMatrix, SVector, UnitQuaternion, Vector3};

use free_floating_servicer::control::linearized::{eigenvalues, flexible_plant_matrix, LinearJoints};

use crate::arm::MAX_JOINTS;

/// The largest |s| h the automatic step leaves an oscillating joint mode (the shipped arm's
/// highest at 1 ms, docs/model.md §3) and a decaying one.
pub const OSCILLATION_OMEGA_H: f64 = 0.9;
pub const DECAY_OMEGA_H: f64 = 2.0;

/// How many postures the q0 rule samples before refining the best (docs/arms.md).
const POSTURE_SAMPLES: usize = 256;
/// The margin the q0 rule keeps from each joint limit, as a fraction of the range.
const POSTURE_LIMIT_MARGIN: f64 = 0.1;

/// The arm at a posture, as the defaults rule sees it (base free, at rest).
pub struct Posture {
    /// The diagonal of the joint-space inertia H_m: the inertia each joint moves with the other
    /// joints held (the motor inertia rule).
    pub inertia_diagonal: Vec<f64>,
    /// The generalized Jacobian J* = J_m − J_b H_b⁻¹ H_bm (eq. 5), 6×n: the flange's motion per
    /// joint rate with the base free.
    pub j_star: DMatrix<f64>,
    /// The generalized inertia H* = H_m − H_bmᵀ H_b⁻¹ H_bm (n×n).
    pub h_star: DMatrix<f64>,
}

impl Posture {
    /// The smallest singular value of J*: the distance to a dynamic singularity that the
    /// controllers see (`singularity.sigmaMin`).
    pub fn sigma_min(&self) -> f64 {
        self.j_star.singular_values().iter().cloned().fold(f64::INFINITY, f64::min)
    }

    /// The least inertia the flange shows to a force and to a torque: 1 / the largest eigenvalue
    /// of the linear and the angular block of the mobility J* H*⁻¹ J*ᵀ (kg, kg·m²).
    pub fn flange_inertia(&self) -> (f64, f64) {
        let Some(c) = self.h_star.clone().cholesky() else { return (0.0, 0.0) };
        let mobility = &self.j_star * c.solve(&self.j_star.transpose());
        let least = |k: usize| {
            let block = mobility.view((k, k), (3, 3)).into_owned();
            1.0 / block.symmetric_eigenvalues().iter().cloned().fold(f64::MIN_POSITIVE, f64::max)
        };
        (least(0), least(3))
    }

    /// The joint modes' step bound (docs/arms.md): the longest divisor of 1 ms at which every
    /// mode s of the flexible plant at q0 (`joints`, no command, the base free) has |s| h ≤ 0.9
    /// if it oscillates (|Im s| ≥ |Re s|: the shipped arm's highest mode sits at 0.89 at 1 ms),
    /// and ≤ 2 if it is a decay (RK4 is stable to 2.78 on the negative real axis). Returns the
    /// fastest |s| (rad/s) and the step (s).
    pub fn joint_mode_step(&self, joints: &LinearJoints) -> Result<(f64, f64), String> {
        let a = flexible_plant_matrix(&self.h_star, joints).map_err(|e| format!("the joint modes: {e}"))?;
        let modes = eigenvalues(&a).map_err(|e| format!("the joint modes: {e}"))?;
        let fastest = modes.iter().map(|s| s.norm()).fold(0.0, f64::max);
        let bound = modes
            .iter()
            .filter(|s| s.norm() > 0.0)
            .map(|s| if s.im.abs() >= s.re.abs() { OSCILLATION_OMEGA_H / s.norm() } else { DECAY_OMEGA_H / s.norm() })
            .fold(f64::INFINITY, f64::min);
        let step = 1e-3 / (1e-3 / bound).ceil().max(1.0);
        Ok((fastest, step))
    }
}

/// The posture of the arm at a q.
type Evaluate<'a> = dyn FnMut(&[f64]) -> Posture + 'a;

/// Calls `qs` with an evaluator of the arm of `chain` (sized by its dof at compile time), which
/// `qs` calls at the postures it wants.
fn postures(chain: &Chain, qs: &mut dyn FnMut(&mut Evaluate)) -> Result<(), String> {
    fn at<const N: usize, const V: usize>(chain: &Chain, qs: &mut dyn FnMut(&mut Evaluate)) -> Result<(), String> {
        let model: Model<N> = chain.clone().into_model("arm").map_err(|e| e.to_string())?;
        let mut data: Data<N, V> = Data::default();
        qs(&mut |q: &[f64]| {
            let q = SVector::<f64, N>::from_column_slice(q);
            forward_kinematics(&model, &mut data, &Vector3::zeros(), &UnitQuaternion::identity(), &q);
            let h = crba(&mut data);
            let j = flange_jacobian(&data);
            let h = DMatrix::from_column_slice(V, V, h.as_slice());
            let j = DMatrix::from_column_slice(6, V, j.as_slice());
            let (h_b, h_bm, h_m) = (h.view((0, 0), (6, 6)), h.view((0, 6), (6, N)), h.view((6, 6), (N, N)));
            // H_b is a rigid body's spatial inertia: positive definite for a base with mass.
            let base_solve = h_b.into_owned().cholesky().map(|c| c.solve(&h_bm.into_owned()));
            let coupling = base_solve.unwrap_or_else(|| DMatrix::zeros(6, N));
            Posture {
                inertia_diagonal: (0..N).map(|i| h[(6 + i, 6 + i)]).collect(),
                j_star: j.view((0, 6), (6, N)) - j.view((0, 0), (6, 6)) * &coupling,
                h_star: h_m - h_bm.transpose() * &coupling,
            }
        });
        Ok(())
    }
    macro_rules! sizes {
        ($($n:literal => $v:literal),*) => {
            match chain.dof() {
                $($n => at::<$n, $v>(chain, qs),)*
                n => Err(format!("{n} joints: more than {MAX_JOINTS}")),
            }
        };
    }
    sizes!(1 => 7, 2 => 8, 3 => 9, 4 => 10, 5 => 11, 6 => 12, 7 => 13, 8 => 14, 9 => 15, 10 => 16, 11 => 17,
           12 => 18, 13 => 19, 14 => 20, 15 => 21, 16 => 22)
}

/// The i-th point of the Halton sequence in base `b`, in [0, 1): deterministic samples that fill
/// the joint box evenly.
fn halton(mut i: usize, b: usize) -> f64 {
    let (mut f, mut r) = (1.0, 0.0);
    while i > 0 {
        f /= b as f64;
        r += f * (i % b) as f64;
        i /= b;
    }
    r
}

/// The q0 rule (docs/arms.md): the posture inside the joint limits (less a 10 % margin; ±π for a
/// continuous joint) that maximizes σ_min(J*), found by 256 Halton samples and a pattern search
/// from the best, rounded to 1 mrad (1 mm). Bounded work: at most 256 + 200·2n evaluations.
pub fn q0_rule(chain: &Chain) -> Result<Vec<f64>, String> {
    const PRIMES: [usize; MAX_JOINTS] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53];
    let box_: Vec<(f64, f64)> = chain
        .joints
        .iter()
        .map(|j| {
            let (lo, hi) = (j.lower.max(-std::f64::consts::PI), j.upper.min(std::f64::consts::PI));
            let m = POSTURE_LIMIT_MARGIN * (hi - lo);
            (lo + m, hi - m)
        })
        .collect();
    let n = box_.len();
    let mut best: (f64, Vec<f64>) = (f64::NEG_INFINITY, vec![0.0; n]);
    postures(chain, &mut |eval| {
        let mut score = |q: &[f64]| eval(q).sigma_min();
        for s in 1..=POSTURE_SAMPLES {
            let q: Vec<f64> = (0..n).map(|i| box_[i].0 + halton(s, PRIMES[i]) * (box_[i].1 - box_[i].0)).collect();
            let v = score(&q);
            if v > best.0 {
                best = (v, q);
            }
        }
        let mut step = 0.2;
        for _ in 0..200 {
            let mut improved = false;
            for i in 0..n {
                for sign in [1.0, -1.0] {
                    let mut q = best.1.clone();
                    q[i] = (q[i] + sign * step).clamp(box_[i].0, box_[i].1);
                    let v = score(&q);
                    if v > best.0 {
                        best = (v, q);
                        improved = true;
                    }
                }
            }
            if !improved {
                step *= 0.5;
                if step < 1e-3 {
                    break;
                }
            }
        }
    })?;
    Ok(best.1.iter().map(|x| (x * 1000.0).round() / 1000.0).collect())
}

/// The posture of the arm at `q0`.
pub fn posture_at(chain: &Chain, q0: &[f64]) -> Result<Posture, String> {
    let mut out = None;
    postures(chain, &mut |eval| out = Some(eval(q0)))?;
    out.ok_or_else(|| "no posture evaluated".to_string())
}
