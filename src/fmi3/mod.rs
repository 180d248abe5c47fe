//! The FMI 3.0 Co-Simulation C ABI, beside the FMI 2.0 one (`crate::fmi2`), in the same layers:
//! 1. [`exports`]: one-line `extern "C"` functions with the exact FMI 3.0 names and types (from
//!    `fmi-sys`, bindgen of the official headers; a compile-time check assigns each one to the
//!    official `fmi3XxxTYPE`). Every function of `fmi3Functions.h` is exported.
//! 2. `guard`: FMI 3.0's arguments into the shared wrapper of `crate::fmi2::guard` (panics
//!    caught, NULL and length checks, one status mapping: FMI 3.0's statuses have FMI 2.0's
//!    values), then the safe [`crate::fmu::instance::Instance`] of version FMI 3.0.
//! 3. `callback`: the importer's `fmi3LogMessageCallback` behind the safe `LogSink` trait.
//!
//! The library's unload hook (`crate::fmi2`'s) frees the cache of both versions. Packaging and
//! value references: docs/interface.md, "FMI 3.0".
#![allow(unsafe_code)]

mod callback;
pub mod exports;
mod guard;
pub mod not_provided;
