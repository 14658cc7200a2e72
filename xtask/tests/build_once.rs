//! Each crate compiles once: the cargo invocations of the README's commands resolve every shared
//! dependency with the same features. `cargo run --release -p master` builds the master, then the
//! xtask it runs builds the FMU libraries and the reducer; `scripts/test.sh` builds the xtask, the FMUs,
//! then `cargo test --workspace`. Cargo resolves features per invocation, so a dependency asked with
//! different features by two of them is compiled twice, with everything above it; `crates/workspace-hack`
//! asks for the union. This test fails, naming the package and the features, when a change of
//! dependencies breaks that.

use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

/// Features of every package a selection builds, as `cargo tree` resolves them.
fn features(selection: &[&str]) -> BTreeMap<String, BTreeSet<String>> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned());
    let out = Command::new(cargo)
        .current_dir(xtask::workspace_root())
        .args(["tree", "--quiet", "--locked", "--offline", "--prefix", "none", "--format", "{p} [{f}]"])
        .args(selection)
        .output()
        .expect("cargo tree runs");
    assert!(out.status.success(), "cargo tree {selection:?}: {}", String::from_utf8_lossy(&out.stderr));
    let mut map = BTreeMap::new();
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        // `name version [(path)] [features]`, with ` (*)` after a package listed before
        let line = line.trim_end_matches(" (*)");
        let Some((package, rest)) = line.rsplit_once(" [") else { continue };
        let mut words = package.split_whitespace();
        let (Some(name), Some(version)) = (words.next(), words.next()) else { continue };
        let set = rest.trim_end_matches(']').split(',').filter(|f| !f.is_empty()).map(str::to_owned).collect();
        map.insert(format!("{name} {version}"), set);
    }
    map
}

#[test]
fn every_invocation_resolves_the_features_of_the_whole_workspace() {
    let all = features(&["--workspace", "--edges", "normal,build,dev"]);
    assert!(all.len() > 50, "cargo tree listed only {} packages", all.len());
    let fmus: Vec<String> = xtask::FMUS.iter().flat_map(|f| ["-p".to_owned(), f.package.to_owned()]).collect();
    let fmus: Vec<&str> = fmus.iter().map(String::as_str).collect();
    let invocations: [(&str, &[&str]); 5] = [
        ("the master (cargo run -p master)", &["-p", "master", "--edges", "normal,build"]),
        ("the xtask (cargo run -p xtask)", &["-p", "xtask", "--edges", "normal,build"]),
        ("the FMU libraries (xtask pack)", &[&fmus[..], &["--edges", "normal,build"]].concat()),
        ("the reducer (meat --bin reduce)", &["-p", "meat", "--edges", "normal,build"]),
        ("the workspace without dev-dependencies", &["--workspace", "--edges", "normal,build"]),
    ];
    let mut differ = Vec::new();
    for (what, selection) in invocations {
        for (package, set) in features(selection) {
            if let Some(union) = all.get(&package).filter(|u| **u != set) {
                let missing: Vec<_> = union.difference(&set).collect();
                differ.push(format!("{what}: {package} lacks {missing:?}"));
            }
        }
    }
    assert!(
        differ.is_empty(),
        "features differ between builds (add them to crates/workspace-hack/Cargo.toml):\n{}",
        differ.join("\n")
    );
}
