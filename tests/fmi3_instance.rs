//! The FMI 3.0 instance through the safe API (the same `Instance` with its version set to FMI
//! 3.0): instantiation by token, array value references and nValues, the independent variable,
//! refused values answered like FMI 2.0 (docs/model.md §6), hostile state bytes, state round
//! trips within and across versions, and the FMI 3.0 layout of a mixed-unit array. (The C ABI:
//! `build/tests/c_abi.rs`, tests/python/test_fmi3.py.)

mod common;
use common::Collect;

use free_floating_servicer::fmu::fmi3_layout::{Fmi3Description, Fmi3Ref, TIME_VR};
use free_floating_servicer::fmu::instance::{FmiState, Instance};
use free_floating_servicer::fmu::model::{DefaultExperiment, ModelInfo};
use free_floating_servicer::fmu::variables::{FmiVersion, Var, VarType, VariableTable};
use free_floating_servicer::fmu::{ModelEntry, ModelError};
use free_floating_servicer::models::MODELS;

fn entry(name: &str) -> &'static ModelEntry {
    MODELS.iter().find(|m| m.name() == name).expect("exported")
}

fn servicer() -> &'static ModelEntry {
    &MODELS[0]
}

/// The FMI 3.0 value reference of variable `name` (an array's name or a scalar's).
fn vr3(m: &ModelEntry, name: &str) -> u32 {
    (m.fmi3)().layout.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("no {name}")).vr
}

fn vr2(m: &ModelEntry, name: &str) -> u32 {
    (m.meta)().by_name(name).unwrap_or_else(|| panic!("no {name}")).vr
}

fn new3(m: &'static ModelEntry, log: &Collect) -> Instance {
    let token = (m.fmi3)().token.clone();
    Instance::matching_version(FmiVersion::Fmi3, MODELS, Some(&token), "i3", None, Box::new(log.clone()), false)
        .expect("instantiate")
}

fn new2(m: &'static ModelEntry, log: &Collect) -> Instance {
    Instance::new(m, "i2", None, Box::new(log.clone()), false).expect("instantiate")
}

fn assert_error<T: std::fmt::Debug>(r: Result<T, ModelError>, needle: &str) -> String {
    match r {
        Err(ModelError::Error(m)) => {
            assert!(m.contains(needle), "expected {needle:?} in {m:?}");
            m
        }
        other => panic!("expected an error containing {needle:?}, received {other:?}"),
    }
}

/// Every Float64 output of an FMI 3.0 instance, arrays in full.
fn outputs3(m: &ModelEntry, i: &mut Instance) -> Vec<f64> {
    let d = (m.fmi3)();
    let meta = (m.meta)();
    let (vrs, n): (Vec<u32>, usize) = d
        .layout
        .variables
        .iter()
        .filter(|f| {
            let s = &meta.variables[f.scalars.start];
            s.causality.as_str() == "output" && s.var_type == VarType::Real
        })
        .fold((Vec::new(), 0), |(mut v, n), f| {
            v.push(f.vr);
            (v, n + f.scalars.len())
        });
    let mut out = vec![0.0; n];
    i.get_float64(&vrs, &mut out).unwrap();
    out
}

/// The same outputs of an FMI 2.0 instance, scalar by scalar in table order.
fn outputs2(m: &ModelEntry, i: &mut Instance) -> Vec<f64> {
    let meta = (m.meta)();
    let vrs: Vec<u32> = meta
        .variables
        .iter()
        .filter(|v| v.causality.as_str() == "output" && v.var_type == VarType::Real)
        .map(|v| v.vr)
        .collect();
    let mut out = vec![0.0; vrs.len()];
    i.get_real(&vrs, &mut out).unwrap();
    out
}

