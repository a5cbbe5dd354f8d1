//! The direct kinematic problem of one operation mode as a square polynomial system, in the
//! original form (coefficients in Q(sqrt3)) and in the rational form, with its Jacobian
//! determinant D (det A) and the leg-sum identity.

use super::algebra;
use super::geometry::{self, Design, FULL_NVARS, VAR_Q, VAR_S, VAR_Z};
use crate::poly::MPoly;
use rug::Rational;

/// Operation mode: OM1 is q1 = 0, OM2 is q4 = 0 (the paper's numbering).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Om {
    One,
    Two,
}

impl Om {
    pub const ALL: [Om; 2] = [Om::One, Om::Two];

    pub fn number(self) -> u8 {
        match self {
            Om::One => 1,
            Om::Two => 2,
        }
    }
    pub fn from_number(n: u8) -> Option<Om> {
        match n {
            1 => Some(Om::One),
            2 => Some(Om::Two),
            _ => None,
        }
    }
    /// The four unknowns, z first: (z, q2, q3, q4) in OM1, (z, q1, q2, q3) in OM2.
    pub fn unknowns(self) -> [&'static str; 4] {
        match self {
            Om::One => ["z", "q2", "q3", "q4"],
            Om::Two => ["z", "q1", "q2", "q3"],
        }
    }
    /// The quaternion coordinate (paper numbering 1..4) that vanishes in this mode.
    pub fn vanishing_coordinate(self) -> usize {
        match self {
            Om::One => 1,
            Om::Two => 4,
        }
    }
    /// The full quaternion (q1, q2, q3, q4) from the unknowns (z, ., ., .).
    pub fn quaternion(self, u: &[f64; 4]) -> [f64; 4] {
        match self {
            Om::One => [0.0, u[1], u[2], u[3]],
            Om::Two => [u[1], u[2], u[3], 0.0],
        }
    }
    /// Index (in the unknowns) of the paper's chart coordinate: q4 in OM1, q1 in OM2. The paper
    /// picks the representative with this coordinate positive (see `chart`).
    pub fn chart_index(self) -> usize {
        match self {
            Om::One => 3,
            Om::Two => 1,
        }
    }
    /// Index (in the unknowns) of q2, the variable in which normal forms modulo N are taken
    /// (N is monic in q2 in both modes).
    pub fn q2_index(self) -> usize {
        match self {
            Om::One => 1,
            Om::Two => 2,
        }
    }
    /// Where each variable of the full ring (z, q1, q2, q3, q4, s) goes in the ring of the
    /// unknowns, optionally followed by s (at index 4).
    fn full_to_unknowns(self, keep_s: bool) -> [Option<usize>; FULL_NVARS] {
        let s = if keep_s { Some(4) } else { None };
        match self {
            Om::One => [Some(0), None, Some(1), Some(2), Some(3), s],
            Om::Two => [Some(0), Some(1), Some(2), Some(3), None, s],
        }
    }
}

impl std::fmt::Display for Om {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "OM{}", self.number())
    }
}

/// The DKP of one operation mode in rational form: F1 = a, F2 = b, F3 = c, N = 0 in the unknowns
/// `om.unknowns()` (4 variables, z first). See [`params`] for a, b, c.
#[derive(Clone, Debug)]
pub struct DkpSystem {
    pub om: Om,
    pub design: Design,
    /// F1 = f1, F2 = (f2 + f3)/2, F3 = (f2 - f3)/(2 sqrt3), f_i the squared leg lengths.
    pub f: [MPoly; 3],
    /// N = sum of the squares of the three quaternion unknowns - 1.
    pub n: MPoly,
    /// D = det of the Jacobian of (F1, F2, F3, N) with respect to the unknowns (in order).
    pub jac_det: MPoly,
    /// Platform centre P = (x, y, z): x and y as polynomials in the unknowns.
    pub x: MPoly,
    pub y: MPoly,
    /// Q(q) with F1 + 2 F2 = 3 z^2 + Q(q) modulo N, in normal form modulo N with respect to q2.
    pub sum_q: MPoly,
}

