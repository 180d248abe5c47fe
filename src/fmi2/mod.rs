//! The FMI 2.0 Co-Simulation C ABI: the only module of the crate with `unsafe` code.
//!
//! Layers, after rust-fmi:
//! 1. [`exports`]: one-line `extern "C"` functions with the exact FMI 2.0 names and types
//!    (from `fmi-sys`, i.e. bindgen of the official headers; a compile-time check assigns each
//!    one to the official `fmi2XxxTYPE`).
//! 2. `guard`: the one wrapper that catches panics, checks NULL pointers and turns
//!    `(pointer, length)` pairs into slices, then calls the safe
//!    [`crate::fmu::instance::Instance`], and maps its `Result` to `fmi2Status` once.
//! 3. `callback`: the importer's logger behind the safe `LogSink` trait (user text is always
//!    passed as the argument of a `"%s"` format, never as the format).
//!
//! 4. `unload`: the hook that frees what the library computed once per load
//!    ([`crate::fmu::cache`]) when the library is unloaded.
//!
//! The FMI 3.0 ABI (`crate::fmi3`) reuses `guard`'s pointer helpers and `callback`'s C strings.
//!
//! No other global state: everything else lives in the instance the importer holds.
#![allow(unsafe_code)]

pub(crate) mod callback;
pub mod exports;
pub(crate) mod guard;
mod unload;
