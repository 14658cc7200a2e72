//! Building and packing this workspace's FMUs (used by `cargo run -p xtask` and by the master when the
//! FMUs it needs are missing or stale).
#![deny(unsafe_code)]

pub mod source;
pub mod ssp;

use std::path::{Path, PathBuf};
use std::process::Command;

/// One FMU crate of the workspace.
#[derive(Debug, Clone, Copy)]
pub struct FmuCrate {
    /// Cargo package name.
    pub package: &'static str,
    /// Model identifier: `target/fmu/<id>.fmu`, `binaries/linux64/<id>.so`, `modelDescription/<id>.xml`.
    pub id: &'static str,
    /// The library's file name stem as cargo builds it (`lib<stem>.so`).
    pub lib: &'static str,
    /// Folder (relative to the workspace) copied into the FMU's `resources/`, if any.
    pub resources: Option<&'static str>,
    /// Generates the FMU's resources before packing and returns their folder (instead of `resources`).
    pub generate_resources: Option<fn() -> Result<PathBuf, String>>,
}

/// Every FMU this workspace builds.
pub const FMUS: &[FmuCrate] = &[
    FmuCrate {
        package: "oscillator-fmu",
        id: "oscillator",
        lib: "oscillator",
        resources: None,
        generate_resources: None,
    },
    FmuCrate { package: "wide-fmu", id: "wide", lib: "wide", resources: None, generate_resources: None },
    FmuCrate { package: "arm-fmu", id: "arm", lib: "arm", resources: None, generate_resources: None },
    FmuCrate { package: "pd-fmu", id: "pd", lib: "pd", resources: None, generate_resources: None },
    FmuCrate {
        package: "controller-fmu",
        id: "controller",
        lib: "controller",
        resources: None,
        generate_resources: None,
    },
    FmuCrate {
        package: "plant-fmu",
        id: "plant",
        lib: "plant",
        resources: None,
        generate_resources: Some(plant_resources),
    },
];

/// The workspace root (this crate's parent folder).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().map(Path::to_path_buf).unwrap_or_default()
}

pub fn find(id: &str) -> Result<&'static FmuCrate, String> {
    FMUS.iter().find(|f| f.id == id || f.package == id).ok_or_else(|| {
        let known: Vec<_> = FMUS.iter().map(|f| f.id).collect();
        format!("unknown FMU `{id}`; known: {}", known.join(", "))
    })
}

/// The environment variable that selects the cargo profile the FMUs are built with: `release` (the
/// default, what users run) or `dev` (what the test suite uses: `cargo test` builds the same libraries in
/// that profile anyway, so CI compiles the workspace once instead of twice).
pub const PROFILE_VAR: &str = "FMU_PROFILE";

fn dev_profile() -> bool {
    std::env::var(PROFILE_VAR).is_ok_and(|p| p == "dev")
}

/// Builds the FMU crates' libraries (one cargo invocation for all), in release unless `FMU_PROFILE=dev`.
/// The workspace's features are unified (`crates/workspace-hack`), so this reuses every crate that an
/// earlier build (the master's, or `cargo test`'s) compiled.
pub fn build(fmus: &[&FmuCrate]) -> Result<(), String> {
    let mut cmd = cargo();
    cmd.args(["build", "--lib"]);
    if !dev_profile() {
        cmd.arg("--release");
    }
    for f in fmus {
        cmd.args(["-p", f.package]);
    }
    run(cmd, "cargo build")
}

fn cargo() -> Command {
    let mut cmd = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned()));
    cmd.current_dir(workspace_root());
    cmd
}

/// Runs `cmd` to completion; `what` names it in the error.
fn run(mut cmd: Command, what: &str) -> Result<(), String> {
    let status = cmd.status().map_err(|e| format!("cannot run {:?} ({what}): {e}", cmd.get_program()))?;
    if !status.success() {
        return Err(format!("{what} failed ({status})"));
    }
    Ok(())
}

/// The cargo profile's output folder name.
fn profile_dir() -> &'static str {
    if dev_profile() {
        "debug"
    } else {
        "release"
    }
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| workspace_root().join("target"))
}

/// The built library of an FMU crate.
pub fn library(f: &FmuCrate) -> PathBuf {
    target_dir().join(profile_dir()).join(format!("lib{}.so", f.lib))
}

/// Where the packed FMU goes.
pub fn fmu_path(f: &FmuCrate) -> PathBuf {
    target_dir().join("fmu").join(format!("{}.fmu", f.id))
}

/// The checked-in copy of the model description.
pub fn description_path(f: &FmuCrate) -> PathBuf {
    workspace_root().join("modelDescription").join(format!("{}.xml", f.id))
}

/// Packs an already built FMU crate into `target/fmu/<id>.fmu`; returns its path.
pub fn pack(f: &FmuCrate) -> Result<PathBuf, String> {
    let lib = library(f);
    let xml = fmi2::pack::model_description_from_library(&lib)?;
    let out = fmu_path(f);
    let res = match f.generate_resources {
        Some(generate) => Some(generate()?),
        None => f.resources.map(|r| workspace_root().join(r)),
    };
    fmi2::pack::write_fmu(&out, f.id, &xml, &lib, res.as_deref()).map_err(|e| e.to_string())?;
    Ok(out)
}

