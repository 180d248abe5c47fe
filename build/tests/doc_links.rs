//! Every relative link of the README and of the markdown files under `docs/` and
//! `benches/results/` resolves: the file exists and, for a link into a markdown file with a
//! `#fragment`, that file has a heading with this GitHub anchor. Links to web addresses are
//! not checked (no network in the tests).

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use fmu_build::repo;

/// Files linked from here that another branch adds; missing they are accepted, present they
/// are checked like any other. Remove an entry once its file is on this branch.
const ADDED_ELSEWHERE: &[&str] = &[];

/// The markdown files whose links are checked.
fn documents(repo: &Path) -> Vec<PathBuf> {
    let mut out = vec![repo.join("README.md")];
    for dir in ["docs", "benches/results"] {
        let Ok(entries) = std::fs::read_dir(repo.join(dir)) else { continue };
        let mut md: Vec<PathBuf> =
            entries.flatten().map(|e| e.path()).filter(|p| p.extension().is_some_and(|x| x == "md")).collect();
        md.sort();
        out.extend(md);
    }
    out
}

/// The lines of `text` outside fenced code blocks, with inline code spans blanked.
fn prose_lines(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut fence: Option<&str> = None;
    for (i, line) in text.lines().enumerate() {
        let t = line.trim_start();
        if let Some(f) = fence {
            if t.starts_with(f) {
                fence = None;
            }
            continue;
        }
        if t.starts_with("```") || t.starts_with("~~~") {
            fence = Some(&t[..3]);
            continue;
        }
        if line.starts_with("    ") || line.starts_with('\t') {
            continue; // an indented code block (or a continuation; neither holds our links)
        }
        let mut kept = String::with_capacity(line.len());
        let mut in_code = false;
        for c in line.chars() {
            if c == '`' {
                in_code = !in_code;
                kept.push(' ');
            } else {
                kept.push(if in_code { ' ' } else { c });
            }
        }
        out.push((i + 1, kept));
    }
    out
}

/// Targets of inline links `[text](target)` and of reference definitions `[label]: target`.
fn link_targets(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let b = line.as_bytes();
    let mut i = 0;
    while let Some(p) = line[i..].find("](") {
        let start = i + p + 2;
        let mut depth = 0;
        let mut end = start;
        while end < b.len() {
            match b[end] {
                b'(' => depth += 1,
                b')' if depth == 0 => break,
                b')' => depth -= 1,
                _ => {}
            }
            end += 1;
        }
        let inner = line[start..end].trim();
        // `<a b.md>` may hold spaces; otherwise the target ends at the first space (a title follows)
        let target = match inner.strip_prefix('<') {
            Some(rest) => rest.split('>').next().unwrap_or(""),
            None => inner.split_whitespace().next().unwrap_or(""),
        };
        out.push(target.to_string());
        i = end.min(b.len());
    }
    let t = line.trim_start();
    if t.starts_with('[') && !t.starts_with("[^") {
        if let Some(p) = t.find("]: ") {
            out.push(t[p + 3..].split_whitespace().next().unwrap_or("").to_string());
        }
    }
    out
}

/// GitHub's anchor of a heading: lower case, spaces to hyphens, punctuation other than `-` and
/// `_` dropped.
fn slug(heading: &str) -> String {
    heading
        .trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The anchors of a markdown file's headings (with GitHub's `-1`, `-2` for repeated ones).
fn anchors(text: &str) -> HashSet<String> {
    let mut out = HashSet::new();
    let mut fence = false;
    for line in text.lines() {
        let t = line.trim_start();
        if t.starts_with("```") || t.starts_with("~~~") {
            fence = !fence;
            continue;
        }
        if fence || !line.starts_with('#') {
            continue;
        }
        let heading = line.trim_start_matches('#');
        if !heading.starts_with(' ') {
            continue;
        }
        let base = slug(&heading.replace('`', ""));
        let mut a = base.clone();
        let mut n = 0;
        while out.contains(&a) {
            n += 1;
            a = format!("{base}-{n}");
        }
        out.insert(a);
    }
    out
}

/// Every broken link as "file:line: target (why)".
fn broken_links(repo: &Path) -> Vec<String> {
    let mut broken = Vec::new();
    for doc in documents(repo) {
        let text = std::fs::read_to_string(&doc).unwrap_or_else(|e| panic!("{}: {e}", doc.display()));
        let name = doc.strip_prefix(repo).unwrap().display().to_string();
        for (line_no, line) in prose_lines(&text) {
            for target in link_targets(&line) {
                if target.is_empty() || target.contains("://") || target.starts_with("mailto:") {
                    continue;
                }
                let (file, fragment) = match target.split_once('#') {
                    Some((f, a)) => (f, Some(a)),
                    None => (target.as_str(), None),
                };
                let resolved = if file.is_empty() { doc.clone() } else { doc.parent().unwrap().join(file) };
                let normalized = normalize(&resolved);
                let relative = normalized.strip_prefix(repo).map(|p| p.display().to_string());
                if !normalized.exists() {
                    if relative.as_deref().is_ok_and(|r| ADDED_ELSEWHERE.contains(&r)) {
                        continue;
                    }
                    broken.push(format!("{name}:{line_no}: {target} (no such file)"));
                    continue;
                }
                if relative.is_err() {
                    broken.push(format!("{name}:{line_no}: {target} (outside the repository)"));
                    continue;
                }
                if let Some(a) = fragment {
                    if normalized.extension().is_some_and(|x| x == "md") {
                        let linked = std::fs::read_to_string(&normalized).unwrap();
                        if !anchors(&linked).contains(a) {
                            broken.push(format!("{name}:{line_no}: {target} (no heading with anchor #{a})"));
                        }
                    }
                }
            }
        }
    }
    broken
}

/// `a/b/../c` → `a/c`, without touching the file system (so a missing file stays reportable).
fn normalize(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            std::path::Component::ParentDir => {
                out.pop();
            }
            std::path::Component::CurDir => {}
            c => out.push(c),
        }
    }
    out
}

#[test]
fn relative_links_in_the_docs_resolve() {
    let broken = broken_links(&repo());
    assert!(broken.is_empty(), "broken links:\n{}", broken.join("\n"));
}

#[test]
fn readme_is_a_front_door() {
    let readme = std::fs::read_to_string(repo().join("README.md")).unwrap();
    let lines = readme.lines().count();
    assert!(lines <= 200, "README.md has {lines} lines; the details belong in docs/");
    assert!(readme.contains("bash scripts/test.sh") && readme.contains("bash scripts/run.sh"));
}

#[test]
fn the_checker_finds_links_and_anchors() {
    assert_eq!(
        link_targets("see [a](docs/x.md#y) and [b](<c d.md>) or `[c](nope.md)`"),
        ["docs/x.md#y", "c d.md", "nope.md"]
    );
    let prose = prose_lines("a `[c](nope.md)` b\n```\n[d](gone.md)\n```\n[e]: ref.md\n");
    let found: Vec<String> = prose.iter().flat_map(|(_, l)| link_targets(l)).collect();
    assert_eq!(found, ["ref.md"]);
    assert_eq!(slug("5. FMI interface"), "5-fmi-interface");
    assert_eq!(slug("Parameters (fixed after initialization)"), "parameters-fixed-after-initialization");
    let a = anchors("# T\n## Speed\n## Speed\n```\n# not\n```\n## `code` here\n");
    for x in ["t", "speed", "speed-1", "code-here"] {
        assert!(a.contains(x), "{x} in {a:?}");
    }
    assert!(!a.contains("not"));
}