/// The DKP in the original form f1 = rho1^2, f2 = rho2^2, f3 = rho3^2, N = 0, in the ring
/// (unknowns..., s) of 5 variables where s = sqrt3 (reduced modulo s^2 - 3).
#[derive(Clone, Debug)]
pub struct OriginalSystem {
    pub om: Om,
    pub design: Design,
    pub f: [MPoly; 3],
    /// N in the 5-variable ring.
    pub n: MPoly,
    /// det of the Jacobian of (f1, f2, f3, N) w.r.t. the 4 unknowns, reduced mod s^2 - 3.
    pub jac_det: MPoly,
}

/// Names of the original system's ring.
pub fn original_names(om: Om) -> [&'static str; 5] {
    let u = om.unknowns();
    [u[0], u[1], u[2], u[3], "s"]
}

fn x_y_in_mode(design: &Design, om: Om) -> (MPoly, MPoly) {
    let sol = geometry::solve_plane_constraints(design);
    assert!(sol.q1q4_multiple().is_some(), "model derivation: the third plane constraint is not k q1 q4");
    let zero = VAR_Q[om.vanishing_coordinate() - 1];
    (algebra::set_zero(&sol.x, zero), algebra::set_zero(&sol.y, zero))
}

/// f1, f2, f3 of the mode in the full ring (the vanishing coordinate set to 0).
fn leg_lengths_in_mode(design: &Design, om: Om) -> [MPoly; 3] {
    let (x, y) = x_y_in_mode(design, om);
    let zero = VAR_Q[om.vanishing_coordinate() - 1];
    geometry::squared_leg_lengths(design, &x, &y).map(|p| algebra::set_zero(&p, zero))
}

fn n_in_unknowns(nvars: usize) -> MPoly {
    let mut n = MPoly::constant(nvars, Rational::from(-1));
    for i in 1..4 {
        let v = MPoly::var(nvars, i);
        n = algebra::add(&n, &algebra::mul(&v, &v));
    }
    n
}

/// Jacobian matrix of `polys` with respect to variables 0..4.
fn jacobian4(polys: &[MPoly; 4]) -> Vec<Vec<MPoly>> {
    polys.iter().map(|p| (0..4).map(|v| algebra::derivative(p, v)).collect()).collect()
}

fn assert_free_of(p: &MPoly, var: usize, what: &str) {
    assert!(p.terms().all(|(e, _)| e[var] == 0), "model derivation: {what} still contains sqrt3");
}

/// The original-form system of a mode, derived from the geometry.
pub fn original_system(design: &Design, om: Om) -> OriginalSystem {
    let map = om.full_to_unknowns(true);
    let f = leg_lengths_in_mode(design, om).map(|p| algebra::project(&p, 5, &map));
    let n = n_in_unknowns(5);
    let jac = jacobian4(&[f[0].clone(), f[1].clone(), f[2].clone(), n.clone()]);
    let jac_det = algebra::reduce_sqrt3(&algebra::det_laplace(&jac), 4);
    OriginalSystem { om, design: design.clone(), f, n, jac_det }
}

