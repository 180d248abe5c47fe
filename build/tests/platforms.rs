//! The three-platform FMU (docs/platforms.md): its foreign binaries run here, linux-aarch64 under
//! QEMU user mode and win64 under Wine, through the C harness of the ABI check
//! (tests/c/abi_check.c with tests/c/platform_trace.h), compiled natively, with mingw-w64 and for
//! aarch64. Each platform's trace (every status, every output's bits, the serialized states) is
//! compared with linux64's. The FMI 3.0 FMUs get the same scenario through the fmi3* API
//! (platforms/fmi3.rs, tests/c/platform_trace3.c) and fmpy's validation. These tests build the
//! cross toolchain's binaries (minutes) and need the
//! packages of scripts/setup-platforms.sh, so they run only with `FFS_PLATFORMS=1`
//! (`FFS_PLATFORMS=1 bash scripts/test.sh`, or
//! `FFS_PLATFORMS=1 cargo test --release -p fmu-build --test platforms`); without it this
//! binary says so and checks nothing. Any failed check panics, so the run fails.

use std::collections::BTreeMap;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

use fmu_build::{c_header, cross_build, repo, target_dir, CrossArtifact, Platform};
use free_floating_servicer::fmu::variables::{Causality, Value, VarType};
use free_floating_servicer::models::MODELS;

#[path = "platforms/exports.rs"]
mod exports;
#[path = "platforms/fmi3.rs"]
mod fmi3;

const WINE: &str = "/usr/lib/wine/wine64";

/// Where everything of this test lives: the unpacked FMUs, the harness builds, Wine's prefix.
fn work() -> &'static PathBuf {
    static WORK: OnceLock<PathBuf> = OnceLock::new();
    WORK.get_or_init(|| {
        let status = Command::new(env!("CARGO_BIN_EXE_fmu-build"))
            .args(["--platforms", "linux64,win64,linux-aarch64"])
            .current_dir(repo())
            .status()
            .expect("run fmu-build");
        assert!(status.success(), "fmu-build --platforms linux64,win64,linux-aarch64 failed: {status}");
        // a folder name with a space: the resource URIs are percent-encoded on every platform
        let w = target_dir().join("platforms").join("unpacked fmus");
        let _ = std::fs::remove_dir_all(&w);
        for m in MODELS {
            let fmu = target_dir().join("fmu").join(format!("{}.fmu", m.name()));
            let mut z = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
            for i in 0..z.len() {
                let mut f = z.by_index(i).unwrap();
                let Some(name) = f.enclosed_name() else { panic!("bad entry in {}", fmu.display()) };
                let out = w.join(m.name()).join(name);
                if f.is_dir() {
                    std::fs::create_dir_all(&out).unwrap();
                } else {
                    std::fs::create_dir_all(out.parent().unwrap()).unwrap();
                    let mut b = Vec::new();
                    f.read_to_end(&mut b).unwrap();
                    std::fs::write(&out, b).unwrap();
                }
            }
        }
        let include = w.join("include");
        std::fs::create_dir_all(&include).unwrap();
        std::fs::write(include.join("fmi2_exports.h"), c_header(&repo()).unwrap()).unwrap();
        w
    })
}

fn binary(p: Platform, model: &str) -> PathBuf {
    work().join(model).join(p.binary_path(model))
}

/// Runs `cmd` to its end, or kills it after 20 minutes and fails: an emulator that hangs (QEMU
/// user mode spins forever on some programs) must not hang the test run.
fn run(cmd: &mut Command) -> Output {
    let child = cmd
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("{cmd:?}: {e}"));
    let pid = child.id();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || tx.send(child.wait_with_output()));
    match rx.recv_timeout(std::time::Duration::from_secs(20 * 60)) {
        Ok(out) => out.unwrap_or_else(|e| panic!("{cmd:?}: {e}")),
        Err(_) => {
            let _ = Command::new("kill").args(["-9", &pid.to_string()]).status();
            panic!("{cmd:?}: no result after 20 minutes (killed)")
        }
    }
}

