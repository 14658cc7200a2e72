//! Building and packing this workspace's FMUs (used by `cargo run -p xtask` and by the master when the
//! FMUs it needs are missing or stale).
#![deny(unsafe_code)]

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
}

/// Every FMU this workspace builds. The plant and the controller join when their models are real.
pub const FMUS: &[FmuCrate] = &[
    FmuCrate { package: "oscillator-fmu", id: "oscillator", lib: "oscillator", resources: None },
    FmuCrate { package: "wide-fmu", id: "wide", lib: "wide", resources: None },
    FmuCrate { package: "arm-fmu", id: "arm", lib: "arm", resources: None },
    FmuCrate { package: "pd-fmu", id: "pd", lib: "pd", resources: None },
    FmuCrate { package: "controller-fmu", id: "controller", lib: "controller", resources: None },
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
pub fn build(fmus: &[&FmuCrate]) -> Result<(), String> {
    let mut cmd = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".to_owned()));
    cmd.current_dir(workspace_root()).args(["build", "--lib"]);
    if !dev_profile() {
        cmd.arg("--release");
    }
    for f in fmus {
        cmd.args(["-p", f.package]);
    }
    let status = cmd.status().map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build failed ({status})"));
    }
    Ok(())
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| workspace_root().join("target"))
}

/// The built library of an FMU crate.
pub fn library(f: &FmuCrate) -> PathBuf {
    target_dir().join(if dev_profile() { "debug" } else { "release" }).join(format!("lib{}.so", f.lib))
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
    let res = f.resources.map(|r| workspace_root().join(r));
    fmi2::pack::write_fmu(&out, f.id, &xml, &lib, res.as_deref()).map_err(|e| e.to_string())?;
    Ok(out)
}

/// Writes the generated description of a built FMU crate to `modelDescription/<id>.xml`.
pub fn write_description(f: &FmuCrate) -> Result<PathBuf, String> {
    let xml = fmi2::pack::model_description_from_library(&library(f))?;
    let path = description_path(f);
    std::fs::write(&path, xml).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}
