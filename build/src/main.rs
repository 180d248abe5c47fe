//! Packaging of the FMU. Filled in by the FMI export issue.
fn main() {
    eprintln!(
        "fmu-build: packaging is not implemented yet (see issue: FMI 2.0 Co-Simulation export)"
    );
    std::process::exit(1);
}