/// The harness for `p`: compiled by gcc, x86_64-w64-mingw32-gcc or aarch64-linux-gnu-gcc from the
/// same source. -ffp-contract=off: the harness computes no floating point, but a compiler must not
/// fuse anything either (GCC fuses a*b+c into an FMA on aarch64 by default in GNU C mode).
fn harness(p: Platform) -> PathBuf {
    let c = repo().join("tests/c");
    let (cc, out, extra): (&str, PathBuf, &[&str]) = match p {
        Platform::Linux64 => ("gcc", work().join("abi_check_linux64"), &["-ldl", "-lm"]),
        Platform::LinuxAarch64 => ("aarch64-linux-gnu-gcc", work().join("abi_check_aarch64"), &["-ldl", "-lm"]),
        // -static: the harness itself needs no MinGW runtime DLL under Wine either
        Platform::Win64 => {
            ("x86_64-w64-mingw32-gcc", work().join("abi_check.exe"), &["-static", "-D__USE_MINGW_ANSI_STDIO=1"])
        }
    };
    if out.is_file() {
        return out;
    }
    let built = run(Command::new(cc)
        .args(["-std=gnu11", "-Wall", "-Wextra", "-Werror", "-O1", "-ffp-contract=off"])
        .arg("-I")
        .arg(c.join("fmi2"))
        .arg("-I")
        .arg(work().join("include"))
        .arg("-o")
        .arg(&out)
        .arg(c.join("abi_check.c"))
        .args(extra));
    assert!(built.status.success(), "{cc} failed:\n{}", String::from_utf8_lossy(&built.stderr));
    out
}

/// A command that runs `exe` on `p`: natively, under QEMU user mode, or under Wine.
fn runner(p: Platform, exe: &Path) -> Command {
    match p {
        Platform::Linux64 => Command::new(exe),
        Platform::LinuxAarch64 => {
            let mut c = Command::new("qemu-aarch64");
            c.args(["-L", "/usr/aarch64-linux-gnu"]).arg(exe);
            c
        }
        Platform::Win64 => {
            let prefix = target_dir().join("platforms").join("wineprefix");
            std::fs::create_dir_all(&prefix).unwrap();
            let mut c = Command::new(WINE);
            c.env("WINEPREFIX", prefix)
                .env("WINEDEBUG", "-all")
                // no Mono / Gecko installer prompts on the first start of a prefix
                .env("WINEDLLOVERRIDES", "mscoree,mshtml=")
                .env_remove("DISPLAY")
                .arg(exe);
            c
        }
    }
}

/// A path as the program on `p` spells it: Wine maps drive Z: to the Unix root.
fn native_path(p: Platform, path: &Path) -> String {
    let s = path.to_str().unwrap();
    match p {
        Platform::Win64 => format!("Z:{}", s.replace('/', "\\")),
        _ => s.to_string(),
    }
}

