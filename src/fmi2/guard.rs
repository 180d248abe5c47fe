//! The one wrapper between the C ABI and the safe [`Instance`]: panics are caught, pointers
//! are checked before they become slices or references, and the `Result` becomes an
//! `fmi2Status` here and nowhere else.
//!
//! The FMI 3.0 ABI (`crate::fmi3`) reuses the version-independent helpers of this file
//! ([`Component`], [`run_on`], [`slice`], [`slice_mut`], [`c_str`], [`non_null`]): FMI 3.0's
//! statuses have FMI 2.0's values, and its instance is the same [`Instance`].

use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi_sys::fmi2 as sys;
use sys::{fmi2Boolean, fmi2Byte, fmi2Component, fmi2FMUstate, fmi2Integer, fmi2Real, fmi2Status, fmi2String};

use super::callback::{to_cstring, CallbackSink};
use crate::fmu::instance::{FmiResult, Instance};
use crate::fmu::log::{LogCategory, LogLevel, LogSink, NullSink};
use crate::fmu::ModelError;
use crate::models::MODELS;

const MAGIC: u64 = 0x4646_5346_4d55_3249; // "FFSFMU2I"

/// What `fmi2Component` (and `fmi3Instance`) points at.
pub(crate) struct Component {
    magic: u64,
    pub(crate) instance: Instance,
    /// Strings returned by the last `fmi2GetString` (valid until the next call, as FMI says).
    pub(crate) strings: Vec<CString>,
    pub(crate) string_values: Vec<String>,
}

impl Component {
    /// A component of `instance` marked with `magic` (each ABI its own), boxed for the importer.
    pub(crate) fn boxed(magic: u64, instance: Instance) -> *mut std::ffi::c_void {
        Box::into_raw(Box::new(Component { magic, instance, strings: Vec::new(), string_values: Vec::new() })) as _
    }
}

impl Component {
    /// Keeps C copies of `values` until the next call and points `out` at them (a getter of
    /// strings: the importer's pointers stay valid until the next call, as FMI says).
    pub(crate) fn hand_out_strings(&mut self, values: &[String], out: &mut [*const c_char]) {
        self.strings = values.iter().map(|s| to_cstring(s)).collect();
        for (o, s) in out.iter_mut().zip(&self.strings) {
            *o = s.as_ptr();
        }
    }
}

// FMI 3.0's statuses are FMI 2.0's, value for value: one mapping serves both ABIs.
const _: () = {
    use fmi_sys::fmi3 as s3;
    assert!(sys::fmi2Status_fmi2OK == s3::fmi3Status_fmi3OK);
    assert!(sys::fmi2Status_fmi2Warning == s3::fmi3Status_fmi3Warning);
    assert!(sys::fmi2Status_fmi2Discard == s3::fmi3Status_fmi3Discard);
    assert!(sys::fmi2Status_fmi2Error == s3::fmi3Status_fmi3Error);
    assert!(sys::fmi2Status_fmi2Fatal == s3::fmi3Status_fmi3Fatal);
};

/// The status of a result (FMI 2.0 and FMI 3.0 alike).
pub(crate) fn status(r: &FmiResult) -> fmi2Status {
    match r {
        Ok(()) => sys::fmi2Status_fmi2OK,
        Err(ModelError::Discard(_)) => sys::fmi2Status_fmi2Discard,
        Err(ModelError::Error(_)) => sys::fmi2Status_fmi2Error,
        Err(ModelError::Fatal(_)) => sys::fmi2Status_fmi2Fatal,
    }
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "non-string panic payload".to_string()
    }
}

/// Run `f` on the component behind `c`: NULL and magic checks, panic containment, status.
///
/// # Safety
/// `c` is NULL or a pointer returned by `fmi2Instantiate` and not yet freed.
unsafe fn run(c: fmi2Component, function: &str, f: impl FnOnce(&mut Component) -> FmiResult) -> fmi2Status {
    unsafe { run_on(c, MAGIC, function, f) }
}

