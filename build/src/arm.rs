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

use free_floating_servicer::robot::urdf::{read_urdf_file, Chain};
use free_floating_servicer::robot::JointKind;

use crate::closed_loop::{self, CONTROL_PERIOD};
use crate::posture::posture_at;
pub use crate::values::{arm_values, parse_parameters, ArmValues};

/// The most joints an arm may have: each size is its own monomorphized build, and this bounds
/// the work a URDF can ask for.
pub const MAX_JOINTS: usize = 16;

/// What `fmu-build --urdf` was asked for.
#[derive(Clone, Debug, Default)]
pub struct Request {
    pub urdf: PathBuf,
    pub name: String,
    pub base: Option<String>,
    pub end_effector: Option<String>,
    pub parameters: Option<PathBuf>,
    /// `--allow-unstable`: write the FMU even if the closed-loop check finds an unstable loop.
    pub allow_unstable: bool,
    /// `--check-loop`: print the closed-loop check and build nothing.
    pub check_only: bool,
    /// `--period S`: the control period the check samples at (default 1 ms, the FMU's).
    pub period: Option<f64>,
}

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
            "--allow-unstable" => r.allow_unstable = true,
            "--check-loop" => r.check_only = true,
            "--period" => {
                let v = value()?;
                let h: f64 = v.parse().map_err(|_| format!("--period {v:?}: expected a number of seconds"))?;
                if !(h > 0.0 && h <= 1.0) {
                    return Err(format!("--period {h}: expected a control period in (0, 1] s"));
                }
                r.period = Some(h);
            }
            other => {
                return Err(format!(
                    "unknown argument {other:?} with --urdf; expected --name NAME [--base LINK] \
                     [--end-effector LINK] [--parameters arm.toml] [--allow-unstable] [--check-loop [--period S]]"
                ))
            }
        }
    }
    r.urdf = urdf.ok_or("--urdf needs a path")?;
    if r.check_only && r.name.is_empty() {
        r.name = "ClosedLoopCheck".into();
    }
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
         joint_mode_step: {js},\n    torque_control: {tc},\n    shaped_inertia: {bt},\n    torque_damping: {dt},\n    \
         torque_control_step: {ts},\n}};\n",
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
        tc = v.values["jointTorqueControl"][0] != 0.0,
        bt = get("torqueControl.motorInertia"),
        dt = get("torqueControl.damping"),
        ts = literal(v.torque_control_step),
    )
}

/// The file of the arm folder, and of the FMU's `resources/`, that holds the closed-loop table.
pub const LOOP_TABLE: &str = "closed_loop.md";

/// The FMU's `resources/closed_loop.md`: the check of its default values.
pub fn loop_document(name: &str, urdf_file: &str, values: &ArmValues) -> String {
    format!(
        "# {name}: the closed loop at q0\n\nThe arm of {urdf_file}, its default values, free floating, linearized at \
         q0 and sampled at {} ms (docs/arms.md, \"The closed-loop check\"). f is the damped frequency, ζ the damping \
         ratio of s = ln λ / h; neutral modes (λ = 1) are postures of the null space that no law restores.\n\n{}",
        CONTROL_PERIOD * 1e3,
        closed_loop::table(&values.loop_rows, CONTROL_PERIOD)
    )
}

/// What the outer run prepared: the arm file to build with, and the report to print.
pub struct Prepared {
    pub arm_file: PathBuf,
    pub report: Vec<String>,
}

/// The URDF of `request` read and checked, and the arm's values (rule, `<dynamics>`, TOML).
pub struct ReadArm {
    pub file: String,
    pub text: String,
    pub chain: Chain,
    pub values: ArmValues,
}

/// Reads and checks everything of `request`: the URDF, the chain, the base, the TOML; works out
/// the values and the closed-loop check. Writes nothing.
pub fn read_arm(request: &Request) -> Result<ReadArm, String> {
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
    let mut values = arm_values(&chain, &overrides)?;
    if let Some(period) = request.period {
        let posture = posture_at(&chain, &values.values["q0"])?;
        values.loop_rows = closed_loop::check(&posture, &values.values, period)?;
    }
    Ok(ReadArm { file, text, chain, values })
}

