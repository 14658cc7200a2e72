//! Forward dynamics by a Cholesky solve of A(q): q̈ = A⁻¹(τ + Jᵀ F − H). An alternative to
//! [`crate::aba`] with the same conventions (see `benches/lwr.rs` for their relative cost); useful
//! when A(q) and H are computed anyway, as in [`crate::Data::update_all`].

use crate::data::Data;
use crate::math::{Vector6, Vector7};
use crate::model::Model;

/// q̈ (rad/s²) from A(q) q̈ + H(q, q̇) = τ + Jᵀ F; same arguments and sign conventions as
/// [`crate::aba::aba`]. Returns `None` if A(q) is not numerically positive definite (cannot happen
/// for a model that passed validation). Stores q̈ in `data.qdd`.
pub fn forward_dynamics_cholesky(
    model: &Model,
    data: &mut Data,
    q: &Vector7,
    qd: &Vector7,
    tau: &Vector7,
    wrench_on_tool: Option<&Vector6>,
) -> Option<Vector7> {
    crate::kinematics::forward(model, data, q);
    crate::crba::compute_from_frames(model, data);
    let h = crate::rnea::compute_from_rotations(model, data, qd, None, true, None);
    data.nonlinear_effects = h;
    let mut rhs = tau - h;
    if let Some(w) = wrench_on_tool {
        crate::jacobian::compute_from_frames(model, data);
        rhs += data.jacobian.tr_mul(w);
    }
    let chol = data.mass_matrix.cholesky()?;
    chol.solve_mut(&mut rhs);
    data.qdd = rhs;
    Some(rhs)
}
