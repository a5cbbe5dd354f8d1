//! Property tests of the enclosure guarantee: for random polynomials and boxes (huge, tiny,
//! straddling and degenerate), the exact rational value at sampled rational points of the box
//! (endpoints included) lies in every evaluation form, for F64I and for MpfrI at 53, 113, 256
//! bits; every single operation encloses the exact result on sampled operand points; and the
//! enclosures are not vacuous (degenerate inputs give widths near the rounding error).
//!
//! The reference values are computed here from `MPoly::terms()` with exact `rug::Rational`
//! arithmetic, independently of the code under test.

use proptest::prelude::*;
use rps3::interval::{
    box_bisect, box_from_rational_bounds, certified_sign, eval_at_rational_point, eval_best, eval_centered, eval_natural, gradient_natural, CompiledPoly, CompiledWithGradient, Interval, MpfrI,
    Prec, F64I,
};
use rps3::poly::MPoly;
use rug::ops::Pow;
use rug::{Integer, Rational};

// ---------------------------------------------------------------- exact reference arithmetic

fn pow10(k: i32) -> Rational {
    let p = Integer::from(10).pow(k.unsigned_abs());
    if k >= 0 { Rational::from(p) } else { Rational::from((Integer::from(1), p)) }
}

fn rpow(x: &Rational, k: u32) -> Rational {
    let mut r = Rational::from(1);
    for _ in 0..k {
        r *= x;
    }
    r
}

/// p(x), exactly, term by term.
fn exact_eval(p: &MPoly, x: &[Rational]) -> Rational {
    let mut s = Rational::new();
    for (e, c) in p.terms() {
        let mut t = c.clone();
        for (i, &k) in e.iter().enumerate() {
            t *= rpow(&x[i], k);
        }
        s += t;
    }
    s
}

/// dp/dx_j (x), exactly, by the power rule on each term.
fn exact_partial(p: &MPoly, j: usize, x: &[Rational]) -> Rational {
    let mut s = Rational::new();
    for (e, c) in p.terms() {
        if e[j] == 0 {
            continue;
        }
        let mut t = Rational::from(c * e[j]);
        for (i, &k) in e.iter().enumerate() {
            t *= rpow(&x[i], if i == j { k - 1 } else { k });
        }
        s += t;
    }
    s
}

/// True when every partial product |c|, |c x_0^e_0|, ... of every term and every power |x_i|^k
/// used is 0 or lies in [lo, hi]: then f64 evaluation neither overflows nor loses relative
/// accuracy to underflow (outside that range only the enclosure, not the tightness, holds).
/// Also false when a term has a factor 0 (F64I encloses 0^k in [0, 1 subnormal]) and the
/// other factors multiply to more than 1e20, which would scale that subnormal beyond the
/// absolute slack.
fn partial_products_in_range(p: &MPoly, x: &[Rational], lo: f64, hi: f64) -> bool {
    let ok = |v: &Rational| *v == 0 || (v.clone().abs() >= lo && v.clone().abs() <= hi);
    for (e, c) in p.terms() {
        let mut t = c.clone();
        if !ok(&t) {
            return false;
        }
        let mut others = Rational::from(c.abs_ref());
        let mut has_zero_factor = false;
        for (i, &k) in e.iter().enumerate() {
            if k == 0 {
                continue;
            }
            let pw = rpow(&x[i], k);
            if !ok(&x[i]) || !ok(&pw) {
                return false;
            }
            if pw == 0 {
                has_zero_factor = true;
            } else {
                others *= pw.clone().abs();
            }
            t *= pw;
            if !ok(&t) {
                return false;
            }
        }
        if has_zero_factor && others > 1e20 {
            return false;
        }
    }
    true
}

/// sum_t |c_t| prod |x_i|^e_i: the scale against which rounding errors are measured.
fn abs_scale(p: &MPoly, x: &[Rational]) -> Rational {
    let mut s = Rational::new();
    for (e, c) in p.terms() {
        let mut t = Rational::from(c.abs_ref());
        for (i, &k) in e.iter().enumerate() {
            t *= rpow(&Rational::from(x[i].abs_ref()), k);
        }
        s += t;
    }
    s
}

// ---------------------------------------------------------------- strategies

