//! The unit tests of `src/fmu/resource.rs`, run on the main thread: the crate root that
//! `build/tests/platforms.rs` compiles for aarch64 and runs under QEMU. libtest runs every test on
//! a thread of its own, and under QEMU 7.2 user mode a program built by Debian's rustc 1.96 that
//! spawns a thread spins forever, so this runner calls each test itself (custom test frameworks,
//! hence RUSTC_BOOTSTRAP=1 with that release rustc).

#![feature(custom_test_frameworks, test)]
#![test_runner(run_on_main_thread)]
extern crate test;

#[path = "../../../src/fmu/resource.rs"]
#[allow(dead_code)]
mod resource;

fn run_on_main_thread(tests: &[&test::TestDescAndFn]) {
    let mut passed = 0;
    for t in tests {
        match &t.testfn {
            test::TestFn::StaticTestFn(f) => f().unwrap_or_else(|e| panic!("{}: {e}", t.desc.name)),
            _ => panic!("{}: not a plain test", t.desc.name),
        }
        println!("test {} ... ok", t.desc.name);
        passed += 1;
    }
    println!("test result: ok. {passed} passed; 0 failed");
}
