//! `Fmu::load` on broken FMUs: each failure is its own error, and its message names what is wrong.

use fmi2::import::{Fmu, ImportError};
use std::io::Write;
use std::path::{Path, PathBuf};
use zip::write::SimpleFileOptions;

/// A Co-Simulation model description with model identifier `x`.
const CS_XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="broken" guid="{0}" author="someone">
  <CoSimulation modelIdentifier="x"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input"><Real start="0"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure/>
</fmiModelDescription>
"#;

/// Writes a zip with these (name, content) entries into a fresh temporary directory.
fn zip_with(entries: &[(&str, &[u8])]) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("test.fmu");
    let file = std::fs::File::create(&path).expect("create");
    let mut zip = zip::ZipWriter::new(file);
    for (name, content) in entries {
        zip.start_file(*name, SimpleFileOptions::default()).expect("start entry");
        zip.write_all(content).expect("write entry");
    }
    zip.finish().expect("finish zip");
    (dir, path)
}

fn load_err(path: &Path) -> (ImportError, String) {
    match Fmu::load(path) {
        Ok(fmu) => panic!("{} loaded: {fmu:?}", path.display()),
        Err(e) => {
            let msg = e.to_string();
            (e, msg)
        }
    }
}

#[test]
fn missing_file() {
    let (e, msg) = load_err(Path::new("/nonexistent/dir/nothing.fmu"));
    assert!(matches!(e, ImportError::Open { .. }), "{e:?}");
    assert!(msg.contains("/nonexistent/dir/nothing.fmu") && msg.contains("cannot open"), "{msg}");
}

#[test]
fn not_a_zip() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("text.fmu");
    std::fs::write(&path, "this is not a zip archive").expect("write");
    let (e, msg) = load_err(&path);
    assert!(matches!(e, ImportError::NotAZip { .. }), "{e:?}");
    assert!(msg.contains("text.fmu") && msg.contains("not a zip"), "{msg}");
}

#[test]
fn zip_without_model_description() {
    let (_dir, path) = zip_with(&[("documentation/index.html", b"<html/>")]);
    let (e, msg) = load_err(&path);
    assert!(matches!(e, ImportError::MissingModelDescription { .. }), "{e:?}");
    assert!(msg.contains("test.fmu") && msg.contains("modelDescription.xml"), "{msg}");
}

#[test]
fn model_description_that_is_not_xml() {
    let (_dir, path) = zip_with(&[("modelDescription.xml", b"<fmiModelDescription fmiVersion=")]);
    let (e, msg) = load_err(&path);
    assert!(matches!(e, ImportError::ModelDescription { .. }), "{e:?}");
    assert!(msg.contains("modelDescription.xml") && msg.contains("XML"), "{msg}");
}

#[test]
fn model_description_missing_a_required_attribute() {
    let xml = CS_XML.replace(r#"valueReference="0" "#, "");
    let (_dir, path) = zip_with(&[("modelDescription.xml", xml.as_bytes())]);
    let (_, msg) = load_err(&path);
    assert!(msg.contains("valueReference") && msg.contains("`u`"), "{msg}");
}

#[test]
fn fmi3_is_named_as_such() {
    let xml = r#"<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="t"><CoSimulation modelIdentifier="m"/></fmiModelDescription>"#;
    let (_dir, path) = zip_with(&[("modelDescription.xml", xml.as_bytes())]);
    let (e, msg) = load_err(&path);
    assert!(matches!(e, ImportError::UnsupportedVersion { .. }), "{e:?}");
    assert!(msg.contains("3.0"), "{msg}");
}

#[test]
fn model_exchange_only() {
    let xml = CS_XML.replace("<CoSimulation", "<ModelExchange");
    let (_dir, path) = zip_with(&[("modelDescription.xml", xml.as_bytes())]);
    let (e, msg) = load_err(&path);
    assert!(matches!(e, ImportError::NotCoSimulation { .. }), "{e:?}");
    assert!(msg.contains("broken") && msg.contains("CoSimulation"), "{msg}");
}

#[test]
fn missing_binary_lists_the_platforms_present() {
    let (_dir, path) = zip_with(&[
        ("modelDescription.xml", CS_XML.as_bytes()),
        ("binaries/win64/x.dll", b"MZ"),
        ("binaries/darwin64/x.dylib", b"\xcf\xfa"),
    ]);
    let (e, msg) = load_err(&path);
    assert!(matches!(e, ImportError::MissingBinary { .. }), "{e:?}");
    assert!(msg.contains("binaries/linux64/x.so") && msg.contains("win64") && msg.contains("darwin64"), "{msg}");

    let (_dir, path) = zip_with(&[("modelDescription.xml", CS_XML.as_bytes())]);
    let (_, msg) = load_err(&path);
    assert!(msg.contains("binaries/linux64/x.so") && msg.contains("no binaries"), "{msg}");
}

#[test]
fn binary_that_is_not_a_library() {
    let (_dir, path) = zip_with(&[("modelDescription.xml", CS_XML.as_bytes()), ("binaries/linux64/x.so", b"garbage")]);
    let (e, msg) = load_err(&path);
    assert!(matches!(e, ImportError::LoadLibrary { .. }), "{e:?}");
    assert!(msg.contains("binaries/linux64/x.so") && msg.contains("broken"), "{msg}");
}

#[test]
fn binary_missing_symbols_names_them_all() {
    // Any real shared library that is not an FMU: the C maths library.
    let libm = [
        "/lib/x86_64-linux-gnu/libm.so.6",
        "/usr/lib/x86_64-linux-gnu/libm.so.6",
        "/lib64/libm.so.6",
        "/usr/lib64/libm.so.6",
    ]
    .into_iter()
    .find(|p| Path::new(p).is_file())
    .expect("libm.so.6 on this machine");
    let bytes = std::fs::read(libm).expect("read libm");
    let (_dir, path) = zip_with(&[("modelDescription.xml", CS_XML.as_bytes()), ("binaries/linux64/x.so", &bytes)]);
    let (e, msg) = load_err(&path);
    match &e {
        ImportError::MissingSymbols { missing, .. } => {
            assert_eq!(missing.len(), fmi2::sys::CO_SIMULATION_FUNCTIONS.len(), "one error naming every function")
        }
        other => panic!("expected MissingSymbols, got {other:?}"),
    }
    assert!(
        msg.contains("fmi2DoStep") && msg.contains("fmi2Instantiate") && msg.contains("fmi2GetStringStatus"),
        "{msg}"
    );
    assert!(msg.contains("broken") && msg.contains("test.fmu"), "{msg}");
}

#[test]
fn zip_slip_entries_are_refused() {
    for evil in ["../evil.txt", "/etc/evil.txt", "resources/../../evil.txt"] {
        let (dir, path) = zip_with(&[("modelDescription.xml", CS_XML.as_bytes()), (evil, b"owned")]);
        let (e, msg) = load_err(&path);
        assert!(matches!(e, ImportError::UnsafeEntry { .. }), "{evil}: {e:?}");
        assert!(msg.contains(evil), "{msg}");
        assert!(!dir.path().join("evil.txt").exists() && !Path::new("/etc/evil.txt").exists());
    }
}
