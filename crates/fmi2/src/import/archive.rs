//! Unpacking an `.fmu` (a zip archive) into a directory, refusing entries that would land outside it.

use super::ImportError;
use std::fs::{self, File};
use std::io;
use std::path::Path;

/// Extracts every entry of the archive at `path` into `into`.
///
/// Entry names with an absolute path or a `..` component are refused (zip-slip), not skipped: an FMU that
/// contains one is broken or hostile. Symbolic links are written as regular files holding the link text,
/// so no entry can point outside `into` either.
pub(crate) fn extract(path: &Path, into: &Path) -> Result<(), ImportError> {
    let file = File::open(path).map_err(|source| ImportError::Open { path: path.to_owned(), source })?;
    let mut archive =
        zip::ZipArchive::new(file).map_err(|source| ImportError::NotAZip { path: path.to_owned(), source })?;
    let extract_error = |reason: String| ImportError::Extract { path: path.to_owned(), reason };
    for i in 0..archive.len() {
        let mut entry = archive.by_index(i).map_err(|e| extract_error(format!("entry #{i}: {e}")))?;
        let Some(relative) = entry.enclosed_name() else {
            return Err(ImportError::UnsafeEntry { path: path.to_owned(), entry: entry.name().to_owned() });
        };
        let target = into.join(&relative);
        let io_error = |e: io::Error| extract_error(format!("{}: {e}", relative.display()));
        if entry.is_dir() {
            fs::create_dir_all(&target).map_err(io_error)?;
            continue;
        }
        if let Some(parent) = target.parent() {
            fs::create_dir_all(parent).map_err(io_error)?;
        }
        let mut out = File::create(&target).map_err(io_error)?;
        io::copy(&mut entry, &mut out).map_err(io_error)?;
    }
    Ok(())
}
