//! The plant's derivative (eq. 1 with the joint elasticity, friction and base mode): by the
//! ABA, or from H factored at the state (`docs/model.md` §3, *The first stage*).

use nalgebra::Quaternion;

use crate::dynamics::aba::{aba, FloatingBase, PrescribedBase};
use crate::dynamics::rnea::rnea;
use crate::error::Result;
use crate::plant::flexible_joint::TorqueControl;
use crate::plant::reuse::same_input;
use crate::plant::state::{C, NU, Q, QUAT, THETA, THETA_DOT};
use crate::plant::{
    BaseMode, Derivative, FactoredInertia, Kinematics, Plant, PlantInput, PlantState, StateVector, StepStart,
};
use crate::robot::{VectorJ, VectorV, NJ, NV};

impl Plant {
    /// Time derivative of the state: the first stage of a step from `state` (from H factored
    /// there if [`Plant::starts_from_factor`]), everything computed here.
    pub fn derivative(&mut self, state: &PlantState, input: &PlantInput) -> Result<StateVector> {
        self.derivative_from(state, input, &StepStart::default())
    }

    /// [`Plant::derivative`] with what was computed at `state` before ([`StepStart`], each part
    /// used only if it is of `state`): the first stage of a step from `state` with `start`.
    pub fn derivative_from(
        &mut self,
        state: &PlantState,
        input: &PlantInput,
        start: &StepStart,
    ) -> Result<StateVector> {
        let mut dx = StateVector::zeros();
        self.start_derivative_into(state, input, start, &mut None, &mut dx)?;
        Ok(dx)
    }

    /// The derivative at `state` under `input` as [`Plant::derivative_from`] computes it without
    /// a derivative handed over, written into `slot` for a step from `state` to take
    /// ([`StepStart::derivative`]); returns the forward kinematics of `state` that it leaves in
    /// the workspace.
    pub fn derivative_into(
        &mut self,
        state: &PlantState,
        input: &PlantInput,
        start: &StepStart,
        slot: &mut Option<Derivative>,
    ) -> Result<Kinematics> {
        let model = self.generations.model();
        let derivative = slot.insert(Derivative { input: *input, value: StateVector::zeros(), state: state.0, model });
        let start = StepStart { derivative: None, ..*start };
        let kinematics = self.start_derivative_into(state, input, &start, &mut None, &mut derivative.value);
        match kinematics {
            // Without a derivative handed over the evaluation ran on the kinematics of `state`.
            Ok(Some(k)) => Ok(k),
            Ok(None) => Ok(self.forward_kinematics(state)),
            Err(e) => {
                *slot = None;
                Err(e)
            }
        }
    }

    /// The derivative at `state` under `input` for a step from `state` to take, as
    /// [`Plant::derivative_into`] computes it, with what is kept for that step: `kinematics`, the
    /// forward kinematics kept for `state` (used if the workspace still holds them), and
    /// `factored`, H factored there (used if it is of `state`, else factored here into it when the
    /// first stage takes a factor). Each is checked once. Returns the forward kinematics of
    /// `state`, which it leaves in the workspace.
    pub fn kept_derivative_into(
        &mut self,
        state: &PlantState,
        input: &PlantInput,
        kinematics: Option<&Kinematics>,
        factored: &mut Option<FactoredInertia>,
        slot: &mut Option<Derivative>,
    ) -> Result<Kinematics> {
        let kinematics = self.kinematics_of(state, kinematics);
        let factored = if self.starts_from_factor() {
            if self.factor_for(state, factored.as_ref()).is_none() {
                self.factor_inertia_into(&kinematics, factored)?;
            }
            factored.as_ref()
        } else {
            None
        };
        let model = self.generations.model();
        let derivative = slot.insert(Derivative { input: *input, value: StateVector::zeros(), state: state.0, model });
        let done = self.checked_start_derivative_into(
            state,
            input,
            None,
            Some(&kinematics),
            factored,
            &mut None,
            &mut derivative.value,
        );
        match done {
            Ok(_) => Ok(kinematics),
            Err(e) => {
                *slot = None;
                Err(e)
            }
        }
    }

    /// The derivative at a step's start written into `dx` (every row), so that the first stage
    /// is filled in place rather than returned and copied: `start.derivative` if it is of `state`
    /// and holds for `input`, else from H factored at `state` if [`Plant::starts_from_factor`]
    /// (`start.factored` if it is of `state`, or factored here into `own`), or by the ABA, on the
    /// forward kinematics of `state` (`start.kinematics` if the workspace still holds them),
    /// which it returns. Inlined into the step, with the rarely used [`Plant::first_stage_from`]
    /// kept out of line: the stage is not copied.
    #[inline(always)]
    pub(super) fn start_derivative_into(
        &mut self,
        state: &PlantState,
        input: &PlantInput,
        start: &StepStart,
        own: &mut Option<FactoredInertia>,
        dx: &mut StateVector,
    ) -> Result<Option<Kinematics>> {
        let factored = self.factor_for(state, start.factored);
        self.checked_start_derivative_into(state, input, start.derivative, start.kinematics.as_ref(), factored, own, dx)
    }

