//! The values of an arm built by `fmu-build --urdf` (docs/arms.md, *Defaults*): the rule's,
//! then the URDF's `<dynamics>`, then the `--parameters` TOML, each by the FMU variable it is
//! the start value of, with the closed-loop check at q0.

use std::collections::BTreeMap;

use free_floating_servicer::robot::urdf::Chain;
use free_floating_servicer::robot::JointKind;

use crate::closed_loop::{self, LoopRow, CONTROL_PERIOD};
use crate::posture::{posture_at, q0_rule};
use crate::rules;

/// The shipped arm's URDF: its reach scales the default manoeuvre for another arm.
const SHIPPED_URDF: &str = include_str!("../../resources/servicer.urdf");
/// The shipped arm's initial posture (src/robot/shipped_arm.rs), where its flange inertia is
/// taken for the JT gain rule.
const SHIPPED_Q0: [f64; 7] = [0.0, 0.6, 0.0, -1.2, 0.0, 0.6, 0.0];
/// The shipped arm's manoeuvre: displacement (m), rotation (rad), start and duration (s).
const SHIPPED_MANEUVER: ([f64; 3], f64, f64, f64) = ([0.15, 0.10, -0.10], 0.349, 1.0, 8.0);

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
    /// The same with the joint torque controller's shaped motors (`Arm::torque_control_step`).
    pub torque_control_frequency: f64,
    pub torque_control_step: f64,
    /// The closed-loop check at q0 (JT and ID, rigid and flexible; none below 6 joints).
    pub loop_rows: Vec<LoopRow>,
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
    ("jointTorqueControl", 1),
    ("torqueControl.motorInertia", 0),
    ("torqueControl.damping", 0),
    ("maneuver.displacement", 3),
    ("maneuver.rotation", 1),
    ("maneuver.start", 1),
    ("maneuver.duration", 1),
];

