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

use free_floating_servicer::control::linearized::LinearJoints;
use free_floating_servicer::robot::urdf::{read_urdf_file, Chain};
use free_floating_servicer::robot::JointKind;

use crate::closed_loop::{self, LoopRow, CONTROL_PERIOD};
use crate::posture::{posture_at, q0_rule};
use crate::rules;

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
