//! The fuzzer's committed seeds and corpus (`fuzz/seeds/<target>/`, `fuzz/corpus/<target>/`), replayed through the same harness
//! code as the libFuzzer targets (`fuzz/src/harness.rs`), without instrumentation: the short
//! bounded run of the fuzzer that every `cargo test` does. A crash, a panic, a non-OK status
//! without a log message or a non-finite output after fmi2OK fails here.

#[path = "../../fuzz/src/harness.rs"]
#[allow(dead_code)]
mod harness;

use std::path::Path;

/// Replays the hand-made seeds (`fuzz/seeds/`) and the corpus the fuzzer grew from them.
fn replay(target: &str) -> usize {
    replay_sets(target, &["fuzz/seeds", "fuzz/corpus"])
}

fn replay_sets(target: &str, sets: &[&str]) -> usize {
    harness::replay_files(target, &harness::corpus_files(Path::new(env!("CARGO_MANIFEST_DIR")), target, sets))
}

#[test]
fn call_sequence_corpus() {
    assert!(replay("call_sequence") >= 10, "the corpus is committed");
}

/// The FMI 3.0 call sequences: the hand-made seeds (fuzz/seeds/call_sequence3/) and the corpus
/// the fuzzer grew from them (fuzz/README.md).
#[test]
fn call_sequence3_corpus() {
    assert!(replay("call_sequence3") >= 1000, "the corpus is committed");
}

#[test]
fn urdf_text_corpus() {
    assert!(replay("urdf_text") >= 10, "the corpus is committed");
}

#[test]
fn state_bytes_corpus() {
    assert!(replay("state_bytes") >= 10, "the corpus is committed");
}

/// Inputs the fuzzer found that broke an invariant (a sealed state with FMI state byte 8 accepted,
/// forged TumblingTarget states restored with NaN parameters), fixed by validating restored states
/// like set values: the regression tests of those findings (fuzz/README.md).
#[test]
fn known_findings_replay_clean() {
    let n: usize = ["call_sequence", "call_sequence3", "urdf_text", "state_bytes"]
        .iter()
        .map(|t| replay_sets(t, &["fuzz/known"]))
        .sum();
    assert!(n > 0);
}
