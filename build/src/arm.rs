//! `fmu-build --urdf`: the servicer FMU of any serial arm (docs/arms.md).
//!
//! The outer run (this module) reads and checks the URDF, works out the arm's defaults (the
//! rule of docs/arms.md, the URDF's `<dynamics>`, then the `--parameters` TOML) and writes an arm
//! file: Rust constants that `build.rs` of the library includes when `FFS_ARM` names it. A
//! second fmu-build, compiled for that arm, then checks the defaults as the FMU will, builds
//! the shared library and packs the .fmu ([`package_arm`]). Nothing is written to `target/fmu`
//! unless every step succeeds.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use free_floating_servicer::dynamics::crba::crba;
use free_floating_servicer::dynamics::jacobian::flange_jacobian;
use free_floating_servicer::dynamics::kinematics::forward_kinematics;
use free_floating_servicer::robot::urdf::{read_urdf_file, Chain};
use free_floating_servicer::robot::{Data, JointKind, Model};
use nalgebra::{DMatrix, SVector, UnitQuaternion, Vector3};

/// The most joints an arm may have: each size is its own monomorphized build, and this bounds
/// the work a URDF can ask for.
pub const MAX_JOINTS: usize = 16;

/// The shipped arm's URDF: its reach scales the default manoeuvre for another arm.
const SHIPPED_URDF: &str = include_str!("../../resources/servicer.urdf");
/// The shipped arm's initial posture (src/robot/shipped_arm.rs), where its flange inertia is
/// taken for the JT gain rule.
const SHIPPED_Q0: [f64; 7] = [0.0, 0.6, 0.0, -1.2, 0.0, 0.6, 0.0];
/// The shipped arm's manoeuvre: displacement (m), rotation (rad), start and duration (s).
const SHIPPED_MANEUVER: ([f64; 3], f64, f64, f64) = ([0.15, 0.10, -0.10], 0.349, 1.0, 8.0);
/// The shipped arm's Cartesian gains (the paper's tables) and null-space damping.
const JT_KP: [f64; 6] = [1000.0, 1000.0, 1000.0, 200.0, 200.0, 200.0];
const JT_KD: [f64; 6] = [25.0, 25.0, 25.0, 4.0, 4.0, 4.0];
/// The joint-mode rule (docs/arms.md).
const JOINT_MODE_FREQUENCY_HZ: f64 = 30.0;
const JOINT_MODE_DAMPING_RATIO: f64 = 0.1;
/// The largest ω h the automatic integration step leaves a joint mode: the shipped arm's
/// highest mode at 1 ms (docs/model.md §3).
const JOINT_MODE_OMEGA_H: f64 = 0.9;
/// The least ratio of a joint's stiffness to the stiffness the Cartesian law puts on it.
const STIFFNESS_OVER_LAW: f64 = 10.0;
/// The least motor inertia of a revolute (kg·m²) and a prismatic (kg) joint: 25 times the
/// control period (1 ms) times the Cartesian damping the joint's motor carries (4 N·m·s/rad,
/// 25 N·s/m), the ratio of the shipped arm's wrist (B = 0.1 kg·m²). The motor is what the
/// sampled controller drives; lighter, its damping term would be unstable at that period.
const MIN_MOTOR_INERTIA: (f64, f64) = (0.1, 0.625);

/// What `fmu-build --urdf` was asked for.
#[derive(Clone, Debug, Default)]
pub struct Request {
    pub urdf: PathBuf,
    pub name: String,
    pub base: Option<String>,
    pub end_effector: Option<String>,
    pub parameters: Option<PathBuf>,
}

/// Every value an arm file holds, by the FMU variable it is the start value of.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmValues {
    pub n: usize,
    pub prismatic: Vec<bool>,
    pub values: BTreeMap<&'static str, Vec<f64>>,
    /// Where each value came from ("rule", "URDF <dynamics>", "arm.toml"), for the report.
    pub sources: BTreeMap<&'static str, &'static str>,
    /// σ_min(J*) at q0, for the report.
    pub sigma_min: f64,
    /// The highest joint-mode frequency at q0 (rad/s) and the automatic step bound that
    /// resolves it (`Arm::joint_mode_step`).
    pub joint_mode_frequency: f64,
    pub joint_mode_step: f64,
}

