//! The committed fuzz corpus replayed through the fuzz harness (`fuzz/src/harness.rs`) as a plain
//! program, for platforms whose test harness cannot be built here: the foreign-platform check
//! (docs/platforms.md) cross-builds it for win64 and runs it under Wine. Natively `cargo test`
//! replays the same corpus (tests/hostile/fuzz_replay.rs).
//!
//!     cargo run --release -p fuzz-replay -- ROOT [SET ...]
//!
//! ROOT is the repository (or any folder with SET/<target>/ inputs); the sets default to
//! fuzz/seeds, fuzz/corpus and fuzz/known. Exits non-zero (a panic naming the input) on any
//! violated invariant.

#[path = "../../../fuzz/src/harness.rs"]
#[allow(dead_code)]
mod harness;

fn main() {
    let mut args = std::env::args().skip(1);
    let Some(root) = args.next() else {
        eprintln!("usage: fuzz_replay ROOT [SET ...]");
        std::process::exit(2);
    };
    let mut sets: Vec<String> = args.collect();
    if sets.is_empty() {
        sets = ["fuzz/seeds", "fuzz/corpus", "fuzz/known"].map(String::from).to_vec();
    }
    let sets: Vec<&str> = sets.iter().map(String::as_str).collect();
    let mut total = 0;
    for target in ["call_sequence", "call_sequence3", "urdf_text", "state_bytes"] {
        total += harness::replay_files(target, &harness::corpus_files(std::path::Path::new(&root), target, &sets));
    }
    println!("fuzz_replay: {total} inputs replayed, every invariant held");
    if total == 0 {
        eprintln!("fuzz_replay: no inputs under {root}");
        std::process::exit(1);
    }
}
