//! `replay.glb`: the scene as one animated glTF 2.0 binary (`gltf-json`'s typed schema, one buffer).
//!
//! - Each arm body is a node with translation and rotation keys at every frame (LINEAR); its solids are child
//!   nodes holding a unit cube.
//! - Each muscle is a mesh whose morph targets are its modes restricted to the surface, each scaled by the
//!   range its recorded modal coordinate spans, and whose animated weights are the coordinates mapped onto
//!   [0, 1] ([`Morphs`]): the glTF morph sum base + Σ wᵢ targetᵢ is exactly the linear modal superposition
//!   rest + Σ qᵢ shapeᵢ of docs/design.md §2.3.
//! - Each link is a small cube at its rest midpoint whose scale steps to 0 when it is cut.
//! - A root node turns the cell's z-up world into glTF's y-up.

use super::scene::{Pose, Scene, Solid};
use gltf_json as json;
use json::accessor::{ComponentType, GenericComponentType, Type};
use json::animation::{Interpolation, Property};
use json::validation::{Checked::Valid, USize64};
use json::{Index, Root};

/// Rotation of −90° about x: the world's z axis onto glTF's y.
const Z_UP_TO_Y_UP: [f32; 4] = [-std::f32::consts::FRAC_1_SQRT_2, 0.0, 0.0, std::f32::consts::FRAC_1_SQRT_2];
/// Edge of the cube that marks an intact link (m).
const LINK_MARK: f32 = 0.004;

/// The glTF document in the making and its binary buffer.
struct Builder {
    root: Root,
    bin: Vec<u8>,
    cube: Index<json::Accessor>,
    cube_indices: Index<json::Accessor>,
}

/// The `.glb` of the scene.
pub fn glb(scene: &Scene) -> Result<Vec<u8>, String> {
    let mut b = Builder::new();
    let mut nodes = Vec::new();
    let mut channels = Vec::new();
    let times = b.accessor(&scene.times, Type::Scalar, true, None);
    for arm in &scene.arms {
        for (body, solids) in arm.solids.iter().enumerate() {
            let children = solids.iter().map(|s| b.solid(s)).collect();
            let name = format!("{}.link{}", arm.robot.name(), body + 1);
            let node = b.node(json::Node { children: Some(children), name: Some(name), ..Default::default() });
            let poses: Vec<&Pose> = arm.poses.iter().map(|p| &p[body]).collect();
            channels.push(b.track(node, Property::Translation, times, &flat(poses.iter().map(|p| p.translation))));
            channels.push(b.track(node, Property::Rotation, times, &flat(poses.iter().map(|p| p.rotation))));
            nodes.push(node);
        }
    }
    nodes.extend(scene.fixed.iter().map(|s| b.solid(s)));
    for (m, surface) in scene.surfaces.iter().enumerate() {
        let morphs = Morphs::new(surface, &scene.q[m]);
        let node = b.muscle(surface, &morphs, ["muscle A", "muscle B"][m]);
        channels.push(b.track(node, Property::MorphTargetWeights, times, &morphs.weights));
        nodes.push(node);
    }
    nodes.extend(b.links(scene, &mut channels));
    let root = b.node(json::Node {
        children: Some(nodes),
        rotation: Some(json::scene::UnitQuaternion(Z_UP_TO_Y_UP)),
        name: Some("cell (z up)".into()),
        ..Default::default()
    });
    b.finish(root, channels)
}

/// Flattens rows of numbers into f64s.
fn flat<const N: usize>(rows: impl Iterator<Item = [f64; N]>) -> Vec<f64> {
    rows.flatten().collect()
}

/// A muscle as morph targets whose weights stay in [0, 1], the range Blender's glTF importer gives a shape key
/// (it widens the range only by a weight's first key, KhronosGroup/glTF-Blender-IO#1364, and clamps the rest):
/// with qᵢ ∈ [loᵢ, loᵢ + spanᵢ] over the run, base = rest + Σ loᵢ shapeᵢ, targetᵢ = spanᵢ shapeᵢ and
/// wᵢ = (qᵢ − loᵢ) / spanᵢ.
struct Morphs {
    /// `[v · 3 + c]` (m).
    base: Vec<f64>,
    /// Mode-major, as [`super::surface::Surface::shapes`] (m).
    targets: Vec<f64>,
    /// `[frame · modes + i]`.
    weights: Vec<f64>,
}