/// The start values an arm file sets: (variable, length: 0 = one per joint).
const KEYS: &[(&str, usize)] = &[
    ("joint.stiffness", 0),
    ("joint.damping", 0),
    ("motor.inertia", 0),
    ("q0", 0),
    ("friction.coulomb", 0),
    ("friction.viscous", 0),
    ("jt.Kp", 6),
    ("jt.Kd", 6),
    ("id.Kp", 6),
    ("id.Kd", 6),
    ("id.M", 6),
    ("nullSpaceDamping", 1),
    ("maneuver.displacement", 3),
    ("maneuver.rotation", 1),
    ("maneuver.start", 1),
    ("maneuver.duration", 1),
];

/// Parses `--urdf PATH --name NAME [--base LINK] [--end-effector LINK] [--parameters TOML]`
/// (the arguments after `--urdf`'s detection); `args` is the whole argument list.
pub fn parse_request(args: &[String]) -> Result<Request, String> {
    let mut r = Request::default();
    let mut urdf = None;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let (flag, inline) = match a.split_once('=') {
            Some((f, v)) if f.starts_with("--") => (f, Some(v.to_string())),
            _ => (a.as_str(), None),
        };
        let mut value = || inline.clone().or_else(|| it.next().cloned()).ok_or(format!("{flag} needs a value"));
        match flag {
            "--urdf" => urdf = Some(PathBuf::from(value()?)),
            "--name" => r.name = value()?,
            "--base" => r.base = Some(value()?),
            "--end-effector" => r.end_effector = Some(value()?),
            "--parameters" => r.parameters = Some(PathBuf::from(value()?)),
            other => {
                return Err(format!(
                    "unknown argument {other:?} with --urdf; expected --name NAME [--base LINK] \
                     [--end-effector LINK] [--parameters arm.toml]"
                ))
            }
        }
    }
    r.urdf = urdf.ok_or("--urdf needs a path")?;
    check_name(&r.name)?;
    Ok(r)
}

/// A model name is a `modelIdentifier`: a C identifier (it names the shared library and the
/// .fmu), and not one of the shipped models (whose .fmu it would replace).
pub fn check_name(name: &str) -> Result<(), String> {
    let mut chars = name.chars();
    let ok = chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
        && name.len() <= 64;
    if !ok {
        return Err(format!(
            "--name {name:?}: expected a C identifier of at most 64 characters (letters, digits, _; not \
             starting with a digit): it is the FMU's modelIdentifier"
        ));
    }
    if ["FreeFloatingServicer", "TumblingTarget", "BaseEmulator"].contains(&name) {
        return Err(format!("--name {name}: the name of a shipped model; choose another"));
    }
    Ok(())
}

/// The URDF's file name as the FMU's `resources/` will hold it (the `urdf` parameter's start
/// value): its base name, which must be a plain name.
fn resource_name(path: &Path) -> Result<String, String> {
    let name = path.file_name().and_then(|n| n.to_str()).unwrap_or("");
    let plain = !name.is_empty()
        && name.len() <= 128
        && name.chars().all(|c| c.is_ascii_alphanumeric() || "._-".contains(c))
        && !name.starts_with('.');
    if !plain {
        return Err(format!(
            "{}: the URDF's file name must be plain (letters, digits, '.', '_', '-'): it is stored in the FMU's \
             resources/ under that name",
            path.display()
        ));
    }
    Ok(name.to_string())
}

/// Reads the URDF as the FMU will (the chain to `end_effector`, or the default flange rule).
pub fn read_chain(text: &str, file: &str, end_effector: Option<&str>) -> Result<Chain, String> {
    let chain = match end_effector {
        Some(link) => Chain::to_end_effector(text, file, link),
        None => Chain::from_urdf_str(text, file),
    }
    .map_err(|e| e.to_string())?;
    match chain.dof() {
        0 => Err(format!("{file}: the chain has no movable joint: there is no arm to build an FMU for")),
        n if n > MAX_JOINTS => Err(format!("{file}: the chain has {n} movable joints, more than {MAX_JOINTS}")),
        _ => Ok(chain),
    }
}

