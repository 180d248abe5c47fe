//! `cargo run --release -p fmu-build [-- --regenerate]`
//!
//! Builds the release shared library (`cargo build --release --lib` of the root package) and
//! writes, for every model of `free_floating_servicer::models::MODELS`,
//! `target/fmu/<modelIdentifier>.fmu`, plus `target/fmu/include/fmi2_exports.h` (cbindgen).
//! `--regenerate` first rewrites the checked-in modelDescription.xml files and
//! `docs/interface.md` from the tables.

use std::path::{Path, PathBuf};
use std::process::Command;

use fmu_build::{c_header, interface, stage, write_atomically, zip_bytes};
use free_floating_servicer::models::MODELS;

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("build/ has a parent").to_path_buf()
}

fn target_dir(repo: &Path) -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) => {
            let d = PathBuf::from(d);
            if d.is_absolute() {
                d
            } else {
                repo.join(d)
            }
        }
        None => repo.join("target"),
    }
}

fn run() -> Result<(), String> {
    let repo = repo_root();
    let args: Vec<String> = std::env::args().skip(1).collect();
    for a in &args {
        if a != "--regenerate" {
            return Err(format!("unknown argument {a:?}; expected none or --regenerate"));
        }
    }
    if args.iter().any(|a| a == "--regenerate") {
        for m in MODELS {
            let p = repo.join(m.model_description_path);
            write_atomically(&p, (m.meta)().model_description.as_bytes())?;
            eprintln!("fmu-build: wrote {}", p.display());
        }
        let p = repo.join(interface::INTERFACE_DOC);
        write_atomically(&p, interface::markdown(MODELS).as_bytes())?;
        eprintln!("fmu-build: wrote {}", p.display());
    }

    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    eprintln!("fmu-build: cargo build --release --lib -p free-floating-servicer");
    let status = Command::new(&cargo)
        .args(["build", "--release", "--lib", "-p", "free-floating-servicer"])
        .current_dir(&repo)
        .status()
        .map_err(|e| format!("running {cargo}: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build of the shared library failed: {status}"));
    }
    let target = target_dir(&repo);
    let so_path = target.join("release").join("libfree_floating_servicer.so");
    let so = std::fs::read(&so_path).map_err(|e| format!("{}: {e}", so_path.display()))?;

    let out = target.join("fmu");
    for m in MODELS {
        let entries = stage(m, &repo, &so)?;
        let bytes = zip_bytes(&entries)?;
        let path = out.join(format!("{}.fmu", m.name()));
        write_atomically(&path, &bytes)?;
        eprintln!("fmu-build: wrote {} ({} bytes)", path.display(), bytes.len());
    }
    let header = out.join("include").join("fmi2_exports.h");
    write_atomically(&header, c_header(&repo)?.as_bytes())?;
    eprintln!("fmu-build: wrote {}", header.display());
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("fmu-build: error: {e}");
        std::process::exit(1);
    }
}
