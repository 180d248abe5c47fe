//! The sampled closed loop linearized at rest (docs/arms.md, "The closed-loop check"): the
//! free-floating plant at a posture, its joints rigid or flexible (optionally torque
//! controlled), a Cartesian law sampled every control period h with its torque held in between
//! (zero-order hold), as one discrete-time map `x_{k+1} = Φ_cl x_k`. Its eigenvalues are the
//! loop's modes.
//!
//! At rest with zero momentum and no gravity, to first order:
//! - the flange moves by `J* δq` (the base's reaction included, eq. 5), so `Δx = J* δq`,
//!   `Δẋ = J* δq̇`, and the drift μ (quadratic in the rates) vanishes;
//! - the links obey `H* δq̈ = τ_J` (eq. 3 reduced), τ_J = u (rigid) or `K(θ − q) + D(θ̇ − q̇)`;
//! - the motors `B_m θ̈ = u − K(θ − q) − (D + D_θ)(θ̇ − q̇)`, with `B_m = B` and `D_θ = 0`, or
//!   the shaped inertia and the injected damping of the joint torque controller
//!   (docs/model.md §3);
//! - the laws `u = −F_q δq − F_d δq̇`: `F_q = J*ᵀ G K_p J*`, `F_d = J*ᵀ G K_d J* + N D_n` with
//!   `G = I` (Jacobian transpose, eq. 11) or Λ (inverse dynamics, eq. 13 and 15), and the
//!   null-space projection `N = I − J*ᵀ J̄*ᵀ` (eq. 8–9).
//!
//! Dynamic sizes: the build analyses any arm with the library compiled for another.

use nalgebra::{Complex, DMatrix, DVector};

/// A Cartesian law's gains (diagonal, [linear x3; angular x3]) and its null-space damping D_n.
#[derive(Clone, Debug, PartialEq)]
pub struct LinearLaw {
    pub kind: LinearLawKind,
    pub kp: [f64; 6],
    pub kd: [f64; 6],
    pub null_space_damping: f64,
}

/// Which Cartesian law: the wrench `K_p Δx + K_d Δẋ` through J*ᵀ, or the same acceleration
/// demand through J*ᵀ Λ.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinearLawKind {
    JacobianTranspose,
    InverseDynamics,
}

/// Flexible joints per joint: stiffness K, damping D, the motor inertia the law drives (B, or
/// the shaped B_θ with torque control) and the damping the torque controller adds (D_θ, zero
/// without).
#[derive(Clone, Debug, PartialEq)]
pub struct LinearJoints {
    pub stiffness: Vec<f64>,
    pub damping: Vec<f64>,
    pub motor_inertia: Vec<f64>,
    pub motor_damping: Vec<f64>,
}

/// One mode: the eigenvalue λ of Φ_cl and its continuous equivalent s = ln λ / h.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Mode {
    pub eigenvalue: Complex<f64>,
    /// |Im s| / 2π (Hz): the damped frequency (π/h for a negative real λ).
    pub frequency: f64,
    /// |s| (rad/s).
    pub natural_frequency: f64,
    /// −Re s / |s|: 1 for a real decaying mode, negative when it grows.
    pub damping_ratio: f64,
    /// How much the flange moves in this mode: ‖J* v_q‖ / (‖J*‖ ‖v_q‖) of its eigenvector v
    /// (0 for a motion of the null space or of the motors alone, which the flange does not see).
    pub flange_participation: f64,
}

impl Mode {
    fn of(eigenvalue: Complex<f64>, h: f64) -> Mode {
        let s = eigenvalue.ln() / h;
        let natural_frequency = s.norm();
        let damping_ratio = if natural_frequency > 0.0 { -s.re / natural_frequency } else { 0.0 };
        Mode {
            eigenvalue,
            frequency: s.im.abs() / (2.0 * std::f64::consts::PI),
            natural_frequency,
            damping_ratio,
            flange_participation: 0.0,
        }
    }

    /// Whether the flange sees this mode (participation above [`FLANGE_MODE`]).
    pub fn moves_the_flange(&self) -> bool {
        self.flange_participation > FLANGE_MODE
    }

    /// |λ|: the factor by which the mode grows (> 1) or shrinks per control period.
    pub fn magnitude(&self) -> f64 {
        self.eigenvalue.norm()
    }

