//! `fmuResourceLocation` → a local path.
//!
//! FMI 2.0 passes the FMU's `resources/` folder as a URI (RFC 3986). Importers write it in
//! several legal shapes: `file:///a%20b/resources`, `file:/a/b`, `file://localhost/a/b`, some
//! with a trailing slash, some with unescaped spaces. Only local `file:` URIs give a path.

use std::path::PathBuf;

/// The local folder of a `file:` URI, or an error saying what was received.
pub fn resource_dir_from_uri(uri: &str) -> Result<PathBuf, String> {
    let rest = strip_scheme(uri).ok_or_else(|| format!("expected a file: URI, received \"{uri}\""))?;
    // Authority: "//host/path" with host empty or localhost.
    let path = if let Some(after) = rest.strip_prefix("//") {
        let (host, path) = match after.find('/') {
            Some(i) => (&after[..i], &after[i..]),
            None => (after, ""),
        };
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "expected a local file: URI (no host or localhost), received host \"{host}\" in \"{uri}\""
            ));
        }
        path
    } else {
        rest
    };
    // Drop a query or fragment (not meaningful for a folder).
    let path = path.split(['?', '#']).next().unwrap_or("");
    if !path.starts_with('/') {
        return Err(format!("expected an absolute path in the file: URI, received \"{uri}\""));
    }
    let decoded = percent_decode(path).map_err(|e| format!("{e} in \"{uri}\""))?;
    let mut s = decoded;
    while s.len() > 1 && s.ends_with('/') {
        s.pop();
    }
    Ok(PathBuf::from(s))
}

fn strip_scheme(uri: &str) -> Option<&str> {
    let (scheme, rest) = uri.split_once(':')?;
    scheme.eq_ignore_ascii_case("file").then_some(rest)
}

fn percent_decode(s: &str) -> Result<String, String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = b.get(i + 1..i + 3).ok_or_else(|| format!("incomplete percent escape at byte {i}"))?;
            let h = std::str::from_utf8(hex)
                .ok()
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("invalid percent escape \"%{}\"", String::from_utf8_lossy(hex)))?;
            if h == 0 {
                return Err("a NUL byte (%00) in the path".into());
            }
            out.push(h);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| "the decoded path is not UTF-8".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    #[test]
    fn legal_shapes() {
        let cases = [
            ("file:///a%20b/resources", "/a b/resources"),
            ("file:///a%20b/resources/", "/a b/resources"),
            ("file:/a/b", "/a/b"),
            ("file://localhost/a/b", "/a/b"),
            ("FILE://LOCALHOST/a/b", "/a/b"),
            ("file:///tmp/with space/res", "/tmp/with space/res"),
            ("file:///t%C3%A9st/%25x", "/tést/%x"),
            ("file:///", "/"),
            ("file:///a/b?query#frag", "/a/b"),
        ];
        for (uri, want) in cases {
            assert_eq!(resource_dir_from_uri(uri).as_deref(), Ok(Path::new(want)), "{uri}");
        }
    }

    #[test]
    fn illegal_shapes() {
        for (uri, needle) in [
            ("http://x/a", "expected a file: URI"),
            ("/plain/path", "expected a file: URI"),
            ("file://server/share", "host \"server\""),
            ("file:relative/x", "absolute path"),
            ("file:///a%2", "incomplete percent escape"),
            ("file:///a%zz", "invalid percent escape"),
            ("file:///a%00b", "NUL"),
            ("file:///%ff", "not UTF-8"),
        ] {
            let e = resource_dir_from_uri(uri).unwrap_err();
            assert!(e.contains(needle), "{uri}: {e}");
        }
    }
}