fn percent_encode(s: &str) -> String {
    let mut out = String::new();
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || b"/-_.~:".contains(&b) {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// The resource URIs an importer on `p` could send for `dir`, with whether the library must
/// refuse them (1: a warning, built-in defaults) or use them (0).
fn uri_cases(p: Platform, dir: &Path) -> Vec<(u8, String)> {
    let d = percent_encode(dir.to_str().unwrap());
    let mut v = match p {
        Platform::Win64 => vec![
            (0, format!("file:///Z:{d}")),
            (0, format!("file:/Z:{d}/")),
            (0, format!("file://localhost/z:{d}")),
            (0, format!("file:///Z|{d}")),
            (
                0,
                format!("file:///Z:{}", percent_encode(&dir.to_str().unwrap().replace('/', "\\")).replace("%5C", "\\")),
            ),
            // a Unix path is no Windows path: no drive letter, no server
            (1, format!("file://{d}")),
        ],
        _ => vec![
            (0, format!("file://{d}")),
            (0, format!("file:{d}/")),
            (0, format!("file://localhost{d}")),
            // a UNC host has no path on Linux
            (1, format!("file://server/share{d}")),
        ],
    };
    v.extend([
        (1, "file:relative/resources".to_string()),
        (1, "resources".to_string()),
        (1, "http://example.invalid/resources".to_string()),
        // a missing location: no resources folder, without a warning
        (0, "NULL".to_string()),
        (0, "EMPTY".to_string()),
    ]);
    v
}

const STEPS: u32 = 100;

/// The trace plan of one model on `p`: all outputs, all Real inputs in four phases.
fn plan(p: Platform, model: &str) -> String {
    let entry = MODELS.iter().find(|m| m.name() == model).unwrap();
    let meta = (entry.meta)();
    let h: f64 = 1e-3;
    let resources = work().join(model).join("resources");
    let uri = uri_cases(p, &resources)[0].1.clone();
    let mut s = format!("model {model} {} {uri} {STEPS} {:016x}\n", meta.guid, h.to_bits());
    for (tag, ty, causality) in [
        ("outr", VarType::Real, Causality::Output),
        ("outi", VarType::Integer, Causality::Output),
        ("outb", VarType::Boolean, Causality::Output),
        ("inr", VarType::Real, Causality::Input),
    ] {
        let vrs: Vec<String> = meta
            .variables
            .iter()
            .filter(|v| v.var_type == ty && v.causality == causality)
            .map(|v| v.vr.to_string())
            .collect();
        s += &format!("{tag} {} {}\n", vrs.len(), vrs.join(" "));
    }
    let rows = phase_rows(model);
    s += &format!("phases {}\n", rows.len());
    for r in rows {
        s += &r;
        s += "\n";
    }
    let uris = uri_cases(p, &resources);
    s += &format!("uris {}\n", uris.len());
    for (e, u) in &uris {
        s += &format!("{e} {u}\n");
    }
    s += "end\n";
    s
}

/// The rows of Real input values (hex bits) of the four phases of `model`'s trace (FMI 2.0 and
/// FMI 3.0 alike): the start values, then every input but the orientations moved a little.
fn phase_rows(model: &str) -> Vec<String> {
    let meta = (MODELS.iter().find(|m| m.name() == model).unwrap().meta)();
    let inputs: Vec<_> =
        meta.variables.iter().filter(|v| v.var_type == VarType::Real && v.causality == Causality::Input).collect();
    (0..4u32)
        .map(|phase| {
            let row: Vec<String> = inputs
                .iter()
                .enumerate()
                .map(|(i, v)| {
                    let start = match v.start {
                        Some(Value::Real(x)) => x,
                        _ => 0.0,
                    };
                    // unit quaternions stay as they are; everything else moves a little
                    let x = if v.name.contains("orientation") || phase == 0 {
                        start
                    } else {
                        start + 1e-3 * f64::from(phase) * (1.0 + i as f64 % 5.0)
                    };
                    let x = if v.check(&Value::Real(x)).is_ok() { x } else { start };
                    format!("{:016x}", x.to_bits())
                })
                .collect();
            row.join(" ")
        })
        .collect()
}

/// One model's trace on `p` (optionally restoring the states of `state_in`): its stdout.
fn trace(p: Platform, model: &str, state_in: Option<&Path>) -> String {
    let dir = work().join("traces");
    std::fs::create_dir_all(&dir).unwrap();
    let plan_path = dir.join(format!("{model}.{}.plan", p.cli_name()));
    std::fs::write(&plan_path, plan(p, model)).unwrap();
    let exe = harness(p);
    let mut cmd = runner(p, &exe);
    cmd.arg("--trace").arg(native_path(p, &binary(p, model))).arg(native_path(p, &plan_path));
    if let Some(s) = state_in {
        cmd.arg(native_path(p, s));
    }
    let out = run(&mut cmd);
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success() && stdout.contains(", 0 failed"),
        "{model} on {}: {}\n{}\n{stderr}",
        p.cli_name(),
        out.status,
        stdout.lines().filter(|l| !l.contains(" step ") && !l.starts_with("state ")).collect::<Vec<_>>().join("\n")
    );
    std::fs::write(
        dir.join(format!("{model}.{}{}.trace", p.cli_name(), if state_in.is_some() { ".restored" } else { "" })),
        &stdout,
    )
    .unwrap();
    stdout
}

/// The lines of a trace that must be the same on every platform, by kind: everything but the
/// platform-specific resource URIs, the restoring of foreign states and the count of checks
/// (which both change).
fn common_lines(t: &str) -> Vec<&str> {
    t.lines().filter(|l| !l.contains(" uri ") && !l.contains(" foreign ") && !l.starts_with("trace: ")).collect()
}

/// Output rows `tag` of a trace: step index → (status, values). The line that reports the size of
/// a foreign state (`<model> foreign <bytes> <status> same-bytes|other-bytes`) is not a row.
fn rows<'a>(t: &'a str, tag: &str) -> BTreeMap<u32, (i32, Vec<f64>)> {
    let mut m = BTreeMap::new();
    for l in t.lines() {
        let w: Vec<&str> = l.split(' ').collect();
        let state_size = w.len() == 5 && w[1] == "foreign" && w[4].ends_with("-bytes");
        if w.len() >= 4 && w[1] == tag && !state_size {
            let vals = w[4..].iter().map(|h| f64::from_bits(u64::from_str_radix(h, 16).unwrap())).collect();
            m.insert(w[2].parse().unwrap(), (w[3].parse().unwrap(), vals));
        }
    }
    m
}

fn states(t: &str) -> String {
    t.lines().filter(|l| l.starts_with("state ")).map(|l| format!("{l}\n")).collect()
}

