//! Desired knife trajectories (§III-B): the guide curve y = a₂x² + a₁x + a₀ (eq. 7), its arc length
//! (eq. 8, in its correct form with the square) and the inverse, the quintic time law (9)–(11), the knife
//! heading θ = atan(dy/dx) (eq. 13 corrected) and R^d = R_init·Rz(−θ) (eqs. 12, 14), with velocities and
//! accelerations from the chain rule. Also the point-to-point moves between cuts (straight line, same
//! quintic law, heading interpolated the same way).

use lwr::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// R_init of eq. (12): knife (tool z) pointing down.
pub fn r_init() -> Matrix3 {
    Matrix3::new(-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0)
}

/// R^d = R_init·Rz(−θ) (eq. 14). Its angular velocity in world axes is θ̇·e_z (R_init flips z), so a
/// positive heading turns the knife's cutting direction from +x towards +y.
pub fn knife_rotation(theta: f64) -> Matrix3 {
    let (s, c) = lwr::trig::sin_cos(-theta);
    r_init() * Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// The heading θ of a rotation that is close to R_init·Rz(−θ) (the inverse of [`knife_rotation`] for
/// such rotations; for others, the rotation about world z that best matches).
pub fn heading_of(r: &Matrix3) -> f64 {
    let m = r_init().transpose() * r; // ≈ Rz(−θ)
    -(m[(1, 0)]).atan2(m[(0, 0)])
}

/// The quadratic guide curve y = a₂x² + a₁x + a₀ of eq. (7) (metres).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Quadratic {
    pub a0: f64,
    pub a1: f64,
    pub a2: f64,
}

impl Quadratic {
    pub fn y(&self, x: f64) -> f64 {
        (self.a2 * x + self.a1) * x + self.a0
    }
    /// dy/dx.
    pub fn slope(&self, x: f64) -> f64 {
        2.0 * self.a2 * x + self.a1
    }
    /// d²y/dx².
    pub fn curvature_term(&self) -> f64 {
        2.0 * self.a2
    }
    pub fn is_finite(&self) -> bool {
        self.a0.is_finite() && self.a1.is_finite() && self.a2.is_finite()
    }
}

/// ∫ √(1+u²) du = (u√(1+u²) + asinh u)/2.
fn primitive(u: f64) -> f64 {
    0.5 * (u * (1.0 + u * u).sqrt() + u.asinh())
}

/// ds/dx = √(1 + (dy/dx)²), the integrand of eq. (8).
fn arc_rate(c: &Quadratic, x: f64) -> f64 {
    (1.0 + c.slope(x).powi(2)).sqrt()
}

/// Arc length of the curve from `xa` to `x` (m): eq. (8) with the square the paper drops,
/// D = ∫ √(1 + (dy/dx)²) dx. Closed form for a curved line; for |a₂| tiny (where the closed form
/// cancels) 8-point Gauss–Legendre, exact to rounding for such nearly straight lines.
pub fn arc_length(c: &Quadratic, xa: f64, x: f64) -> f64 {
    arc_length_from(c, xa)(x)
}

/// [`arc_length`] from a fixed `xa` as a function of the end x, with the closed form's term at `xa`
/// evaluated once (the inverse evaluates many ends from one start).
fn arc_length_from(c: &Quadratic, xa: f64) -> impl Fn(f64) -> f64 + '_ {
    let start = primitive(c.slope(xa));
    move |x| {
        if (c.a2 * (x - xa)).abs() > 1e-6 {
            (primitive(c.slope(x)) - start) / (2.0 * c.a2)
        } else {
            gauss_legendre(|x| arc_rate(c, x), xa, x)
        }
    }
}

fn gauss_legendre(f: impl Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    const X: [f64; 4] =
        [0.183_434_642_495_649_8, 0.525_532_409_916_329, 0.796_666_477_413_626_7, 0.960_289_856_497_536_3];
    const W: [f64; 4] =
        [0.362_683_783_378_362, 0.313_706_645_877_887_3, 0.222_381_034_453_374_5, 0.101_228_536_290_376_3];
    let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
    let mut s = 0.0;
    for (x, w) in X.iter().zip(W.iter()) {
        s += w * (f(m + h * x) + f(m - h * x));
    }
    s * h
}