#[test]
fn instantiation_is_by_the_fmi3_token() {
    let log = Collect::default();
    let m = servicer();
    let guid = (m.meta)().guid.clone();
    let e = Instance::matching_version(FmiVersion::Fmi3, MODELS, Some(&guid), "x", None, Box::new(log.clone()), false)
        .unwrap_err();
    assert!(e.contains("unknown instantiationToken") && e.contains(&(m.fmi3)().token), "{e}");
    let i = new3(entry("TumblingTarget"), &log);
    assert_eq!((i.model_name(), i.version()), ("TumblingTarget", FmiVersion::Fmi3));
    // resourcePath is a native path: a URI is refused (logged) and the instance has no folder
    let token = (m.fmi3)().token.clone();
    let before = log.0.lock().unwrap().len();
    let _ = Instance::matching_version(
        FmiVersion::Fmi3,
        MODELS,
        Some(&token),
        "x",
        Some("file:///tmp/resources/"),
        Box::new(log.clone()),
        false,
    )
    .expect("a bad resourcePath is a warning");
    assert!(log.0.lock().unwrap()[before..]
        .iter()
        .any(|l| l.contains("resourcePath ignored") && l.contains("native path")));
}

#[test]
fn arrays_count_their_elements_and_the_call_sequence_is_checked() {
    let log = Collect::default();
    let m = servicer();
    let mut i = new3(m, &log);
    let tau = vr3(m, "tauCommand");
    assert_eq!(tau, vr2(m, "tauCommand[1]"), "an array has the value reference of its first element");
    let mut out = [0.0; 7];
    // getters are not allowed before initialization mode (as in FMI 2.0)
    assert_error(i.get_float64(&[tau], &mut out), "not allowed in state instantiated");
    i.reset().unwrap();
    i.set_float64(&[tau], &[0.1; 7]).expect("7 values for the 7 elements");
    assert_error(i.set_float64(&[tau], &[0.1; 6]), "stand for 7 values (arrays count their elements), but nValues = 6");
    i.reset().unwrap();
    // the second element has no FMI 3.0 value reference of its own
    assert_error(i.set_float64(&[tau + 1], &[0.0]), "an array has the value reference of its first element only");
    i.reset().unwrap();
    assert_error(i.set_float64(&[TIME_VR], &[1.0]), "independent variable: it cannot be set");
    i.reset().unwrap();
    let controller = vr3(m, "controller");
    assert_error(i.set_float64(&[controller], &[1.0]), "an Int64, not a Float64");
    i.reset().unwrap();
    i.enter_initialization_mode3(None, 0.5, Some(2.0)).unwrap();
    i.set_float64(&[tau], &[0.0; 7]).unwrap();
    i.exit_initialization_mode().unwrap();
    let mut t = [0.0; 2];
    i.get_float64(&[TIME_VR, vr3(m, "controlPeriod")], &mut t).unwrap();
    assert_eq!(t[0], 0.5, "time is the start time");
    let h = t[1];
    let (r, o) = i.do_step3(0.5, h, true);
    r.unwrap();
    assert_eq!((o.event_handling_needed, o.terminate_simulation, o.early_return), (false, false, false));
    assert_eq!(o.last_successful_time, 0.5 + h);
    i.get_float64(&[TIME_VR], &mut t[..1]).unwrap();
    assert_eq!(t[0], 0.5 + h);
    // a step from the wrong time is refused (an error, the instance then needs a reset)
    let (r, _) = i.do_step3(0.0, h, false);
    assert_error(r, "fmi3DoStep: currentCommunicationPoint must be the time reached");
    assert_eq!(i.state(), FmiState::Error);
    assert!(log.last().contains("] fmi3DoStep:"), "messages name the FMI 3.0 function: {}", log.last());
}

