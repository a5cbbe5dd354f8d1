//! Poses in f64 straight from the geometry (rotation matrix, platform centre from the plane
//! constraints, leg vectors), independent of the polynomial derivation: the inverse kinematics
//! rho_i = ||A_i - B_i|| used by trajectories, and a cross-check of the polynomials in the tests.
//! Not certified (f64).

use super::geometry::Design;
use super::system::Om;

/// A pose: platform centre P and rotation matrix R (columns u, v, w).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    pub p: [f64; 3],
    pub r: [[f64; 3]; 3],
}

/// The paper's rotation matrix of the quaternion q = (q1, q2, q3, q4), q1 the scalar part
/// (a rotation when |q| = 1).
pub fn rotation_f64(q: &[f64; 4]) -> [[f64; 3]; 3] {
    let [q1, q2, q3, q4] = *q;
    [
        [2.0 * q1 * q1 + 2.0 * q2 * q2 - 1.0, -2.0 * q1 * q4 + 2.0 * q2 * q3, 2.0 * q1 * q3 + 2.0 * q2 * q4],
        [2.0 * q1 * q4 + 2.0 * q2 * q3, 2.0 * q1 * q1 + 2.0 * q3 * q3 - 1.0, -2.0 * q1 * q2 + 2.0 * q3 * q4],
        [-2.0 * q1 * q3 + 2.0 * q2 * q4, 2.0 * q1 * q2 + 2.0 * q3 * q4, 2.0 * q1 * q1 + 2.0 * q4 * q4 - 1.0],
    ]
}

fn vertex(radius: f64, k: usize) -> [f64; 3] {
    let r3 = 3f64.sqrt();
    match k {
        0 => [radius, 0.0, 0.0],
        1 => [-radius / 2.0, radius * r3 / 2.0, 0.0],
        _ => [-radius / 2.0, -radius * r3 / 2.0, 0.0],
    }
}

/// The pose of the unknowns `u` of a mode: R from the quaternion, z = u[0], and x, y from the
/// paper's formulas y = -h u_y, x = h (sqrt3 u_x - sqrt3 v_y - 3 u_y + 3 v_x) sqrt3 / 6.
pub fn pose(design: &Design, om: Om, u: &[f64; 4]) -> Pose {
    let h = design.h.to_f64();
    let r = rotation_f64(&om.quaternion(u));
    let r3 = 3f64.sqrt();
    let (ux, uy, vx, vy) = (r[0][0], r[1][0], r[0][1], r[1][1]);
    let y = -h * uy;
    let x = h * (r3 * ux - r3 * vy - 3.0 * uy + 3.0 * vx) * r3 / 6.0;
    Pose { p: [x, y, u[0]], r }
}

/// Base vertex A_i and platform vertex B_i = P + R b_i (i = 0, 1, 2) of a pose.
pub fn joints(design: &Design, pose: &Pose) -> [([f64; 3], [f64; 3]); 3] {
    let (g, h) = (design.g.to_f64(), design.h.to_f64());
    [0, 1, 2].map(|i| {
        let a = vertex(g, i);
        let b = vertex(h, i);
        let mut bb = pose.p;
        for (k, c) in bb.iter_mut().enumerate() {
            *c += (0..3).map(|j| pose.r[k][j] * b[j]).sum::<f64>();
        }
        (a, bb)
    })
}

/// Inverse kinematics: the joint lengths rho_i = ||A_i - B_i|| of the pose `u` (unknowns of
/// `om`; the quaternion part should be a unit vector, see [`normalize_unknowns`]).
///
/// # Examples
///
/// The Table 1 pose P3 of OM1, printed with two decimals, lies above rho = (3.90, 3.24, 3.24);
/// q and -q are the same pose.
///
/// ```
/// use rps3::robot::{inverse_kinematics, normalize_unknowns, Design, Om};
///
/// let p3 = normalize_unknowns(&[3.0, 0.85, 0.0, 0.53]).unwrap();
/// let rho = inverse_kinematics(&Design::unit(), Om::One, &p3);
/// for (r, printed) in rho.iter().zip([3.90, 3.24, 3.24]) {
///     assert!((r - printed).abs() < 0.03, "{rho:?}");
/// }
/// let minus = [p3[0], -p3[1], -p3[2], -p3[3]];
/// let again = inverse_kinematics(&Design::unit(), Om::One, &minus);
/// assert!((0..3).all(|i| (again[i] - rho[i]).abs() < 1e-12));
/// ```
pub fn inverse_kinematics(design: &Design, om: Om, u: &[f64; 4]) -> [f64; 3] {
    let pz = pose(design, om, u);
    joints(design, &pz).map(|(a, b)| ((0..3).map(|k| (a[k] - b[k]).powi(2)).sum::<f64>()).sqrt())
}

/// The unknowns with the quaternion part scaled to unit length (for interpolated poses);
/// `None` if it is zero or not finite.
pub fn normalize_unknowns(u: &[f64; 4]) -> Option<[f64; 4]> {
    let n = (u[1] * u[1] + u[2] * u[2] + u[3] * u[3]).sqrt();
    if !(n.is_finite() && n > 0.0 && u[0].is_finite()) {
        return None;
    }
    Some([u[0], u[1] / n, u[2] / n, u[3] / n])
}

/// The three revolute-plane constraints n_i . B_i (zero for a pose of the robot), with the
/// normals n_i = e_z x A_i / g.
pub fn plane_residuals(design: &Design, pose: &Pose) -> [f64; 3] {
    let g = design.g.to_f64();
    joints(design, pose).map(|(a, b)| (-a[1] * b[0] + a[0] * b[1]) / g)
}
