//! The sign convention for det A (one convention, used everywhere in rps3).
//!
//! D (the Jacobian determinant of (F1, F2, F3, N), `DkpSystem::jac_det`) is odd in the quaternion:
//! q and -q are the same pose but give opposite signs of D. The sign of det A of a *pose* is
//! therefore fixed by a chart, the paper's:
//!
//! **det A of a pose := sign of D at the quaternion representative whose chart coordinate is
//! positive** (q4 > 0 in OM1, q1 > 0 in OM2). On the chart boundary (that coordinate = 0) the
//! representative is the one whose first nonzero coordinate in the order
//! OM1: (q4, q2, q3), OM2: (q1, q2, q3) is positive.
//!
//! With this convention det A > 0 exactly where the paper's printed S_OM < 0 (D t = -48 S_OM
//! modulo N, t the chart coordinate), which is what Table 1 calls det A > 0 (tested against
//! `table1.json`).

use super::algebra;
use super::system::{DkpSystem, Om};

/// Order in which the quaternion unknowns decide the representative (indices into the unknowns).
pub fn chart_order(om: Om) -> [usize; 3] {
    match om {
        Om::One => [3, 1, 2], // q4, q2, q3
        Om::Two => [1, 2, 3], // q1, q2, q3
    }
}

/// +1 if the unknowns `u` are already the chart representative, -1 if the representative is
/// (z, -q); `None` if all three quaternion unknowns are 0 (no unit quaternion) or not finite.
pub fn chart_orientation(om: Om, u: &[f64; 4]) -> Option<i8> {
    if u.iter().any(|v| !v.is_finite()) {
        return None;
    }
    for &i in &chart_order(om) {
        if u[i] > 0.0 {
            return Some(1);
        }
        if u[i] < 0.0 {
            return Some(-1);
        }
    }
    None
}

/// Exact version of [`chart_orientation`] for rational unknowns.
pub fn chart_orientation_exact(om: Om, u: &[rug::Rational; 4]) -> Option<i8> {
    for &i in &chart_order(om) {
        match u[i].cmp0() {
            std::cmp::Ordering::Greater => return Some(1),
            std::cmp::Ordering::Less => return Some(-1),
            std::cmp::Ordering::Equal => {}
        }
    }
    None
}

/// The chart representative of the pose given by `u`: (z, q) or (z, -q).
///
/// # Examples
///
/// ```
/// use rps3::robot::{chart_representative, dkp_system, Design, Om};
///
/// // -q of the Table 1 pose P3 (q4 < 0): the representative has q4 > 0.
/// let u = [3.0, -0.85, 0.0, -0.53];
/// assert_eq!(chart_representative(Om::One, &u), Some([3.0, 0.85, 0.0, 0.53]));
/// // So det A is a property of the pose, not of the sign of q.
/// let sys = dkp_system(&Design::unit(), Om::One);
/// assert_eq!(sys.det_a_sign_chart(&u), sys.det_a_sign_chart(&[3.0, 0.85, 0.0, 0.53]));
/// assert_eq!(chart_representative(Om::One, &[1.0, 0.0, 0.0, 0.0]), None); // no unit quaternion
/// ```
pub fn chart_representative(om: Om, u: &[f64; 4]) -> Option<[f64; 4]> {
    let s = chart_orientation(om, u)? as f64;
    Some([u[0], s * u[1], s * u[2], s * u[3]])
}

impl DkpSystem {
    /// D at the chart representative of `u` (f64, not certified): positive means det A > 0.
    /// `None` if `u` has no chart representative (see [`chart_orientation`]).
    pub fn det_a_chart(&self, u: &[f64; 4]) -> Option<f64> {
        let s = chart_orientation(self.om, u)? as f64;
        Some(s * algebra::eval_f64(&self.jac_det, u))
    }

    /// Sign of det A of the pose `u` (+1 or -1) under the convention of this module, from an f64
    /// evaluation of D with a rigorous a-priori rounding-error bound (the point `u` itself taken
    /// as exact): `None` when |D(u)| does not exceed the bound (too close to a singularity to
    /// tell in f64; use interval or exact evaluation) or `u` has no chart representative.
    pub fn det_a_sign_chart(&self, u: &[f64; 4]) -> Option<i8> {
        let s = chart_orientation(self.om, u)?;
        let (v, err) = algebra::eval_f64_with_error(&self.jac_det, u);
        if !v.is_finite() || !err.is_finite() || v.abs() <= err {
            return None;
        }
        Some(if v > 0.0 { s } else { -s })
    }

    /// Exact sign of det A at rational unknowns (0 on the singularity); `None` if `u` has no
    /// chart representative.
    pub fn det_a_sign_exact(&self, u: &[rug::Rational; 4]) -> Option<i8> {
        let s = chart_orientation_exact(self.om, u)?;
        let v = algebra::eval_exact(&self.jac_det, u);
        Some(s * v.cmp0() as i8)
    }
}
