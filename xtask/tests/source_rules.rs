//! Rules of the workspace's sources that the compiler does not check.
//!
//! - `unsafe` lives only in `crates/fmi2`, the FMI layer: the physics, the control and the master are
//!   safe Rust (every file of the workspace, tests and benches included).
//! - The cell's interface has one home, `crates/cell-interface`: no `src/` file elsewhere spells one of
//!   its variable names in a string literal (a crate that wrote `"cutter.tau[{}]"` itself would keep the
//!   old name when the interface changes). Tests (`tests/`, `benches/`, the `#[cfg(test)]` module that
//!   ends a file) may spell names: they check the interface from outside.
//! - Every integration test file runs: in a crate whose tests are one binary (`tests/suite.rs`,
//!   docs/testing.md), each `tests/*.rs` file is a module of it or a `[[test]]` of its own.

use std::path::{Path, PathBuf};
use xtask::source::{lines_with_word, pieces, Piece};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for e in entries.flatten() {
        let (p, name) = (e.path(), e.file_name().to_string_lossy().into_owned());
        if p.is_dir() {
            if !name.starts_with('.') && name != "target" {
                rust_files(&p, out);
            }
        } else if name.ends_with(".rs") {
            out.push(p);
        }
    }
}

fn workspace_files() -> (PathBuf, Vec<PathBuf>) {
    let root = xtask::workspace_root();
    let mut files = Vec::new();
    rust_files(&root, &mut files);
    assert!(files.len() > 100, "found only {} source files under {}", files.len(), root.display());
    (root, files)
}

#[test]
fn unsafe_code_is_only_in_the_fmi_layer() {
    let (root, files) = workspace_files();
    let mut found = Vec::new();
    for f in files.iter().filter(|f| !f.starts_with(root.join("crates/fmi2"))) {
        for line in lines_with_word(&std::fs::read_to_string(f).unwrap_or_default(), "unsafe") {
            found.push(format!("{}:{line}", f.strip_prefix(&root).unwrap_or(f).display()));
        }
    }
    assert!(found.is_empty(), "`unsafe` outside crates/fmi2:\n{}", found.join("\n"));
}

/// Pieces that only a name of the interface contains.
const PIECES: &[&str] = &[
    ".tau[",
    ".q[",
    ".qd[",
    ".q0[",
    "wrench[",
    "link[",
    "depth[",
    "knife.",
    "target.",
    "guide.",
    "duration.",
    "meat.energy",
];
/// Names that are whole literals (optionally after `plant.` or `controller.`).
const NAMES: &[&str] = &[
    "links_intact",
    "local_update",
    "camera_period",
    "cutter.q",
    "cutter.qd",
    "cutter.tau",
    "cutter.q0",
    "puller.q",
    "puller.qd",
    "puller.tau",
    "puller.q0",
    "puller.wrench",
];
/// Names that are common words (JSON keys, labels): flagged only after `plant.` or `controller.`.
const WORD_NAMES: &[&str] = &["opening", "passage", "phase", "passages"];

/// A literal that spells a name: no whitespace (descriptions and messages may mention names in prose)
/// and a piece or a whole name of the interface.
fn spells_a_name(lit: &str) -> bool {
    let unprefixed = lit.strip_prefix("plant.").or_else(|| lit.strip_prefix("controller."));
    let word = unprefixed.unwrap_or(lit);
    !lit.contains(char::is_whitespace)
        && (PIECES.iter().any(|p| lit.contains(p))
            || NAMES.contains(&word)
            || unprefixed.is_some_and(|w| WORD_NAMES.contains(&w)))
}

#[test]
fn the_cells_variable_names_are_spelled_only_in_the_interface_crate() {
    let (root, files) = workspace_files();
    let interface = root.join("crates/cell-interface");
    let mut found = Vec::new();
    for f in files.iter().filter(|f| !f.starts_with(&interface) && f.components().any(|c| c.as_os_str() == "src")) {
        let text = std::fs::read_to_string(f).unwrap_or_default();
        // a file's unit tests (its `#[cfg(test)]` module, at the end) are tests too
        let code = text.split("\n#[cfg(test)]").next().unwrap_or_default();
        for p in pieces(code) {
            if let Piece::Str(line, lit) = p {
                if spells_a_name(&lit) {
                    found.push(format!("{}:{line}: {lit:?}", f.strip_prefix(&root).unwrap_or(f).display()));
                }
            }
        }
    }
    assert!(
        found.is_empty(),
        "names of the cell's interface spelled outside crates/cell-interface (use cell_interface::names):\n{}",
        found.join("\n")
    );
}

#[test]
fn the_name_rule_tells_names_from_prose() {
    for name in [
        "{robot}.tau[{}]",
        "plant.link[{k}].x",
        "controller.phase",
        "links_intact",
        "plant.puller.wrench[*]",
        "cutter.q0",
    ] {
        assert!(spells_a_name(name), "{name}");
    }
    for prose in [
        "the opening of the layer",
        "link[k].x/y/z are held (0: every point)",
        "phase_cut",
        "guide",
        "passage",
        "phase",
    ] {
        assert!(!spells_a_name(prose), "{prose}");
    }
}

#[test]
fn every_integration_test_file_is_in_a_test_binary() {
    let root = xtask::workspace_root();
    let mut suites = Vec::new();
    for dir in ["crates", "tests", "."] {
        for e in std::fs::read_dir(root.join(dir)).into_iter().flatten().flatten() {
            if e.path().join("tests/suite.rs").is_file() {
                suites.push(e.path());
            }
        }
    }
    assert!(suites.len() >= 7, "found only {} crates with tests/suite.rs", suites.len());
    let mut missing = Vec::new();
    for krate in &suites {
        let suite = std::fs::read_to_string(krate.join("tests/suite.rs")).unwrap_or_default();
        let manifest = std::fs::read_to_string(krate.join("Cargo.toml")).unwrap_or_default();
        assert!(
            manifest.contains("autotests = false"),
            "{}: tests/suite.rs without autotests = false",
            krate.display()
        );
        for e in std::fs::read_dir(krate.join("tests")).into_iter().flatten().flatten() {
            let name = e.file_name().to_string_lossy().into_owned();
            let Some(module) = name.strip_suffix(".rs") else { continue };
            let in_suite = suite.lines().any(|l| l.trim() == format!("mod {module};"));
            let own_target = manifest.contains(&format!("path = \"tests/{name}\""));
            if !(in_suite || own_target) {
                missing.push(krate.join("tests").join(&name));
            }
        }
    }
    assert!(missing.is_empty(), "test files in no test binary (add `mod NAME;` to tests/suite.rs): {missing:?}");
}
