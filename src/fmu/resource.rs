//! `fmuResourceLocation` → a local path.
//!
//! FMI 2.0 passes the FMU's `resources/` folder as a URI (RFC 3986, RFC 8089). Importers write it
//! in several legal shapes: `file:///a%20b/resources`, `file:/a/b`, `file://localhost/a/b`, some
//! with a trailing slash, some with unescaped spaces. Windows importers add drive letters
//! (`file:///C:/Users/x/resources`, `file:/C:/…`, the old `file:///C|/…`, sometimes with
//! backslashes) and UNC paths (`file://server/share/…`, or `file:////server/share/…`).
//!
//! The URI is read into a path of the platform the library runs on ([`PathStyle::NATIVE`]):
//! on Windows `C:\Users\x\resources` and `\\server\share\…`; on Linux `/a b/resources`. A shape
//! that has no path on that platform (a UNC host on Linux, a Windows path without drive or
//! server) is an error naming the URI; so is anything that is not a `file:` URI or not absolute.
//! The caller logs the error as a warning and goes on without a resources folder.
//!
//! FMI 3.0 passes `resourcePath` as a native path instead (§2.3.1: "the absolute file path, with
//! a trailing file separator, of the resources folder"), not a URI: [`resource_path_from_native`]
//! checks it with the same care (absolute in the platform's style, no `file:` URI by mistake,
//! no empty components at the start of a UNC path, bounded length) and normalizes the trailing
//! separators away, so that both versions hand the model the same folder.

use std::path::PathBuf;

/// How a local path is spelled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PathStyle {
    /// `/a/b`
    Posix,
    /// `C:\a\b` or `\\server\share\a`
    Windows,
}

impl PathStyle {
    /// The style of the platform this library was built for.
    pub const NATIVE: PathStyle = if cfg!(windows) { PathStyle::Windows } else { PathStyle::Posix };
}

/// The local folder of a `file:` URI on this platform, or an error saying what was received.
pub fn resource_dir_from_uri(uri: &str) -> Result<PathBuf, String> {
    resource_path_from_uri(uri, PathStyle::NATIVE).map(PathBuf::from)
}

/// The local folder of a `file:` URI, spelled in `style` (pure: every style is tested on every
/// platform).
pub fn resource_path_from_uri(uri: &str, style: PathStyle) -> Result<String, String> {
    let rest = match strip_scheme(uri) {
        Some(rest) => rest,
        None if is_drive_path(uri) => {
            return Err(format!(
                "expected a file: URI, received the plain Windows path \"{uri}\" (an importer should pass file:///{})",
                uri.replace('\\', "/")
            ))
        }
        None if uri.starts_with("\\\\") => {
            return Err(format!("expected a file: URI, received the plain UNC path \"{uri}\" (file://server/share/…)"))
        }
        None => return Err(format!("expected a file: URI, received \"{uri}\"")),
    };
    // Drop a query or fragment (not meaningful for a folder; a literal ? or # in a name is %3F, %23).
    let rest = rest.split(['?', '#']).next().unwrap_or("");
    // Authority: "//host/path" with host empty or localhost, or a UNC server.
    let (host, path) = match rest.strip_prefix("//") {
        Some(after) => {
            let (host, path) = match after.find('/') {
                Some(i) => (&after[..i], &after[i..]),
                None => (after, ""),
            };
            if host.is_empty() || host.eq_ignore_ascii_case("localhost") {
                (None, path)
            } else {
                (Some(host), path)
            }
        }
        None => (None, rest),
    };
    let decoded = percent_decode(path).map_err(|e| format!("{e} in \"{uri}\""))?;
    match style {
        PathStyle::Posix => {
            if let Some(host) = host {
                return Err(format!(
                    "expected a local file: URI (no host or localhost), received host \"{host}\" in \"{uri}\" \
                     (a UNC path, which only the Windows binary can open)"
                ));
            }
            if !path.starts_with('/') {
                return Err(format!("expected an absolute path in the file: URI, received \"{uri}\""));
            }
            let mut s = decoded;
            while s.len() > 1 && s.ends_with('/') {
                s.pop();
            }
            Ok(s)
        }
        PathStyle::Windows => windows_path(host, &decoded, uri),
    }
}

