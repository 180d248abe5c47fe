//! The FMI 2.0 Co-Simulation instance of `TumblingTarget` through the safe API: call sequence,
//! argument checks, FMU states, step independence, threads, and the checked-in
//! modelDescription.xml files. (The C ABI is tested by `c_abi.rs` and tests/python.)

mod common;
use common::Collect;
use std::path::Path;

use free_floating_servicer::fmu::instance::{FmiState, Instance};
use free_floating_servicer::fmu::ModelEntry;
use free_floating_servicer::fmu::ModelError;
use free_floating_servicer::models::MODELS;
use free_floating_servicer::tumbling_target::TumbleParams;

fn entry() -> &'static ModelEntry {
    MODELS.iter().find(|m| m.name() == "TumblingTarget").expect("TumblingTarget is exported")
}

fn vr(name: &str) -> u32 {
    (entry().meta)().by_name(name).unwrap_or_else(|| panic!("no variable {name}")).vr
}

fn new_instance(log: &Collect) -> Instance {
    Instance::new(entry(), "tt", Some("file:///nowhere/resources"), Box::new(log.clone()), false).expect("instantiate")
}

fn initialized(log: &Collect) -> Instance {
    let mut i = new_instance(log);
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i
}

fn outputs(i: &mut Instance) -> Vec<f64> {
    let meta = (entry().meta)();
    let vrs: Vec<u32> = meta.variables.iter().filter(|v| v.name.starts_with("grasp.")).map(|v| v.vr).collect();
    let mut out = vec![0.0; vrs.len()];
    i.get_real(&vrs, &mut out).unwrap();
    out
}

fn assert_error(r: Result<(), ModelError>, log: &Collect, needle: &str) {
    match r {
        Err(ModelError::Error(m)) => {
            assert!(m.contains(needle), "expected {needle:?} in the error {m:?}");
            assert!(log.last().contains(needle), "expected {needle:?} in the last log line {:?}", log.last());
        }
        other => panic!("expected fmi2Error containing {needle:?}, received {other:?}"),
    }
}

#[test]
fn checked_in_model_descriptions_match_the_tables() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let update = std::env::var_os("UPDATE_MODEL_DESCRIPTIONS").is_some();
    for m in MODELS {
        let generated = &(m.meta)().model_description;
        let path = root.join(m.model_description_path);
        if update {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, generated).unwrap();
        }
        let on_disk = std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!(
                "{}: {e}; regenerate with UPDATE_MODEL_DESCRIPTIONS=1 cargo test --test fmu_instance",
                path.display()
            )
        });
        assert!(
            on_disk == *generated,
            "{} differs from what the table of {} generates; regenerate with \
             UPDATE_MODEL_DESCRIPTIONS=1 cargo test --release --test fmu_instance (or cargo run -p fmu-build -- --regenerate)",
            path.display(),
            m.name()
        );
        assert!(generated.contains(&format!("guid=\"{}\"", (m.meta)().guid)));
        // The FMI 3.0 description of the same table, checked in under modelDescription/fmi3/.
        let fmi3 = (m.fmi3)();
        let path = root.join(m.fmi3_model_description_path());
        if update {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, &fmi3.model_description).unwrap();
        }
        let on_disk = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            on_disk == fmi3.model_description,
            "{} differs from what the table of {} generates; regenerate with cargo run -p fmu-build -- --regenerate",
            path.display(),
            m.name()
        );
        assert!(fmi3.model_description.contains(&format!("instantiationToken=\"{}\"", fmi3.token)));
        assert_ne!(fmi3.token, (m.meta)().guid, "two documents, two tokens");
    }
}

