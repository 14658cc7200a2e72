//! The replay of a run (issue 18, docs/replay.md): `replay.glb`, the scene as an animated glTF 2.0 asset, and
//! `replay.html`, one self-contained page that plays it in a browser, both written next to `results.csv` from
//! its rows and the plant's modal file.
//!
//! - [`columns`]: the recorded rows by column, and which rows are the frames.
//! - [`surface`]: a muscle's surface mesh and its mode shapes from the modal file.
//! - [`scene`]: everything drawn, frame by frame (arms by `lwr`'s forward kinematics).
//! - [`gltf`]: the `.glb` writer.
//! - [`html`]: the page writer.
//! - [`later`]: `master replay DIR`, the replay of a run written earlier.

pub mod columns;
pub mod gltf;
pub mod html;
pub mod later;
pub mod scene;
pub mod surface;

use crate::error::{Error, Result};
use cell_interface::names::{self, Joint, Muscle, Robot, CONTROLLER, PLANT};
use meat::modal_file::ModalData;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// What a replay needs recorded (`--record` patterns): both arms' joints, the meat's modal coordinates, the
/// links' true flags (not the camera's held frames), the knife, the force sensor, the links intact, and the controller's target, guide line,
/// passage and phase.
pub fn record() -> Vec<String> {
    let joints = Robot::ALL.map(|r| names::every_joint(r, Joint::Q));
    let plant = joints
        .into_iter()
        .chain(Muscle::ALL.map(names::every_modal_coordinate))
        .chain([names::every_truth_link(names::INTACT), names::every_wrench(), names::LINKS_INTACT.to_owned()])
        .chain(names::KNIFE.map(str::to_owned));
    let controller = names::TARGET.into_iter().chain(names::GUIDE).chain([names::PASSAGE, names::PHASE]);
    plant.map(|n| format!("{PLANT}.{n}")).chain(controller.map(|n| format!("{CONTROLLER}.{n}"))).collect()
}

/// The files written and how long it took.
#[derive(Debug, Clone)]
pub struct Written {
    pub glb: PathBuf,
    pub html: PathBuf,
    pub frames: usize,
    /// Wall time to read the rows and write both files (s).
    pub seconds: f64,
}

impl std::fmt::Display for Written {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (glb, html) = (self.glb.display(), self.html.display());
        write!(f, "{glb} and {html} ({} frames, written in {:.2} s)", self.frames, self.seconds)
    }
}

/// Writes `out/replay.glb` and `out/replay.html` from `out/results.csv` and the modal file at `modal_file`.
pub fn write(out: &Path, modal_file: &Path) -> Result<Written> {
    let started = Instant::now();
    let modes = ModalData::read(modal_file).map_err(|e| Error::config(format!("{}: {e}", modal_file.display())))?;
    let mut written = write_with(out, &modes)?;
    written.seconds = started.elapsed().as_secs_f64();
    Ok(written)
}

/// As [`write`], with the modal file already read.
pub fn write_with(out: &Path, modes: &ModalData) -> Result<Written> {
    let started = Instant::now();
    let rows = columns::Columns::read(&out.join("results.csv"), scene::FPS, record())?;
    if rows.frames() == 0 {
        return Err(Error::config(format!("{}: no rows to replay", out.join("results.csv").display())));
    }
    let scene = scene::Scene::build(&rows, modes)?;
    let glb = out.join("replay.glb");
    let bytes = gltf::glb(&scene).map_err(|e| Error::config(format!("{}: {e}", glb.display())))?;
    std::fs::write(&glb, bytes).map_err(|e| Error::io(&glb, e))?;
    let html = out.join("replay.html");
    let run = out.file_name().map_or_else(|| out.display().to_string(), |n| n.to_string_lossy().into_owned());
    let title = format!("meat-cutting cell: {run}");
    let page = html::page(&scene, &title).map_err(|e| Error::config(format!("{}: {e}", html.display())))?;
    std::fs::write(&html, page).map_err(|e| Error::io(&html, e))?;
    Ok(Written { glb, html, frames: scene.frames(), seconds: started.elapsed().as_secs_f64() })
}

/// The plant's modal file: the one its `meat_file` parameter names (an absolute path, or a name under its
/// `resources/`), else the one it ships.
pub fn modal_file(fmu: &fmi2::import::Fmu, meat_file: Option<&str>) -> PathBuf {
    let resources = fmu.directory().join("resources");
    match meat_file {
        // join keeps an absolute path as it is
        Some(f) if !f.is_empty() => resources.join(f),
        _ => resources.join(names::MODAL_FILE),
    }
}