    /// The time for the mode to shrink by e (s): −h / ln|λ|; infinite when it does not.
    pub fn time_constant(&self, h: f64) -> f64 {
        let m = self.magnitude().ln();
        if m < 0.0 {
            -h / m
        } else {
            f64::INFINITY
        }
    }
}

/// The modes of a closed loop, the neutral ones apart.
#[derive(Clone, Debug, PartialEq)]
pub struct Margins {
    /// Modes at λ = 1 (to [`NEUTRAL`]): postures the law does not restore (the null space of an
    /// arm of more than 6 joints). They neither grow nor decay.
    pub neutral: usize,
    /// Every other mode, least damped first.
    pub modes: Vec<Mode>,
}

/// The flange participation above which a mode moves the flange: a null-space mode's is at the
/// eigenvector's round-off (~1e-12).
pub const FLANGE_MODE: f64 = 1e-6;

/// |λ − 1| below which a mode is neutral: the eigenvalue solver's error is ~1e-13 on these
/// matrices, a decaying mode of the loop is 1e-6 away at least (a 1000 s time constant at 1 ms).
pub const NEUTRAL: f64 = 1e-9;

impl Margins {
    /// The least-damped mode (smallest ζ), if any.
    pub fn least_damped(&self) -> Option<&Mode> {
        self.modes.first()
    }

    /// The fastest mode (largest |s|).
    pub fn fastest(&self) -> Option<&Mode> {
        self.modes.iter().max_by(|a, b| a.natural_frequency.total_cmp(&b.natural_frequency))
    }

    /// The largest |λ| of the modes that are not neutral.
    pub fn largest_magnitude(&self) -> f64 {
        self.modes.iter().map(Mode::magnitude).fold(0.0, f64::max)
    }

    /// The slowest mode: the largest |λ| (the one that lasts longest).
    pub fn slowest(&self) -> Option<&Mode> {
        self.modes.iter().max_by(|a, b| a.magnitude().total_cmp(&b.magnitude()))
    }

    /// The slowest mode that moves the flange: what sets how fast the pose error settles.
    pub fn slowest_at_flange(&self) -> Option<&Mode> {
        self.modes.iter().filter(|m| m.moves_the_flange()).max_by(|a, b| a.magnitude().total_cmp(&b.magnitude()))
    }

    /// Every mode that is not neutral shrinks (|λ| < 1).
    pub fn is_stable(&self) -> bool {
        self.largest_magnitude() < 1.0
    }
}

/// Why no margins could be computed.
#[derive(Clone, Debug, PartialEq)]
pub enum LinearizationError {
    /// H* or Λ⁻¹ is not positive definite (a singular posture or a massless chain).
    Singular(&'static str),
    /// The eigenvalue iteration did not converge (bounded work).
    NoConvergence,
    /// Sizes that do not agree.
    Size(String),
}

impl std::fmt::Display for LinearizationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LinearizationError::Singular(what) => write!(f, "{what} is not positive definite at this posture"),
            LinearizationError::NoConvergence => write!(f, "the eigenvalues did not converge"),
            LinearizationError::Size(s) => write!(f, "{s}"),
        }
    }
}

/// The law's feedback matrices `(F_q, F_d)` at the posture (H*, J*).
pub fn feedback(
    h_star: &DMatrix<f64>,
    j_star: &DMatrix<f64>,
    law: &LinearLaw,
) -> Result<(DMatrix<f64>, DMatrix<f64>), LinearizationError> {
    let n = h_star.nrows();
    let chol = h_star.clone().cholesky().ok_or(LinearizationError::Singular("H*"))?;
    let h_inv_jt = chol.solve(&j_star.transpose());
    let lambda_inv = j_star * &h_inv_jt;
    let lambda = lambda_inv.clone().cholesky().ok_or(LinearizationError::Singular("Λ⁻¹ = J* H*⁻¹ J*ᵀ"))?.inverse();
    let g = match law.kind {
        LinearLawKind::JacobianTranspose => DMatrix::identity(6, 6),
        LinearLawKind::InverseDynamics => lambda.clone(),
    };
    let kp = DMatrix::from_diagonal(&DVector::from_column_slice(&law.kp));
    let kd = DMatrix::from_diagonal(&DVector::from_column_slice(&law.kd));
    let jt_g = j_star.transpose() * g;
    // N = I − J*ᵀ J̄*ᵀ with J̄* = H*⁻¹ J*ᵀ Λ.
    let null_space = DMatrix::identity(n, n) - j_star.transpose() * &lambda * h_inv_jt.transpose();
    let f_q = &jt_g * kp * j_star;
    let f_d = &jt_g * kd * j_star + null_space * law.null_space_damping;
    Ok((f_q, f_d))
}

