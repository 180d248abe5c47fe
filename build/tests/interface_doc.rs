//! The checked-in `docs/interface.md` is what the variable tables generate, as the
//! modelDescription.xml files are (`fmu_build::stage` refuses a stale one).

use std::path::Path;

use fmu_build::interface::{markdown, INTERFACE_DOC, REGENERATE};
use free_floating_servicer::models::MODELS;

#[test]
fn checked_in_interface_doc_matches_the_tables() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().join(INTERFACE_DOC);
    let on_disk =
        std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}; run `{REGENERATE}`", path.display()));
    let generated = markdown(MODELS);
    if on_disk != generated {
        let line = on_disk
            .lines()
            .zip(generated.lines())
            .position(|(a, b)| a != b)
            .map_or_else(|| on_disk.lines().count().min(generated.lines().count()) + 1, |i| i + 1);
        panic!("{} is stale (first difference at line {line}); run `{REGENERATE}`", path.display());
    }
}

/// The FMI 3.0 value references follow the rule docs/interface.md states: a scalar keeps its FMI
/// 2.0 value reference, an array has the one of its first element and stands for consecutive
/// scalars, time has 2147483647, and every scalar belongs to exactly one FMI 3.0 variable.
#[test]
fn fmi3_value_references_follow_the_documented_rule() {
    use free_floating_servicer::fmu::fmi3_layout::{Fmi3Ref, TIME_VR};
    let doc =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().join(INTERFACE_DOC)).unwrap();
    assert!(doc.contains("an array has the FMI 2.0\n  value reference of its first element"), "the rule is documented");
    for m in MODELS {
        let meta = (m.meta)();
        let d = (m.fmi3)();
        let mut covered = vec![0; meta.variables.len()];
        for f in &d.layout.variables {
            assert_eq!(f.vr as usize, f.scalars.start, "{}: {}", m.name(), f.name);
            assert_eq!(d.layout.lookup(f.vr), Some(Fmi3Ref::Variable(f)));
            for i in f.scalars.clone() {
                covered[i] += 1;
                assert_eq!(meta.variables[i].unit, meta.variables[f.scalars.start].unit, "one unit per array");
            }
            match f.dimension {
                Some(n) => {
                    assert_eq!(n, f.scalars.len());
                    assert_eq!(format!("{}[1]", f.name), meta.variables[f.scalars.start].name);
                }
                None => assert_eq!(f.name, meta.variables[f.scalars.start].name),
            }
            assert!(doc.contains(&format!("| `{}` | {} |", f.name, f.vr)), "{}: {} not in the table", m.name(), f.name);
        }
        assert!(covered.iter().all(|&c| c == 1), "{}: every scalar in exactly one FMI 3.0 variable", m.name());
        assert_eq!(d.layout.lookup(TIME_VR), Some(Fmi3Ref::Time));
        assert!((TIME_VR as usize) > meta.variables.len());
    }
}
