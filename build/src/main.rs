//! `cargo run --release -p fmu-build [-- [--regenerate] [--platforms linux64,win64,linux-aarch64]]`
//!
//! Builds the release shared library (`cargo build --release --lib` of the root package) and
//! writes, for every model of `free_floating_servicer::models::MODELS`,
//! `target/fmu/<modelIdentifier>.fmu`, plus `target/fmu/include/fmi2_exports.h` (cbindgen).
//! `--regenerate` first rewrites the checked-in modelDescription.xml files and
//! `docs/interface.md` from the tables.
//! `--platforms` (default `linux64`) adds the cross-built binaries: it runs
//! `scripts/setup-platforms.sh` (Debian packages), then Debian's cargo/rustc-web for each foreign
//! target into `target/cross/` (docs/platforms.md).

use std::path::Path;
use std::process::Command;

use fmu_build::{
    c_header, interface, parse_platforms, repo, stage_platforms, target_dir, write_atomically, zip_bytes, Platform,
};
use free_floating_servicer::models::MODELS;

fn run() -> Result<(), String> {
    let repo = repo();
    let args: Vec<String> = std::env::args().skip(1).collect();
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
    let target = target_dir();
    let so_path = target.join("release").join("libfree_floating_servicer.so");
    let so = std::fs::read(&so_path).map_err(|e| format!("{}: {e}", so_path.display()))?;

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
        binaries.push((p, cross_build(&repo, &target, p)?));
    }

    let out = target.join("fmu");
    let refs: Vec<(Platform, &[u8])> = binaries.iter().map(|(p, b)| (*p, b.as_slice())).collect();
    for m in MODELS {
        let entries = stage_platforms(m, &repo, &refs)?;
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

/// The cross-built library of `platform`, with Debian's cargo and rustc-web (1.96, /usr/bin) into
/// `<target>/cross/`: the rustup toolchain stays the one of every other build.
fn cross_build(repo: &Path, target: &Path, platform: Platform) -> Result<Vec<u8>, String> {
    let triple = platform.rust_target();
    let env_triple = triple.replace('-', "_");
    let upper = env_triple.to_uppercase();
    let cross_dir = target.join("cross");
    let mut cmd = Command::new("/usr/bin/cargo");
    cmd.current_dir(repo)
        .env_remove("RUSTUP_TOOLCHAIN")
        .env_remove("CARGO")
        .env("RUSTC", "/usr/bin/rustc")
        .env("RUSTDOC", "/usr/bin/rustdoc")
        .env("CARGO_TARGET_DIR", &cross_dir)
        .args(["build", "--release", "--lib", "-p", "free-floating-servicer", "--target", triple]);
    match platform {
        Platform::Linux64 => return Err("linux64 is built by the default toolchain".into()),
        Platform::LinuxAarch64 => {
            // (the cc crate picks aarch64-linux-gnu-gcc for fmi-sys' C part by itself)
            cmd.env(format!("CARGO_TARGET_{upper}_LINKER"), repo.join("build/linkers/aarch64-linux-gnu.sh"))
                .env(format!("BINDGEN_EXTRA_CLANG_ARGS_{env_triple}"), "--sysroot=/usr/aarch64-linux-gnu");
        }
        Platform::Win64 => {
            // clang (bindgen) does not find GCC's intrinsics headers (mm_malloc.h) for MinGW by
            // itself: hand it the ones of the mingw-w64 gcc that compiles the C part.
            let gcc_include = Command::new("x86_64-w64-mingw32-gcc")
                .arg("-print-file-name=include")
                .output()
                .map_err(|e| format!("x86_64-w64-mingw32-gcc: {e}"))?;
            let gcc_include = String::from_utf8_lossy(&gcc_include.stdout).trim().to_string();
            // No rust-std for this target in Debian: build std from rust-web-src (-Zbuild-std, which
            // needs RUSTC_BOOTSTRAP on a release rustc). crt-static links libgcc and winpthread in.
            cmd.env("RUSTC_BOOTSTRAP", "1")
                .env(format!("CARGO_TARGET_{upper}_LINKER"), repo.join("build/linkers/x86_64-w64-mingw32.sh"))
                .env(format!("CARGO_TARGET_{upper}_RUSTFLAGS"), "-C target-feature=+crt-static")
                .env(format!("CC_{env_triple}"), "x86_64-w64-mingw32-gcc")
                .env(format!("AR_{env_triple}"), "x86_64-w64-mingw32-ar")
                .env(
                    format!("BINDGEN_EXTRA_CLANG_ARGS_{env_triple}"),
                    format!("--target=x86_64-w64-mingw32 -isystem {gcc_include}"),
                )
                .arg("-Zbuild-std=std,panic_abort");
        }
    }
    eprintln!("fmu-build: /usr/bin/cargo build --release --lib --target {triple} (into {})", cross_dir.display());
    let status =
        cmd.status().map_err(|e| format!("running /usr/bin/cargo (scripts/setup-platforms.sh installs it): {e}"))?;
    if !status.success() {
        return Err(format!("cross build for {} ({triple}) failed: {status}", platform.cli_name()));
    }
    let p = cross_dir.join(triple).join("release").join(platform.built_file_name());
    std::fs::read(&p).map_err(|e| format!("{}: {e}", p.display()))
}

fn main() {
    if let Err(e) = run() {
        eprintln!("fmu-build: error: {e}");
        std::process::exit(1);
    }
}
