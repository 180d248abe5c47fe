//! Exports only the FMI 2.0 functions from the cdylib (the FMU binary): see `exports.map`.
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
    let map = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("exports.map");
    println!("cargo:rerun-if-changed={}", map.display());
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-cdylib-link-arg=-fuse-ld=lld");
        println!("cargo:rustc-cdylib-link-arg=-Wl,--version-script={}", map.display());
    }
}