/// The rational-form DKP system of a mode, derived from the geometry: plane constraints solved
/// for x, y; the squared leg lengths; F1 = f1, F2 = (f2 + f3)/2, F3 = (f2 - f3) sqrt3 / 6; the
/// Jacobian determinant; the leg-sum polynomial Q.
///
/// # Examples
///
/// The rational form of OM1 (unknowns z, q2, q3, q4), its det A polynomial D, the leg-sum
/// identity, and the sign of the paper's S_OM1 at the Table 1 pose P1:
///
/// ```
/// use rps3::poly::parse_poly;
/// use rps3::robot::{algebra::eval_f64, dkp_system, normalize_unknowns, Design, Om};
/// use rug::Rational;
///
/// let sys = dkp_system(&Design::unit(), Om::One);
/// assert_eq!(sys.names(), ["z", "q2", "q3", "q4"]);
/// // D = det Jacobian(F1, F2, F3, N): degree 9, 34 terms (37 in OM2).
/// assert_eq!((sys.jac_det.degree(), sys.jac_det.num_terms()), (Some(9), 34));
/// assert_eq!(dkp_system(&Design::unit(), Om::Two).jac_det.num_terms(), 37);
/// // F1 + 2 F2 = 3 z^2 + 3 q4^4 + 9 modulo N.
/// let sum = &sys.f[0] + &sys.f[1].scale(&Rational::from(2));
/// let rhs = parse_poly("3*z^2 + 3*q4^4 + 9", &sys.names()).unwrap();
/// assert_eq!(sys.reduce_mod_n(&sum), rhs);
/// // P1 = (3.01, -0.34, -0.94, 0.06), printed with two decimals: S_OM1 < 0, i.e. det A > 0.
/// let p1 = normalize_unknowns(&[3.01, -0.34, -0.94, 0.06]).unwrap();
/// assert!(eval_f64(&sys.singularity_chart(), &p1) < 0.0);
/// assert_eq!(sys.det_a_sign_chart(&p1), Some(1));
/// ```
pub fn dkp_system(design: &Design, om: Om) -> DkpSystem {
    let f = leg_lengths_in_mode(design, om);
    let half = Rational::from((1, 2));
    let f1 = f[0].clone();
    let f2 = algebra::scale(&algebra::add(&f[1], &f[2]), &half);
    let s = MPoly::var(FULL_NVARS, VAR_S);
    let f3 = algebra::reduce_sqrt3(
        &algebra::scale(&algebra::mul(&algebra::sub(&f[1], &f[2]), &s), &Rational::from((1, 6))),
        VAR_S,
    );
    for (p, name) in [(&f1, "F1"), (&f2, "F2"), (&f3, "F3")] {
        assert_free_of(p, VAR_S, name);
    }
    let map = om.full_to_unknowns(false);
    let big_f = [f1, f2, f3].map(|p| algebra::project(&p, 4, &map));
    let n = n_in_unknowns(4);
    let jac = jacobian4(&[big_f[0].clone(), big_f[1].clone(), big_f[2].clone(), n.clone()]);
    let jac_det = algebra::det_laplace(&jac);
    let (x, y) = x_y_in_mode(design, om);
    for (p, name) in [(&x, "x"), (&y, "y")] {
        assert_free_of(p, VAR_S, name);
    }
    let zero = VAR_Q[om.vanishing_coordinate() - 1];
    let sum_full = algebra::set_zero(&geometry::leg_sum_without_z(design, &x, &y), zero);
    assert_free_of(&sum_full, VAR_S, "Q");
    assert!(sum_full.terms().all(|(e, _)| e[VAR_Z] == 0), "model derivation: Q contains z");
    let x = algebra::project(&x, 4, &map);
    let y = algebra::project(&y, 4, &map);
    let sum_q = reduce_mod_unit(&algebra::project(&sum_full, 4, &map), om);
    DkpSystem { om, design: design.clone(), f: big_f, n, jac_det, x, y, sum_q }
}

/// Normal form of a polynomial in the unknowns of `om` modulo N, with respect to q2 (replaces q2^2
/// by 1 - (the other two quaternion unknowns)^2). Unique: p = 0 on the sphere (as a polynomial
/// identity modulo N) iff the result is zero.
pub fn reduce_mod_unit(p: &MPoly, om: Om) -> MPoly {
    let k = om.q2_index();
    let mut rest = MPoly::one(4);
    for i in 1..4 {
        if i != k {
            let v = MPoly::var(4, i);
            rest = algebra::sub(&rest, &algebra::mul(&v, &v));
        }
    }
    algebra::reduce_square(p, k, &rest)
}

