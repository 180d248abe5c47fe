//! Loading and unloading the shared library leaves nothing behind (issue 34): a C program
//! (tests/c/unload_cycles.c) runs 1000 cycles of `dlopen`, instantiate, reset, free and
//! `dlclose` over the models of the release library, one model per cycle in turn. After each
//! `dlclose`, `dlopen(RTLD_NOLOAD)` must find the library unmapped, and the resident set may
//! grow by at most 200 kB from cycle 10 to the last: what the library computes once per load
//! (its variable tables, modelDescription.xml documents and parsed URDF, `fmu::cache`) is freed
//! by its unload hook (`fmi2::unload`). The program runs again, fewer cycles, under valgrind
//! memcheck: no definite leak.

use std::process::Command;

use fmu_build::repo;
use free_floating_servicer::models::MODELS;

const CYCLES: u32 = 1000;
/// Under valgrind: each model once, and once more the first.
const VALGRIND_CYCLES: usize = MODELS.len() + 1;
const MAX_GROWTH_KB: i64 = 200;

#[test]
fn dlopen_instantiate_free_dlclose_cycles_leave_nothing_behind() {
    let lib = fmu_build::release_library().unwrap_or_else(|e| panic!("{e}"));

    let work = std::env::temp_dir().join(format!("ffs-unload-cycles-{}", std::process::id()));
    std::fs::create_dir_all(&work).unwrap();
    let exe = work.join("unload_cycles");
    let c = repo().join("tests/c");
    let built = Command::new("gcc")
        .args(["-std=gnu11", "-Wall", "-Wextra", "-Werror", "-g", "-O1", "-I"])
        .arg(&c)
        .arg("-o")
        .arg(&exe)
        .arg(c.join("unload_cycles.c"))
        .arg("-ldl")
        .output()
        .expect("gcc is installed (scripts/setup.sh)");
    assert!(built.status.success(), "gcc failed:\n{}", String::from_utf8_lossy(&built.stderr));

    // Every model of the library, with the repository's resources (the servicer's URDF).
    let resources = format!("file://{}", repo().join("resources").display());
    let mut models = Vec::new();
    for m in MODELS {
        models.push((m.meta)().guid.clone());
        models.push(resources.clone());
    }

    let run = Command::new(&exe).arg(&lib).arg(CYCLES.to_string()).args(&models).output().unwrap();
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success() && stdout.contains("unmapped after each dlclose"),
        "unload_cycles failed: {stdout}\n{}",
        String::from_utf8_lossy(&run.stderr)
    );
    print!("{stdout}");
    let growth: i64 = stdout
        .split("growth: ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("no RSS growth in {stdout:?}"));
    assert!(
        growth <= MAX_GROWTH_KB,
        "the resident set grew by {growth} kB from cycle 10 to {CYCLES} (at most {MAX_GROWTH_KB}): the library leaves memory behind at unload"
    );

    let args: Vec<String> =
        [lib.display().to_string(), VALGRIND_CYCLES.to_string()].into_iter().chain(models.iter().cloned()).collect();
    fmu_build::memcheck(&exe, &args).unwrap_or_else(|e| panic!("{e}"));
    println!("under valgrind memcheck, {VALGRIND_CYCLES} cycles: no error, no definite leak");
    let _ = std::fs::remove_dir_all(&work);
}
