//! Unpacking an .fmu (a zip archive) safely into a temporary folder that is removed afterwards:
//! absolute paths, `..` components, links and archives that unpack to more than a limit are
//! refused, each with a clear error, before anything is written outside the folder.

use crate::error::ImportError;
use std::fs;
use std::io::Read;
use std::path::{Component, Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// Default limit on the unpacked size of an archive \[bytes\].
pub const MAX_UNPACKED: u64 = 1 << 30;

/// A temporary folder, removed when dropped.
#[derive(Debug)]
pub struct TempDir {
    pub path: PathBuf,
    /// Removed at drop (false for a folder another process unpacked and removes).
    owned: bool,
}

static COUNTER: AtomicU64 = AtomicU64::new(0);

impl TempDir {
    pub fn new(prefix: &str) -> std::io::Result<Self> {
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.subsec_nanos());
        let path =
            std::env::temp_dir().join(format!("{prefix}-{}-{n}-{nanos}", std::process::id()));
        fs::create_dir_all(&path)?;
        Ok(TempDir { path, owned: true })
    }

    /// A folder unpacked by another process (an isolated FMU's, by the importer that started
    /// it), left in place at drop.
    pub fn borrowed(path: &Path) -> Self {
        TempDir {
            path: path.to_path_buf(),
            owned: false,
        }
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        if self.owned {
            let _ = fs::remove_dir_all(&self.path);
        }
    }
}

fn refuse(path: &Path, message: String) -> ImportError {
    ImportError::Archive {
        path: path.to_path_buf(),
        message,
    }
}

/// The checked relative path of an archive entry.
fn entry_path(archive: &Path, name: &str) -> Result<PathBuf, ImportError> {
    if name.starts_with('/')
        || name.starts_with('\\')
        || name.contains(":\\")
        || name.contains('\0')
    {
        return Err(refuse(
            archive,
            format!("entry '{name}' has an absolute path"),
        ));
    }
    let p = Path::new(name);
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::Normal(s) => out.push(s),
            Component::CurDir => {}
            Component::ParentDir => {
                return Err(refuse(
                    archive,
                    format!("entry '{name}' has a '..' component (zip-slip)"),
                ));
            }
            Component::RootDir | Component::Prefix(_) => {
                return Err(refuse(
                    archive,
                    format!("entry '{name}' has an absolute path"),
                ));
            }
        }
    }
    Ok(out)
}

/// Unpack `archive` into a new temporary folder, refusing unsafe entries and more than `limit`
/// unpacked bytes.
pub fn unpack(archive: &Path, limit: u64) -> Result<TempDir, ImportError> {
    let file = fs::File::open(archive).map_err(|e| refuse(archive, e.to_string()))?;
    unpack_from(file, archive, limit)
}

/// Unpack the archive read from `reader` (named `archive` in errors), as [`unpack`].
pub fn unpack_from<R: std::io::Read + std::io::Seek>(
    reader: R,
    archive: &Path,
    limit: u64,
) -> Result<TempDir, ImportError> {
    let mut zip = zip::ZipArchive::new(reader)
        .map_err(|e| refuse(archive, format!("not a zip archive (an .fmu is one): {e}")))?;
    // Check every entry before writing anything.
    let mut total: u64 = 0;
    let mut plan = Vec::with_capacity(zip.len());
    for i in 0..zip.len() {
        let e = zip
            .by_index_raw(i)
            .map_err(|e| refuse(archive, e.to_string()))?;
        let name = e
            .name()
            .map_err(|e| refuse(archive, format!("entry name: {e}")))?
            .to_string();
        if e.is_symlink() {
            return Err(refuse(
                archive,
                format!("entry '{name}' is a symbolic link"),
            ));
        }
        let rel = entry_path(archive, &name)?;
        total = total.saturating_add(e.size());
        if total > limit {
            return Err(refuse(
                archive,
                format!(
                    "unpacks to more than {limit} bytes (at entry '{name}'): refused as a possible zip bomb"
                ),
            ));
        }
        plan.push((i, rel, e.is_dir()));
    }
    let dir = TempDir::new("invsim-fmu").map_err(|e| refuse(archive, e.to_string()))?;
    let mut written: u64 = 0;
    for (i, rel, is_dir) in plan {
        let target = dir.path.join(&rel);
        if is_dir {
            fs::create_dir_all(&target).map_err(|e| refuse(archive, e.to_string()))?;
            continue;
        }
        if let Some(parent) = target.parent() {
            fs::create_dir_all(parent).map_err(|e| refuse(archive, e.to_string()))?;
        }
        let e = zip
            .by_index(i)
            .map_err(|e| refuse(archive, e.to_string()))?;
        let mut out = fs::File::create(&target).map_err(|e| refuse(archive, e.to_string()))?;
        // The declared size can lie: count what is really inflated.
        let mut limited = e.take(limit.saturating_sub(written).saturating_add(1));
        let n =
            std::io::copy(&mut limited, &mut out).map_err(|e| refuse(archive, e.to_string()))?;
        written += n;
        if written > limit {
            return Err(refuse(
                archive,
                format!("unpacks to more than {limit} bytes: refused as a possible zip bomb"),
            ));
        }
    }
    Ok(dir)
}

/// Read one file of an archive without unpacking the rest (e.g. modelDescription.xml).
pub fn read_entry(archive: &Path, name: &str) -> Result<Vec<u8>, ImportError> {
    let file = fs::File::open(archive).map_err(|e| refuse(archive, e.to_string()))?;
    let mut zip = zip::ZipArchive::new(file)
        .map_err(|e| refuse(archive, format!("not a zip archive: {e}")))?;
    let mut e = zip
        .by_name(name)
        .map_err(|_| refuse(archive, format!("no {name} in the archive")))?;
    let mut buf = Vec::new();
    e.by_ref()
        .take(MAX_UNPACKED)
        .read_to_end(&mut buf)
        .map_err(|e| refuse(archive, e.to_string()))?;
    Ok(buf)
}
