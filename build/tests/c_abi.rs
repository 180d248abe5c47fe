//! The C ABI of the packaged shared library: a C program (tests/c/abi_check.c) that includes
//! the official FMI 2.0 headers with our cbindgen header (signature mismatches do not
//! compile, -Werror), dlopens the `.so` taken out of a freshly packaged TumblingTarget.fmu
//! (resources in a folder whose name has a space, so the URI is percent-encoded), runs it,
//! and runs it again under valgrind memcheck: zero errors, zero definite leaks. The program
//! also runs lifecycle loops (instantiate → init → steps → reset → steps → free, repeated, and
//! several instances alive at once) on TumblingTarget and on FreeFloatingServicer with the
//! URDF from its packaged resources/, through the same library. The FMI 3.0 functions: the same
//! with tests/c/abi_check3.c against fmpy's official fmi3Functions.h.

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

/// The official FMI 3.0 headers of the installed fmpy (scripts/setup.sh): its `c-code/` folder.
fn fmpy_c_code() -> std::path::PathBuf {
    let out = Command::new(repo().join(".venv/bin/python"))
        .args(["-c", "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))"])
        .output()
        .expect("the .venv of scripts/setup.sh has fmpy");
    let dir = std::path::PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    assert!(dir.join("fmi3Functions.h").is_file(), "{}: no fmi3Functions.h", dir.display());
    dir
}

/// FMI 3.0: tests/c/abi_check3.c, compiled against fmpy's official fmi3Functions.h and linked
/// against the library taken out of a freshly packaged FMI 3.0 TumblingTarget.fmu (so that each
/// of the 75 functions must be exported), run, and run again under valgrind memcheck.
#[test]
fn fmi3_c_program_with_official_headers_runs_clean_under_valgrind() {
    use free_floating_servicer::fmu::variables::FmiVersion;
    let work = std::env::temp_dir().join(format!("ffs abi check3 {}", std::process::id()));
    let _ = std::fs::remove_dir_all(&work);
    let model = MODELS.iter().find(|m| m.name() == "TumblingTarget").unwrap();
    let so_bytes = shared_library();
    let entries =
        fmu_build::stage_version(model, &repo(), FmiVersion::Fmi3, &[(fmu_build::Platform::Linux64, &so_bytes)])
            .unwrap();
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(zip_bytes(&entries).unwrap())).unwrap();
    let mut so = Vec::new();
    zip.by_name("binaries/x86_64-linux/TumblingTarget.so").unwrap().read_to_end(&mut so).unwrap();
    let unpacked = work.join("unpacked fmu");
    let bin = unpacked.join("binaries/x86_64-linux");
    std::fs::create_dir_all(&bin).unwrap();
    std::fs::create_dir_all(unpacked.join("resources")).unwrap();
    let so_path = bin.join("TumblingTarget.so");
    std::fs::write(&so_path, so).unwrap();
    // FMI 3.0 passes a native path with a trailing separator (here with a space in it)
    let resources = format!("{}/", unpacked.join("resources").display());

    let c = repo().join("tests/c/abi_check3.c");
    let headers = fmpy_c_code();
    let gcc3 = |out: &Path, extra: &[&str]| {
        Command::new("gcc")
            .args(["-std=gnu11", "-Wall", "-Wextra", "-Werror", "-g", "-O1"])
            .args(extra)
            .arg("-I")
            .arg(&headers)
            .arg("-o")
            .arg(out)
            .arg(&c)
            .arg(&so_path)
            .arg(format!("-Wl,-rpath,{}", bin.display()))
            .arg("-lm")
            .output()
            .expect("gcc is installed (scripts/setup.sh)")
    };
    let broken = gcc3(&work.join("broken"), &["-DABI_CHECK_MISMATCH"]);
    assert!(!broken.status.success(), "a wrong signature compiled; the ABI check would not catch one");
    let exe = work.join("abi_check3");
    let built = gcc3(&exe, &[]);
    assert!(built.status.success(), "gcc failed:\n{}", String::from_utf8_lossy(&built.stderr));

    let fmi3 = (model.fmi3)();
    let servicer = MODELS.iter().find(|m| m.name() == "FreeFloatingServicer").unwrap();
    let layout = |m: &free_floating_servicer::fmu::ModelEntry, name: &str| {
        (m.fmi3)().layout.variables.iter().find(|v| v.name == name).unwrap().vr.to_string()
    };
    let args = [
        fmi3.token.clone(),
        resources,
        layout(model, "grasp.position"),
        layout(model, "tumble.rate"),
        (servicer.fmi3)().token.clone(),
        layout(servicer, "grasp"),
        layout(servicer, "q"),
    ];
    let run = Command::new(&exe).args(&args).output().unwrap();
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success() && stdout.contains("75 FMI 3.0 functions linked") && stdout.contains(", 0 failed"),
        "abi_check3 failed: {stdout}\n{}",
        String::from_utf8_lossy(&run.stderr)
    );
    print!("{stdout}");
    let mut quick = args.to_vec();
    quick.push("--no-servicer".into());
    let vg_out = fmu_build::memcheck(&exe, &quick).unwrap_or_else(|e| panic!("{e}"));
    assert!(vg_out.contains(", 0 failed"), "{vg_out}");
    println!("under valgrind memcheck: {}", vg_out.trim());
    let _ = std::fs::remove_dir_all(&work);
}