/// Rationals of every size that matters: small integers, ordinary fractions, 10^+-20, 10^+-40,
/// and extreme ones (10^+-300) that overflow or underflow f64 once raised to a power.
fn arb_rational() -> impl Strategy<Value = Rational> {
    prop_oneof![
        3 => (-6i64..=6).prop_map(Rational::from),
        3 => (-1_000_000i64..=1_000_000, 1i64..=1_000_000).prop_map(|(n, d)| Rational::from((n, d))),
        2 => (-1000i64..=1000, 1i64..=1000, prop::sample::select(vec![-40i32, -20, 20, 40]))
            .prop_map(|(n, d, k)| Rational::from((n, d)) * pow10(k)),
        1 => (-1000i64..=1000, prop::sample::select(vec![-300i32, -60, 60, 300]))
            .prop_map(|(n, k)| Rational::from(n) * pow10(k)),
    ]
}

/// A rational interval [lo, hi]: general, degenerate, or straddling zero.
fn arb_bounds() -> impl Strategy<Value = (Rational, Rational)> {
    prop_oneof![
        (arb_rational(), arb_rational()).prop_map(|(a, b)| if a <= b { (a, b) } else { (b, a) }),
        arb_rational().prop_map(|a| (a.clone(), a)),
        (arb_rational(), arb_rational()).prop_map(|(a, b)| (-a.abs(), b.abs())),
    ]
}

/// How to pick a point of [lo, hi]: 0 = lo, 1 = hi, 2 = lo + (hi - lo) t / 1000.
type PointPick = (u8, u32);

fn arb_pick() -> impl Strategy<Value = PointPick> {
    (0u8..3, 0u32..=1000)
}

fn pick(b: &(Rational, Rational), p: PointPick) -> Rational {
    match p.0 {
        0 => b.0.clone(),
        1 => b.1.clone(),
        _ => Rational::from(&b.1 - &b.0) * Rational::from((p.1, 1000)) + &b.0,
    }
}

/// A polynomial in 1..=3 variables with up to 6 terms of degree <= 4 in each variable.
fn arb_poly() -> impl Strategy<Value = MPoly> {
    (1usize..=3).prop_flat_map(|n| {
        prop::collection::vec((prop::collection::vec(0u32..=4, n), arb_rational()), 0..=6)
            .prop_map(move |terms| MPoly::from_terms(n, terms))
    })
}

/// A polynomial, a box for it, and sample points (each coordinate picked separately).
fn arb_case() -> impl Strategy<Value = (MPoly, Vec<(Rational, Rational)>, Vec<Vec<PointPick>>)> {
    arb_poly().prop_flat_map(|p| {
        let n = p.nvars();
        (
            Just(p),
            prop::collection::vec(arb_bounds(), n),
            prop::collection::vec(prop::collection::vec(arb_pick(), n), 1..=6),
        )
    })
}

// ---------------------------------------------------------------- generic checks

/// hi - lo exactly; None when unbounded.
fn exact_width<I: Interval>(x: &I) -> Option<Rational> {
    Some(x.hi_rational()? - x.lo_rational()?)
}

/// exact_width(x) <= rel * scale + abs, computed exactly (an unbounded x never is).
fn width_at_most<I: Interval>(x: &I, rel: f64, scale: &Rational, abs: f64) -> bool {
    let bound = Rational::from_f64(rel).unwrap() * scale + Rational::from_f64(abs).unwrap();
    exact_width(x).is_some_and(|w| w <= bound)
}

fn same<I: Interval>(a: &I, b: &I) -> bool {
    a.lo_rational() == b.lo_rational() && a.hi_rational() == b.hi_rational()
}

