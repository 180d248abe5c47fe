//! The fuzz harness of the exported FMI 2.0 (and, `call_sequence3`, FMI 3.0) C functions: what each target does with its bytes
//! and the invariants it checks. Shared by the libFuzzer targets (`fuzz/fuzz_targets/`) and by
//! the corpus replay that `cargo test` runs (`tests/fuzz_replay.rs` of the main crate), so the
//! committed corpus is checked on every test run with exactly the fuzzer's code.
//!
//! Invariants, checked after every call (a violation panics, which libFuzzer reports as a
//! crash with the input that caused it):
//! - no crash, no panic across the C boundary (both would kill the process);
//! - every status is one of the five `fmi2Status` values, and every non-OK status comes with a
//!   message through the logger callback during that call (fmi2Error and fmi2Fatal with an
//!   error message);
//! - after fmi2OK from fmi2GetReal, every value is finite;
//! - a state that fmi2SetFMUstate accepted can be saved, serialized and restored again;
//! - no hang: libFuzzer's `-timeout` (fuzz/run.sh) bounds each input, and the harness bounds
//!   the work it asks for (below).
//!
//! Bounded work. Until the FMU bounds the work of one call itself (issue 8: parameter ranges,
//! a limit per fmi2DoStep, states validated like set values), the harness keeps communication
//! steps ≤ 0.05 s, start times ≤ 1000 s, `controlPeriod` and `integrationStep` to sane values,
//! and steps a restored state only if its time and periods are sane. With
//! `FFS_FUZZ_UNBOUNDED=1` it passes everything as fuzzed; today that finds the known hangs of
//! issue 10 item 3/5 within seconds, and once those are fixed it is the mode to run.
//!
//! State bytes use no knowledge of the format beyond the envelope, and that through the crate's
//! own `fmu::state::{seal, open}`: the base states are produced by the FMU at start-up, edits
//! are applied to their payload, and the result is sealed with a recomputed checksum. A new
//! state format needs no change here.

#![allow(clippy::missing_safety_doc)]

use std::cell::RefCell;
use std::ffi::CString;
use std::path::PathBuf;
use std::sync::OnceLock;

use fmi_sys::fmi2 as sys;
use free_floating_servicer::fmi2::exports as x;
use free_floating_servicer::fmu::state;
use free_floating_servicer::fmu::variables::{Causality, VarType, Variability};
use free_floating_servicer::models::MODELS;
use free_floating_servicer::robot::NJ;

const OK: sys::fmi2Status = sys::fmi2Status_fmi2OK;
const WARNING: sys::fmi2Status = sys::fmi2Status_fmi2Warning;
const ERROR: sys::fmi2Status = sys::fmi2Status_fmi2Error;

/// Stack of the thread the URDF target runs on: what a master's worker thread may have.
pub const URDF_STACK: usize = 256 * 1024;
/// Most calls one call-sequence input makes.
const MAX_OPS: usize = 64;
/// Largest communication step in bounded mode (s).
const MAX_STEP: f64 = 0.05;

pub fn bounded() -> bool {
    std::env::var_os("FFS_FUZZ_UNBOUNDED").is_none()
}

// ----- logger ------------------------------------------------------------------------------------

thread_local! {
    /// Statuses of the messages logged on this thread, in order.
    static LOG: RefCell<Vec<sys::fmi2Status>> = const { RefCell::new(Vec::new()) };
}

/// The FMU always calls the logger as `logger(env, name, status, category, "%s", message)`.
/// A C-variadic function cannot be written in stable Rust; on x86-64 System V a variadic
/// call with six integer/pointer arguments passes them in the same registers as a call of a
/// six-argument function, so this function, cast to the variadic type, receives them. The
/// Microsoft x64 convention (win64) passes integer and pointer arguments of a variadic call
/// exactly as those of a prototyped one too (four registers, then the stack; only floating-point
/// values are also copied to integer registers), so the same holds there.
unsafe extern "C" fn logger(
    _env: sys::fmi2ComponentEnvironment,
    _name: sys::fmi2String,
    status: sys::fmi2Status,
    _category: sys::fmi2String,
    _format: sys::fmi2String,
    _message: sys::fmi2String,
) {
    LOG.with(|l| l.borrow_mut().push(status));
}

#[cfg(not(all(target_arch = "x86_64", any(target_os = "linux", target_os = "windows"))))]
compile_error!("the fuzz harness's logger relies on the x86-64 System V or Microsoft x64 calling convention");

