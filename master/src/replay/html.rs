//! `replay.html`: one self-contained page. three.js (its npm package minified into `master/assets/three/` by
//! `tests/browser/vendor_three.mjs`, checked by `tests/python/test_replay.py`) is embedded as `data:` modules
//! behind an import map, so the page needs no server and no network; the scene's numbers are little-endian
//! Float32 (indices Uint32, flags Uint8) in base64, in a JSON block that `master/assets/replay.js` reads.

use super::scene::{Scene, Solid, FPS};
use base64::engine::general_purpose::STANDARD;
use base64::Engine;
use cell_interface::Phase;
use serde::Serialize;

const TEMPLATE: &str = include_str!("../../assets/replay.html");
const SCRIPT: &str = include_str!("../../assets/replay.js");
const THREE_CORE: &str = include_str!("../../assets/three/three.core.min.js");
const THREE_MODULE: &str = include_str!("../../assets/three/three.module.min.js");
const ORBIT_CONTROLS: &str = include_str!("../../assets/three/OrbitControls.min.js");
const THREE_LICENSE: &str = include_str!("../../assets/three/LICENSE");
const THREE_VERSION: &str = include_str!("../../assets/three/VERSION");
/// How three.module.min.js imports the core; a `data:` module has no base to resolve it against, so it is
/// renamed to a specifier of the import map.
const CORE_IMPORT: &str = "from\"./three.core.js\"";
const CORE_SPECIFIER: &str = "three/core";
/// The x range of the drawn guide line (m): the cut's, docs/design.md §2.2.
const GUIDE_X: [f64; 2] = [0.36, 0.64];

#[derive(Serialize)]
struct SolidData {
    translation: [f64; 3],
    rotation: [f64; 4],
    size: [f64; 3],
    color: [f64; 3],
}

#[derive(Serialize)]
struct ArmData {
    name: &'static str,
    solids: Vec<Vec<SolidData>>,
    /// Per frame and body: translation xyz, quaternion xyzw.
    poses: String,
    /// Per frame: the tool point.
    tool: String,
}

#[derive(Serialize)]
struct MuscleData {
    name: &'static str,
    modes: usize,
    /// The modal file's kept node of each vertex.
    kept: Vec<u32>,
    rest: String,
    triangles: String,
    /// Mode-major: mode i's displacement of every vertex.
    shapes: String,
    /// Per frame, the muscle's modal coordinates.
    q: String,
}

#[derive(Serialize)]
struct LinksData {
    count: usize,
    midpoints: String,
    intact: String,
}

/// The page's data block: its schema.
#[derive(Serialize)]
struct PageData {
    fps: f64,
    times: String,
    arms: Vec<ArmData>,
    fixed: Vec<SolidData>,
    muscles: Vec<MuscleData>,
    links: LinksData,
    knife: String,
    target: String,
    guide: String,
    force: String,
    passage: String,
    phase: String,
    links_intact: String,
    phase_names: Vec<&'static str>,
    guide_x: [f64; 2],
}

fn floats(v: impl IntoIterator<Item = f64>) -> String {
    STANDARD.encode(v.into_iter().flat_map(|x| (x as f32).to_le_bytes()).collect::<Vec<u8>>())
}

fn triples(v: &[[f64; 3]]) -> String {
    floats(v.iter().flatten().copied())
}

fn solid(s: &Solid) -> SolidData {
    SolidData { translation: s.pose.translation, rotation: s.pose.rotation, size: s.size, color: s.color }
}