/// Every evaluation form encloses p (and the gradient encloses grad p) at every sampled point,
/// the compiled forms agree bit for bit with the direct ones, and on a degenerate box the
/// natural extension is within `rel * scale` of a point (so it is not vacuous). `range`: the
/// magnitudes the type handles without overflow or underflow (None: unlimited, as for MPFR).
fn check_poly<I: Interval>(
    p: &MPoly,
    bounds: &[(Rational, Rational)],
    picks: &[Vec<PointPick>],
    ctx: &I::Ctx,
    rel: f64,
    abs: f64,
    range: Option<(f64, f64)>,
) -> Result<(), TestCaseError> {
    let bx: Vec<I> = bounds.iter().map(|(l, h)| I::from_rational_bounds(l, h, ctx)).collect();
    let nat = eval_natural(p, &bx, ctx);
    let cen = eval_centered(p, &bx, ctx);
    let best = eval_best(p, &bx, ctx);
    let grad = gradient_natural(p, &bx, ctx);

    let comp = CompiledPoly::<I>::new(p, ctx).eval(&bx);
    prop_assert!(same(&nat, &comp), "compiled {:?} differs from natural {:?}", comp, nat);
    let cw = CompiledWithGradient::<I>::new(p, ctx);
    prop_assert!(same(&cw.eval_centered(&bx), &cen), "compiled centred form differs");
    prop_assert!(same(&cw.eval_best(&bx), &best), "compiled best form differs");
    for (g1, g2) in cw.gradient(&bx).iter().zip(&grad) {
        prop_assert!(same(g1, g2), "compiled gradient differs");
    }

    let sign = certified_sign(p, &bx, ctx);
    for pk in picks {
        let x: Vec<Rational> = bounds.iter().zip(pk).map(|(b, &k)| pick(b, k)).collect();
        let v = exact_eval(p, &x);
        if let Some(sg) = sign {
            prop_assert_eq!(v.cmp0(), sg, "certified sign {:?} wrong at {:?}", sg, x);
        }
        prop_assert!(eval_at_rational_point::<I>(p, &x, ctx).contains_rational(&v), "point evaluation");
        prop_assert!(nat.contains_rational(&v), "natural {:?} misses p(x) = {} at {:?}", nat, v, x);
        prop_assert!(cen.contains_rational(&v), "centred {:?} misses p(x) = {} at {:?}", cen, v, x);
        prop_assert!(best.contains_rational(&v), "best {:?} misses p(x) = {}", best, v);
        for (j, g) in grad.iter().enumerate() {
            let d = exact_partial(p, j, &x);
            prop_assert!(g.contains_rational(&d), "gradient[{}] {:?} misses {} at {:?}", j, g, d, x);
        }
    }

    if bounds.iter().all(|(l, h)| l == h) {
        let x: Vec<Rational> = bounds.iter().map(|b| b.0.clone()).collect();
        let in_range = range.is_none_or(|(lo, hi)| partial_products_in_range(p, &x, lo, hi));
        if in_range {
            let s = abs_scale(p, &x);
            prop_assert!(width_at_most(&nat, rel, &s, abs), "degenerate box: {:?} wider than {} * {} + {}", nat, rel, s.to_f64(), abs);
        }
    }
    Ok(())
}

