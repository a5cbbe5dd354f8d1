//! The 3-RPS geometry as exact polynomials: base and platform triangles, the quaternion rotation
//! matrix of the paper, the three revolute-plane constraints and their solution for x and y, and
//! the squared leg lengths.
//!
//! Everything lives in the "full ring" Q[z, q1, q2, q3, q4, s] where s stands for sqrt3 and is
//! kept reduced modulo s^2 - 3 ([`algebra::reduce_sqrt3`]).

use super::algebra::{self, Qs};
use crate::poly::MPoly;
use rug::Rational;

/// Design of the robot: circumradius `g` of the base triangle, `h` of the platform triangle.
#[derive(Clone, Debug, PartialEq, Eq, Hash, serde::Serialize)]
pub struct Design {
    pub g: Rational,
    pub h: Rational,
}

impl Design {
    /// A design; both radii must be positive.
    ///
    /// # Examples
    ///
    /// ```
    /// use rps3::robot::Design;
    /// use rug::Rational;
    ///
    /// let d = Design::new(Rational::from(2), Rational::from((1, 2))).unwrap();
    /// assert_eq!((d.g, d.h), (Rational::from(2), Rational::from((1, 2))));
    /// assert_eq!(Design::unit(), Design::new(Rational::from(1), Rational::from(1)).unwrap());
    /// assert!(Design::new(Rational::from(0), Rational::from(1)).is_err());
    /// ```
    pub fn new(g: Rational, h: Rational) -> Result<Design, String> {
        if g <= 0 {
            return Err(format!("the base circumradius g must be positive, got {g}"));
        }
        if h <= 0 {
            return Err(format!("the platform circumradius h must be positive, got {h}"));
        }
        Ok(Design { g, h })
    }
    /// The unit robot of the paper, g = h = 1.
    pub fn unit() -> Design {
        Design { g: Rational::from(1), h: Rational::from(1) }
    }
    /// h/g: the one number that matters up to scale (docs/math.md, "Only h/g matters").
    pub fn ratio(&self) -> Rational {
        Rational::from(&self.h / &self.g)
    }
    /// The design scaled by lambda > 0: (lambda g, lambda h), joint lengths lambda rho.
    pub fn scaled(&self, lambda: &Rational) -> Design {
        Design { g: Rational::from(&self.g * lambda), h: Rational::from(&self.h * lambda) }
    }
    /// lambda with `other` = lambda `self`, if `other` is a multiple of this design.
    pub fn scale_to(&self, other: &Design) -> Option<Rational> {
        let lambda = Rational::from(&other.g / &self.g);
        (Rational::from(&self.h * &lambda) == other.h).then_some(lambda)
    }
    /// The least integer lambda >= 1 that makes both radii integers (the lcm of their
    /// denominators): exact proofs that reduce modulo primes take integer designs.
    pub fn integer_multiple(&self) -> Rational {
        Rational::from(rug::Integer::from(self.g.denom().lcm_ref(self.h.denom())))
    }
    /// True for g = h = 1 (the paper's design, whose DV certificates are committed).
    pub fn is_unit(&self) -> bool {
        *self == Design::unit()
    }
}

/// The scaling law for a polynomial P(u1, u2, u3) in the squared lengths u_i = rho_i^2: if P is
/// the DV of the design lambda d, then P(lambda^2 u) (made primitive) is the DV of d, since the
/// poses of d at rho are those of lambda d at lambda rho (docs/math.md).
pub fn dv_of_submultiple(p: &crate::poly::MPoly, lambda: &Rational) -> crate::poly::MPoly {
    let k = Rational::from(lambda * lambda);
    let n = p.nvars();
    let images: Vec<crate::poly::MPoly> = (0..n).map(|i| crate::poly::MPoly::var(n, i).scale(&k)).collect();
    let q = p.compose(&images);
    if q.is_zero() {
        q
    } else {
        q.primitive_part()
    }
}

/// Number of variables of the full ring and their indices.
pub const FULL_NVARS: usize = 6;
pub const VAR_Z: usize = 0;
/// q_k (k = 1..4, the paper's numbering) is variable `VAR_Q[k - 1]`.
pub const VAR_Q: [usize; 4] = [1, 2, 3, 4];
pub const VAR_S: usize = 5;
/// Names of the full ring's variables (for printing).
pub const FULL_NAMES: [&str; FULL_NVARS] = ["z", "q1", "q2", "q3", "q4", "s"];

/// A point of the plane z = 0 with coordinates in Q(sqrt3).
pub type Vec3 = [Qs; 3];

/// The vertex `radius * (cos(2 pi k/3), sin(2 pi k/3), 0)`, k = 0, 1, 2, exactly:
/// (r, 0), (-r/2, r sqrt3/2), (-r/2, -r sqrt3/2), as printed in the paper for A_i and b_i.
pub fn triangle_vertex(radius: &Rational, k: usize) -> Vec3 {
    let half = Rational::from(radius / 2u32);
    match k {
        0 => [Qs::rat(radius.clone()), Qs::zero(), Qs::zero()],
        1 => [Qs::rat(Rational::from(-&half)), Qs::new(Rational::new(), half), Qs::zero()],
        2 => [Qs::rat(Rational::from(-&half)), Qs::new(Rational::new(), Rational::from(-&half)), Qs::zero()],
        _ => panic!("triangle_vertex: k must be 0, 1 or 2"),
    }
}

