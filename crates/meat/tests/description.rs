//! The meat description (docs/meat-description.md): today's meat by default, the physics it changes
//! (stiffness, surface), the height map's interpolation, every check, and its record in the modal file.
//! Reductions use 12 × 1 × 10 elements (the coarsest mesh the link grid allows) with 20 modes a muscle.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use meat::description::MeatDescription;
use meat::mesh::{Muscle, MuscleMesh, Resolution};
use meat::modal_file::{ModalData, HEADER_LEN};
use meat::pipeline::{reduce, ReduceParams, Reduction};
use meat::statics::{full_fe_statics, modal_statics};
use meat::surface::{CuttingSurface, HeightMap, PolynomialSurface};
use meat::{link_midpoints, MeatModel, MeatState};

const COARSE: Resolution = Resolution { nx: 12, ny: 1, nz: 10 };

fn example(name: &str) -> MeatDescription {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/meats").join(name);
    MeatDescription::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// `d` on the coarse mesh with 20 modes a muscle.
fn coarse(mut d: MeatDescription) -> MeatDescription {
    d.mesh = COARSE;
    d.modes.a = 20;
    d.modes.b = 20;
    d
}

fn parse(text: &str) -> MeatDescription {
    MeatDescription::from_toml(text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

/// The error of a description, which must name `field` (and contain `also`).
fn refused(text: &str, field: &str, also: &str) {
    let e = MeatDescription::from_toml(text).and_then(|d| d.reduce_params()).expect_err(text).to_string();
    assert!(e.contains(field) && e.contains(also), "{text}\n-> {e}\n(expected {field:?} and {also:?})");
}

#[test]
fn the_default_description_reproduces_todays_modal_data_and_its_mode_section_byte_for_byte() {
    assert_eq!(example("default.toml"), MeatDescription::default(), "examples/meats/default.toml is today's meat");
    let d = coarse(MeatDescription::default());
    let described = d.reduce().expect("reduces");
    let params = ReduceParams { resolution: COARSE, modes_a: 20, modes_b: 20, ..ReduceParams::default() };
    let today = reduce(params).expect("reduces");
    assert_eq!(described.description.as_ref(), Some(&d));
    assert_eq!(ModalData { description: None, ..described.clone() }, today);
    let (with, without) = (described.to_bytes(), today.to_bytes());
    assert_eq!(&with[HEADER_LEN..without.len()], &without[HEADER_LEN..], "the MODE section is unchanged");
}

/// Linear elasticity is linear in E: K doubles exactly, M stays, so the mode shapes stay and every
/// elastic frequency scales by √2. Under the 100 N pull the muscles and the links carry the load in
/// series, so the grasp displacement halves exactly when the links are twice as stiff too.
#[test]
fn doubling_e_scales_the_frequencies_by_root_two_and_halves_the_grasp_displacement() {
    let base = Reduction::new(coarse(MeatDescription::default()).reduce_params().expect("valid")).expect("fe");
    let stiff = coarse(example("stiff.toml"));
    assert_eq!(stiff.muscle_a.youngs_modulus, 2.0 * base.params.material_a.youngs_modulus);
    assert_eq!(stiff.muscle_b.youngs_modulus, 2.0 * base.params.material_b.youngs_modulus);
    let stiff = Reduction::new(stiff.reduce_params().expect("valid")).expect("fe");
    let (ma, mb) = base.modes(20, 20, true).expect("modes");
    let (sa, sb) = stiff.modes(20, 20, true).expect("modes");
    // The eigenmodes scale exactly; B's static corrections come from a solve over the omitted modes whose
    // rounding does not scale by exactly √2.
    use meat::reduction::ModeKind;
    for (name, m, s) in [("A", &ma, &sa), ("B", &mb, &sb)] {
        for (i, (w, ws)) in m.omega.iter().zip(&s.omega).enumerate().filter(|(i, _)| m.kind[*i] != ModeKind::Rigid) {
            let tol = if m.kind[i] == ModeKind::Elastic { 1e-12 } else { 1e-7 };
            assert!((ws / w - std::f64::consts::SQRT_2).abs() < tol, "{name} mode {i}: {ws} / {w}");
        }
    }
    let (all, pull, k) = (vec![true; base.links.len()], [0.0, 100.0, 0.0], base.params.stored.link_stiffness);
    let fe = full_fe_statics(&base, &all, pull, k).expect("fe").grasp_displacement[1];
    let fe_stiff = full_fe_statics(&stiff, &all, pull, 2.0 * k).expect("fe").grasp_displacement[1];
    let md = modal_statics(&base, &ma, &mb, &all, pull, k).expect("modal").grasp_displacement[1];
    let md_stiff = modal_statics(&stiff, &sa, &sb, &all, pull, 2.0 * k).expect("modal").grasp_displacement[1];
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    assert!(rel(fe_stiff, 0.5 * fe) < 1e-9, "full FE: {fe_stiff} vs {fe} / 2");
    assert!(rel(md_stiff, 0.5 * md) < 1e-9, "modal: {md_stiff} vs {md} / 2");
    // The reduction's error on this mesh (tests/meat.rs, statics_under_pull_coarse_mesh: within 13 %).
    assert!(rel(md_stiff, 0.5 * fe) < 0.13, "modal stiff {md_stiff} vs full FE {fe} / 2");
    let stiff_muscles_only = full_fe_statics(&stiff, &all, pull, k).expect("fe").grasp_displacement[1];
    println!(
        "grasp y under 100 N: {:.3} mm; E x2 and k x2: {:.3} mm; E x2 only: {:.3} mm",
        1e3 * fe,
        1e3 * fe_stiff,
        1e3 * stiff_muscles_only
    );
}

/// The links attach to the described surface: at rest every link midpoint lies on y_s at its (x, z).
#[test]
fn the_rest_link_midpoints_lie_on_the_described_surface() {
    for name in ["tilted-valley.toml", "irregular-valley.toml"] {
        let d = coarse(example(name));
        let surface = d.reduce_params().expect("valid").geometry.surface;
        let data = d.reduce().expect("reduces");
        let grid = data.link_grid();
        let model = MeatModel::new(data).expect("model");
        let mids = link_midpoints(&model, &MeatState::new(&model));
        let default = CuttingSurface::default();
        let (mut moved, mut worst) = (0.0f64, 0.0f64);
        for (k, m) in mids.iter().enumerate() {
            let (x, z) = grid.point(k);
            assert!((m[0] - x).abs() < 1e-9 && (m[2] - z).abs() < 1e-9, "{name} link {k}: {m:?} at ({x}, {z})");
            let off = (m[1] - surface.y(x, z)).abs();
            assert!(off < 1e-4, "{name} link {k}: midpoint y {} is {:.3} mm off y_s", m[1], 1e3 * off);
            moved = moved.max((m[1] - default.y(x, z)).abs());
            worst = worst.max(off);
        }
        println!("{name}: rest link midpoints within {:.4} mm of y_s", 1e3 * worst);
        assert!(moved > 5e-3, "{name}: the surface differs from today's by {:.1} mm at most", 1e3 * moved);
    }
}

/// Each example meat passes the checks at its own resolution (the tests above reduce each on the coarse mesh;
/// docs/meat-description.md gives the command that reduces them in full).
#[test]
fn every_example_meat_passes_the_checks() {
    for name in ["default.toml", "stiff.toml", "tilted-valley.toml", "irregular-valley.toml", "long-deep.toml"] {
        example(name).reduce_params().unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}

/// A 5 × 4 map with irregular values over [0.4, 0.6] × [0.3, 0.36].
fn irregular_map() -> (HeightMap, Vec<Vec<f64>>) {
    let rows: Vec<Vec<f64>> = (0..4)
        .map(|j| (0..5).map(|i| 0.2 + 0.01 * (((7 * i + 3 * j * j) % 5) as f64 - 2.0) + 0.004 * j as f64).collect())
        .collect();
    (HeightMap::new([0.4, 0.6], [0.3, 0.36], &rows).expect("valid"), rows)
}

#[test]
fn the_height_map_interpolates_its_grid_values() {
    let (map, rows) = irregular_map();
    for (j, row) in rows.iter().enumerate() {
        for (i, y) in row.iter().enumerate() {
            let (x, z) = (0.4 + 0.05 * i as f64, 0.3 + 0.02 * j as f64);
            assert!((map.y(x, z) - y).abs() < 1e-12, "node ({i}, {j}): {} vs {y}", map.y(x, z));
        }
    }
}

/// Value and slope are continuous across every interior grid line (one-sided second-order differences
/// from each side agree), in x and in z: bilinear interpolation of the same map would jump in slope.
#[test]
fn the_height_map_is_c1_across_cell_boundaries() {
    let (map, _) = irregular_map();
    let h = 1e-5;
    let one_sided = |f: &dyn Fn(f64) -> f64, s: f64, dir: f64| {
        dir * (-3.0 * f(s) + 4.0 * f(s + dir * h) - f(s + 2.0 * dir * h)) / (2.0 * h)
    };
    let mut largest_slope = 0.0f64;
    for &z in &[0.305, 0.32, 0.343] {
        for i in 1..4 {
            let xb = 0.4 + 0.05 * i as f64;
            let f = |x: f64| map.y(x, z);
            let (left, right) = (one_sided(&f, xb, -1.0), one_sided(&f, xb, 1.0));
            assert!((left - right).abs() < 1e-6, "slope in x at x = {xb}, z = {z}: {left} vs {right}");
            largest_slope = largest_slope.max(left.abs());
        }
    }
    for &x in &[0.41, 0.5, 0.57] {
        for j in 1..3 {
            let zb = 0.3 + 0.02 * j as f64;
            let f = |z: f64| map.y(x, z);
            let (below, above) = (one_sided(&f, zb, -1.0), one_sided(&f, zb, 1.0));
            assert!((below - above).abs() < 1e-6, "slope in z at x = {x}, z = {zb}: {below} vs {above}");
        }
    }
    assert!(largest_slope > 0.05, "the test map is irregular (slopes up to {largest_slope})");
}

/// Catmull-Rom with quadratic ghost nodes is exact for quadratics in each direction, so today's
/// surface (quadratic in x, linear in z) sampled on a grid comes back to round-off, and the mesh made
/// from the map is today's; a cubic comes back to the interpolation's O(h³) error.
#[test]
fn a_height_map_sampled_from_a_polynomial_reproduces_it() {
    let sample = |p: &PolynomialSurface, nx: usize, nz: usize| -> Vec<Vec<f64>> {
        (0..nz)
            .map(|j| {
                (0..nx)
                    .map(|i| p.y(0.38 + 0.24 * i as f64 / (nx - 1) as f64, 0.27 + 0.1 * j as f64 / (nz - 1) as f64))
                    .collect()
            })
            .collect()
    };
    let today = PolynomialSurface::default();
    let map = HeightMap::new([0.38, 0.62], [0.27, 0.37], &sample(&today, 7, 4)).expect("valid");
    let cubic =
        PolynomialSurface { coefficients: vec![vec![0.22, 0.15], vec![], vec![0.8], vec![-2.0]], ..today.clone() };
    let cubic_map = HeightMap::new([0.38, 0.62], [0.27, 0.37], &sample(&cubic, 13, 6)).expect("valid");
    let (mut worst, mut worst_cubic) = (0.0f64, 0.0f64);
    for k in 0..=100 {
        for l in 0..=40 {
            let (x, z) = (0.38 + 0.0024 * k as f64, 0.27 + 0.0025 * l as f64);
            worst = worst.max((map.y(x, z) - today.y(x, z)).abs());
            worst_cubic = worst_cubic.max((cubic_map.y(x, z) - cubic.y(x, z)).abs());
        }
    }
    assert!(worst < 1e-14, "today's surface from a 7 x 4 map: {worst:e} m off");
    // Catmull-Rom's error on a cubic: h³ |y'''| / 27 at most inside (h = 0.02 m, y''' = −12 /m²), more
    // in the end cells where the ghost extrapolates quadratically.
    assert!(worst_cubic < 4.0 * 0.02f64.powi(3) * 12.0 / 27.0, "cubic: {worst_cubic:e} m off");
    let mut d = MeatDescription::default();
    let rows = sample(&today, 13, 6);
    d.surface = parse(&format!("[surface.height_map]\ny = {rows:?}\n")).surface;
    let (from_map, from_poly) = (d.reduce_params().expect("valid").geometry, ReduceParams::default().geometry);
    for muscle in [Muscle::A, Muscle::B] {
        let (a, b) = (MuscleMesh::new(&from_map, COARSE, muscle), MuscleMesh::new(&from_poly, COARSE, muscle));
        for (p, q) in a.mesh.nodes.iter().zip(&b.mesh.nodes) {
            assert!((0..3).all(|c| (p[c] - q[c]).abs() < 1e-14), "{muscle:?}: {p:?} vs {q:?}");
        }
    }
}

#[test]
fn unknown_keys_and_wrong_types_are_refused_naming_them() {
    refused("[block]\nx_mni = 0.4\n", "x_mni", "unknown field");
    refused("[meat]\nE = 2e5\n", "meat", "unknown field");
    refused("[surface.spline]\ny = []\n", "spline", "unknown variant");
    refused("[mesh]\nnx = -1\n", "nx", "");
    refused("[muscle_a]\nyoungs_modulus = \"stiff\"\n", "youngs_modulus", "");
}

#[test]
fn non_finite_numbers_are_refused() {
    refused("[block]\nx_max = nan\n", "block.x_max", "finite");
    refused("[muscle_b]\ndensity = inf\n", "muscle_b.density", "finite");
    refused("[surface.polynomial]\ncoefficients = [[0.22, nan]]\n", "surface.polynomial.coefficients[0][1]", "finite");
    refused("[links]\nz_step = -inf\n", "links.z_step", "finite");
}

#[test]
fn materials_out_of_range_are_refused() {
    refused("[muscle_a]\nyoungs_modulus = 0.0\n", "muscle_a.youngs_modulus", "= 0 must be > 0");
    refused("[muscle_b]\nyoungs_modulus = -2e5\n", "muscle_b.youngs_modulus", "must be > 0");
    refused("[muscle_b]\npoisson_ratio = 0.5\n", "muscle_b.poisson_ratio", "= 0.5 must be < 0.5");
    refused("[muscle_a]\npoisson_ratio = -1.0\n", "muscle_a.poisson_ratio", "must be > -1");
    refused("[muscle_b]\ndensity = 0.0\n", "muscle_b.density", "must be > 0");
}

#[test]
fn a_block_out_of_order_is_refused() {
    refused("[block]\nx_max = 0.30\n", "block.x_max", "must be > block.x_min");
    refused("[block]\nz_max = 0.27\n", "block.z_max", "must be > block.z_min");
    refused("[block]\ny_b_outer = 0.05\n", "block.y_b_outer", "must be > block.y_a_outer");
    refused("[block]\nlayer_thickness = 0.0\n", "block.layer_thickness", "must be > 0");
}

#[test]
fn a_surface_that_leaves_the_block_is_refused() {
    // y_s + g/2 reaches within 6 mm of B's outer face: B thinner than one element (20 mm).
    refused("[surface.polynomial]\ncoefficients = [[0.33]]\n", "surface.polynomial", "muscle B");
    refused("[surface.polynomial]\ncoefficients = [[0.11]]\n", "surface.polynomial", "muscle A");
    // Only along the top corners (x, z) = (0.38 or 0.62, 0.37): a steep lean.
    refused("[surface.polynomial]\ncoefficients = [[0.22, 2.0], [], [0.8]]\n", "surface.polynomial", "0.3700) m");
    let mut rows = vec![vec![0.22; 13]; 6];
    rows[3][5] = 0.335;
    refused(&format!("[surface.height_map]\ny = {rows:?}\n"), "surface.height_map.y[3][5]", "muscle B");
}

#[test]
fn a_malformed_surface_is_refused() {
    refused(
        "[surface.polynomial]\ndegree = 2\ncoefficients = [[0.22], [], [], [0.1]]\n",
        "surface.polynomial.coefficients[3][0]",
        "degree = 2",
    );
    refused(
        "[surface.height_map]\ny = [[0.22, 0.22, 0.22], [0.22, 0.22], [0.22, 0.22, 0.22]]\n",
        "surface.height_map.y[1]",
        "2 values",
    );
    refused("[surface.height_map]\ny = [[0.22, 0.22, 0.22], [0.22, 0.22, 0.22]]\n", "surface.height_map.y", "2 rows");
    refused("[surface.height_map]\nx_range = [0.40, 0.62]\ny = [[0.22, 0.22, 0.22], [0.22, 0.22, 0.22], [0.22, 0.22, 0.22]]\n", "surface.height_map.x_range", "cover");
    refused("[surface.height_map]\n", "y", "missing field");
}

/// The rule: elements no longer than the link grid's spacing (nx ≥ 12 and nz ≥ 10 on today's block).
#[test]
fn a_mesh_too_coarse_for_the_link_grid_is_refused() {
    refused("[mesh]\nnx = 11\n", "mesh.nx", "needs >= 12");
    refused("[mesh]\nnz = 9\n", "mesh.nz", "needs >= 10");
    refused("[mesh]\nny = 0\n", "mesh.ny", "must be >= 1");
    parse("[mesh]\nnx = 12\nny = 1\nnz = 10\n[modes]\na = 20\nb = 20\n")
        .reduce_params()
        .expect("the coarsest mesh allowed");
}

#[test]
fn mode_counts_beyond_the_mesh_or_below_the_rigid_modes_are_refused() {
    // 12 x 1 x 10: A has 3 · 13 · 11 = 429 free dofs.
    refused("[mesh]\nny = 1\n[modes]\na = 430\n", "modes.a", "429");
    refused("[modes]\nb = 2\n", "modes.b", "must be >= 3");
    refused("[modes]\na = 0\n", "modes.a", "must be >= 1");
}

#[test]
fn links_patch_boundary_and_table_out_of_range_are_refused() {
    refused("[links]\nx_first = 0.30\n", "links.x_first", "outside the block");
    refused("[links]\nz_step = 0.02\n", "links.z_top", "outside the block");
    refused("[links]\nstiffness = -1.0\n", "links.stiffness", ">= 0");
    refused("[links]\nx_step = 0.0\n", "links.x_step", "must be > 0");
    refused("[grasp_patch]\ncenter_y = 0.20\n", "grasp_patch.center_y", "outside muscle B");
    refused("[grasp_patch]\ndepth = 0.0\n", "grasp_patch.depth", "> 0");
    refused("[boundary]\na = \"free\"\n", "boundary.a", "clamped_outer_face");
    refused("[boundary]\nb = \"glued\"\n", "boundary.b", "on_table");
    refused("[table]\nfriction_stride = 0\n", "table.friction_stride", ">= 1");
    refused("[modes]\ndamping_ratio = -0.1\n", "modes.damping_ratio", ">= 0");
}

/// The checks run before any FE work: a mesh of a billion elements is refused at once, for its material
/// or for its size, and a surface outside the block on today's mesh long before a reduction would end.
#[test]
fn a_bad_description_fails_before_any_fe_work() {
    let huge = "[mesh]\nnx = 1000\nny = 1000\nnz = 1000\n";
    let t = Instant::now();
    refused(&format!("{huge}[muscle_a]\nyoungs_modulus = 0.0\n"), "muscle_a.youngs_modulus", "");
    refused(huge, "mesh", "free dofs");
    assert!(t.elapsed() < Duration::from_millis(200), "{:?}", t.elapsed());
    let t = Instant::now();
    let e = parse("[surface.polynomial]\ncoefficients = [[0.33]]\n").reduce().expect_err("outside");
    assert!(matches!(e, meat::MeatError::Description(_)), "{e}");
    assert!(t.elapsed() < Duration::from_millis(500), "{:?}", t.elapsed());
}

#[test]
fn the_description_round_trips_through_the_modal_file_and_a_file_without_it_still_reads() {
    let d = coarse(example("irregular-valley.toml"));
    let data = d.reduce().expect("reduces");
    let back = ModalData::from_bytes(&data.to_bytes()).expect("reads");
    assert_eq!(back.description.as_ref(), Some(&d));
    assert_eq!(back, data);
    let old = ModalData { description: None, ..data };
    let back = ModalData::from_bytes(&old.to_bytes()).expect("a file with only a MODE section reads");
    assert_eq!(back.description, None);
    assert_eq!(back, old);
    assert_eq!(back.link_grid(), meat::links::LinkGrid::default(), "a file without a description has today's grid");
}

/// The reducer's command line: `--config` with the old flags as overrides, recorded in the file; a bad
/// description fails naming its field.
#[test]
fn the_reducer_reduces_a_config_with_overrides_and_refuses_a_bad_one() {
    let dir = std::env::temp_dir().join(format!("meat-description-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let (out, bad) = (dir.join("stiff.modes"), dir.join("bad.toml"));
    let config = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/meats/stiff.toml");
    let [out_arg, bad_arg, config_arg] = [&out, &bad, &config].map(|p| p.to_str().expect("a UTF-8 path").to_owned());
    let run =
        |args: &[&str]| std::process::Command::new(env!("CARGO_BIN_EXE_reduce")).args(args).output().expect("runs");
    let ok = run(&["--config", &config_arg, "--out", &out_arg, "--ny", "1", "--modes-a", "20", "--modes-b", "20"]);
    assert!(ok.status.success(), "{}", String::from_utf8_lossy(&ok.stderr));
    let recorded = ModalData::read(&out).expect("reads").description.expect("recorded");
    let mut expected = example("stiff.toml");
    (expected.mesh.ny, expected.modes.a, expected.modes.b) = (1, 20, 20);
    assert_eq!(recorded, expected);
    std::fs::write(&bad, "[muscle_b]\npoisson_ratio = 0.5\n").expect("write");
    let refused = run(&["--config", &bad_arg, "--out", &out_arg]);
    let stderr = String::from_utf8_lossy(&refused.stderr);
    assert!(!refused.status.success() && stderr.contains("muscle_b.poisson_ratio = 0.5 must be < 0.5"), "{stderr}");
    let missing = run(&["--out", &out_arg, "--config"]);
    assert!(!missing.status.success() && String::from_utf8_lossy(&missing.stderr).contains("--config needs a file"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// A DESC section that is not a meat description (behind a valid checksum: a wrong writer) is refused,
/// saying so.
#[test]
fn a_desc_section_that_is_not_a_description_is_refused() {
    let data = coarse(MeatDescription::default()).reduce().expect("reduces");
    let plain = ModalData { description: None, ..data }.to_bytes();
    for (body, says) in [(&b"[meat]\nE = 2e5\n"[..], "unknown field `meat`"), (&[0xff, 0xfe][..], "invalid utf-8")] {
        let mut payload = plain[HEADER_LEN..].to_vec();
        payload.extend_from_slice(b"DESC");
        payload.extend_from_slice(&(body.len() as u64).to_le_bytes());
        payload.extend_from_slice(body);
        let mut file = plain[..12].to_vec();
        file.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
        file.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        file.extend_from_slice(&payload);
        let e = ModalData::from_bytes(&file).expect_err("refused").to_string();
        assert!(e.contains("DESC section") && e.contains(says), "{e}");
    }
}