impl DkpSystem {
    /// Names of the unknowns (for printing and parsing).
    pub fn names(&self) -> [&'static str; 4] {
        self.om.unknowns()
    }
    /// The polynomials (F1, F2, F3, N) of the system.
    pub fn equations(&self) -> [MPoly; 4] {
        [self.f[0].clone(), self.f[1].clone(), self.f[2].clone(), self.n.clone()]
    }
    /// Jacobian matrix of (F1, F2, F3, N): row i, column j = d eq_i / d unknown_j.
    pub fn jacobian(&self) -> [[MPoly; 4]; 4] {
        let eqs = self.equations();
        eqs.map(|p| [0, 1, 2, 3].map(|v| algebra::derivative(&p, v)))
    }
    /// Normal form modulo N (see [`reduce_mod_unit`]).
    pub fn reduce_mod_n(&self, p: &MPoly) -> MPoly {
        reduce_mod_unit(p, self.om)
    }
    /// The singularity polynomial in the paper's chart form:
    /// S = -(t D mod N) / 48 with t the chart coordinate (q4 in OM1, q1 in OM2), normal form with
    /// respect to q2. For g = h = 1 this is the paper's printed S_OM1 / S_OM2 (tested). Where
    /// t > 0, sign(S) = -sign(D) = -det A; the factor t^k the paper prints comes from the chart.
    pub fn singularity_chart(&self) -> MPoly {
        let t = MPoly::var(4, self.om.chart_index());
        let td = self.reduce_mod_n(&algebra::mul(&t, &self.jac_det));
        algebra::scale(&td, &Rational::from((-1, 48)))
    }
    /// The four squared leg lengths' combinations at a point, in f64: (F1, F2, F3, N).
    pub fn eval_f64(&self, u: &[f64; 4]) -> [f64; 4] {
        self.equations().map(|p| algebra::eval_f64(&p, u))
    }
    /// The squared leg lengths rho_i^2 from the rational form, in f64:
    /// f1 = F1, f2 = F2 + sqrt3 F3, f3 = F2 - sqrt3 F3.
    pub fn squared_leg_lengths_f64(&self, u: &[f64; 4]) -> [f64; 3] {
        let v = self.eval_f64(u);
        let r3 = 3f64.sqrt();
        [v[0], v[1] + r3 * v[2], v[1] - r3 * v[2]]
    }
}

/// Parameters of the rational form for joint lengths rho: a = rho1^2, b = (rho2^2 + rho3^2)/2,
/// d = rho2^2 - rho3^2, with c = d sqrt3 / 6 = (rho2^2 - rho3^2)/(2 sqrt3) (irrational unless
/// d = 0, so it is carried as d).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Params {
    pub a: Rational,
    pub b: Rational,
    pub d: Rational,
}

impl Params {
    /// c^2 = d^2 / 12 (exact; c has the sign of d).
    pub fn c_squared(&self) -> Rational {
        Rational::from(&self.d * &self.d) / 12u32
    }
    /// The sign of c (that of d): -1, 0 or 1.
    pub fn c_sign(&self) -> i32 {
        self.d.cmp0() as i32
    }
    /// c rounded to f64 (not certified; for plots and starting points).
    pub fn c_f64(&self) -> f64 {
        self.d.to_f64() * 3f64.sqrt() / 6.0
    }
    /// The squared joint lengths back: rho1^2 = a, rho2^2 = b + d/2, rho3^2 = b - d/2.
    pub fn rho_squared(&self) -> [Rational; 3] {
        let hd = Rational::from(&self.d / 2u32);
        [self.a.clone(), Rational::from(&self.b + &hd), Rational::from(&self.b - &hd)]
    }
}

/// The rational-form parameters of joint lengths rho.
pub fn params(rho: &[Rational; 3]) -> Params {
    let sq = |r: &Rational| Rational::from(r * r);
    let (r1, r2, r3) = (sq(&rho[0]), sq(&rho[1]), sq(&rho[2]));
    Params { a: r1, b: Rational::from(&r2 + &r3) / 2u32, d: r2 - r3 }
}

/// Serial Jacobian determinant: the constraints f_i(X) - rho_i^2 = 0 differentiated with respect
/// to rho give B = diag(-2 rho_i), so det B = (-2 rho1)(-2 rho2)(-2 rho3) = -8 rho1 rho2 rho3.
/// Serial singularities are rho1 rho2 rho3 = 0.
pub fn det_b(rho: &[Rational; 3]) -> Rational {
    rho.iter().fold(Rational::from(1), |acc, r| acc * Rational::from(r * -2i32))
}

/// A bound on |z| for every real solution of the DKP at joint lengths rho (both modes):
/// the z coordinate of B_i is z + (R b_i)_z with |(R b_i)_z| <= h, and |B_iz| <= ||A_i - B_i||
/// = rho_i because A_i lies in the plane z = 0; so |z| <= min_i rho_i + h. Exact.
pub fn z_abs_bound(design: &Design, rho: &[Rational; 3]) -> Rational {
    let m = rho.iter().map(|r| Rational::from(r.abs_ref())).min().unwrap_or_default();
    m + &design.h
}
