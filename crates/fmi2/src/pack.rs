//! Writing an FMU archive: `modelDescription.xml`, `binaries/linux64/<id>.so` and `resources/`.

use std::fs::File;
use std::io::{Read, Write};
use std::path::Path;
use zip::write::SimpleFileOptions;

/// Errors while packing, each naming the file concerned.
#[derive(Debug, thiserror::Error)]
pub enum PackError {
    #[error("{path}: {source}")]
    Io { path: String, source: std::io::Error },
    #[error("{path}: {source}")]
    Zip { path: String, source: zip::result::ZipError },
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> PackError + '_ {
    move |source| PackError::Io { path: path.display().to_string(), source }
}

/// Writes `out` (a `.fmu`) from the model description text, the shared library and an optional folder
/// whose files go under `resources/` (recursively, in sorted order so the archive is reproducible).
pub fn write_fmu(
    out: &Path,
    model_identifier: &str,
    model_description: &str,
    library: &Path,
    resources: Option<&Path>,
) -> Result<(), PackError> {
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
    }
    let file = File::create(out).map_err(io(out))?;
    let zerr = |source| PackError::Zip { path: out.display().to_string(), source };
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    zip.start_file("modelDescription.xml", opts).map_err(zerr)?;
    zip.write_all(model_description.as_bytes()).map_err(io(out))?;
    let mut lib = Vec::new();
    File::open(library).map_err(io(library))?.read_to_end(&mut lib).map_err(io(library))?;
    zip.start_file(format!("binaries/linux64/{model_identifier}.so"), opts.unix_permissions(0o755)).map_err(zerr)?;
    zip.write_all(&lib).map_err(io(out))?;
    if let Some(dir) = resources {
        add_dir(&mut zip, dir, "resources", opts, out)?;
    } else {
        zip.add_directory("resources/", opts).map_err(zerr)?;
    }
    zip.finish().map_err(zerr)?;
    Ok(())
}

/// Whether the FMU archive `fmu` carries exactly the shared library `library` as its
/// `binaries/linux64/<model_identifier>.so` (false when either cannot be read). A modification time says
/// only which file is newer; this also tells a release FMU from one packed from another build of the same
/// sources (the test suite packs dev-profile builds to the same place).
pub fn holds_library(fmu: &Path, model_identifier: &str, library: &Path) -> bool {
    let (Ok(file), Ok(lib)) = (File::open(fmu), std::fs::read(library)) else { return false };
    let Ok(mut zip) = zip::ZipArchive::new(file) else { return false };
    let Ok(mut entry) = zip.by_name(&format!("binaries/linux64/{model_identifier}.so")) else { return false };
    if entry.size() != lib.len() as u64 {
        return false;
    }
    let mut packed = Vec::with_capacity(lib.len());
    entry.read_to_end(&mut packed).is_ok() && packed == lib
}

fn add_dir(
    zip: &mut zip::ZipWriter<File>,
    dir: &Path,
    prefix: &str,
    opts: SimpleFileOptions,
    out: &Path,
) -> Result<(), PackError> {
    let zerr = |source| PackError::Zip { path: out.display().to_string(), source };
    zip.add_directory(format!("{prefix}/"), opts).map_err(zerr)?;
    let mut entries: Vec<_> =
        std::fs::read_dir(dir).map_err(io(dir))?.filter_map(|e| e.ok()).map(|e| e.path()).collect();
    entries.sort();
    for p in entries {
        let name = format!("{prefix}/{}", p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default());
        if p.is_dir() {
            add_dir(zip, &p, &name, opts, out)?;
        } else {
            let mut bytes = Vec::new();
            File::open(&p).map_err(io(&p))?.read_to_end(&mut bytes).map_err(io(&p))?;
            zip.start_file(name, opts).map_err(zerr)?;
            zip.write_all(&bytes).map_err(io(out))?;
        }
    }
    Ok(())
}

/// Reads the generated modelDescription.xml out of a library built with [`export_fmu!`](crate::export_fmu),
/// through its extra symbol `fmi2rsModelDescription`, so the packed XML is the one the code generates.
pub fn model_description_from_library(library: &Path) -> Result<String, String> {
    let name = library.display();
    // SAFETY: loading runs the library's initializers; we only load libraries this workspace built.
    let lib = unsafe { libloading::Library::new(library) }.map_err(|e| format!("{name}: cannot load: {e}"))?;
    let sym = crate::sys::MODEL_DESCRIPTION_SYMBOL.as_bytes();
    // SAFETY: the symbol, when present, has the signature `fmi2rsModelDescriptionTYPE` (export_fmu! defines it).
    let f: libloading::Symbol<crate::sys::fmi2rsModelDescriptionTYPE> = unsafe { lib.get(sym) }.map_err(|e| {
        format!("{name}: no {} symbol (not built with fmi2::export_fmu!): {e}", crate::sys::MODEL_DESCRIPTION_SYMBOL)
    })?;
    // SAFETY: returns NULL or a pointer to a NUL-terminated string that lives as long as the library.
    let p = unsafe { f() };
    if p.is_null() {
        return Err(format!("{name}: the model description could not be generated (see the FMU's tests)"));
    }
    // SAFETY: non-NULL and NUL-terminated; copied before the library is unloaded.
    let s = unsafe { std::ffi::CStr::from_ptr(p) }.to_string_lossy().into_owned();
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_archive_holds_the_library_it_was_packed_from_and_no_other() {
        let dir = std::env::temp_dir().join(format!("fmi2-pack-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let (lib, fmu) = (dir.join("libm.so"), dir.join("m.fmu"));
        let bytes: Vec<u8> = (0..70_000u32).map(|i| (i * 7 % 251) as u8).collect();
        std::fs::write(&lib, &bytes).expect("library");
        write_fmu(&fmu, "m", "<fmiModelDescription/>", &lib, None).expect("packed");
        assert!(holds_library(&fmu, "m", &lib));
        // another identifier, one byte changed, one byte more, no archive: not that library
        assert!(!holds_library(&fmu, "other", &lib));
        let mut changed = bytes.clone();
        changed[40_000] ^= 1;
        std::fs::write(&lib, &changed).expect("library");
        assert!(!holds_library(&fmu, "m", &lib));
        changed = bytes.clone();
        changed.push(0);
        std::fs::write(&lib, &changed).expect("library");
        assert!(!holds_library(&fmu, "m", &lib));
        assert!(!holds_library(&dir.join("missing.fmu"), "m", &lib));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
