//! The FMI 3.0 part of the platform checks (docs/platforms.md, "FMI 3.0"): the FMI 3.0 FMUs of
//! `fmu-build --platforms` (`target/fmu/fmi3/`), their standard folders (`x86_64-linux`,
//! `x86_64-windows`, `aarch64-linux`) holding the very files of the FMI 2.0 FMUs, fmpy's
//! validation, and the FMI 2.0 trace's scenario run through the fmi3* API
//! (tests/c/platform_trace3.c against fmpy's fmi3Functions.h) on each platform, compared with
//! x86_64-linux by the FMI 2.0 part's rule (every line the same, bit for bit), and x86_64-linux
//! compared with the FMI 2.0 trace of linux64.

use std::collections::BTreeSet;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use fmu_build::{repo, target_dir, Platform};
use free_floating_servicer::fmu::variables::{Causality, FmiVersion, VarType};
use free_floating_servicer::models::MODELS;

use super::{common_lines, max_diff, native_path, phase_rows, rows, run, runner, states, trace, work, STEPS};

/// The FMI 3.0 FMUs unpacked beside the FMI 2.0 ones (`work()` has built them).
fn work3() -> &'static PathBuf {
    static WORK3: OnceLock<PathBuf> = OnceLock::new();
    WORK3.get_or_init(|| {
        let w = work().join("fmi3");
        let _ = std::fs::remove_dir_all(&w);
        for m in MODELS {
            let mut z = zip::ZipArchive::new(std::fs::File::open(fmu3(m.name())).unwrap()).unwrap();
            for i in 0..z.len() {
                let mut f = z.by_index(i).unwrap();
                let name = f.enclosed_name().unwrap_or_else(|| panic!("bad entry in {}.fmu", m.name()));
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
        w
    })
}

fn fmu3(model: &str) -> PathBuf {
    target_dir().join("fmu").join("fmi3").join(format!("{model}.fmu"))
}

fn binary3(p: Platform, model: &str) -> PathBuf {
    work3().join(model).join(p.binary_path_of(FmiVersion::Fmi3, model))
}

fn python() -> PathBuf {
    repo().join(".venv/bin/python")
}

/// fmpy's `c-code/` folder (the official FMI 3.0 headers), from the venv of scripts/setup.sh.
fn fmpy_c_code() -> PathBuf {
    let out = Command::new(python())
        .args(["-c", "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))"])
        .output()
        .expect("the .venv of scripts/setup.sh has fmpy");
    let dir = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    assert!(dir.join("fmi3Functions.h").is_file(), "{}: no fmi3Functions.h", dir.display());
    dir
}

/// Each FMI 3.0 FMU validates with fmpy, lists exactly the three standard platform folders
/// (zip entries; fmpy's `supported_platforms` finds the x86_64 two), and its binaries are the
/// FMI 2.0 FMU's files.
pub fn fmi3_fmus_validate_with_standard_folders() {
    work3();
    let want: BTreeSet<String> = Platform::ALL.iter().map(|p| p.folder3().to_string()).collect();
    for m in MODELS {
        let model = m.name();
        let z = zip::ZipArchive::new(std::fs::File::open(fmu3(model)).unwrap()).unwrap();
        let folders: BTreeSet<String> = z
            .file_names()
            .map(|n| n.unwrap().to_string())
            .filter_map(|n| n.strip_prefix("binaries/")?.split('/').next().filter(|s| !s.is_empty()).map(String::from))
            .collect();
        assert_eq!(folders, want, "{model}: binaries/ folders of the FMI 3.0 FMU");
        for p in Platform::ALL {
            let (b3, b2) = (std::fs::read(binary3(p, model)).unwrap(), std::fs::read(super::binary(p, model)).unwrap());
            assert!(b3 == b2, "{model} {}: the FMI 3.0 binary is not the FMI 2.0 one", p.cli_name());
        }
        let script = "import sys; from fmpy import supported_platforms; from fmpy.validation import validate_fmu; \
                      print(sorted(supported_platforms(sys.argv[1]))); print(validate_fmu(sys.argv[1]))";
        let out = run(Command::new(python()).args(["-c", script]).arg(fmu3(model)));
        let text = String::from_utf8_lossy(&out.stdout).to_string();
        let lines: Vec<&str> = text.lines().collect();
        assert!(out.status.success(), "{model}: fmpy: {}", String::from_utf8_lossy(&out.stderr));
        // fmpy 0.3.32 names x86_64-linux and x86_64-windows by their FMI 2.0 names and does not
        // look for aarch64-linux at all; the folders themselves are asserted above
        assert_eq!(lines, ["['linux64', 'win64']", "[]"], "{model}: fmpy");
        println!(
            "{model} FMI 3.0: folders {folders:?}, the FMI 2.0 binaries, fmpy platforms {}, validate_fmu {}",
            lines[0], lines[1]
        );
    }
}

/// tests/c/platform_trace3.c for `p`, compiled as the FMI 2.0 harness is (same compilers, flags).
fn harness3(p: Platform) -> PathBuf {
    let (cc, out, extra): (&str, PathBuf, &[&str]) = match p {
        Platform::Linux64 => ("gcc", work().join("platform_trace3_linux64"), &["-ldl"]),
        Platform::LinuxAarch64 => ("aarch64-linux-gnu-gcc", work().join("platform_trace3_aarch64"), &["-ldl"]),
        Platform::Win64 => {
            ("x86_64-w64-mingw32-gcc", work().join("platform_trace3.exe"), &["-static", "-D__USE_MINGW_ANSI_STDIO=1"])
        }
    };
    if out.is_file() {
        return out;
    }
    let built = run(Command::new(cc)
        .args(["-std=gnu11", "-Wall", "-Wextra", "-Werror", "-O1", "-ffp-contract=off", "-I"])
        .arg(fmpy_c_code())
        .arg("-o")
        .arg(&out)
        .arg(repo().join("tests/c/platform_trace3.c"))
        .args(extra));
    assert!(built.status.success(), "{cc} failed:\n{}", String::from_utf8_lossy(&built.stderr));
    out
}

/// The FMI 3.0 plan of `model` on `p`: the FMI 2.0 plan's outputs and inputs, as FMI 3.0
/// variables (arrays by their first value reference and their length), and the same input rows.
/// The values come in the FMI 2.0 order (asserted), so the rows compare with the FMI 2.0 trace.
fn plan3(p: Platform, model: &str) -> String {
    let entry = MODELS.iter().find(|m| m.name() == model).unwrap();
    let (meta, fmi3) = ((entry.meta)(), (entry.fmi3)());
    let h: f64 = 1e-3;
    let sep = if p == Platform::Win64 { "\\" } else { "/" };
    let resources = format!("{}{sep}", native_path(p, &work3().join(model).join("resources")));
    let mut s = format!("model {model} {} {STEPS} {:016x}\nresources {resources}\n", fmi3.token, h.to_bits());
    for (tag, ty, causality) in [
        ("outr", VarType::Real, Causality::Output),
        ("outi", VarType::Integer, Causality::Output),
        ("outb", VarType::Boolean, Causality::Output),
        ("inr", VarType::Real, Causality::Input),
    ] {
        let of =
            |v: &&free_floating_servicer::fmu::variables::ScalarVariable| v.var_type == ty && v.causality == causality;
        let vars: Vec<_> = fmi3.layout.variables.iter().filter(|f| of(&&meta.variables[f.scalars.start])).collect();
        let flat: Vec<u32> = vars.iter().flat_map(|f| f.scalars.clone()).map(|i| meta.variables[i].vr).collect();
        let fmi2: Vec<u32> = meta.variables.iter().filter(of).map(|v| v.vr).collect();
        assert_eq!(flat, fmi2, "{model} {tag}: the FMI 3.0 values are not in the FMI 2.0 order");
        let vrs: Vec<String> = vars.iter().map(|f| f.vr.to_string()).collect();
        s += &format!("{tag} {} {} {}\n", vars.len(), flat.len(), vrs.join(" "));
    }
    let rows = phase_rows(model);
    s += &format!("phases {}\n", rows.len());
    for r in rows {
        s += &r;
        s += "\n";
    }
    s + "end\n"
}

/// One model's FMI 3.0 trace on `p` (optionally restoring the states of `state_in`).
fn trace3(p: Platform, model: &str, state_in: Option<&Path>) -> String {
    let dir = work().join("traces");
    std::fs::create_dir_all(&dir).unwrap();
    let plan_path = dir.join(format!("{model}.{}.fmi3.plan", p.folder3()));
    std::fs::write(&plan_path, plan3(p, model)).unwrap();
    let mut cmd = runner(p, &harness3(p));
    cmd.arg(native_path(p, &binary3(p, model))).arg(native_path(p, &plan_path));
    if let Some(s) = state_in {
        cmd.arg(native_path(p, s));
    }
    let out = run(&mut cmd);
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    assert!(
        out.status.success() && stdout.contains(", 0 failed"),
        "FMI 3.0 {model} on {}: {}\n{}\n{}",
        p.folder3(),
        out.status,
        stdout.lines().filter(|l| !l.contains(" step ") && !l.starts_with("state ")).collect::<Vec<_>>().join("\n"),
        String::from_utf8_lossy(&out.stderr)
    );
    let restored = if state_in.is_some() { ".restored" } else { "" };
    std::fs::write(dir.join(format!("{model}.{}.fmi3{restored}.trace", p.folder3())), &stdout).unwrap();
    stdout
}

/// The rows of the scenario proper (initialization, steps, replays, rerun after reset), which
/// FMI 2.0 and FMI 3.0 print alike.
fn scenario_lines(t: &str) -> Vec<&str> {
    let tags = ["init", "step", "replay", "replay2", "rerun"];
    t.lines().filter(|l| l.split(' ').nth(1).is_some_and(|w| tags.contains(&w))).collect()
}

/// The FMI 2.0 scenario through fmi3* on every platform: each platform's trace the same as
/// x86_64-linux's line for line (statuses, output bits, serialized state), x86_64-linux's
/// serialized state restored on x86_64-windows and aarch64-linux and the other way round, and
/// x86_64-linux's rows the same bits as the FMI 2.0 trace of linux64.
pub fn fmi3_every_model_on_every_platform_matches_x86_64_linux() {
    for m in MODELS {
        let model = m.name();
        let reference = trace3(Platform::Linux64, model, None);
        let ref_steps = rows(&reference, "step");
        assert_eq!(ref_steps.len(), STEPS as usize, "{model}");
        let fmi2 = trace(Platform::Linux64, model, None);
        let (a2, a3) = (scenario_lines(&fmi2), scenario_lines(&reference));
        let d2 = max_diff(&rows(&fmi2, "step"), &ref_steps);
        println!(
            "{model} FMI 3.0 x86_64-linux vs FMI 2.0 linux64: {} scenario lines, max |output diff| = {d2:e}, identical lines: {}",
            a3.len(),
            a2 == a3
        );
        assert_eq!(a2, a3, "{model}: FMI 3.0 on x86_64-linux differs from FMI 2.0 on linux64");
        let linux_states = work().join("traces").join(format!("{model}.x86_64-linux.fmi3.states"));
        std::fs::write(&linux_states, states(&reference)).unwrap();
        let mut win_states = String::new();
        for p in [Platform::Win64, Platform::LinuxAarch64] {
            let t = trace3(p, model, Some(&linux_states));
            let (a, b) = (common_lines(&reference), common_lines(&t));
            let first_diff = a.iter().zip(&b).position(|(x, y)| x != y);
            let d = max_diff(&ref_steps, &rows(&t, "step"));
            println!(
                "{model} FMI 3.0 on {}: {} trace lines, {} outputs x {} steps, max |output - x86_64-linux| = {d:e}, first differing line: {first_diff:?}",
                p.folder3(),
                b.len(),
                ref_steps[&0].1.len(),
                ref_steps.len()
            );
            assert_eq!(a.len(), b.len(), "FMI 3.0 {model} on {}: trace length", p.folder3());
            assert!(first_diff.is_none(), "FMI 3.0 {model} on {}: differs at line {first_diff:?}", p.folder3());
            let foreign = rows(&t, "foreign");
            assert_eq!(foreign.len(), (STEPS - STEPS / 2) as usize, "FMI 3.0 {model} on {}", p.folder3());
            assert_eq!(max_diff(&rows(&reference, "replay"), &foreign), 0.0, "FMI 3.0 {model} on {}", p.folder3());
            assert!(t.contains(" same-bytes"), "FMI 3.0 {model} on {}: serialized bytes", p.folder3());
            if p == Platform::Win64 {
                win_states = states(&t);
            }
        }
        let win_path = work().join("traces").join(format!("{model}.x86_64-windows.fmi3.states"));
        std::fs::write(&win_path, win_states).unwrap();
        let t = trace3(Platform::Linux64, model, Some(&win_path));
        assert_eq!(max_diff(&rows(&reference, "replay"), &rows(&t, "foreign")), 0.0, "{model}: windows state on linux");
    }
}