    /// [`Plant::start_derivative_into`] with the factor handed over already checked
    /// ([`Plant::factor_for`]: of `state`, of this plant's base mode and model), so that a step
    /// that checked it once does not check it again.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)] // StepStart's parts, one of them checked: inlined
    pub(super) fn checked_start_derivative_into(
        &mut self,
        state: &PlantState,
        input: &PlantInput,
        derivative: Option<&Derivative>,
        kinematics: Option<&Kinematics>,
        factored: Option<&FactoredInertia>,
        own: &mut Option<FactoredInertia>,
        dx: &mut StateVector,
    ) -> Result<Option<Kinematics>> {
        if let Some(derivative) = derivative {
            if self.first_stage_from(state, input, derivative, dx) {
                return Ok(None);
            }
        }
        let kinematics = self.kinematics_of(state, kinematics);
        match (self.starts_from_factor(), factored) {
            (true, Some(factored)) => self.evaluate_factored(state, input, factored, dx)?,
            (true, None) => {
                let factored = self.factor_inertia_into(&kinematics, own)?;
                self.evaluate_factored(state, input, factored, dx)?
            }
            (false, _) => self.evaluate(state, input, dx)?,
        }
        Ok(Some(kinematics))
    }

    /// Writes `derivative` (computed at `state`) into `dx` and returns true if it holds for
    /// `input`: computed with the same input bits, or, with flexible joints, with only another
    /// motor torque. The links feel the springs, not the motor torque, so a new motor torque
    /// (the next control sample) changes only the motor accelerations, recomputed by the same
    /// code as in a full evaluation (so the result has the same bits).
    #[inline(never)]
    fn first_stage_from(
        &self,
        state: &PlantState,
        input: &PlantInput,
        derivative: &Derivative,
        dx: &mut StateVector,
    ) -> bool {
        if !derivative.is_at(state, self.generations.model()) {
            return false;
        }
        let u = &derivative.input;
        let same = same_input(u, input);
        let usable =
            same || (self.config.flexible && same_input(&PlantInput { motor_torque: input.motor_torque, ..*u }, input));
        if usable {
            dx.copy_from(&derivative.value);
            if !same {
                let (motor_torque, tau_joint) = self.drive_torques(state, input);
                let theta_ddot = self.config.elasticity.motor_acceleration(&motor_torque, &tau_joint);
                dx.fixed_rows_mut::<NJ>(THETA_DOT).copy_from(&theta_ddot);
            }
        }
        usable
    }

    /// The motor torque net of friction (`docs/model.md` §7: what drives the motor when flexible,
    /// the link when rigid; exactly τ_m without friction) and the joint torque on the link side.
    ///
    /// With the joint torque controller, the motor torque is the controller's for the command
    /// `input.motor_torque` (`TorqueControl::motor_torque`), friction then acting on the motor.
    /// Inlined into each evaluation, as before the controller came, with the controller's path
    /// out of line.
    #[inline(always)]
    fn drive_torques(&self, state: &PlantState, input: &PlantInput) -> (VectorJ, VectorJ) {
        if let (Some(tc), true) = (&self.config.torque_control, self.config.flexible) {
            return self.torque_controlled_drive(tc, state, input);
        }
        let motor_torque =
            if self.friction_active { input.motor_torque - self.friction_torque(state) } else { input.motor_torque };
        let tau_joint = self.joint_torque(state, &motor_torque);
        (motor_torque, tau_joint)
    }

    /// [`Self::drive_torques`] with the joint torque controller: kept out of line, so that the
    /// passive joints' path stays what it was.
    #[inline(never)]
    fn torque_controlled_drive(
        &self,
        tc: &TorqueControl,
        state: &PlantState,
        input: &PlantInput,
    ) -> (VectorJ, VectorJ) {
        let tau_joint = self.joint_torque(state, &input.motor_torque);
        let commanded = tc.motor_torque(
            &self.config.elasticity,
            &input.motor_torque,
            &tau_joint,
            &state.theta_dot(),
            &state.q_dot(),
        );
        let motor_torque = if self.friction_active { commanded - self.friction_torque(state) } else { commanded };
        (motor_torque, tau_joint)
    }

