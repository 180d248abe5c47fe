//! The mesh files that a URDF's `<visual>` and `<collision>` elements reference, found and packed
//! into the FMU's `resources/` for the replay page (docs/replay.md); the dynamics never read them.
//!
//! A reference `package://NAME/REST` is looked up in a folder NAME at or above the URDF's folder
//! (the folder itself or an ancestor named NAME, or a folder NAME inside one of them), then in
//! `ROS_PACKAGE_PATH` (each entry, or its sub-folder NAME); a plain relative path is taken from
//! the URDF's folder. REST may not leave its folder: no `..`, no absolute path, and the file
//! found, symbolic links resolved, must lie inside the folder it was looked up in. Absolute
//! paths and other URLs (`file://`, `http://`) are not packed. Only regular STL and OBJ files
//! (what the page reads) of at most [`MAX_MESH_BYTES`] each, [`MAX_MESHES`] and
//! [`MAX_TOTAL_BYTES`] in all, are packed. Each packed file is `meshes/<index>-<file name>`, and
//! `resources/meshes.tsv` maps every packed reference to it; a reference not there is drawn as
//! a capsule.

use std::collections::BTreeSet;
use std::path::{Component, Path, PathBuf};

pub const MAX_MESH_BYTES: u64 = 32 << 20;
pub const MAX_TOTAL_BYTES: u64 = 128 << 20;
pub const MAX_MESHES: usize = 512;
/// The arm folder's and the FMU's `resources/` table of packed meshes.
pub const MANIFEST: &str = "meshes.tsv";

/// A reference and the file it resolved to, packed as `packed` (relative to `resources/`).
#[derive(Debug, Clone, PartialEq)]
pub struct Found {
    pub reference: String,
    pub file: PathBuf,
    pub packed: String,
    pub bytes: u64,
}

/// Every mesh reference of a URDF: packed, or missing with the reason.
#[derive(Debug, Default, PartialEq)]
pub struct Meshes {
    pub found: Vec<Found>,
    pub missing: Vec<(String, String)>,
}

/// The `filename` of every `<mesh>` of the URDF text, once each, in document order.
pub fn references(text: &str) -> Result<Vec<String>, String> {
    let robot = urdf_rs::read_from_string(text).map_err(|e| format!("reading the URDF's meshes: {e}"))?;
    let mut seen = BTreeSet::new();
    let mut out = Vec::new();
    for link in &robot.links {
        let geometries = link.visual.iter().map(|v| &v.geometry).chain(link.collision.iter().map(|c| &c.geometry));
        for g in geometries {
            if let urdf_rs::Geometry::Mesh { filename, .. } = g {
                if seen.insert(filename.clone()) {
                    out.push(filename.clone());
                }
            }
        }
    }
    Ok(out)
}

/// The folders a reference is looked up in, and the path inside them.
fn search(reference: &str, urdf_dir: &Path, ros_package_path: &[PathBuf]) -> Result<(Vec<PathBuf>, String), String> {
    if let Some(rest) = reference.strip_prefix("package://") {
        let (name, rest) = rest.split_once('/').ok_or("package:// without a path in the package")?;
        if name.is_empty()
            || name.starts_with('.')
            || !name.chars().all(|c| c.is_ascii_alphanumeric() || "._-".contains(c))
        {
            return Err(format!("package name {name:?} is not a plain name"));
        }
        let mut roots = Vec::new();
        for a in urdf_dir.ancestors() {
            if a.file_name().is_some_and(|n| n == name) {
                roots.push(a.to_path_buf());
            }
            if a.join(name).is_dir() {
                roots.push(a.join(name));
            }
        }
        for p in ros_package_path {
            if p.file_name().is_some_and(|n| n == name) {
                roots.push(p.clone());
            }
            if p.join(name).is_dir() {
                roots.push(p.join(name));
            }
        }
        return Ok((roots, rest.to_string()));
    }
    if reference.contains("://") || Path::new(reference).is_absolute() {
        return Err("an absolute path or a URL: not packed (give it relative to the URDF, or as package://)".into());
    }
    Ok((vec![urdf_dir.to_path_buf()], reference.to_string()))
}