/// `C:`, `C|` (old URIs) followed by the end, `/` or `\`.
fn drive_prefix(p: &str) -> Option<(char, &str)> {
    let b = p.as_bytes();
    if b.len() >= 2
        && b[0].is_ascii_alphabetic()
        && (b[1] == b':' || b[1] == b'|')
        && (b.len() == 2 || b[2] == b'/' || b[2] == b'\\')
    {
        Some(((b[0] as char).to_ascii_uppercase(), &p[2..]))
    } else {
        None
    }
}

fn is_drive_path(s: &str) -> bool {
    drive_prefix(s).is_some_and(|(_, rest)| !rest.is_empty())
}

/// A decoded URI path (and UNC host) as a Windows path: `C:\a\b` or `\\server\share\a`.
fn windows_path(host: Option<&str>, decoded: &str, uri: &str) -> Result<String, String> {
    let components = |s: &str| -> Vec<String> {
        s.split(['/', '\\']).filter(|c| !c.is_empty()).map(str::to_string).collect::<Vec<_>>()
    };
    if let Some(host) = host {
        let host = percent_decode(host).map_err(|e| format!("{e} in \"{uri}\""))?;
        let parts = components(decoded);
        if parts.is_empty() {
            return Err(format!("a UNC path needs a share after the server \"{host}\", received \"{uri}\""));
        }
        return Ok(format!("\\\\{host}\\{}", parts.join("\\")));
    }
    // "/C:/a" (file:///C:/a, file:/C:/a) or "C:/a" (file:C:/a)
    let after_slash = decoded.strip_prefix('/').unwrap_or(decoded);
    if let Some((drive, rest)) = drive_prefix(after_slash) {
        return Ok(format!("{drive}:\\{}", components(rest).join("\\")));
    }
    // "//server/share/a" (file:////server/share/a)
    if let Some(unc) = decoded.strip_prefix("//").or_else(|| decoded.strip_prefix("\\\\")) {
        let parts = components(unc);
        if parts.len() < 2 {
            return Err(format!("a UNC path needs a server and a share, received \"{uri}\""));
        }
        return Ok(format!("\\\\{}", parts.join("\\")));
    }
    if decoded.starts_with('/') || decoded.starts_with('\\') {
        Err(format!(
            "expected a drive letter (file:///C:/…) or a server (file://server/share/…) in the file: URI, received \"{uri}\""
        ))
    } else {
        Err(format!("expected an absolute path in the file: URI, received \"{uri}\""))
    }
}

/// The longest `resourcePath` accepted (Windows' extended path limit; nothing longer is a folder
/// an importer unpacked).
const MAX_PATH_LEN: usize = 32_767;

/// The local folder of an FMI 3.0 `resourcePath` on this platform, or an error saying what was
/// received.
pub fn resource_dir_from_path(path: &str) -> Result<PathBuf, String> {
    resource_path_from_native(path, PathStyle::NATIVE).map(PathBuf::from)
}

