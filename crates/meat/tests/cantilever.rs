//! Cantilever beam meshed with the same hexahedron: first bending frequency against
//! Euler–Bernoulli, and static tip deflection, full FE against N-mode modal superposition.
//!
//! Beam: L = 0.5 m, width b = 0.06 m (y), height h = 0.05 m (z), E = 200 kPa, ρ = 1050 kg/m³,
//! clamped at x = 0; mesh nx × 1 × 2 (x, y, z). EB: ω₁ = 1.87510² √(EI/(ρAL⁴)), I = b h³/12.
//! The frequency test uses ν = 0, so Euler–Bernoulli is the exact slender limit (no Poisson
//! coupling across the section); measured (the test prints it):
//!
//! | mesh (ν = 0)  | dofs | FE / EB |
//! |---------------|------|---------|
//! | 10 × 1 × 2    |  180 | 1.2168  |
//! | 20 × 1 × 2    |  360 | 1.0544  |
//! | 40 × 1 × 2    |  720 | 1.0096  |
//! | 80 × 1 × 2    | 1440 | 0.9981 (shear deformation, L/h = 10, now shows) |
//!
//! The fully integrated trilinear hexahedron is stiff in bending (parasitic shear ∝ (a/h)², a the
//! element length), so it converges from above. With the meat's ν = 0.4 it is stiffer still
//! (the linear-in-z lateral strain −νκz is piecewise constant through 2 elements): measured
//! FE/EB = 1.095 (40 × 1 × 2), 1.039 (40 × 2 × 4), 1.032 (40 × 2 × 6), 1.031 (60 × 2 × 4); so the
//! default meat mesh (10 elements in z, ~0.01 m) is a few per cent stiff in bending.

use meat::assembly::{assemble, solve_spd, DofMap};
use meat::eigen::GeneralizedEigen;
use meat::material::Material;
use meat::mesh::{HexMesh, Resolution};

const L: f64 = 0.5;
const B: f64 = 0.06;
const H: f64 = 0.05;

struct Beam {
    mesh: HexMesh,
    dofs: DofMap,
    eig: GeneralizedEigen,
    k: meat::assembly::Triplets,
}

fn beam(nx: usize, mat: Material) -> Beam {
    let mesh = HexMesh::cuboid(Resolution { nx, ny: 1, nz: 2 }, [0.0; 3], [L, B, H]);
    let fixed: Vec<usize> = mesh
        .nodes
        .iter()
        .enumerate()
        .filter(|(_, p)| p[0] == 0.0)
        .flat_map(|(n, _)| [3 * n, 3 * n + 1, 3 * n + 2])
        .collect();
    let dofs = DofMap::new(mesh.nodes.len(), &fixed);
    let (k, m) = assemble(&mesh, &mat, &dofs).expect("assemble");
    let eig = GeneralizedEigen::solve(&k.to_dense(), &m.to_dense(), &[]).expect("eigen");
    Beam { mesh, dofs, eig, k }
}

fn eb_omega1(mat: Material) -> f64 {
    let i = B * H.powi(3) / 12.0;
    1.875104f64.powi(2) * (mat.youngs_modulus * i / (mat.density * B * H * L.powi(4))).sqrt()
}

#[test]
fn first_bending_frequency_converges_to_euler_bernoulli() {
    let mat = Material { poisson_ratio: 0.0, ..Material::default() };
    let w_eb = eb_omega1(mat);
    let mut last = f64::INFINITY;
    println!("| nx | f1 FE (Hz) | FE / EB |");
    for nx in [10, 20, 40] {
        let b = beam(nx, mat);
        let w = b.eig.eigenvalues[0].sqrt();
        let ratio = w / w_eb;
        println!("| {nx} | {:.4} | {:.4} |", w / (2.0 * std::f64::consts::PI), ratio);
        assert!(ratio < last, "not converging monotonically");
        last = ratio;
    }
    assert!((last - 1.0).abs() < 0.02, "finest mesh off by {:.2} %", 100.0 * (last - 1.0));
}

