//! Timings of root isolation at the sizes the CAD needs (degree 100-300, 100-digit
//! coefficients). Printed with eprintln; the assertions are correctness only (counts against
//! the roots known by construction, sortedness).

use rps3::poly::upoly::UPoly;
use rps3::roots::{isolate_descartes, real_roots, AlgebraicReal, IsolatedRoot};
use rug::{Integer, Rational};
use std::time::Instant;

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
        let x: Integer = s.parse().unwrap();
        if self.next() % 2 == 0 { -x } else { x }
    }
}

fn chebyshev(n: usize) -> UPoly {
    let (mut a, mut b) = (UPoly::one(), UPoly::x());
    let two_x = UPoly::from_i64s(&[0, 2]);
    for _ in 1..n {
        let c = &(&two_x * &b) - &a;
        a = b;
        b = c;
    }
    b
}

fn sorted_disjoint(r: &[IsolatedRoot]) -> bool {
    r.windows(2).all(|w| w[0].hi() <= w[1].lo() && w[0].lo() < w[1].lo())
}

#[test]
fn timing_chebyshev_300() {
    let f = chebyshev(300);
    let t = Instant::now();
    let iso = isolate_descartes(&f);
    eprintln!("T_300 ({} bits): {} roots in {:?}", f.max_coeff_bits(), iso.len(), t.elapsed());
    assert_eq!(iso.len(), 300);
    assert!(sorted_disjoint(&iso));
}

#[test]
fn timing_degree_300_mixed() {
    // T_150 * random(150, 100 digits): degree 300, at least 150 real roots
    let mut rng = Rng(77);
    let r = UPoly::from_coeffs((0..=150).map(|_| rng.big(100)).collect());
    let f = &chebyshev(150) * &r;
    let t = Instant::now();
    let iso = isolate_descartes(&f);
    let el = t.elapsed();
    let t = Instant::now();
    let iso_r = isolate_descartes(&r);
    eprintln!(
        "T_150 * random(150, 100 digits), {} bits: {} roots in {el:?}; the random factor alone: {} roots in {:?}",
        f.max_coeff_bits(), iso.len(), iso_r.len(), t.elapsed()
    );
    assert_eq!(iso.len(), 150 + iso_r.len());
    assert!(sorted_disjoint(&iso));
    // refine every root to 64 bits, and compare neighbours exactly
    let t = Instant::now();
    let mut roots = real_roots(&f);
    eprintln!("real_roots: {:?}", t.elapsed());
    let t = Instant::now();
    for a in roots.iter_mut() {
        a.refine_bits(64);
    }
    eprintln!("refine all to 2^-64: {:?}", t.elapsed());
    let t = Instant::now();
    for w in roots.windows(2) {
        assert!(w[0] < w[1]);
    }
    eprintln!("{} neighbour comparisons: {:?}", roots.len() - 1, t.elapsed());
    {
        use rps3::roots::fastsign::IntervalPoly;
        let d = f.derivative();
        for prec in [256u32, 512] {
            let ip = IntervalPoly::new(&d, prec);
            let ok = roots.iter().filter(|a| { let (l, h) = a.enclosure(); l == h || ip.sign_on(&l, &h).is_some() }).count();
            eprintln!("Taylor form decides the sign of f' on {ok} of {} enclosures (prec {prec})", roots.len());
        }
    }
    // sign of the derivative at every root alternates (all roots simple)
    let t = Instant::now();
    let d = f.derivative();
    let signs: Vec<_> = roots.iter().map(|a| a.sign_of_poly(&d)).collect();
    eprintln!("sign of f' at {} roots: {:?}", roots.len(), t.elapsed());
    for w in signs.windows(2) {
        assert_ne!(w[0], w[1]);
    }
    let _ = (AlgebraicReal::from(Rational::new()), ());
}

#[test]
fn timing_mignotte_100() {
    // x^100 - 2 (10^6 x - 1)^2... use a = 1000: two roots within 10^-150 of each other
    let a = Integer::from(1000);
    let ax1 = UPoly::from_coeffs(vec![Integer::from(-1), a.clone()]);
    let f = &UPoly::monomial(Integer::from(1), 100) - &(&ax1 * &ax1).scale(&Integer::from(2));
    let t = Instant::now();
    let iso = isolate_descartes(&f);
    eprintln!("mignotte n=100, a=1000: {} roots in {:?}", iso.len(), t.elapsed());
    assert!(sorted_disjoint(&iso));
    assert_eq!(iso.len(), 4);
}

#[test]
fn timing_sign_filter_vs_exact() {
    use rps3::roots::fastsign::IntervalPoly;
    let mut rng = Rng(77);
    let r = UPoly::from_coeffs((0..=150).map(|_| rng.big(100)).collect());
    let f = &chebyshev(150) * &r;
    // dyadic points with 70-bit denominators in [-1, 1]
    let pts: Vec<Rational> = (0..200)
        .map(|i| Rational::from((Integer::from(rng.next() >> 1) * (if i % 2 == 0 { 1 } else { -1 }), Integer::from(1) << 63u32)))
        .collect();
    let t = Instant::now();
    let exact: Vec<_> = pts.iter().map(|x| f.sign_at(x)).collect();
    let te = t.elapsed();
    let ip = IntervalPoly::new(&f, 128 + 2 * 64);
    let t = Instant::now();
    let fast: Vec<_> = pts.iter().map(|x| ip.sign_at(x)).collect();
    let tf = t.elapsed();
    let decided = fast.iter().filter(|s| s.is_some()).count();
    for (a, b) in exact.iter().zip(fast.iter()) {
        if let Some(b) = b {
            assert_eq!(a, b);
        }
    }
    eprintln!("200 signs of a degree-300 polynomial at 63-bit dyadics: exact {te:?}, interval {tf:?} ({decided} decided)");
}