/// The inverse of [`arc_length`]: the x in [xa, xb] whose arc length from xa is `s` (clamped to the
/// interval). Newton's method on arc_length(x) − s, whose derivative √(1+y'²) is ≥ 1, from the
/// proportional guess, until a step is below 1e-15 m (the root to rounding); a step that would leave
/// the bracket of the root bisects it instead.
pub fn inverse_arc_length(c: &Quadratic, xa: f64, xb: f64, s: f64) -> f64 {
    let length = arc_length_from(c, xa);
    let total = length(xb);
    if !(s > 0.0) {
        return xa;
    }
    if s >= total {
        return xb;
    }
    let (mut lo, mut hi) = (xa, xb);
    let mut x = xa + (xb - xa) * s / total;
    for _ in 0..100 {
        let r = length(x) - s;
        if r > 0.0 {
            hi = x;
        } else {
            lo = x;
        }
        let newton = x - r / arc_rate(c, x);
        let next = if newton >= lo && newton <= hi { newton } else { 0.5 * (lo + hi) };
        let step = (next - x).abs();
        x = next;
        if step < 1e-15 {
            break;
        }
    }
    x
}

/// The quintic time law of eqs. (9)–(11): s(0) = 0, s(T) = D, ṡ = s̈ = 0 at both ends.
/// Returns (s, ṡ, s̈) at time `t` (clamped to [0, T]).
pub fn quintic(distance: f64, duration: f64, t: f64) -> (f64, f64, f64) {
    if !(duration > 0.0) {
        return (distance, 0.0, 0.0);
    }
    let tau = (t / duration).clamp(0.0, 1.0);
    let (t2, t3) = (tau * tau, tau * tau * tau);
    let s = distance * t3 * (10.0 - 15.0 * tau + 6.0 * t2);
    let sd = distance * 30.0 * t2 * (1.0 - 2.0 * tau + t2) / duration;
    let sdd = distance * 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2) / (duration * duration);
    (s, sd, sdd)
}

/// A desired knife state: tool-point position, velocity, acceleration (world, m, m/s, m/s²) and heading θ
/// with its rates (rad, rad/s, rad/s²); the orientation is R_init·Rz(−θ) and ω = θ̇ e_z.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct Desired {
    pub p: [f64; 3],
    pub v: [f64; 3],
    pub a: [f64; 3],
    pub theta: f64,
    pub theta_d: f64,
    pub theta_dd: f64,
}

impl Desired {
    pub fn at_rest(p: [f64; 3], theta: f64) -> Self {
        Self { p, theta, ..Default::default() }
    }
    pub fn position(&self) -> Vector3 {
        Vector3::from(self.p)
    }
    pub fn is_finite(&self) -> bool {
        self.p.iter().chain(&self.v).chain(&self.a).all(|x| x.is_finite())
            && self.theta.is_finite()
            && self.theta_d.is_finite()
            && self.theta_dd.is_finite()
    }
}

/// One cut: along the guide curve at constant depth z from x = xa to x = xb > xa in `duration` seconds
/// (the passages of docs/design.md §3 all cut towards increasing x).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CutTrajectory {
    pub curve: Quadratic,
    pub xa: f64,
    pub xb: f64,
    pub z: f64,
    pub duration: f64,
    /// Total arc length D (m).
    pub length: f64,
}

impl CutTrajectory {
    pub fn new(curve: Quadratic, xa: f64, xb: f64, z: f64, duration: f64) -> Self {
        let xb = xb.max(xa);
        Self { curve, xa, xb, z, duration, length: arc_length(&curve, xa, xb) }
    }

