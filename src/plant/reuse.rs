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
use crate::robot::{VectorV, NJ, NV};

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
/// what the forward kinematics and H depend on, as the bits of the state's first rows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Configuration([u64; Q + NJ]);

impl Configuration {
    #[inline(always)]
    pub(crate) fn of(state: &PlantState) -> Self {
        let x = state.0.as_slice();
        Configuration(core::array::from_fn(|i| x[i].to_bits()))
    }

    /// Without short-circuit: one vectorized pass.
    #[inline(always)]
    pub(crate) fn is(&self, other: &Configuration) -> bool {
        self.0.iter().zip(&other.0).fold(0, |differ, (a, b)| differ | (a ^ b)) == 0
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
    /// The configuration whose forward kinematics the workspace holds in this generation.
    pub(crate) filled: Configuration,
    /// The generation of the workspace of which the plant last computed the reduced dynamics.
    pub(crate) reduced: u64,
}

impl Generations {
    /// The generations of a new plant.
    pub(crate) fn new() -> Self {
        static PLANTS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
        let plant = PLANTS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        Generations { plant, workspace: 0, model: 0, filled: Configuration([u64::MAX; Q + NJ]), reduced: u64::MAX }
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
/// and taken by every plant function that reads poses. It names the plant and the filling of its
/// workspace; the plant records the configuration of each filling. It is valid until the
/// workspace is filled again; a plant function given one that is not valid any more refuses it
/// (or, where it is a hint, as in [`StepStart::kinematics`], computes the kinematics again, as it
/// does for valid kinematics of another configuration than the state's).
///
/// [`Plant::forward_kinematics`]: crate::plant::Plant::forward_kinematics
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Kinematics {
    pub(crate) plant: u64,
    pub(crate) generation: u64,
}

/// What a factor of H was made from: the configuration and the model. Only the plant makes one
/// (its fields are the plant's), so only the plant makes a [`FactoredInertia`].
#[derive(Clone, Copy, Debug)]
pub struct Stamp {
    pub(super) configuration: Configuration,
    pub(super) model: ModelId,
}

/// Eq. 1's H factored at one configuration, what a step with the joint-mode term starts from:
/// the link inertia M = L Lᵀ that the joint springs drive ([`SpringModes`]) and, with a
/// free-floating base, the base's elimination. Its first stage solves eq. 1 with it
/// (`docs/model.md` §3, *The first stage*). Made by the plant ([`Plant::factor_inertia`], or
/// [`Plant::free_floating_factor`] of the reduced dynamics a controller computed through it)
/// with the configuration and model it is of (its [`Stamp`]).
///
/// [`Plant::factor_inertia`]: crate::plant::Plant::factor_inertia
/// [`Plant::free_floating_factor`]: crate::plant::Plant::free_floating_factor
#[derive(Clone, Copy, Debug)]
pub enum FactoredInertia {
    /// M = H* (eq. 2) and the factor of H_b with H_b⁻¹ H_bm.
    #[non_exhaustive]
    FreeFloating {
        h_star: SpringModes,
        base: BaseElimination,
        #[doc(hidden)]
        stamp: Stamp,
    },
    /// M = H_m: the base's acceleration is given (`docs/model.md` §8).
    #[non_exhaustive]
    Prescribed {
        h_m: SpringModes,
        #[doc(hidden)]
        stamp: Stamp,
    },
}

impl FactoredInertia {
    /// The factored link inertia that the joint springs drive.
    pub fn spring_modes(&self) -> &SpringModes {
        match self {
            FactoredInertia::FreeFloating { h_star, .. } => h_star,
            FactoredInertia::Prescribed { h_m, .. } => h_m,
        }
    }

    pub(crate) fn base_mode(&self) -> BaseMode {
        match self {
            FactoredInertia::FreeFloating { .. } => BaseMode::FreeFloating,
            FactoredInertia::Prescribed { .. } => BaseMode::Prescribed,
        }
    }

    pub(super) fn stamp(&self) -> &Stamp {
        match self {
            FactoredInertia::FreeFloating { stamp, .. } | FactoredInertia::Prescribed { stamp, .. } => stamp,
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
    /// ([`Plant::derivative_into`]): the first stage, if it holds for the step's input.
    ///
    /// [`Plant::derivative_into`]: crate::plant::Plant::derivative_into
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
    #[inline(always)]
    pub fn value(&self) -> &StateVector {
        &self.value
    }

    /// ν̇: the rows of the generalized accelerations of ẋ.
    #[inline(always)]
    pub fn nu_dot(&self) -> VectorV {
        crate::plant::state::rows::<NV>(&self.value, crate::plant::state::NU)
    }

    /// Whether it was computed at `state` (bit for bit) of the model `model`.
    #[inline(always)]
    pub(crate) fn is_at(&self, state: &PlantState, model: ModelId) -> bool {
        self.model == model && same_bits(self.state.as_slice(), state.0.as_slice())
    }
}

/// Whether two slices hold the same bits (so +0 and −0 differ, and NaN equals itself): their
/// bytes compared by one `memcmp`, cheaper than a pass over the elements for a state.
#[inline(always)]
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    bytemuck::cast_slice::<f64, u8>(a) == bytemuck::cast_slice::<f64, u8>(b)
}

/// [`same_bits`] for a short slice (an input's vector): one vectorized pass without
/// short-circuit (the bits' differences or-ed together), cheaper there than a call.
#[inline(always)]
fn same_short_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).fold(0, |differ, (x, y)| differ | (x.to_bits() ^ y.to_bits())) == 0
}

pub(super) fn same_input(a: &PlantInput, b: &PlantInput) -> bool {
    same_short_bits(a.motor_torque.as_slice(), b.motor_torque.as_slice())
        && same_short_bits(a.base_wrench.as_slice(), b.base_wrench.as_slice())
        && same_short_bits(a.flange_wrench.as_slice(), b.flange_wrench.as_slice())
        && same_short_bits(a.base_acceleration.as_slice(), b.base_acceleration.as_slice())
}