/// `Φ_cl`: one control period h of the plant from a sampled state, under the torque the law
/// computed there and held (exact zero-order hold: `Φ = e^{A h}`, `Γ = ∫₀ʰ e^{A s} ds B_u`).
/// State `[δq; δq̇]` (rigid) or `[δq; δθ; δq̇; δθ̇]` (flexible).
pub fn closed_loop_matrix(
    h_star: &DMatrix<f64>,
    j_star: &DMatrix<f64>,
    joints: Option<&LinearJoints>,
    law: &LinearLaw,
    h: f64,
) -> Result<DMatrix<f64>, LinearizationError> {
    let n = h_star.nrows();
    if h_star.ncols() != n || j_star.shape() != (6, n) {
        return Err(LinearizationError::Size(format!(
            "H* is {:?} and J* {:?}: expected n×n and 6×n",
            h_star.shape(),
            j_star.shape()
        )));
    }
    if !(h > 0.0 && h.is_finite()) {
        return Err(LinearizationError::Size(format!("the control period {h} s is not positive")));
    }
    let (f_q, f_d) = feedback(h_star, j_star, law)?;
    let h_inv = h_star.clone().cholesky().ok_or(LinearizationError::Singular("H*"))?.inverse();
    // ẋ = A x + B_u u; u = −F x.
    let (a, b_u, f) = match joints {
        None => {
            let mut a = DMatrix::zeros(2 * n, 2 * n);
            a.view_mut((0, n), (n, n)).fill_with_identity();
            let mut b_u = DMatrix::zeros(2 * n, n);
            b_u.view_mut((n, 0), (n, n)).copy_from(&h_inv);
            let mut f = DMatrix::zeros(n, 2 * n);
            f.view_mut((0, 0), (n, n)).copy_from(&f_q);
            f.view_mut((0, n), (n, n)).copy_from(&f_d);
            (a, b_u, f)
        }
        Some(j) => {
            let a = flexible_plant_matrix(h_star, j)?;
            let b_inv = DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| 1.0 / j.motor_inertia[i]));
            let mut b_u = DMatrix::zeros(4 * n, n);
            b_u.view_mut((3 * n, 0), (n, n)).copy_from(&b_inv);
            // The law reads the link side: q and q̇.
            let mut f = DMatrix::zeros(n, 4 * n);
            f.view_mut((0, 0), (n, n)).copy_from(&f_q);
            f.view_mut((0, 2 * n), (n, n)).copy_from(&f_d);
            (a, b_u, f)
        }
    };
    let m = a.nrows();
    // exp([[A, B_u], [0, 0]] h) = [[Φ, Γ], [0, I]].
    let mut augmented = DMatrix::zeros(m + n, m + n);
    augmented.view_mut((0, 0), (m, m)).copy_from(&(a * h));
    augmented.view_mut((0, m), (m, n)).copy_from(&(b_u * h));
    let e = augmented.exp();
    let phi = e.view((0, 0), (m, m)).into_owned();
    let gamma = e.view((0, m), (m, n)).into_owned();
    Ok(phi - gamma * f)
}

/// The flexible-joint plant at rest, `ẋ = A x` for `x = [δq; δθ; δq̇; δθ̇]` with no torque
/// command: links `H* q̈ = K(θ − q) + D(θ̇ − q̇)`, motors `B_m θ̈ = −K(θ − q) − (D + D_θ)(θ̇ − q̇)`.
pub fn flexible_plant_matrix(h_star: &DMatrix<f64>, j: &LinearJoints) -> Result<DMatrix<f64>, LinearizationError> {
    let n = h_star.nrows();
    if [&j.stiffness, &j.damping, &j.motor_inertia, &j.motor_damping].iter().any(|v| v.len() != n) {
        return Err(LinearizationError::Size(format!("the joint parameters need {n} values each")));
    }
    let h_inv = h_star.clone().cholesky().ok_or(LinearizationError::Singular("H*"))?.inverse();
    let k = DMatrix::from_diagonal(&DVector::from_column_slice(&j.stiffness));
    let d = DMatrix::from_diagonal(&DVector::from_column_slice(&j.damping));
    let dm = DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| j.damping[i] + j.motor_damping[i]));
    let b_inv = DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| 1.0 / j.motor_inertia[i]));
    let mut a = DMatrix::zeros(4 * n, 4 * n);
    a.view_mut((0, 2 * n), (2 * n, 2 * n)).fill_with_identity();
    let hk = &h_inv * &k;
    let hd = &h_inv * &d;
    a.view_mut((2 * n, 0), (n, n)).copy_from(&(-&hk));
    a.view_mut((2 * n, n), (n, n)).copy_from(&hk);
    a.view_mut((2 * n, 2 * n), (n, n)).copy_from(&(-&hd));
    a.view_mut((2 * n, 3 * n), (n, n)).copy_from(&hd);
    let bk = &b_inv * &k;
    let bd = &b_inv * &dm;
    a.view_mut((3 * n, 0), (n, n)).copy_from(&bk);
    a.view_mut((3 * n, n), (n, n)).copy_from(&(-&bk));
    a.view_mut((3 * n, 2 * n), (n, n)).copy_from(&bd);
    a.view_mut((3 * n, 3 * n), (n, n)).copy_from(&(-&bd));
    Ok(a)
}

