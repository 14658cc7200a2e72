//! A muscle's surface mesh from the modal file: the kept nodes its boundary quads use, two triangles per quad,
//! and the mode shapes restricted to those nodes, so that the deformed surface is rest + Σᵢ shapeᵢ·qᵢ
//! (docs/design.md §2.3: positions are rest position + Φ q).

use meat::modal_file::MuscleData;

/// One muscle's surface.
#[derive(Clone, Debug)]
pub struct Surface {
    /// The kept node of each vertex (its index in the modal file).
    pub kept: Vec<u32>,
    /// Rest position of each vertex (m, world).
    pub rest: Vec<[f64; 3]>,
    /// Vertex indices, two triangles per boundary quad.
    pub triangles: Vec<[u32; 3]>,
    pub n_modes: usize,
    /// `shapes[(mode · vertices + v) · 3 + c]`: mode-major, one morph target per mode (m per unit q).
    pub shapes: Vec<f64>,
}

impl Surface {
    pub fn new(m: &MuscleData) -> Surface {
        let mut vertex_of = vec![None; m.node_ids.len()];
        let mut kept = Vec::new();
        let mut vertex = |node: u32| -> u32 {
            *vertex_of[node as usize].get_or_insert_with(|| {
                kept.push(node);
                (kept.len() - 1) as u32
            })
        };
        let triangles = m
            .quads
            .iter()
            .flat_map(|q| {
                let [a, b, c, d] = q.map(&mut vertex);
                [[a, b, c], [a, c, d]]
            })
            .collect();
        let n = m.n_modes();
        let rest = kept.iter().map(|&k| m.positions[k as usize]).collect();
        let mut shapes = Vec::with_capacity(n * kept.len() * 3);
        for i in 0..n {
            for &k in &kept {
                shapes.extend((0..3).map(|c| m.row(k as usize, c)[i]));
            }
        }
        Surface { kept, rest, triangles, n_modes: n, shapes }
    }

    pub fn vertices(&self) -> usize {
        self.rest.len()
    }

    /// The displacement of every vertex by mode `i` per unit coordinate.
    pub fn mode(&self, i: usize) -> &[f64] {
        let n = 3 * self.vertices();
        &self.shapes[i * n..(i + 1) * n]
    }
}
