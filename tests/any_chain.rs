//! The dynamics on chains of any length: seeded random serial arms of 1, 6, 9 and 12 joints
//! (revolute about coordinate and general axes, continuous, prismatic, with fixed links lumped
//! in between), written as URDF text and read by the loader, then checked by invariants that
//! hold for any rigid chain: H symmetric positive definite, RNEA = H ν̇ + b, ½ νᵀHν = Σ ½ VᵀIV,
//! the base rows of Hν are the momentum, J against finite differences of the flange pose, and
//! the momentum of the torque-free chain conserved along a motion. The ABA is still written for
//! the shipped arm's 7 joints (a generic one slows the control period, `docs/model.md` §1):
//! it is checked against RNEA on a random 7-joint arm with prismatic joints.

mod common;

use common::{rng, uniform};
use free_floating_servicer::dynamics::aba::{aba, FloatingBase};
use free_floating_servicer::dynamics::centroidal::{kinetic_energy, momentum};
use free_floating_servicer::dynamics::crba::crba;
use free_floating_servicer::dynamics::jacobian::flange_jacobian;
use free_floating_servicer::dynamics::kinematics::{forward_kinematics, forward_velocities};
use free_floating_servicer::dynamics::rnea::{nonlinear_effects, rnea};
use free_floating_servicer::robot::urdf::Chain;
use free_floating_servicer::robot::{Data, JointKind, Model};
use nalgebra::{SVector, UnitQuaternion, Vector3, Vector6};
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// A random serial arm of `n` movable joints on a 150 kg base, as URDF text. Links weigh
/// 0.5–5 kg with COM offsets up to 0.1 m and principal moments that satisfy the triangle
/// inequality, turned by a random rotation; joint origins up to 0.3 m away with random rpy.
/// Joint k is prismatic when k % 4 == 2, continuous when k % 4 == 3, else revolute; axes
/// alternate between ±coordinate axes and general directions; every third link has a fixed
/// child (lumped into it), and the last carries a fixed `flange`.
fn random_arm_urdf(n: usize, seed: u64) -> String {
    let mut r = rng(seed);
    let f = |r: &mut ChaCha8Rng, h: f64| r.gen_range(-h..h);
    let inertial = |r: &mut ChaCha8Rng, mass: f64| {
        let (a, b): (f64, f64) = (r.gen_range(0.2..1.0), r.gen_range(0.2..1.0));
        let c = r.gen_range((a - b).abs() + 0.05..a + b);
        let scale = mass * 0.01;
        let rot = UnitQuaternion::from_scaled_axis(uniform::<3>(r, 2.0)).to_rotation_matrix().into_inner();
        let i = rot * nalgebra::Matrix3::from_diagonal(&Vector3::new(a, b, c)) * scale * rot.transpose();
        format!(
            r#"<inertial><origin xyz="{} {} {}"/><mass value="{mass}"/><inertia ixx="{}" ixy="{}" ixz="{}" iyy="{}" iyz="{}" izz="{}"/></inertial>"#,
            f(r, 0.1),
            f(r, 0.1),
            f(r, 0.1),
            i[(0, 0)],
            i[(0, 1)],
            i[(0, 2)],
            i[(1, 1)],
            i[(1, 2)],
            i[(2, 2)]
        )
    };
    let origin = |r: &mut ChaCha8Rng| {
        format!(
            r#"<origin xyz="{} {} {}" rpy="{} {} {}"/>"#,
            f(r, 0.3),
            f(r, 0.3),
            f(r, 0.3),
            f(r, 1.5),
            f(r, 1.5),
            f(r, 1.5)
        )
    };
    let mut s = String::from("<robot name=\"random_arm\">\n");
    s += &format!("<link name=\"base\">{}</link>\n", inertial(&mut r, 150.0));
    let mut parent = "base".to_string();
    for k in 1..=n {
        let child = format!("link{k}");
        let kind = match k % 4 {
            2 => "prismatic",
            3 => "continuous",
            _ => "revolute",
        };
        let axis = if k % 2 == 0 {
            let mut a = [0.0; 3];
            a[k % 3] = if k % 3 == 1 { -1.0 } else { 1.0 };
            format!("{} {} {}", a[0], a[1], a[2])
        } else {
            let a = uniform::<3>(&mut r, 1.0).normalize();
            format!("{} {} {}", a.x, a.y, a.z)
        };
        let mass = r.gen_range(0.5..5.0);
        s += &format!("<link name=\"{child}\">{}</link>\n", inertial(&mut r, mass));
        s += &format!(
            "<joint name=\"joint{k}\" type=\"{kind}\"><parent link=\"{parent}\"/><child link=\"{child}\"/>{}<axis xyz=\"{axis}\"/><limit lower=\"-3\" upper=\"3\" effort=\"50\" velocity=\"2\"/></joint>\n",
            origin(&mut r)
        );
        parent = child;
        if k % 3 == 0 {
            let fixed = format!("link{k}_cover");
            let mass = r.gen_range(0.1..1.0);
            s += &format!("<link name=\"{fixed}\">{}</link>\n", inertial(&mut r, mass));
            s += &format!(
                "<joint name=\"joint{k}_cover\" type=\"fixed\"><parent link=\"{parent}\"/><child link=\"{fixed}\"/>{}</joint>\n",
                origin(&mut r)
            );
        }
    }
    s += "<link name=\"flange\"/>\n";
    s += &format!(
        "<joint name=\"flange_joint\" type=\"fixed\"><parent link=\"{parent}\"/><child link=\"flange\"/>{}</joint>\n",
        origin(&mut r)
    );
    s + "</robot>\n"
}