/// An FMI 3.0 `resourcePath` (a native absolute path with a trailing separator) checked and
/// spelled without its trailing separators, in `style` (pure: tested for every style).
pub fn resource_path_from_native(path: &str, style: PathStyle) -> Result<String, String> {
    if path.len() > MAX_PATH_LEN {
        return Err(format!("resourcePath of {} bytes is longer than any folder ({MAX_PATH_LEN})", path.len()));
    }
    if strip_scheme(path).is_some() || path.starts_with("file:") {
        return Err(format!(
            "FMI 3.0 passes resourcePath as a native path, received the URI \"{path}\" (an FMI 2.0 \
             fmuResourceLocation)"
        ));
    }
    if path.chars().any(|c| (c as u32) < 0x20) {
        return Err(format!("resourcePath contains a control character: {path:?}"));
    }
    match style {
        PathStyle::Posix => {
            if !path.starts_with('/') {
                return Err(format!("expected an absolute path for resourcePath, received \"{path}\""));
            }
            let mut s = path.to_string();
            while s.len() > 1 && s.ends_with('/') {
                s.pop();
            }
            Ok(s)
        }
        PathStyle::Windows => {
            fn components(s: &str) -> Vec<&str> {
                s.split(['/', '\\']).filter(|c| !c.is_empty()).collect()
            }
            if let Some((drive, rest)) = drive_prefix(path) {
                if path.as_bytes().get(1) == Some(&b'|') {
                    return Err(format!("expected a drive letter with a colon (C:\\…), received \"{path}\""));
                }
                if rest.is_empty() {
                    return Err(format!("expected an absolute path (C:\\…) for resourcePath, received \"{path}\""));
                }
                return Ok(format!("{drive}:\\{}", components(rest).join("\\")));
            }
            if let Some(unc) = path.strip_prefix("\\\\").or_else(|| path.strip_prefix("//")) {
                let parts = components(unc);
                if parts.len() < 2 || unc.starts_with(['/', '\\']) {
                    return Err(format!("a UNC resourcePath needs a server and a share, received \"{path}\""));
                }
                return Ok(format!("\\\\{}", parts.join("\\")));
            }
            Err(format!(
                "expected an absolute path with a drive letter (C:\\…) or a server (\\\\server\\share\\…) for \
                 resourcePath, received \"{path}\""
            ))
        }
    }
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
            ("file:///a/b%3Fc%23d", "/a/b?c#d"),
            // a drive letter is a legal POSIX folder name; such a URI only comes from a Windows importer
            ("file:///C:/x", "/C:/x"),
        ];
        for (uri, want) in cases {
            assert_eq!(resource_path_from_uri(uri, PathStyle::Posix).as_deref(), Ok(want), "{uri}");
        }
    }

    #[test]
    fn illegal_shapes() {
        for (uri, needle) in [
            ("http://x/a", "expected a file: URI"),
            ("/plain/path", "expected a file: URI"),
            ("", "expected a file: URI"),
            ("resources", "expected a file: URI"),
            ("file://server/share", "host \"server\""),
            ("file://server/share/a", "only the Windows binary"),
            ("file:relative/x", "absolute path"),
            ("file:%2Fa", "absolute path"),
            ("file:///a%2", "incomplete percent escape"),
            ("file:///a%zz", "invalid percent escape"),
            ("file:///a%00b", "NUL"),
            ("file:///%ff", "not UTF-8"),
            ("C:\\Users\\x\\resources", "plain Windows path"),
        ] {
            let e = resource_path_from_uri(uri, PathStyle::Posix).unwrap_err();
            assert!(e.contains(needle), "{uri}: {e}");
        }
    }

    /// The URIs Windows importers send (Simulink, Dymola, fmpy and the Reference FMUs' fmusim on
    /// Windows write file:///C:/…; older tools file:/C:/…; network installs a UNC host).
    #[test]
    fn windows_shapes() {
        let cases = [
            ("file:///C:/Users/ffs/AppData/Local/Temp/fmu/resources", r"C:\Users\ffs\AppData\Local\Temp\fmu\resources"),
            ("file:///C:/Users/ffs/fmu/resources/", r"C:\Users\ffs\fmu\resources"),
            ("file:/C:/a/b", r"C:\a\b"),
            ("file://localhost/D:/a/b", r"D:\a\b"),
            ("file:C:/a", r"C:\a"),
            ("file:///c:/a", r"C:\a"),
            ("file:///C|/old/form", r"C:\old\form"),
            ("file:///C:/", r"C:\"),
            ("file:///C:", r"C:\"),
            (
                "file:///C:/Program%20Files/Mission%20Studies/r%C3%A9sum%C3%A9/resources",
                r"C:\Program Files\Mission Studies\résumé\resources",
            ),
            ("file:///C:\\Users\\x\\resources", r"C:\Users\x\resources"),
            ("file:///Z:/tmp/with%20space//res", r"Z:\tmp\with space\res"),
            ("file://server/share/models/fmu/resources", r"\\server\share\models\fmu\resources"),
            ("file://server/share/", r"\\server\share"),
            ("file://my%20server/share%201/a", r"\\my server\share 1\a"),
            ("file:////server/share/a", r"\\server\share\a"),
            ("file:///C:/a/b?x=1#y", r"C:\a\b"),
        ];
        for (uri, want) in cases {
            assert_eq!(resource_path_from_uri(uri, PathStyle::Windows).as_deref(), Ok(want), "{uri}");
        }
        for (uri, needle) in [
            ("file:///a/b", "expected a drive letter (file:///C:/…) or a server"),
            ("file:/a", "expected a drive letter"),
            ("file:relative/x", "absolute path"),
            ("file:///C:relative", "expected a drive letter"),
            ("file://server", "needs a share"),
            ("file://server/", "needs a share"),
            ("file:////server", "a server and a share"),
            ("C:/Users/x/resources", "plain Windows path"),
            ("C:\\Users\\x", "file:///C:/Users/x"),
            ("\\\\server\\share\\x", "plain UNC path"),
            ("", "expected a file: URI"),
            ("file:///C:/a%2", "incomplete percent escape"),
            ("file:///C:/a%00", "NUL"),
            ("http://server/share", "expected a file: URI"),
        ] {
            let e = resource_path_from_uri(uri, PathStyle::Windows).unwrap_err();
            assert!(e.contains(needle), "{uri}: {e}");
        }
    }

    /// FMI 3.0 `resourcePath`: native paths with a trailing separator, and what is refused.
    #[test]
    fn native_paths_of_fmi3() {
        for (path, want) in [
            ("/tmp/fmu/resources/", "/tmp/fmu/resources"),
            ("/a b/résumé//", "/a b/résumé"),
            ("/", "/"),
            ("/a/%20/b/", "/a/%20/b"),
        ] {
            assert_eq!(resource_path_from_native(path, PathStyle::Posix).as_deref(), Ok(want), "{path}");
        }
        for (path, needle) in [
            ("file:///tmp/fmu/resources/", "native path, received the URI"),
            ("FILE:/x", "native path"),
            ("relative/resources/", "absolute path"),
            ("", "absolute path"),
            ("/a\nb/", "control character"),
            ("C:\\Users\\x\\", "absolute path"),
        ] {
            let e = resource_path_from_native(path, PathStyle::Posix).unwrap_err();
            assert!(e.contains(needle), "{path:?}: {e}");
        }
        let long = format!("/{}", "a".repeat(MAX_PATH_LEN));
        assert!(resource_path_from_native(&long, PathStyle::Posix).unwrap_err().contains("longer than any folder"));
        for (path, want) in [
            ("C:\\Users\\x\\fmu\\resources\\", r"C:\Users\x\fmu\resources"),
            ("c:/a/b/", r"C:\a\b"),
            ("\\\\server\\share\\fmu\\resources\\", r"\\server\share\fmu\resources"),
            ("C:\\", r"C:\"),
        ] {
            assert_eq!(resource_path_from_native(path, PathStyle::Windows).as_deref(), Ok(want), "{path}");
        }
        for (path, needle) in [
            ("\\Users\\x\\", "drive letter"),
            ("/tmp/x/", "drive letter"),
            ("C:", "absolute path"),
            ("C|\\a", "drive letter"),
            ("\\\\server", "server and a share"),
            ("\\\\\\server\\share", "server and a share"),
            ("file:///C:/a/", "native path"),
        ] {
            let e = resource_path_from_native(path, PathStyle::Windows).unwrap_err();
            assert!(e.contains(needle), "{path:?}: {e}");
        }
    }

    /// What the library built for this platform does with the URIs its importers send.
    #[test]
    fn native_style() {
        if cfg!(windows) {
            assert_eq!(PathStyle::NATIVE, PathStyle::Windows);
            assert_eq!(resource_dir_from_uri("file:///C:/a%20b/r/"), Ok(Path::new(r"C:\a b\r").to_path_buf()));
        } else {
            assert_eq!(PathStyle::NATIVE, PathStyle::Posix);
            assert_eq!(resource_dir_from_uri("file:///a%20b/r/"), Ok(Path::new("/a b/r").to_path_buf()));
            assert!(resource_dir_from_uri("file://server/share/r").is_err());
        }
    }
}
