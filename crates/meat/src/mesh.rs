//! Structured 8-node hexahedral meshes: a generic box builder (for tests such as the cantilever)
//! and the two muscles of docs/design.md §2, conforming to the curved layer faces, with their node sets.
//!
//! Node `(i, j, k)` of an `nx × ny × nz` structured mesh has index `(k·(ny+1) + j)·(nx+1) + i`;
//! `i` runs along x, `j` along y, `k` along z. Element nodes follow the usual hexahedron order
//! (ξ, η, ζ) = (−,−,−), (+,−,−), (+,+,−), (−,+,−), (−,−,+), (+,−,+), (+,+,+), (−,+,+).
//! Positions in metres, world frame.

use crate::geometry::BlockGeometry;

/// Number of elements along each axis of a structured mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
// A section of the meat description (docs/meat-description.md): missing fields keep their defaults.
#[serde(default, deny_unknown_fields)]
pub struct Resolution {
    /// Elements along x.
    pub nx: usize,
    /// Elements along y (through a muscle's thickness).
    pub ny: usize,
    /// Elements along z (height).
    pub nz: usize,
}

impl Default for Resolution {
    fn default() -> Self {
        // docs/design.md §2: 12 × 6 × 10 elements per muscle.
        Self { nx: 12, ny: 6, nz: 10 }
    }
}

/// A hexahedral mesh: node positions (m) and element connectivity.
#[derive(Clone, Debug, PartialEq)]
pub struct HexMesh {
    /// Node positions (m), world frame.
    pub nodes: Vec<[f64; 3]>,
    /// Eight node indices per element.
    pub elements: Vec<[usize; 8]>,
    /// Structured resolution the mesh was built with.
    pub res: Resolution,
}

impl HexMesh {
    /// Index of structured node `(i, j, k)`.
    pub fn node_index(&self, i: usize, j: usize, k: usize) -> usize {
        (k * (self.res.ny + 1) + j) * (self.res.nx + 1) + i
    }

    /// Builds a structured mesh whose node `(i, j, k)` sits at `position(i, j, k)`.
    pub fn structured(res: Resolution, position: impl Fn(usize, usize, usize) -> [f64; 3]) -> Self {
        let mut nodes = Vec::with_capacity((res.nx + 1) * (res.ny + 1) * (res.nz + 1));
        for k in 0..=res.nz {
            for j in 0..=res.ny {
                for i in 0..=res.nx {
                    nodes.push(position(i, j, k));
                }
            }
        }
        let n = |i: usize, j: usize, k: usize| (k * (res.ny + 1) + j) * (res.nx + 1) + i;
        let mut elements = Vec::with_capacity(res.nx * res.ny * res.nz);
        for k in 0..res.nz {
            for j in 0..res.ny {
                for i in 0..res.nx {
                    elements.push([
                        n(i, j, k),
                        n(i + 1, j, k),
                        n(i + 1, j + 1, k),
                        n(i, j + 1, k),
                        n(i, j, k + 1),
                        n(i + 1, j, k + 1),
                        n(i + 1, j + 1, k + 1),
                        n(i, j + 1, k + 1),
                    ]);
                }
            }
        }
        Self { nodes, elements, res }
    }

    /// A rectangular box `[0, lx] × [0, ly] × [0, lz]` offset by `origin` (m).
    pub fn cuboid(res: Resolution, origin: [f64; 3], size: [f64; 3]) -> Self {
        Self::structured(res, |i, j, k| {
            [
                origin[0] + size[0] * i as f64 / res.nx as f64,
                origin[1] + size[1] * j as f64 / res.ny as f64,
                origin[2] + size[2] * k as f64 / res.nz as f64,
            ]
        })
    }

    /// Indices of the nodes on the mesh's outer boundary (ascending).
    pub fn boundary_nodes(&self) -> Vec<usize> {
        let r = self.res;
        let mut out = Vec::new();
        for k in 0..=r.nz {
            for j in 0..=r.ny {
                for i in 0..=r.nx {
                    if i == 0 || i == r.nx || j == 0 || j == r.ny || k == 0 || k == r.nz {
                        out.push(self.node_index(i, j, k));
                    }
                }
            }
        }
        out
    }