/// The largest |difference| between the outputs of two sets of rows (NaN never appears: the
/// harness checks statuses, and equal bits are compared first).
fn max_diff(a: &BTreeMap<u32, (i32, Vec<f64>)>, b: &BTreeMap<u32, (i32, Vec<f64>)>) -> f64 {
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>());
    let mut m = 0.0f64;
    for (k, (sa, va)) in a {
        let (sb, vb) = &b[k];
        assert_eq!(sa, sb, "status of step {k}");
        assert_eq!(va.len(), vb.len());
        for (x, y) in va.iter().zip(vb) {
            if x.to_bits() != y.to_bits() {
                m = m.max((x - y).abs());
                if !(x - y).abs().is_finite() {
                    m = f64::INFINITY;
                }
            }
        }
    }
    m
}

fn every_model_on_every_platform_matches_linux64() {
    for m in MODELS {
        let model = m.name();
        let reference = trace(Platform::Linux64, model, None);
        let ref_steps = rows(&reference, "step");
        assert_eq!(ref_steps.len(), STEPS as usize, "{model}");
        assert!(ref_steps.values().all(|(s, _)| *s == 0), "{model}: a step of the reference failed");
        // the inputs matter: the second phase moves an output (models with inputs)
        let linux_states = work().join("traces").join(format!("{model}.linux64.states"));
        std::fs::write(&linux_states, states(&reference)).unwrap();
        let mut foreign_states = None;
        for p in [Platform::Win64, Platform::LinuxAarch64] {
            let t = trace(p, model, Some(&linux_states));
            let (a, b) = (common_lines(&reference), common_lines(&t));
            let first_diff = a.iter().zip(&b).position(|(x, y)| x != y);
            let d = max_diff(&ref_steps, &rows(&t, "step"));
            println!(
                "{model} on {}: {} trace lines, {} outputs x {} steps, max |output - linux64| = {d:e}, first differing line: {first_diff:?}",
                p.cli_name(),
                b.len(),
                ref_steps[&0].1.len(),
                ref_steps.len()
            );
            assert_eq!(a.len(), b.len(), "{model} on {}: trace length", p.cli_name());
            assert!(first_diff.is_none(), "{model} on {}: differs from linux64 at line {first_diff:?}", p.cli_name());
            // linux64's serialized state restored here continues as linux64's own replay
            let foreign = rows(&t, "foreign");
            assert_eq!(foreign.len(), (STEPS - STEPS / 2) as usize, "{model} on {}", p.cli_name());
            assert_eq!(max_diff(&rows(&reference, "replay"), &foreign), 0.0, "{model} on {}", p.cli_name());
            assert!(t.contains(&format!("{model} foreign ")) && t.contains(" same-bytes"), "{model}: serialized bytes");
            // every resource URI case as expected (the harness checks each; here they are counted)
            let n_uri = t.lines().filter(|l| l.contains(" uri ")).count();
            assert_eq!(n_uri, uri_cases(p, Path::new("/x")).len());
            if p == Platform::Win64 {
                foreign_states = Some(states(&t));
            }
        }
        // and the other way round: win64's state restored on linux64
        let win_states = work().join("traces").join(format!("{model}.win64.states"));
        std::fs::write(&win_states, foreign_states.unwrap()).unwrap();
        let t = trace(Platform::Linux64, model, Some(&win_states));
        assert_eq!(max_diff(&rows(&reference, "replay"), &rows(&t, "foreign")), 0.0, "{model}: win64 state on linux64");
    }
}

/// The ABI check's own run (illegal calls, lifecycle loops, several instances) on the foreign
/// binaries too, with the resource URIs of that platform.
fn abi_check_passes_under_wine_and_qemu() {
    let tumbling = MODELS.iter().find(|m| m.name() == "TumblingTarget").unwrap();
    let servicer = MODELS.iter().find(|m| m.name() == "FreeFloatingServicer").unwrap();
    let (tm, sm) = ((tumbling.meta)(), (servicer.meta)());
    for p in Platform::ALL {
        let uri = |model: &str| uri_cases(p, &work().join(model).join("resources"))[0].1.clone();
        let exe = harness(p);
        let out = run(runner(p, &exe).arg(native_path(p, &binary(p, "TumblingTarget"))).args([
            tm.guid.clone(),
            uri("TumblingTarget"),
            tm.by_name("grasp.position[1]").unwrap().vr.to_string(),
            tm.by_name("tumble.rate").unwrap().vr.to_string(),
            sm.guid.clone(),
            uri("FreeFloatingServicer"),
            sm.by_name("q[1]").unwrap().vr.to_string(),
            "7".to_string(),
            sm.by_name("q0[1]").unwrap().vr.to_string(),
        ]));
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success() && stdout.contains(", 0 failed") && stdout.contains("lifecycle loops on 2 models"),
            "abi_check on {}: {stdout}\n{}",
            p.cli_name(),
            String::from_utf8_lossy(&out.stderr)
        );
        println!("abi_check on {}: {}", p.cli_name(), stdout.trim().replace('\n', "; "));
    }
}

