//! Root isolation checked against Sturm counts and against exactly known roots.

use proptest::prelude::*;
use rps3::poly::upoly::UPoly;
use rps3::roots::sturm::{sturm_sequence, sturm_variations_at_infinity};
use rps3::roots::{count_roots_sturm, isolate_descartes, isolate_descartes_in, IsolatedRoot};
use rug::ops::Pow;
use rug::{Integer, Rational};
use std::cmp::Ordering;
use std::time::Instant;

fn q(n: i64, d: i64) -> Rational {
    Rational::from((n, d))
}

/// Every output interval holds exactly one root by Sturm, exact roots vanish, the list is
/// sorted and disjoint, and the total agrees with Sturm's count on the whole line.
fn check_against_sturm(f: &UPoly, roots: &[IsolatedRoot]) {
    check_against_sturm_seq(f, &sturm_sequence(f), roots);
}

fn check_against_sturm_seq(f: &UPoly, seq: &[UPoly], roots: &[IsolatedRoot]) {
    let v = |x: &Rational| rps3::roots::sturm::sturm_variations_at(seq, x);
    for r in roots {
        match r {
            IsolatedRoot::Exact(x) => assert_eq!(f.sign_at(x), Ordering::Equal, "{x} is not a root of {f}"),
            IsolatedRoot::Interval { lo, hi } => {
                assert!(lo < hi);
                assert_ne!(f.sign_at(lo), Ordering::Equal);
                assert_ne!(f.sign_at(hi), Ordering::Equal);
                assert_eq!(v(lo) - v(hi), 1, "interval ({lo}, {hi}) of {f}");
            }
        }
    }
    for w in roots.windows(2) {
        let ok = match (&w[0], &w[1]) {
            (IsolatedRoot::Exact(a), IsolatedRoot::Exact(b)) => a < b,
            (a, b) => a.hi() <= b.lo() && a.lo() < b.lo(),
        };
        assert!(ok, "not sorted/disjoint: {} then {}", w[0], w[1]);
    }
    let total = sturm_variations_at_infinity(seq, false) - sturm_variations_at_infinity(seq, true);
    assert_eq!(roots.len(), total, "total count for {f}");
}

#[test]
fn small_examples() {
    let f = UPoly::from_i64s(&[-2, 0, 1]); // x^2 - 2
    let r = isolate_descartes(&f);
    check_against_sturm(&f, &r);
    assert_eq!(r.len(), 2);
    let f = UPoly::from_integer_roots(&[0, 0, 1, -3, 5, 5]);
    let r = isolate_descartes(&f);
    check_against_sturm(&f, &r);
    assert_eq!(r.len(), 4);
    let r = isolate_descartes_in(&f, &q(0, 1), &q(5, 1));
    assert_eq!(r.len(), 3);
    assert_eq!(r[0], IsolatedRoot::Exact(q(0, 1)));
    assert_eq!(r[2], IsolatedRoot::Exact(q(5, 1)));
}

/// A known real root `s + sigma * sqrt(d)` (d = 0 for a rational root).
#[derive(Clone, Debug)]
struct KnownRoot {
    s: Rational,
    sigma: i32,
    d: Rational,
}

impl KnownRoot {
    fn approx(&self) -> f64 {
        self.s.to_f64() + self.sigma as f64 * self.d.to_f64().sqrt()
    }
    /// Exact sign of (self - x).
    fn cmp_rational(&self, x: &Rational) -> Ordering {
        // self - x = t + sigma sqrt(d) with t = s - x
        let t = Rational::from(&self.s - x);
        if self.d == 0 || self.sigma == 0 {
            return t.cmp0();
        }
        let t2 = Rational::from(&t * &t);
        let sgn_sqrt = if self.sigma > 0 { Ordering::Greater } else { Ordering::Less };
        if t.cmp0() == sgn_sqrt || t.cmp0() == Ordering::Equal {
            return sgn_sqrt;
        }
        // opposite signs: the larger magnitude wins
        match t2.cmp(&self.d) {
            Ordering::Greater => t.cmp0(),
            Ordering::Less => sgn_sqrt,
            Ordering::Equal => Ordering::Equal,
        }
    }
    fn is_in(&self, r: &IsolatedRoot) -> bool {
        match r {
            IsolatedRoot::Exact(x) => self.cmp_rational(x) == Ordering::Equal,
            IsolatedRoot::Interval { lo, hi } => {
                self.cmp_rational(lo) == Ordering::Greater && self.cmp_rational(hi) == Ordering::Less
            }
        }
    }
}

