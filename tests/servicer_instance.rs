//! `FreeFloatingServicer` through the generic FMI instance (the safe API under the C ABI): the
//! sampling rule at communication points, direct feedthrough, FMU states that hold exactly what
//! was set, and forged states that are refused as if their values had been set one by one.

mod common;
use common::Collect;
use free_floating_servicer::fmu::instance::{FmiState, Instance};
use free_floating_servicer::fmu::state::{open, seal};
use free_floating_servicer::fmu::variables::VarType;
use free_floating_servicer::fmu::{ModelEntry, ModelError};
use free_floating_servicer::models::MODELS;

fn entry() -> &'static ModelEntry {
    MODELS.iter().find(|m| m.name() == "FreeFloatingServicer").expect("exported")
}

fn vr(name: &str) -> u32 {
    (entry().meta)().by_name(name).unwrap_or_else(|| panic!("no variable {name}")).vr
}

/// An instance without a resources folder: the built-in copy of servicer.urdf.
fn new_instance(log: &Collect) -> Instance {
    Instance::new(entry(), "servicer", None, Box::new(log.clone()), false).expect("instantiate")
}

fn initialized(log: &Collect, integers: &[(&str, i32)]) -> Instance {
    let mut i = new_instance(log);
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    for (n, v) in integers {
        i.set_integer(&[vr(n)], &[*v]).unwrap();
    }
    i.exit_initialization_mode().unwrap();
    i
}

fn get(i: &mut Instance, names: &[&str]) -> Vec<f64> {
    let vrs: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let mut out = vec![0.0; vrs.len()];
    i.get_real(&vrs, &mut out).unwrap();
    out
}

fn outputs(i: &mut Instance) -> Vec<f64> {
    let meta = (entry().meta)();
    let vrs: Vec<u32> = meta
        .variables
        .iter()
        .filter(|v| v.causality.as_str() == "output" && v.var_type == VarType::Real)
        .map(|v| v.vr)
        .collect();
    let mut out = vec![0.0; vrs.len()];
    i.get_real(&vrs, &mut out).unwrap();
    // The Boolean outputs, as 0 and 1.
    let booleans: Vec<u32> = meta
        .variables
        .iter()
        .filter(|v| v.causality.as_str() == "output" && v.var_type == VarType::Boolean)
        .map(|v| v.vr)
        .collect();
    let mut flags = vec![false; booleans.len()];
    i.get_boolean(&booleans, &mut flags).unwrap();
    out.extend(flags.iter().map(|&b| f64::from(u8::from(b))));
    out
}

#[test]
fn inputs_set_at_a_communication_point_are_the_inputs_there() {
    let log = Collect::default();
    let mut i = initialized(&log, &[("controller", 0)]);
    i.set_real(&[vr("tauCommand[1]")], &[1.0]).unwrap();
    assert_eq!(get(&mut i, &["tau[1]"]), [1.0], "feedthrough at t = 0");
    i.do_step(0.0, 1e-3, true).unwrap();
    i.set_real(&[vr("tauCommand[1]")], &[-2.0]).unwrap();
    assert_eq!(get(&mut i, &["tau[1]"]), [-2.0], "feedthrough at t = 1 ms");
    // A step of 0 changes nothing and keeps the sample pending.
    i.do_step(1e-3, 0.0, true).unwrap();
    assert_eq!(get(&mut i, &["tau[1]"]), [-2.0]);
    i.do_step(1e-3, 2.5e-3, true).unwrap();
    // t = 3.5 ms is not a control instant: the torque sampled at 3 ms (with -2) holds, and a
    // value set now waits for the instant at 4 ms.
    i.set_real(&[vr("tauCommand[1]")], &[5.0]).unwrap();
    assert_eq!(get(&mut i, &["tau[1]"]), [-2.0]);
    i.do_step(3.5e-3, 0.5e-3, true).unwrap();
    assert_eq!(get(&mut i, &["tau[1]"]), [5.0]);
}