/// The file `reference` names, resolved as the module doc says, with its size.
pub fn resolve(reference: &str, urdf_dir: &Path, ros_package_path: &[PathBuf]) -> Result<(PathBuf, u64), String> {
    let (roots, rest) = search(reference, urdf_dir, ros_package_path)?;
    let rel = Path::new(&rest);
    if rest.is_empty() || !rel.components().all(|c| matches!(c, Component::Normal(_) | Component::CurDir)) {
        return Err("the path leaves its folder ('..' or absolute): not packed".into());
    }
    let ext = rel.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    if ext != "stl" && ext != "obj" {
        return Err(format!("a .{ext} file: the replay reads STL and OBJ"));
    }
    if roots.is_empty() {
        return Err("no folder of that package at or above the URDF's folder, nor in ROS_PACKAGE_PATH".into());
    }
    for root in &roots {
        let Ok(file) = root.join(rel).canonicalize() else { continue };
        let Ok(inside) = root.canonicalize() else { continue };
        if !file.starts_with(&inside) {
            return Err(format!("{} leads outside {} (a link): not packed", file.display(), inside.display()));
        }
        let meta = std::fs::metadata(&file).map_err(|e| format!("{}: {e}", file.display()))?;
        if !meta.is_file() {
            return Err(format!("{} is not a regular file", file.display()));
        }
        if meta.len() > MAX_MESH_BYTES {
            return Err(format!("{} has {} bytes, more than {MAX_MESH_BYTES}", file.display(), meta.len()));
        }
        return Ok((file, meta.len()));
    }
    let looked: Vec<String> = roots.iter().map(|r| r.display().to_string()).collect();
    Err(format!("not found in {}", looked.join(", ")))
}

/// A file name safe to pack: its letters, digits, '.', '_' and '-' (others '_'), at most 64.
fn plain(file: &Path) -> String {
    let name = file.file_name().and_then(|n| n.to_str()).unwrap_or("mesh");
    name.chars().map(|c| if c.is_ascii_alphanumeric() || "._-".contains(c) { c } else { '_' }).take(64).collect()
}

/// Every mesh reference of URDF `text` (the file `urdf`), resolved and bounded.
pub fn collect(text: &str, urdf: &Path, ros_package_path: &[PathBuf]) -> Result<Meshes, String> {
    let dir = urdf.parent().map(Path::to_path_buf).unwrap_or_default();
    let dir = if dir.as_os_str().is_empty() { PathBuf::from(".") } else { dir };
    let mut out = Meshes::default();
    let mut total = 0u64;
    for reference in references(text)? {
        match resolve(&reference, &dir, ros_package_path) {
            Ok(_) if out.found.len() >= MAX_MESHES => {
                out.missing.push((reference, format!("more than {MAX_MESHES} meshes")))
            }
            Ok((_, bytes)) if total + bytes > MAX_TOTAL_BYTES => {
                out.missing.push((reference, format!("over {MAX_TOTAL_BYTES} bytes of meshes in all")))
            }
            Ok((file, bytes)) => {
                total += bytes;
                let packed = format!("meshes/{}-{}", out.found.len(), plain(&file));
                out.found.push(Found { reference, file, packed, bytes });
            }
            Err(reason) => out.missing.push((reference, reason)),
        }
    }
    Ok(out)
}

/// `ROS_PACKAGE_PATH` as folders.
pub fn ros_package_path() -> Vec<PathBuf> {
    std::env::var_os("ROS_PACKAGE_PATH").map(|v| std::env::split_paths(&v).collect()).unwrap_or_default()
}

/// Copies the found meshes into `dir/meshes/` and writes `dir/meshes.tsv` (both removed first,
/// and not written when no mesh was found).
pub fn write(meshes: &Meshes, dir: &Path) -> Result<(), String> {
    let folder = dir.join("meshes");
    let manifest = dir.join(MANIFEST);
    for stale in [&folder] {
        if stale.exists() {
            std::fs::remove_dir_all(stale).map_err(|e| format!("{}: {e}", stale.display()))?;
        }
    }
    if manifest.exists() {
        std::fs::remove_file(&manifest).map_err(|e| format!("{}: {e}", manifest.display()))?;
    }
    if meshes.found.is_empty() {
        return Ok(());
    }
    std::fs::create_dir_all(&folder).map_err(|e| format!("{}: {e}", folder.display()))?;
    let mut table =
        String::from("# the URDF's mesh reference, then the file packed under resources/ (docs/replay.md)\n");
    for f in &meshes.found {
        if f.reference.contains(['\t', '\n']) {
            continue;
        }
        let to = dir.join(&f.packed);
        std::fs::copy(&f.file, &to).map_err(|e| format!("{} -> {}: {e}", f.file.display(), to.display()))?;
        table.push_str(&format!("{}\t{}\n", f.reference, f.packed));
    }
    std::fs::write(&manifest, table).map_err(|e| format!("{}: {e}", manifest.display()))
}