/// src/fmu/resource.rs's unit tests (both path styles) compiled by Debian's rustc for aarch64 and
/// run under QEMU: the file has no dependencies, so `rustc --test` of it alone is enough. (For
/// win64 there is no libtest: Debian ships no Windows std, and the DLL's build-std builds std
/// only; under Wine the URI handling is exercised through fmi2Instantiate by the trace above.)
fn resource_unit_tests_under_qemu() {
    let exe = target_dir().join("platforms").join("resource_tests_aarch64");
    std::fs::create_dir_all(exe.parent().unwrap()).unwrap();
    // On the main thread (build/tests/qemu/resource_tests.rs says why).
    let built = run(Command::new("/usr/bin/rustc")
        .env("RUSTC_BOOTSTRAP", "1")
        .args(["--test", "--edition", "2021", "-O", "--target", "aarch64-unknown-linux-gnu", "-C"])
        .arg(format!("linker={}", repo().join("build/linkers/aarch64-linux-gnu.sh").display()))
        .arg(repo().join("build/tests/qemu/resource_tests.rs"))
        .arg("-o")
        .arg(&exe));
    assert!(built.status.success(), "{}", String::from_utf8_lossy(&built.stderr));
    let out = run(&mut runner(Platform::LinuxAarch64, &exe));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success() && stdout.contains("test result: ok. ") && stdout.contains("; 0 failed"), "{stdout}");
    println!(
        "resource.rs unit tests on linux-aarch64 (QEMU): {}",
        stdout.lines().find(|l| l.contains("passed")).unwrap()
    );
}

/// The checks in order (one at a time: they share the cross builds in `work()`).
/// The committed fuzz corpus (seeds, minimized corpus, known findings: docs/fuzzing.md) replayed
/// through the fuzz harness on win64, under Wine: `build/fuzz-replay` cross-built with the
/// DLL's toolchain (no libtest for that target here, so a program rather than the test). Every
/// invariant must hold, as in the native replay of `cargo test`.
fn fuzz_corpus_replays_under_wine() {
    let exe = cross_build(
        &repo(),
        &target_dir(),
        Platform::Win64,
        CrossArtifact::Program { package: "fuzz-replay", bin: "fuzz_replay" },
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let out = run(runner(Platform::Win64, &exe).arg(native_path(Platform::Win64, &repo())));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && stdout.contains("every invariant held"),
        "fuzz_replay under Wine: {}\n{stdout}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    println!("fuzz replay on win64: {}", stdout.trim().replace('\n', "; "));
}

fn main() {
    if std::env::var("FFS_PLATFORMS").as_deref() != Ok("1") {
        eprintln!("platforms: not run, set FFS_PLATFORMS=1 (needs scripts/setup-platforms.sh; docs/platforms.md)");
        return;
    }
    eprintln!("platforms: every_model_on_every_platform_matches_linux64");
    every_model_on_every_platform_matches_linux64();
    let t3 = std::time::Instant::now();
    eprintln!("platforms: fmi3_fmus_validate_with_standard_folders");
    fmi3::fmi3_fmus_validate_with_standard_folders();
    eprintln!("platforms: fmi3_every_model_on_every_platform_matches_x86_64_linux");
    fmi3::fmi3_every_model_on_every_platform_matches_x86_64_linux();
    eprintln!("platforms: the FMI 3.0 part took {:.1} s", t3.elapsed().as_secs_f64());
    eprintln!("platforms: abi_check_passes_under_wine_and_qemu");
    abi_check_passes_under_wine_and_qemu();
    eprintln!("platforms: exports_and_imports_per_platform");
    exports::exports_and_imports_per_platform();
    eprintln!("platforms: resource_unit_tests_under_qemu");
    resource_unit_tests_under_qemu();
    eprintln!("platforms: fuzz_corpus_replays_under_wine");
    fuzz_corpus_replays_under_wine();
    eprintln!("platforms: 7 checks passed");
}
