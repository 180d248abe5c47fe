//! The closed-loop check of `fmu-build --urdf` (docs/arms.md, "The closed-loop check"): the
//! sampled loop linearized at q0, free floating, for each Cartesian law on rigid and flexible
//! joints, with the arm's values ([`free_floating_servicer::control::linearized`]).

use std::collections::BTreeMap;

use free_floating_servicer::control::linearized::{
    closed_loop_matrix, margins, LinearJoints, LinearLaw, LinearLawKind, Margins,
};

use crate::posture::Posture;

/// The damping ratio below which the build warns: a mode at ζ = 0.05 rings for 3 periods per
/// e-fold, and a loop that rings after its manoeuvre has not settled (docs/arms.md).
pub const WARN_DAMPING_RATIO: f64 = 0.05;

/// The control period the check samples at when the values do not give one (s): the FMU's
/// default `controlPeriod`.
pub const CONTROL_PERIOD: f64 = 1e-3;

/// The joints of a row.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Joints {
    Rigid,
    /// Flexible, as the values set `jointTorqueControl`.
    Flexible,
    /// Flexible with `jointTorqueControl` switched from its value: shown, not judged.
    FlexibleSwitched {
        torque_control: bool,
    },
}

/// One row of the check: a law on rigid or flexible joints and its modes.
#[derive(Clone, Debug, PartialEq)]
pub struct LoopRow {
    pub law: LinearLawKind,
    pub joints: Joints,
    pub margins: Margins,
}

impl LoopRow {
    /// "JT rigid", "ID flexible", "JT flexible, torque control off", …
    pub fn label(&self) -> String {
        let law = match self.law {
            LinearLawKind::JacobianTranspose => "JT",
            LinearLawKind::InverseDynamics => "ID",
        };
        match self.joints {
            Joints::Rigid => format!("{law} rigid"),
            Joints::Flexible => format!("{law} flexible"),
            Joints::FlexibleSwitched { torque_control } => {
                format!("{law} flexible, torque control {}", if torque_control { "on" } else { "off" })
            }
        }
    }

    /// Whether the build judges this row: the loops of the values as given.
    pub fn is_judged(&self) -> bool {
        !matches!(self.joints, Joints::FlexibleSwitched { .. })
    }
}

fn six(values: &BTreeMap<&str, Vec<f64>>, key: &str) -> Result<[f64; 6], String> {
    values
        .get(key)
        .and_then(|v| <[f64; 6]>::try_from(v.as_slice()).ok())
        .ok_or_else(|| format!("{key}: expected 6 values"))
}

fn joints(values: &BTreeMap<&str, Vec<f64>>, key: &str, n: usize) -> Result<Vec<f64>, String> {
    values.get(key).filter(|v| v.len() == n).cloned().ok_or_else(|| format!("{key}: expected {n} values"))
}

/// Whether `jointTorqueControl` is on in `values`.
pub fn torque_control(values: &BTreeMap<&str, Vec<f64>>) -> bool {
    values.get("jointTorqueControl").is_some_and(|v| v.first().is_some_and(|x| *x != 0.0))
}

/// The flexible joints the law drives: B and D as given, or with the joint torque controller
/// (`torque_control`) the shaped inertia B_θ and the injected damping D_θ.
pub fn linear_joints(
    values: &BTreeMap<&str, Vec<f64>>,
    n: usize,
    torque_control: bool,
) -> Result<LinearJoints, String> {
    let (motor_inertia, motor_damping) = if torque_control {
        (joints(values, "torqueControl.motorInertia", n)?, joints(values, "torqueControl.damping", n)?)
    } else {
        (joints(values, "motor.inertia", n)?, vec![0.0; n])
    };
    Ok(LinearJoints {
        stiffness: joints(values, "joint.stiffness", n)?,
        damping: joints(values, "joint.damping", n)?,
        motor_inertia,
        motor_damping,
    })
}

