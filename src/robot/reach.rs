//! A necessary condition on the joint lengths for any pose, exact: two legs cannot differ in
//! length by more than the two triangles' sides between them.
//!
//! Why: for lengths far out of the robot's scale (`rps3 solve --rho 1e300,3,3`) the f64 search
//! cannot even represent the squared lengths, while the answer (no pose) follows from the
//! geometry alone. Legs i and j join A_i to B_i and A_j to B_j, with B = P + R b for a rotation
//! R (the rotation matrix is orthogonal on the unit sphere, where every real solution lies), so
//! |B_i B_j| = |b_i b_j|. The triangle inequality along A_j -> A_i -> B_i -> B_j gives
//!
//!   rho_j = |A_j B_j| <= |A_j A_i| + rho_i + |B_i B_j|,
//!
//! hence |rho_i - rho_j| <= |A_i A_j| + |b_i b_j| (= sqrt3 (g + h) for the equilateral triangles).
//! A joint position that violates it for some pair has no pose in either operation mode. Both
//! sides are square roots of rationals; the comparison below squares twice, exactly.

use super::geometry::{base_vertices, platform_vertices, Design, Vec3};
use rug::Rational;

/// |p - q|^2 for two vertices of the plane z = 0, exactly; None if it is not rational (it always
/// is for the triangles of the model: the sqrt3 parts cancel).
fn squared_distance(p: &Vec3, q: &Vec3) -> Option<Rational> {
    let mut s = super::algebra::Qs::zero();
    for k in 0..3 {
        let d = p[k].sub(&q[k]);
        s = s.add(&d.mul(&d));
    }
    if s.b == 0 { Some(s.a) } else { None }
}

/// (|A_i A_j|^2, |b_i b_j|^2) for legs i, j (0-based), from the geometry.
pub fn side_squares(design: &Design, i: usize, j: usize) -> Option<(Rational, Rational)> {
    let (a, b) = (base_vertices(design), platform_vertices(design));
    Some((squared_distance(&a[i], &a[j])?, squared_distance(&b[i], &b[j])?))
}

/// True when |rho_i - rho_j| > |A_i A_j| + |b_i b_j| exactly (legs i and j, 0-based, cannot
/// both close). With t = (rho_i - rho_j)^2 - dA^2 - dB^2 the test is t > 2 dA dB, i.e.
/// t > 0 and t^2 > 4 dA^2 dB^2.
pub fn legs_cannot_close(design: &Design, rho: &[Rational; 3], i: usize, j: usize) -> bool {
    let Some((da2, db2)) = side_squares(design, i, j) else { return false };
    let diff = Rational::from(&rho[i] - &rho[j]);
    let t = Rational::from(&diff * &diff) - &da2 - &db2;
    if t <= 0 {
        return false;
    }
    let lhs = Rational::from(&t * &t);
    let rhs = da2 * db2 * 4u32;
    lhs > rhs
}

/// The first pair of legs (i < j, 0-based) that cannot both close, if any: then the joint
/// position has no pose.
///
/// # Examples
///
/// ```
/// use rps3::robot::{reach::separated_legs, Design};
/// use rug::Rational;
///
/// let rho = |a: i64, b: i64, c: i64| [Rational::from(a), Rational::from(b), Rational::from(c)];
/// // sqrt3 (g + h) = 2 sqrt3 ~ 3.46 for the unit design
/// assert_eq!(separated_legs(&Design::unit(), &rho(7, 3, 3)), Some((0, 1)));
/// assert_eq!(separated_legs(&Design::unit(), &rho(6, 3, 3)), None);
/// ```
pub fn separated_legs(design: &Design, rho: &[Rational; 3]) -> Option<(usize, usize)> {
    [(0, 1), (0, 2), (1, 2)].into_iter().find(|&(i, j)| legs_cannot_close(design, rho, i, j))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sides_are_sqrt3_times_the_circumradii() {
        let d = Design::new(Rational::from(2), Rational::from((1, 3))).unwrap();
        for (i, j) in [(0, 1), (0, 2), (1, 2)] {
            let (a, b) = side_squares(&d, i, j).unwrap();
            assert_eq!(a, 12, "3 g^2");
            assert_eq!(b, Rational::from((1, 3)), "3 h^2");
        }
    }

    #[test]
    fn the_bound_is_tight_and_exact() {
        // g = h = 1: the bound is 2 sqrt3 = sqrt 12; rho1 - rho2 = 7/2 (12.25 > 12) separates,
        // 69/20 (11.9025 < 12) does not.
        let d = Design::unit();
        let r = |a: Rational| [a + 1u32, Rational::from(1), Rational::from(1)];
        assert!(legs_cannot_close(&d, &r(Rational::from((7, 2))), 0, 1));
        assert!(!legs_cannot_close(&d, &r(Rational::from((69, 20))), 0, 1));
        assert!(legs_cannot_close(&d, &r(Rational::from((7, 2))), 1, 0), "symmetric");
        // huge lengths: exact, no overflow
        let big = crate::robot::parse_positive_rational("1e300").unwrap();
        assert_eq!(separated_legs(&d, &[big, Rational::from(3), Rational::from(3)]), Some((0, 1)));
    }
}
