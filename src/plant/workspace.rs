//! The plant's workspace, computed only through the plant: the forward kinematics of a
//! configuration ([`Kinematics`], `docs/model.md` §3, *Reuse by construction*), and what the
//! controllers and the outputs read from them: H and its factors, the flange's pose, twist and
//! Jacobian, the centre of mass and the momentum, gravity and drift terms, the grasp. Every
//! function that reads poses takes the [`Kinematics`] that says which configuration the
//! workspace holds, and refuses one that it does not hold any more.

use nalgebra::{Cholesky, Const, Isometry3, Vector3, Vector6};

use crate::dynamics::centroidal::{base_rates_to_momentum, center_of_mass, momentum};
use crate::dynamics::crba::crba;
use crate::dynamics::impact::{grasp_impact, held_payload_wrench, GraspImpact};
use crate::dynamics::jacobian::flange_jacobian;
use crate::dynamics::kinematics::{flange_pose, flange_twist, forward_kinematics, forward_velocities};
use crate::dynamics::reduced::{reduced_dynamics, ReducedDynamics};
use crate::dynamics::rnea::rnea;
use crate::error::{Error, Result};
use crate::plant::reuse::{Configuration, FactoredInertia, Kinematics, Stamp};
use crate::plant::spring_modes::SpringModes;
use crate::plant::{BaseMode, Plant, PlantState};
use crate::robot::{Data, Matrix6xV, MatrixJ, MatrixV, Model, Payload, VectorV, NJ};

/// The body twists of one generalized velocity in the workspace, on top of the kinematics of a
/// configuration ([`Plant::velocities`]): it borrows the plant, so nothing can overwrite them
/// while it is read.
pub struct Velocities<'a> {
    data: &'a Data,
    model: &'a Model,
}

impl Velocities<'_> {
    /// [P; L about the origin] of the whole system (inertial).
    #[inline(always)]
    pub fn momentum(&self) -> Vector6<f64> {
        momentum(self.data)
    }
    /// The change of the base's rates [v_com; ω_b] that brings the momentum to `target`
    /// ([`base_rates_to_momentum`]).
    #[inline(always)]
    pub fn base_rates_to_momentum(&self, target: &Vector6<f64>) -> Option<Vector6<f64>> {
        base_rates_to_momentum(self.data, target)
    }
    /// The system's centre of mass (m, inertial).
    #[inline(always)]
    pub fn center_of_mass(&self) -> Vector3<f64> {
        center_of_mass(self.data)
    }
    /// The system's mass (kg): the model's whose velocities these are.
    pub fn total_mass(&self) -> f64 {
        self.model.total_mass()
    }
    /// [v; ω] of the flange origin (inertial).
    #[inline(always)]
    pub fn flange_twist(&self) -> Vector6<f64> {
        flange_twist(self.data)
    }
}

impl Plant {
    /// Forward kinematics of the configuration of `state` into the workspace.
    #[inline(always)]
    pub fn forward_kinematics(&mut self, state: &PlantState) -> Kinematics {
        self.fill_kinematics(state);
        self.generations.filled = Configuration::of(state);
        Kinematics { plant: self.generations.plant, generation: self.generations.workspace }
    }

    /// The forward kinematics of `state` into the workspace, for a use within the plant that
    /// needs no [`Kinematics`] (a Runge–Kutta stage): a new generation, whose configuration is
    /// recorded only where a [`Kinematics`] is made of it.
    #[inline(always)]
    pub(super) fn fill_kinematics(&mut self, state: &PlantState) {
        self.generations.workspace = self.generations.workspace.wrapping_add(1);
        forward_kinematics(&self.model, &mut self.data, &state.base_position(), &state.base_orientation(), &state.q());
    }

    /// The forward kinematics of `state`: `known` if the workspace still holds them for this
    /// configuration, else computed.
    #[inline(always)]
    pub fn kinematics_of(&mut self, state: &PlantState, known: Option<&Kinematics>) -> Kinematics {
        match known {
            Some(k) if self.holds(k) && self.generations.filled.is(&Configuration::of(state)) => *k,
            _ => self.forward_kinematics(state),
        }
    }

    /// Whether the workspace holds `kinematics` (nothing filled it since).
    #[inline(always)]
    pub fn holds(&self, kinematics: &Kinematics) -> bool {
        kinematics.plant == self.generations.plant && kinematics.generation == self.generations.workspace
    }

    /// The workspace, if it holds `kinematics`; an error names the stale token otherwise (a
    /// defect of the caller, never of the inputs).
    #[inline(always)]
    pub(super) fn workspace(&self, kinematics: &Kinematics) -> Result<&Data> {
        if self.holds(kinematics) {
            Ok(&self.data)
        } else {
            Err(stale_kinematics())
        }
    }

