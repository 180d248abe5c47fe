//! `cargo run --release -p fmu-build [-- [--regenerate] [--platforms linux64,win64,linux-aarch64]]`
//!
//! `cargo run --release -p fmu-build -- --urdf arm.urdf --name MyServicer [--base LINK]
//! [--end-effector LINK] [--parameters arm.toml]` writes `target/fmu/MyServicer.fmu`, the
//! servicer of that arm (docs/arms.md): see [`fmu_build::arm`].
//!
//! Builds the release shared library (`cargo build --release --lib` of the root package) and
//! writes, for every model of `free_floating_servicer::models::MODELS`,
//! `target/fmu/<modelIdentifier>.fmu` (FMI 2.0) and `target/fmu/fmi3/<modelIdentifier>.fmu`
//! (FMI 3.0, the same library), plus `target/fmu/include/fmi2_exports.h` (cbindgen).
//! `--regenerate` first rewrites the checked-in modelDescription.xml files of both versions
//! (`modelDescription/`, `modelDescription/fmi3/`) and `docs/interface.md` from the tables.
//! `--platforms` (default `linux64`) adds the cross-built binaries: it runs
//! `scripts/setup-platforms.sh` (Debian packages), then Debian's cargo/rustc-web for each foreign
//! target into `target/cross/` (docs/platforms.md).

use std::path::Path;
use std::process::Command;

use fmu_build::{
    arm, c_header, cross_build, interface, model_description_of, parse_platforms, repo, stage_arm_version,
    stage_version, target_dir, write_atomically, zip_bytes, CrossArtifact, Platform,
};
use free_floating_servicer::fmu::variables::FmiVersion;
use free_floating_servicer::models::MODELS;
use free_floating_servicer::robot::arm::ARM;

/// The outer run of `--urdf`: checks the arm and writes its arm file, then runs fmu-build again,
/// compiled for that arm (`FFS_ARM`, in a target folder of the arms' own so that the shipped
/// build is not rebuilt), to package it.
fn build_arm(args: &[String]) -> Result<(), String> {
    let request = arm::parse_request(args)?;
    if request.check_only {
        return check_loop(&request);
    }
    let target = target_dir();
    let dir = target.join("arms").join(&request.name);
    let prepared = arm::prepare(&request, &dir)?;
    for line in &prepared.report {
        eprintln!("fmu-build: {line}");
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = target.join("fmu");
    eprintln!("fmu-build: building for this arm (FFS_ARM={})", prepared.arm_file.display());
    let status = Command::new(&cargo)
        .args(["run", "--quiet", "-p", "fmu-build", "--", "--package-arm"])
        .arg(&out)
        .env("FFS_ARM", &prepared.arm_file)
        .env("CARGO_TARGET_DIR", target.join("arms").join("target"))
        .current_dir(repo())
        .status()
        .map_err(|e| format!("running {cargo}: {e}"))?;
    if !status.success() {
        return Err(format!("the build for {} failed ({status}); no FMU written", request.name));
    }
    Ok(())
}

/// `--urdf … --check-loop`: the closed-loop check of the arm with its values (the rule, the
/// URDF, `--parameters`), as a table on stderr and JSON on stdout (`ffs.arms.closed_loop`).
fn check_loop(request: &arm::Request) -> Result<(), String> {
    let read = arm::read_arm(request)?;
    let period = request.period.unwrap_or(fmu_build::closed_loop::CONTROL_PERIOD);
    eprint!("{}", fmu_build::closed_loop::table(&read.values.loop_rows, period));
    for w in arm::judge_loop(&read.values, true)? {
        eprintln!("fmu-build: {w}");
    }
    println!("{}", fmu_build::closed_loop::json(&read.values.loop_rows, period));
    Ok(())
}

/// The inner run of `--urdf` (this fmu-build is compiled for the arm): checks that the arm's
/// defaults make a loop, builds the shared library for the arm and writes `out/<name>.fmu`.
fn package_arm(out: &Path) -> Result<(), String> {
    use free_floating_servicer::robot::Model;
    use free_floating_servicer::servicer::{Servicer, ServicerParameters};
    let model = &MODELS[0];
    let name = model.name();
    Servicer::new(Model::built_arm(), ServicerParameters::for_arm(&ARM))
        .map_err(|e| format!("the arm's default parameters do not make a loop: {e}; no FMU written"))?;
    let so = build_library()?;
    let mut extra = Vec::new();
    // The closed-loop table the outer run wrote beside the arm file.
    let arm_file = std::env::var_os("FFS_ARM").ok_or("FFS_ARM is not set: --package-arm is the inner run of --urdf")?;
    let table = Path::new(&arm_file).with_file_name(arm::LOOP_TABLE);
    let bytes = read(&table)?;
    extra.push(fmu_build::Entry { path: format!("resources/{}", arm::LOOP_TABLE), bytes, executable: false });
    // The meshes the outer run found and copied beside it, with their table (docs/replay.md).
    let manifest = table.with_file_name(fmu_build::meshes::MANIFEST);
    if manifest.is_file() {
        let text = String::from_utf8(read(&manifest)?).map_err(|e| format!("{}: {e}", manifest.display()))?;
        for packed in text.lines().filter(|l| !l.starts_with('#')).filter_map(|l| l.split_once('\t')).map(|(_, p)| p) {
            let bytes = read(&manifest.parent().map(|d| d.join(packed)).unwrap_or_else(|| packed.into()))?;
            extra.push(fmu_build::Entry { path: format!("resources/{packed}"), bytes, executable: false });
        }
        extra.push(fmu_build::Entry {
            path: format!("resources/{}", fmu_build::meshes::MANIFEST),
            bytes: text.into_bytes(),
            executable: false,
        });
    }
    for version in [FmiVersion::Fmi2, FmiVersion::Fmi3] {
        let mut entries = stage_arm_version(model, version, &[(Platform::Linux64, so.as_slice())]);
        entries.extend(extra.iter().cloned());
        let bytes = zip_bytes(&entries)?;
        let path = fmu_dir(out, version).join(format!("{name}.fmu"));
        write_atomically(&path, &bytes)?;
        eprintln!("fmu-build: wrote {} ({} bytes)", path.display(), bytes.len());
    }
    Ok(())
}

/// Where the FMUs of `version` go: `out/` (FMI 2.0, as always) or `out/fmi3/`.
fn fmu_dir(out: &Path, version: FmiVersion) -> std::path::PathBuf {
    match version {
        FmiVersion::Fmi2 => out.to_path_buf(),
        FmiVersion::Fmi3 => out.join("fmi3"),
    }
}

/// `cargo build --release --lib` of the library; its bytes. `FFS_ARM_PROFILE` names another cargo
/// profile for an arm's library: the tests build theirs with `ci`, the release profile without
/// fat LTO (Cargo.toml), which computes the same bits in a fraction of the build time.
fn build_library() -> Result<Vec<u8>, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let profile = std::env::var("FFS_ARM_PROFILE").unwrap_or_else(|_| "release".into());
    if profile.is_empty() || !profile.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_') {
        return Err(format!("FFS_ARM_PROFILE={profile:?} is not a cargo profile name"));
    }
    eprintln!("fmu-build: cargo build --profile {profile} --lib -p free-floating-servicer");
    let status = Command::new(&cargo)
        .args(["build", "--profile", &profile, "--lib", "-p", "free-floating-servicer"])
        .current_dir(repo())
        .status()
        .map_err(|e| format!("running {cargo}: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build of the shared library failed: {status}"));
    }
    read(&target_dir().join(&profile).join("libfree_floating_servicer.so"))
}

