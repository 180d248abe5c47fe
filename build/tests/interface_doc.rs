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