/// Base vertices A_1, A_2, A_3 (circumradius g).
pub fn base_vertices(d: &Design) -> [Vec3; 3] {
    [0, 1, 2].map(|k| triangle_vertex(&d.g, k))
}

/// Platform vertices b_1, b_2, b_3 in the moving frame (circumradius h).
pub fn platform_vertices(d: &Design) -> [Vec3; 3] {
    [0, 1, 2].map(|k| triangle_vertex(&d.h, k))
}

/// A constant vector as polynomials of the full ring.
pub fn vec_poly(v: &Vec3) -> [MPoly; 3] {
    [0, 1, 2].map(|i| v[i].to_poly(FULL_NVARS, VAR_S))
}

fn q(k: usize) -> MPoly {
    MPoly::var(FULL_NVARS, VAR_Q[k - 1])
}

fn c(n: i64) -> MPoly {
    MPoly::constant(FULL_NVARS, Rational::from(n))
}

/// 2 q_a q_b + sign * 2 q_c q_d.
fn two_products(a: usize, b: usize, sign: i64, cc: usize, d: usize) -> MPoly {
    let p = algebra::scale(&algebra::mul(&q(a), &q(b)), &Rational::from(2));
    let r = algebra::scale(&algebra::mul(&q(cc), &q(d)), &Rational::from(2 * sign));
    algebra::add(&p, &r)
}

/// 2 q1^2 + 2 q_k^2 - 1.
fn diagonal(k: usize) -> MPoly {
    let p = algebra::add(&algebra::mul(&q(1), &q(1)), &algebra::mul(&q(k), &q(k)));
    algebra::sub(&algebra::scale(&p, &Rational::from(2)), &c(1))
}

/// The paper's quaternion rotation matrix (q1 the scalar part), entry [row][column]; it is a
/// rotation exactly on the unit sphere q1^2 + q2^2 + q3^2 + q4^2 = 1 (its diagonal uses the
/// relation). Columns are u, v, w.
pub fn rotation_matrix() -> [[MPoly; 3]; 3] {
    [
        [diagonal(2), two_products(2, 3, -1, 1, 4), two_products(1, 3, 1, 2, 4)],
        [two_products(1, 4, 1, 2, 3), diagonal(3), two_products(3, 4, -1, 1, 2)],
        [two_products(2, 4, -1, 1, 3), two_products(1, 2, 1, 3, 4), diagonal(4)],
    ]
}

/// R v for a constant vector v.
pub fn rotate(r: &[[MPoly; 3]; 3], v: &Vec3) -> [MPoly; 3] {
    let vp = vec_poly(v);
    [0, 1, 2].map(|i| algebra::reduce_sqrt3(&algebra::dot(&r[i], &vp), VAR_S))
}

/// The unit quaternion relation q1^2 + q2^2 + q3^2 + q4^2 - 1 in the full ring.
pub fn unit_quaternion_relation() -> MPoly {
    let mut n = c(-1);
    for k in 1..=4 {
        n = algebra::add(&n, &algebra::mul(&q(k), &q(k)));
    }
    n
}

/// Normal of the plane in which leg i moves: the revolute axis at A_i is horizontal and
/// orthogonal to OA_i, so the leg stays in the vertical plane through O and A_i, whose normal is
/// e_z x A_i = (-A_iy, A_ix, 0). (The paper writes the same planes scaled by 2/g, 2/g, 2/g.)
pub fn plane_normal(a: &Vec3) -> Vec3 {
    [a[1].neg(), a[0].clone(), Qs::zero()]
}

/// The revolute-plane constraints solved for the platform centre, in the full ring.
#[derive(Clone, Debug)]
pub struct PlaneSolution {
    /// x and y of P from constraints 1 and 3 (the paper's choice of the two equations).
    pub x: MPoly,
    pub y: MPoly,
    /// Constraint 2 with that x and y substituted: the consistency condition.
    pub residual: MPoly,
    /// The three constraints n_i . (P + R b_i) with x, y still free are
    /// `coeff_x[i] x + coeff_y[i] y + rest[i]`.
    pub coeff_x: [Qs; 3],
    pub coeff_y: [Qs; 3],
    pub rest: [MPoly; 3],
}

impl PlaneSolution {
    /// The constant k in Q(sqrt3) with residual = k q1 q4, if the residual has that form (it has:
    /// this is how the code shows that the third constraint is q1 q4 = 0). Exact, no use of N.
    pub fn q1q4_multiple(&self) -> Option<Qs> {
        let mut k = Qs::zero();
        for (e, c) in self.residual.terms() {
            let mut rest = e.clone();
            if rest[VAR_Q[0]] != 1 || rest[VAR_Q[3]] != 1 || rest[VAR_S] > 1 {
                return None;
            }
            let sdeg = rest[VAR_S];
            rest[VAR_Q[0]] = 0;
            rest[VAR_Q[3]] = 0;
            rest[VAR_S] = 0;
            if rest.iter().any(|&x| x != 0) {
                return None;
            }
            if sdeg == 0 { k.a = c.clone() } else { k.b = c.clone() }
        }
        if k.is_zero() { None } else { Some(k) }
    }
}

