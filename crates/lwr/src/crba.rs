//! Joint-space inertia matrix A(q) by the composite-rigid-body algorithm (eq. 2), in world axes.
//!
//! For each link the spatial inertia about the **world origin** is kept as (mass m, first moment
//! h = m c, rotational inertia K = R I_c Rᵀ + m(|c|² 1 − c cᵀ)); the composite of links j..7 is their
//! sum. A unit rate of joint j (axis z_j through o_j) moves the composite with ω = z_j and origin
//! velocity v₀ = o_j × z_j; its momentum is `p = m v₀ − h × z_j`, `L₀ = K z_j + h × v₀` (about the
//! world origin), and `A_ij = z_i · L₀ + (o_i × z_i) · p` for i ≤ j (the Plücker product of joint i's
//! axis with that momentum). Rotor inertias are added to the diagonal.

use crate::data::Data;
use crate::math::{Matrix3, Matrix7, Vector3, Vector7, NJ};
use crate::model::Model;

/// Computes A(q) (kg·m², symmetric, both triangles) at `q`. Also updates `data.frames`.
/// Stores it in `data.mass_matrix`.
pub fn mass_matrix<'a>(model: &Model, data: &'a mut Data, q: &Vector7) -> &'a Matrix7 {
    crate::kinematics::forward(model, data, q);
    compute_from_frames(model, data);
    &data.mass_matrix
}

/// A(q) from the frames already in `data`.
pub(crate) fn compute_from_frames(model: &Model, data: &mut Data) {
    let inertials = model.inertials();
    // Backward sum of the world inertias of links 7..1.
    let mut mc = 0.0;
    let mut hc = Vector3::zeros();
    let mut kc = Matrix3::zeros();
    for k in (0..NJ).rev() {
        let f = &data.frames[k + 1];
        let inr = &inertials[k];
        let r = &f.rotation;
        let c = f.translation + r * inr.com;
        let ic = r * inr.inertia_com * r.transpose();
        let m = inr.mass;
        let cc = c.norm_squared();
        let mut kk = ic;
        for i in 0..3 {
            kk[(i, i)] += m * cc;
            for j in 0..3 {
                kk[(i, j)] -= m * c[i] * c[j];
            }
        }
        mc += m;
        hc += c * m;
        kc += kk;
        data.comp_mass[k] = mc;
        data.comp_h[k] = hc;
        data.comp_k[k] = kc;
    }
    // Plücker axes of the joints, world origin: s_i = [z_i; o_i × z_i].
    let mut z = [Vector3::zeros(); NJ];
    let mut oz = [Vector3::zeros(); NJ];
    for k in 0..NJ {
        let f = &data.frames[k + 1];
        z[k] = f.rotation.column(2).into_owned();
        oz[k] = f.translation.cross(&z[k]);
    }
    let rotor = model.rotor_inertia();
    for j in 0..NJ {
        let (m, h, kk) = (data.comp_mass[j], &data.comp_h[j], &data.comp_k[j]);
        let v0 = oz[j];
        let p = v0 * m - h.cross(&z[j]);
        let l = kk * z[j] + h.cross(&v0);
        for i in 0..=j {
            let a = z[i].dot(&l) + oz[i].dot(&p);
            data.mass_matrix[(i, j)] = a;
            data.mass_matrix[(j, i)] = a;
        }
        data.mass_matrix[(j, j)] += rotor[j];
    }
}
