//! Element patch tests on the curved muscle meshes: linear fields, rigid motions, total mass.

use meat::assembly::{assemble, element_nodes, DofMap};
use meat::element;
use meat::geometry::BlockGeometry;
use meat::material::Material;
use meat::mesh::{Muscle, MuscleMesh, Resolution};

fn meshes() -> Vec<MuscleMesh> {
    let g = BlockGeometry::default();
    let r = Resolution { nx: 6, ny: 3, nz: 4 };
    vec![MuscleMesh::new(&g, r, Muscle::A), MuscleMesh::new(&g, r, Muscle::B)]
}

#[test]
fn linear_displacement_gives_constant_strain_exactly() {
    let a = [[1e-3, 2e-3, -3e-3], [4e-4, -2e-3, 5e-4], [7e-4, 1e-3, 2.5e-3]];
    let b = [1e-3, -2e-3, 3e-3];
    let want = [a[0][0], a[1][1], a[2][2], a[0][1] + a[1][0], a[1][2] + a[2][1], a[2][0] + a[0][2]];
    for mm in meshes() {
        let mesh = &mm.mesh;
        for e in 0..mesh.elements.len() {
            let x = element_nodes(mesh, e);
            let mut u = [[0.0; 3]; 8];
            for n in 0..8 {
                for r in 0..3 {
                    u[n][r] = b[r] + (0..3).map(|c| a[r][c] * x[n][c]).sum::<f64>();
                }
            }
            for xi in element::gauss_points().into_iter().chain([[0.3, -0.7, 0.1]]) {
                let s = element::strain(&x, &u, xi).expect("valid element");
                for k in 0..6 {
                    assert!((s[k] - want[k]).abs() < 1e-13, "elem {e} comp {k}: {} vs {}", s[k], want[k]);
                }
            }
        }
    }
}

#[test]
fn rigid_motions_have_zero_elastic_energy() {
    let mat = Material::default();
    for mm in meshes() {
        let mesh = &mm.mesh;
        let dofs = DofMap::new(mesh.nodes.len(), &[]);
        let (k, _) = assemble(mesh, &mat, &dofs).expect("assemble");
        let energy = |u: &[f64]| 0.5 * u.iter().zip(k.mul_vec(u)).map(|(a, b)| a * b).sum::<f64>();
        // reference: a uniform 1e-3 stretch along x
        let stretch: Vec<f64> = mesh.nodes.iter().flat_map(|p| [1e-3 * p[0], 0.0, 0.0]).collect();
        let e_ref = energy(&stretch);
        let omega = [1e-3, -2e-3, 1.5e-3];
        let t = [1e-3, 2e-3, -1e-3];
        let rigid: Vec<f64> = mesh
            .nodes
            .iter()
            .flat_map(|p| {
                [
                    t[0] + omega[1] * p[2] - omega[2] * p[1],
                    t[1] + omega[2] * p[0] - omega[0] * p[2],
                    t[2] + omega[0] * p[1] - omega[1] * p[0],
                ]
            })
            .collect();
        let e_rigid = energy(&rigid);
        assert!(e_rigid.abs() < 1e-12 * e_ref, "rigid energy {e_rigid} vs reference {e_ref}");
    }
}

#[test]
fn total_mass_is_density_times_volume() {
    let mat = Material::default();
    let g = BlockGeometry::default();
    for mm in meshes() {
        let mesh = &mm.mesh;
        let dofs = DofMap::new(mesh.nodes.len(), &[]);
        let (_, m) = assemble(mesh, &mat, &dofs).expect("assemble");
        let ones: Vec<f64> = (0..mesh.nodes.len()).flat_map(|_| [1.0, 0.0, 0.0]).collect();
        let mass: f64 = ones.iter().zip(m.mul_vec(&ones)).map(|(a, b)| a * b).sum();
        let vol: f64 = (0..mesh.elements.len()).map(|e| element::volume(&element_nodes(mesh, e)).expect("valid")).sum();
        assert!((mass - mat.density * vol).abs() < 1e-12 * mass, "{mass} vs {}", mat.density * vol);
        // Against the exact volume of the curved block: the mesh interpolates the parabola in x
        // linearly (trapezoid rule), so it differs by O(dx²).
        let mean_sq = (g.x_max - g.x_min).powi(2) / 12.0; // mean of (x − 0.5)² over [0.38, 0.62]
        let c = meat::surface::PolynomialSurface::default().coefficients;
        let mean_ys = c[0][0] + c[2][0] * mean_sq; // y0 + cx·mean((x − x0)²); the z term averages to 0
        let thickness = match mm.muscle {
            Muscle::A => mean_ys - 0.5 * g.layer_thickness - g.y_a_outer,
            Muscle::B => g.y_b_outer - mean_ys - 0.5 * g.layer_thickness,
        };
        let exact = thickness * (g.x_max - g.x_min) * (g.z_max - g.z_min);
        assert!((vol - exact).abs() < 2e-3 * exact, "{vol} vs {exact}");
        let kg = mat.density * exact;
        match mm.muscle {
            Muscle::A => assert!((kg - 3.07).abs() < 0.02, "A mass {kg}"),
            Muscle::B => assert!((kg - 2.88).abs() < 0.02, "B mass {kg}"),
        }
    }
}