/// The eigenvalues of a real square matrix (bounded work: the QR iteration's deflation threshold
/// is relaxed until it converges, 1e-14 to 1e-10, which leaves them good to ~1e-10 of its norm).
pub fn eigenvalues(m: &DMatrix<f64>) -> Result<DVector<Complex<f64>>, LinearizationError> {
    [1e-14, 1e-13, 1e-12, 1e-11, 1e-10]
        .into_iter()
        .find_map(|eps| nalgebra::linalg::Schur::try_new(m.clone(), eps, 10_000))
        .map(|s| s.complex_eigenvalues())
        .ok_or(LinearizationError::NoConvergence)
}

/// The modes of `phi` (a closed-loop matrix of period h): neutral ones counted apart, the
/// others least damped first, each with how much it moves the flange (`j_star`, 6×n: the first
/// n state rows are δq).
pub fn margins(phi: &DMatrix<f64>, j_star: &DMatrix<f64>, h: f64) -> Result<Margins, LinearizationError> {
    let eigenvalues = eigenvalues(phi)?;
    let neutral = eigenvalues.iter().filter(|l| (*l - Complex::new(1.0, 0.0)).norm() < NEUTRAL).count();
    let mut modes: Vec<Mode> = eigenvalues
        .iter()
        .filter(|l| (*l - Complex::new(1.0, 0.0)).norm() >= NEUTRAL)
        // A complex pair is one mode: keep the one with Im λ ≥ 0.
        .filter(|l| l.im >= 0.0)
        .map(|&l| Mode { flange_participation: flange_participation(phi, j_star, l), ..Mode::of(l, h) })
        .collect();
    modes.sort_by(|a, b| a.damping_ratio.total_cmp(&b.damping_ratio));
    Ok(Margins { neutral, modes })
}