/// [`run`] for the components marked `magic` (the ABI of FMI 2.0 or FMI 3.0).
///
/// # Safety
/// `c` is NULL or a pointer returned by that ABI's instantiate and not yet freed.
pub(crate) unsafe fn run_on(
    c: *mut std::ffi::c_void,
    magic: u64,
    function: &str,
    f: impl FnOnce(&mut Component) -> FmiResult,
) -> fmi2Status {
    if c.is_null() {
        return sys::fmi2Status_fmi2Error;
    }
    // SAFETY: per the contract above, `c` points at a live Component owned by the importer,
    // which calls one function of one instance at a time.
    let comp = unsafe { &mut *(c as *mut Component) };
    if comp.magic != magic {
        return sys::fmi2Status_fmi2Error;
    }
    match catch_unwind(AssertUnwindSafe(|| f(&mut *comp))) {
        Ok(r) => status(&r),
        Err(payload) => {
            let msg = format!("internal error (panic): {}", panic_message(&*payload));
            // Even the report is guarded: a second panic must not cross the boundary either.
            let r = catch_unwind(AssertUnwindSafe(|| {
                let e = comp.instance.fail(function, ModelError::Error(msg));
                status(&Err(e))
            }));
            r.unwrap_or(sys::fmi2Status_fmi2Fatal)
        }
    }
}

/// A slice from a C array, or an error (logged) if it is NULL while `n > 0`.
///
/// # Safety
/// If non-NULL, `p` points at `n` valid elements that live for `'a` and are not mutated.
pub(crate) unsafe fn slice<'a, T>(
    inst: &mut Instance,
    function: &str,
    p: *const T,
    n: usize,
    what: &str,
) -> FmiResult<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(inst.fail(function, ModelError::Error(format!("{what} is NULL, but {n} elements were announced"))));
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(
            inst.fail(function, ModelError::Error(format!("{what}: {n} elements is more than memory can hold")))
        );
    }
    // SAFETY: non-NULL, length checked; the caller guarantees validity.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A mutable slice from a C array (see [`slice`]).
///
/// # Safety
/// If non-NULL, `p` points at `n` writable elements exclusively ours for `'a`.
pub(crate) unsafe fn slice_mut<'a, T>(
    inst: &mut Instance,
    function: &str,
    p: *mut T,
    n: usize,
    what: &str,
) -> FmiResult<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(inst.fail(function, ModelError::Error(format!("{what} is NULL, but {n} elements were announced"))));
    }
    if n > isize::MAX as usize / std::mem::size_of::<T>().max(1) {
        return Err(
            inst.fail(function, ModelError::Error(format!("{what}: {n} elements is more than memory can hold")))
        );
    }
    // SAFETY: as above, and the importer gave us exclusive use of the output array.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A `&str` from a C string argument.
///
/// # Safety
/// `p` is NULL or a valid NUL-terminated string living for `'a`.
pub(crate) unsafe fn c_str<'a>(p: *const c_char) -> Result<&'a str, &'static str> {
    if p.is_null() {
        return Err("NULL");
    }
    // SAFETY: non-NULL and NUL-terminated per the contract.
    unsafe { CStr::from_ptr(p) }.to_str().map_err(|_| "not UTF-8")
}

/// Check an out-pointer, logging an error if it is NULL.
pub(crate) fn non_null<T>(inst: &mut Instance, function: &str, p: *mut T, what: &str) -> FmiResult {
    if p.is_null() {
        return Err(inst.fail(function, ModelError::Error(format!("{what} is NULL"))));
    }
    Ok(())
}

// ----- common functions -----------------------------------------------------------------------

pub(crate) fn get_types_platform() -> *const c_char {
    sys::fmi2TypesPlatform.as_ptr() as *const c_char
}

pub(crate) fn get_version() -> *const c_char {
    sys::fmi2Version.as_ptr() as *const c_char
}