fn arm<const N: usize>(seed: u64) -> Model<N> {
    Model::<N>::from_urdf_str(&random_arm_urdf(N, seed), "random_arm.urdf").unwrap()
}

/// A random state: c ∈ ±1 m, any attitude, q ∈ ±2, ν_b ∈ ±0.5, q̇ ∈ ±1.5.
#[derive(Clone, Copy)]
struct State<const N: usize, const V: usize> {
    c: Vector3<f64>,
    rot: UnitQuaternion<f64>,
    q: SVector<f64, N>,
    nu: SVector<f64, V>,
}

fn random_state<const N: usize, const V: usize>(r: &mut ChaCha8Rng) -> State<N, V> {
    let c = uniform::<3>(r, 1.0);
    let rot = UnitQuaternion::from_scaled_axis(uniform::<3>(r, 2.5));
    let q = uniform::<N>(r, 2.0);
    let mut nu = SVector::<f64, V>::zeros();
    nu.fixed_rows_mut::<6>(0).copy_from(&uniform::<6>(r, 0.5));
    nu.fixed_rows_mut::<N>(6).copy_from(&uniform::<N>(r, 1.5));
    State { c, rot, q, nu }
}

fn kinematics<const N: usize, const V: usize>(model: &Model<N>, s: &State<N, V>) -> Data<N, V> {
    let mut d = Data::<N, V>::default();
    forward_kinematics(model, &mut d, &s.c, &s.rot, &s.q);
    d
}