    /// The desired state at time `t` since the cut started.
    pub fn at(&self, t: f64) -> Desired {
        let c = &self.curve;
        let (s, sd, sdd) = quintic(self.length, self.duration, t);
        let x = inverse_arc_length(c, self.xa, self.xb, s);
        let yp = c.slope(x);
        let ypp = c.curvature_term();
        let g = (1.0 + yp * yp).sqrt(); // ds/dx (for x increasing)
        let gp = yp * ypp / g; // dg/dx
                               // s = ∫ g dx: ṡ = g ẋ, s̈ = g ẍ + g' ẋ².
        let xd = sd / g;
        let xdd = (sdd - gp * xd * xd) / g;
        let yd = yp * xd;
        let ydd = ypp * xd * xd + yp * xdd;
        // θ = atan(y'): θ̇ = y'' ẋ/(1+y'²), θ̈ = y'' ẍ/(1+y'²) − 2 y' y''² ẋ²/(1+y'²)² (y''' = 0).
        let den = 1.0 + yp * yp;
        let theta = yp.atan();
        let theta_d = ypp * xd / den;
        let theta_dd = ypp * xdd / den - 2.0 * yp * ypp * ypp * xd * xd / (den * den);
        Desired { p: [x, c.y(x), self.z], v: [xd, yd, 0.0], a: [xdd, ydd, 0.0], theta, theta_d, theta_dd }
    }
}

/// A point-to-point move: straight line in position, heading interpolated, both on the quintic law.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Move {
    pub from: [f64; 3],
    pub from_theta: f64,
    pub to: [f64; 3],
    pub to_theta: f64,
    pub duration: f64,
}