#[test]
fn a_saved_state_holds_the_values_set_since_the_last_step() {
    let log = Collect::default();
    let run = |restore: bool| {
        let mut i = initialized(&log, &[("controller", 1)]);
        i.do_step(0.0, 0.2, true).unwrap();
        i.set_real(&[vr("jt.Kp[1]"), vr("Fe[2]")], &[2500.0, 3.0]).unwrap();
        if restore {
            let s = i.get_fmu_state(None).unwrap();
            i.set_real(&[vr("jt.Kp[1]"), vr("Fe[2]")], &[1000.0, 0.0]).unwrap();
            i.set_fmu_state(s).unwrap();
        }
        let mut t = 0.2;
        for _ in 0..50 {
            i.do_step(t, 0.01, true).unwrap();
            t += 0.01;
        }
        outputs(&mut i)
    };
    let (a, b) = (run(true), run(false));
    assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()), "a restored state lost a value set before it");
}

#[test]
fn restored_states_continue_bit_for_bit_through_bytes_and_other_instances() {
    let log = Collect::default();
    let mut i = initialized(&log, &[("controller", 2)]);
    i.do_step(0.0, 0.1234, true).unwrap();
    let s = i.get_fmu_state(None).unwrap();
    let n = i.serialized_size(s).unwrap();
    let mut bytes = vec![0u8; n];
    i.serialize_fmu_state(s, &mut bytes).unwrap();
    let step = |i: &mut Instance| {
        let mut t = 0.1234;
        for _ in 0..30 {
            i.do_step(t, 7e-3, true).unwrap();
            t += 7e-3;
        }
        outputs(i)
    };
    let want = step(&mut i);
    let mut j = new_instance(&log);
    let h = j.deserialize_fmu_state(&bytes, None).unwrap();
    j.set_fmu_state(h).unwrap();
    assert_eq!(j.state(), FmiState::StepComplete);
    let got = step(&mut j);
    assert!(want.iter().zip(&got).all(|(x, y)| x.to_bits() == y.to_bits()));
}

/// Byte offsets of the values of settable variables in a state payload (layout of
/// `Instance::serialize_now`: state byte, five times, then each value in value-reference order).
fn value_offset(payload: &[u8], name: &str) -> usize {
    let meta = (entry().meta)();
    let mut at = 1 + 8 + 8 + 1 + 8 + 8;
    for v in meta.variables.iter().filter(|v| v.settable) {
        if v.name == name {
            return at;
        }
        at += match v.var_type {
            VarType::Real => 8,
            VarType::Integer => 4,
            VarType::Boolean => 1,
            VarType::String => 8 + u64::from_le_bytes(payload[at..at + 8].try_into().unwrap()) as usize,
        };
    }
    panic!("{name} is not settable");
}

/// A valid state with `edit` applied to its payload and the envelope re-sealed (checksum
/// recomputed), as a forger would.
fn forged(bytes: &[u8], edit: impl Fn(&mut Vec<u8>)) -> Vec<u8> {
    let guid = (entry().meta)().guid.clone();
    let mut payload = open(&guid, bytes).unwrap().to_vec();
    edit(&mut payload);
    seal(&guid, &payload)
}