impl Morphs {
    /// The morphs of `s` for the coordinates `q[frame · modes + i]`.
    fn new(s: &super::surface::Surface, q: &[f64]) -> Morphs {
        let n = s.n_modes.max(1);
        let (lo, span): (Vec<f64>, Vec<f64>) = (0..s.n_modes)
            .map(|i| {
                let qi = || q.iter().skip(i).step_by(n).copied();
                let (lo, hi) = (qi().fold(f64::INFINITY, f64::min), qi().fold(f64::NEG_INFINITY, f64::max));
                let lo = if lo.is_finite() { lo } else { 0.0 };
                // a coordinate that never moves keeps its unit target, at weight 0
                (lo, if hi > lo { hi - lo } else { 1.0 })
            })
            .unzip();
        let mut base = flat(s.rest.iter().copied());
        let mut targets = Vec::with_capacity(s.shapes.len());
        for i in 0..s.n_modes {
            for (b, d) in base.iter_mut().zip(s.mode(i)) {
                *b += lo[i] * d;
            }
            targets.extend(s.mode(i).iter().map(|d| span[i] * d));
        }
        let weights = q.iter().enumerate().map(|(k, &qi)| (qi - lo[k % n]) / span[k % n]).collect();
        Morphs { base, targets, weights }
    }
}

/// A channel and its sampler, before they are put into one animation.
struct Channel {
    node: Index<json::Node>,
    path: Property,
    input: Index<json::Accessor>,
    output: Index<json::Accessor>,
    interpolation: Interpolation,
}

impl Builder {
    fn new() -> Builder {
        let mut b =
            Builder { root: Root::default(), bin: Vec::new(), cube: Index::new(0), cube_indices: Index::new(0) };
        let corners: Vec<f64> =
            (0..8).flat_map(|i| [0, 1, 2].map(|c| if i >> c & 1 == 1 { 0.5 } else { -0.5 })).collect();
        b.cube = b.accessor(&corners, Type::Vec3, true, Some(json::buffer::Target::ArrayBuffer));
        // two triangles per face, outward (counter-clockwise seen from outside)
        let faces: [[u32; 4]; 6] = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
        let tris: Vec<u32> = faces.iter().flat_map(|[a, b, c, d]| [*a, *b, *c, *a, *c, *d]).collect();
        b.cube_indices = b.indices(&tris);
        b
    }

    /// A buffer view over `bytes` (4-byte aligned), optionally for vertex or index data.
    fn view(&mut self, bytes: &[u8], target: Option<json::buffer::Target>) -> Index<json::buffer::View> {
        let offset = self.bin.len();
        self.bin.extend_from_slice(bytes);
        self.root.push(json::buffer::View {
            buffer: Index::new(0),
            byte_length: USize64::from(bytes.len()),
            byte_offset: Some(USize64::from(offset)),
            byte_stride: None,
            name: None,
            target: target.map(Valid),
            extensions: None,
            extras: Default::default(),
        })
    }