#[test]
fn refused_values_are_refused_as_in_fmi2() {
    let log = Collect::default();
    let m = servicer();
    for (set3, set2) in [
        // a mode value that names no item (docs/model.md §6)
        (
            Box::new(|i: &mut Instance| i.set_int64(&[vr3(m, "controller")], &[7]))
                as Box<dyn Fn(&mut Instance) -> Result<(), ModelError>>,
            Box::new(|i: &mut Instance| i.set_integer(&[vr2(m, "controller")], &[7]))
                as Box<dyn Fn(&mut Instance) -> Result<(), ModelError>>,
        ),
        // a NaN input
        (
            Box::new(|i: &mut Instance| {
                i.set_float64(&[vr3(m, "tauCommand")], &[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0])
            }),
            Box::new(|i: &mut Instance| i.set_real(&[vr2(m, "tauCommand[3]")], &[f64::NAN])),
        ),
        // a parameter out of its range
        (
            Box::new(|i: &mut Instance| i.set_float64(&[vr3(m, "controlPeriod")], &[-1.0])),
            Box::new(|i: &mut Instance| i.set_real(&[vr2(m, "controlPeriod")], &[-1.0])),
        ),
    ] {
        let mut i3 = new3(m, &log);
        let mut i2 = new2(m, &log);
        let e3 = match set3(&mut i3) {
            Err(ModelError::Error(e)) => e,
            other => panic!("FMI 3.0 accepted a value FMI 2.0 refuses: {other:?}"),
        };
        let e2 = match set2(&mut i2) {
            Err(ModelError::Error(e)) => e,
            other => panic!("{other:?}"),
        };
        // the same message, but for the function's name and the type names
        let strip = |s: &str| s.split_once(": ").map(|(_, r)| r.to_string()).unwrap_or_default();
        let (b3, b2) = (strip(&e3), strip(&e2));
        assert!(b3.contains(b2.split(" (value reference").next().unwrap_or(&b2)), "{b3} vs {b2}");
        assert_eq!(i3.state(), FmiState::Error);
    }
    // an Int64 beyond the 32-bit integers of the table
    let mut i = new3(m, &log);
    assert_error(i.set_int64(&[vr3(m, "controller")], &[1 << 40]), "outside the range of every Int64");
}