/// Solves the plane constraints n_i . B_i = 0, B_i = P + R b_i, for x and y: they are linear in
/// (x, y) with constant coefficients in Q(sqrt3) (the normals are horizontal, so z drops out),
/// and two of them determine x and y by Cramer's rule.
pub fn solve_plane_constraints(d: &Design) -> PlaneSolution {
    let r = rotation_matrix();
    let a = base_vertices(d);
    let b = platform_vertices(d);
    let mut coeff_x = Vec::new();
    let mut coeff_y = Vec::new();
    let mut rest = Vec::new();
    for i in 0..3 {
        let n = plane_normal(&a[i]);
        let rb = rotate(&r, &b[i]);
        coeff_x.push(n[0].clone());
        coeff_y.push(n[1].clone());
        rest.push(algebra::reduce_sqrt3(&algebra::dot(&vec_poly(&n), &rb), VAR_S));
    }
    // Cramer on rows (1, 3): [cx1 cy1; cx3 cy3] (x, y) = (-rest1, -rest3).
    let (i, j) = (0, 2);
    let det = coeff_x[i].mul(&coeff_y[j]).sub(&coeff_x[j].mul(&coeff_y[i]));
    let inv = det.inv().expect("plane constraints 1 and 3 are independent");
    let mulc = |k: &Qs, p: &MPoly| algebra::reduce_sqrt3(&algebra::mul(&k.to_poly(FULL_NVARS, VAR_S), p), VAR_S);
    // x = (-rest_i cy_j + rest_j cy_i)/det, y = (-cx_i rest_j + cx_j rest_i)/det.
    let x = mulc(&inv, &algebra::sub(&mulc(&coeff_y[i], &rest[j]), &mulc(&coeff_y[j], &rest[i])));
    let y = mulc(&inv, &algebra::sub(&mulc(&coeff_x[j], &rest[i]), &mulc(&coeff_x[i], &rest[j])));
    let k = 1;
    let residual = algebra::add(
        &algebra::add(&mulc(&coeff_x[k], &x), &mulc(&coeff_y[k], &y)),
        &rest[k],
    );
    let to3 = |v: Vec<Qs>| -> [Qs; 3] { [v[0].clone(), v[1].clone(), v[2].clone()] };
    let rest3 = [rest[0].clone(), rest[1].clone(), rest[2].clone()];
    PlaneSolution { x, y, residual, coeff_x: to3(coeff_x), coeff_y: to3(coeff_y), rest: rest3 }
}

/// The squared leg lengths f_i = ||A_i - B_i||^2 with B_i = P + R b_i and P = (x, y, z), in the
/// full ring (reduced modulo s^2 - 3). No use of the unit relation is made here.
pub fn squared_leg_lengths(d: &Design, x: &MPoly, y: &MPoly) -> [MPoly; 3] {
    let r = rotation_matrix();
    let a = base_vertices(d);
    let b = platform_vertices(d);
    let p = [x.clone(), y.clone(), MPoly::var(FULL_NVARS, VAR_Z)];
    [0, 1, 2].map(|i| {
        let ai = vec_poly(&a[i]);
        let rb = rotate(&r, &b[i]);
        let diff: Vec<MPoly> = (0..3).map(|k| algebra::sub(&algebra::sub(&ai[k], &p[k]), &rb[k])).collect();
        algebra::reduce_sqrt3(&algebra::dot(&diff, &diff), VAR_S)
    })
}

/// 3 g^2 + 3 h^2 + 3 (x^2 + y^2) - 2 sum_i A_i . (R b_i): the sum of the three squared leg lengths
/// minus 3 z^2, using only sum A_i = sum b_i = 0 and |R b_i| = h (true on the unit sphere).
pub fn leg_sum_without_z(d: &Design, x: &MPoly, y: &MPoly) -> MPoly {
    let r = rotation_matrix();
    let a = base_vertices(d);
    let b = platform_vertices(d);
    let three = Rational::from(3);
    let g2 = Rational::from(&d.g * &d.g);
    let h2 = Rational::from(&d.h * &d.h);
    let mut out = MPoly::constant(FULL_NVARS, (g2 + h2) * 3u32);
    out = algebra::add(&out, &algebra::scale(&algebra::add(&algebra::mul(x, x), &algebra::mul(y, y)), &three));
    for i in 0..3 {
        let t = algebra::dot(&vec_poly(&a[i]), &rotate(&r, &b[i]));
        out = algebra::sub(&out, &algebra::scale(&t, &Rational::from(2)));
    }
    algebra::reduce_sqrt3(&out, VAR_S)
}
