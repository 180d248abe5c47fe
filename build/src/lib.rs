//! Packaging of the FMUs: one `.fmu` (a zip) per model of `free_floating_servicer::models::MODELS`
//! and FMI version, all holding the same shared library (it exports the fmi2* and the fmi3*
//! functions): the FMI 2.0 FMU under `binaries/linux64/<modelIdentifier>.so`, the FMI 3.0 one
//! (`target/fmu/fmi3/`) under `binaries/x86_64-linux/`, and with `--platforms` the win64 DLL and
//! the linux-aarch64 library beside it ([`Platform`], docs/platforms.md, docs/interface.md
//! "FMI 3.0").
//!
//! Reproducible: entries sorted by name, a fixed timestamp (1980-01-01 00:00), fixed
//! permissions and compression level, no extra fields. The same inputs give the same bytes.

use std::io::{Cursor, Write};
use std::path::{Path, PathBuf};
use std::process::Command;

use free_floating_servicer::fmu::variables::FmiVersion;
use free_floating_servicer::fmu::ModelEntry;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

pub mod arm;
pub mod closed_loop;
pub mod interface;
pub mod meshes;
pub mod posture;
pub mod rules;
pub mod values;

/// The release shared library of the crate, built now (a no-op when it is fresh): its path.
pub fn release_library() -> Result<PathBuf, String> {
    let status = Command::new(env!("CARGO"))
        .args(["build", "--release", "--lib", "-p", "free-floating-servicer"])
        .current_dir(repo())
        .status()
        .map_err(|e| format!("run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build --release --lib failed: {status}"));
    }
    let lib = target_dir().join("release/libfree_floating_servicer.so");
    if !lib.is_file() {
        return Err(format!("{}: not built", lib.display()));
    }
    Ok(lib)
}

/// Runs `program args` under valgrind memcheck (full leak check, a definite leak an error) and
/// returns its standard output; an error with valgrind's report if it found an error or a
/// definite leak (the C ABI and unload tests).
pub fn memcheck(program: &Path, args: &[String]) -> Result<String, String> {
    let run = Command::new("valgrind")
        .args([
            "--tool=memcheck",
            "--leak-check=full",
            "--errors-for-leak-kinds=definite",
            "--error-exitcode=1",
            "--quiet",
        ])
        .arg(program)
        .args(args)
        .output()
        .map_err(|e| format!("valgrind could not run (scripts/setup.sh installs it): {e}"))?;
    let report = String::from_utf8_lossy(&run.stderr);
    if !run.status.success() || report.contains("definitely lost") {
        return Err(format!("valgrind reported errors or definite leaks:\n{report}"));
    }
    Ok(String::from_utf8_lossy(&run.stdout).into_owned())
}

/// The repository: the folder above this crate's `build/`.
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("build/ has a parent").to_path_buf()
}

/// Cargo's target folder for the builds run from the repository: `CARGO_TARGET_DIR` (a relative
/// one from the repository), or `target/`.
pub fn target_dir() -> PathBuf {
    let repo = repo();
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) if Path::new(&d).is_absolute() => PathBuf::from(d),
        Some(d) => repo.join(d),
        None => repo.join("target"),
    }
}

/// One file of an FMU: its path inside the zip, its bytes, whether it is executable.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Entry {
    pub path: String,
    pub bytes: Vec<u8>,
    pub executable: bool,
}

/// The platform folder of `binaries/` for the default build.
pub const PLATFORM: &str = "linux64";

/// A platform the FMU can carry a binary for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Platform {
    /// x86_64 Linux, built by the default (rustup) toolchain.
    Linux64,
    /// x86_64 Windows, cross-built with Debian's rustc-web and mingw-w64.
    Win64,
    /// aarch64 Linux, cross-built with Debian's rustc-web and gcc-aarch64-linux-gnu.
    LinuxAarch64,
}

impl Platform {
    pub const ALL: [Platform; 3] = [Platform::Linux64, Platform::Win64, Platform::LinuxAarch64];