impl Move {
    pub fn at(&self, t: f64) -> Desired {
        let (u, ud, udd) = quintic(1.0, self.duration, t);
        let mut d = Desired::default();
        for i in 0..3 {
            let delta = self.to[i] - self.from[i];
            d.p[i] = self.from[i] + u * delta;
            d.v[i] = ud * delta;
            d.a[i] = udd * delta;
        }
        let dth = self.to_theta - self.from_theta;
        d.theta = self.from_theta + u * dth;
        d.theta_d = ud * dth;
        d.theta_dd = udd * dth;
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const C: Quadratic = Quadratic { a0: 0.42, a1: -0.8, a2: 0.8 }; // 0.22 + 0.8 (x − 0.5)²

    #[test]
    fn arc_length_closed_form_matches_quadrature() {
        let fine = {
            let n = 2000;
            let h = 0.28 / n as f64;
            (0..n)
                .map(|i| {
                    gauss_legendre(
                        |x| (1.0 + C.slope(x).powi(2)).sqrt(),
                        0.36 + i as f64 * h,
                        0.36 + (i + 1) as f64 * h,
                    )
                })
                .sum::<f64>()
        };
        assert!((arc_length(&C, 0.36, 0.64) - fine).abs() < 1e-14);
        // A straight line: √(1+a₁²)·Δx, through both branches.
        let line = Quadratic { a0: 0.1, a1: 0.3, a2: 0.0 };
        assert!((arc_length(&line, 0.36, 0.64) - 0.28 * (1.09f64).sqrt()).abs() < 1e-15);
        let nearly = Quadratic { a2: 1e-9, ..line };
        assert!((arc_length(&nearly, 0.36, 0.64) - 0.28 * (1.09f64).sqrt()).abs() < 1e-9);
    }

    #[test]
    fn inverse_arc_length_is_accurate_to_1e_9() {
        for c in [C, Quadratic { a0: 0.0, a1: 0.2, a2: -3.0 }, Quadratic { a0: 0.2, a1: 0.0, a2: 1e-8 }] {
            let total = arc_length(&c, 0.36, 0.64);
            for i in 0..=100 {
                let x = 0.36 + 0.28 * i as f64 / 100.0;
                let s = arc_length(&c, 0.36, x);
                let back = inverse_arc_length(&c, 0.36, 0.64, s);
                assert!((back - x).abs() < 1e-9, "{c:?} x {x} back {back}");
                let s2 = total * i as f64 / 100.0;
                let x2 = inverse_arc_length(&c, 0.36, 0.64, s2);
                assert!((arc_length(&c, 0.36, x2) - s2).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn quintic_meets_boundary_conditions() {
        let (d, t) = (0.3, 4.0);
        let (s0, v0, a0) = quintic(d, t, 0.0);
        let (s1, v1, a1) = quintic(d, t, t);
        assert_eq!((s0, v0, a0), (0.0, 0.0, 0.0));
        assert!((s1 - d).abs() < 1e-15 && v1.abs() < 1e-15 && a1.abs() < 1e-15);
        // Derivatives are consistent with finite differences.
        let h = 1e-6;
        for &tt in &[0.3, 1.7, 2.0, 3.9] {
            let (sp, vp, _) = quintic(d, t, tt + h);
            let (sm, vm, _) = quintic(d, t, tt - h);
            let (_, v, a) = quintic(d, t, tt);
            assert!(((sp - sm) / (2.0 * h) - v).abs() < 1e-8);
            assert!(((vp - vm) / (2.0 * h) - a).abs() < 1e-7);
        }
    }

    #[test]
    fn cut_trajectory_derivatives_are_consistent() {
        for (xa, xb) in [(0.36, 0.64), (0.40, 0.60)] {
            let cut = CutTrajectory::new(C, xa, xb, 0.35, 4.0);
            let start = cut.at(0.0);
            let end = cut.at(4.0);
            assert!((start.p[0] - xa).abs() < 1e-12 && (end.p[0] - xb).abs() < 1e-12);
            assert!((start.p[1] - C.y(xa)).abs() < 1e-12 && start.v.iter().all(|v| v.abs() < 1e-12));
            let h = 1e-5;
            for &t in &[0.5, 1.3, 2.0, 3.1] {
                let (p, m, d) = (cut.at(t + h), cut.at(t - h), cut.at(t));
                for i in 0..3 {
                    assert!(((p.p[i] - m.p[i]) / (2.0 * h) - d.v[i]).abs() < 1e-7, "v{i} at {t}");
                    assert!(((p.v[i] - m.v[i]) / (2.0 * h) - d.a[i]).abs() < 1e-6, "a{i} at {t}");
                }
                assert!(((p.theta - m.theta) / (2.0 * h) - d.theta_d).abs() < 1e-7);
                assert!(((p.theta_d - m.theta_d) / (2.0 * h) - d.theta_dd).abs() < 1e-6);
                // On the curve, heading along its tangent.
                assert!((d.p[1] - C.y(d.p[0])).abs() < 1e-14);
                assert!((d.theta.tan() - C.slope(d.p[0])).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn knife_rotation_and_heading() {
        assert_eq!(knife_rotation(0.0), r_init());
        for th in [-0.22, 0.0, 0.1, 0.5] {
            let r = knife_rotation(th);
            assert!((heading_of(&r) - th).abs() < 1e-14);
            // The knife's x axis (cutting direction) is R_init's −x rotated by +θ about world z.
            let xa = r.column(0);
            assert!((xa[0] + th.cos()).abs() < 1e-14 && (xa[1] + th.sin()).abs() < 1e-14);
            // ω = θ̇ e_z: R(θ+h) ≈ exp(h e_z) R(θ).
            let h = 1e-7;
            let w = lwr::math::log3(&(knife_rotation(th + h) * r.transpose())) / h;
            assert!((w - Vector3::new(0.0, 0.0, 1.0)).norm() < 1e-6);
        }
    }

    #[test]
    fn move_ends_at_rest() {
        let m =
            Move { from: [0.36, 0.21, 0.45], from_theta: 0.0, to: [0.36, 0.27, 0.45], to_theta: -0.22, duration: 1.5 };
        let (a, b) = (m.at(0.0), m.at(1.5));
        assert_eq!(a.p, m.from);
        assert!((b.p[1] - 0.27).abs() < 1e-15 && (b.theta + 0.22).abs() < 1e-15);
        assert!(b.v.iter().chain(&b.a).all(|x| x.abs() < 1e-14));
    }
}