    #[inline(always)]
    pub(super) fn workspace_mut(&mut self, kinematics: &Kinematics) -> Result<&mut Data> {
        self.workspace(kinematics)?;
        Ok(&mut self.data)
    }

    /// H of eq. 1 at the kinematics' configuration (CRBA).
    #[inline(always)]
    pub fn mass_matrix(&mut self, kinematics: &Kinematics) -> Result<MatrixV> {
        Ok(crba(self.workspace_mut(kinematics)?))
    }

    /// The flange Jacobian J (6 × NV, [v; ω] rows, inertial).
    #[inline(always)]
    pub fn flange_jacobian(&self, kinematics: &Kinematics) -> Result<Matrix6xV> {
        Ok(flange_jacobian(self.workspace(kinematics)?))
    }

    /// The flange pose (inertial).
    #[inline(always)]
    pub fn flange_pose(&self, kinematics: &Kinematics) -> Result<Isometry3<f64>> {
        Ok(flange_pose(self.workspace(kinematics)?))
    }

    /// The reduced dynamics of eq. 2–4 at the kinematics' configuration (CRBA, flange Jacobian,
    /// base elimination): what the Cartesian laws and the outputs use, and what
    /// [`Plant::free_floating_factor`] factors for a step.
    #[inline(always)]
    pub fn reduced_dynamics(&mut self, kinematics: &Kinematics) -> Result<ReducedDynamics> {
        let data = self.workspace_mut(kinematics)?;
        let h = crba(data);
        let reduced = reduced_dynamics(&h, &flange_jacobian(data));
        self.generations.reduced = kinematics.generation;
        reduced
    }

    /// H factored free floating for the plant step that starts at the kinematics'
    /// configuration, from `reduced`, the plant's reduced dynamics of those kinematics
    /// ([`Plant::reduced_dynamics`], which the workspace must still hold), and H*'s Cholesky
    /// factor `h_star` of it; written into `slot` (in place: it is about 1 kB).
    #[inline(always)]
    pub fn free_floating_factor(
        &self,
        kinematics: &Kinematics,
        reduced: &ReducedDynamics,
        h_star: Cholesky<f64, Const<NJ>>,
        slot: &mut Option<FactoredInertia>,
    ) -> Result<()> {
        self.workspace(kinematics)?;
        if self.generations.reduced != kinematics.generation {
            return Err(foreign_reduced_dynamics());
        }
        let stamp = Stamp { configuration: self.generations.filled, model: self.generations.model() };
        *slot = Some(FactoredInertia::FreeFloating {
            h_star: SpringModes::new(h_star),
            base: reduced.base_elimination(),
            stamp,
        });
        Ok(())
    }

    /// H factored at the kinematics' configuration from the CRBA: H* and the base elimination
    /// free floating, H_m on a prescribed base.
    pub fn factor_inertia(&mut self, kinematics: &Kinematics) -> Result<FactoredInertia> {
        self.factor_inertia_into(kinematics, &mut None).copied()
    }

