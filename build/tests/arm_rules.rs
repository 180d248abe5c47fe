//! The default rules of `fmu-build --urdf` on every test arm (docs/arms.md, "The closed-loop
//! check"): every loop the FMU offers with its defaults (JT and ID, rigid and flexible joints,
//! free floating, sampled at 1 ms) is stable, its every mode damped to ζ ≥ 0.1, and its slowest
//! mode at the flange settles with a time constant of at most 2.5 s. A deliberately unstable
//! set is refused, naming the loop, unless `--allow-unstable`.

use std::path::PathBuf;

use fmu_build::arm::{prepare, read_arm, Request};
use fmu_build::closed_loop::{table, CONTROL_PERIOD};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn request(urdf: &str, parameters: Option<&str>) -> Request {
    Request {
        urdf: repo().join(urdf),
        name: "RuleCheck".into(),
        parameters: parameters.map(|p| repo().join(p)),
        ..Request::default()
    }
}

const ARMS: [(&str, Option<&str>); 8] = [
    ("tests/reference/arms/ur5.urdf", Some("tests/arms/ur5.toml")),
    ("tests/reference/arms/ur10.urdf", None),
    ("tests/reference/arms/iiwa.urdf", None),
    ("tests/reference/arms/panda.urdf", None),
    ("tests/reference/arms/xarm7.urdf", None),
    ("tests/reference/arms/rail_ur5.urdf", None),
    ("tests/arms/chain9.urdf", None),
    ("tests/arms/chain12.urdf", None),
];

/// The rule's criterion (docs/arms.md): ζ ≥ 0.1 for every mode, τ ≤ 2.5 s at the flange. A
/// 2.5 s time constant leaves 1/e⁴ ≈ 2 % of the manoeuvre's residual 10 s after it ends.
const LEAST_DAMPING_RATIO: f64 = 0.1;
const SLOWEST_FLANGE_TIME_CONSTANT: f64 = 2.5;

#[test]
fn every_test_arm_gets_stable_well_damped_loops() {
    for (urdf, parameters) in ARMS {
        let read = read_arm(&request(urdf, parameters)).unwrap();
        let rows = &read.values.loop_rows;
        eprintln!("{urdf}:\n{}", table(rows, CONTROL_PERIOD));
        assert_eq!(rows.iter().filter(|r| r.is_judged()).count(), 4, "{urdf}");
        for r in rows.iter().filter(|r| r.is_judged()) {
            let m = &r.margins;
            assert!(m.is_stable(), "{urdf}: {} is unstable", r.label());
            let zeta = m.least_damped().unwrap().damping_ratio;
            assert!(zeta >= LEAST_DAMPING_RATIO, "{urdf}: {} has ζ = {zeta:.3}", r.label());
            let tau = m.slowest_at_flange().unwrap().time_constant(CONTROL_PERIOD);
            assert!(tau <= SLOWEST_FLANGE_TIME_CONSTANT, "{urdf}: {} settles in τ = {tau:.2} s", r.label());
        }
        // The torque controller is on by default for built arms.
        assert_eq!(read.values.values["jointTorqueControl"], vec![1.0], "{urdf}");
    }
}

#[test]
fn an_unstable_set_is_refused_naming_the_loop_unless_allowed() {
    let dir = std::env::temp_dir().join(format!("ffs-arm-rules-{}", std::process::id()));
    let mut r = request("tests/reference/arms/ur5.urdf", Some("tests/arms/unstable_wrist.toml"));
    let e = prepare(&r, &dir).err().expect("an unstable loop is refused");
    assert!(e.contains("unstable") && e.contains("JT flexible") && e.contains("--allow-unstable"), "{e}");
    assert!(!dir.join("arm.rs").exists(), "nothing is written when refused");
    r.allow_unstable = true;
    let prepared = prepare(&r, &dir).unwrap();
    assert!(
        prepared.report.iter().any(|l| l.contains("warning") && l.contains("JT flexible")),
        "{:?}",
        prepared.report
    );
    let table = std::fs::read_to_string(dir.join("closed_loop.md")).unwrap();
    assert!(table.contains("UNSTABLE"), "{table}");
    std::fs::remove_dir_all(&dir).unwrap();
}