    /// A float accessor of `values` (rounded to f32) as `ty` elements, with min and max when `bounds` (the
    /// specification requires them for positions and animation inputs).
    fn accessor(
        &mut self,
        values: &[f64],
        ty: Type,
        bounds: bool,
        target: Option<json::buffer::Target>,
    ) -> Index<json::Accessor> {
        let n = ty.multiplicity();
        let f: Vec<f32> = values.iter().map(|&v| v as f32).collect();
        let bytes: Vec<u8> = f.iter().flat_map(|v| v.to_le_bytes()).collect();
        let (min, max) = if bounds { min_max(&f, n) } else { (None, None) };
        let view = self.view(&bytes, target);
        self.root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64::from(f.len() / n.max(1)),
            component_type: Valid(GenericComponentType(ComponentType::F32)),
            extensions: None,
            extras: Default::default(),
            type_: Valid(ty),
            min,
            max,
            name: None,
            normalized: false,
            sparse: None,
        })
    }

    fn indices(&mut self, values: &[u32]) -> Index<json::Accessor> {
        let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
        let view = self.view(&bytes, Some(json::buffer::Target::ElementArrayBuffer));
        self.root.push(json::Accessor {
            buffer_view: Some(view),
            byte_offset: None,
            count: USize64::from(values.len()),
            component_type: Valid(GenericComponentType(ComponentType::U32)),
            extensions: None,
            extras: Default::default(),
            type_: Valid(Type::Scalar),
            min: None,
            max: None,
            name: None,
            normalized: false,
            sparse: None,
        })
    }

    fn node(&mut self, node: json::Node) -> Index<json::Node> {
        self.root.push(node)
    }

    fn material(&mut self, color: [f64; 3], name: &str) -> Index<json::Material> {
        let mut m = json::Material { name: Some(name.into()), double_sided: true, ..Default::default() };
        m.pbr_metallic_roughness.base_color_factor =
            json::material::PbrBaseColorFactor([color[0] as f32, color[1] as f32, color[2] as f32, 1.0]);
        m.pbr_metallic_roughness.metallic_factor = json::material::StrengthFactor(0.0);
        self.root.push(m)
    }

    fn mesh(&mut self, primitive: json::mesh::Primitive, weights: Option<Vec<f32>>) -> Index<json::Mesh> {
        self.root.push(json::Mesh {
            extensions: None,
            extras: Default::default(),
            name: None,
            primitives: vec![primitive],
            weights,
        })
    }

    fn primitive(
        &mut self,
        positions: Index<json::Accessor>,
        indices: Index<json::Accessor>,
        material: Index<json::Material>,
    ) -> json::mesh::Primitive {
        json::mesh::Primitive {
            attributes: [(Valid(json::mesh::Semantic::Positions), positions)].into(),
            extensions: None,
            extras: Default::default(),
            indices: Some(indices),
            material: Some(material),
            mode: Valid(json::mesh::Mode::Triangles),
            targets: None,
        }
    }

    /// A node holding a unit cube placed and scaled as `s`.
    fn solid(&mut self, s: &Solid) -> Index<json::Node> {
        let material = self.material(s.color, "solid");
        let primitive = self.primitive(self.cube, self.cube_indices, material);
        let mesh = self.mesh(primitive, None);
        self.node(json::Node {
            mesh: Some(mesh),
            translation: Some(s.pose.translation.map(|v| v as f32)),
            rotation: Some(json::scene::UnitQuaternion(s.pose.rotation.map(|v| v as f32))),
            scale: Some(s.size.map(|v| v as f32)),
            ..Default::default()
        })
    }

    /// The muscle's surface with one morph target per mode.
    fn muscle(&mut self, s: &super::surface::Surface, morphs: &Morphs, name: &str) -> Index<json::Node> {
        let vertex = Some(json::buffer::Target::ArrayBuffer);
        let base = self.accessor(&morphs.base, Type::Vec3, true, vertex);
        let tris = self.indices(&s.triangles.concat());
        let material = self.material([0.55, 0.08, 0.1], name);
        let mut primitive = self.primitive(base, tris, material);
        let per_mode = 3 * s.vertices();
        let targets = (0..s.n_modes)
            .map(|i| json::mesh::MorphTarget {
                positions: Some(self.accessor(&morphs.targets[i * per_mode..][..per_mode], Type::Vec3, true, vertex)),
                normals: None,
                tangents: None,
            })
            .collect();
        primitive.targets = Some(targets);
        // without the animation a viewer shows the first frame
        let first = morphs.weights.iter().take(s.n_modes).map(|&w| w as f32).collect();
        let mesh = self.mesh(primitive, Some(first));
        self.node(json::Node { mesh: Some(mesh), name: Some(name.into()), ..Default::default() })
    }

    /// The links' marks, and for each link cut during the run a scale step to 0 at its cut.
    fn links(&mut self, scene: &Scene, channels: &mut Vec<Channel>) -> Vec<Index<json::Node>> {
        let material = self.material([0.95, 0.9, 0.6], "link");
        let primitive = self.primitive(self.cube, self.cube_indices, material);
        let mesh = self.mesh(primitive, None);
        let links = scene.link_rest.len();
        let mut nodes = Vec::with_capacity(links);
        for (k, rest) in scene.link_rest.iter().enumerate() {
            let node = self.node(json::Node {
                mesh: Some(mesh),
                translation: Some(rest.map(|v| v as f32)),
                scale: Some([LINK_MARK; 3]),
                name: Some(cell_interface::names::link_intact(k)),
                ..Default::default()
            });
            let cut = (0..scene.frames()).find(|&f| !scene.intact[f * links + k]);
            if let (Some(f), Some(&t0)) = (cut, scene.times.first()) {
                let input = self.accessor(&[t0, scene.times[f]], Type::Scalar, true, None);
                let m = LINK_MARK as f64;
                let output = self.accessor(&[m, m, m, 0.0, 0.0, 0.0], Type::Vec3, false, None);
                channels.push(Channel {
                    node,
                    path: Property::Scale,
                    input,
                    output,
                    interpolation: Interpolation::Step,
                });
            }
            nodes.push(node);
        }
        nodes
    }

    /// A LINEAR channel of `node` with one key per frame.
    fn track(&mut self, node: Index<json::Node>, path: Property, input: Index<json::Accessor>, v: &[f64]) -> Channel {
        let ty = match path {
            Property::Rotation => Type::Vec4,
            Property::MorphTargetWeights => Type::Scalar,
            _ => Type::Vec3,
        };
        let output = self.accessor(v, ty, false, None);
        Channel { node, path, input, output, interpolation: Interpolation::Linear }
    }

    /// The animation, the scene, the buffer, and the GLB container around them.
    fn finish(mut self, root: Index<json::Node>, channels: Vec<Channel>) -> Result<Vec<u8>, String> {
        let mut animation = json::Animation {
            extensions: None,
            extras: Default::default(),
            channels: Vec::new(),
            name: Some("run".into()),
            samplers: Vec::new(),
        };
        for (i, c) in channels.into_iter().enumerate() {
            animation.samplers.push(json::animation::Sampler {
                extensions: None,
                extras: Default::default(),
                input: c.input,
                interpolation: Valid(c.interpolation),
                output: c.output,
            });
            animation.channels.push(json::animation::Channel {
                sampler: Index::new(i as u32),
                target: json::animation::Target {
                    extensions: None,
                    extras: Default::default(),
                    node: c.node,
                    path: Valid(c.path),
                },
                extensions: None,
                extras: Default::default(),
            });
        }
        self.root.push(animation);
        let scene = self.root.push(json::Scene {
            extensions: None,
            extras: Default::default(),
            name: Some("meat-cutting cell".into()),
            nodes: vec![root],
        });
        self.root.scene = Some(scene);
        self.root.asset.generator = Some(format!("master {} (meat-cutting cell replay)", env!("CARGO_PKG_VERSION")));
        self.root.push(json::Buffer {
            byte_length: USize64::from(self.bin.len()),
            name: None,
            uri: None,
            extensions: None,
            extras: Default::default(),
        });
        let text = self.root.to_vec().map_err(|e| format!("glTF JSON: {e}"))?;
        Ok(container(text, self.bin))
    }
}