/// What the build says of the meshes: one line of what it packed, one warning naming every
/// reference it did not.
pub fn report(meshes: &Meshes) -> Vec<String> {
    let mut lines = Vec::new();
    if !meshes.found.is_empty() {
        let bytes: u64 = meshes.found.iter().map(|f| f.bytes).sum();
        let list: Vec<String> =
            meshes.found.iter().map(|f| format!("{} ({})", f.reference, f.file.display())).collect();
        lines.push(format!(
            "meshes: {} packed into resources/meshes/ ({bytes} bytes): {}",
            meshes.found.len(),
            list.join(", ")
        ));
    }
    if !meshes.missing.is_empty() {
        let list: Vec<String> = meshes.missing.iter().map(|(r, why)| format!("{r} ({why})")).collect();
        lines.push(format!(
            "warning: {} mesh file(s) not packed, the replay draws their links as capsules: {}",
            meshes.missing.len(),
            list.join("; ")
        ));
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    fn urdf(meshes: &[&str]) -> String {
        let visuals: String =
            meshes.iter().map(|m| format!("<visual><geometry><mesh filename=\"{m}\"/></geometry></visual>")).collect();
        format!("<robot name=\"r\"><link name=\"base\">{visuals}</link></robot>")
    }

    /// A package found above the URDF's folder and through ROS_PACKAGE_PATH, a relative path,
    /// and every escape refused, each with its reason.
    #[test]
    fn meshes_are_found_in_their_packages_and_never_outside() {
        let tmp = std::env::temp_dir().join(format!("ffs-meshes-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&tmp);
        let pkg = tmp.join("ws").join("my_arm");
        std::fs::create_dir_all(pkg.join("urdf")).unwrap();
        std::fs::create_dir_all(pkg.join("meshes")).unwrap();
        std::fs::create_dir_all(tmp.join("ros").join("other_pkg")).unwrap();
        std::fs::write(pkg.join("meshes").join("a.stl"), b"solid a\nendsolid a\n").unwrap();
        std::fs::write(pkg.join("urdf").join("b.obj"), b"v 0 0 0\n").unwrap();
        std::fs::write(pkg.join("urdf").join("c.dae"), b"<COLLADA/>").unwrap();
        std::fs::write(tmp.join("ros").join("other_pkg").join("d.STL"), b"solid d\n").unwrap();
        std::fs::write(tmp.join("secret.stl"), b"solid s\n").unwrap();
        #[cfg(unix)]
        std::os::unix::fs::symlink(tmp.join("secret.stl"), pkg.join("meshes").join("link.stl")).unwrap();
        let text = urdf(&[
            "package://my_arm/meshes/a.stl",
            "b.obj",
            "package://other_pkg/d.STL",
            "package://my_arm/../secret.stl",
            "../../secret.stl",
            "/etc/passwd.stl",
            "file:///etc/x.stl",
            "c.dae",
            "package://nowhere/x.stl",
            "package://my_arm/meshes/link.stl",
            "package://my_arm/meshes/a.stl",
        ]);
        let m = collect(&text, &pkg.join("urdf").join("arm.urdf"), &[tmp.join("ros")]).unwrap();
        let found: Vec<&str> = m.found.iter().map(|f| f.reference.as_str()).collect();
        assert_eq!(found, ["package://my_arm/meshes/a.stl", "b.obj", "package://other_pkg/d.STL"], "{m:?}");
        assert_eq!(m.found[0].packed, "meshes/0-a.stl");
        assert_eq!(m.found[2].packed, "meshes/2-d.STL");
        let why = |r: &str| m.missing.iter().find(|(x, _)| x == r).map(|(_, w)| w.clone()).unwrap();
        assert!(why("package://my_arm/../secret.stl").contains("leaves its folder"));
        assert!(why("../../secret.stl").contains("leaves its folder"));
        assert!(why("/etc/passwd.stl").contains("absolute path"));
        assert!(why("file:///etc/x.stl").contains("absolute path or a URL"));
        assert!(why("c.dae").contains("reads STL and OBJ"));
        assert!(why("package://nowhere/x.stl").contains("no folder of that package"));
        #[cfg(unix)]
        assert!(why("package://my_arm/meshes/link.stl").contains("leads outside"));
        let lines = report(&m);
        assert_eq!(lines.len(), 2);
        assert!(lines[1].starts_with("warning: ") && lines[1].contains("c.dae"), "{lines:?}");
        // Written: the files and the table; a build without meshes removes them.
        let dir = tmp.join("arm");
        write(&m, &dir).unwrap();
        let table = std::fs::read_to_string(dir.join(MANIFEST)).unwrap();
        assert!(table.contains("b.obj\tmeshes/1-b.obj\n"), "{table}");
        assert_eq!(std::fs::read(dir.join("meshes/0-a.stl")).unwrap(), b"solid a\nendsolid a\n");
        write(&Meshes::default(), &dir).unwrap();
        assert!(!dir.join(MANIFEST).exists() && !dir.join("meshes").exists());
        std::fs::remove_dir_all(&tmp).unwrap();
    }
}