    /// The name on the command line (`--platforms linux64,win64,linux-aarch64`).
    pub fn cli_name(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
            Platform::LinuxAarch64 => "linux-aarch64",
        }
    }

    /// The folder under `binaries/`: the FMI 2.0 names `linux64` and `win64`; FMI 2.0 names no
    /// aarch64 platform, so that one is the FMI 3.0 platform tuple `aarch64-linux`, which FMI 2.0.4
    /// importers accept (docs/platforms.md says which importer looks where).
    pub fn folder(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
            Platform::LinuxAarch64 => "aarch64-linux",
        }
    }

    /// The folder under `binaries/` of an FMI 3.0 FMU: the platform tuples of FMI 3.0 §2.5.1.1.
    pub fn folder3(self) -> &'static str {
        match self {
            Platform::Linux64 => "x86_64-linux",
            Platform::Win64 => "x86_64-windows",
            Platform::LinuxAarch64 => "aarch64-linux",
        }
    }

    /// The folder of `version`.
    pub fn folder_of(self, version: FmiVersion) -> &'static str {
        match version {
            FmiVersion::Fmi2 => self.folder(),
            FmiVersion::Fmi3 => self.folder3(),
        }
    }

    /// The file name ending of the shared library.
    pub fn extension(self) -> &'static str {
        match self {
            Platform::Win64 => "dll",
            Platform::Linux64 | Platform::LinuxAarch64 => "so",
        }
    }

    /// The Rust target the binary is built for. win64 is `x86_64-win7-windows-gnu`: its std draws
    /// random numbers through advapi32's RtlGenRandom, which every Windows since 7 and stock Wine
    /// have, where `x86_64-pc-windows-gnu`'s std imports `ProcessPrng` from bcryptprimitives.dll
    /// (Windows 10 and later; Wine 8.0 cannot load the DLL). So the DLL that is shipped is the one
    /// tested here.
    pub fn rust_target(self) -> &'static str {
        match self {
            Platform::Linux64 => "x86_64-unknown-linux-gnu",
            Platform::Win64 => "x86_64-win7-windows-gnu",
            Platform::LinuxAarch64 => "aarch64-unknown-linux-gnu",
        }
    }

    /// The file cargo writes for the cdylib of this crate on this platform.
    pub fn built_file_name(self) -> &'static str {
        match self {
            Platform::Win64 => "free_floating_servicer.dll",
            Platform::Linux64 | Platform::LinuxAarch64 => "libfree_floating_servicer.so",
        }
    }

    /// `binaries/<folder>/<modelIdentifier>.<ext>`
    pub fn binary_path(self, model_identifier: &str) -> String {
        self.binary_path_of(FmiVersion::Fmi2, model_identifier)
    }

    /// `binaries/<folder of version>/<modelIdentifier>.<ext>`
    pub fn binary_path_of(self, version: FmiVersion, model_identifier: &str) -> String {
        format!("binaries/{}/{model_identifier}.{}", self.folder_of(version), self.extension())
    }
}

/// What [`cross_build`] builds of the main crate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CrossArtifact<'a> {
    /// The FMU's shared library.
    Library,
    /// Program `bin` of workspace package `package` (the corpus replay: `fuzz-replay`,
    /// `fuzz_replay`), which depends on the library as built for the FMU.
    Program { package: &'a str, bin: &'a str },
}

/// `artifact` cross-built for `platform` with Debian's cargo and rustc-web (1.96, /usr/bin) into
/// `<target>/cross/` (the rustup toolchain stays the one of every other build); returns the path
/// of the built file.
pub fn cross_build(repo: &Path, target: &Path, platform: Platform, artifact: CrossArtifact) -> Result<PathBuf, String> {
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
        .args(["build", "--release", "--target", triple]);
    let file = match artifact {
        CrossArtifact::Library => {
            cmd.args(["-p", "free-floating-servicer", "--lib"]);
            platform.built_file_name().to_string()
        }
        CrossArtifact::Program { package, bin } => {
            cmd.args(["-p", package, "--bin", bin]);
            match platform {
                Platform::Win64 => format!("{bin}.exe"),
                Platform::Linux64 | Platform::LinuxAarch64 => bin.to_string(),
            }
        }
    };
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
    eprintln!(
        "fmu-build: /usr/bin/cargo build --release {artifact:?} --target {triple} (into {})",
        cross_dir.display()
    );
    let status =
        cmd.status().map_err(|e| format!("running /usr/bin/cargo (scripts/setup-platforms.sh installs it): {e}"))?;
    if !status.success() {
        return Err(format!("cross build for {} ({triple}) failed: {status}", platform.cli_name()));
    }
    Ok(cross_dir.join(triple).join("release").join(file))
}