/// The chain's length: the distance along its joint origins and the flange (m), an upper bound
/// of the reach, by which the default manoeuvre is scaled.
fn chain_length(chain: &Chain) -> f64 {
    chain.joints.iter().map(|j| j.origin_translation.norm()).sum::<f64>() + chain.flange_translation.norm()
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
    let shipped_posture = posture_at(&shipped, &SHIPPED_Q0)?;
    let given = |key: &str| -> Result<Option<Vec<f64>>, String> {
        match overrides.get(key) {
            Some(v) if v.len() == 1 => Ok(Some(vec![v[0]; 6])),
            Some(v) => check_length(key, v, 6).map(|_| Some(v.clone())),
            None => Ok(None),
        }
    };
    let null_space_damping = overrides.get("nullSpaceDamping").map_or(rules::NULL_SPACE_DAMPING, |v| v[0]);
    let torque_control = overrides.get("jointTorqueControl").map_or(rules::TORQUE_CONTROL, |v| v[0] != 0.0);
    let gains = rules::jt_gains(
        &posture,
        &shipped_posture,
        &prismatic,
        given("jt.Kp")?,
        given("jt.Kd")?,
        null_space_damping,
        torque_control,
    )?;
    put("jt.Kp", gains.kp.clone(), "rule");
    put("jt.Kd", gains.kd.clone(), "rule");
    let joints = rules::joints(&posture, &prismatic, &gains.kp, &gains.kd, null_space_damping)?;
    put("joint.stiffness", joints.stiffness, "rule");
    put("joint.damping", joints.damping, "rule");
    put("motor.inertia", joints.motor_inertia, "rule");
    put("jointTorqueControl", vec![f64::from(u8::from(rules::TORQUE_CONTROL))], "rule");
    put("torqueControl.motorInertia", joints.shaped_inertia, "rule");
    put("torqueControl.damping", joints.torque_damping, "rule");
    let has_dynamics = chain.joints.iter().any(|j| j.friction != 0.0 || j.damping != 0.0);
    let dynamics = if has_dynamics { "URDF <dynamics>" } else { "rule" };
    put("friction.coulomb", chain.joints.iter().map(|j| j.friction).collect(), dynamics);
    put("friction.viscous", chain.joints.iter().map(|j| j.damping).collect(), dynamics);
    put("id.Kp", vec![40.0; 6], "rule");
    put("id.Kd", vec![13.0; 6], "rule");
    put("id.M", vec![1.0; 6], "rule");
    put("nullSpaceDamping", vec![rules::NULL_SPACE_DAMPING], "rule");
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
    let passive = closed_loop::linear_joints(&values, n, false)?;
    let shaped = closed_loop::linear_joints(&values, n, true)?;
    let (joint_mode_frequency, joint_mode_step) = posture.joint_mode_step(&passive)?;
    let (torque_control_frequency, torque_control_step) = posture.joint_mode_step(&shaped)?;
    let loop_rows = closed_loop::check(&posture, &values, CONTROL_PERIOD)?;
    Ok(ArmValues {
        n,
        prismatic,
        values,
        sources,
        sigma_min: posture.sigma_min(),
        joint_mode_frequency,
        joint_mode_step,
        torque_control_frequency,
        torque_control_step,
        loop_rows,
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

#[cfg(test)]
mod tests {
    use super::*;
    use free_floating_servicer::control::linearized::LinearJoints;

    #[test]
    fn the_rule_reproduces_the_shipped_arms_figures() {
        // The shipped arm's own values, against what docs/model.md §3 says of them: its joint
        // modes reach 141 Hz, resolved at 1 ms (ω h = 0.89), so the step rule gives it its 1 ms.
        use free_floating_servicer::robot::arm::ARM;
        let shipped = Chain::from_urdf_str(SHIPPED_URDF, "servicer.urdf").unwrap();
        assert_eq!(SHIPPED_Q0, ARM.q0);
        let posture = posture_at(&shipped, &SHIPPED_Q0).unwrap();
        let passive = LinearJoints {
            stiffness: ARM.stiffness.to_vec(),
            damping: ARM.damping.to_vec(),
            motor_inertia: ARM.motor_inertia.to_vec(),
            motor_damping: vec![0.0; 7],
        };
        let (w, step) = posture.joint_mode_step(&passive).unwrap();
        assert!((w / (2.0 * std::f64::consts::PI) - 141.0).abs() < 0.5, "{} Hz", w / (2.0 * std::f64::consts::PI));
        assert_eq!(step, ARM.joint_mode_step);
        // The JT gains rule leaves the shipped arm's gains unscaled, and its q0 is not singular.
        let values = arm_values(&shipped, &BTreeMap::from([("q0".to_string(), SHIPPED_Q0.to_vec())])).unwrap();
        assert_eq!(values.values["jt.Kp"], rules::JT_KP.to_vec());
        assert_eq!(values.joint_mode_step, 1e-3);
        // The q0 rule finds a posture at least as well conditioned as the shipped one.
        let rule = arm_values(&shipped, &BTreeMap::new()).unwrap();
        assert!(rule.sigma_min >= values.sigma_min, "{} < {}", rule.sigma_min, values.sigma_min);
        let inside = shipped.joints.iter().zip(&rule.values["q0"]).all(|(j, q)| j.lower < *q && *q < j.upper);
        assert!(inside, "{:?}", rule.values["q0"]);
    }

    /// The shipped arm's torque controller (src/robot/shipped_arm.rs) is the rule's on its own
    /// joints and gains at its q0, and its step bound resolves the shaped modes.
    #[test]
    fn the_shipped_torque_controller_follows_the_rule() {
        use free_floating_servicer::robot::arm::ARM;
        let shipped = Chain::from_urdf_str(SHIPPED_URDF, "servicer.urdf").unwrap();
        let posture = posture_at(&shipped, &SHIPPED_Q0).unwrap();
        let law = free_floating_servicer::control::linearized::LinearLaw {
            kind: free_floating_servicer::control::linearized::LinearLawKind::JacobianTranspose,
            kp: ARM.jt_kp,
            kd: ARM.jt_kd,
            null_space_damping: ARM.null_space_damping,
        };
        let (_, f_d) =
            free_floating_servicer::control::linearized::feedback(&posture.h_star, &posture.j_star, &law).unwrap();
        let (mut bt, mut dt) = (Vec::new(), Vec::new());
        for i in 0..7 {
            let floor = rules::MOTOR_DAMPING_PERIODS * CONTROL_PERIOD * f_d[(i, i)];
            let (b, d) = rules::torque_controller(
                posture.inertia_diagonal[i],
                ARM.motor_inertia[i],
                ARM.stiffness[i],
                ARM.damping[i],
                floor,
            );
            bt.push(b);
            dt.push(d);
        }
        let shaped = LinearJoints {
            stiffness: ARM.stiffness.to_vec(),
            damping: ARM.damping.to_vec(),
            motor_inertia: bt.clone(),
            motor_damping: dt.clone(),
        };
        let (w, step) = posture.joint_mode_step(&shaped).unwrap();
        eprintln!(
            "shipped torque controller: B_theta {bt:?} D_theta {dt:?} fastest {} Hz step {step}",
            w / 6.283185307179586
        );
        let close = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 0.005 * y.abs().max(1e-3));
        assert!(close(&ARM.shaped_inertia, &bt), "{:?} vs {bt:?}", ARM.shaped_inertia);
        assert!(close(&ARM.torque_damping, &dt), "{:?} vs {dt:?}", ARM.torque_damping);
        assert_eq!(ARM.torque_control_step, step);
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