fn callbacks() -> sys::fmi2CallbackFunctions {
    type Six = unsafe extern "C" fn(
        sys::fmi2ComponentEnvironment,
        sys::fmi2String,
        sys::fmi2Status,
        sys::fmi2String,
        sys::fmi2String,
        sys::fmi2String,
    );
    let six: Six = logger;
    // SAFETY: see `logger`: same registers and stack slots on x86-64 System V and Microsoft x64
    // (checked at compile time above).
    let variadic = unsafe { std::mem::transmute::<Six, unsafe extern "C" fn(_, _, _, _, _, ...)>(six) };
    sys::fmi2CallbackFunctions {
        logger: Some(variadic),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

fn log_len() -> usize {
    LOG.with(|l| l.borrow().len())
}

/// Runs one FMI call and checks its status against the log.
fn checked(what: &str, f: impl FnOnce() -> sys::fmi2Status) -> sys::fmi2Status {
    let before = log_len();
    let st = f();
    assert!(st <= sys::fmi2Status_fmi2Pending, "{what}: {st} is not an fmi2Status");
    if st != OK {
        let worst = LOG.with(|l| l.borrow()[before..].iter().copied().max());
        assert!(
            worst.is_some_and(|w| w >= WARNING),
            "{what} returned status {st} without a message through the logger"
        );
        if st >= ERROR {
            assert!(worst.is_some_and(|w| w >= ERROR), "{what} returned status {st} without an error message");
        }
    }
    LOG.with(|l| l.borrow_mut().clear());
    st
}

// ----- the models and the environment ------------------------------------------------------------

struct Model {
    guid: CString,
    /// Every Real (to check after fmi2GetReal), Integer, Boolean, String value reference.
    reals: Vec<u32>,
    integers: Vec<u32>,
    booleans: Vec<u32>,
    strings: Vec<u32>,
    /// Settable Reals (parameters and inputs), with their names.
    settable_reals: Vec<(u32, String)>,
    /// The period parameters whose values bound the work of a step, if the model has them.
    periods: Vec<u32>,
}

impl Model {
    fn of(name: &str) -> Model {
        let entry = MODELS.iter().find(|m| m.name == name).expect("model");
        let meta = (entry.meta)();
        let by = |t: VarType| meta.variables.iter().filter(|v| v.var_type == t).map(|v| v.vr).collect::<Vec<_>>();
        Model {
            guid: CString::new(meta.guid.clone()).expect("GUID"),
            reals: by(VarType::Real),
            integers: by(VarType::Integer),
            booleans: by(VarType::Boolean),
            strings: by(VarType::String),
            settable_reals: meta
                .variables
                .iter()
                .filter(|v| {
                    v.var_type == VarType::Real
                        && matches!(v.causality, Causality::Parameter | Causality::Input)
                        && v.variability != Variability::Constant
                })
                .map(|v| (v.vr, v.name.clone()))
                .collect(),
            periods: meta
                .variables
                .iter()
                .filter(|v| v.name == "controlPeriod" || v.name == "integrationStep")
                .map(|v| v.vr)
                .collect(),
        }
    }
}

struct Env {
    models: [Model; 2],
    /// A resources folder with the FMU's resources (servicer.urdf) and its URI.
    resources: PathBuf,
    uri: CString,
    /// Where the URDF target writes its text, named `fuzz.urdf` relative to `resources`.
    urdf_file: PathBuf,
    /// One real serialized state per model, made by the FMU itself at start-up.
    base_states: [Vec<u8>; 2],
}

fn env() -> &'static Env {
    static ENV: OnceLock<Env> = OnceLock::new();
    ENV.get_or_init(|| {
        let resources = std::env::temp_dir().join(format!("ffs fuzz resources {}", std::process::id()));
        std::fs::create_dir_all(&resources).expect("temp dir");
        std::fs::write(resources.join("servicer.urdf"), include_str!("../../resources/servicer.urdf"))
            .expect("write servicer.urdf");
        let uri = CString::new(file_uri(&resources)).expect("URI");
        let models = [Model::of("FreeFloatingServicer"), Model::of("TumblingTarget")];
        let mut env = Env {
            urdf_file: resources.join("fuzz.urdf"),
            resources,
            uri,
            models,
            base_states: [Vec::new(), Vec::new()],
        };
        env.base_states = [base_state(&env, 0), base_state(&env, 1)];
        env
    })
}

/// The `file:` URI of a local folder as importers send it: `file:///tmp/…` on Linux,
/// `file:///C:/…` on Windows (backslashes as slashes, the drive letter's colon kept).
fn file_uri(path: &std::path::Path) -> String {
    let p = path.to_string_lossy().replace('\\', "/");
    let p = if p.starts_with('/') { p } else { format!("/{p}") };
    format!("file://{}", percent_encode(&p))
}

fn percent_encode(path: &str) -> String {
    let mut s = String::new();
    for b in path.bytes() {
        if b.is_ascii_alphanumeric() || b"/-_.~:".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

/// An instance of model `m` (or NULL, checked to have logged an error).
unsafe fn instantiate(
    env: &Env,
    m: usize,
    name: &CString,
    uri: Option<&CString>,
    logging_on: bool,
) -> sys::fmi2Component {
    let cb = callbacks();
    let before = log_len();
    let c = unsafe {
        x::fmi2Instantiate(
            name.as_ptr(),
            sys::fmi2Type_fmi2CoSimulation,
            env.models[m].guid.as_ptr(),
            uri.map_or(std::ptr::null(), |u| u.as_ptr()),
            &cb,
            0,
            i32::from(logging_on),
        )
    };
    if c.is_null() {
        let worst = LOG.with(|l| l.borrow()[before..].iter().copied().max());
        assert!(worst.is_some_and(|w| w >= ERROR), "fmi2Instantiate returned NULL without an error message");
    }
    LOG.with(|l| l.borrow_mut().clear());
    c
}

/// fmi2GetReal of every Real; if OK, all must be finite.
unsafe fn get_all_reals(m: &Model, c: sys::fmi2Component) -> sys::fmi2Status {
    let mut out = vec![0.0; m.reals.len()];
    let st = checked("fmi2GetReal", || unsafe { x::fmi2GetReal(c, m.reals.as_ptr(), m.reals.len(), out.as_mut_ptr()) });
    if st == OK {
        for (vr, v) in m.reals.iter().zip(&out) {
            assert!(v.is_finite(), "fmi2GetReal returned fmi2OK with value reference {vr} = {v} (model {:?})", m.guid);
        }
    }
    st
}

unsafe fn init(c: sys::fmi2Component) -> bool {
    let st = checked("fmi2SetupExperiment", || unsafe { x::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) });
    st == OK
        && checked("fmi2EnterInitializationMode", || unsafe { x::fmi2EnterInitializationMode(c) }) == OK
        && checked("fmi2ExitInitializationMode", || unsafe { x::fmi2ExitInitializationMode(c) }) == OK
}

/// A real state of model `m`, serialized: after 37 steps of the default run.
fn base_state(env: &Env, m: usize) -> Vec<u8> {
    let h = if m == 0 { 1e-3 } else { 1e-2 };
    unsafe {
        let c = instantiate(env, m, &CString::new("base").expect("name"), Some(&env.uri), false);
        assert!(!c.is_null() && init(c), "the base state's run");
        let mut t = 0.0;
        for _ in 0..37 {
            assert_eq!(x::fmi2DoStep(c, t, h, 1), OK);
            t += h;
        }
        let mut s: sys::fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(x::fmi2GetFMUstate(c, &mut s), OK);
        let mut n = 0usize;
        assert_eq!(x::fmi2SerializedFMUstateSize(c, s, &mut n), OK);
        let mut bytes = vec![0u8; n];
        assert_eq!(x::fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr() as *mut sys::fmi2Byte, n), OK);
        x::fmi2FreeInstance(c);
        bytes
    }
}

// ----- reading the fuzzer's bytes ----------------------------------------------------------------

struct Bytes<'a> {
    d: &'a [u8],
    i: usize,
}

/// Values that reach the interesting branches; the fuzzer can also give raw bits.
const INTERESTING: [f64; 32] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    1e-3,
    5e-4,
    2.5e-4,
    1e-2,
    0.1,
    0.5,
    2.0,
    10.0,
    1e3,
    1e6,
    1e15,
    1e300,
    -1e300,
    1e-12,
    5e-324,
    f64::MIN_POSITIVE,
    f64::MAX,
    f64::MIN,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.6,
    3.7e-3,
    1e-9,
    12.0,
    8.0,
    3e-4,
    1e-4,
];