/// # Safety
/// Arguments as in FMI 2.0 `fmi2Instantiate`.
pub(crate) unsafe fn instantiate(
    instance_name: fmi2String,
    fmu_type: sys::fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const sys::fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let r = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: NULL or a valid struct per FMI 2.0; copied, not kept.
        let callbacks: Option<sys::fmi2CallbackFunctions> = unsafe { functions.as_ref() }.copied();
        // SAFETY: NULL or valid C strings per FMI 2.0.
        let name = unsafe { c_str(instance_name) };
        let label = name.unwrap_or("?");
        let sink: Box<dyn LogSink> = match &callbacks {
            Some(f) => Box::new(CallbackSink::new(f, label)),
            None => Box::new(NullSink),
        };
        let fail = |msg: String| -> fmi2Component {
            sink.emit(LogLevel::Error, LogCategory::Errors, &format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        if callbacks.is_none() {
            return std::ptr::null_mut();
        }
        let name = match name {
            Ok("") => return fail("instanceName must not be empty".into()),
            Ok(n) => n,
            Err(why) => return fail(format!("instanceName must be a UTF-8 C string, received {why}")),
        };
        if fmu_type != sys::fmi2Type_fmi2CoSimulation {
            return fail(format!(
                "fmuType must be fmi2CoSimulation ({}): this FMU implements Co-Simulation only, received {fmu_type}",
                sys::fmi2Type_fmi2CoSimulation
            ));
        }
        // SAFETY: as above.
        let guid = match unsafe { c_str(guid) } {
            Ok(g) => g,
            Err(why) => return fail(format!("fmuGUID must be a UTF-8 C string, received {why}")),
        };
        // SAFETY: as above.
        let location = match unsafe { c_str(resource_location) } {
            Ok(l) => Some(l),
            Err("NULL") => None,
            Err(why) => {
                sink.emit(LogLevel::Warning, LogCategory::Warnings, &format!("fmuResourceLocation ignored: {why}"));
                None
            }
        };
        let sink = Box::new(CallbackSink::new(callbacks.as_ref().expect("checked"), name));
        match Instance::matching(MODELS, Some(guid), name, location, sink, logging_on != 0) {
            Ok(instance) => Component::boxed(MAGIC, instance) as fmi2Component,
            Err(msg) => fail(msg),
        }
    }));
    r.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is NULL or a live component; it is invalid afterwards.
pub(crate) unsafe fn free_instance(c: fmi2Component) {
    unsafe { free_on(c, MAGIC, "fmi2FreeInstance") }
}

/// [`free_instance`] for the components marked `magic`.
///
/// # Safety
/// `c` is NULL or a live component of that ABI; it is invalid afterwards.
pub(crate) unsafe fn free_on(c: *mut std::ffi::c_void, magic: u64, function: &str) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: a live component per the contract.
        let comp = unsafe { &mut *(c as *mut Component) };
        if comp.magic != magic {
            return;
        }
        comp.magic = 0;
        let live = comp.instance.live_states();
        if live > 0 {
            comp.instance.log().event(&format!("{function}: freeing {live} FMU state(s) not freed by the importer"));
        }
        // SAFETY: created by Box::into_raw in `Component::boxed`, freed once (magic cleared above).
        drop(unsafe { Box::from_raw(c as *mut Component) });
    }));
}

/// # Safety
/// FMI 2.0 `fmi2SetDebugLogging` arguments.
pub(crate) unsafe fn set_debug_logging(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe { set_debug_logging_on(c, MAGIC, "fmi2SetDebugLogging", on != 0, n, categories) }
}

/// [`set_debug_logging`] for the components marked `magic`.
///
/// # Safety
/// `c` is NULL or a live component of that ABI; `categories` is NULL or `n` C strings.
pub(crate) unsafe fn set_debug_logging_on(
    c: *mut std::ffi::c_void,
    magic: u64,
    f: &str,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> fmi2Status {
    unsafe {
        run_on(c, magic, f, |comp| {
            let cats = slice(&mut comp.instance, f, categories, n, "categories")?;
            let names = c_strings(&mut comp.instance, f, cats, "categories")?;
            comp.instance.set_debug_logging(on, &names)
        })
    }
}

/// The `&str`s of an array of C strings, or an error (logged) naming the first that is NULL or
/// not UTF-8.
///
/// # Safety
/// Each pointer is NULL or a valid NUL-terminated string living for `'a`.
pub(crate) unsafe fn c_strings<'a>(
    inst: &mut Instance,
    function: &str,
    ptrs: &[*const c_char],
    what: &str,
) -> FmiResult<Vec<&'a str>> {
    let mut out = Vec::with_capacity(ptrs.len());
    for (i, p) in ptrs.iter().enumerate() {
        // SAFETY: per the contract above.
        match unsafe { c_str(*p) } {
            Ok(s) => out.push(s),
            Err(why) => return Err(inst.fail(function, ModelError::Error(format!("{what}[{i}] is {why}")))),
        }
    }
    Ok(out)
}