/// `linux64,win64,linux-aarch64` → the platforms, sorted, each once. linux64 must be among them
/// (the FMU's tests and the main job run it).
pub fn parse_platforms(list: &str) -> Result<Vec<Platform>, String> {
    let mut out = Vec::new();
    for name in list.split(',').map(str::trim).filter(|n| !n.is_empty()) {
        let p = Platform::ALL.into_iter().find(|p| p.cli_name() == name || p.folder() == name).ok_or_else(|| {
            format!(
                "unknown platform {name:?}; expected a comma-separated list of {}",
                Platform::ALL.map(Platform::cli_name).join(", ")
            )
        })?;
        if !out.contains(&p) {
            out.push(p);
        }
    }
    if !out.contains(&Platform::Linux64) {
        return Err(format!("--platforms {list:?} must include linux64"));
    }
    out.sort();
    Ok(out)
}

/// Everything that goes into the .fmu of `model`: modelDescription.xml (the checked-in file,
/// which must equal what the table generates), the linux64 binary, and the model's resources.
pub fn stage(model: &ModelEntry, repo: &Path, shared_library: &[u8]) -> Result<Vec<Entry>, String> {
    stage_platforms(model, repo, &[(Platform::Linux64, shared_library)])
}

/// As [`stage`], with one binary per platform.
pub fn stage_platforms(model: &ModelEntry, repo: &Path, binaries: &[(Platform, &[u8])]) -> Result<Vec<Entry>, String> {
    stage_version(model, repo, FmiVersion::Fmi2, binaries)
}

/// The modelDescription.xml of `model` for `version` (generated from its table), and where its
/// checked-in copy lives.
pub fn model_description_of(model: &ModelEntry, version: FmiVersion) -> (String, String) {
    match version {
        FmiVersion::Fmi2 => ((model.meta)().model_description.clone(), model.model_description_path.to_string()),
        FmiVersion::Fmi3 => ((model.fmi3)().model_description.clone(), model.fmi3_model_description_path()),
    }
}

/// As [`stage_platforms`], for the FMU of FMI `version`.
pub fn stage_version(
    model: &ModelEntry,
    repo: &Path,
    version: FmiVersion,
    binaries: &[(Platform, &[u8])],
) -> Result<Vec<Entry>, String> {
    let meta = (model.meta)();
    let id = meta.info.name;
    let (generated, path) = model_description_of(model, version);
    let md_path = repo.join(path);
    let md = std::fs::read_to_string(&md_path).map_err(|e| format!("{}: {e}", md_path.display()))?;
    if md != generated {
        return Err(format!(
            "{} differs from what the variable table of {id} generates; run `cargo run --release -p fmu-build -- --regenerate`",
            md_path.display()
        ));
    }
    let mut entries = vec![Entry { path: "modelDescription.xml".into(), bytes: md.into_bytes(), executable: false }];
    for (platform, bytes) in binaries {
        entries.push(Entry { path: platform.binary_path_of(version, id), bytes: bytes.to_vec(), executable: true });
    }
    for r in model.resources {
        let p = repo.join("resources").join(r);
        let bytes = std::fs::read(&p).map_err(|e| format!("resource of {id}: {}: {e}", p.display()))?;
        entries.push(Entry { path: format!("resources/{r}"), bytes, executable: false });
    }
    Ok(entries)
}

/// Everything that goes into the .fmu of an arm's servicer (`fmu-build --urdf`, docs/arms.md):
/// the modelDescription.xml its table generates (there is no checked-in copy), the binaries,
/// and the URDF the library embeds, under the name the `urdf` parameter starts with.
pub fn stage_arm(model: &ModelEntry, binaries: &[(Platform, &[u8])]) -> Vec<Entry> {
    stage_arm_version(model, FmiVersion::Fmi2, binaries)
}

/// As [`stage_arm`], for the FMU of FMI `version`.
pub fn stage_arm_version(model: &ModelEntry, version: FmiVersion, binaries: &[(Platform, &[u8])]) -> Vec<Entry> {
    let meta = (model.meta)();
    let arm = &free_floating_servicer::robot::arm::ARM;
    let (md, _) = model_description_of(model, version);
    let mut entries = vec![Entry { path: "modelDescription.xml".into(), bytes: md.into_bytes(), executable: false }];
    for (platform, bytes) in binaries {
        entries.push(Entry {
            path: platform.binary_path_of(version, meta.info.name),
            bytes: bytes.to_vec(),
            executable: true,
        });
    }
    entries.push(Entry {
        path: format!("resources/{}", arm.urdf_file),
        bytes: arm.urdf.as_bytes().to_vec(),
        executable: false,
    });
    // What the build read the URDF with, for the closed-loop check on demand (`ffs.arms`).
    entries.push(Entry {
        path: "resources/arm.json".into(),
        bytes: format!("{{\"urdf\": {:?}, \"end_effector\": {:?}}}\n", arm.urdf_file, arm.end_effector).into_bytes(),
        executable: false,
    });
    entries
}