impl<'a> Bytes<'a> {
    fn new(d: &'a [u8]) -> Self {
        Bytes { d, i: 0 }
    }
    fn done(&self) -> bool {
        self.i >= self.d.len()
    }
    fn u8(&mut self) -> u8 {
        let b = self.d.get(self.i).copied().unwrap_or(0);
        self.i += 1;
        b
    }
    fn u16(&mut self) -> u16 {
        u16::from_le_bytes([self.u8(), self.u8()])
    }
    fn bool(&mut self) -> bool {
        self.u8() & 1 == 1
    }
    fn f64(&mut self) -> f64 {
        let b = self.u8();
        if b < 0xc0 {
            INTERESTING[b as usize % INTERESTING.len()]
        } else {
            let mut a = [0u8; 8];
            for x in &mut a {
                *x = self.u8();
            }
            f64::from_le_bytes(a)
        }
    }
    fn rest(&mut self) -> &'a [u8] {
        let r = self.d.get(self.i..).unwrap_or(&[]);
        self.i = self.d.len();
        r
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> Option<T> {
        self.index(xs.len()).map(|i| xs[i])
    }
    fn index(&mut self, len: usize) -> Option<usize> {
        (len > 0).then(|| self.u16() as usize % len)
    }
    /// Up to 255 raw bytes.
    fn chunk(&mut self) -> &'a [u8] {
        let n = self.u8() as usize;
        let start = self.i.min(self.d.len());
        let end = (start + n).min(self.d.len());
        self.i = end;
        &self.d[start..end]
    }
}

fn cstring(b: &[u8]) -> CString {
    CString::new(b.iter().copied().filter(|&c| c != 0).collect::<Vec<u8>>()).expect("no NUL")
}

const URDF_NAMES: [&str; 10] = [
    "servicer.urdf",
    "./servicer.urdf",
    "",
    "../servicer.urdf",
    "a/../../x",
    "missing.urdf",
    "/dev/zero",
    "/dev/urandom",
    "/",
    "robots/../servicer.urdf",
];

// ----- target (a): call sequences ----------------------------------------------------------------