fn data(scene: &Scene) -> PageData {
    let arms = scene
        .arms
        .iter()
        .map(|a| ArmData {
            name: a.robot.name(),
            solids: a.solids.iter().map(|l| l.iter().map(solid).collect()).collect(),
            poses: floats(a.poses.iter().flatten().flat_map(|p| p.translation.into_iter().chain(p.rotation))),
            tool: triples(&a.tool),
        })
        .collect();
    let muscles = scene
        .surfaces
        .iter()
        .zip(["A", "B"])
        .enumerate()
        .map(|(m, (s, name))| MuscleData {
            name,
            modes: s.n_modes,
            kept: s.kept.clone(),
            rest: triples(&s.rest),
            triangles: STANDARD.encode(s.triangles.iter().flatten().flat_map(|i| i.to_le_bytes()).collect::<Vec<u8>>()),
            shapes: floats(s.shapes.iter().copied()),
            q: floats(scene.q[m].iter().copied()),
        })
        .collect();
    let ints = |v: &[i32]| floats(v.iter().map(|&i| i as f64));
    PageData {
        fps: FPS,
        times: floats(scene.times.iter().copied()),
        arms,
        fixed: scene.fixed.iter().map(solid).collect(),
        muscles,
        links: LinksData {
            count: scene.link_rest.len(),
            midpoints: triples(&scene.link_midpoints),
            intact: STANDARD.encode(scene.intact.iter().map(|&b| b as u8).collect::<Vec<u8>>()),
        },
        knife: triples(&scene.knife),
        target: triples(&scene.target),
        guide: triples(&scene.guide),
        force: triples(&scene.force),
        passage: ints(&scene.passage),
        phase: ints(&scene.phase),
        links_intact: ints(&scene.links_intact),
        phase_names: Phase::ALL.iter().map(|p| p.label()).collect(),
        guide_x: GUIDE_X,
    }
}

fn module(source: &str) -> String {
    format!("data:text/javascript;base64,{}", STANDARD.encode(source))
}

/// The import map of the embedded three.js modules.
fn import_map() -> String {
    let core = format!("from '{CORE_SPECIFIER}'");
    let imports = serde_json::json!({
        "three": module(&THREE_MODULE.replace(CORE_IMPORT, &core)),
        CORE_SPECIFIER: module(THREE_CORE),
        "three/addons/controls/OrbitControls.js": module(ORBIT_CONTROLS),
    });
    serde_json::json!({ "imports": imports }).to_string()
}

/// `template` with each `{{NAME}}` replaced by its value, in one pass (values are not scanned again).
fn fill(template: &str, values: &[(&str, &str)]) -> String {
    let mut out = String::with_capacity(template.len() + values.iter().map(|(_, v)| v.len()).sum::<usize>());
    let mut rest = template;
    while let Some(at) = rest.find("{{") {
        out.push_str(&rest[..at]);
        let tail = &rest[at + 2..];
        let Some(end) = tail.find("}}") else {
            out.push_str(&rest[at..]);
            return out;
        };
        match values.iter().find(|(k, _)| *k == &tail[..end]) {
            Some((_, v)) => out.push_str(v),
            None => out.push_str(&rest[at..at + 4 + end]),
        }
        rest = &tail[end + 2..];
    }
    out.push_str(rest);
    out
}

/// The page of `scene`, titled `title`.
pub fn page(scene: &Scene, title: &str) -> Result<String, String> {
    let data = serde_json::to_string(&data(scene)).map_err(|e| format!("the page's data: {e}"))?;
    Ok(fill(
        TEMPLATE,
        &[
            ("TITLE", title),
            ("THREE_VERSION", THREE_VERSION.trim()),
            ("THREE_LICENSE", THREE_LICENSE.trim()),
            ("DATA", &data),
            ("IMPORT_MAP", &import_map()),
            ("SCRIPT", SCRIPT),
        ],
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_placeholder_is_filled_and_the_core_import_is_renamed() {
        assert_eq!(fill("a{{X}}b{{Y}}c{{Z}}d{{", &[("X", "{{Y}}"), ("Y", "2")]), "a{{Y}}b2c{{Z}}d{{");
        for token in ["TITLE", "THREE_VERSION", "THREE_LICENSE", "DATA", "IMPORT_MAP", "SCRIPT"] {
            assert!(TEMPLATE.contains(&format!("{{{{{token}}}}}")), "{token}");
        }
        assert!(THREE_MODULE.contains(CORE_IMPORT));
        let renamed = THREE_MODULE.replace(CORE_IMPORT, "from'three/core'");
        assert!(!renamed.contains("three.core.js"), "three.module.min.js imports the core only as {CORE_IMPORT}");
    }
}