/// The chain's length: the distance along its joint origins and the flange (m), an upper bound
/// of the reach, by which the default manoeuvre is scaled.
fn chain_length(chain: &Chain) -> f64 {
    chain.joints.iter().map(|j| j.origin_translation.norm()).sum::<f64>() + chain.flange_translation.norm()
}

/// How many postures the q0 rule samples before refining the best (docs/arms.md).
const POSTURE_SAMPLES: usize = 256;
/// The margin the q0 rule keeps from each joint limit, as a fraction of the range.
const POSTURE_LIMIT_MARGIN: f64 = 0.1;

/// The arm at a posture, as the defaults rule sees it (base free, at rest).
struct Posture {
    /// The diagonal of the joint-space inertia H_m: the inertia each joint moves with the other
    /// joints held (the motor inertia rule).
    inertia_diagonal: Vec<f64>,
    /// The generalized Jacobian J* = J_m − J_b H_b⁻¹ H_bm (eq. 5), 6×n: the flange's motion per
    /// joint rate with the base free.
    j_star: DMatrix<f64>,
    /// The generalized inertia H* = H_m − H_bmᵀ H_b⁻¹ H_bm (n×n).
    h_star: DMatrix<f64>,
}

impl Posture {
    /// The smallest singular value of J*: the distance to a dynamic singularity that the
    /// controllers see (`singularity.sigmaMin`).
    fn sigma_min(&self) -> f64 {
        self.j_star.singular_values().iter().cloned().fold(f64::INFINITY, f64::min)
    }

    /// The least inertia the flange shows to a force and to a torque: 1 / the largest eigenvalue
    /// of the linear and the angular block of the mobility J* H*⁻¹ J*ᵀ (kg, kg·m²).
    fn flange_inertia(&self) -> (f64, f64) {
        let Some(c) = self.h_star.clone().cholesky() else { return (0.0, 0.0) };
        let mobility = &self.j_star * c.solve(&self.j_star.transpose());
        let least = |k: usize| {
            let block = mobility.view((k, k), (3, 3)).into_owned();
            1.0 / block.symmetric_eigenvalues().iter().cloned().fold(f64::MIN_POSITIVE, f64::max)
        };
        (least(0), least(3))
    }