/// Random call sequences with values and step sizes, on either model.
pub fn call_sequence(data: &[u8]) {
    let env = env();
    let bounded = bounded();
    let mut r = Bytes::new(data);
    let mut m = (r.u8() % 2) as usize;
    let name = CString::new("fuzz").expect("name");
    let mut c = unsafe { instantiate(env, m, &name, Some(&env.uri), r.bool()) };
    let mut t = 0.0f64;
    let mut states: Vec<sys::fmi2FMUstate> = Vec::new();
    let mut ops = 0;
    while !r.done() && ops < MAX_OPS {
        ops += 1;
        let op = r.u8() % 24;
        if c.is_null() && op != 22 {
            continue;
        }
        let model = &env.models[m];
        unsafe {
            match op {
                0 => {
                    let (tol_on, tol, start, stop_on, stop) = (r.bool(), r.f64(), r.f64(), r.bool(), r.f64());
                    let start = if bounded && !(start.abs() <= 1e3) { 0.0 } else { start };
                    if checked("fmi2SetupExperiment", || {
                        x::fmi2SetupExperiment(c, i32::from(tol_on), tol, start, i32::from(stop_on), stop)
                    }) == OK
                    {
                        t = start;
                    }
                }
                1 => {
                    checked("fmi2EnterInitializationMode", || x::fmi2EnterInitializationMode(c));
                }
                2 => {
                    checked("fmi2ExitInitializationMode", || x::fmi2ExitInitializationMode(c));
                }
                3 | 4 | 23 => {
                    let n = if op == 23 { 1 + r.u8() % 20 } else { 1 };
                    let mut h = if op == 23 { 1e-3 } else { r.f64() };
                    if bounded && h > MAX_STEP {
                        h = MAX_STEP;
                    }
                    let at = if op == 4 { r.f64() } else { t };
                    for _ in 0..n {
                        let now = if op == 4 { at } else { t };
                        if checked("fmi2DoStep", || x::fmi2DoStep(c, now, h, i32::from(r.bool()))) == OK {
                            t = now + h;
                            get_all_reals(model, c);
                        } else {
                            break;
                        }
                    }
                }
                5 | 6 => {
                    let k = r.u8() as usize % 4 + 1;
                    let mut vrs = Vec::new();
                    let mut vals = Vec::new();
                    for _ in 0..k {
                        let Some(i) = r.index(model.settable_reals.len()) else { break };
                        let (vr, name) = &model.settable_reals[i];
                        let vr = *vr;
                        let mut v = r.f64();
                        if bounded && name == "controlPeriod" {
                            v = [1e-3, 2e-3, 5e-4][r.u8() as usize % 3];
                        } else if bounded && name == "integrationStep" {
                            v = [0.0, 1e-3, 5e-4, 2.5e-4, 3e-4][r.u8() as usize % 5];
                        }
                        vrs.push(vr);
                        vals.push(v);
                    }
                    if op == 6 {
                        // a bad value reference or a length mismatch now and then
                        vrs.push(r.u16() as u32 * 7);
                        vals.push(r.f64());
                    }
                    checked("fmi2SetReal", || x::fmi2SetReal(c, vrs.as_ptr(), vrs.len(), vals.as_ptr()));
                }
                7 => {
                    let vr = r.pick(&model.integers).unwrap_or(u32::MAX);
                    let v = [0, 1, 2, 3, -1, 99, i32::MIN, i32::MAX][r.u8() as usize % 8];
                    checked("fmi2SetInteger", || x::fmi2SetInteger(c, &vr, 1, &v));
                }
                8 => {
                    let vr = r.pick(&model.booleans).unwrap_or(u32::MAX);
                    let v = [0, 1, 2, -1][r.u8() as usize % 4];
                    checked("fmi2SetBoolean", || x::fmi2SetBoolean(c, &vr, 1, &v));
                }
                9 => {
                    let vr = r.pick(&model.strings).unwrap_or(u32::MAX);
                    let s = match r.u8() % 4 {
                        0 => cstring(r.chunk()),
                        1 => cstring("a/".repeat(3000).as_bytes()),
                        _ => cstring(URDF_NAMES[r.u8() as usize % URDF_NAMES.len()].as_bytes()),
                    };
                    let p = s.as_ptr();
                    checked("fmi2SetString", || x::fmi2SetString(c, &vr, 1, &p));
                }
                10 => {
                    get_all_reals(model, c);
                }
                11 => {
                    let mut iv = vec![0; model.integers.len()];
                    checked("fmi2GetInteger", || {
                        x::fmi2GetInteger(c, model.integers.as_ptr(), iv.len(), iv.as_mut_ptr())
                    });
                    let mut bv = vec![0; model.booleans.len()];
                    checked("fmi2GetBoolean", || {
                        x::fmi2GetBoolean(c, model.booleans.as_ptr(), bv.len(), bv.as_mut_ptr())
                    });
                    let mut sv: Vec<sys::fmi2String> = vec![std::ptr::null(); model.strings.len()];
                    checked("fmi2GetString", || x::fmi2GetString(c, model.strings.as_ptr(), sv.len(), sv.as_mut_ptr()));
                }
                12 => {
                    checked("fmi2Terminate", || x::fmi2Terminate(c));
                }
                13 => {
                    if checked("fmi2Reset", || x::fmi2Reset(c)) == OK {
                        t = 0.0;
                    }
                }
                14 => {
                    if states.len() < 4 {
                        let mut s: sys::fmi2FMUstate = std::ptr::null_mut();
                        if checked("fmi2GetFMUstate", || x::fmi2GetFMUstate(c, &mut s)) == OK {
                            assert!(!s.is_null(), "fmi2GetFMUstate OK with NULL");
                            states.push(s);
                        }
                    } else if let Some(&s) = states.get(r.u8() as usize % states.len()) {
                        let mut s = s;
                        checked("fmi2GetFMUstate (overwrite)", || x::fmi2GetFMUstate(c, &mut s));
                    }
                }
                15 => {
                    if let Some(s) = r.pick(&states) {
                        if checked("fmi2SetFMUstate", || x::fmi2SetFMUstate(c, s)) == OK {
                            let mut now = 0.0;
                            if x::fmi2GetRealStatus(c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut now) == OK {
                                t = now;
                            }
                            LOG.with(|l| l.borrow_mut().clear());
                        }
                    }
                }
                16 => {
                    if !states.is_empty() {
                        let i = r.u8() as usize % states.len();
                        let mut s = states[i];
                        if checked("fmi2FreeFMUstate", || x::fmi2FreeFMUstate(c, &mut s)) == OK {
                            assert!(s.is_null(), "fmi2FreeFMUstate must set the pointer to NULL");
                            states.remove(i);
                        }
                    }
                }
                17 => {
                    if let Some(s) = r.pick(&states) {
                        let mut n = 0usize;
                        if checked("fmi2SerializedFMUstateSize", || x::fmi2SerializedFMUstateSize(c, s, &mut n)) == OK {
                            let mut buf = vec![0u8; n];
                            let size = if r.u8() % 8 == 0 { n.saturating_sub(1) } else { n };
                            let st = checked("fmi2SerializeFMUstate", || {
                                x::fmi2SerializeFMUstate(c, s, buf.as_mut_ptr() as *mut sys::fmi2Byte, size)
                            });
                            if st == OK && states.len() < 4 {
                                let mut d: sys::fmi2FMUstate = std::ptr::null_mut();
                                if checked("fmi2DeSerializeFMUstate", || {
                                    x::fmi2DeSerializeFMUstate(c, buf.as_ptr() as *const sys::fmi2Byte, n, &mut d)
                                }) == OK
                                {
                                    states.push(d);
                                }
                            }
                        }
                    }
                }
                18 => {
                    // Categories, never switching errors and warnings off: their messages are
                    // what the "non-OK status is logged" invariant reads.
                    let on = r.bool();
                    let names: &[&[u8]] = if on {
                        &[b"logEvents", b"logWarnings", b"logErrors", b"logAll", b"logNothing", b""]
                    } else {
                        &[b"logEvents", b"logAll"]
                    };
                    let k = r.u8() as usize % 3;
                    let cats: Vec<CString> = (0..k).map(|_| cstring(names[r.u8() as usize % names.len()])).collect();
                    let ptrs: Vec<sys::fmi2String> = cats.iter().map(|s| s.as_ptr()).collect();
                    let on = if k == 0 { 1 } else { i32::from(on) };
                    checked("fmi2SetDebugLogging", || x::fmi2SetDebugLogging(c, on, ptrs.len(), ptrs.as_ptr()));
                }
                19 => {
                    let kind = r.u8() as u32 % 5;
                    let mut st: sys::fmi2Status = 0;
                    let mut real = 0.0;
                    let mut int = 0;
                    let mut b = 0;
                    let mut s: sys::fmi2String = std::ptr::null();
                    match r.u8() % 5 {
                        0 => checked("fmi2GetStatus", || x::fmi2GetStatus(c, kind, &mut st)),
                        1 => checked("fmi2GetRealStatus", || x::fmi2GetRealStatus(c, kind, &mut real)),
                        2 => checked("fmi2GetIntegerStatus", || x::fmi2GetIntegerStatus(c, kind, &mut int)),
                        3 => checked("fmi2GetBooleanStatus", || x::fmi2GetBooleanStatus(c, kind, &mut b)),
                        _ => checked("fmi2GetStringStatus", || x::fmi2GetStringStatus(c, kind, &mut s)),
                    };
                }
                20 => {
                    match r.u8() % 4 {
                        0 => checked("fmi2CancelStep", || x::fmi2CancelStep(c)),
                        1 => checked("fmi2GetDirectionalDerivative", || {
                            x::fmi2GetDirectionalDerivative(
                                c,
                                std::ptr::null(),
                                0,
                                std::ptr::null(),
                                0,
                                std::ptr::null(),
                                std::ptr::null_mut(),
                            )
                        }),
                        2 => checked("fmi2SetRealInputDerivatives", || {
                            x::fmi2SetRealInputDerivatives(c, std::ptr::null(), 0, std::ptr::null(), std::ptr::null())
                        }),
                        _ => checked("fmi2GetRealOutputDerivatives", || {
                            x::fmi2GetRealOutputDerivatives(
                                c,
                                std::ptr::null(),
                                0,
                                std::ptr::null(),
                                std::ptr::null_mut(),
                            )
                        }),
                    };
                }
                21 => {
                    // NULL arrays with a length, unknown value references
                    let mut v = 0.0;
                    let vr = r.u16() as u32 + model.reals.len() as u32;
                    match r.u8() % 3 {
                        0 => checked("fmi2GetReal(NULL)", || x::fmi2GetReal(c, std::ptr::null(), 1, &mut v)),
                        1 => checked("fmi2GetReal(bad vr)", || x::fmi2GetReal(c, &vr, 1, &mut v)),
                        _ => checked("fmi2SetReal(NULL)", || x::fmi2SetReal(c, std::ptr::null(), 2, std::ptr::null())),
                    };
                }
                _ => {
                    // free and instantiate again, maybe the other model, maybe with odd arguments
                    if !c.is_null() {
                        x::fmi2FreeInstance(c);
                        states.clear();
                    }
                    m = (r.u8() % 2) as usize;
                    let (name, uri) = match r.u8() % 6 {
                        0 => (CString::new("").expect("empty"), Some(env.uri.clone())),
                        1 => (cstring(&[0xff, 0xfe]), Some(env.uri.clone())),
                        2 => (name.clone(), None),
                        3 => (name.clone(), Some(CString::new("http://host/resources").expect("uri"))),
                        4 => (name.clone(), Some(CString::new("file:///a%2").expect("uri"))),
                        _ => (name.clone(), Some(env.uri.clone())),
                    };
                    c = instantiate(env, m, &name, uri.as_ref(), r.bool());
                    t = 0.0;
                }
            }
        }
    }
    if !c.is_null() {
        unsafe { x::fmi2FreeInstance(c) };
    }
    LOG.with(|l| l.borrow_mut().clear());
}