#[test]
fn enumerations_read_and_write_the_fmi2_values() {
    let log = Collect::default();
    let m = servicer();
    let md = &(m.fmi3)().model_description;
    assert!(md.contains(r#"<EnumerationType name="ControllerKind">"#), "the modes are enumeration types");
    assert!(md.contains(r#"<Item name="jacobianTranspose" value="1"/>"#));
    assert!(md.contains(r#"<Item name="prescribed" value="1"/>"#));
    let mut i3 = new3(m, &log);
    let mut i2 = new2(m, &log);
    i3.set_int64(&[vr3(m, "controller"), vr3(m, "baseMode")], &[2, 1]).unwrap();
    i2.set_integer(&[vr2(m, "controller"), vr2(m, "baseMode")], &[2, 1]).unwrap();
    i3.enter_initialization_mode3(None, 0.0, None).unwrap();
    i2.setup_experiment(None, 0.0, None).unwrap();
    i2.enter_initialization_mode().unwrap();
    let mut a = [0i64; 2];
    let mut b = [0i32; 2];
    i3.get_int64(&[vr3(m, "controller"), vr3(m, "baseMode")], &mut a).unwrap();
    i2.get_integer(&[vr2(m, "controller"), vr2(m, "baseMode")], &mut b).unwrap();
    assert_eq!(a, [i64::from(b[0]), i64::from(b[1])]);
    assert_eq!(a, [2, 1]);
}

#[test]
fn states_round_trip_within_and_across_versions() {
    let log = Collect::default();
    for name in ["FreeFloatingServicer", "TumblingTarget"] {
        let m = entry(name);
        let h = (m.meta)().info.default_experiment.step_size;
        let mut a2 = new2(m, &log);
        a2.setup_experiment(None, 0.0, None).unwrap();
        a2.enter_initialization_mode().unwrap();
        a2.exit_initialization_mode().unwrap();
        for k in 0..3 {
            a2.do_step(f64::from(k) * h, h, false).unwrap();
        }
        let s = a2.get_fmu_state(None).unwrap();
        let mut bytes = vec![0; a2.serialized_size(s).unwrap()];
        a2.serialize_fmu_state(s, &mut bytes).unwrap();
        // the FMI 2.0 state restores in the FMI 3.0 instance (one state format, same table)
        let mut b3 = new3(m, &log);
        let s3 = b3.deserialize_fmu_state(&bytes, None).unwrap();
        b3.set_fmu_state(s3).unwrap();
        let t = 3.0 * h;
        a2.do_step(t, h, false).unwrap();
        let (r, o) = b3.do_step3(t, h, false);
        r.unwrap();
        assert_eq!(o.last_successful_time, a2.time());
        let (o2, o3) = (outputs2(m, &mut a2), outputs3(m, &mut b3));
        assert_eq!(o2.len(), o3.len());
        assert!(o2.iter().zip(&o3).all(|(x, y)| x.to_bits() == y.to_bits()), "{name}: not bit-identical");
        // and back: an FMI 3.0 state in an FMI 2.0 instance
        let s = b3.get_fmu_state(None).unwrap();
        let mut bytes3 = vec![0; b3.serialized_size(s).unwrap()];
        b3.serialize_fmu_state(s, &mut bytes3).unwrap();
        let mut c2 = new2(m, &log);
        let c = c2.deserialize_fmu_state(&bytes3, None).unwrap();
        c2.set_fmu_state(c).unwrap();
        assert_eq!(outputs2(m, &mut c2), o2);
        // hostile bytes are refused and change nothing
        for bad in [&bytes3[..bytes3.len() / 2], &[0xff; 64][..], &[][..]] {
            assert!(matches!(b3.deserialize_fmu_state(bad, None), Err(ModelError::Error(_))));
            b3.set_fmu_state(s).unwrap();
        }
        let mut flipped = bytes3.clone();
        let mid = flipped.len() / 2;
        flipped[mid] ^= 0x40;
        assert!(b3.deserialize_fmu_state(&flipped, None).is_err(), "{name}: a flipped byte is detected");
        b3.set_fmu_state(s).unwrap();
        assert_eq!(outputs3(m, &mut b3), o3);
    }
}

#[test]
fn mixed_unit_arrays_stay_scalars_and_value_references_are_stable() {
    #[derive(Default)]
    struct M {
        q: [f64; 3],
        a: f64,
    }
    let info = ModelInfo {
        name: "Mixed",
        description: "",
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 0.1 },
        embedded: "",
    };
    let vars = vec![
        Var::real("a", |m: &M, _| m.a).set_real(|m, _, x| m.a = x).tunable().start(1.0).unit("m"),
        Var::real("q", |m: &M, i| m.q[i])
            .set_real(|m, i, x| m.q[i] = x)
            .input()
            .array(3)
            .start(0.0)
            .units(&["rad", "m", "rad"]),
        Var::real("w", |m: &M, i| m.q[i]).output().array(3).unit("rad").depends_on(&["q"]),
    ];
    let t = VariableTable::new(info, vars).unwrap();
    let d = Fmi3Description::new(&t.meta);
    let names: Vec<(&str, u32, Option<usize>)> =
        d.layout.variables.iter().map(|v| (v.name.as_str(), v.vr, v.dimension)).collect();
    assert_eq!(names, [("a", 0, None), ("q[1]", 1, None), ("q[2]", 2, None), ("q[3]", 3, None), ("w", 4, Some(3))]);
    assert_eq!(d.layout.lookup(5), None, "w[2] has no value reference of its own");
    assert_eq!(d.layout.lookup(TIME_VR), Some(Fmi3Ref::Time));
    let md = &d.model_description;
    assert!(md.contains(r#"<Float64 name="q[2]" valueReference="2""#) && md.contains(r#"unit="m""#));
    assert!(md.contains("<Dimension start=\"3\"/>"));
    // the output depends on the three scalars of q, at array granularity on their value references
    assert!(md.contains(r#"<Output valueReference="4" dependencies="1 2 3""#), "{md}");
}