/// ‖J* v_q‖ / (‖J*‖ ‖v_q‖) of the eigenvector v of `phi` at `lambda`, by two steps of inverse
/// iteration from a fixed start (deterministic). 0 when v_q vanishes.
fn flange_participation(phi: &DMatrix<f64>, j_star: &DMatrix<f64>, lambda: Complex<f64>) -> f64 {
    let m = phi.nrows();
    let n = j_star.ncols();
    // Shifted off λ by a little, so that the solve is regular and amplifies v.
    let shift = lambda + Complex::new(1e-10 * (1.0 + lambda.norm()), 1e-10);
    let a = phi.map(|x| Complex::new(x, 0.0)) - DMatrix::<Complex<f64>>::identity(m, m) * shift;
    let lu = a.lu();
    let mut v = DVector::from_fn(m, |i, _| Complex::new(1.0 + (i as f64 * 0.618).fract(), 0.0));
    for _ in 0..2 {
        match lu.solve(&v) {
            Some(x) if x.iter().all(|c| c.re.is_finite() && c.im.is_finite()) => v = &x / Complex::new(x.norm(), 0.0),
            _ => return 1.0,
        }
    }
    let vq = v.rows(0, n).into_owned();
    let norm_q = vq.norm();
    let norm_j = j_star.norm();
    if norm_q == 0.0 || norm_j == 0.0 {
        return 0.0;
    }
    let jv = j_star.map(|x| Complex::new(x, 0.0)) * vq;
    jv.norm() / (norm_j * norm_q)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Six joints that move the flange's six axes one each (J* = I) on inertia m: six copies of
    /// the sampled PD loop of a double integrator, whose discrete poles are known in closed form.
    fn axes(m: f64, kp: f64, kd: f64, h: f64) -> DMatrix<f64> {
        let law =
            LinearLaw { kind: LinearLawKind::JacobianTranspose, kp: [kp; 6], kd: [kd; 6], null_space_damping: 1.0 };
        closed_loop_matrix(&(DMatrix::identity(6, 6) * m), &DMatrix::identity(6, 6), None, &law, h).unwrap()
    }

    #[test]
    fn a_sampled_pd_on_one_inertia_has_the_closed_form_poles() {
        let (m, kp, kd, h) = (2.0, 50.0, 4.0, 1e-3);
        let phi = axes(m, kp, kd, h);
        // Double integrator under ZOH: Φ = [[1, h], [0, 1]], Γ = [h²/2m; h/m]; the null-space
        // damping does nothing (N = 0 for a square J*).
        let expected = [1.0 - kp * h * h / (2.0 * m), h - kd * h * h / (2.0 * m), -kp * h / m, 1.0 - kd * h / m];
        let got = [phi[(0, 0)], phi[(0, 6)], phi[(6, 0)], phi[(6, 6)]];
        for (g, e) in got.iter().zip(expected) {
            assert!((g - e).abs() < 1e-14, "{got:?} vs {expected:?}");
        }
        let margins = margins(&phi, &DMatrix::identity(6, 6), h).unwrap();
        // Continuous equivalent close to ω = √(kp/m) = 5, ζ = kd / (2 √(kp m)) = 0.2 (h ≪ 1/ω).
        let mode = margins.least_damped().unwrap();
        assert!((mode.natural_frequency - 5.0).abs() < 0.01, "{mode:?}");
        assert!((mode.damping_ratio - 0.2).abs() < 0.01, "{mode:?}");
        assert!(margins.is_stable());
    }

    /// Damping too strong for the sample period (kd h / m > 2) is unstable, as the discrete
    /// poles say: λ = 1 − kd h / m.
    #[test]
    fn damping_too_strong_for_the_period_is_unstable() {
        let margins = margins(&axes(1.0, 0.0, 5000.0, 1e-3), &DMatrix::identity(6, 6), 1e-3).unwrap();
        // The positions are neutral (kp = 0): one per axis.
        assert_eq!(margins.neutral, 6);
        assert!((margins.largest_magnitude() - 4.0).abs() < 1e-9, "{margins:?}");
        assert!(!margins.is_stable());
    }

    /// Six independent joints (H* = m I): the passive joint mode is ω² = K (1/B + 1/m); with the
    /// torque controller's shaped inertia B_θ it is K (1/B_θ + 1/m), and its damping D_θ adds
    /// −D_θ/(2 B_θ)·(…) to the decay: the plant matrix holds the joint equations of the module doc.
    #[test]
    fn the_joint_modes_of_the_plant_matrix_are_the_two_mass_modes() {
        let (m, k, b, shaped) = (2.0, 5000.0, 0.5, 0.1);
        let joints = |motor_inertia: f64, motor_damping: f64| LinearJoints {
            stiffness: vec![k; 6],
            damping: vec![0.0; 6],
            motor_inertia: vec![motor_inertia; 6],
            motor_damping: vec![motor_damping; 6],
        };
        let h = DMatrix::identity(6, 6) * m;
        for (bm, expected) in [(b, k * (1.0 / b + 1.0 / m)), (shaped, k * (1.0 / shaped + 1.0 / m))] {
            let a = flexible_plant_matrix(&h, &joints(bm, 0.0)).unwrap();
            let fastest = eigenvalues(&a).unwrap().iter().map(|s| s.norm()).fold(0.0, f64::max);
            assert!((fastest - expected.sqrt()).abs() < 1e-9 * expected.sqrt(), "{fastest} vs {}", expected.sqrt());
        }
        // Damping on the motor only: the joint mode decays; the rigid-body modes (s = 0, a
        // double root that rounding splits by ~1e-8) stay near 0.
        let a = flexible_plant_matrix(&h, &joints(shaped, 2.0)).unwrap();
        let modes = eigenvalues(&a).unwrap();
        let joint_modes: Vec<_> = modes.iter().filter(|s| s.norm() > 1.0).collect();
        assert_eq!(joint_modes.len(), 12, "{modes}");
        assert!(joint_modes.iter().all(|s| s.re < -1.0), "each joint's pair decays: {modes}");
    }
}