// ----- target (b): URDF text ---------------------------------------------------------------------

/// URDF text written to the resources folder and read, on a thread with a 256 KB stack, the
/// way the FMU reads it (`Model::from_urdf_file`: the bounded pass, then urdf-rs and the model
/// checks); then, for every text that loads and for one in eight of the others (chosen by
/// length, so the choice is deterministic), loaded by a FreeFloatingServicer instance through
/// the C functions, with a few steps and the outputs checked. (Instantiating the servicer costs
/// milliseconds; reading the file alone keeps the fuzzer fast on the parser.)
pub fn urdf_text(data: &[u8]) {
    let env = env();
    std::fs::write(&env.urdf_file, data).expect("write fuzz.urdf");
    let path = env.urdf_file.clone();
    let direct = std::thread::Builder::new()
        .stack_size(URDF_STACK)
        .spawn(move || free_floating_servicer::robot::Model::<NJ>::from_urdf_file(&path).is_ok())
        .expect("spawn")
        .join();
    let loads = match direct {
        Ok(ok) => ok,
        Err(p) => std::panic::resume_unwind(p),
    };
    if !loads && data.len() % 8 != 0 {
        return;
    }
    let t = std::thread::Builder::new()
        .stack_size(URDF_STACK)
        .spawn(move || unsafe {
            let m = &env.models[0];
            let c = instantiate(env, 0, &CString::new("urdf").expect("name"), Some(&env.uri), false);
            assert!(!c.is_null(), "instantiate with the default URDF");
            let vr = m.strings[0];
            let name = CString::new("fuzz.urdf").expect("name");
            let p = name.as_ptr();
            let mut ok = checked("fmi2SetupExperiment", || x::fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0)) == OK;
            ok = ok && checked("fmi2EnterInitializationMode", || x::fmi2EnterInitializationMode(c)) == OK;
            ok = ok && checked("fmi2SetString(urdf)", || x::fmi2SetString(c, &vr, 1, &p)) == OK;
            if ok && checked("fmi2ExitInitializationMode", || x::fmi2ExitInitializationMode(c)) == OK {
                get_all_reals(m, c);
                let mut t = 0.0;
                for _ in 0..3 {
                    if checked("fmi2DoStep", || x::fmi2DoStep(c, t, 1e-3, 1)) != OK {
                        break;
                    }
                    t += 1e-3;
                    get_all_reals(m, c);
                }
            }
            x::fmi2FreeInstance(c);
        })
        .expect("spawn");
    if let Err(p) = t.join() {
        std::panic::resume_unwind(p);
    }
}

// ----- target (c): FMU-state bytes ---------------------------------------------------------------

