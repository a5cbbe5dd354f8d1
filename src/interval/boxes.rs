//! Boxes (products of intervals, `&[I]` / `Vec<I>`) for branch and bound: construction from
//! rational bounds, bisection, widths, containment. Generic over the `Interval` trait.

use super::traits::Interval;
use rug::Rational;

/// The tightest box holding `[lo_i, hi_i]` for each i (requires lo_i <= hi_i).
pub fn box_from_rational_bounds<I: Interval>(bounds: &[(Rational, Rational)], ctx: &I::Ctx) -> Vec<I> {
    bounds.iter().map(|(l, h)| I::from_rational_bounds(l, h, ctx)).collect()
}

/// The box of enclosures of a rational point (degenerate when the coordinates are representable).
pub fn box_from_rational_point<I: Interval>(x: &[Rational], ctx: &I::Ctx) -> Vec<I> {
    x.iter().map(|v| I::from_rational(v, ctx)).collect()
}

/// Upper bound of the largest side (0 for a 0-dimensional box).
pub fn box_max_width<I: Interval>(bx: &[I]) -> f64 {
    bx.iter().map(|x| x.width()).fold(0.0, f64::max)
}

/// The index of the widest side (the first one on ties); None for a 0-dimensional box.
pub fn box_widest_dim<I: Interval>(bx: &[I]) -> Option<usize> {
    let mut best: Option<(usize, f64)> = None;
    for (i, x) in bx.iter().enumerate() {
        let w = x.width();
        if best.is_none_or(|(_, bw)| w > bw) {
            best = Some((i, w));
        }
    }
    best.map(|(i, _)| i)
}

/// The two halves of the box along `dim`, cut at that side's representable midpoint.
///
/// # Examples
///
/// ```
/// use rps3::interval::{box_bisect, box_contains_rational, box_hull, box_widest_dim, F64I};
/// use rug::Rational;
///
/// let bx = vec![F64I::new(0.0, 1.0), F64I::new(-2.0, 2.0)];
/// assert_eq!(box_widest_dim(&bx), Some(1));
/// let (a, b) = box_bisect(&bx, 1);
/// assert_eq!(box_hull(&a, &b), bx);
/// // The halves are closed and share the cut, so no point is lost.
/// let on_cut = [Rational::from((1, 2)), Rational::from(0)];
/// assert!(box_contains_rational(&a, &on_cut) && box_contains_rational(&b, &on_cut));
/// ```
pub fn box_bisect<I: Interval>(bx: &[I], dim: usize) -> (Vec<I>, Vec<I>) {
    let (a, b) = bx[dim].bisect();
    let mut left = bx.to_vec();
    let mut right = bx.to_vec();
    left[dim] = a;
    right[dim] = b;
    (left, right)
}

/// The exact rational midpoint of the box (each coordinate representable, see `mid_rational`).
pub fn box_mid_rational<I: Interval>(bx: &[I]) -> Vec<Rational> {
    bx.iter().map(|x| x.mid_rational()).collect()
}

/// The degenerate box at `box_mid_rational`.
pub fn box_mid_point<I: Interval>(bx: &[I]) -> Vec<I> {
    bx.iter().map(|x| x.mid_point()).collect()
}

/// Every coordinate of `x` lies in the corresponding side (exact comparison).
pub fn box_contains_rational<I: Interval>(bx: &[I], x: &[Rational]) -> bool {
    bx.len() == x.len() && bx.iter().zip(x).all(|(i, v)| i.contains_rational(v))
}

/// `inner` is a subset of `outer`, side by side.
pub fn box_subset_of<I: Interval>(inner: &[I], outer: &[I]) -> bool {
    inner.len() == outer.len() && inner.iter().zip(outer).all(|(a, b)| a.subset_of(b))
}

/// `inner` lies in the open interior of `outer`, side by side (the Krawczyk inclusion test).
pub fn box_interior_of<I: Interval>(inner: &[I], outer: &[I]) -> bool {
    inner.len() == outer.len() && inner.iter().zip(outer).all(|(a, b)| a.interior_of(b))
}

/// Side-by-side hull.
pub fn box_hull<I: Interval>(a: &[I], b: &[I]) -> Vec<I> {
    assert_eq!(a.len(), b.len(), "boxes of different dimensions");
    a.iter().zip(b).map(|(x, y)| x.hull(y)).collect()
}

/// Side-by-side intersection, or None when some side is empty.
pub fn box_intersect<I: Interval>(a: &[I], b: &[I]) -> Option<Vec<I>> {
    assert_eq!(a.len(), b.len(), "boxes of different dimensions");
    a.iter().zip(b).map(|(x, y)| x.intersect(y)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::interval::{MpfrI, Prec, F64I};

    fn q(n: i64, d: i64) -> Rational {
        Rational::from((n, d))
    }

    #[test]
    fn bisect_widest_side_covers_the_box() {
        let bounds = [(q(0, 1), q(1, 1)), (q(-3, 1), q(5, 1))];
        let bx: Vec<F64I> = box_from_rational_bounds(&bounds, &());
        assert_eq!(box_widest_dim(&bx), Some(1));
        let (l, r) = box_bisect(&bx, 1);
        assert_eq!((l[1].hi, r[1].lo), (1.0, 1.0));
        assert!(box_subset_of(&l, &bx) && box_subset_of(&r, &bx));
        assert_eq!(box_hull(&l, &r), bx);
        assert_eq!(box_mid_rational(&bx), vec![q(1, 2), q(1, 1)]);
        assert!(box_contains_rational(&l, &[q(1, 3), q(-3, 1)]));
        assert!(!box_contains_rational(&r, &[q(1, 3), q(-3, 1)]));
    }

    #[test]
    fn interior_and_intersection() {
        let p = Prec(80);
        let outer: Vec<MpfrI> = box_from_rational_bounds(&[(q(-1, 1), q(1, 1)), (q(0, 1), q(2, 1))], &p);
        let inner: Vec<MpfrI> = box_from_rational_bounds(&[(q(-1, 2), q(1, 2)), (q(1, 3), q(2, 3))], &p);
        let touching: Vec<MpfrI> = box_from_rational_bounds(&[(q(-1, 2), q(1, 2)), (q(0, 1), q(2, 3))], &p);
        assert!(box_interior_of(&inner, &outer));
        assert!(!box_interior_of(&touching, &outer) && box_subset_of(&touching, &outer));
        let far: Vec<MpfrI> = box_from_rational_bounds(&[(q(5, 1), q(6, 1)), (q(0, 1), q(1, 1))], &p);
        assert!(box_intersect(&outer, &far).is_none());
        let i = box_intersect(&outer, &touching).unwrap();
        assert_eq!(i, touching);
    }
}