/// Per component, the smallest and largest of the elements.
fn min_max(v: &[f32], n: usize) -> (Option<json::Value>, Option<json::Value>) {
    let (mut lo, mut hi) = (vec![f32::INFINITY; n], vec![f32::NEG_INFINITY; n]);
    for e in v.chunks_exact(n) {
        for c in 0..n {
            lo[c] = lo[c].min(e[c]);
            hi[c] = hi[c].max(e[c]);
        }
    }
    (Some(json::Value::from(lo)), Some(json::Value::from(hi)))
}

/// The GLB container (glTF 2.0 §4.4): header, JSON chunk padded with spaces, BIN chunk padded with zeros.
fn container(mut text: Vec<u8>, mut bin: Vec<u8>) -> Vec<u8> {
    text.resize(text.len().next_multiple_of(4), b' ');
    bin.resize(bin.len().next_multiple_of(4), 0);
    let total = 12 + 8 + text.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    for (kind, chunk) in [(b"JSON", &text), (b"BIN\0", &bin)] {
        out.extend_from_slice(&(chunk.len() as u32).to_le_bytes());
        out.extend_from_slice(kind);
        out.extend_from_slice(chunk);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::replay::surface::Surface;

    #[test]
    fn the_morphs_weights_stay_in_the_unit_range_and_sum_to_the_modal_superposition() {
        let s = Surface {
            kept: vec![0, 1],
            rest: vec![[0.0, 0.1, 0.2], [1.0, 1.1, 1.2]],
            triangles: vec![],
            n_modes: 3,
            shapes: vec![1.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.5, 0.5, 0.5, -1.0, 0.0, 3.0, 0.0, 0.0, 1.0, 2.0, -2.0, 0.0],
        };
        // three frames; mode 1 negative throughout, mode 2 constant
        let q = [0.2, -0.3, 0.7, -0.1, -0.01, 0.7, 0.05, -0.2, 0.7];
        let m = Morphs::new(&s, &q);
        assert!(m.weights.iter().all(|w| (0.0..=1.0).contains(w)), "{:?}", m.weights);
        for f in 0..3 {
            for v in 0..6 {
                let modal = flat(s.rest.iter().copied())[v] + (0..3).map(|i| q[3 * f + i] * s.mode(i)[v]).sum::<f64>();
                let morphed = m.base[v] + (0..3).map(|i| m.weights[3 * f + i] * m.targets[6 * i + v]).sum::<f64>();
                assert!((modal - morphed).abs() < 1e-15, "frame {f}, component {v}: {modal} vs {morphed}");
            }
        }
    }
}
