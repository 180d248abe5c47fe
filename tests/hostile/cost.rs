//! What reading a URDF may cost (issue 10, item 6, last bullet): a 30 MB URDF of 100,000 fixed
//! links took 7.6 s and 1.2 GB. The limits of `multibody::urdf` reject it, and everything over
//! a limit, in milliseconds and without memory to speak of; the largest accepted file stays
//! well under a second. Each load is measured in a fresh process (this test binary again, running
//! only this test), so the kernel's high-water mark of resident memory is the load's.
//!
//! `cargo test --release --test hostile cost -- --nocapture` prints the figures.

use std::fmt::Write as _;
use std::time::{Duration, Instant};

use free_floating_servicer::robot::urdf::{MAX_ATTRIBUTE_BYTES, MAX_ELEMENTS, MAX_URDF_BYTES};
use free_floating_servicer::robot::Model;

const GOOD: &str = include_str!("../../resources/servicer.urdf");

/// The default robot with `n` fixed links chained to the base; each carries `pad` attributes
/// of `pad_len` bytes (ignored by the loader, but read).
fn fixed_links(n: usize, pad: usize, pad_len: usize) -> String {
    let filler = "p".repeat(pad_len);
    let mut extra = String::new();
    for i in 0..n {
        let parent = if i == 0 { "base".to_string() } else { format!("fixed{}", i - 1) };
        let attrs: String = (0..pad).map(|k| format!(" pad{k}=\"{filler}\"")).collect();
        let _ = write!(
            extra,
            "<link name=\"fixed{i}\"{attrs}><inertial><origin xyz=\"0 0 0.01\" rpy=\"0 0 0\"/><mass value=\"0.1\"/>\
             <inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/></inertial></link>\n\
             <joint name=\"fixed_joint{i}\" type=\"fixed\"><parent link=\"{parent}\"/><child link=\"fixed{i}\"/>\
             <origin xyz=\"0 0 0.01\" rpy=\"0 0 0\"/></joint>\n"
        );
    }
    GOOD.replace("</robot>", &format!("{extra}</robot>"))
}

fn elements(text: &str) -> usize {
    text.matches('<').count() - text.matches("</").count() - text.matches("<?").count() - text.matches("<!--").count()
}

/// Peak resident memory of this process so far (kB), where /proc says.
fn peak_kb() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    s.lines().find(|l| l.starts_with("VmHWM:"))?.split_whitespace().nth(1)?.parse().ok()
}

const CASE: &str = "FFS_URDF_COST_CASE";

/// Loads `path` in a fresh process (this test binary again, told by [`CASE`]), so that the
/// kernel's high-water mark measures this load and nothing before it. Returns the best time of
/// three loads, the peak memory above the process's peak before the first load (MB) and the
/// result.
fn measure(path: &std::path::Path) -> (Duration, Option<f64>, Result<usize, String>) {
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "cost::rejections_are_fast_and_small_and_accepted_files_bounded",
            "--nocapture",
            "--test-threads=1",
        ])
        .env(CASE, path)
        .output()
        .expect("run the test binary");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let line = stdout
        .lines()
        .find_map(|l| l.find("COST {").map(|i| &l[i + 5..]))
        .unwrap_or_else(|| panic!("no measurement: {stdout}\n{}", String::from_utf8_lossy(&out.stderr)));
    let v: serde_json::Value = serde_json::from_str(line).unwrap();
    let t = Duration::from_secs_f64(v["seconds"].as_f64().unwrap());
    let peak = v["peak_mb"].as_f64();
    let r = match v["joints"].as_u64() {
        Some(n) => Ok(n as usize),
        None => Err(v["error"].as_str().unwrap().to_string()),
    };
    (t, peak, r)
}

/// The child's side of [`measure`].
fn child(path: &str) {
    let before = peak_kb();
    let mut best = f64::MAX;
    let mut result = None;
    for _ in 0..3 {
        let t = Instant::now();
        let r = Model::<7>::from_urdf_file(std::path::Path::new(path));
        best = best.min(t.elapsed().as_secs_f64());
        result = Some(r);
    }
    let peak = match (before, peak_kb()) {
        (Some(b), Some(a)) => serde_json::json!((a.saturating_sub(b)) as f64 / 1024.0),
        _ => serde_json::Value::Null,
    };
    let v = match result.expect("3 runs") {
        Ok(m) => serde_json::json!({"seconds": best, "peak_mb": peak, "joints": m.joints.len()}),
        Err(e) => serde_json::json!({"seconds": best, "peak_mb": peak, "error": e.to_string()}),
    };
    println!("COST {v}");
}

