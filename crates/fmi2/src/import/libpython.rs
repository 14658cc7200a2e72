//! pythonfmu support. A pythonfmu binary does not link libpython but uses its symbols, expecting the host
//! to have loaded the interpreter globally (measured: without it, dlopen fails with
//! `undefined symbol: _Py_NoneStruct`). Before opening such a binary the importer opens the interpreter's
//! own libpython, by absolute path (the bare soname may resolve to another Python), with
//! RTLD_NOW | RTLD_GLOBAL, once per process.

use libloading::os::unix::{Library, RTLD_GLOBAL, RTLD_NOW};
use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;

/// Environment variable: absolute path of the libpython to load, instead of asking `python3`.
pub const LIBPYTHON_VAR: &str = "FMI2_LIBPYTHON";
/// Environment variable: the Python interpreter to ask for its libpython (default `python3`).
pub const PYTHON_VAR: &str = "FMI2_PYTHON";

/// The process-wide libpython: loaded at most once and never unloaded, since the interpreter it holds
/// outlives any one FMU (and unloading a Python interpreter is not supported by Python).
static LIBPYTHON: OnceLock<Result<(PathBuf, Library), String>> = OnceLock::new();

/// Whether a binary uses Python's C API without being able to find it by itself: its bytes (the dynamic
/// symbol table's strings) name an interpreter symbol.
pub(crate) fn needs_libpython(binary: &[u8]) -> bool {
    const MARKERS: [&[u8]; 3] = [b"_Py_NoneStruct", b"Py_Initialize", b"PyGILState_Ensure"];
    MARKERS.iter().any(|m| memchr::memmem::find(binary, m).is_some())
}

/// Loads libpython globally if not done yet; the path it was loaded from, or why it could not be.
pub(crate) fn ensure_loaded() -> Result<PathBuf, String> {
    match LIBPYTHON.get_or_init(load) {
        Ok((path, _)) => Ok(path.clone()),
        Err(e) => Err(e.clone()),
    }
}

fn load() -> Result<(PathBuf, Library), String> {
    let candidates = match std::env::var_os(LIBPYTHON_VAR) {
        Some(p) => vec![PathBuf::from(p)],
        None => candidates_from_interpreter()?,
    };
    let mut tried = Vec::new();
    for path in candidates {
        if !path.is_file() {
            tried.push(format!("{} (no such file)", path.display()));
            continue;
        }
        // SAFETY: loading libpython runs only its ELF initializers, which do not start the interpreter;
        // the library is kept loaded for the rest of the process.
        match unsafe { Library::open(Some(&path), RTLD_NOW | RTLD_GLOBAL) } {
            Ok(lib) => return Ok((path, lib)),
            Err(e) => tried.push(format!("{}: {e}", path.display())),
        }
    }
    Err(format!("tried {}", tried.join("; ")))
}

/// The shared libpython of the interpreter on PATH (or `FMI2_PYTHON`), from its `sysconfig`.
fn candidates_from_interpreter() -> Result<Vec<PathBuf>, String> {
    let python = std::env::var(PYTHON_VAR).unwrap_or_else(|_| "python3".to_owned());
    let script = "import sysconfig as s\nfor k in ('LIBDIR','LDLIBRARY','INSTSONAME','MULTIARCH'):\n    print(s.get_config_var(k) or '')";
    let out = Command::new(&python).args(["-c", script]).output().map_err(|e| format!("cannot run {python}: {e}"))?;
    if !out.status.success() {
        return Err(format!("{python} failed: {}", String::from_utf8_lossy(&out.stderr).trim()));
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let mut lines = text.lines().map(str::trim);
    let mut field = || lines.next().unwrap_or("").to_owned();
    let (libdir, ldlibrary, instsoname, multiarch) = (field(), field(), field(), field());
    if libdir.is_empty() {
        return Err(format!("{python} reports no LIBDIR"));
    }
    let libdir = PathBuf::from(libdir);
    let mut candidates = Vec::new();
    // LDLIBRARY is the .a of a static build; INSTSONAME is then still the shared name if one exists.
    for name in [&ldlibrary, &instsoname] {
        if name.contains(".so") {
            candidates.push(libdir.join(name));
            if !multiarch.is_empty() {
                candidates.push(libdir.join(&multiarch).join(name));
            }
        }
    }
    if candidates.is_empty() {
        return Err(format!("{python} has no shared libpython (LDLIBRARY = {ldlibrary:?}, a static build?)"));
    }
    Ok(candidates)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn detection() {
        assert!(needs_libpython(b"\x7fELF....\0_Py_NoneStruct\0PyObject_Call\0"));
        assert!(!needs_libpython(b"\x7fELF....\0fmi2DoStep\0calloc\0"));
    }

    #[test]
    fn the_interpreters_libpython_loads() {
        // Skipped where no Python with a shared libpython is installed, unless the test command requires
        // every test to run (REQUIRE_ALL).
        if let (Err(why), None) = (candidates_from_interpreter(), std::env::var_os(LIBPYTHON_VAR)) {
            assert!(
                std::env::var_os("REQUIRE_ALL").is_none(),
                "no shared libpython here ({why}) and REQUIRE_ALL is set"
            );
            eprintln!("SKIPPED: no shared libpython here ({why})");
            return;
        }
        let path = ensure_loaded().expect("libpython loads");
        assert!(path.is_absolute(), "{}", path.display());
        assert_eq!(ensure_loaded().ok(), Some(path), "loaded once, same answer");
    }
}
