//! # FreeFloatingServicer
//!
//! A free-floating satellite base carrying a 7-dof torque-controlled arm with flexible joints,
//! after De Stefano et al., *On-ground experimental verification of a torque controlled
//! free-floating robot* (DLR). Model and conventions: `docs/model.md`.
//!
//! Conventions used everywhere in the crate:
//! - SI units (m, kg, s, rad, N, N·m); inertial frame I, base frame b at the base centre of mass.
//! - Twists and Jacobian rows ordered **[v; ω]** (linear first), as in Pinocchio.
//! - Quaternions are scalar-first (w, x, y, z).
//! - Generalized velocity ν ∈ ℝ¹³: base COM velocity and base angular velocity, both in
//!   inertial coordinates, then the 7 joint rates.
//!
//! FMU export: [`fmu`] is the generic, safe layer (model trait, variable table,
//! modelDescription.xml, state format); `fmi2` is the C ABI (the only `unsafe` code);
//! [`models`] lists the exported models.
#![deny(unsafe_code)]

pub mod attitude_control;
pub mod codec;
pub mod control;
pub mod dynamics;
pub mod error;
pub mod facility;
pub mod fmi2;
pub mod fmi3;
pub mod fmu;
pub mod mode;
pub mod models;
pub mod plant;
pub mod robot;
pub mod sampling;
pub mod servicer;
pub mod spatial;
pub mod tumbling_target;

pub use error::{Error, Result};