/// Builds prod of factors with known roots: linear `den*x - num`, quadratics
/// `(x - s)^2 - d` for rational s and positive non-square rational d (cleared to integers).
fn product_of_known(lin: &[(i64, i64)], quad: &[((i64, i64), (i64, i64))]) -> (UPoly, Vec<KnownRoot>) {
    let mut f = UPoly::one();
    let mut roots = Vec::new();
    for &(n, d) in lin {
        let r = q(n, d);
        f = &f * &UPoly::linear_vanishing_at(&r);
        roots.push(KnownRoot { s: r, sigma: 0, d: Rational::new() });
    }
    for &((sn, sd), (dn, dd)) in quad {
        let s = q(sn, sd);
        let d = q(dn, dd);
        // x^2 - 2 s x + s^2 - d
        let c0 = Rational::from(&s * &s) - &d;
        let c1 = Rational::from(-2) * &s;
        f = &f * &UPoly::from_rationals(&[c0, c1, Rational::from(1)]);
        for sigma in [-1, 1] {
            roots.push(KnownRoot { s: s.clone(), sigma, d: d.clone() });
        }
    }
    (f, roots)
}

fn check_known(f: &UPoly, known: &mut Vec<KnownRoot>) {
    known.sort_by(|a, b| a.approx().partial_cmp(&b.approx()).unwrap());
    let iso = isolate_descartes(f);
    check_against_sturm(f, &iso);
    assert_eq!(iso.len(), known.len(), "{f}: {:?}", iso.iter().map(|r| r.to_string()).collect::<Vec<_>>());
    for (k, r) in known.iter().zip(iso.iter()) {
        assert!(k.is_in(r), "root {k:?} not in {r}");
        if k.sigma == 0 {
            assert!(r.is_exact(), "rational root {} reported as {r}", k.s);
        }
    }
}

#[test]
fn products_of_linear_and_quadratic_factors() {
    let (f, mut k) = product_of_known(
        &[(1, 3), (-7, 2), (5, 1), (22, 7), (0, 1)],
        &[((0, 1), (2, 1)), ((1, 2), (3, 1)), ((355, 113), (1, 1000000))],
    );
    check_known(&f, &mut k);
    // roots 1/3 and 1/3 + sqrt(1e-12): close roots
    let (f, mut k) = product_of_known(&[(1, 3), (-1, 3)], &[((1, 3), (1, 1000000000000))]);
    check_known(&f, &mut k);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn random_polynomials_agree_with_sturm(coeffs in prop::collection::vec(-1000i64..1000, 2..31)) {
        let f = UPoly::from_i64s(&coeffs);
        prop_assume!(!f.is_constant());
        let iso = isolate_descartes(&f);
        check_against_sturm(&f, &iso);
    }

    #[test]
    fn random_known_factors(lin in prop::collection::vec((-50i64..50, 1i64..20), 0..8),
                            quad in prop::collection::vec(((-30i64..30, 1i64..9), (1i64..100, 1i64..9)), 0..4)) {
        // Distinct rational roots, and quadratics (x - s)^2 - d with d not a rational square and
        // distinct (s, d): then all known roots are distinct (s + sqrt d = s' + sqrt d' forces
        // d = d' and s = s').
        let mut lin_u: Vec<(i64, i64)> = Vec::new();
        for &(n, d) in &lin {
            if !lin_u.iter().any(|&(n2, d2)| q(n2, d2) == q(n, d)) { lin_u.push((n, d)); }
        }
        let mut quad_u: Vec<((i64, i64), (i64, i64))> = Vec::new();
        for &((sn, sd), (dn, dd)) in &quad {
            let dq = q(dn, dd);
            let square = Integer::from(dq.numer()).is_perfect_square() && Integer::from(dq.denom()).is_perfect_square();
            if square { continue; }
            if !quad_u.iter().any(|&((a, b), (c, e))| q(a, b) == q(sn, sd) && q(c, e) == dq) {
                quad_u.push(((sn, sd), (dn, dd)));
            }
        }
        let (f, mut k) = product_of_known(&lin_u, &quad_u);
        prop_assume!(!f.is_constant());
        check_known(&f, &mut k);
    }
}


#[test]
fn wilkinson_polynomial() {
    let ks: Vec<i64> = (1..=20).collect();
    let f = UPoly::from_integer_roots(&ks);
    let mut known: Vec<KnownRoot> =
        ks.iter().map(|&k| KnownRoot { s: q(k, 1), sigma: 0, d: Rational::new() }).collect();
    let t = Instant::now();
    check_known(&f, &mut known);
    eprintln!("wilkinson 20: {:?}", t.elapsed());
    // with a perturbation x^19 coefficient -210 -> -210 - 2^-23 (scaled to integers): Sturm only
    let mut c: Vec<Integer> = f.coeffs().iter().map(|x| Integer::from(x << 23)).collect();
    c[19] -= 1;
    let g = UPoly::from_coeffs(c);
    let iso = isolate_descartes(&g);
    check_against_sturm(&g, &iso);
    eprintln!("perturbed wilkinson: {} real roots", iso.len());
}