/// Each operation encloses the exact result at sampled points of its operands, and the
/// set operations and rational views are consistent with exact comparisons.
#[allow(clippy::too_many_arguments)]
fn check_ops<I: Interval>(
    ab: &(Rational, Rational),
    bb: &(Rational, Rational),
    pa: PointPick,
    pb: PointPick,
    n: u32,
    ctx: &I::Ctx,
    rel: f64,
    abs: f64,
) -> Result<(), TestCaseError> {
    let a_int = I::from_rational_bounds(&ab.0, &ab.1, ctx);
    let b_int = I::from_rational_bounds(&bb.0, &bb.1, ctx);
    let a = pick(ab, pa);
    let b = pick(bb, pb);
    prop_assert!(a_int.contains_rational(&a) && b_int.contains_rational(&b), "conversion does not enclose");

    prop_assert!(a_int.add(&b_int).contains_rational(&Rational::from(&a + &b)), "add");
    prop_assert!(a_int.sub(&b_int).contains_rational(&Rational::from(&a - &b)), "sub");
    prop_assert!(a_int.mul(&b_int).contains_rational(&Rational::from(&a * &b)), "mul");
    prop_assert!(a_int.neg().contains_rational(&Rational::from(-&a)), "neg");
    prop_assert!(a_int.sqr().contains_rational(&Rational::from(a.square_ref())), "sqr");
    let an = a_int.powi(n);
    prop_assert!(an.contains_rational(&rpow(&a, n)), "powi({}) {:?} misses {}", n, an, rpow(&a, n));
    if n % 2 == 0 {
        prop_assert!(an.lo_rational().map_or(false, |l| l >= 0), "even power {:?} reaches below 0", an);
    }
    if !b_int.contains_zero() {
        let q = a_int.div(&b_int);
        prop_assert!(q.is_some(), "div refused a divisor without zero");
        prop_assert!(q.unwrap().contains_rational(&Rational::from(&a / &b)), "div");
    } else {
        prop_assert!(a_int.div(&b_int).is_none(), "div accepted a divisor containing zero");
    }
    match a_int.sqrt() {
        None => prop_assert!(a < 0, "sqrt refused an interval containing {}", a),
        Some(r) => {
            if a >= 0 {
                // lo <= sqrt(a) <= hi, decided exactly by squaring the non-negative bounds.
                let lo_ok = r.lo_rational().map_or(true, |l| l <= 0 || Rational::from(l.square_ref()) <= a);
                let hi_ok = r.hi_rational().map_or(true, |h| h >= 0 && Rational::from(h.square_ref()) >= a);
                prop_assert!(lo_ok && hi_ok, "sqrt {:?} misses sqrt({})", r, a);
            }
        }
    }

    // Set operations and rational views.
    let h = a_int.hull(&b_int);
    prop_assert!(h.contains_rational(&a) && h.contains_rational(&b), "hull");
    prop_assert!(a_int.subset_of(&h) && b_int.subset_of(&h), "subset of hull");
    if b_int.contains_rational(&a) {
        let i = a_int.intersect(&b_int);
        prop_assert!(i.as_ref().map_or(false, |i| i.contains_rational(&a)), "intersect lost {}", a);
    }
    let m = a_int.mid_rational();
    prop_assert!(a_int.contains_rational(&m), "mid outside");
    prop_assert!(same(&a_int.mid_point(), &I::from_rational(&m, ctx)), "mid is not representable");
    let (h1, h2) = a_int.bisect();
    prop_assert!(h1.subset_of(&a_int) && h2.subset_of(&a_int), "halves leave the interval");
    prop_assert!(h1.contains_rational(&a) || h2.contains_rational(&a), "bisect lost {}", a);
    prop_assert!(h1.hi_rational() == h2.lo_rational(), "halves do not meet");
    if let (Some(l), Some(hh)) = (a_int.lo_rational(), a_int.hi_rational()) {
        prop_assert!(l <= a && a <= hh, "rational endpoints inconsistent with contains");
        let w = Rational::from(&hh - &l);
        prop_assert!(w <= Rational::from_f64(a_int.width()).unwrap_or(w.clone()), "width is not an upper bound");
        let mi = Rational::from_f64(a_int.mig()).unwrap();
        prop_assert!(mi <= Rational::from(a.abs_ref()), "mig {} above |{}|", a_int.mig(), a);
        if !a_int.contains_zero() {
            prop_assert!(a_int.mig() > 0.0 || a.clone().abs() < 1e-300, "mig vacuous");
        }
        if a_int.mag().is_finite() {
            let mg = Rational::from_f64(a_int.mag()).unwrap();
            prop_assert!(Rational::from(l.abs_ref()) <= mg && Rational::from(hh.abs_ref()) <= mg, "mag");
        }
    }
    prop_assert!(!a_int.interior_of(&a_int), "an interval is not in its own interior");
    if ab.0.clone().abs() < 1e4 && ab.1.clone().abs() < 1e4 {
        let wide = I::from_rational_bounds(&Rational::from(&ab.0 - 1), &Rational::from(&ab.1 + 1), ctx);
        prop_assert!(a_int.interior_of(&wide), "interior_of with a margin of 1");
    }
    prop_assert!(a_int.to_f64i().contains_rational(&a), "to_f64i");

    // Not vacuous: on degenerate operands, add and mul are within the rounding error.
    if ab.0 == ab.1 && bb.0 == bb.1 && ab.0.clone().abs() < 1e150 && bb.0.clone().abs() < 1e150 {
        let s = Rational::from(&a + &b).abs() + a.clone().abs().max(b.clone().abs());
        let pr = Rational::from(&a * &b).abs();
        let sum = a_int.add(&b_int);
        let prod = a_int.mul(&b_int);
        prop_assert!(width_at_most(&sum, rel, &s, abs), "add too wide: {:?}", sum);
        prop_assert!(width_at_most(&prod, rel, &pr, abs), "mul too wide: {:?}", prod);
    }
    Ok(())
}

// ---------------------------------------------------------------- the properties