fn run() -> Result<(), String> {
    let repo = repo();
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "--urdf" || a.starts_with("--urdf=")) {
        return build_arm(&args);
    }
    if let [flag, out] = args.as_slice() {
        if flag == "--package-arm" {
            return package_arm(Path::new(out));
        }
    }
    let mut regenerate = false;
    let mut platforms = vec![Platform::Linux64];
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "--regenerate" {
            regenerate = true;
        } else if a == "--platforms" {
            platforms =
                parse_platforms(it.next().ok_or("--platforms needs a list, e.g. linux64,win64,linux-aarch64")?)?;
        } else if let Some(list) = a.strip_prefix("--platforms=") {
            platforms = parse_platforms(list)?;
        } else {
            return Err(format!(
                "unknown argument {a:?}; expected --regenerate and/or --platforms linux64[,win64][,linux-aarch64]"
            ));
        }
    }
    if regenerate {
        for m in MODELS {
            for version in [FmiVersion::Fmi2, FmiVersion::Fmi3] {
                let (md, path) = model_description_of(m, version);
                let p = repo.join(path);
                write_atomically(&p, md.as_bytes())?;
                eprintln!("fmu-build: wrote {}", p.display());
            }
        }
        let p = repo.join(interface::INTERFACE_DOC);
        write_atomically(&p, interface::markdown(MODELS).as_bytes())?;
        eprintln!("fmu-build: wrote {}", p.display());
    }

    let so = build_library()?;
    let target = target_dir();

    let mut binaries: Vec<(Platform, Vec<u8>)> = vec![(Platform::Linux64, so)];
    let foreign: Vec<Platform> = platforms.iter().copied().filter(|&p| p != Platform::Linux64).collect();
    if !foreign.is_empty() {
        eprintln!("fmu-build: bash scripts/setup-platforms.sh");
        let status = Command::new("bash")
            .arg("scripts/setup-platforms.sh")
            .current_dir(&repo)
            .status()
            .map_err(|e| format!("running scripts/setup-platforms.sh: {e}"))?;
        if !status.success() {
            return Err(format!("scripts/setup-platforms.sh failed: {status}"));
        }
    }
    for p in foreign {
        binaries.push((p, read(&cross_build(&repo, &target, p, CrossArtifact::Library)?)?));
    }

    let out = target.join("fmu");
    let refs: Vec<(Platform, &[u8])> = binaries.iter().map(|(p, b)| (*p, b.as_slice())).collect();
    for version in [FmiVersion::Fmi2, FmiVersion::Fmi3] {
        for m in MODELS {
            let entries = stage_version(m, &repo, version, &refs)?;
            let bytes = zip_bytes(&entries)?;
            let path = fmu_dir(&out, version).join(format!("{}.fmu", m.name()));
            write_atomically(&path, &bytes)?;
            eprintln!("fmu-build: wrote {} ({} bytes)", path.display(), bytes.len());
        }
    }
    let header = out.join("include").join("fmi2_exports.h");
    write_atomically(&header, c_header(&repo)?.as_bytes())?;
    eprintln!("fmu-build: wrote {}", header.display());
    Ok(())
}

fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
}

fn main() {
    if let Err(e) = run() {
        eprintln!("fmu-build: error: {e}");
        std::process::exit(1);
    }
}