/// # Safety
/// `c` is NULL or a live component.
pub(crate) unsafe fn setup_experiment(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    unsafe {
        run(c, "fmi2SetupExperiment", |comp| {
            comp.instance.setup_experiment(
                (tolerance_defined != 0).then_some(tolerance),
                start,
                (stop_defined != 0).then_some(stop),
            )
        })
    }
}

/// # Safety
/// `c` is NULL or a live component.
pub(crate) unsafe fn enter_initialization_mode(c: fmi2Component) -> fmi2Status {
    unsafe { run(c, "fmi2EnterInitializationMode", |comp| comp.instance.enter_initialization_mode()) }
}

/// # Safety
/// `c` is NULL or a live component.
pub(crate) unsafe fn exit_initialization_mode(c: fmi2Component) -> fmi2Status {
    unsafe { run(c, "fmi2ExitInitializationMode", |comp| comp.instance.exit_initialization_mode()) }
}

/// # Safety
/// `c` is NULL or a live component.
pub(crate) unsafe fn terminate(c: fmi2Component) -> fmi2Status {
    unsafe { run(c, "fmi2Terminate", |comp| comp.instance.terminate()) }
}

/// # Safety
/// `c` is NULL or a live component.
pub(crate) unsafe fn reset(c: fmi2Component) -> fmi2Status {
    unsafe { run(c, "fmi2Reset", |comp| comp.instance.reset()) }
}

// ----- getters and setters --------------------------------------------------------------------

/// # Safety
/// FMI 2.0 `fmi2GetReal` arguments.
pub(crate) unsafe fn get_real(c: fmi2Component, vr: *const u32, n: usize, value: *mut fmi2Real) -> fmi2Status {
    const F: &str = "fmi2GetReal";
    unsafe {
        run(c, F, |comp| {
            let vrs = slice(&mut comp.instance, F, vr, n, "vr")?;
            let out = slice_mut(&mut comp.instance, F, value, n, "value")?;
            comp.instance.get_real(vrs, out)
        })
    }
}

/// # Safety
/// FMI 2.0 `fmi2GetInteger` arguments.
pub(crate) unsafe fn get_integer(c: fmi2Component, vr: *const u32, n: usize, value: *mut fmi2Integer) -> fmi2Status {
    const F: &str = "fmi2GetInteger";
    unsafe {
        run(c, F, |comp| {
            let vrs = slice(&mut comp.instance, F, vr, n, "vr")?;
            let out = slice_mut(&mut comp.instance, F, value, n, "value")?;
            comp.instance.get_integer(vrs, out)
        })
    }
}