/// 2^-(prec - 8): generous for the few dozen roundings of a degree-4, 6-term polynomial.
fn rel_for(prec: u32) -> f64 {
    2f64.powi(-(prec as i32 - 8))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn polynomial_enclosures_f64((p, bounds, picks) in arb_case()) {
        check_poly::<F64I>(&p, &bounds, &picks, &(), rel_for(53), 1e-300, Some((1e-280, 1e280)))?;
    }

    #[test]
    fn polynomial_enclosures_mpfr((p, bounds, picks) in arb_case()) {
        for prec in [53u32, 113, 256] {
            check_poly::<MpfrI>(&p, &bounds, &picks, &Prec(prec), rel_for(prec), 0.0, None)?;
        }
    }

    #[test]
    fn operations_enclose_f64(ab in arb_bounds(), bb in arb_bounds(), pa in arb_pick(), pb in arb_pick(), n in 0u32..=7) {
        // Underflow of a product costs at most a few subnormal units (absolute).
        check_ops::<F64I>(&ab, &bb, pa, pb, n, &(), 2f64.powi(-47), 1e-300)?;
    }

    #[test]
    fn operations_enclose_mpfr(ab in arb_bounds(), bb in arb_bounds(), pa in arb_pick(), pb in arb_pick(), n in 0u32..=7) {
        for prec in [24u32, 53, 113, 256] {
            check_ops::<MpfrI>(&ab, &bb, pa, pb, n, &Prec(prec), 2f64.powi(-(prec as i32 - 5)), 0.0)?;
        }
    }

    /// Inclusion isotonicity: each operation rounds monotonically, so the natural extension over a
    /// half box lies inside the one over the whole box (what makes bisection converge).
    #[test]
    fn natural_extension_is_inclusion_isotone((p, bounds, _picks) in arb_case(), dim in 0usize..3) {
        let dim = dim % p.nvars();
        let bf: Vec<F64I> = box_from_rational_bounds(&bounds, &());
        let whole = eval_natural(&p, &bf, &());
        let (l, r) = box_bisect(&bf, dim);
        prop_assert!(eval_natural(&p, &l, &()).subset_of(&whole) && eval_natural(&p, &r, &()).subset_of(&whole));
        let bm: Vec<MpfrI> = box_from_rational_bounds(&bounds, &Prec(113));
        let whole_m = eval_natural(&p, &bm, &Prec(113));
        let (l, r) = box_bisect(&bm, dim);
        prop_assert!(eval_natural(&p, &l, &Prec(113)).subset_of(&whole_m));
        prop_assert!(eval_natural(&p, &r, &Prec(113)).subset_of(&whole_m));
        // Higher precision on the same rational box is not wider than f64 (both enclose the
        // same range; MPFR's rounding errors are smaller) -- checked where f64 has no
        // overflow, on degenerate boxes where the width is rounding error only.
        if bounds.iter().all(|(a, b)| a == b) && whole.width() < f64::INFINITY {
            let x: Vec<Rational> = bounds.iter().map(|b| b.0.clone()).collect();
            if partial_products_in_range(&p, &x, 1e-280, 1e280) {
                let w256 = eval_natural(&p, &box_from_rational_bounds::<MpfrI>(&bounds, &Prec(256)), &Prec(256));
                prop_assert!(exact_width(&w256) <= exact_width(&whole), "256 bits wider than f64");
            }
        }
    }

    /// Operands of different precisions: results are computed at the larger one and enclose.
    #[test]
    fn mixed_precision_operations(ab in arb_bounds(), bb in arb_bounds(), pa in arb_pick(), pb in arb_pick()) {
        let x = MpfrI::from_rational_bounds(&ab.0, &ab.1, 24);
        let y = MpfrI::from_rational_bounds(&bb.0, &bb.1, 200);
        let (a, b) = (pick(&ab, pa), pick(&bb, pb));
        for r in [x.add(&y), y.add(&x), x.sub(&y), x.mul(&y), y.mul(&x), x.hull(&y)] {
            prop_assert_eq!(r.prec(), 200);
        }
        prop_assert!(x.add(&y).contains_rational(&Rational::from(&a + &b)));
        prop_assert!(y.sub(&x).contains_rational(&Rational::from(&b - &a)));
        prop_assert!(x.mul(&y).contains_rational(&Rational::from(&a * &b)));
        if let Some(d) = y.div(&x) {
            prop_assert!(d.contains_rational(&Rational::from(&b / &a)));
        }
    }

    /// f64 intervals convert to MPFR exactly at >= 53 bits and outward below.
    #[test]
    fn f64_to_mpfr_conversion(ab in arb_bounds(), pa in arb_pick()) {
        let x = F64I::from_rational_bounds(&ab.0, &ab.1, &());
        let a = pick(&ab, pa);
        for prec in [53u32, 64, 256] {
            let m = MpfrI::from_f64i(x, prec);
            prop_assert!(same(&m.to_f64i(), &x));
            prop_assert_eq!(m.lo_rational(), Interval::lo_rational(&x));
        }
        prop_assert!(MpfrI::from_f64i(x, 10).contains_rational(&a));
    }
}
