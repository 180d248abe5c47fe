//! The C ABI of the packaged shared library: a C program (tests/c/abi_check.c) that includes
//! the official FMI 2.0 headers with our cbindgen header (signature mismatches do not
//! compile, -Werror), dlopens the `.so` taken out of a freshly packaged TumblingTarget.fmu
//! (resources in a folder whose name has a space, so the URI is percent-encoded), runs it,
//! and runs it again under valgrind memcheck: zero errors, zero definite leaks. The program
//! also runs lifecycle loops (instantiate → init → steps → reset → steps → free, repeated, and
//! several instances alive at once) on TumblingTarget and on FreeFloatingServicer with the
//! URDF from its packaged resources/, through the same library.

use std::io::Read;
use std::path::Path;
use std::process::Command;

use fmu_build::{c_header, repo, stage, zip_bytes};
use free_floating_servicer::models::MODELS;

/// The release cdylib, built now (a no-op when it is fresh).
fn shared_library() -> Vec<u8> {
    let p = fmu_build::release_library().unwrap_or_else(|e| panic!("{e}"));
    std::fs::read(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn percent_encode(path: &Path) -> String {
    let mut s = String::from("file://");
    for b in path.to_str().unwrap().bytes() {
        if b.is_ascii_alphanumeric() || b"/-_.~".contains(&b) {
            s.push(b as char);
        } else {
            s.push_str(&format!("%{b:02X}"));
        }
    }
    s
}

fn gcc(out: &Path, include: &Path, extra: &[&str]) -> std::process::Output {
    let c = repo().join("tests/c");
    Command::new("gcc")
        .args(["-std=gnu11", "-Wall", "-Wextra", "-Werror", "-g", "-O1"])
        .args(extra)
        .arg("-I")
        .arg(c.join("fmi2"))
        .arg("-I")
        .arg(include)
        .arg("-o")
        .arg(out)
        .arg(c.join("abi_check.c"))
        .args(["-ldl", "-lm"])
        .output()
        .expect("gcc is installed (scripts/setup.sh)")
}

#[test]
fn c_program_with_official_headers_runs_clean_under_valgrind() {
    let work = std::env::temp_dir().join(format!("ffs abi check {}", std::process::id()));
    let _ = std::fs::remove_dir_all(&work);
    std::fs::create_dir_all(&work).unwrap();

    // header
    let include = work.join("include");
    std::fs::create_dir_all(&include).unwrap();
    std::fs::write(include.join("fmi2_exports.h"), c_header(&repo()).unwrap()).unwrap();

    // package TumblingTarget and take its binary out of the zip
    let model = MODELS.iter().find(|m| m.name() == "TumblingTarget").unwrap();
    let fmu = zip_bytes(&stage(model, &repo(), &shared_library()).unwrap()).unwrap();
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(fmu)).unwrap();
    let mut so = Vec::new();
    zip.by_name("binaries/linux64/TumblingTarget.so").unwrap().read_to_end(&mut so).unwrap();
    let unpacked = work.join("unpacked fmu");
    std::fs::create_dir_all(unpacked.join("binaries/linux64")).unwrap();
    std::fs::create_dir_all(unpacked.join("resources")).unwrap();
    let so_path = unpacked.join("binaries/linux64/TumblingTarget.so");
    std::fs::write(&so_path, so).unwrap();
    let uri = percent_encode(&unpacked.join("resources"));
    assert!(uri.contains("%20"), "{uri}");

    // FreeFloatingServicer's resources (its URDF) from its own package; same library.
    let servicer = MODELS.iter().find(|m| m.name() == "FreeFloatingServicer").unwrap();
    let servicer_resources = work.join("unpacked servicer/resources");
    std::fs::create_dir_all(&servicer_resources).unwrap();
    let mut n_resources = 0;
    for e in stage(servicer, &repo(), &[]).unwrap() {
        if let Some(name) = e.path.strip_prefix("resources/") {
            std::fs::write(servicer_resources.join(name), &e.bytes).unwrap();
            n_resources += 1;
        }
    }
    assert!(n_resources > 0 && servicer_resources.join("servicer.urdf").is_file());
    let servicer_uri = percent_encode(&servicer_resources);

    // a mismatching declaration must not compile: the check can fail
    let broken = gcc(&work.join("broken"), &include, &["-DABI_CHECK_MISMATCH"]);
    assert!(!broken.status.success(), "a wrong signature compiled; the ABI check would not catch one");

    let exe = work.join("abi_check");
    let built = gcc(&exe, &include, &[]);
    assert!(built.status.success(), "gcc failed:\n{}", String::from_utf8_lossy(&built.stderr));

    let meta = (model.meta)();
    let args = [
        so_path.to_str().unwrap().to_string(),
        meta.guid.clone(),
        uri,
        meta.by_name("grasp.position[1]").unwrap().vr.to_string(),
        meta.by_name("tumble.rate").unwrap().vr.to_string(),
        // the second model of the lifecycle loops: q[1..7] out, q0[1] the per-instance parameter
        (servicer.meta)().guid.clone(),
        servicer_uri,
        (servicer.meta)().by_name("q[1]").unwrap().vr.to_string(),
        "7".to_string(),
        (servicer.meta)().by_name("q0[1]").unwrap().vr.to_string(),
    ];
    for i in 1..=7 {
        assert_eq!(
            (servicer.meta)().by_name(&format!("q[{i}]")).unwrap().vr,
            (servicer.meta)().by_name("q[1]").unwrap().vr + i as u32 - 1
        );
    }
    let run = Command::new(&exe).args(&args).output().unwrap();
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success() && stdout.contains(", 0 failed") && stdout.contains("lifecycle loops on 2 models"),
        "abi_check failed: {stdout}\n{}",
        String::from_utf8_lossy(&run.stderr)
    );
    print!("{stdout}");

    let vg_out = fmu_build::memcheck(&exe, &args).unwrap_or_else(|e| panic!("{e}"));
    assert!(vg_out.contains(", 0 failed") && vg_out.contains("lifecycle loops on 2 models"), "{vg_out}");
    println!("under valgrind memcheck: {}", vg_out.trim().replace('\n', "; "));
    let _ = std::fs::remove_dir_all(&work);
}