    /// The highest frequency (rad/s) of the joint modes with stiffness `k` and motor inertia `b`:
    /// links H* q̈ = K (θ − q), motors B θ̈ = −K (θ − q), the base free (docs/model.md §3).
    fn highest_joint_mode(&self, k: &[f64], b: &[f64]) -> f64 {
        let n = k.len();
        let mut mass = DMatrix::zeros(2 * n, 2 * n);
        let mut stiffness = DMatrix::zeros(2 * n, 2 * n);
        mass.view_mut((0, 0), (n, n)).copy_from(&self.h_star);
        for i in 0..n {
            mass[(n + i, n + i)] = b[i];
            stiffness[(i, i)] = k[i];
            stiffness[(n + i, n + i)] = k[i];
            stiffness[(i, n + i)] = -k[i];
            stiffness[(n + i, i)] = -k[i];
        }
        let Some(l) = mass.cholesky() else { return f64::INFINITY };
        let l = l.l();
        let Some(l_inv) = l.clone().try_inverse() else { return f64::INFINITY };
        let symmetric = &l_inv * stiffness * l_inv.transpose();
        symmetric.symmetric_eigenvalues().iter().cloned().fold(0.0, f64::max).sqrt()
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
fn q0_rule(chain: &Chain) -> Result<Vec<f64>, String> {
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
fn posture_at(chain: &Chain, q0: &[f64]) -> Result<Posture, String> {
    let mut out = None;
    postures(chain, &mut |eval| out = Some(eval(q0)))?;
    out.ok_or_else(|| "no posture evaluated".to_string())
}

/// The defaults of the rule of docs/arms.md, then the URDF's `<dynamics>`, then `overrides`
/// (the parsed `--parameters` file).
pub fn arm_values(chain: &Chain, overrides: &BTreeMap<String, Vec<f64>>) -> Result<ArmValues, String> {
    let n = chain.dof();
    let prismatic: Vec<bool> = chain.joints.iter().map(|j| j.kind == JointKind::Prismatic).collect();
    let mut values: BTreeMap<&'static str, Vec<f64>> = BTreeMap::new();
    let mut sources: BTreeMap<&'static str, &'static str> = BTreeMap::new();
    let mut put = |key: &'static str, v: Vec<f64>, source: &'static str| {
        values.insert(key, v);
        sources.insert(key, source);
    };
    // q0: the best-conditioned posture (the rule), unless the TOML gives one.
    let q0 = match overrides.get("q0") {
        Some(q0) => q0.clone(),
        None => q0_rule(chain)?,
    };
    put("q0", q0.clone(), "rule");
    check_length("q0", &q0, n)?;
    let posture = posture_at(chain, &q0)?;
    let shipped = Chain::from_urdf_str(SHIPPED_URDF, "servicer.urdf").map_err(|e| e.to_string())?;
    // JT gains: the paper's, scaled down (force and torque blocks apart) by how much lighter
    // this arm's flange is than the shipped arm's at q0: the sampled damping Kd·h/m stays where
    // the paper has it (docs/arms.md).
    let (m_lin, m_rot) = posture.flange_inertia();
    let (s_lin, s_rot) = posture_at(&shipped, &SHIPPED_Q0)?.flange_inertia();
    let scale = [(m_lin / s_lin).min(1.0), (m_rot / s_rot).min(1.0)];
    let rule_kp: Vec<f64> = (0..6).map(|i| JT_KP[i] * scale[i / 3]).collect();
    put("jt.Kp", rule_kp.clone(), "rule");
    put("jt.Kd", (0..6).map(|i| JT_KD[i] * scale[i / 3]).collect(), "rule");
    let jt_kp = match overrides.get("jt.Kp") {
        Some(v) if v.len() == 1 => vec![v[0]; 6],
        Some(v) => v.clone(),
        None => rule_kp,
    };
    check_length("jt.Kp", &jt_kp, 6)?;
    // B: the inertia the joint moves (H_m,ii at q0), at least what the controller's damping
    // needs at the control period. K: the joint's mode, its motor against its link with the
    // other joints held (inertia B H/(B + H)), at 30 Hz, but at least 10 times the stiffness the
    // Cartesian law puts on the joint (diag J*ᵀ Kp J*): the law feeds back the link side through
    // the spring. D: 10 % of critical on the mode's inertia.
    let h = &posture.inertia_diagonal;
    let w = 2.0 * std::f64::consts::PI * JOINT_MODE_FREQUENCY_HZ;
    let mut b = Vec::with_capacity(n);
    let (mut k, mut d) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for (i, j) in chain.joints.iter().enumerate() {
        let floor = if j.kind == JointKind::Prismatic { MIN_MOTOR_INERTIA.1 } else { MIN_MOTOR_INERTIA.0 };
        let bi = h[i].max(floor);
        let series = bi * h[i] / (bi + h[i]);
        let law: f64 = (0..6).map(|r| jt_kp[r] * posture.j_star[(r, i)].powi(2)).sum();
        let ki = (series * w * w).max(STIFFNESS_OVER_LAW * law);
        b.push(bi);
        k.push(ki);
        d.push(2.0 * JOINT_MODE_DAMPING_RATIO * (ki * series).sqrt());
    }
    put("joint.stiffness", k, "rule");
    put("joint.damping", d, "rule");
    put("motor.inertia", b, "rule");
    let has_dynamics = chain.joints.iter().any(|j| j.friction != 0.0 || j.damping != 0.0);
    let dynamics = if has_dynamics { "URDF <dynamics>" } else { "rule" };
    put("friction.coulomb", chain.joints.iter().map(|j| j.friction).collect(), dynamics);
    put("friction.viscous", chain.joints.iter().map(|j| j.damping).collect(), dynamics);
    put("id.Kp", vec![40.0; 6], "rule");
    put("id.Kd", vec![13.0; 6], "rule");
    put("id.M", vec![1.0; 6], "rule");
    put("nullSpaceDamping", vec![1.0], "rule");
    let scale = chain_length(chain) / chain_length(&shipped);
    let (d, rotation, start, duration) = SHIPPED_MANEUVER;
    put("maneuver.displacement", d.iter().map(|x| x * scale).collect(), "rule");
    put("maneuver.rotation", vec![rotation], "rule");
    put("maneuver.start", vec![start], "rule");
    put("maneuver.duration", vec![duration], "rule");
    for (key, v) in overrides {
        let (name, len) = KEYS.iter().find(|(k, _)| k == key).ok_or_else(|| unknown_key(key))?;
        let len = if *len == 0 { n } else { *len };
        let v = if v.len() == 1 && len > 1 { vec![v[0]; len] } else { v.clone() };
        check_length(name, &v, len)?;
        put(name, v, "arm.toml");
    }
    for (key, v) in &values {
        if let Some(x) = v.iter().find(|x| !x.is_finite()) {
            return Err(format!("{key}: {x} is not finite"));
        }
    }
    let joint_mode_frequency = posture.highest_joint_mode(&values["joint.stiffness"], &values["motor.inertia"]);
    // The longest divisor of 1 ms with ω h ≤ 0.9, where the shipped arm's highest mode sits.
    let joint_mode_step = 1e-3 / (joint_mode_frequency * 1e-3 / JOINT_MODE_OMEGA_H).ceil().max(1.0);
    Ok(ArmValues {
        n,
        prismatic,
        values,
        sources,
        sigma_min: posture.sigma_min(),
        joint_mode_frequency,
        joint_mode_step,
    })
}

fn unknown_key(key: &str) -> String {
    let known: Vec<&str> = KEYS.iter().map(|(k, _)| *k).collect();
    format!("--parameters: unknown key {key:?}; expected the FMU variables {}", known.join(", "))
}

fn check_length(key: &str, v: &[f64], len: usize) -> Result<(), String> {
    if v.len() != len {
        return Err(format!("--parameters: {key} has {} values, expected {len} (or one for all)", v.len()));
    }
    Ok(())
}

/// The `--parameters` TOML: FMU variable names as (dotted) keys, each a number or an array of
/// numbers, e.g. `q0 = [0, -1.57, 1.57, 0, 1.57, 0]` and `joint.stiffness = 8000`.
pub fn parse_parameters(text: &str, file: &str) -> Result<BTreeMap<String, Vec<f64>>, String> {
    if text.len() > 1 << 20 {
        return Err(format!("{file}: more than 1 MiB"));
    }
    let table: toml::Table = text.parse().map_err(|e| format!("{file}: {e}"))?;
    let mut out = BTreeMap::new();
    fn walk(prefix: &str, table: &toml::Table, out: &mut BTreeMap<String, Vec<f64>>, file: &str) -> Result<(), String> {
        for (k, v) in table {
            let key = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
            let number = |v: &toml::Value| match v {
                toml::Value::Float(x) => Some(*x),
                toml::Value::Integer(i) => Some(*i as f64),
                _ => None,
            };
            match v {
                toml::Value::Table(t) if prefix.is_empty() => walk(&key, t, out, file)?,
                toml::Value::Array(a) => {
                    let xs: Option<Vec<f64>> = a.iter().map(number).collect();
                    out.insert(key.clone(), xs.ok_or(format!("{file}: {key}: expected numbers"))?);
                }
                other => {
                    let x = number(other).ok_or(format!("{file}: {key}: expected a number or an array of numbers"))?;
                    out.insert(key, vec![x]);
                }
            }
        }
        Ok(())
    }
    walk("", &table, &mut out, file)?;
    for key in out.keys() {
        if !KEYS.iter().any(|(k, _)| k == key) {
            return Err(format!("{file}: {}", unknown_key(key)));
        }
    }
    Ok(out)
}

/// A Rust `f64` literal of `x` (finite) that reads back to the same bits.
fn literal(x: f64) -> String {
    let s = format!("{x:?}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

fn array(v: &[f64]) -> String {
    format!("[{}]", v.iter().map(|&x| literal(x)).collect::<Vec<_>>().join(", "))
}

/// The arm file: the constants of `src/robot/arm.rs` for this arm. `urdf_copy` is the absolute
/// path of the URDF copy it embeds.
pub fn arm_source(name: &str, urdf_file: &str, urdf_copy: &Path, end_effector: &str, v: &ArmValues) -> String {
    let get = |k: &str| array(&v.values[k]);
    let one = |k: &str| literal(v.values[k][0]);
    let prismatic = format!("[{}]", v.prismatic.iter().map(|p| p.to_string()).collect::<Vec<_>>().join(", "));
    let description = format!(
        "Free-floating servicer satellite with the {}-dof arm of {urdf_file} (flexible joints) and a Cartesian \
         impedance controller (fmu-build --urdf)",
        v.n
    );
    format!(
        "// Written by `fmu-build --urdf` (docs/arms.md): the arm of {urdf_file:?}. Do not edit.\n\
         pub const NJ: usize = {n};\n\
         pub const ARM: Arm = Arm {{\n    \
         model_name: {name:?},\n    description: {description:?},\n    urdf_file: {urdf_file:?},\n    \
         urdf: include_str!({copy:?}),\n    end_effector: {end_effector:?},\n    prismatic: {prismatic},\n    \
         stiffness: {k},\n    damping: {d},\n    motor_inertia: {b},\n    q0: {q0},\n    coulomb: {fc},\n    \
         viscous: {fv},\n    jt_kp: {jkp},\n    jt_kd: {jkd},\n    id_kp: {ikp},\n    id_kd: {ikd},\n    \
         id_m: {im},\n    null_space_damping: {nd},\n    maneuver_displacement: {md},\n    \
         maneuver_rotation: {mr},\n    maneuver_start: {ms},\n    maneuver_duration: {mt},\n    \
         joint_mode_step: {js},\n}};\n",
        n = v.n,
        copy = urdf_copy.display().to_string(),
        k = get("joint.stiffness"),
        d = get("joint.damping"),
        b = get("motor.inertia"),
        q0 = get("q0"),
        fc = get("friction.coulomb"),
        fv = get("friction.viscous"),
        jkp = get("jt.Kp"),
        jkd = get("jt.Kd"),
        ikp = get("id.Kp"),
        ikd = get("id.Kd"),
        im = get("id.M"),
        nd = one("nullSpaceDamping"),
        md = get("maneuver.displacement"),
        mr = one("maneuver.rotation"),
        ms = one("maneuver.start"),
        mt = one("maneuver.duration"),
        js = literal(v.joint_mode_step),
    )
}

/// What the outer run prepared: the arm file to build with, and the report to print.
pub struct Prepared {
    pub arm_file: PathBuf,
    pub report: Vec<String>,
}

/// Reads and checks everything of `request`, and writes the arm folder `dir` (the arm file and
/// the URDF copy it embeds). Fails, naming the link, joint or key, on anything the FMU could
/// not take; then nothing is written.
pub fn prepare(request: &Request, dir: &Path) -> Result<Prepared, String> {
    let file = resource_name(&request.urdf)?;
    let label = request.urdf.display().to_string();
    let text = read_urdf_file(&request.urdf, &label).map_err(|e| e.to_string())?;
    let chain = read_chain(&text, &label, request.end_effector.as_deref())?;
    if let Some(base) = &request.base {
        let root = &chain.base.name;
        if base != root {
            return Err(format!(
                "--base {base}: the base must be the URDF's root link '{root}' (re-rooting the tree at another \
                 link is not supported yet)"
            ));
        }
    }
    let overrides = match &request.parameters {
        Some(p) => {
            let t = std::fs::read_to_string(p).map_err(|e| format!("{}: {e}", p.display()))?;
            parse_parameters(&t, &p.display().to_string())?
        }
        None => BTreeMap::new(),
    };
    let values = arm_values(&chain, &overrides)?;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let copy = dir.join(&file);
    std::fs::write(&copy, &text).map_err(|e| format!("{}: {e}", copy.display()))?;
    let copy = copy.canonicalize().map_err(|e| format!("{}: {e}", copy.display()))?;
    let source = arm_source(&request.name, &file, &copy, request.end_effector.as_deref().unwrap_or(""), &values);
    let arm_file = dir.join("arm.rs");
    std::fs::write(&arm_file, source).map_err(|e| format!("{}: {e}", arm_file.display()))?;
    let mut report = vec![format!(
        "{}: {} joints from '{}' to '{}' ({}), {:.2} kg",
        file,
        values.n,
        chain.base.name,
        chain.flange_name,
        chain
            .joints
            .iter()
            .map(|j| format!("{} {}", j.name, if j.kind == JointKind::Prismatic { "prismatic" } else { "revolute" }))
            .collect::<Vec<_>>()
            .join(", "),
        chain.base.mass + chain.links.iter().map(|l| l.mass).sum::<f64>()
    )];
    report.extend(chain.warnings.iter().map(|w| format!("warning: {w}")));
    report.push("mesh files the URDF references are not read: the dynamics need only <inertial> and joints".into());
    let efforts: Vec<String> =
        chain.joints.iter().map(|j| if j.effort > 0.0 { format!("{}", j.effort) } else { "-".into() }).collect();
    report.push(format!("<limit effort> per joint (reported, not enforced): [{}]", efforts.join(", ")));
    for (key, v) in &values.values {
        report.push(format!("{key} = {} ({})", array(v), values.sources[key]));
    }
    report.push(format!("smallest singular value of J* at q0: {:.3}", values.sigma_min));
    report.push(format!(
        "highest joint mode at q0: {:.0} Hz; the automatic integration step with flexible joints is at most {:e} s",
        values.joint_mode_frequency / (2.0 * std::f64::consts::PI),
        values.joint_mode_step
    ));
    Ok(Prepared { arm_file, report })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_read_back_to_the_same_bits() {
        for x in [0.0, 1.0, -2.5, 0.1, 1.0 / 3.0, 1e-7, 35530.575843921685, 1e20, 5e-324] {
            let s = literal(x);
            assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
            assert!(s.contains('.') || s.contains('e'), "{s} is not a float literal");
        }
    }

    #[test]
    fn the_rule_reproduces_the_shipped_arms_figures() {
        // The shipped arm's own values, against what docs/model.md §3 says of them: its joint
        // modes reach 141 Hz, resolved at 1 ms (ω h = 0.89), so its step bound is 1 ms.
        use free_floating_servicer::robot::arm::ARM;
        let shipped = Chain::from_urdf_str(SHIPPED_URDF, "servicer.urdf").unwrap();
        assert_eq!(SHIPPED_Q0, ARM.q0);
        let posture = posture_at(&shipped, &SHIPPED_Q0).unwrap();
        let w = posture.highest_joint_mode(&ARM.stiffness, &ARM.motor_inertia);
        assert!((w / (2.0 * std::f64::consts::PI) - 141.0).abs() < 0.5, "{} Hz", w / (2.0 * std::f64::consts::PI));
        // The JT gains rule leaves the shipped arm's gains unscaled, and its q0 is not singular.
        let values = arm_values(&shipped, &BTreeMap::from([("q0".to_string(), SHIPPED_Q0.to_vec())])).unwrap();
        assert_eq!(values.values["jt.Kp"], JT_KP.to_vec());
        assert_eq!(values.joint_mode_step, 1e-3);
        // The q0 rule finds a posture at least as well conditioned as the shipped one.
        let rule = arm_values(&shipped, &BTreeMap::new()).unwrap();
        assert!(rule.sigma_min >= values.sigma_min, "{} < {}", rule.sigma_min, values.sigma_min);
        let inside = shipped.joints.iter().zip(&rule.values["q0"]).all(|(j, q)| j.lower < *q && *q < j.upper);
        assert!(inside, "{:?}", rule.values["q0"]);
    }

    #[test]
    fn names_must_be_identifiers_and_not_shipped() {
        assert!(check_name("Ur5Servicer").is_ok());
        for bad in ["", "9arm", "my-arm", "a b", "FreeFloatingServicer", &"x".repeat(65)] {
            assert!(check_name(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn parameters_use_the_variable_names() {
        let p = parse_parameters("q0 = [0, 1.5]\njoint.stiffness = 8000\n[jt]\nKp = 500\n", "a.toml").unwrap();
        assert_eq!(p["q0"], vec![0.0, 1.5]);
        assert_eq!(p["joint.stiffness"], vec![8000.0]);
        assert_eq!(p["jt.Kp"], vec![500.0]);
        let e = parse_parameters("joint.stifness = 1", "a.toml").unwrap_err();
        assert!(e.contains("unknown key \"joint.stifness\""), "{e}");
        assert!(parse_parameters("q0 = \"x\"", "a.toml").unwrap_err().contains("q0: expected a number"));
        assert!(parse_parameters("q0 = [", "a.toml").is_err());
    }
}