fn mb(x: Option<f64>) -> String {
    x.map_or("n/a".into(), |m| format!("{m:.1} MB"))
}

#[test]
fn rejections_are_fast_and_small_and_accepted_files_bounded() {
    if let Some(path) = std::env::var_os(CASE) {
        return child(&path.to_string_lossy());
    }
    let dir = std::env::temp_dir().join(format!("ffs urdf cost {}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();

    // The default robot.
    let path = dir.join("servicer.urdf");
    std::fs::write(&path, GOOD).unwrap();
    let (t, m, r) = measure(&path);
    assert_eq!(r, Ok(7));
    println!("default URDF (4 KB, 93 elements): {:.3} ms, peak +{}", t.as_secs_f64() * 1e3, mb(m));
    assert!(t < Duration::from_millis(50), "{t:?}");

    // Item 6 as found: 100,000 fixed links, 30 MB. Rejected by size before a byte is read.
    let huge = fixed_links(100_000, 0, 0);
    assert!(huge.len() > 29_000_000, "{}", huge.len());
    let path = dir.join("huge.urdf");
    std::fs::write(&path, &huge).unwrap();
    let n = elements(&huge);
    drop(huge);
    let (t, m, r) = measure(&path);
    let e = r.unwrap_err();
    assert!(e.contains("more than the limit of 16777216 bytes"), "{e}");
    println!(
        "30 MB URDF, 100,000 fixed links ({n} elements), from a file: rejected in {:.3} ms, peak +{} ({e})",
        t.as_secs_f64() * 1e3,
        mb(m)
    );
    assert!(t < Duration::from_millis(500), "{t:?}");
    if let Some(m) = m {
        assert!(m < 16.0, "{m} MB");
    }
    std::fs::remove_file(&path).unwrap();

    // Under the size limit but over the element limit: 50,000 fixed links, 15 MB. The
    // streaming pass stops at element 10,001.
    let many = fixed_links(50_000, 0, 0);
    assert!(many.len() < MAX_URDF_BYTES && elements(&many) > MAX_ELEMENTS);
    let path = dir.join("many.urdf");
    std::fs::write(&path, &many).unwrap();
    let len = many.len();
    drop(many);
    let (t, m, r) = measure(&path);
    let e = r.unwrap_err();
    assert!(e.contains("more than 10000 elements"), "{e}");
    println!(
        "{:.1} MB URDF, 50,000 fixed links, from a file: rejected in {:.3} ms, peak +{} (the file read: {:.1} MB)",
        len as f64 / 1e6,
        t.as_secs_f64() * 1e3,
        mb(m),
        len as f64 / 1048576.0
    );
    assert!(t < Duration::from_millis(500), "{t:?}");
    if let Some(m) = m {
        assert!(m < 2.0 * len as f64 / 1048576.0 + 8.0, "{m} MB: more than the file and a bit");
    }
    std::fs::remove_file(&path).unwrap();

    // The largest files accepted: (a) as many elements as allowed (1,100 fixed links, about
    // 9,990 elements); (b) as many bytes as allowed, in long attribute values, with fewer
    // elements. Both load; they bound what any accepted file costs.
    let links = (MAX_ELEMENTS - elements(GOOD)) / 9;
    let count_heavy = fixed_links(links, 0, 0);
    let byte_heavy = fixed_links(links, 3, MAX_ATTRIBUTE_BYTES - 10);
    assert!(byte_heavy.len() <= MAX_URDF_BYTES && byte_heavy.len() > MAX_URDF_BYTES * 3 / 4, "{}", byte_heavy.len());
    for (what, text) in [("most elements", &count_heavy), ("most bytes", &byte_heavy)] {
        let path = dir.join("big.urdf");
        std::fs::write(&path, text).unwrap();
        let (t, m, r) = measure(&path);
        assert_eq!(r, Ok(7), "{what}");
        println!(
            "largest accepted ({what}): {:.1} MB, {} elements: loaded in {:.3} s, peak +{}",
            text.len() as f64 / 1e6,
            elements(text),
            t.as_secs_f64(),
            mb(m)
        );
        assert!(t < Duration::from_secs(5), "{what}: {t:?}");
        if let Some(m) = m {
            assert!(m < 512.0, "{what}: {m} MB");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