/// The closed-loop check's verdict on the defaults: an error naming the unstable loops unless
/// `allow_unstable`, and the warnings.
pub fn judge_loop(values: &ArmValues, allow_unstable: bool) -> Result<Vec<String>, String> {
    let mut warnings = Vec::new();
    let unstable: Vec<String> = values
        .loop_rows
        .iter()
        .filter(|r| r.is_judged() && !r.margins.is_stable())
        .map(|r| format!("{} (|λ| = {:.4})", r.label(), r.margins.largest_magnitude()))
        .collect();
    if !unstable.is_empty() {
        let what = format!("the closed loop at q0 is unstable with these values: {}", unstable.join(", "));
        if !allow_unstable {
            return Err(format!("{what}; no FMU written (--allow-unstable builds it anyway)"));
        }
        warnings.push(format!("warning: {what} (--allow-unstable)"));
    }
    for r in values.loop_rows.iter().filter(|r| r.is_judged() && r.margins.is_stable()) {
        if let Some(m) = r.margins.least_damped().filter(|m| m.damping_ratio < closed_loop::WARN_DAMPING_RATIO) {
            warnings.push(format!(
                "warning: {}: its least-damped mode ({:.1} Hz) has ζ = {:.3}, below {}",
                r.label(),
                m.frequency,
                m.damping_ratio,
                closed_loop::WARN_DAMPING_RATIO
            ));
        }
    }
    Ok(warnings)
}

/// Reads and checks everything of `request`, and writes the arm folder `dir` (the arm file, the
/// URDF copy it embeds and the closed-loop table). Fails, naming the link, joint, key or loop,
/// on anything the FMU could not take; then nothing is written.
pub fn prepare(request: &Request, dir: &Path) -> Result<Prepared, String> {
    let ReadArm { file, text, chain, values } = read_arm(request)?;
    let loop_warnings = judge_loop(&values, request.allow_unstable)?;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let copy = dir.join(&file);
    std::fs::write(&copy, &text).map_err(|e| format!("{}: {e}", copy.display()))?;
    let copy = copy.canonicalize().map_err(|e| format!("{}: {e}", copy.display()))?;
    let source = arm_source(&request.name, &file, &copy, request.end_effector.as_deref().unwrap_or(""), &values);
    let arm_file = dir.join("arm.rs");
    std::fs::write(&arm_file, source).map_err(|e| format!("{}: {e}", arm_file.display()))?;
    let loop_table = dir.join(LOOP_TABLE);
    std::fs::write(&loop_table, loop_document(&request.name, &file, &values))
        .map_err(|e| format!("{}: {e}", loop_table.display()))?;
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
    // The meshes, for the replay only (the dynamics need only <inertial> and joints).
    let meshes = crate::meshes::collect(&text, &request.urdf, &crate::meshes::ros_package_path()).unwrap_or_else(|e| {
        report.push(format!("warning: {e}: no mesh packed, the replay draws capsules"));
        crate::meshes::Meshes::default()
    });
    crate::meshes::write(&meshes, dir)?;
    report.extend(crate::meshes::report(&meshes));
    let efforts: Vec<String> =
        chain.joints.iter().map(|j| if j.effort > 0.0 { format!("{}", j.effort) } else { "-".into() }).collect();
    report.push(format!("<limit effort> per joint (reported, not enforced): [{}]", efforts.join(", ")));
    for (key, v) in &values.values {
        report.push(format!("{key} = {} ({})", array(v), values.sources[key]));
    }
    report.push(format!("smallest singular value of J* at q0: {:.3}", values.sigma_min));
    report.push(format!(
        "fastest joint mode at q0: {:.0} Hz passive, {:.0} Hz with the torque controller; the automatic integration \
         step with flexible joints is at most {:e} s and {:e} s",
        values.joint_mode_frequency / (2.0 * std::f64::consts::PI),
        values.torque_control_frequency / (2.0 * std::f64::consts::PI),
        values.joint_mode_step,
        values.torque_control_step
    ));
    report.push(format!("the closed loop at q0 (free floating, sampled at {} ms):", CONTROL_PERIOD * 1e3));
    report.extend(closed_loop::table(&values.loop_rows, CONTROL_PERIOD).lines().map(str::to_string));
    report.extend(loop_warnings);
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
    fn names_must_be_identifiers_and_not_shipped() {
        assert!(check_name("Ur5Servicer").is_ok());
        for bad in ["", "9arm", "my-arm", "a b", "FreeFloatingServicer", &"x".repeat(65)] {
            assert!(check_name(bad).is_err(), "{bad}");
        }
    }
}
