//! Two jobs: the arm this build is for, and the exports of the cdylib.
//!
//! **The arm** (`src/robot/arm.rs`, docs/arms.md): the environment variable `FFS_ARM` names an
//! arm file written by `fmu-build --urdf`; without it, `src/robot/shipped_arm.rs`. It is copied
//! to `$OUT_DIR/arm.rs`, which `src/robot/arm.rs` includes.
//!
//! **The exports**: only the FMI 2.0 and FMI 3.0 functions, see `exports.map`.
//!
//! On Linux (linux64 and linux-aarch64) the map is a second version script beside the one that
//! rustc writes. Both are anonymous version nodes, which GNU ld and gold refuse ("anonymous
//! version tag cannot be combined with other version tags"); lld merges them. So the link is
//! always done by lld: rustup's rustc for x86_64 Linux already links with its bundled rust-lld
//! (`-fuse-ld=lld` finds its `gcc-ld/ld.lld` first), any other rustc (Debian's for the cross
//! builds) or cross gcc finds the system `ld.lld` (Debian package lld). The set-up is therefore
//! the same whichever rustc builds the library. Windows (win64) filters its exports in the
//! linker wrapper `build/win64-linker.sh`, see docs/platforms.md.

fn main() {
    println!("cargo:rerun-if-env-changed=FFS_ARM");
    let manifest = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let arm = match std::env::var_os("FFS_ARM") {
        Some(path) => std::path::PathBuf::from(path),
        None => manifest.join("src/robot/shipped_arm.rs"),
    };
    println!("cargo:rerun-if-changed={}", arm.display());
    let out = std::path::PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR")).join("arm.rs");
    if let Err(e) = std::fs::copy(&arm, &out) {
        panic!("the arm file {} (FFS_ARM) cannot be read: {e}", arm.display());
    }

    let map = manifest.join("exports.map");
    println!("cargo:rerun-if-changed={}", map.display());
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-cdylib-link-arg=-fuse-ld=lld");
        println!("cargo:rustc-cdylib-link-arg=-Wl,--version-script={}", map.display());
    }
}