/// A reproducible zip of `entries` (with the directory entries they imply).
pub fn zip_bytes(entries: &[Entry]) -> Result<Vec<u8>, String> {
    let mut files: Vec<&Entry> = entries.iter().collect();
    files.sort_by(|a, b| a.path.cmp(&b.path));
    if let Some(w) = files.windows(2).find(|w| w[0].path == w[1].path) {
        return Err(format!("two entries named {}", w[0].path));
    }
    let mut dirs: Vec<String> = Vec::new();
    for f in &files {
        let mut acc = String::new();
        let parts: Vec<&str> = f.path.split('/').collect();
        for p in &parts[..parts.len() - 1] {
            acc.push_str(p);
            acc.push('/');
            if !dirs.contains(&acc) {
                dirs.push(acc.clone());
            }
        }
    }
    dirs.sort();
    let base = SimpleFileOptions::default()
        .last_modified_time(DateTime::DEFAULT)
        .compression_method(CompressionMethod::Deflated)
        .compression_level(Some(6));
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    let e = |e: zip::result::ZipError| e.to_string();
    for d in &dirs {
        zip.add_directory(d.as_str(), base.unix_permissions(0o755)).map_err(e)?;
    }
    for f in files {
        let mode = if f.executable { 0o755 } else { 0o644 };
        zip.start_file(f.path.as_str(), base.unix_permissions(mode)).map_err(e)?;
        zip.write_all(&f.bytes).map_err(|e| e.to_string())?;
    }
    Ok(zip.finish().map_err(e)?.into_inner())
}

/// Write `bytes` to `path` through a temporary file, so a reader never sees half a file.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), String> {
    let dir = path.parent().ok_or_else(|| format!("{} has no parent", path.display()))?;
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let tmp: PathBuf = path.with_extension("tmp");
    std::fs::write(&tmp, bytes).map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| format!("{}: {e}", path.display()))
}

