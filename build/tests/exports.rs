//! The FMU binary exports the FMI 2.0 and FMI 3.0 functions and nothing else (no symbol of a dependency
//! such as fmi-sys' `callback_log` that an importer could bind to by accident).

use std::process::Command;

use fmu_build::{repo, target_dir};

#[test]
fn only_fmi_functions_are_exported() {
    let status = Command::new(env!("CARGO"))
        .args(["build", "--release", "--lib", "-p", "free-floating-servicer"])
        .current_dir(repo())
        .status()
        .expect("run cargo");
    assert!(status.success());
    let so = target_dir().join("release/libfree_floating_servicer.so");
    let out = Command::new("nm").args(["-D", "--defined-only"]).arg(&so).output().expect("run nm");
    assert!(out.status.success(), "nm failed: {}", String::from_utf8_lossy(&out.stderr));
    let symbols: Vec<String> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(str::to_string))
        .collect();
    let foreign: Vec<&String> = symbols.iter().filter(|s| !s.starts_with("fmi2") && !s.starts_with("fmi3")).collect();
    assert!(foreign.is_empty(), "symbols other than fmi2*, fmi3*: {foreign:?}");
    // Every function of the FMI 2.0 Co-Simulation API is there: 25 common ones and 9 of CS.
    for f in ["fmi2Instantiate", "fmi2DoStep", "fmi2GetFMUstate", "fmi2DeSerializeFMUstate", "fmi2GetRealStatus"] {
        assert!(symbols.iter().any(|s| s == f), "{f} missing from {symbols:?}");
    }
    // ... and every function of fmi3Functions.h (75: importers bind them all at load).
    for f in ["fmi3InstantiateCoSimulation", "fmi3DoStep", "fmi3GetFloat64", "fmi3GetClock", "fmi3SetTime"] {
        assert!(symbols.iter().any(|s| s == f), "{f} missing from {symbols:?}");
    }
    let fmi2 = symbols.iter().filter(|s| s.starts_with("fmi2")).count();
    assert_eq!((fmi2, symbols.len() - fmi2), (34, 75), "{symbols:?}");
}