    /// A full evaluation of the derivative into `dx` (every row is written), ν̇ by the ABA on the
    /// forward kinematics of `state`, which the workspace holds (the caller's [`Kinematics`]).
    #[inline(always)]
    pub(super) fn evaluate(&mut self, state: &PlantState, input: &PlantInput, dx: &mut StateVector) -> Result<()> {
        let nu = state.nu();
        let (motor_torque, tau_joint) = self.drive_torques(state, input);
        let (gravity, fe) = (&self.config.gravity, &input.flange_wrench);
        let nu_dot = match self.base {
            BaseMode::FreeFloating => {
                aba(&mut self.data, &nu, &FloatingBase { wrench: input.base_wrench }, &tau_joint, gravity, fe)?
            }
            // docs/model.md §8: the base moves with the held acceleration, the arm follows the
            // second row of eq. 1.
            BaseMode::Prescribed => {
                let root = PrescribedBase { acceleration: input.base_acceleration };
                aba(&mut self.data, &nu, &root, &tau_joint, gravity, fe)?
            }
        };
        self.assemble(state, &nu_dot, &motor_torque, &tau_joint, dx);
        Ok(())
    }

    /// [`Plant::evaluate`] with ν̇ from eq. 1 solved with H `factored` at `state` (`docs/model.md`
    /// §3, *The first stage*): the RNEA's generalized force at zero joint acceleration
    /// (free floating: b(ν, g) − Jᵀ F_e; prescribed: with the given base acceleration), then
    /// [`BaseElimination::solve`] or H_m⁻¹. The same ν̇ to round-off, and cheaper than the ABA
    /// when the factor is at hand.
    #[inline(never)]
    pub(super) fn evaluate_factored(
        &mut self,
        state: &PlantState,
        input: &PlantInput,
        factored: &FactoredInertia,
        dx: &mut StateVector,
    ) -> Result<()> {
        let nu = state.nu();
        let (motor_torque, tau_joint) = self.drive_torques(state, input);
        let gravity = self.config.gravity;
        let nu_dot = match factored {
            FactoredInertia::FreeFloating { h_star, base, .. } => {
                let bias = rnea(&mut self.data, &nu, &VectorV::zeros(), &gravity, &input.flange_wrench);
                let mut force = VectorV::zeros();
                force.fixed_rows_mut::<6>(0).copy_from(&input.base_wrench);
                force.fixed_rows_mut::<NJ>(6).copy_from(&tau_joint);
                base.solve(h_star, &(force - bias))
            }
            FactoredInertia::Prescribed { h_m, .. } => {
                let mut nu_dot = VectorV::zeros();
                nu_dot.fixed_rows_mut::<6>(0).copy_from(&input.base_acceleration);
                let bias = rnea(&mut self.data, &nu, &nu_dot, &gravity, &input.flange_wrench);
                let q_ddot = h_m.solve(&(tau_joint - bias.fixed_rows::<NJ>(6)));
                nu_dot.fixed_rows_mut::<NJ>(6).copy_from(&q_ddot);
                nu_dot
            }
        };
        self.assemble(state, &nu_dot, &motor_torque, &tau_joint, dx);
        Ok(())
    }

    /// Writes the derivative with link accelerations `nu_dot` into `dx` (every row).
    #[inline(always)]
    fn assemble(
        &self,
        state: &PlantState,
        nu_dot: &VectorV,
        motor_torque: &VectorJ,
        tau_joint: &VectorJ,
        dx: &mut StateVector,
    ) {
        let nu = state.nu();
        dx.fixed_rows_mut::<3>(C).copy_from(&nu.fixed_rows::<3>(0));
        // q̇_b = ½ [0; ω] ⊗ q_b with ω in inertial coordinates. Uses the stored (not re-normalized)
        // quaternion so that the flow is smooth in the state.
        let qv = state.0.fixed_rows::<4>(QUAT);
        let qb = Quaternion::new(qv[0], qv[1], qv[2], qv[3]);
        let dq = Quaternion::new(0.0, nu[3], nu[4], nu[5]) * qb * 0.5;
        dx.fixed_rows_mut::<4>(QUAT).copy_from_slice(&[dq.w, dq.i, dq.j, dq.k]);
        dx.fixed_rows_mut::<NJ>(Q).copy_from(&nu.fixed_rows::<NJ>(6));
        dx.fixed_rows_mut::<NV>(NU).copy_from(nu_dot);
        if self.config.flexible {
            dx.fixed_rows_mut::<NJ>(THETA).copy_from(&state.theta_dot());
            let theta_ddot = self.config.elasticity.motor_acceleration(motor_torque, tau_joint);
            dx.fixed_rows_mut::<NJ>(THETA_DOT).copy_from(&theta_ddot);
        } else {
            // Rigid: the motor is the link.
            dx.fixed_rows_mut::<NJ>(THETA).copy_from(&nu.fixed_rows::<NJ>(6));
            dx.fixed_rows_mut::<NJ>(THETA_DOT).copy_from(&nu_dot.fixed_rows::<NJ>(6));
        }
    }
}
