//! Which files a `urdf` name may open, and how they are read: the one rule, in one place.
//!
//! - A **relative** name resolves inside the FMU's `resources/` folder only: no `..`
//!   component, and after canonicalization (symbolic links followed) the file must still lie
//!   inside the canonical `resources/` folder.
//! - An **absolute** name is allowed (users point at their own URDFs), but, like a relative
//!   one, it must name a regular file.
//! - A file is opened non-blocking and checked through the opened handle (`fstat`), so there
//!   is no window between check and use: a FIFO, a device (`/dev/zero`, `/dev/urandom`, a
//!   tty), a socket or a directory is refused without reading a byte, and a read that would
//!   block fails instead. At most [`MAX_URDF_BYTES`] + 1 bytes are ever read.

use std::fs::File;
use std::io::Read;
use std::path::{Component, Path, PathBuf};

use super::xml::{too_large, MAX_URDF_BYTES};
use crate::error::{Error, Result};

/// Longest `urdf` name accepted (PATH_MAX on Linux).
pub const MAX_NAME_BYTES: usize = 4096;

/// The file that the `urdf` parameter value `name` designates, by the rule of this module.
///
/// `resource_dir` is the FMU's `resources/` folder (None when the importer gave no usable
/// `fmuResourceLocation`: then only absolute names work). Relative names are returned
/// canonical (symbolic links resolved); absolute names as given. Whether the file is regular is
/// checked again when it is opened ([`read_urdf_file`]), through the handle.
pub fn resolve_urdf_path(resource_dir: Option<&Path>, name: &str) -> Result<PathBuf> {
    let label = super::shown_path(name);
    let bad = |reason: String| Error::urdf(&label, "path", reason);
    if name.is_empty() {
        return Err(bad("empty file name".into()));
    }
    if name.len() > MAX_NAME_BYTES {
        return Err(bad(format!("file name of {} bytes, more than {MAX_NAME_BYTES}", name.len())));
    }
    if name.contains('\0') {
        return Err(bad("a NUL character in the file name".into()));
    }
    let path = Path::new(name);
    if path.is_absolute() {
        check_regular(path, &label)?;
        return Ok(path.to_path_buf());
    }
    for c in path.components() {
        match c {
            Component::Normal(_) | Component::CurDir => {}
            Component::ParentDir => {
                return Err(bad(
                    "'..' is not allowed: a relative name resolves inside the FMU's resources/ folder only \
                     (give an absolute path for a file elsewhere)"
                        .into(),
                ))
            }
            Component::RootDir | Component::Prefix(_) => return Err(bad("not a relative file name".into())),
        }
    }
    let dir = resource_dir.ok_or_else(|| {
        bad("a relative name needs the FMU's resources/ folder, and the importer gave no fmuResourceLocation".into())
    })?;
    let root = dir
        .canonicalize()
        .map_err(|e| bad(format!("the FMU's resources/ folder cannot be opened: {}", io_reason(&e))))?;
    let full = root
        .join(path)
        .canonicalize()
        .map_err(|e| Error::urdf(&label, "file", format!("cannot be read: {}", io_reason(&e))))?;
    if !full.starts_with(&root) {
        return Err(bad(
            "resolves (through a symbolic link) to a file outside the FMU's resources/ folder, which relative names \
             may not leave"
                .into(),
        ));
    }
    check_regular(&full, &label)?;
    Ok(full)
}

/// Reads a URDF file by the rule of this module: a regular file, opened without blocking,
/// at most [`MAX_URDF_BYTES`] bytes, UTF-8. `label` names it in errors.
pub fn read_urdf_file(path: &Path, label: &str) -> Result<String> {
    let fail = |reason: String| Error::urdf(label, "file", reason);
    // A first look before opening, so that a device is not even opened (opening some has side
    // effects); the check that counts is the one on the handle below.
    check_regular(path, label)?;
    let file = open_nonblocking(path).map_err(|e| fail(format!("cannot be read: {}", io_reason(&e))))?;
    let meta = file.metadata().map_err(|e| fail(format!("cannot be read: {}", io_reason(&e))))?;
    if !meta.file_type().is_file() {
        return Err(fail(format!("is {}, not a regular file", kind(&meta.file_type()))));
    }
    let announced = meta.len();
    if announced > MAX_URDF_BYTES as u64 {
        return Err(fail(too_large(usize::try_from(announced).unwrap_or(usize::MAX))));
    }
    let mut buf = Vec::with_capacity(usize::try_from(announced).unwrap_or(0).min(MAX_URDF_BYTES) + 1);
    file.take(MAX_URDF_BYTES as u64 + 1)
        .read_to_end(&mut buf)
        .map_err(|e| fail(format!("cannot be read: {}", io_reason(&e))))?;
    if buf.len() > MAX_URDF_BYTES {
        return Err(fail(format!("more than the limit of {MAX_URDF_BYTES} bytes (16 MiB)")));
    }
    String::from_utf8(buf).map_err(|e| {
        Error::urdf(
            label,
            "XML",
            format!("not a URDF: not UTF-8 text (invalid byte at offset {})", e.utf8_error().valid_up_to()),
        )
    })
}

fn check_regular(path: &Path, label: &str) -> Result<()> {
    let meta = std::fs::metadata(path)
        .map_err(|e| Error::urdf(label, "file", format!("cannot be read: {}", io_reason(&e))))?;
    if meta.file_type().is_file() {
        Ok(())
    } else {
        Err(Error::urdf(label, "file", format!("is {}, not a regular file", kind(&meta.file_type()))))
    }
}

#[cfg(unix)]
fn open_nonblocking(path: &Path) -> std::io::Result<File> {
    use std::os::unix::fs::OpenOptionsExt;
    // O_NONBLOCK: opening a FIFO does not wait for a writer, and a read that would wait fails
    // (EAGAIN) instead; O_NOCTTY: a terminal never becomes the process's controlling tty.
    std::fs::OpenOptions::new().read(true).custom_flags(libc::O_NONBLOCK | libc::O_NOCTTY).open(path)
}

#[cfg(not(unix))]
fn open_nonblocking(path: &Path) -> std::io::Result<File> {
    File::open(path)
}

fn kind(t: &std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() {
        "a directory"
    } else if t.is_symlink() {
        "a symbolic link"
    } else {
        "a special file"
    }
}

/// The OS error without the `(os error N)` suffix, which tells a user nothing.
fn io_reason(e: &std::io::Error) -> String {
    let s = e.to_string();
    match s.find(" (os error") {
        Some(i) => s[..i].to_string(),
        None => s,
    }
}