/// # Safety
/// FMI 2.0 `fmi2GetBoolean` arguments.
pub(crate) unsafe fn get_boolean(c: fmi2Component, vr: *const u32, n: usize, value: *mut fmi2Boolean) -> fmi2Status {
    const F: &str = "fmi2GetBoolean";
    unsafe {
        run(c, F, |comp| {
            let vrs = slice(&mut comp.instance, F, vr, n, "vr")?;
            let out = slice_mut(&mut comp.instance, F, value, n, "value")?;
            // Small fixed buffer so that the common case does not allocate.
            let mut buf = [false; 32];
            let mut big;
            let tmp: &mut [bool] = if n <= buf.len() {
                &mut buf[..n]
            } else {
                big = vec![false; n];
                &mut big
            };
            comp.instance.get_boolean(vrs, tmp)?;
            for (o, b) in out.iter_mut().zip(tmp.iter()) {
                *o = fmi2Boolean::from(*b);
            }
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 `fmi2GetString` arguments.
pub(crate) unsafe fn get_string(c: fmi2Component, vr: *const u32, n: usize, value: *mut fmi2String) -> fmi2Status {
    const F: &str = "fmi2GetString";
    unsafe {
        run(c, F, |comp| {
            let vrs = slice(&mut comp.instance, F, vr, n, "vr")?;
            let out = slice_mut(&mut comp.instance, F, value, n, "value")?;
            let mut values = std::mem::take(&mut comp.string_values);
            let r = comp.instance.get_string(vrs, &mut values);
            if r.is_ok() {
                comp.hand_out_strings(&values, out);
            }
            comp.string_values = values;
            r
        })
    }
}

/// # Safety
/// FMI 2.0 `fmi2SetReal` arguments.
pub(crate) unsafe fn set_real(c: fmi2Component, vr: *const u32, n: usize, value: *const fmi2Real) -> fmi2Status {
    const F: &str = "fmi2SetReal";
    unsafe {
        run(c, F, |comp| {
            let vrs = slice(&mut comp.instance, F, vr, n, "vr")?;
            let vals = slice(&mut comp.instance, F, value, n, "value")?;
            comp.instance.set_real(vrs, vals)
        })
    }
}

/// # Safety
/// FMI 2.0 `fmi2SetInteger` arguments.
pub(crate) unsafe fn set_integer(c: fmi2Component, vr: *const u32, n: usize, value: *const fmi2Integer) -> fmi2Status {
    const F: &str = "fmi2SetInteger";
    unsafe {
        run(c, F, |comp| {
            let vrs = slice(&mut comp.instance, F, vr, n, "vr")?;
            let vals = slice(&mut comp.instance, F, value, n, "value")?;
            comp.instance.set_integer(vrs, vals)
        })
    }
}

/// # Safety
/// FMI 2.0 `fmi2SetBoolean` arguments.
pub(crate) unsafe fn set_boolean(c: fmi2Component, vr: *const u32, n: usize, value: *const fmi2Boolean) -> fmi2Status {
    const F: &str = "fmi2SetBoolean";
    unsafe {
        run(c, F, |comp| {
            let vrs = slice(&mut comp.instance, F, vr, n, "vr")?;
            let vals = slice(&mut comp.instance, F, value, n, "value")?;
            let mut buf = [false; 32];
            let mut big;
            let tmp: &mut [bool] = if n <= buf.len() {
                &mut buf[..n]
            } else {
                big = vec![false; n];
                &mut big
            };
            for (t, v) in tmp.iter_mut().zip(vals) {
                *t = *v != 0;
            }
            comp.instance.set_boolean(vrs, tmp)
        })
    }
}

/// # Safety
/// FMI 2.0 `fmi2SetString` arguments.
pub(crate) unsafe fn set_string(c: fmi2Component, vr: *const u32, n: usize, value: *const fmi2String) -> fmi2Status {
    const F: &str = "fmi2SetString";
    unsafe {
        run(c, F, |comp| {
            let vrs = slice(&mut comp.instance, F, vr, n, "vr")?;
            let vals = slice(&mut comp.instance, F, value, n, "value")?;
            let strs = c_strings(&mut comp.instance, F, vals, "value")?;
            comp.instance.set_string(vrs, &strs)
        })
    }
}

// ----- FMU state ------------------------------------------------------------------------------
//
// The `*_on` functions serve both ABIs (`fmi2FMUstate` and `fmi3FMUState` are both `void *`):
// `magic` names the ABI, `f` the function for the messages.

/// The ABI of a component: its magic and whether it is FMI 3.0 (for the functions' names).
#[derive(Clone, Copy)]
pub(crate) struct Abi {
    pub(crate) magic: u64,
    /// `fmi2GetFMUstate`, `fmi2SetFMUstate`, `fmi2FreeFMUstate`, `fmi2SerializedFMUstateSize`,
    /// `fmi2SerializeFMUstate`, `fmi2DeSerializeFMUstate` or the FMI 3.0 names.
    pub(crate) names: [&'static str; 6],
}

const ABI2: Abi = Abi {
    magic: MAGIC,
    names: [
        "fmi2GetFMUstate",
        "fmi2SetFMUstate",
        "fmi2FreeFMUstate",
        "fmi2SerializedFMUstateSize",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
    ],
};

type State = *mut std::ffi::c_void;

fn handle(state: State) -> Option<usize> {
    (!state.is_null()).then_some(state as usize)
}

/// # Safety
/// FMI 2.0 `fmi2GetFMUstate` arguments.
pub(crate) unsafe fn get_fmu_state(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe { get_fmu_state_on(ABI2, c, state) }
}

/// [`get_fmu_state`] of the ABI `abi`.
///
/// # Safety
/// `c` is NULL or a live component of `abi`; `state` is NULL or writable.
pub(crate) unsafe fn get_fmu_state_on(abi: Abi, c: State, state: *mut State) -> fmi2Status {
    let f = abi.names[0];
    unsafe {
        run_on(c, abi.magic, f, |comp| {
            non_null(&mut comp.instance, f, state, "FMUstate")?;
            let h = comp.instance.get_fmu_state(handle(*state))?;
            *state = h as State;
            Ok(())
        })
    }
}

/// # Safety
/// `c` is NULL or a live component; `state` is opaque (never dereferenced).
pub(crate) unsafe fn set_fmu_state(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe { set_fmu_state_on(ABI2, c, state) }
}

/// [`set_fmu_state`] of the ABI `abi`.
///
/// # Safety
/// `c` is NULL or a live component of `abi`; `state` is opaque (never dereferenced).
pub(crate) unsafe fn set_fmu_state_on(abi: Abi, c: State, state: State) -> fmi2Status {
    let f = abi.names[1];
    unsafe {
        run_on(c, abi.magic, f, |comp| match handle(state) {
            None => Err(comp.instance.fail(f, ModelError::Error("FMUstate is NULL".into()))),
            Some(h) => comp.instance.set_fmu_state(h),
        })
    }
}

/// # Safety
/// FMI 2.0 `fmi2FreeFMUstate` arguments.
pub(crate) unsafe fn free_fmu_state(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe { free_fmu_state_on(ABI2, c, state) }
}

/// [`free_fmu_state`] of the ABI `abi`.
///
/// # Safety
/// `c` is NULL or a live component of `abi`; `state` is NULL or writable.
pub(crate) unsafe fn free_fmu_state_on(abi: Abi, c: State, state: *mut State) -> fmi2Status {
    let f = abi.names[2];
    unsafe {
        run_on(c, abi.magic, f, |comp| {
            non_null(&mut comp.instance, f, state, "FMUstate")?;
            // FMI 2.0 and 3.0: a NULL *FMUstate is ignored.
            if let Some(h) = handle(*state) {
                comp.instance.free_fmu_state(h)?;
                *state = std::ptr::null_mut();
            }
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 `fmi2SerializedFMUstateSize` arguments.
pub(crate) unsafe fn serialized_size(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    unsafe { serialized_size_on(ABI2, c, state, size) }
}

/// [`serialized_size`] of the ABI `abi`.
///
/// # Safety
/// `c` is NULL or a live component of `abi`; `size` is NULL or writable.
pub(crate) unsafe fn serialized_size_on(abi: Abi, c: State, state: State, size: *mut usize) -> fmi2Status {
    let f = abi.names[3];
    unsafe {
        run_on(c, abi.magic, f, |comp| {
            non_null(&mut comp.instance, f, size, "size")?;
            let h = handle(state).ok_or_else(|| comp.instance.fail(f, ModelError::Error("FMUstate is NULL".into())))?;
            *size = comp.instance.serialized_size(h)?;
            Ok(())
        })
    }
}

/// # Safety
/// FMI 2.0 `fmi2SerializeFMUstate` arguments.
pub(crate) unsafe fn serialize_fmu_state(
    c: fmi2Component,
    state: fmi2FMUstate,
    out: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe { serialize_fmu_state_on(ABI2, c, state, out as *mut u8, size) }
}

/// [`serialize_fmu_state`] of the ABI `abi`.
///
/// # Safety
/// `c` is NULL or a live component of `abi`; `out` is NULL or `size` writable bytes.
pub(crate) unsafe fn serialize_fmu_state_on(abi: Abi, c: State, state: State, out: *mut u8, size: usize) -> fmi2Status {
    let f = abi.names[4];
    unsafe {
        run_on(c, abi.magic, f, |comp| {
            let h = handle(state).ok_or_else(|| comp.instance.fail(f, ModelError::Error("FMUstate is NULL".into())))?;
            let buf = slice_mut(&mut comp.instance, f, out, size, "serializedState")?;
            comp.instance.serialize_fmu_state(h, buf)
        })
    }
}

/// # Safety
/// FMI 2.0 `fmi2DeSerializeFMUstate` arguments.
pub(crate) unsafe fn deserialize_fmu_state(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe { deserialize_fmu_state_on(ABI2, c, bytes as *const u8, size, state) }
}

/// [`deserialize_fmu_state`] of the ABI `abi`.
///
/// # Safety
/// `c` is NULL or a live component of `abi`; `bytes` is NULL or `size` readable bytes; `state`
/// is NULL or writable.
pub(crate) unsafe fn deserialize_fmu_state_on(
    abi: Abi,
    c: State,
    bytes: *const u8,
    size: usize,
    state: *mut State,
) -> fmi2Status {
    let f = abi.names[5];
    unsafe {
        run_on(c, abi.magic, f, |comp| {
            non_null(&mut comp.instance, f, state, "FMUstate")?;
            let b = slice(&mut comp.instance, f, bytes, size, "serializedState")?;
            let h = comp.instance.deserialize_fmu_state(b, handle(*state))?;
            *state = h as State;
            Ok(())
        })
    }
}

// ----- capabilities not provided --------------------------------------------------------------

/// # Safety
/// `c` is NULL or a live component (no other argument is read).
pub(crate) unsafe fn unsupported(c: fmi2Component, function: &'static str, flag: &'static str) -> fmi2Status {
    unsafe { run(c, function, |comp| comp.instance.unsupported(function, flag)) }
}

// ----- Co-Simulation --------------------------------------------------------------------------

/// # Safety
/// `c` is NULL or a live component.
pub(crate) unsafe fn do_step(c: fmi2Component, t: fmi2Real, h: fmi2Real, no_prior: fmi2Boolean) -> fmi2Status {
    unsafe { run(c, "fmi2DoStep", |comp| comp.instance.do_step(t, h, no_prior != 0)) }
}

/// # Safety
/// `c` is NULL or a live component.
pub(crate) unsafe fn cancel_step(c: fmi2Component) -> fmi2Status {
    unsafe { run(c, "fmi2CancelStep", |comp| comp.instance.cancel_step()) }
}

fn kind_name(kind: sys::fmi2StatusKind) -> String {
    match kind {
        sys::fmi2StatusKind_fmi2DoStepStatus => "fmi2DoStepStatus".into(),
        sys::fmi2StatusKind_fmi2PendingStatus => "fmi2PendingStatus".into(),
        sys::fmi2StatusKind_fmi2LastSuccessfulTime => "fmi2LastSuccessfulTime".into(),
        sys::fmi2StatusKind_fmi2Terminated => "fmi2Terminated".into(),
        k => format!("{k} (not an fmi2StatusKind)"),
    }
}

/// # Safety
/// FMI 2.0 `fmi2GetStatus` arguments.
pub(crate) unsafe fn get_status(c: fmi2Component, kind: sys::fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    const F: &str = "fmi2GetStatus";
    unsafe {
        run(c, F, |comp| {
            non_null(&mut comp.instance, F, value, "value")?;
            comp.instance.status_unavailable(F, &kind_name(kind))
        })
    }
}

/// # Safety
/// FMI 2.0 `fmi2GetRealStatus` arguments.
pub(crate) unsafe fn get_real_status(c: fmi2Component, kind: sys::fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    unsafe {
        run(c, F, |comp| {
            non_null(&mut comp.instance, F, value, "value")?;
            if kind == sys::fmi2StatusKind_fmi2LastSuccessfulTime {
                *value = comp.instance.last_successful_time()?;
                Ok(())
            } else {
                comp.instance.status_unavailable(F, &kind_name(kind))
            }
        })
    }
}

/// # Safety
/// FMI 2.0 `fmi2GetIntegerStatus` arguments.
pub(crate) unsafe fn get_integer_status(
    c: fmi2Component,
    kind: sys::fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2GetIntegerStatus";
    unsafe {
        run(c, F, |comp| {
            non_null(&mut comp.instance, F, value, "value")?;
            comp.instance.status_unavailable(F, &kind_name(kind))
        })
    }
}

/// # Safety
/// FMI 2.0 `fmi2GetBooleanStatus` arguments.
pub(crate) unsafe fn get_boolean_status(
    c: fmi2Component,
    kind: sys::fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    unsafe {
        run(c, F, |comp| {
            non_null(&mut comp.instance, F, value, "value")?;
            if kind == sys::fmi2StatusKind_fmi2Terminated {
                *value = fmi2Boolean::from(comp.instance.terminated_status()?);
                Ok(())
            } else {
                comp.instance.status_unavailable(F, &kind_name(kind))
            }
        })
    }
}

/// # Safety
/// FMI 2.0 `fmi2GetStringStatus` arguments.
pub(crate) unsafe fn get_string_status(
    c: fmi2Component,
    kind: sys::fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2GetStringStatus";
    unsafe {
        run(c, F, |comp| {
            non_null(&mut comp.instance, F, value, "value")?;
            comp.instance.status_unavailable(F, &kind_name(kind))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn instantiate_tumbling() -> fmi2Component {
        let meta = (MODELS.iter().find(|m| m.name == "TumblingTarget").unwrap().meta)();
        let guid = CString::new(meta.guid.clone()).unwrap();
        let cb = sys::fmi2CallbackFunctions {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        };
        // SAFETY: valid C strings and callbacks that live for the call.
        let c = unsafe {
            instantiate(c"t".as_ptr(), sys::fmi2Type_fmi2CoSimulation, guid.as_ptr(), std::ptr::null(), &cb, 0, 0)
        };
        assert!(!c.is_null());
        c
    }

    #[test]
    fn a_panic_never_crosses_the_boundary() {
        let c = instantiate_tumbling();
        // SAFETY: `c` is live until freed below.
        unsafe {
            let st = run(c, "fmi2Test", |_| panic!("boom in model code"));
            assert_eq!(st, sys::fmi2Status_fmi2Error);
            let comp = &*(c as *mut Component);
            assert_eq!(comp.instance.state(), crate::fmu::instance::FmiState::Error);
            // the instance is usable again after a reset
            assert_eq!(reset(c), sys::fmi2Status_fmi2OK);
            assert_eq!(enter_initialization_mode(c), sys::fmi2Status_fmi2OK);
            free_instance(c);
        }
    }

    #[test]
    fn null_and_foreign_pointers_are_errors() {
        // SAFETY: NULL is allowed by the contract of every function.
        unsafe {
            assert_eq!(do_step(std::ptr::null_mut(), 0.0, 1.0, 0), sys::fmi2Status_fmi2Error);
            free_instance(std::ptr::null_mut());
        }
        let c = instantiate_tumbling();
        // SAFETY: `c` is live; NULL arrays with n > 0 must be refused, with n = 0 accepted.
        unsafe {
            assert_eq!(enter_initialization_mode(c), sys::fmi2Status_fmi2OK);
            assert_eq!(get_real(c, std::ptr::null(), 0, std::ptr::null_mut()), sys::fmi2Status_fmi2OK);
            let vr = [0u32];
            assert_eq!(get_real(c, vr.as_ptr(), 1, std::ptr::null_mut()), sys::fmi2Status_fmi2Error);
            assert_eq!(reset(c), sys::fmi2Status_fmi2OK);
            let mut state: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(get_fmu_state(c, &mut state), sys::fmi2Status_fmi2OK);
            assert!(!state.is_null());
            // a pointer this instance never handed out is refused without being dereferenced
            assert_eq!(set_fmu_state(c, 0x1234 as fmi2FMUstate), sys::fmi2Status_fmi2Error);
            assert_eq!(set_fmu_state(c, state), sys::fmi2Status_fmi2OK, "a valid state recovers the instance");
            assert_eq!(free_fmu_state(c, &mut state), sys::fmi2Status_fmi2OK);
            assert!(state.is_null());
            free_instance(c);
        }
    }
}