/// A C header declaring the exported functions (cbindgen of `src/fmi2/exports.rs`). It uses
/// the official FMI 2.0 type names, so it compiles only together with `fmi2FunctionTypes.h`.
pub fn c_header(repo: &Path) -> Result<String, String> {
    let mut config = cbindgen::Config {
        language: cbindgen::Language::C,
        include_guard: Some("FREE_FLOATING_SERVICER_FMI2_EXPORTS_H".into()),
        header: Some(
            "/* Generated by fmu-build with cbindgen from src/fmi2/exports.rs. Do not edit.\n   \
             Include fmi2Functions.h (or fmi2FunctionTypes.h) first. */"
                .into(),
        ),
        includes: vec!["fmi2FunctionTypes.h".into()],
        no_includes: true,
        usize_is_size_t: true,
        cpp_compat: true,
        ..Default::default()
    };
    config.sys_includes = vec!["stddef.h".into()];
    let bindings = cbindgen::Builder::new()
        .with_config(config)
        .with_src(repo.join("src/fmi2/exports.rs"))
        .generate()
        .map_err(|e| format!("cbindgen: {e}"))?;
    let mut out = Vec::new();
    bindings.write(&mut out);
    String::from_utf8(out).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Vec<Entry> {
        vec![
            Entry { path: "resources/b.txt".into(), bytes: b"bbb".to_vec(), executable: false },
            Entry { path: "modelDescription.xml".into(), bytes: b"<x/>".to_vec(), executable: false },
            Entry { path: "binaries/linux64/M.so".into(), bytes: vec![7; 5000], executable: true },
        ]
    }

    #[test]
    fn zips_are_reproducible_and_sorted() {
        let a = zip_bytes(&sample()).unwrap();
        let mut rev = sample();
        rev.reverse();
        let b = zip_bytes(&rev).unwrap();
        assert_eq!(a, b, "same entries in another order must give the same bytes");
        let mut changed = sample();
        changed[0].bytes.push(b'!');
        assert_ne!(zip_bytes(&changed).unwrap(), a, "different content must give different bytes");
        let mut z = zip::ZipArchive::new(Cursor::new(a)).unwrap();
        let names: Vec<String> = (0..z.len()).map(|i| z.by_index(i).unwrap().name().unwrap().to_string()).collect();
        assert_eq!(
            names,
            [
                "binaries/",
                "binaries/linux64/",
                "resources/",
                "binaries/linux64/M.so",
                "modelDescription.xml",
                "resources/b.txt"
            ]
        );
        let f = z.by_name("binaries/linux64/M.so").unwrap();
        assert_eq!(f.unix_mode().map(|m| m & 0o777), Some(0o755));
        assert_eq!(f.last_modified(), Some(DateTime::DEFAULT));
    }

    #[test]
    fn duplicate_entries_are_rejected() {
        let mut s = sample();
        s.push(s[0].clone());
        assert!(zip_bytes(&s).unwrap_err().contains("two entries named resources/b.txt"));
    }

    #[test]
    fn staging_checks_the_checked_in_model_description() {
        let repo = &repo();
        for m in free_floating_servicer::models::MODELS {
            let entries = stage(m, repo, b"ELF").unwrap();
            let id = m.name();
            assert!(entries.iter().any(|e| e.path == format!("binaries/linux64/{id}.so") && e.executable));
            assert!(entries.iter().any(|e| e.path == "modelDescription.xml"));
        }
        // a model whose checked-in file is missing is an error naming the path
        let tmp = std::env::temp_dir().join("fmu-build-empty-repo");
        std::fs::create_dir_all(&tmp).unwrap();
        let e = stage(&free_floating_servicer::models::MODELS[0], &tmp, b"").unwrap_err();
        assert!(e.contains("modelDescription.xml"), "{e}");
    }

    #[test]
    fn platforms_parse_and_name_their_folders() {
        assert_eq!(parse_platforms("linux64"), Ok(vec![Platform::Linux64]));
        assert_eq!(parse_platforms("linux-aarch64, win64,linux64,win64"), Ok(Platform::ALL.to_vec()));
        assert_eq!(parse_platforms("aarch64-linux,linux64"), Ok(vec![Platform::Linux64, Platform::LinuxAarch64]));
        assert!(parse_platforms("win64").unwrap_err().contains("must include linux64"));
        assert!(parse_platforms("linux64,darwin64").unwrap_err().contains("unknown platform \"darwin64\""));
        let paths: Vec<String> = Platform::ALL.iter().map(|p| p.binary_path("M")).collect();
        assert_eq!(paths, ["binaries/linux64/M.so", "binaries/win64/M.dll", "binaries/aarch64-linux/M.so"]);
        let repo = &repo();
        let m = &free_floating_servicer::models::MODELS[0];
        let bins: Vec<(Platform, &[u8])> = Platform::ALL.iter().map(|&p| (p, &b"bin"[..])).collect();
        let entries = stage_platforms(m, repo, &bins).unwrap();
        let one = stage(m, repo, b"bin").unwrap();
        // the same modelDescription.xml and resources, two more binaries
        assert_eq!(entries.len(), one.len() + 2);
        assert_eq!(entries[0], one[0]);
        for p in Platform::ALL {
            assert!(entries.iter().any(|e| e.path == p.binary_path(m.name()) && e.executable), "{p:?}");
        }
    }

    #[test]
    fn fmi3_fmus_carry_their_own_description_and_folders() {
        let repo = &repo();
        for m in free_floating_servicer::models::MODELS {
            let bins: Vec<(Platform, &[u8])> = Platform::ALL.iter().map(|&p| (p, &b"bin"[..])).collect();
            let e3 = stage_version(m, repo, FmiVersion::Fmi3, &bins).unwrap();
            let e2 = stage_version(m, repo, FmiVersion::Fmi2, &bins).unwrap();
            let md3 = String::from_utf8(e3[0].bytes.clone()).unwrap();
            assert!(md3.contains("fmiVersion=\"3.0\"") && md3.contains("instantiationToken="), "{}", m.name());
            assert_ne!(e3[0], e2[0]);
            let paths: Vec<&str> = e3.iter().filter(|e| e.executable).map(|e| e.path.as_str()).collect();
            let id = m.name();
            assert_eq!(
                paths,
                [
                    format!("binaries/x86_64-linux/{id}.so"),
                    format!("binaries/x86_64-windows/{id}.dll"),
                    format!("binaries/aarch64-linux/{id}.so")
                ]
            );
            // the same resources in both
            let res = |e: &[Entry]| e.iter().filter(|e| e.path.starts_with("resources/")).cloned().collect::<Vec<_>>();
            assert_eq!(res(&e3), res(&e2));
        }
    }

    #[test]
    fn header_declares_every_export() {
        let repo = &repo();
        let h = c_header(repo).unwrap();
        for f in ["fmi2Instantiate", "fmi2DoStep", "fmi2GetReal", "fmi2SerializeFMUstate", "fmi2GetStringStatus"] {
            assert!(h.contains(&format!("{f}(")), "{f} missing from the header");
        }
        assert!(h.contains("fmi2Status fmi2DoStep(fmi2Component c"), "{h}");
    }
}
