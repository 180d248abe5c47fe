//! Hostile URDF input (issue 10, found items 1, 2 and 4): deep nesting that overflowed the
//! stack inside urdf-rs, special files that blocked or were read until memory ran out, and the
//! path rule of `urdf`. Each case gives a clear error within a bound, never a crash or a hang.

use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

use free_floating_servicer::robot::urdf::{resolve_urdf_path, MAX_DEPTH, MAX_SHOWN_CHARS};
use free_floating_servicer::robot::Model;
use free_floating_servicer::Error;

const GOOD: &str = include_str!("../../resources/servicer.urdf");

/// Stack of the worker threads some co-simulation masters run FMUs on.
const SMALL_STACK: usize = 256 * 1024;

/// Runs `f` on a thread with a 256 KB stack and waits at most `secs` for it. A stack
/// overflow aborts the whole test process (that is the bug), a hang fails here.
fn on_small_thread<T: Send + 'static>(secs: u64, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    std::thread::Builder::new()
        .stack_size(SMALL_STACK)
        .spawn(move || {
            let _ = tx.send(f());
        })
        .expect("spawn");
    rx.recv_timeout(Duration::from_secs(secs)).unwrap_or_else(|_| panic!("no answer within {secs} s: a hang"))
}

/// The default robot with `depth` nested unknown elements inside link3 (7 valid joints).
fn nested(depth: usize) -> String {
    let open = "<n>".repeat(depth);
    let close = "</n>".repeat(depth);
    GOOD.replacen("<link name=\"link3\">", &format!("<link name=\"link3\">{open}{close}"), 1)
}

fn urdf_error(r: Result<Model, Error>) -> String {
    match r {
        Err(e @ Error::Urdf { .. }) => e.to_string(),
        Err(e) => panic!("expected a URDF error, got {e}"),
        Ok(_) => panic!("expected a URDF error, the file loaded"),
    }
}