#[test]
fn forged_states_are_refused_and_change_nothing() {
    let log = Collect::default();
    let mut i = initialized(&log, &[]);
    i.do_step(0.0, 0.05, true).unwrap();
    let s = i.get_fmu_state(None).unwrap();
    let mut bytes = vec![0u8; i.serialized_size(s).unwrap()];
    i.serialize_fmu_state(s, &mut bytes).unwrap();
    let f64_at = |name: &'static str, x: f64| {
        move |p: &mut Vec<u8>| {
            let o = value_offset(p, name);
            p[o..o + 8].copy_from_slice(&x.to_le_bytes());
        }
    };
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("FMI state byte 8 (fatal)", forged(&bytes, |p| p[0] = 8), "FMI state 8 cannot be restored"),
        ("FMI state byte 7 (error)", forged(&bytes, |p| p[0] = 7), "cannot be restored"),
        ("NaN time", forged(&bytes, |p| p[1..9].copy_from_slice(&f64::NAN.to_le_bytes())), "times must be finite"),
        (
            "time 1e300",
            forged(&bytes, |p| {
                p[1..9].copy_from_slice(&1e300f64.to_le_bytes());
                p[26..34].copy_from_slice(&1e300f64.to_le_bytes());
            }),
            "does not match",
        ),
        (
            "controller 99",
            forged(&bytes, |p| {
                let o = value_offset(p, "controller");
                p[o..o + 4].copy_from_slice(&99i32.to_le_bytes());
            }),
            "`controller` must be in [0, 2], received 99",
        ),
        ("controlPeriod 5e-324", forged(&bytes, f64_at("controlPeriod", 5e-324)), "`controlPeriod` must be in"),
        ("integrationStep 1e-12", forged(&bytes, f64_at("integrationStep", 1e-12)), "more than the 1000 allowed"),
        ("negative gain", forged(&bytes, f64_at("jt.Kp[2]", -5.0)), "`jt.Kp[2]` must be in [0, inf]"),
        ("NaN input", forged(&bytes, f64_at("target.position[1]", f64::NAN)), "must be finite"),
        ("trailing byte", forged(&bytes, |p| p.push(0)), "unread bytes"),
        ("truncated", forged(&bytes, |p| p.truncate(p.len() - 5)), "too short"),
    ];
    let want = {
        let mut k = initialized(&log, &[]);
        k.do_step(0.0, 0.05, true).unwrap();
        k.do_step(0.05, 0.1, true).unwrap();
        outputs(&mut k)
    };
    for (what, bad, needle) in cases {
        let mut k = initialized(&log, &[]);
        k.do_step(0.0, 0.05, true).unwrap();
        let good = k.get_fmu_state(None).unwrap();
        let h = k.deserialize_fmu_state(&bad, None).unwrap();
        match k.set_fmu_state(h) {
            Err(ModelError::Error(m)) => assert!(m.contains(needle), "{what}: expected {needle:?} in {m:?}"),
            other => panic!("{what}: expected an error, got {other:?}"),
        }
        assert!(log.last().contains(needle), "{what}: not logged: {}", log.last());
        // The refused state changed nothing: restoring the good one goes on as if never tried.
        assert_eq!(k.state(), FmiState::Error);
        k.set_fmu_state(good).unwrap();
        k.do_step(0.05, 0.1, true).unwrap();
        assert_eq!(outputs(&mut k), want, "{what}: the instance was changed");
    }
}

#[test]
fn a_state_saved_in_error_restores_the_state_before_the_error() {
    let log = Collect::default();
    let mut i = initialized(&log, &[]);
    i.do_step(0.0, 0.01, true).unwrap();
    assert!(i.do_step(0.5, 0.01, true).is_err());
    assert_eq!(i.state(), FmiState::Error);
    let s = i.get_fmu_state(None).unwrap();
    i.set_fmu_state(s).unwrap();
    assert_eq!(i.state(), FmiState::StepComplete);
    i.do_step(0.01, 0.01, true).unwrap();
}

#[test]
fn communication_points_are_checked_against_the_grid() {
    let log = Collect::default();
    let mut i = new_instance(&log);
    i.setup_experiment(None, 1e15, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    match i.do_step(1e15, 1e-3, true) {
        Err(ModelError::Error(m)) => assert!(m.contains("too coarse for this model's time step"), "{m}"),
        other => panic!("expected an error, got {other:?}"),
    }
    // An epoch-sized start time still resolves the grid.
    let mut i = new_instance(&log);
    i.setup_experiment(None, 1.3e9, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let mut t = 1.3e9;
    for _ in 0..10 {
        i.do_step(t, 1e-3, true).unwrap();
        t += 1e-3;
    }
    assert!(i.do_step(t + 1e-4, 1e-3, true).is_err(), "a point 0.1 ms off is refused");
}