#[test]
fn model_description_content() {
    let meta = (entry().meta)();
    let x = &meta.model_description;
    // element order required by the XSD sequence
    let order = [
        "<CoSimulation",
        "<UnitDefinitions>",
        "<LogCategories>",
        "<DefaultExperiment",
        "<ModelVariables>",
        "<ModelStructure>",
        "<Outputs>",
        "<InitialUnknowns>",
    ];
    let pos: Vec<usize> = order.iter().map(|t| x.find(t).unwrap_or_else(|| panic!("{t} missing"))).collect();
    assert!(pos.windows(2).all(|w| w[0] < w[1]), "element order {pos:?}");
    for flag in [
        "canHandleVariableCommunicationStepSize=\"true\"",
        "canGetAndSetFMUstate=\"true\"",
        "canSerializeFMUstate=\"true\"",
        "canBeInstantiatedOnlyOncePerProcess=\"false\"",
        "providesDirectionalDerivative=\"false\"",
    ] {
        assert!(x.contains(flag), "{flag} missing");
    }
    for cat in ["logEvents", "logWarnings", "logErrors", "logAll"] {
        assert!(x.contains(&format!("<Category name=\"{cat}\"")), "{cat} missing");
    }
    // the names wire 1:1 to the servicer's target inputs
    for (n, len) in [
        ("position", 3),
        ("orientation", 4),
        ("velocity", 3),
        ("angularVelocity", 3),
        ("acceleration", 3),
        ("angularAcceleration", 3),
    ] {
        for i in 1..=len {
            let v = meta.by_name(&format!("grasp.{n}[{i}]")).unwrap_or_else(|| panic!("grasp.{n}[{i}] missing"));
            assert_eq!(v.causality.as_str(), "output");
        }
        assert!(meta.by_name(&format!("grasp.{n}[{}]", len + 1)).is_none());
    }
    // start values come from TumbleParams::default (no second copy of the defaults)
    let d = TumbleParams::default();
    let start = |n: &str| match &meta.by_name(n).unwrap().start {
        Some(free_floating_servicer::fmu::variables::Value::Real(x)) => *x,
        s => panic!("{n} start {s:?}"),
    };
    assert_eq!(start("tumble.rate"), d.tumble_rate);
    assert_eq!(start("center[3]"), d.center[2]);
}

#[test]
fn one_binary_serves_models_by_guid() {
    use free_floating_servicer::fmu::registry::find_by_guid;
    let g = &(entry().meta)().guid;
    assert_eq!(find_by_guid(MODELS, g).unwrap().name(), "TumblingTarget");
    let e = find_by_guid(MODELS, "{not-a-guid}").err().expect("unknown GUID rejected");
    assert!(e.contains("{not-a-guid}") && e.contains("TumblingTarget"), "{e}");
    let guids: std::collections::BTreeSet<_> = MODELS.iter().map(|m| (m.meta)().guid.clone()).collect();
    assert_eq!(guids.len(), MODELS.len(), "GUIDs must differ between models");
}

#[test]
fn outputs_follow_the_closed_form() {
    let log = Collect::default();
    let mut i = initialized(&log);
    for k in 0..10 {
        i.do_step(k as f64 * 0.5, 0.5, true).unwrap();
    }
    let s = TumbleParams::default().grasp_state(5.0).unwrap();
    let mut got = [0.0; 4];
    i.get_real(
        &[
            vr("grasp.orientation[1]"),
            vr("grasp.orientation[2]"),
            vr("grasp.orientation[3]"),
            vr("grasp.orientation[4]"),
        ],
        &mut got,
    )
    .unwrap();
    assert_eq!(got, s.wxyz());
    let mut p = [0.0; 3];
    i.get_real(&[vr("grasp.position[1]"), vr("grasp.position[2]"), vr("grasp.position[3]")], &mut p).unwrap();
    assert_eq!(p, <[f64; 3]>::from(s.position));
}

#[test]
fn initial_unknowns_are_available_in_initialization_mode() {
    let log = Collect::default();
    let mut i = new_instance(&log);
    i.enter_initialization_mode().unwrap();
    i.set_real(&[vr("graspOffset[1]"), vr("graspOffset[2]"), vr("graspOffset[3]")], &[0.0, 0.0, 0.5]).unwrap();
    let mut p = [0.0; 1];
    i.get_real(&[vr("grasp.position[3]")], &mut p).unwrap();
    assert_eq!(p[0], 1.4 + 0.5, "output must reflect the parameter just set");
}

#[test]
fn illegal_call_sequences_are_errors_with_messages() {
    let log = Collect::default();
    let mut i = new_instance(&log);
    assert_error(i.do_step(0.0, 0.1, true), &log, "not allowed in state instantiated");
    assert_eq!(i.state(), FmiState::Error);
    i.reset().unwrap();
    assert_eq!(i.state(), FmiState::Instantiated);
    let mut x = [0.0];
    assert_error(i.get_real(&[0], &mut x), &log, "not allowed in state instantiated");
    assert!(log.last().contains("fmi2GetReal: not allowed"), "log names the function: {}", log.last());
    i.reset().unwrap();
    assert_error(i.exit_initialization_mode(), &log, "allowed in: initializationMode");
    i.reset().unwrap();
    assert_error(i.terminate(), &log, "fmi2Terminate");
    i.reset().unwrap();
    assert_error(i.cancel_step(), &log, "allowed in: stepInProgress");

    let mut i = initialized(&log);
    assert_error(i.setup_experiment(None, 0.0, None), &log, "not allowed in state stepComplete");
    let mut i = initialized(&log);
    i.terminate().unwrap();
    assert_error(i.do_step(0.0, 0.1, true), &log, "state terminated");
    i.reset().unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i.do_step(0.0, 0.1, true).unwrap();
}