/// The four rows (JT and ID, rigid and flexible) at `posture` with `values` (the FMU variables'
/// start values), sampled at `period`, and the two flexible ones with `jointTorqueControl`
/// switched, for comparison.
pub fn check(posture: &Posture, values: &BTreeMap<&str, Vec<f64>>, period: f64) -> Result<Vec<LoopRow>, String> {
    let n = posture.h_star.nrows();
    if n < 6 {
        return Ok(Vec::new());
    }
    let null_space_damping = values.get("nullSpaceDamping").and_then(|v| v.first().copied()).unwrap_or(0.0);
    let laws = [
        (LinearLawKind::JacobianTranspose, six(values, "jt.Kp")?, six(values, "jt.Kd")?),
        (LinearLawKind::InverseDynamics, six(values, "id.Kp")?, six(values, "id.Kd")?),
    ];
    let on = torque_control(values);
    let flexible = linear_joints(values, n, on)?;
    let switched = linear_joints(values, n, !on)?;
    let mut rows = Vec::new();
    for switch in [false, true] {
        for (kind, kp, kd) in &laws {
            let law = LinearLaw { kind: *kind, kp: *kp, kd: *kd, null_space_damping };
            let cases = match switch {
                false => vec![(Joints::Rigid, None), (Joints::Flexible, Some(&flexible))],
                true => vec![(Joints::FlexibleSwitched { torque_control: !on }, Some(&switched))],
            };
            for (joints, linear) in cases {
                let phi = closed_loop_matrix(&posture.h_star, &posture.j_star, linear, &law, period)
                    .map_err(|e| format!("the closed-loop check: {e}"))?;
                let margins =
                    margins(&phi, &posture.j_star, period).map_err(|e| format!("the closed-loop check: {e}"))?;
                rows.push(LoopRow { law: *kind, joints, margins });
            }
        }
    }
    Ok(rows)
}

/// The rows as a Markdown table: per loop the least-damped and the fastest mode (frequency,
/// damping ratio), the largest |λ| and the verdict.
pub fn table(rows: &[LoopRow], period: f64) -> String {
    let mut out = format!(
        "| loop | least damped: f (Hz), ζ | fastest: f (Hz), ζ | slowest at the flange: f (Hz), time constant (s) | slowest: time constant (s) | largest abs(λ) at h = {} ms | neutral | verdict |\n\
         |---|---|---|---|---|---|---|---|\n",
        period * 1e3
    );
    for r in rows {
        let m = &r.margins;
        let mode = |x: Option<&free_floating_servicer::control::linearized::Mode>| match x {
            Some(x) => format!("{:.2}, {:.3}", x.natural_frequency / (2.0 * std::f64::consts::PI), x.damping_ratio),
            None => "-".into(),
        };
        let slowest = m.slowest().map(|x| format!("{:.2}", x.time_constant(period))).unwrap_or("-".into());
        let at_flange = m
            .slowest_at_flange()
            .map(|x| {
                format!("{:.2}, {:.2}", x.natural_frequency / (2.0 * std::f64::consts::PI), x.time_constant(period))
            })
            .unwrap_or("-".into());
        out.push_str(&format!(
            "| {} | {} | {} | {} | {} | {:.6} | {} | {} |\n",
            r.label(),
            mode(m.least_damped()),
            mode(m.fastest()),
            at_flange,
            slowest,
            m.largest_magnitude(),
            m.neutral,
            verdict(m)
        ));
    }
    out
}

/// "stable", "lightly damped (ζ < 0.05)" or "UNSTABLE".
pub fn verdict(m: &Margins) -> &'static str {
    if !m.is_stable() {
        "UNSTABLE"
    } else if m.least_damped().is_some_and(|x| x.damping_ratio < WARN_DAMPING_RATIO) {
        "lightly damped"
    } else {
        "stable"
    }
}

/// The rows as JSON: per loop its label, stability, neutral count, largest |λ|, and every mode
/// (eigenvalue, frequency, damping ratio), least damped first.
pub fn json(rows: &[LoopRow], period: f64) -> String {
    let number = |x: f64| if x.is_finite() { format!("{x:e}") } else { "null".into() };
    let rows: Vec<String> = rows
        .iter()
        .map(|r| {
            let modes: Vec<String> = r
                .margins
                .modes
                .iter()
                .map(|m| {
                    format!(
                        "{{\"re\": {}, \"im\": {}, \"frequency\": {}, \"damping_ratio\": {}, \"natural_frequency\": {}, \"flange_participation\": {}}}",
                        number(m.eigenvalue.re),
                        number(m.eigenvalue.im),
                        number(m.frequency),
                        number(m.damping_ratio),
                        number(m.natural_frequency),
                        number(m.flange_participation)
                    )
                })
                .collect();
            format!(
                "{{\"loop\": \"{}\", \"judged\": {}, \"stable\": {}, \"verdict\": \"{}\", \"neutral\": {}, \"largest_magnitude\": {}, \"modes\": [{}]}}",
                r.label(),
                r.is_judged(),
                r.margins.is_stable(),
                verdict(&r.margins),
                r.margins.neutral,
                number(r.margins.largest_magnitude()),
                modes.join(", ")
            )
        })
        .collect();
    format!("{{\"period\": {}, \"rows\": [{}]}}", number(period), rows.join(", "))
}