struct TempDir(PathBuf);
impl TempDir {
    fn new(tag: &str) -> Self {
        let d = std::env::temp_dir().join(format!("ffs urdf {tag} {}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        TempDir(d)
    }
}
impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

#[test]
fn twenty_thousand_levels_give_an_error_on_a_256_kb_thread() {
    // Item 1 as found: 20,000 nested elements (140 KB, 7 valid joints) overflowed the stack.
    let text = nested(20_000);
    assert!(text.len() > 140_000);
    let m = on_small_thread(30, move || urdf_error(Model::<7>::from_urdf_str(&text, "deep.urdf")));
    assert!(m.contains(&format!("nested deeper than {MAX_DEPTH} levels")), "{m}");
}

#[test]
fn five_hundred_levels_give_an_error_on_a_256_kb_thread_also_from_a_file() {
    let dir = TempDir::new("500");
    let path = dir.0.join("deep.urdf");
    std::fs::write(&path, nested(500)).unwrap();
    let p = path.clone();
    let m = on_small_thread(30, move || urdf_error(Model::<7>::from_urdf_file(&p)));
    assert!(m.contains("nested deeper than 32 levels") && m.contains("deep.urdf"), "{m}");
}

#[test]
fn the_deepest_accepted_file_loads_on_a_256_kb_thread() {
    // robot > link > 30 nested elements: depth 32, the limit. urdf-rs's recursion at the
    // limit must fit a 256 KB stack with room to spare, or the limit is too high.
    let text = nested(MAX_DEPTH - 2);
    let model = on_small_thread(30, move || Model::<7>::from_urdf_str(&text, "deep.urdf").map(|m| m.joints.len()));
    assert_eq!(model, Ok(7));
    let text = nested(MAX_DEPTH - 1);
    let m = on_small_thread(30, move || urdf_error(Model::<7>::from_urdf_str(&text, "deep.urdf")));
    assert!(m.contains("nested deeper"), "{m}");
    // And the default robot, of course.
    assert_eq!(
        on_small_thread(30, || Model::<7>::from_urdf_str(GOOD, "servicer.urdf").map(|m| m.total_mass())),
        Ok(Model::built_arm().total_mass())
    );
}

#[test]
fn nesting_hidden_where_parsers_disagree_is_still_bounded() {
    // urdf-rs's XML parser ends a DOCTYPE at the first '>', quick-xml at the closing "]>":
    // elements "inside" a DTD were invisible to one and real to the other. DOCTYPEs are
    // refused, and urdf-rs only ever parses the canonical copy of what was checked.
    let deep = format!("{}{}", "<n>".repeat(20_000), "</n>".repeat(20_000));
    let cases = [
        format!("<!DOCTYPE robot [<!-- > -->{deep}]>{GOOD}"),
        GOOD.replacen("<link name=\"link3\">", &format!("<link name=\"link3\"><!-- {deep} -->"), 1),
        GOOD.replacen("<link name=\"link3\">", &format!("<link name=\"link3\"><![CDATA[{deep}]]>"), 1),
        GOOD.replacen("<link name=\"link3\">", &format!("<link name=\"link3\"><?pi {deep}?>"), 1),
        GOOD.replacen(
            "<link name=\"link3\">",
            &format!("<link name=\"link3\" note=\"{}\">", "&lt;n&gt;".repeat(400)),
            1,
        ),
    ];
    for (i, text) in cases.into_iter().enumerate() {
        let r = on_small_thread(30, move || Model::<7>::from_urdf_str(&text, "smuggled.urdf").map(|m| m.joints.len()));
        match (i, r) {
            (0, Err(e)) => assert!(e.to_string().contains("DOCTYPE"), "{e}"),
            (1..=4, Ok(7)) => {} // comments, CDATA, processing instructions and escaped text are not elements
            (i, r) => panic!("case {i}: {r:?}"),
        }
    }
}

#[cfg(unix)]
fn mkfifo(path: &Path) {
    let st = std::process::Command::new("mkfifo").arg(path).status().expect("mkfifo");
    assert!(st.success());
}

#[cfg(unix)]
#[test]
fn special_files_are_refused_without_blocking_or_reading() {
    // Item 2 as found: a FIFO blocked forever, /dev/zero and /dev/urandom were read until
    // memory ran out. Each is refused within a second, as is a directory; a missing file is
    // named.
    let dir = TempDir::new("special");
    let fifo = dir.0.join("robot.fifo");
    mkfifo(&fifo);
    let cases: Vec<(PathBuf, &str)> = vec![
        (fifo.clone(), "is a FIFO (named pipe), not a regular file"),
        (PathBuf::from("/dev/zero"), "is a character device, not a regular file"),
        (PathBuf::from("/dev/urandom"), "is a character device, not a regular file"),
        (dir.0.clone(), "is a directory, not a regular file"),
        (dir.0.join("missing.urdf"), "cannot be read: No such file or directory"),
    ];
    for (path, needle) in cases {
        let p = path.clone();
        let t = std::time::Instant::now();
        let m = on_small_thread(10, move || urdf_error(Model::<7>::from_urdf_file(&p)));
        assert!(m.contains(needle), "{}: {m}", path.display());
        assert!(t.elapsed() < Duration::from_secs(1), "{}: {:?}", path.display(), t.elapsed());
        // The same through the path rule (absolute names must be regular files).
        let name = path.to_str().unwrap().to_string();
        let r = on_small_thread(10, move || resolve_urdf_path(None, &name).map(|_| ()));
        assert!(r.as_ref().is_err_and(|e| e.to_string().contains(needle)), "{}: {r:?}", path.display());
    }
}

#[cfg(unix)]
#[test]
fn a_fifo_swapped_in_after_the_first_look_is_still_refused() {
    // The check that counts is the one on the opened handle: open(O_NONBLOCK) on a FIFO
    // returns at once, fstat says FIFO. Here a FIFO in resources/ named by a relative path.
    let dir = TempDir::new("fifo rel");
    mkfifo(&dir.0.join("robot.urdf"));
    let d = dir.0.clone();
    let r = on_small_thread(10, move || resolve_urdf_path(Some(&d), "robot.urdf").map(|_| ()));
    assert!(r.as_ref().is_err_and(|e| e.to_string().contains("FIFO")), "{r:?}");
}

#[test]
fn the_path_rule() {
    let fmu = TempDir::new("rule");
    let resources = fmu.0.join("resources");
    std::fs::create_dir_all(resources.join("robots")).unwrap();
    std::fs::write(resources.join("servicer.urdf"), GOOD).unwrap();
    std::fs::write(resources.join("robots/arm.urdf"), GOOD).unwrap();
    let outside = fmu.0.join("outside.urdf");
    std::fs::write(&outside, GOOD).unwrap();
    let res = Some(resources.as_path());
    let canon = resources.canonicalize().unwrap();

    // The default and other relative names inside resources/ load.
    for name in ["servicer.urdf", "./servicer.urdf", "robots/arm.urdf", "robots/./arm.urdf"] {
        let p = resolve_urdf_path(res, name).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(p.starts_with(&canon), "{name}: {}", p.display());
        assert_eq!(Model::<7>::from_urdf_file(&p).unwrap().joints.len(), 7, "{name}");
    }
    // An absolute regular file is allowed, anywhere.
    let p = resolve_urdf_path(res, outside.to_str().unwrap()).unwrap();
    assert_eq!(Model::<7>::from_urdf_file(&p).unwrap().joints.len(), 7);
    assert!(resolve_urdf_path(None, outside.to_str().unwrap()).is_ok(), "absolute names need no resources/");

    // '..' anywhere in a relative name is refused, even if it would end up inside.
    for name in
        ["../outside.urdf", "robots/../../outside.urdf", "a/../../x", "robots/../servicer.urdf", "../../etc/shadow"]
    {
        let e = resolve_urdf_path(res, name).unwrap_err().to_string();
        assert!(e.contains("'..' is not allowed"), "{name}: {e}");
    }
    // A symbolic link inside resources/ that leads outside is refused; one that stays inside is fine.
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(&outside, resources.join("escape.urdf")).unwrap();
        std::os::unix::fs::symlink(&fmu.0, resources.join("up")).unwrap();
        std::os::unix::fs::symlink("/etc", resources.join("etc")).unwrap();
        for name in ["escape.urdf", "up/outside.urdf", "etc/passwd"] {
            let e = resolve_urdf_path(res, name).unwrap_err().to_string();
            assert!(e.contains("outside the FMU's resources/ folder"), "{name}: {e}");
            assert!(!e.contains("outside.urdf\"") && !e.contains("/etc/passwd"), "the target is not echoed: {e}");
        }
        std::os::unix::fs::symlink("robots/arm.urdf", resources.join("inside.urdf")).unwrap();
        assert!(resolve_urdf_path(res, "inside.urdf").unwrap().ends_with("robots/arm.urdf"));
    }
    // Relative names need the resources folder; empty, NUL and over-long names are refused.
    assert!(resolve_urdf_path(None, "servicer.urdf").unwrap_err().to_string().contains("no fmuResourceLocation"));
    assert!(resolve_urdf_path(res, "").unwrap_err().to_string().contains("empty"));
    assert!(resolve_urdf_path(res, "a\0b").unwrap_err().to_string().contains("NUL"));
    let long = "a/".repeat(3000);
    let e = resolve_urdf_path(res, &long).unwrap_err().to_string();
    assert!(e.contains("more than 4096") && e.len() < 600, "{e}");
    assert!(resolve_urdf_path(res, "missing.urdf").unwrap_err().to_string().contains("cannot be read"));
}

#[test]
fn errors_do_not_echo_the_file() {
    // A file that is not a URDF (here shaped like a password file) gets "not a URDF" without
    // a word of it, from a file and from text, whatever its shape.
    let dir = TempDir::new("echo");
    for (i, text) in [
        "root:$6$secretsalt$secrethash:19000:0:99999:7:::\n",
        "<shadow><root password=\"secret\"/></shadow>",
        "<?xml version=\"1.0\"?><secret/>",
        "\u{1}\u{2}secret binary",
    ]
    .iter()
    .enumerate()
    {
        let path = dir.0.join(format!("f{i}"));
        std::fs::write(&path, text).unwrap();
        for m in [urdf_error(Model::<7>::from_urdf_file(&path)), urdf_error(Model::<7>::from_urdf_str(text, "f"))] {
            assert!(m.contains("not a URDF"), "{m}");
            assert!(!m.contains("secret") && !m.contains("shadow") && !m.contains("root:"), "{m}");
        }
    }
    std::fs::write(dir.0.join("bin"), [0xffu8, 0xfe, b's', b'e', b'c']).unwrap();
    let m = urdf_error(Model::<7>::from_urdf_file(&dir.0.join("bin")));
    assert!(m.contains("not a URDF: not UTF-8"), "{m}");

    // Names quoted in URDF errors are sanitized and capped.
    let evil = format!("evil\nFATAL: forged log line\u{202e}{}", "x".repeat(3000));
    let text = GOOD.replace("<parent link=\"link3\"/>", &format!("<parent link=\"{}\"/>", evil.replace('\n', "&#10;")));
    let m = urdf_error(Model::<7>::from_urdf_str(&text, "t.urdf"));
    assert!(m.contains("is not defined"), "{m}");
    assert!(!m.contains('\n') && !m.contains('\u{202e}'), "control characters are escaped: {m}");
    assert!(m.contains("\\u{a}") && m.contains('…'), "{m}");
    assert!(m.chars().count() < 200 + MAX_SHOWN_CHARS, "capped: {} chars", m.chars().count());
}
