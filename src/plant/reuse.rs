//! What a step may reuse of what was computed at its start state (`docs/model.md` §3, *The
//! first stage*, and *Reuse by construction*): the forward kinematics of a configuration
//! ([`Kinematics`]), H factored there ([`FactoredInertia`]), a derivative with its input
//! ([`Derivative`]). Each is a value that only the plant makes, and each carries what it was
//! made from (the configuration or the state, bit for bit, and the model): the plant checks
//! that before it uses one, so a stale or foreign one is never used, only computed again.

use crate::dynamics::reduced::BaseElimination;
use crate::plant::spring_modes::SpringModes;
use crate::plant::state::Q;
use crate::plant::{BaseMode, PlantInput, PlantState, StateVector};
use crate::robot::{VectorJ, NJ};

/// How the derivative at a step's start (the first stage, and [`Plant::derivative`]) gets ν̇.
/// With the joint-mode term it is always [`FirstStage::FromFactor`]: H is factored there anyway.
///
/// [`Plant::derivative`]: crate::plant::Plant::derivative
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FirstStage {
    /// The ABA: nothing needs H factored.
    #[default]
    Aba,
    /// Eq. 1 solved with H factored at the state ([`FactoredInertia`]; `docs/model.md` §3, *The
    /// first stage*): RNEA and substitutions, cheaper than the ABA when a controller hands the
    /// factor over; otherwise the plant factors H itself (CRBA, reduced dynamics, Cholesky).
    FromFactor,
}

/// The configuration of a state (the base position and attitude as stored, the joint angles):
/// what the forward kinematics and H depend on. Compared bit for bit.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Configuration {
    base: [f64; 7],
    q: VectorJ,
}

impl Configuration {
    pub(crate) fn of(state: &PlantState) -> Self {
        let mut base = [0.0; 7];
        base.copy_from_slice(&state.0.as_slice()[..7]);
        Configuration { base, q: state.0.fixed_rows::<NJ>(Q).into_owned() }
    }

    pub(crate) fn is(&self, other: &Configuration) -> bool {
        same_bits(&self.base, &other.base) && same_bits(self.q.as_slice(), other.q.as_slice())
    }
}

/// Which plant, which filling of its workspace and which of its models a value was made from:
/// the plant's identity (unique in the process: a new plant or a clone gets a new one, so a
/// value of another plant is never taken for one of this), the workspace's generation (each
/// forward kinematics and each change of model is a new one) and the model's (each change of
/// model, a grasp or its roll-back, is a new one).
#[derive(Debug, PartialEq, Eq)]
pub(crate) struct Generations {
    pub(crate) plant: u64,
    pub(crate) workspace: u64,
    pub(crate) model: u64,
}

impl Generations {
    /// The generations of a new plant.
    pub(crate) fn new() -> Self {
        static PLANTS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
        let plant = PLANTS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        Generations { plant, workspace: 0, model: 0 }
    }

    /// The model's identity: this plant's, and which of its models.
    pub(crate) fn model(&self) -> ModelId {
        ModelId { plant: self.plant, model: self.model }
    }
}

/// A clone is another plant: what was made for the original is not taken for the clone's.
impl Clone for Generations {
    fn clone(&self) -> Self {
        Generations::new()
    }
}

/// Which plant's model a value was computed with ([`Generations::model`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct ModelId {
    plant: u64,
    model: u64,
}

/// Proof that the plant's workspace holds the forward kinematics of one configuration of its
/// current model: returned only by [`Plant::forward_kinematics`] (and the calls that run it),
/// and taken by every plant function that reads poses. It is valid until the workspace is
/// filled again; a plant function given one that is not valid any more refuses it (or, where it
/// is a hint, as in [`StepStart::kinematics`], computes the kinematics again).
///
/// [`Plant::forward_kinematics`]: crate::plant::Plant::forward_kinematics
#[derive(Clone, Copy, Debug)]
pub struct Kinematics {
    pub(crate) plant: u64,
    pub(crate) generation: u64,
    pub(crate) configuration: Configuration,
}