/// Bytes given to fmi2DeSerializeFMUstate and then fmi2SetFMUstate: as they are, as a payload
/// sealed in a valid envelope, or as edits of a real state's payload, sealed again (so the
/// checksum does not stop the fuzzer at the door).
pub fn state_bytes(data: &[u8]) {
    let env = env();
    let bounded = bounded();
    let mut r = Bytes::new(data);
    let m = (r.u8() % 2) as usize;
    let model = &env.models[m];
    let guid = model.guid.to_str().expect("GUID");
    let mode = r.u8() % 4;
    let initialize_byte = r.u8();
    let bytes = match mode {
        0 => r.rest().to_vec(),
        1 => state::seal(guid, r.rest()),
        _ => {
            let mut p = state::open(guid, &env.base_states[m]).expect("the base state opens").to_vec();
            while !r.done() && !p.is_empty() {
                let at = r.u16() as usize % p.len();
                match r.u8() % 6 {
                    0 => p[at] = r.u8(),
                    1 => p[at] ^= 1 << (r.u8() % 8),
                    2 => {
                        let v = r.f64().to_le_bytes();
                        let end = (at + 8).min(p.len());
                        p[at..end].copy_from_slice(&v[..end - at]);
                    }
                    3 => p.truncate(at),
                    4 => p.insert(at, r.u8()),
                    _ => {
                        p.remove(at);
                    }
                }
            }
            state::seal(guid, &p)
        }
    };
    unsafe {
        // One instance per model is kept and put back into the base state before each input
        // (instantiating the servicer costs milliseconds); one input in eight, and whenever
        // the kept one cannot be restored, uses a fresh instance instead, initialized or not.
        let fresh = initialize_byte % 8 == 0;
        let c = if fresh { fresh_instance(env, m, initialize_byte & 8 != 0) } else { kept_instance(env, m) };
        let mut s: sys::fmi2FMUstate = std::ptr::null_mut();
        let st = checked("fmi2DeSerializeFMUstate", || {
            x::fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const sys::fmi2Byte, bytes.len(), &mut s)
        });
        if st == OK && checked("fmi2SetFMUstate", || x::fmi2SetFMUstate(c, s)) == OK {
            get_all_reals(model, c);
            // What was accepted can be saved and restored again.
            let mut again: sys::fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(checked("fmi2GetFMUstate", || x::fmi2GetFMUstate(c, &mut again)), OK, "save a restored state");
            let mut n = 0usize;
            assert_eq!(x::fmi2SerializedFMUstateSize(c, again, &mut n), OK);
            let mut buf = vec![0u8; n];
            assert_eq!(x::fmi2SerializeFMUstate(c, again, buf.as_mut_ptr() as *mut sys::fmi2Byte, n), OK);
            let mut back: sys::fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(
                checked("fmi2DeSerializeFMUstate", || x::fmi2DeSerializeFMUstate(
                    c,
                    buf.as_ptr() as *const sys::fmi2Byte,
                    n,
                    &mut back
                )),
                OK,
                "a state the FMU saved is accepted back"
            );
            assert_eq!(checked("fmi2SetFMUstate", || x::fmi2SetFMUstate(c, back)), OK, "and restored");
            // Step on, if the restored values keep the work of a step bounded.
            let mut t = 0.0;
            let has_time = x::fmi2GetRealStatus(c, sys::fmi2StatusKind_fmi2LastSuccessfulTime, &mut t) == OK;
            LOG.with(|l| l.borrow_mut().clear());
            let mut periods = vec![0.0; model.periods.len()];
            let sane = x::fmi2GetReal(c, model.periods.as_ptr(), periods.len(), periods.as_mut_ptr()) == OK
                && periods.iter().all(|p| *p == 0.0 || (1e-4..=1.0).contains(p));
            LOG.with(|l| l.borrow_mut().clear());
            if has_time && (!bounded || (sane && t.abs() <= 1e6)) {
                for _ in 0..3 {
                    if checked("fmi2DoStep", || x::fmi2DoStep(c, t, 1e-3, 1)) != OK {
                        break;
                    }
                    t += 1e-3;
                    get_all_reals(model, c);
                }
            }
            free_state(c, again);
            free_state(c, back);
        }
        if !s.is_null() {
            free_state(c, s);
        }
        if fresh {
            x::fmi2FreeInstance(c);
        }
    }
    LOG.with(|l| l.borrow_mut().clear());
}

unsafe fn free_state(c: sys::fmi2Component, s: sys::fmi2FMUstate) {
    let mut s = s;
    checked("fmi2FreeFMUstate", || unsafe { x::fmi2FreeFMUstate(c, &mut s) });
}

unsafe fn fresh_instance(env: &Env, m: usize, initialize: bool) -> sys::fmi2Component {
    let c = unsafe { instantiate(env, m, &CString::new("state").expect("name"), Some(&env.uri), false) };
    assert!(!c.is_null());
    if initialize {
        unsafe { init(c) };
    }
    c
}

thread_local! {
    /// Per model: a kept instance and the base state deserialized into it.
    static KEPT: RefCell<[Option<(usize, usize)>; 2]> = const { RefCell::new([None, None]) };
}

/// The kept instance of model `m`, restored to the base state (made anew if that fails).
unsafe fn kept_instance(env: &Env, m: usize) -> sys::fmi2Component {
    let restored = KEPT.with(|k| {
        k.borrow()[m]
            .filter(|&(c, s)| unsafe { x::fmi2SetFMUstate(c as sys::fmi2Component, s as sys::fmi2FMUstate) } == OK)
    });
    LOG.with(|l| l.borrow_mut().clear());
    if let Some((c, _)) = restored {
        return c as sys::fmi2Component;
    }
    KEPT.with(|k| {
        if let Some((c, _)) = k.borrow_mut()[m].take() {
            unsafe { x::fmi2FreeInstance(c as sys::fmi2Component) };
        }
    });
    let c = unsafe { fresh_instance(env, m, false) };
    let base = &env.base_states[m];
    let mut s: sys::fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(unsafe { x::fmi2DeSerializeFMUstate(c, base.as_ptr() as *const sys::fmi2Byte, base.len(), &mut s) }, OK);
    assert_eq!(unsafe { x::fmi2SetFMUstate(c, s) }, OK, "the base state restores");
    KEPT.with(|k| k.borrow_mut()[m] = Some((c as usize, s as usize)));
    LOG.with(|l| l.borrow_mut().clear());
    c
}

/// Which target a corpus folder belongs to.
/// The inputs of `target` in the folders `sets` under `root` (each with a `<target>/` folder;
/// a missing one holds none), sorted by name.
pub fn corpus_files(root: &std::path::Path, target: &str, sets: &[&str]) -> Vec<PathBuf> {
    let mut files = Vec::new();
    for set in sets {
        let dir = root.join(set).join(target);
        if !dir.is_dir() {
            continue;
        }
        let entries = std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
        files.extend(entries.map(|e| e.unwrap_or_else(|e| panic!("{}: {e}", dir.display())).path()));
    }
    files.sort();
    files
}

/// Replays `files` through [`run`] (the corpus replay of `cargo test` and of the foreign-platform
/// check, docs/fuzzing.md): a violated invariant panics, naming the file, and so does an input
/// that runs longer than fuzz/run.sh's `-timeout` of 10 s. Returns the number replayed.
pub fn replay_files(target: &str, files: &[PathBuf]) -> usize {
    let t = std::time::Instant::now();
    for f in files {
        let data = std::fs::read(f).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        let start = std::time::Instant::now();
        if let Err(p) = std::panic::catch_unwind(|| run(target, &data)) {
            panic!("{}: {}", f.display(), p.downcast_ref::<String>().map_or("panic", |s| s.as_str()));
        }
        let took = start.elapsed();
        assert!(took < std::time::Duration::from_secs(10), "{}: {took:?}", f.display());
    }
    println!("{target}: {} inputs replayed in {:.2} s", files.len(), t.elapsed().as_secs_f64());
    files.len()
}

pub fn run(target: &str, data: &[u8]) {
    match target {
        "call_sequence" => call_sequence(data),
        "call_sequence3" => call_sequence3(data),
        "urdf_text" => urdf_text(data),
        "state_bytes" => state_bytes(data),
        other => panic!("no fuzz target {other}"),
    }
}

// ----- target (d): FMI 3.0 call sequences --------------------------------------------------------

use fmi_sys::fmi3 as s3;
use free_floating_servicer::fmi3::exports as x3;