#[test]
fn bad_arguments_are_errors_with_messages() {
    let log = Collect::default();
    let cases: Vec<(Box<dyn Fn(&mut Instance) -> Result<(), ModelError>>, &str)> = vec![
        (Box::new(|i| i.get_real(&[9999], &mut [0.0])), "unknown value reference 9999"),
        (Box::new(|i| i.get_integer(&[0], &mut [0])), "a Real, not an Integer"),
        (Box::new(|i| i.get_real(&[0, 1], &mut [0.0])), "2 value references but 1 values"),
        (Box::new(|i| i.set_real(&[vr("tumble.rate")], &[0.1])), "tumble.rate` is fixed"),
        (Box::new(|i| i.set_real(&[vr("grasp.position[1]")], &[0.1])), "is an output; only parameters and inputs"),
        (Box::new(|i| i.do_step(0.0, -0.1, true)), "communicationStepSize must be >= 0, received -0.1"),
        (Box::new(|i| i.do_step(0.0, f64::NAN, true)), "must be finite"),
        (Box::new(|i| i.do_step(0.5, 0.1, true)), "expected 0, received 0.5"),
        (Box::new(|i| i.set_fmu_state(12345)), "was not created by this instance"),
        (Box::new(|i| i.deserialize_fmu_state(b"garbage", None).map(|_| ())), "serialized state too short"),
    ];
    for (f, needle) in cases {
        let mut i = initialized(&log);
        assert_error(f(&mut i), &log, needle);
        assert_eq!(i.state(), FmiState::Error, "after {needle}");
    }
    // NaN / inf parameters before initialization
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut i = new_instance(&log);
        assert_error(i.set_real(&[vr("center[1]")], &[bad]), &log, "must be finite");
    }
    // a rejected set changes nothing: the earlier, valid element is not written either
    let mut i = new_instance(&log);
    let r = i.set_real(&[vr("center[1]"), vr("center[2]")], &[5.0, f64::NAN]);
    assert!(r.is_err());
    i.reset().unwrap();
    i.enter_initialization_mode().unwrap();
    let mut c = [0.0];
    i.get_real(&[vr("center[1]")], &mut c).unwrap();
    assert_eq!(c[0], TumbleParams::default().center[0]);
    // a zero tumble axis is caught at initialization, naming the parameter
    let mut i = new_instance(&log);
    i.set_real(&[vr("tumble.axis[1]"), vr("tumble.axis[2]"), vr("tumble.axis[3]")], &[0.0; 3]).unwrap();
    i.enter_initialization_mode().unwrap();
    assert_error(i.exit_initialization_mode(), &log, "invalid value for tumble.axis: must be a non-zero vector");
    // stop time from SetupExperiment is enforced
    let mut i = new_instance(&log);
    i.setup_experiment(None, 0.0, Some(1.0)).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i.do_step(0.0, 1.0, true).unwrap();
    assert_error(i.do_step(1.0, 0.5, true), &log, "past stopTime = 1");
}

#[test]
fn fmu_state_round_trip_is_bit_exact() {
    let log = Collect::default();
    let mut i = initialized(&log);
    i.do_step(0.0, 0.3, true).unwrap();
    let s = i.get_fmu_state(None).unwrap();
    let mut reference = Vec::new();
    let mut t = 0.3;
    for _ in 0..5 {
        i.do_step(t, 0.7, true).unwrap();
        t += 0.7;
        reference.push(outputs(&mut i));
    }
    // restore and continue: identical bits
    i.set_fmu_state(s).unwrap();
    assert_eq!(i.time(), 0.3);
    let mut t = 0.3;
    for want in &reference {
        i.do_step(t, 0.7, true).unwrap();
        t += 0.7;
        let got = outputs(&mut i);
        assert!(got.iter().zip(want).all(|(a, b)| a.to_bits() == b.to_bits()), "restored run differs");
    }
    // serialize, deserialize into another instance, continue identically
    let n = i.serialized_size(s).unwrap();
    let mut bytes = vec![0u8; n];
    i.serialize_fmu_state(s, &mut bytes).unwrap();
    assert_error(i.serialize_fmu_state(s, &mut vec![0u8; n - 1]), &log, "buffer size must be");
    let mut j = new_instance(&log);
    let h = j.deserialize_fmu_state(&bytes, None).unwrap();
    j.set_fmu_state(h).unwrap();
    assert_eq!(j.state(), FmiState::StepComplete);
    let mut t = 0.3;
    for want in &reference {
        j.do_step(t, 0.7, true).unwrap();
        t += 0.7;
        assert_eq!(&outputs(&mut j), want);
    }
    // corrupted and truncated buffers are rejected
    let mut k = initialized(&log);
    let mut bad = bytes.clone();
    bad[bytes.len() / 2] ^= 1;
    assert_error(k.deserialize_fmu_state(&bad, None).map(|_| ()), &log, "corrupted");
    let mut k = initialized(&log);
    assert_error(k.deserialize_fmu_state(&bytes[..bytes.len() - 3], None).map(|_| ()), &log, "length");
    // free, then use → error
    let mut k = initialized(&log);
    let h = k.get_fmu_state(None).unwrap();
    k.free_fmu_state(h).unwrap();
    assert_eq!(k.live_states(), 0);
    assert_error(k.set_fmu_state(h), &log, "was not created by this instance or was freed");
    // restoring a state recovers from Error
    let mut k = initialized(&log);
    let h = k.get_fmu_state(None).unwrap();
    let _ = k.do_step(0.0, -1.0, true);
    assert_eq!(k.state(), FmiState::Error);
    k.set_fmu_state(h).unwrap();
    assert_eq!(k.state(), FmiState::StepComplete);
    k.do_step(0.0, 0.1, true).unwrap();
}

