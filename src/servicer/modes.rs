//! The servicer's integer mode parameters (`controller`, `trajectory`, `integrator`; `baseMode`
//! is the plant's [`crate::plant::BaseMode`]): each item with its integer value and its name
//! ([`crate::mode::Mode`]).

/// Which torque reaches the motors (`controller` parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControllerKind {
    /// 0: τ_m = `tauCommand`.
    External = 0,
    /// 1: generalized Jacobian transpose (eq. 8–11).
    JacobianTranspose = 1,
    /// 2: inverse-dynamics linearization (eq. 12–16).
    InverseDynamics = 2,
}

/// Where the target comes from (`trajectory` parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrajectoryMode {
    /// 0: the `target.*` inputs.
    Inputs = 0,
    /// 1: the built-in quintic manoeuvre (`docs/model.md` §4).
    BuiltIn = 1,
}

/// Which method integrates the plant (`integrator` parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IntegratorChoice {
    /// 0: the cheapest method that meets the accuracy criterion at its automatic step: RK4 at
    /// 1 ms with rigid joints; with flexible joints RK4 with the joint-mode term at 1 ms, or the
    /// linearly implicit method at 1 ms where that would need a shorter step.
    Automatic = 0,
    /// 1: classical RK4, the reference.
    Rk4 = 1,
    /// 2: Butcher's RK5 (automatic step 1 ms).
    Rk5 = 2,
    /// 3: the five-stage fourth-order method of `docs/model.md` §3 (automatic step 1 ms).
    Rk4FiveStage = 3,
    /// 4: RK4 with the fifth-order term of the linearized joint modes (`docs/model.md` §3;
    /// automatic step 1 ms).
    Rk4JointModes = 4,
    /// 5: RK4 with the whole exponential of the linearized joint modes and the error guard
    /// (`docs/model.md` §3; automatic step 1 ms, cut into substeps where the series or the
    /// guard needs them).
    Rk4ExponentialModes = 5,
    /// 6: the linearly implicit Rosenbrock-W method ROS34PW2 on the joint modes (`docs/model.md`
    /// §3; automatic step 1 ms, whatever the modes).
    RosenbrockW = 6,
}

crate::mode::mode_items!(ControllerKind { External => "externalTorques", JacobianTranspose => "jacobianTranspose", InverseDynamics => "inverseDynamics" });
crate::mode::mode_items!(TrajectoryMode { Inputs => "inputs", BuiltIn => "builtIn" });
crate::mode::mode_items!(IntegratorChoice { Automatic => "automatic", Rk4 => "rk4", Rk5 => "rk5", Rk4FiveStage => "rk4FiveStage", Rk4JointModes => "rk4JointModes", Rk4ExponentialModes => "rk4ExponentialModes", RosenbrockW => "rosenbrockW" });

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mode::{assert_listed_by_value, choices};

    #[test]
    fn modes_are_listed_by_value_and_named() {
        assert_listed_by_value::<ControllerKind>();
        assert_listed_by_value::<TrajectoryMode>();
        assert_listed_by_value::<IntegratorChoice>();
        assert_eq!(choices::<ControllerKind>(), "0 (externalTorques), 1 (jacobianTranspose) or 2 (inverseDynamics)");
        assert_eq!(choices::<TrajectoryMode>(), "0 (inputs) or 1 (builtIn)");
    }
}