/// Mean z displacement (m) of the tip face (x = L) under a total tip load `p` (N) along −z, full FE.
fn tip_deflection(b: &Beam, p: f64) -> f64 {
    let tip: Vec<usize> =
        b.mesh.nodes.iter().enumerate().filter(|(_, x)| (x[0] - L).abs() < 1e-12).map(|(n, _)| n).collect();
    let mut f = vec![0.0; b.dofs.n_free];
    for &n in &tip {
        f[b.dofs.get(n, 2).expect("free")] = -p / tip.len() as f64;
    }
    let u = solve_spd(&b.k, &[f]).expect("solve").remove(0);
    tip.iter().map(|&n| u[b.dofs.get(n, 2).expect("free")]).sum::<f64>() / tip.len() as f64
}

/// With ν = 0 (no Poisson coupling across the section, as for the frequency) the tip deflection
/// approaches Euler–Bernoulli's `P L³ / (3 E I)` from below (the element's parasitic shear stiffens
/// it), within 3 % at 40 elements; Timoshenko's shear term adds ≈ 0.6 % at L/h = 10.
#[test]
fn static_tip_deflection_matches_euler_bernoulli() {
    let mat = Material { poisson_ratio: 0.0, ..Material::default() };
    let p = 1e-3;
    let w_eb = -p * L.powi(3) / (3.0 * mat.youngs_modulus * B * H.powi(3) / 12.0);
    let mut last = 0.0;
    for nx in [10, 20, 40] {
        let ratio = tip_deflection(&beam(nx, mat), p) / w_eb;
        println!("| {nx} | FE / EB tip deflection {ratio:.4} |");
        assert!(ratio > last, "not converging monotonically: {ratio} after {last}");
        last = ratio;
    }
    assert!((last - 1.0).abs() < 0.03, "40 elements: FE / EB = {last:.4}");
}

#[test]
fn static_tip_deflection_modal_converges_to_full_fe() {
    let b = beam(40, Material::default());
    let tip: Vec<usize> =
        b.mesh.nodes.iter().enumerate().filter(|(_, p)| (p[0] - L).abs() < 1e-12).map(|(n, _)| n).collect();
    let p = 1e-3; // N, total, along −z
    let mut f = vec![0.0; b.dofs.n_free];
    for &n in &tip {
        f[b.dofs.get(n, 2).expect("free")] = -p / tip.len() as f64;
    }
    let full = solve_spd(&b.k, &[f.clone()]).expect("solve").remove(0);
    let tip_w = |u: &[f64]| tip.iter().map(|&n| u[b.dofs.get(n, 2).expect("free")]).sum::<f64>() / tip.len() as f64;
    let w_full = tip_w(&full);
    // all-mode superposition equals the direct solve
    let w_all = tip_w(&b.eig.static_residual(&f, 0));
    assert!((w_all - w_full).abs() < 1e-9 * w_full.abs(), "{w_all} vs {w_full}");
    let mat = Material::default();
    let w_eb = -p * L.powi(3) / (3.0 * mat.youngs_modulus * B * H.powi(3) / 12.0);
    println!("tip deflection: full FE {w_full:.6e} m, Euler-Bernoulli {w_eb:.6e} m");
    println!("| N modes | modal tip w (m) | error vs full FE |");
    let mut last_err = f64::INFINITY;
    for n in [1, 2, 4, 8, 16, 32] {
        let u_all = b.eig.static_residual(&f, 0);
        let u_rest = b.eig.static_residual(&f, n);
        let u: Vec<f64> = u_all.iter().zip(&u_rest).map(|(a, r)| a - r).collect();
        let w = tip_w(&u);
        let err = ((w - w_full) / w_full).abs();
        println!("| {n} | {w:.6e} | {:.3} % |", 100.0 * err);
        assert!(err <= last_err + 1e-12, "modal error must not grow with N");
        last_err = err;
    }
    assert!(last_err < 0.01);
}
