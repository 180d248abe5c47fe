//! Hostile input at the boundary (issue 10), in one test binary: URDF files that crashed,
//! hung or read anything (`urdf`), the cost of reading URDFs (`cost`), and the replay of the
//! fuzzer's corpus through its harness (`fuzz_replay`).

mod cost;
mod fuzz_replay;
mod urdf;