/// The FMI 3.0 logger: the same log as FMI 2.0's (statuses have the same values).
unsafe extern "C" fn logger3(
    _env: s3::fmi3InstanceEnvironment,
    status: s3::fmi3Status,
    _c: s3::fmi3String,
    _m: s3::fmi3String,
) {
    LOG.with(|l| l.borrow_mut().push(status));
}

/// One FMI 3.0 variable of a model: value reference, size, type, settable (not a period).
struct Var3 {
    vr: u32,
    len: usize,
    ty: VarType,
    settable: bool,
}

struct Model3 {
    token: CString,
    vars: Vec<Var3>,
}

impl Model3 {
    fn of(name: &str) -> Model3 {
        let entry = MODELS.iter().find(|m| m.name == name).expect("model");
        let meta = (entry.meta)();
        let d = (entry.fmi3)();
        let vars = d
            .layout
            .variables
            .iter()
            .map(|f| {
                let v = &meta.variables[f.scalars.start];
                Var3 {
                    vr: f.vr,
                    len: f.scalars.len(),
                    ty: v.var_type,
                    settable: matches!(v.causality, Causality::Parameter | Causality::Input)
                        && v.name != "controlPeriod"
                        && v.name != "integrationStep",
                }
            })
            .collect();
        Model3 { token: CString::new(d.token.clone()).expect("token"), vars }
    }
}

fn models3() -> &'static [Model3; 2] {
    static M: OnceLock<[Model3; 2]> = OnceLock::new();
    M.get_or_init(|| [Model3::of("FreeFloatingServicer"), Model3::of("TumblingTarget")])
}

/// An FMI 3.0 instance of model `m` (or NULL, checked to have logged an error).
unsafe fn instantiate3(env: &Env, m: usize, event_mode: bool, path: &CString) -> s3::fmi3Instance {
    let before = log_len();
    let c = unsafe {
        x3::fmi3InstantiateCoSimulation(
            c"fuzz3".as_ptr(),
            models3()[m].token.as_ptr(),
            path.as_ptr(),
            false,
            false,
            event_mode,
            true,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            Some(logger3),
            None,
        )
    };
    let _ = env;
    if c.is_null() {
        let worst = LOG.with(|l| l.borrow()[before..].iter().copied().max());
        assert!(
            worst.is_some_and(|w| w >= ERROR),
            "fmi3InstantiateCoSimulation returned NULL without an error message"
        );
    }
    LOG.with(|l| l.borrow_mut().clear());
    c
}

/// fmi3GetFloat64 of every Float64 variable, arrays whole; if OK, all finite.
unsafe fn get_all_float64(m: &Model3, c: s3::fmi3Instance) {
    let vrs: Vec<u32> = m.vars.iter().filter(|v| v.ty == VarType::Real).map(|v| v.vr).collect();
    let n: usize = m.vars.iter().filter(|v| v.ty == VarType::Real).map(|v| v.len).sum();
    let mut out = vec![0.0; n];
    if checked("fmi3GetFloat64", || unsafe { x3::fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n) })
        == OK
    {
        assert!(out.iter().all(|v| v.is_finite()), "fmi3GetFloat64 returned fmi3OK with a non-finite value");
    }
}

