//! The exports and imports of each platform's binary (docs/platforms.md, "Linking and exports"):
//! `nm -D` / `objdump -p` of the three builds of the library.

use std::process::Command;

use fmu_build::Platform;

use super::{binary, run};

/// Only the 34 fmi2* and 75 fmi3* functions are exported from each binary, and the binaries need nothing that
/// the platform does not have: on Windows only system DLLs (no libgcc, libwinpthread, libstdc++).
pub fn exports_and_imports_per_platform() {
    for p in Platform::ALL {
        let bin = binary(p, "FreeFloatingServicer");
        let (exports, needed) = match p {
            Platform::Win64 => {
                let out = run(Command::new("x86_64-w64-mingw32-objdump").arg("-p").arg(&bin));
                assert!(out.status.success());
                let text = String::from_utf8_lossy(&out.stdout).to_string();
                (pe_exports(&text), pe_imports(&text))
            }
            _ => {
                let nm = if p == Platform::LinuxAarch64 { "aarch64-linux-gnu-nm" } else { "nm" };
                let out = run(Command::new(nm).args(["-D", "--defined-only"]).arg(&bin));
                assert!(out.status.success());
                let exports = String::from_utf8_lossy(&out.stdout)
                    .lines()
                    .filter_map(|l| l.split_whitespace().nth(2).map(str::to_string))
                    .collect::<Vec<_>>();
                let od = if p == Platform::LinuxAarch64 { "aarch64-linux-gnu-objdump" } else { "objdump" };
                let out = run(Command::new(od).arg("-p").arg(&bin));
                let needed = String::from_utf8_lossy(&out.stdout)
                    .lines()
                    .filter_map(|l| l.trim().strip_prefix("NEEDED").map(|n| n.trim().to_string()))
                    .collect::<Vec<_>>();
                (exports, needed)
            }
        };
        println!("{}: {} exports {:?}; needs {:?}", p.cli_name(), exports.len(), exports, needed);
        let foreign: Vec<&String> =
            exports.iter().filter(|s| !s.starts_with("fmi2") && !s.starts_with("fmi3")).collect();
        assert!(foreign.is_empty(), "{}: exports other than fmi2*, fmi3*: {foreign:?}", p.cli_name());
        assert_eq!(exports.len(), 34 + 75, "{}: {exports:?}", p.cli_name());
        match p {
            Platform::Win64 => {
                let system = [
                    "kernel32.dll",
                    "ntdll.dll",
                    "advapi32.dll",
                    "msvcrt.dll",
                    "ws2_32.dll",
                    "userenv.dll",
                    "bcrypt.dll",
                ];
                let other: Vec<&String> =
                    needed.iter().filter(|d| !system.contains(&d.to_ascii_lowercase().as_str())).collect();
                assert!(other.is_empty(), "win64 needs DLLs that Windows does not ship: {other:?} (of {needed:?})");
                assert!(!needed.iter().any(|d| d.eq_ignore_ascii_case("bcryptprimitives.dll")), "{needed:?}");
            }
            _ => {
                let allowed = [
                    "libc.so.6",
                    "libm.so.6",
                    "libgcc_s.so.1",
                    "ld-linux-aarch64.so.1",
                    "ld-linux-x86-64.so.2",
                    "libdl.so.2",
                    "libpthread.so.0",
                ];
                let other: Vec<&String> = needed.iter().filter(|d| !allowed.contains(&d.as_str())).collect();
                assert!(other.is_empty(), "{} needs {other:?}", p.cli_name());
            }
        }
    }
}

/// `[Ordinal/Name Pointer] Table` of objdump -p: the exported names.
fn pe_exports(objdump: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut inside = false;
    for l in objdump.lines() {
        if l.contains("[Ordinal/Name Pointer] Table") {
            inside = true;
            continue;
        }
        if inside {
            match l.trim().rsplit_once(' ') {
                Some((idx, name)) if idx.trim_start().starts_with('[') => out.push(name.to_string()),
                _ => break,
            }
        }
    }
    out
}

fn pe_imports(objdump: &str) -> Vec<String> {
    objdump.lines().filter_map(|l| l.trim().strip_prefix("DLL Name:").map(|n| n.trim().to_string())).collect()
}