    /// [`Plant::factor_inertia`] written into `slot` (in place: it is about 1 kB), which it
    /// returns; on error `slot` is unchanged.
    #[inline(always)]
    pub(crate) fn factor_inertia_into<'a>(
        &mut self,
        kinematics: &Kinematics,
        slot: &'a mut Option<FactoredInertia>,
    ) -> Result<&'a FactoredInertia> {
        let h = self.mass_matrix(kinematics)?;
        let stamp = Stamp { configuration: self.generations.filled, model: self.generations.model() };
        Ok(slot.insert(match self.base {
            // H* and the base elimination do not depend on the flange Jacobian: the reduced
            // dynamics with a zero one.
            BaseMode::FreeFloating => {
                let reduced = reduced_dynamics(&h, &Matrix6xV::zeros())?;
                FactoredInertia::FreeFloating {
                    h_star: SpringModes::new(reduced.h_star_factor()?),
                    base: reduced.base_elimination(),
                    stamp,
                }
            }
            BaseMode::Prescribed => {
                let h_m: MatrixJ = crate::robot::block(&h, 6, 6);
                FactoredInertia::Prescribed { h_m: SpringModes::new(h_m.cholesky().ok_or_else(not_positive)?), stamp }
            }
        }))
    }

    /// The factor handed over in `factored`, if it is of this plant's base mode and model and of
    /// the configuration of `state` (a controller's H* is not the H_m of an arm on a prescribed
    /// base).
    #[inline(always)]
    pub(crate) fn factor_for<'a>(
        &self,
        state: &PlantState,
        factored: Option<&'a FactoredInertia>,
    ) -> Option<&'a FactoredInertia> {
        factored.filter(|f| {
            f.base_mode() == self.base
                && f.stamp().model == self.generations.model()
                && f.stamp().configuration.is(&Configuration::of(state))
        })
    }

    /// The generalized force of `gravity` at rest, with the base held (RNEA at zero velocity and
    /// acceleration, no flange wrench): −g(q) of the whole chain, its joint rows g(q).
    #[inline(always)]
    pub fn gravity_force(&mut self, kinematics: &Kinematics, gravity: &Vector3<f64>) -> Result<VectorV> {
        let data = self.workspace_mut(kinematics)?;
        Ok(rnea(data, &VectorV::zeros(), &VectorV::zeros(), gravity, &Vector6::zeros()))
    }

    /// μ of eq. 12: the flange acceleration at generalized velocity `nu` with zero joint torque
    /// and no external wrench, under `gravity` (the floating-base ABA).
    #[inline(always)]
    pub fn drift_acceleration(
        &mut self,
        kinematics: &Kinematics,
        nu: &VectorV,
        gravity: &Vector3<f64>,
    ) -> Result<Vector6<f64>> {
        crate::dynamics::aba::drift_acceleration(self.workspace_mut(kinematics)?, nu, gravity)
    }

    /// The twists of generalized velocity `nu` on the kinematics' configuration.
    #[inline(always)]
    pub fn velocities(&mut self, kinematics: &Kinematics, nu: &VectorV) -> Result<Velocities<'_>> {
        self.workspace(kinematics)?;
        forward_velocities(&mut self.data, nu);
        Ok(Velocities { data: &self.data, model: &self.model })
    }

    /// The wrench the flange exerts on `payload`, held on the last link's motion at velocity `nu`
    /// and acceleration `nu_dot` ([`crate::dynamics::impact::payload_wrench`], flange frame).
    #[inline(always)]
    pub fn payload_wrench(
        &mut self,
        kinematics: &Kinematics,
        nu: &VectorV,
        nu_dot: &VectorV,
        payload: &Payload,
        gravity: &Vector3<f64>,
    ) -> Result<Vector6<f64>> {
        Ok(held_payload_wrench(self.workspace_mut(kinematics)?, nu, nu_dot, payload, gravity))
    }

    /// The grasp's impact at `state` ([`grasp_impact`]): the plant's model is the arm, `combined`
    /// the arm with `payload`. The workspace is overwritten.
    pub fn grasp_impact(
        &mut self,
        combined: &Model,
        state: &PlantState,
        payload: &Payload,
        grasp_twist: &Vector6<f64>,
    ) -> Result<GraspImpact> {
        self.generations.workspace = self.generations.workspace.wrapping_add(1);
        let (p, r, q, nu) = (state.base_position(), state.base_orientation(), state.q(), state.nu());
        grasp_impact(&self.model, combined, &mut self.data, &p, &r, &q, &nu, payload, grasp_twist)
    }

    /// Exchanges the plant's model with `other` (a grasp: the arm with its payload, or back),
    /// without allocating. The state keeps its meaning: the joints and the base are the same;
    /// what was computed with the other model is not used again.
    pub fn swap_model(&mut self, other: &mut Model) {
        std::mem::swap(&mut self.model, other);
        self.generations.workspace = self.generations.workspace.wrapping_add(1);
        self.generations.model = self.generations.model.wrapping_add(1);
    }

    /// The system's centre of mass at the kinematics' configuration (m, inertial).
    #[inline(always)]
    pub fn center_of_mass(&self, kinematics: &Kinematics) -> Result<Vector3<f64>> {
        Ok(center_of_mass(self.workspace(kinematics)?))
    }

    /// The momentum [P; L about the origin] of the system at `state` (inertial).
    #[inline(always)]
    pub fn momentum(&mut self, state: &PlantState) -> Vector6<f64> {
        self.fill_twists(state);
        momentum(&self.data)
    }

    /// The forward kinematics and the twists of `state` into the workspace, for a quantity the
    /// plant reads at once (the momentum, the energy): no [`Kinematics`] is made of them.
    pub(super) fn fill_twists(&mut self, state: &PlantState) {
        self.fill_kinematics(state);
        forward_velocities(&mut self.data, &state.nu());
    }
}

#[cold]
fn stale_kinematics() -> Error {
    Error::Numerical {
        context: "plant workspace".into(),
        reason: "the forward kinematics asked for were overwritten since (a stale Kinematics)".into(),
    }
}

#[cold]
fn foreign_reduced_dynamics() -> Error {
    Error::Numerical {
        context: "plant workspace".into(),
        reason: "the reduced dynamics to factor are not the plant's of these kinematics".into(),
    }
}

#[cold]
fn not_positive() -> Error {
    Error::Numerical { context: "joint modes".into(), reason: "H_m is not positive definite".into() }
}