/// Every invariant on `cases` random states of the random arm of N joints from `seed`.
///
/// Bounds, relative to each quantity's scale: 1e-14 for the symmetry of H; 1e-12 for identities that two exact O(n)
/// algorithms satisfy in double precision (a few hundred flops each, ~1e-14 observed); 1e-9
/// for ABA(RNEA(ν̇)) = ν̇, which loses cond(H) ≲ 1e5 of these chains; 1e-7 for central
/// differences with step 1e-6 (truncation ~1e-12, round-off ~1e-10 on values of order 1).
fn check_arm<const N: usize, const V: usize>(seed: u64, cases: usize) {
    let model = arm::<N>(seed);
    assert_eq!(model.joints.len(), N);
    let mut r = rng(seed + 1);
    let g = Vector3::new(0.3, -9.81, 0.5);
    for case in 0..cases {
        let s = random_state::<N, V>(&mut r);
        let mut d = kinematics(&model, &s);
        let h = crba(&mut d);
        let scale = h.amax();
        // The joint rows are mirrored exactly; the base block is built a column at a time, so
        // it is symmetric to round-off (a few ε of its largest entry).
        let asymmetry = (h - h.transpose()).amax() / scale;
        assert!(asymmetry < 1e-14, "N = {N}, case {case}: H − Hᵀ = {asymmetry:e}");
        assert!(h.cholesky().is_some(), "N = {N}, case {case}: H is not positive definite");

        // RNEA(ν, ν̇) − b(ν) = H ν̇.
        let nu_dot = uniform::<V>(&mut r, 3.0);
        let q_full = rnea(&mut d, &s.nu, &nu_dot, &g, &Vector6::zeros());
        let b = nonlinear_effects(&mut d, &s.nu, &g);
        let e = (q_full - b - h * nu_dot).amax() / (scale * nu_dot.amax()).max(b.amax());
        assert!(e < 1e-12, "N = {N}, case {case}: RNEA − b − Hν̇ = {e:e}");

        // Energy and momentum from the bodies' twists against H.
        forward_velocities(&mut d, &s.nu);
        let t = kinetic_energy(&d);
        let e = (t - 0.5 * s.nu.dot(&(h * s.nu))).abs() / t;
        assert!(e < 1e-12, "N = {N}, case {case}: ½νᵀHν − T = {e:e}");
        let hnu = h * s.nu;
        let p = Vector3::new(hnu[0], hnu[1], hnu[2]);
        let l_c = Vector3::new(hnu[3], hnu[4], hnu[5]);
        let m = momentum(&d);
        // Hν's base rows hold the angular momentum about the base COM c; `momentum` about the origin.
        let l_o = l_c + s.c.cross(&p);
        let expected = Vector6::new(p.x, p.y, p.z, l_o.x, l_o.y, l_o.z);
        let e = (m - expected).amax() / expected.amax();
        assert!(e < 1e-12, "N = {N}, case {case}: momentum − base rows of Hν = {e:e}");

        // J against central differences of the flange pose along the motion ν.
        let jac = flange_jacobian(&d);
        let eps = 1e-6;
        let pose_at = |t: f64| {
            let moved = State::<N, V> {
                c: s.c + Vector3::new(s.nu[0], s.nu[1], s.nu[2]) * t,
                rot: UnitQuaternion::from_scaled_axis(Vector3::new(s.nu[3], s.nu[4], s.nu[5]) * t) * s.rot,
                q: s.q + s.nu.fixed_rows::<N>(6) * t,
                nu: s.nu,
            };
            let dd = kinematics(&model, &moved);
            (dd.flange_position, UnitQuaternion::from_matrix(&dd.flange_rotation))
        };
        let (plus, minus) = (pose_at(eps), pose_at(-eps));
        let v = (plus.0 - minus.0) / (2.0 * eps);
        let w = (plus.1 * minus.1.inverse()).scaled_axis() / (2.0 * eps);
        let twist = jac * s.nu;
        let e = (twist - Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)).amax() / twist.amax().max(1.0);
        assert!(e < 1e-7, "N = {N}, case {case}: Jν − finite difference of the flange pose = {e:e}");
    }
}

/// Momentum of the torque-free chain (no gravity, no wrench) along 0.5 s of RK4 at 0.5 ms, with
/// ν̇ solved from H ν̇ = −b (CRBA, RNEA): the physics keeps [P; L] constant, the integrator to
/// O(h⁴); 1e-9 of |[P; L]| is far below what a wrong coupling term (an error of order 1) would
/// give.
fn check_momentum<const N: usize, const V: usize>(seed: u64) {
    let model = arm::<N>(seed);
    let mut r = rng(seed + 2);
    let s0 = random_state::<N, V>(&mut r);
    let derivative = |x: &(Vector3<f64>, UnitQuaternion<f64>, SVector<f64, N>, SVector<f64, V>)| {
        let mut d = Data::<N, V>::default();
        forward_kinematics(&model, &mut d, &x.0, &x.1, &x.2);
        let b = nonlinear_effects(&mut d, &x.3, &Vector3::zeros());
        let a = crba(&mut d).cholesky().unwrap().solve(&-b);
        (x.3, a)
    };
    let advance = |x: &(Vector3<f64>, UnitQuaternion<f64>, SVector<f64, N>, SVector<f64, V>),
                   k: &SVector<f64, V>,
                   a: &SVector<f64, V>,
                   h: f64| {
        (
            x.0 + Vector3::new(k[0], k[1], k[2]) * h,
            UnitQuaternion::from_scaled_axis(Vector3::new(k[3], k[4], k[5]) * h) * x.1,
            x.2 + k.fixed_rows::<N>(6) * h,
            x.3 + a * h,
        )
    };
    let momentum_of = |x: &(Vector3<f64>, UnitQuaternion<f64>, SVector<f64, N>, SVector<f64, V>)| {
        let mut d = Data::<N, V>::default();
        forward_kinematics(&model, &mut d, &x.0, &x.1, &x.2);
        forward_velocities(&mut d, &x.3);
        momentum(&d)
    };
    let mut x = (s0.c, s0.rot, s0.q, s0.nu);
    let start = momentum_of(&x);
    let h = 5e-4;
    for _ in 0..1000 {
        // RK4 with the attitude moved along each stage's ω (a Lie-group step of the same order).
        let (k1, a1) = derivative(&x);
        let (k2, a2) = derivative(&advance(&x, &k1, &a1, h / 2.0));
        let (k3, a3) = derivative(&advance(&x, &k2, &a2, h / 2.0));
        let (k4, a4) = derivative(&advance(&x, &k3, &a3, h));
        let k = (k1 + k2 * 2.0 + k3 * 2.0 + k4) / 6.0;
        let a = (a1 + a2 * 2.0 + a3 * 2.0 + a4) / 6.0;
        x = advance(&x, &k, &a, h);
    }
    let drift = (momentum_of(&x) - start).norm() / start.norm();
    assert!(drift < 1e-9, "N = {N}: momentum drift {drift:e} over 0.5 s");
}