fn chebyshev(n: usize) -> UPoly {
    let (mut a, mut b) = (UPoly::one(), UPoly::x());
    if n == 0 {
        return a;
    }
    let two_x = UPoly::from_i64s(&[0, 2]);
    for _ in 1..n {
        let c = &(&two_x * &b) - &a;
        a = b;
        b = c;
    }
    b
}

#[test]
fn chebyshev_polynomials_have_n_roots_in_unit_interval() {
    for n in [1usize, 2, 5, 16, 40, 100, 200] {
        let f = chebyshev(n);
        let t = Instant::now();
        let iso = isolate_descartes(&f);
        let el = t.elapsed();
        assert_eq!(iso.len(), n, "T_{n}");
        if n <= 100 {
            check_against_sturm(&f, &iso); // (T_200's Sturm sequence alone takes ~30 s)
        }
        // restricted to [-1, 1]: the same number, all inside
        let inside = isolate_descartes_in(&f, &q(-1, 1), &q(1, 1));
        assert_eq!(inside.len(), n);
        if n <= 100 {
            check_against_sturm(&f, &inside);
        }
        for r in &inside {
            assert!(*r.lo() >= -1 && *r.hi() <= 1);
        }
        // cos((2k-1) pi / 2n) lies in the k-th interval from the right (f64 check, loose)
        for (k, r) in iso.iter().rev().enumerate() {
            let x = ((2 * k + 1) as f64 * std::f64::consts::PI / (2 * n) as f64).cos();
            let (lo, hi) = (r.lo().to_f64(), r.hi().to_f64());
            assert!(lo - 1e-12 <= x && x <= hi + 1e-12, "T_{n} root {k}: {x} not in [{lo}, {hi}]");
        }
        eprintln!("chebyshev T_{n}: {el:?}");
    }
}

#[test]
fn mignotte_polynomials_close_roots() {
    for (n, a) in [(10u32, 10i64), (20, 100), (40, 100)] {
        // x^n - 2 (a x - 1)^2
        let ax1 = UPoly::from_i64s(&[-1, a]);
        let f = &UPoly::monomial(Integer::from(1), n as usize) - &(&ax1 * &ax1).scale(&Integer::from(2));
        let t = Instant::now();
        let iso = isolate_descartes(&f);
        let el = t.elapsed();
        check_against_sturm(&f, &iso);
        // two roots within h = a^(-n/2) of 1/a, isolated from each other
        let h = Rational::from((Integer::from(1), Integer::from(a).pow(n / 2)));
        let c = q(1, a);
        let (wl, wh) = (Rational::from(&c - &h), Rational::from(&c + &h));
        assert_eq!(count_roots_sturm(&f, &wl, &wh), 2);
        let inside: Vec<_> = iso.iter().filter(|r| *r.lo() >= wl && *r.hi() <= wh).collect();
        assert_eq!(inside.len(), 2, "mignotte n={n} a={a}");
        eprintln!("mignotte n={n} a={a}: {} roots, {el:?}", iso.len());
    }
}

/// Deterministic pseudo-random big integers (xorshift), `digits` decimal digits, random sign.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn big(&mut self, digits: usize) -> Integer {
        let s: String = (0..digits).map(|_| char::from(b'0' + (self.next() % 10) as u8)).collect();
        let mut x: Integer = s.parse().unwrap();
        if self.next() % 2 == 0 {
            x = -x;
        }
        x
    }
}

#[test]
fn degree_200_with_100_digit_coefficients() {
    let mut rng = Rng(0x9E3779B97F4A7C15);
    let f = UPoly::from_coeffs((0..=200).map(|_| rng.big(100)).collect());
    let t = Instant::now();
    let iso = isolate_descartes(&f);
    let t_iso = t.elapsed();
    let t = Instant::now();
    let seq = sturm_sequence(&f);
    let t_sturm = t.elapsed();
    check_against_sturm_seq(&f, &seq, &iso);
    eprintln!("degree 200 / 100 digits: {} real roots, descartes {t_iso:?}, sturm count {t_sturm:?}", iso.len());
    // a product with many real roots: Chebyshev-like times big random factor
    let g = &chebyshev(60) * &UPoly::from_coeffs((0..=60).map(|_| rng.big(100)).collect());
    let t = Instant::now();
    let iso = isolate_descartes(&g);
    eprintln!("T_60 * random(60, 100 digits): {} real roots, descartes {:?}", iso.len(), t.elapsed());
    check_against_sturm(&g, &iso);
}
