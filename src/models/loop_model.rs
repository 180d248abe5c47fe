//! What the models that build a loop from the servicer's URDF share (the servicer's closed loop,
//! the base emulator): the built-in arm ([`builtin_arm`], parsed once per library load), the
//! robot model read from the `urdf` parameter ([`load_robot`], cached by path), and the restore of a loop that the FMI layer does not save ([`LoopModel`],
//! [`restore_loop`]).

use std::path::PathBuf;

use crate::fmu::{cache, ModelError, ModelLog, RestoreContext, StateReader};
use crate::robot::arm::ARM;
use crate::robot::{JointKind, Model};
use crate::Error;

/// The default URDF's file name in `resources/`: the arm this build is for.
pub const DEFAULT_URDF: &str = ARM.urdf_file;

/// The built-in arm: the URDF packed into this build, parsed once per library load
/// ([`crate::fmu::cache`], freed at unload) and copied into each instance.
pub(crate) fn builtin_arm() -> Model {
    Model::clone(&cache::get_or_init("built-in arm", Model::built_arm))
}

/// An error of the model as the importer sees it: its message.
pub(crate) fn err(e: impl std::fmt::Display) -> ModelError {
    ModelError::error(e.to_string())
}

/// The robot model named by `urdf` in the resources folder `resource_dir`, cached by path in
/// `cache` (shared by the models that read the servicer's URDF). The shipped default's known
/// finding (link 4) is an event; a user URDF's findings are warnings.
pub(crate) fn load_robot(
    resource_dir: Option<&std::path::Path>,
    urdf: &str,
    builtin: &Model,
    cache: &mut Option<(PathBuf, Model)>,
    log: &dyn ModelLog,
) -> Result<Model, ModelError> {
    let path = match resource_dir {
        None if urdf == DEFAULT_URDF => {
            log.event(&format!("no fmuResourceLocation given: using the built-in copy of {DEFAULT_URDF}"));
            return Ok(builtin.clone());
        }
        // Which names may be opened: the one rule of crate::robot::urdf (README "URDF files").
        dir => crate::robot::urdf::resolve_urdf_path(dir, urdf).map_err(err)?,
    };
    if let Some((p, m)) = cache {
        if *p == path {
            return Ok(m.clone());
        }
    }
    let model = Model::from_arm_urdf_file(&path).map_err(err)?;
    let label = crate::robot::urdf::shown_path(&path.to_string_lossy());
    // The variable table declares each joint's units (rad and N·m, or m and N) for its kind.
    for (i, j) in model.joints.iter().enumerate() {
        let prismatic = j.kind == JointKind::Prismatic;
        if prismatic != ARM.prismatic[i] {
            let (is, built) = if prismatic { ("prismatic", "revolute") } else { ("revolute", "prismatic") };
            return Err(err(Error::urdf(
                &label,
                format!("joint '{}'", crate::robot::urdf::shown(&j.name)),
                format!(
                    "is {is}: this FMU is built for an arm whose joint {} is {built} (its variables carry that \
                     joint's units); an arm with other joint kinds needs an FMU built for it (fmu-build --urdf)",
                    i + 1
                ),
            )));
        }
    }
    let is_shipped = model.joints == builtin.joints
        && model.links == builtin.links
        && model.base == builtin.base
        && model.flange_translation == builtin.flange_translation;
    for w in &model.warnings {
        if is_shipped {
            log.event(&format!("{w} (the shipped paper data, accepted as documented)"));
        } else {
            log.warning(w);
        }
    }
    *cache = Some((path, model.clone()));
    Ok(model)
}

/// A model around a loop that it builds from its parameters (the servicer's closed loop, the
/// base emulator). The FMI layer saves and restores the parameters and inputs; the loop saves
/// what they do not determine, and [`restore_loop`] restores it.
pub(crate) trait LoopModel {
    /// Whose clock a mismatch names, e.g. "the loop's".
    const CLOCK: &'static str;
    /// Builds the loop from the parameters as set (at t = 0), keeping the inputs.
    fn rebuild(&mut self, log: &dyn ModelLog) -> Result<(), ModelError>;
    /// The loop runs from now on (initialization ended, or an initialized state is restored).
    fn set_initialized(&mut self);
    /// Reads what the loop saved; returns its clock: the time since the start and the grid step.
    fn read_loop(&mut self, input: &mut StateReader<'_>) -> crate::Result<(f64, f64)>;
}

/// The `FmuModel::load_state` of a [`LoopModel`]: nothing before initialization; after,
/// the loop rebuilt, its saved state read and its clock checked against the FMI state's.
/// Returns whether the loop was restored.
pub(crate) fn restore_loop<M: LoopModel>(
    m: &mut M,
    input: &mut StateReader<'_>,
    ctx: &RestoreContext<'_>,
) -> Result<bool, ModelError> {
    if !ctx.initialized {
        return Ok(false);
    }
    m.rebuild(ctx.log)?;
    m.set_initialized();
    let (time, step) = m.read_loop(input).map_err(err)?;
    check_restored_time(M::CLOCK, time, step, ctx)?;
    Ok(true)
}

/// A restored model's own clock (time since the start, `model_time`) must match the FMI
/// state's, to the communication-point tolerance of the grid `step`.
fn check_restored_time(what: &str, model_time: f64, step: f64, ctx: &RestoreContext<'_>) -> Result<(), ModelError> {
    let expected = ctx.time - ctx.start_time;
    let tol = 1e-6 * step + 16.0 * f64::EPSILON * ctx.time.abs().max(1.0);
    if (model_time - expected).abs() > tol {
        return Err(err(format!(
            "{what} time {model_time} s does not match the state's time {expected} s since the start"
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The FMU's variables say rad and N·m for every joint: a 7-joint URDF with a prismatic joint
    /// is refused by name, which the model reader alone accepts.
    #[test]
    fn a_prismatic_joint_is_refused_by_this_fmu() {
        let dir = std::env::temp_dir().join(format!("ffs-prismatic-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let text = ARM.urdf.replacen("name=\"joint3\" type=\"revolute\"", "name=\"joint3\" type=\"prismatic\"", 1);
        assert_ne!(text, ARM.urdf);
        std::fs::write(dir.join("rail.urdf"), &text).unwrap();
        assert!(Model::<7>::from_urdf_str(&text, "rail.urdf").is_ok());
        let e =
            load_robot(Some(&dir), "rail.urdf", &Model::built_arm(), &mut None, &crate::fmu::log::NullLog).unwrap_err();
        std::fs::remove_dir_all(&dir).ok();
        let m = format!("{e:?}");
        assert!(m.contains("joint 'joint3'") && m.contains("is prismatic"), "{m}");
    }
}