/// The two factorizations of eq. 1's H.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Factor {
    /// M = H* (eq. 2) and the factor of H_b with H_b⁻¹ H_bm.
    FreeFloating { h_star: SpringModes, base: BaseElimination },
    /// M = H_m: the base's acceleration is given (`docs/model.md` §8).
    Prescribed { h_m: SpringModes },
}

/// Eq. 1's H factored at one configuration, what a step with the joint-mode term starts from:
/// the link inertia M = L Lᵀ that the joint springs drive ([`SpringModes`]) and, with a
/// free-floating base, the base's elimination. Its first stage solves eq. 1 with it
/// (`docs/model.md` §3, *The first stage*). Made by the plant ([`Plant::factor_inertia`], or
/// [`Reduced::factor`] of a controller's reduced dynamics) with the configuration and model it
/// is of.
///
/// [`Plant::factor_inertia`]: crate::plant::Plant::factor_inertia
/// [`Reduced::factor`]: crate::plant::Reduced::factor
#[derive(Clone, Copy, Debug)]
pub struct FactoredInertia {
    pub(crate) factor: Factor,
    pub(crate) configuration: Configuration,
    pub(crate) model: ModelId,
}

impl FactoredInertia {
    /// The factored link inertia that the joint springs drive.
    pub fn spring_modes(&self) -> &SpringModes {
        match &self.factor {
            Factor::FreeFloating { h_star, .. } => h_star,
            Factor::Prescribed { h_m } => h_m,
        }
    }

    pub(crate) fn base_mode(&self) -> BaseMode {
        match self.factor {
            Factor::FreeFloating { .. } => BaseMode::FreeFloating,
            Factor::Prescribed { .. } => BaseMode::Prescribed,
        }
    }
}

/// What was computed at the state that a step (or a derivative) starts from, handed to
/// [`Plant::step_from`] and [`Plant::derivative_from`]: the plant keeps nothing between calls
/// (`docs/model.md` §3, *The first stage*). The default is nothing: the plant computes it all.
/// Each part is checked against the state (and the plant's model and workspace) before it is
/// used, and is then what the plant computes there itself, bit for bit: where it came from
/// changes no bit of the step.
///
/// [`Plant::step_from`]: crate::plant::Plant::step_from
/// [`Plant::derivative_from`]: crate::plant::Plant::derivative_from
#[derive(Clone, Copy, Debug, Default)]
pub struct StepStart<'a> {
    /// The forward kinematics of the state's configuration, if the workspace still holds them.
    pub kinematics: Option<Kinematics>,
    /// H factored at the state's configuration (a controller's H* free floating, from the same
    /// kinematics and CRBA): used by the first stage and the joint-mode term.
    pub factored: Option<&'a FactoredInertia>,
    /// The derivative at the state and the input it was computed for
    /// ([`Plant::derivative_and_kinematics`]): the first stage, if it holds for the step's input.
    ///
    /// [`Plant::derivative_and_kinematics`]: crate::plant::Plant::derivative_and_kinematics
    pub derivative: Option<&'a Derivative>,
}

/// A derivative of the state, with the state, the input and the model it was computed for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Derivative {
    pub(crate) input: PlantInput,
    pub(crate) value: StateVector,
    pub(crate) state: StateVector,
    pub(crate) model: ModelId,
}

impl Derivative {
    /// ẋ at the state.
    pub fn value(&self) -> &StateVector {
        &self.value
    }

    /// Whether it was computed at `state` (bit for bit) of the model `model`.
    pub(crate) fn is_at(&self, state: &PlantState, model: ModelId) -> bool {
        self.model == model && same_bits(self.state.as_slice(), state.0.as_slice())
    }
}

/// Whether two slices hold the same bits (so +0 and −0 differ, and NaN equals itself).
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

pub(super) fn same_input(a: &PlantInput, b: &PlantInput) -> bool {
    same_bits(a.motor_torque.as_slice(), b.motor_torque.as_slice())
        && same_bits(a.base_wrench.as_slice(), b.base_wrench.as_slice())
        && same_bits(a.flange_wrench.as_slice(), b.flange_wrench.as_slice())
        && same_bits(a.base_acceleration.as_slice(), b.base_acceleration.as_slice())
}
