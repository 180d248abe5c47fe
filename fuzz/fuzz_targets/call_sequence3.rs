#![no_main]
//! libFuzzer target: see `free_floating_servicer_fuzz::harness::call_sequence3`.
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| free_floating_servicer_fuzz::harness::call_sequence3(data));