#[test]
fn communication_step_does_not_change_outputs() {
    let log = Collect::default();
    let mut a = initialized(&log);
    let mut b = initialized(&log);
    let (mut ta, mut tb) = (0.0, 0.0);
    for k in 1..=200 {
        a.do_step(ta, 0.001, true).unwrap();
        ta = k as f64 * 0.001;
        if k % 10 == 0 {
            b.do_step(tb, 0.01, true).unwrap();
            tb = (k / 10) as f64 * 0.01;
            // a's time is a sum of 0.001 steps: compare at equal times within rounding
            let (oa, ob) = (outputs(&mut a), outputs(&mut b));
            for (x, y) in oa.iter().zip(&ob) {
                assert!((x - y).abs() < 1e-12, "at t = {tb}: {x} vs {y}");
            }
        }
    }
}

#[test]
fn instances_are_independent_across_threads() {
    let run = |rate: f64| {
        let log = Collect::default();
        let mut i = new_instance(&log);
        i.set_real(&[vr("tumble.rate")], &[rate]).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        let mut t = 0.0;
        for _ in 0..1000 {
            i.do_step(t, 0.01, true).unwrap();
            t += 0.01;
        }
        outputs(&mut i)
    };
    let alone = (run(0.1), run(-0.3));
    let h1 = std::thread::spawn(move || run(0.1));
    let h2 = std::thread::spawn(move || run(-0.3));
    assert_eq!(h1.join().unwrap(), alone.0);
    assert_eq!(h2.join().unwrap(), alone.1);
    assert_ne!(alone.0, alone.1);
    // an instance created on one thread and stepped on another
    let log = Collect::default();
    let mut i = initialized(&log);
    let i = std::thread::spawn(move || {
        i.do_step(0.0, 1.0, true).unwrap();
        i
    })
    .join()
    .unwrap();
    assert_eq!(i.time(), 1.0);
}

#[test]
fn reset_restores_start_values() {
    let log = Collect::default();
    let mut i = new_instance(&log);
    i.set_real(&[vr("center[1]")], &[3.0]).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i.do_step(0.0, 1.0, true).unwrap();
    i.reset().unwrap();
    assert_eq!(i.time(), 0.0);
    i.enter_initialization_mode().unwrap();
    let mut c = [0.0];
    i.get_real(&[vr("center[1]")], &mut c).unwrap();
    assert_eq!(c[0], TumbleParams::default().center[0]);
}

#[test]
fn unknown_log_categories_are_ignored_with_a_warning() {
    let log = Collect::default();
    let mut i = initialized(&log);
    i.set_debug_logging(true, &["logFoo", "logEvents"]).unwrap();
    assert!(log.last().contains("unknown log category \"logFoo\" ignored"), "{}", log.last());
    assert_eq!(i.state(), FmiState::StepComplete, "an unknown category does not break the instance");
    i.do_step(0.0, 0.1, true).unwrap();
    let warned = log.0.lock().unwrap().iter().filter(|m| m.contains("logFoo")).count();
    assert_eq!(warned, 1, "warned once, at the call that named it");
}

#[test]
fn debug_logging_switches_event_messages() {
    let log = Collect::default();
    let mut i = new_instance(&log);
    let n = log.0.lock().unwrap().len();
    i.enter_initialization_mode().unwrap();
    assert_eq!(log.0.lock().unwrap().len(), n, "events are off by default");
    i.set_debug_logging(true, &["logEvents"]).unwrap();
    i.exit_initialization_mode().unwrap();
    assert!(log.last().starts_with("[logEvents] exited initialization mode"), "{}", log.last());
}