/// Random FMI 3.0 call sequences on either model: arrays with right and wrong nValues, hostile
/// Boolean bytes, Int64 beyond 32 bits, steps and their out-arguments, states (FMI 2.0 ones too),
/// the functions that do not apply. The invariants of the FMI 2.0 target hold, and after fmi3OK
/// from fmi3DoStep eventHandlingNeeded and earlyReturn are false and lastSuccessfulTime = t + h.
pub fn call_sequence3(data: &[u8]) {
    let env = env();
    let bounded = bounded();
    let mut r = Bytes::new(data);
    let mut m = (r.u8() % 2) as usize;
    let path = CString::new(format!("{}/", env.resources.display())).expect("path");
    let mut c = unsafe { instantiate3(env, m, r.u8() % 8 == 0, &path) };
    let mut t = 0.0f64;
    let mut states: Vec<s3::fmi3FMUState> = Vec::new();
    let mut ops = 0;
    while !r.done() && ops < MAX_OPS {
        ops += 1;
        let op = r.u8() % 16;
        if c.is_null() && op != 13 {
            continue;
        }
        let model = &models3()[m];
        unsafe {
            match op {
                0 => {
                    let (tol_on, tol, start, stop_on, stop) = (r.bool(), r.f64(), r.f64(), r.bool(), r.f64());
                    let start = if bounded && !(start.abs() <= 1e3) { 0.0 } else { start };
                    if checked("fmi3EnterInitializationMode", || {
                        x3::fmi3EnterInitializationMode(c, tol_on, tol, start, stop_on, stop)
                    }) == OK
                    {
                        t = start;
                    }
                }
                1 => {
                    checked("fmi3ExitInitializationMode", || x3::fmi3ExitInitializationMode(c));
                }
                2 | 3 => {
                    let mut h = if op == 2 { 1e-3 * f64::from(1 + r.u8() % 20) } else { r.f64() };
                    if bounded && h > MAX_STEP {
                        h = MAX_STEP;
                    }
                    let at = if op == 3 && r.bool() { r.f64() } else { t };
                    let (mut ehn, mut term, mut early, mut last) = (true, true, true, f64::NAN);
                    let st = checked("fmi3DoStep", || {
                        x3::fmi3DoStep(c, at, h, r.bool(), &mut ehn, &mut term, &mut early, &mut last)
                    });
                    if st == OK {
                        assert!(!ehn && !early && !term, "fmi3DoStep OK with events, early return or termination");
                        assert_eq!(last.to_bits(), (at + h).to_bits(), "lastSuccessfulTime after fmi3OK");
                        t = at + h;
                        get_all_float64(model, c);
                    }
                }
                4 | 5 => {
                    let reals: Vec<&Var3> = model.vars.iter().filter(|v| v.ty == VarType::Real && v.settable).collect();
                    let Some(i) = r.index(reals.len()) else { continue };
                    let v = reals[i];
                    // nValues right, or off by one now and then (op 5)
                    let n = if op == 5 { (v.len + r.u8() as usize % 3).saturating_sub(1) } else { v.len };
                    let vals: Vec<f64> = (0..n).map(|_| r.f64()).collect();
                    let vr = if op == 5 && r.u8() % 4 == 0 { v.vr + 1 } else { v.vr };
                    checked("fmi3SetFloat64", || x3::fmi3SetFloat64(c, &vr, 1, vals.as_ptr(), n));
                }
                6 => {
                    let ints: Vec<&Var3> = model.vars.iter().filter(|v| v.ty == VarType::Integer).collect();
                    let vr = r.index(ints.len()).map_or(u32::MAX, |i| ints[i].vr);
                    let v = [0, 1, 2, 5, -1, 99, i64::from(i32::MAX) + 1, i64::MIN][r.u8() as usize % 8];
                    checked("fmi3SetInt64", || x3::fmi3SetInt64(c, &vr, 1, &v, 1));
                    let mut back = 0i64;
                    checked("fmi3GetInt64", || x3::fmi3GetInt64(c, &vr, 1, &mut back, 1));
                }
                7 => {
                    let bools: Vec<&Var3> = model.vars.iter().filter(|v| v.ty == VarType::Boolean).collect();
                    let vr = r.index(bools.len()).map_or(u32::MAX, |i| bools[i].vr);
                    // any byte, as a C caller may pass it in a bool
                    let byte: u8 = r.u8();
                    checked("fmi3SetBoolean", || x3::fmi3SetBoolean(c, &vr, 1, (&byte as *const u8).cast(), 1));
                    let mut out: u8 = 0xAA;
                    if checked("fmi3GetBoolean", || x3::fmi3GetBoolean(c, &vr, 1, (&mut out as *mut u8).cast(), 1))
                        == OK
                    {
                        assert!(out <= 1, "fmi3GetBoolean wrote the byte {out}");
                    }
                }
                8 => {
                    // any value references, any nValues (bounded)
                    let vrs: Vec<u32> =
                        (0..1 + r.u8() % 4).map(|_| if r.bool() { u32::from(r.u16()) } else { 0x7fff_ffff }).collect();
                    let n = r.u8() as usize % 64;
                    let mut out = vec![0.0; n];
                    let st = checked("fmi3GetFloat64", || {
                        x3::fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n)
                    });
                    if st == OK {
                        assert!(out.iter().all(|v| v.is_finite()), "fmi3GetFloat64 OK with a non-finite value");
                    }
                }
                9 => {
                    if states.len() < 4 {
                        let mut s: s3::fmi3FMUState = std::ptr::null_mut();
                        if checked("fmi3GetFMUState", || x3::fmi3GetFMUState(c, &mut s)) == OK {
                            assert!(!s.is_null(), "fmi3GetFMUState OK with NULL");
                            states.push(s);
                        }
                    } else if let Some(s) = r.pick(&states) {
                        if checked("fmi3SetFMUState", || x3::fmi3SetFMUState(c, s)) == OK {
                            // the restored time, through the independent variable
                            let mut now = [0.0];
                            let time = 0x7fff_ffff_u32;
                            if x3::fmi3GetFloat64(c, &time, 1, now.as_mut_ptr(), 1) == OK {
                                t = now[0];
                            }
                            LOG.with(|l| l.borrow_mut().clear());
                        }
                    }
                }
                10 => {
                    if let Some(s) = r.pick(&states) {
                        let mut n = 0usize;
                        if checked("fmi3SerializedFMUStateSize", || x3::fmi3SerializedFMUStateSize(c, s, &mut n)) == OK
                        {
                            let mut b = vec![0u8; n];
                            if checked("fmi3SerializeFMUState", || x3::fmi3SerializeFMUState(c, s, b.as_mut_ptr(), n))
                                == OK
                            {
                                if r.bool() {
                                    let i = r.index(b.len()).unwrap_or(0);
                                    if let Some(x) = b.get_mut(i) {
                                        *x ^= r.u8() | 1;
                                    }
                                }
                                let mut d: s3::fmi3FMUState = std::ptr::null_mut();
                                if checked("fmi3DeserializeFMUState", || {
                                    x3::fmi3DeserializeFMUState(c, b.as_ptr(), n, &mut d)
                                }) == OK
                                {
                                    states.push(d);
                                }
                            }
                        }
                    }
                }
                11 => {
                    if checked("fmi3Reset", || x3::fmi3Reset(c)) == OK {
                        t = 0.0;
                    }
                }
                12 => {
                    checked("fmi3Terminate", || x3::fmi3Terminate(c));
                }
                13 => {
                    if !c.is_null() {
                        for mut s in states.drain(..) {
                            checked("fmi3FreeFMUState", || x3::fmi3FreeFMUState(c, &mut s));
                        }
                        x3::fmi3FreeInstance(c);
                    }
                    states.clear();
                    m = (r.u8() % 2) as usize;
                    c = instantiate3(env, m, r.u8() % 8 == 0, &path);
                    t = 0.0;
                }
                14 => {
                    let vr = r.u16() as u32;
                    let st = match r.u8() % 5 {
                        0 => checked("fmi3EnterEventMode", || x3::fmi3EnterEventMode(c)),
                        1 => {
                            let mut k = false;
                            checked("fmi3GetClock", || x3::fmi3GetClock(c, &vr, 1, &mut k))
                        }
                        2 => checked("fmi3SetTime", || x3::fmi3SetTime(c, r.f64())),
                        3 => {
                            let v = 0.0f32;
                            checked("fmi3SetFloat32", || x3::fmi3SetFloat32(c, &vr, 1, &v, 1))
                        }
                        _ => checked("fmi3EnterStepMode", || x3::fmi3EnterStepMode(c)),
                    };
                    assert_eq!(st, ERROR, "a function that does not apply answered {st}");
                }
                _ => {
                    // a state of the FMI 2.0 FMU (or a damaged one) into the FMI 3.0 instance
                    let mut b = env.base_states[m].clone();
                    if r.bool() {
                        b.truncate(r.index(b.len()).unwrap_or(0));
                    }
                    let mut d: s3::fmi3FMUState = std::ptr::null_mut();
                    if checked("fmi3DeserializeFMUState", || {
                        x3::fmi3DeserializeFMUState(c, b.as_ptr(), b.len(), &mut d)
                    }) == OK
                    {
                        states.push(d);
                    }
                }
            }
        }
    }
    unsafe {
        if !c.is_null() {
            for mut s in states.drain(..) {
                checked("fmi3FreeFMUState", || x3::fmi3FreeFMUState(c, &mut s));
            }
            x3::fmi3FreeInstance(c);
        }
    }
}
