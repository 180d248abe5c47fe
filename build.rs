//! Export only the FMI functions from the shared library (a dependency's C helper symbols stay
//! local), with a linker version script.
fn main() {
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR"));
    let target_os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    if target_os == "linux" {
        let script = out.join("fmi2_exports.map");
        std::fs::write(&script, "{\n  global: fmi2*;\n  local: *;\n};\n").expect("write version script");
        println!("cargo:rustc-cdylib-link-arg=-Wl,--version-script={}", script.display());
    }
    println!("cargo:rerun-if-changed=build.rs");
}