/// Packs an already built FMU crate unless `target/fmu/<id>.fmu` already holds its library (and, for the
/// plant, its resources are not newer); returns the FMU's path and whether it was packed. An archive
/// packed from another build of the same sources (the test suite packs dev-profile libraries to the same
/// place) does not hold the library, so a release run never times those.
pub fn pack_if_stale(f: &FmuCrate) -> Result<(PathBuf, bool), String> {
    let fmu = fmu_path(f);
    let modified = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    let resources = match f.generate_resources {
        Some(generate) => Some(generate()?),
        None => f.resources.map(|r| workspace_root().join(r)),
    };
    let inputs_newer = resources.as_deref().and_then(newest_mtime).max(modified(&library(f))) > modified(&fmu);
    if modified(&fmu).is_some() && !inputs_newer && fmi2::pack::holds_library(&fmu, f.id, &library(f)) {
        return Ok((fmu, false));
    }
    Ok((pack(f)?, true))
}

/// Writes the generated description of a built FMU crate to `modelDescription/<id>.xml`.
pub fn write_description(f: &FmuCrate) -> Result<PathBuf, String> {
    let xml = fmi2::pack::model_description_from_library(&library(f))?;
    let path = description_path(f);
    std::fs::write(&path, xml).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

/// The newest modification time of the files under `dir` (recursively).
fn newest_mtime(dir: &Path) -> Option<std::time::SystemTime> {
    let mut newest = None;
    for entry in std::fs::read_dir(dir).ok()?.flatten() {
        let p = entry.path();
        let t = if p.is_dir() { newest_mtime(&p) } else { entry.metadata().and_then(|m| m.modified()).ok() };
        newest = newest.max(t);
    }
    newest
}

/// The plant's resources: `<target>/resources/plant/meat.modes`, the meat's modal file with the default
/// mesh and mode counts, written by `meat`'s `reduce` binary unless [`modal_file_is_current`]. The
/// reduction is deterministic, so a regenerated file is identical.
pub fn plant_resources() -> Result<PathBuf, String> {
    let dir = target_dir().join("resources").join("plant");
    let file = dir.join("meat.modes");
    let meat = workspace_root().join("crates").join("meat");
    let sources =
        newest_mtime(&meat.join("src")).max(std::fs::metadata(meat.join("Cargo.toml")).and_then(|m| m.modified()).ok());
    if modal_file_is_current(&file, sources) {
        return Ok(dir);
    }
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let tmp = dir.join("meat.modes.tmp");
    // Built in the FMUs' profile; with the features unified this compiles nothing an earlier build made.
    let mut build = cargo();
    build.args(["build", "-p", "meat", "--bin", "reduce"]);
    if !dev_profile() {
        build.arg("--release");
    }
    run(build, "cargo build of the meat reducer")?;
    let mut cmd = Command::new(target_dir().join(profile_dir()).join("reduce"));
    cmd.arg("--out").arg(&tmp);
    run(cmd, "the meat reduction")?;
    std::fs::rename(&tmp, &file).map_err(|e| format!("{}: {e}", file.display()))?;
    Ok(dir)
}

/// A modal file needs no regeneration when it is no older than the meat crate's sources (`sources`: their
/// newest modification time) and this build's reader reads it: a file of another format version or one
/// whose checksum fails is written again even when it is newer.
fn modal_file_is_current(file: &Path, sources: Option<std::time::SystemTime>) -> bool {
    let written = std::fs::metadata(file).and_then(|m| m.modified()).ok();
    written.is_some() && written >= sources && meat::modal_file::ModalData::read(file).is_ok()
}

#[cfg(test)]
mod tests {
    use super::*;
    use meat::modal_file::{ModalData, MuscleData, StoredParams};

    /// A modal file the reader accepts: one kept node a muscle, no modes, no links.
    fn tiny() -> ModalData {
        let muscle = MuscleData {
            mass: 1.0,
            omega: vec![],
            kind: vec![],
            modal_mass: vec![],
            zeta: vec![],
            node_ids: vec![0],
            positions: vec![[0.0; 3]],
            shapes: vec![],
            quads: vec![],
        };
        ModalData {
            params: StoredParams::default(),
            a: muscle.clone(),
            b: muscle,
            links: vec![],
            grasp_nodes: vec![],
            grasp_weights: vec![],
            table_nodes: vec![],
            table_normal: vec![],
            description: None,
        }
    }

    /// A newer file is kept only if this build reads it: a version-1 file (what the reducer wrote before
    /// the format had a checksum) or a damaged one is regenerated; any file older than the sources is.
    #[test]
    fn a_modal_file_of_another_version_or_damaged_is_regenerated_even_when_newer() {
        let file = std::env::temp_dir().join(format!("xtask-modal-{}.modes", std::process::id()));
        let long_ago = Some(std::time::SystemTime::UNIX_EPOCH);
        assert!(!modal_file_is_current(&file, long_ago), "missing");
        let good = tiny().to_bytes();
        std::fs::write(&file, &good).expect("write");
        assert!(modal_file_is_current(&file, long_ago));
        assert!(!modal_file_is_current(&file, Some(std::time::SystemTime::now() + std::time::Duration::from_secs(60))));
        let mut v1 = good[..8].to_vec();
        v1.extend_from_slice(&1u32.to_le_bytes());
        v1.extend_from_slice(&good[36..]);
        let mut flipped = good.clone();
        *flipped.last_mut().expect("bytes") ^= 1;
        for bytes in [v1, flipped, good[..good.len() - 1].to_vec()] {
            std::fs::write(&file, &bytes).expect("write");
            assert!(!modal_file_is_current(&file, long_ago));
        }
        let _ = std::fs::remove_file(&file);
    }
}