    /// Boundary quadrilaterals (node indices, counter-clockwise seen from outside), for visualisation.
    pub fn boundary_quads(&self) -> Vec<[usize; 4]> {
        let r = self.res;
        let n = |i, j, k| self.node_index(i, j, k);
        let mut q = Vec::new();
        for k in 0..r.nz {
            for j in 0..r.ny {
                q.push([n(0, j, k), n(0, j, k + 1), n(0, j + 1, k + 1), n(0, j + 1, k)]);
                q.push([n(r.nx, j, k), n(r.nx, j + 1, k), n(r.nx, j + 1, k + 1), n(r.nx, j, k + 1)]);
            }
        }
        for k in 0..r.nz {
            for i in 0..r.nx {
                q.push([n(i, 0, k), n(i + 1, 0, k), n(i + 1, 0, k + 1), n(i, 0, k + 1)]);
                q.push([n(i, r.ny, k), n(i, r.ny, k + 1), n(i + 1, r.ny, k + 1), n(i + 1, r.ny, k)]);
            }
        }
        for j in 0..r.ny {
            for i in 0..r.nx {
                q.push([n(i, j, 0), n(i, j + 1, 0), n(i + 1, j + 1, 0), n(i + 1, j, 0)]);
                q.push([n(i, j, r.nz), n(i + 1, j, r.nz), n(i + 1, j + 1, r.nz), n(i, j + 1, r.nz)]);
            }
        }
        q
    }
}

/// Which of the two muscles.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Muscle {
    /// Muscle A, cutter side (low y), clamped on its outer face y = 0.10 m.
    A,
    /// Muscle B, puller side (high y), resting on the table.
    B,
}

/// One muscle's mesh with the node sets of docs/design.md §2.
#[derive(Clone, Debug, PartialEq)]
pub struct MuscleMesh {
    /// Which muscle.
    pub muscle: Muscle,
    /// The mesh; `j` = 0 at low y for both muscles.
    pub mesh: HexMesh,
}

impl MuscleMesh {
    /// Meshes one muscle of `geom` with `res` elements; nodes are spaced uniformly in x and z and,
    /// along y, uniformly between the outer face and the (curved) layer face, so the mesh conforms
    /// exactly to the face at the nodes (bilinear in between).
    pub fn new(geom: &BlockGeometry, res: Resolution, muscle: Muscle) -> Self {
        let mesh = HexMesh::structured(res, |i, j, k| {
            let x = geom.x_min + (geom.x_max - geom.x_min) * i as f64 / res.nx as f64;
            let z = geom.z_min + (geom.z_max - geom.z_min) * k as f64 / res.nz as f64;
            let t = j as f64 / res.ny as f64;
            let y = match muscle {
                Muscle::A => {
                    let y1 = geom.y_face_a(x, z);
                    geom.y_a_outer + (y1 - geom.y_a_outer) * t
                }
                Muscle::B => {
                    let y0 = geom.y_face_b(x, z);
                    y0 + (geom.y_b_outer - y0) * t
                }
            };
            [x, y, z]
        });
        Self { muscle, mesh }
    }

    /// `j` index of the face at the aponeurosis layer.
    pub fn layer_j(&self) -> usize {
        match self.muscle {
            Muscle::A => self.mesh.res.ny,
            Muscle::B => 0,
        }
    }

    /// A's clamped outer face (y = 0.10 m); empty for B.
    pub fn clamped_nodes(&self) -> Vec<usize> {
        if self.muscle != Muscle::A {
            return Vec::new();
        }
        let r = self.mesh.res;
        (0..=r.nz).flat_map(|k| (0..=r.nx).map(move |i| (i, k))).map(|(i, k)| self.mesh.node_index(i, 0, k)).collect()
    }

    /// Bottom face (z = table top), ordered by (j, i).
    pub fn bottom_nodes(&self) -> Vec<usize> {
        let r = self.mesh.res;
        (0..=r.ny).flat_map(|j| (0..=r.nx).map(move |i| (i, j))).map(|(i, j)| self.mesh.node_index(i, j, 0)).collect()
    }
}