/// ABA(RNEA(ν̇)) = ν̇ on a random 7-joint arm with two prismatic joints and a continuous one:
/// 1e-9 of ν̇'s scale allows for cond(H) ≲ 1e5 of these chains.
#[test]
fn aba_inverts_rnea_on_a_random_arm_of_the_shipped_size() {
    let model = arm::<7>(107);
    assert_eq!(model.joints.iter().filter(|j| j.kind == JointKind::Prismatic).count(), 2);
    let mut r = rng(108);
    let g = Vector3::new(0.3, -9.81, 0.5);
    for case in 0..20 {
        let s = random_state::<7, 13>(&mut r);
        let mut d = kinematics(&model, &s);
        let nu_dot = uniform::<13>(&mut r, 3.0);
        let fe = uniform::<6>(&mut r, 5.0);
        let q = rnea(&mut d, &s.nu, &nu_dot, &g, &fe);
        let (root, tau) = FloatingBase::split(&q);
        let back = aba(&mut d, &s.nu, &root, &tau, &g, &fe).unwrap();
        let e = (back - nu_dot).amax() / nu_dot.amax();
        assert!(e < 1e-9, "case {case}: ABA(RNEA(ν̇)) − ν̇ = {e:e}");
    }
}

#[test]
fn a_one_joint_arm_keeps_every_invariant() {
    check_arm::<1, 7>(101, 20);
    check_momentum::<1, 7>(101);
}

#[test]
fn six_nine_and_twelve_joint_arms_keep_every_invariant() {
    check_arm::<6, 12>(106, 20);
    check_arm::<9, 15>(109, 20);
    check_arm::<12, 18>(112, 20);
    check_momentum::<6, 12>(106);
    check_momentum::<12, 18>(112);
}

#[test]
fn the_random_arms_have_the_joint_kinds_asked_for() {
    let model = arm::<12>(112);
    let prismatic = model.joints.iter().filter(|j| j.kind == JointKind::Prismatic).count();
    assert_eq!(prismatic, 3, "joints 2, 6 and 10 slide");
    assert_eq!(model.joints[2].upper, f64::INFINITY, "joint 3 is continuous");
    // Links 3, 6, 9 and 12 carry a lumped cover.
    let chain = Chain::from_urdf_str(&random_arm_urdf(12, 112), "random_arm.urdf").unwrap();
    assert_eq!(chain.dof(), 12);
}

/// A prismatic joint slides its child along the axis: with every other joint held, the flange
/// moves by exactly Δq·a, and turns not at all.
#[test]
fn a_prismatic_joint_translates_the_flange_along_its_axis() {
    let model = arm::<6>(106);
    let k = 1; // joint 2 is prismatic
    assert_eq!(model.joints[k].kind, JointKind::Prismatic);
    let mut r = rng(7);
    let s = random_state::<6, 12>(&mut r);
    let d0 = kinematics(&model, &s);
    let mut moved = State::<6, 12> { q: s.q, ..s };
    moved.q[k] += 0.25;
    let d1 = kinematics(&model, &moved);
    // The joint's axis in the inertial frame is its motion subspace's linear part.
    let axis = d0.joint_subspace[k].fixed_rows::<3>(0).into_owned();
    assert!((axis.norm() - 1.0).abs() < 1e-15 && d0.joint_subspace[k].fixed_rows::<3>(3).amax() == 0.0);
    assert!((d1.flange_position - d0.flange_position - axis * 0.25).amax() < 1e-14);
    assert!((d1.flange_rotation - d0.flange_rotation).amax() < 1e-15);
}

#[test]
fn a_chain_of_another_size_is_refused_with_its_count() {
    let err = Model::<7>::from_urdf_str(&random_arm_urdf(6, 3), "six.urdf").unwrap_err().to_string();
    assert!(err.contains("expected a chain of 7 movable joints") && err.contains("found 6"), "{err}");
}
