//! The characteristic curve of the slice z = 3 (issue 17 item 3), computed exactly by
//! `workspace::characteristic`: DV(rho^2(pose)) (1 + m)^(4d) = D_s^2 K_s in the stereographic
//! chart, the identity checked exactly inside. Tests against an independent method, the
//! certified DKP solver: along short segments of the slice that avoid both curves the certified
//! pose count of the joint image never changes (a path avoiding K_s and D_s maps to a path
//! avoiding the DV), and across the curve K_s it changes at some crossings.

use rps3::poly::MPoly;
use rps3::robot::algebra::eval_f64;
use rps3::robot::{dkp_system, Design, Om};
use rps3::solve::{solve_with_system, SolveOptions, Status};
use rps3::workspace::characteristic::characteristic_slice;
use rug::Rational;

fn pose(s: f64, t: f64, z: f64) -> [f64; 4] {
    let m = s * s + t * t;
    let (a, b, w) = (2.0 * s / (1.0 + m), 2.0 * t / (1.0 + m), (1.0 - m) / (1.0 + m));
    [z, w, a, b] // OM2 unknowns (z, q1, q2, q3)
}

/// The certified pose count at the joint image of the slice point (s, t) (rho rounded to 1e-9).
fn count(f: &[MPoly; 3], sys: &rps3::robot::DkpSystem, s: f64, t: f64) -> Option<usize> {
    let x = pose(s, t, 3.0);
    let (a, b, c) = (eval_f64(&f[0], &x), eval_f64(&f[1], &x), eval_f64(&f[2], &x));
    let u = [a, b + 3f64.sqrt() * c, b - 3f64.sqrt() * c];
    let rho: [Rational; 3] = std::array::from_fn(|i| Rational::from(((u[i].sqrt() * 1e9).round() as i64, 1_000_000_000i64)));
    let out = solve_with_system(sys, &rho, &SolveOptions::default());
    (out.status == Status::Certified).then_some(out.real_solutions / 2)
}

#[test]
fn om2_characteristic_curve_is_exact_and_agrees_with_certified_counts() {
    let c = characteristic_slice(&Design::unit(), Om::Two, &Rational::from(3)).unwrap();
    // DV of degree 8: C_s of degree <= 64 = 2 * 18 + 28.
    assert_eq!((c.dv_degree, c.singular.degree(), c.characteristic.degree()), (8, Some(18), Some(28)));
    assert_eq!(c.identity_nodes, 65 * 65);
    let sys = dkp_system(&Design::unit(), Om::Two);
    // D_s is det A on the slice (times a positive factor): same sign at random chart points.
    let mut rng = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng >> 11) as f64 / (1u64 << 53) as f64
    };
    for _ in 0..200 {
        let (s, t) = (-0.95 + 1.9 * next(), -0.95 + 1.9 * next());
        if s * s + t * t >= 0.95 {
            continue;
        }
        let (dv, ds) = (eval_f64(&sys.jac_det, &pose(s, t, 3.0)), eval_f64(&c.singular, &[s, t]));
        if dv.abs() > 1e-6 {
            assert_eq!(dv.signum(), ds.signum(), "D_s at ({s}, {t})");
        }
    }
    // Segments avoiding both curves keep the count; crossings of K_s (D_s != 0) change it at
    // least once.
    let (k, d) = (&c.characteristic, &c.singular);
    let (mut same, mut jumps, mut crossings) = (0, 0, 0);
    for row in 0..24 {
        let t = -0.9 + 1.8 * (row as f64 + 0.5) / 24.0;
        let n = 200;
        let pts: Vec<f64> = (0..=n).map(|i| -1.0 + 2.0 * i as f64 / n as f64).filter(|s| s * s + t * t < 0.97).collect();
        for w in pts.windows(2) {
            let (s0, s1) = (w[0], w[1]);
            let (k0, k1) = (eval_f64(k, &[s0, t]), eval_f64(k, &[s1, t]));
            let (d0, d1) = (eval_f64(d, &[s0, t]), eval_f64(d, &[s1, t]));
            if d0.signum() != d1.signum() || d0.abs() < 1e-3 || d1.abs() < 1e-3 {
                continue;
            }
            if k0.signum() == k1.signum() {
                // Check a few of the segments avoiding both curves (f64 samples along it agree).
                let clean = (0..=8).all(|j| {
                    let s = s0 + (s1 - s0) * j as f64 / 8.0;
                    eval_f64(k, &[s, t]).signum() == k0.signum() && eval_f64(d, &[s, t]).signum() == d0.signum()
                });
                if clean && (row * 7 + (s0 * 100.0) as i64 as usize) % 23 == 0 {
                    if let (Some(a), Some(b)) = (count(&sys.f, &sys, s0, t), count(&sys.f, &sys, s1, t)) {
                        assert_eq!(a, b, "count changes between ({s0}, {t}) and ({s1}, {t}) though K_s and D_s keep their signs");
                        same += 1;
                    }
                }
            } else if crossings < 40 {
                crossings += 1;
                if let (Some(a), Some(b)) = (count(&sys.f, &sys, s0, t), count(&sys.f, &sys, s1, t)) {
                    jumps += usize::from(a != b);
                }
            }
        }
    }
    eprintln!("{same} clean segments with equal counts, {jumps} of {crossings} crossings of K_s with a count change");
    assert!(same >= 10, "{same}");
    assert!(jumps >= 3, "{jumps} of {crossings}");
}

/// OM1 (41 s in release: a DV of degree 12, so C_s of degree 96 and 97^2 identity nodes):
/// K_s of degree 60. `cargo test --release --test workspace characteristic:: -- --ignored`.
#[test]
#[ignore]
fn om1_characteristic_curve_is_exact() {
    let c = characteristic_slice(&Design::unit(), Om::One, &Rational::from(3)).unwrap();
    assert_eq!((c.dv_degree, c.singular.degree(), c.characteristic.degree(), c.identity_nodes), (12, Some(18), Some(60), 97 * 97));
}

/// The characteristic surface of OM2 in 3D (z free; about 30 s): its slice z = 3 is the slice's
/// characteristic curve up to a constant factor (two separate interpolations and identity
/// checks), and the singular polynomial is det A on the chart (the same check as the slice's).
#[test]
fn om2_characteristic_surface_restricts_to_the_slice_curve() {
    use rps3::workspace::characteristic::characteristic_surface;
    let surf = characteristic_surface(&Design::unit(), Om::Two).unwrap();
    assert_eq!(surf.dv_degree, 8);
    assert_eq!(surf.identity_nodes, 17 * 65 * 65);
    let slice = characteristic_slice(&Design::unit(), Om::Two, &Rational::from(3)).unwrap();
    let at3 = surf.characteristic.eval_var(0, &Rational::from(3)).truncate_vars(3);
    // drop the z variable: (0, i, j) -> (i, j)
    let at3 = MPoly::from_terms(2, at3.terms().map(|(e, c)| (vec![e[1], e[2]], c.clone())));
    assert_eq!(at3.primitive_part(), slice.characteristic.primitive_part(), "K(3, s, t) is the slice's K_s");
    let d3 = surf.singular.eval_var(0, &Rational::from(3));
    let d3 = MPoly::from_terms(2, d3.terms().map(|(e, c)| (vec![e[1], e[2]], c.clone())));
    assert_eq!(d3, slice.singular);
}

/// Certified basic regions of OM2's slice z = 3 (issue 17 item 4): the paper's picture, three
/// regions with 8 poses and det A > 0 joined by one with 4, comes out of the certified cells;
/// and each region's count is the certified solver's at other cells of the region (the claim
/// that the count is constant on a region, checked independently).
#[test]
fn om2_certified_regions_of_the_slice_show_three_eight_pose_regions() {
    use rps3::workspace::slice::certified_regions;
    let z0 = Rational::from(3);
    let c = characteristic_slice(&Design::unit(), Om::Two, &z0).unwrap();
    let sys = dkp_system(&Design::unit(), Om::Two);
    let dv = rps3::cad::dvcache::proven_dv(&Design::unit(), Om::Two).unwrap().dv.poly.clone();
    let n = 200;
    let (regions, _) = certified_regions(&sys, &dv, &z0, &c.singular, &c.characteristic, n, 4);
    let big = |sign: i8, count: usize| regions.iter().filter(|r| r.det_a_sign == sign && r.dkp_poses == Some(count) && r.cells >= 1000).count();
    assert_eq!((big(1, 8), big(1, 4)), (3, 1), "det A > 0: three regions with 8 poses, one with 4");
    // Other cells of each counted region: same certified count.
    let h = 2.0 / n as f64;
    let mut checked = 0;
    for r in regions.iter().filter(|r| r.dkp_poses.is_some() && r.cells >= 100) {
        let [s0, s1, t0, t1] = r.bbox_st;
        for (fs, ft) in [(0.3, 0.5), (0.6, 0.4), (0.5, 0.7)] {
            let (s, t) = (s0 + fs * (s1 - s0), t0 + ft * (t1 - t0));
            // only points whose cell is certified with the region's signs (f64 check of both
            // polynomials at the cell corners and centre, a sanity filter; the solver decides)
            let (j, k) = (((s + 1.0) / h).floor(), ((t + 1.0) / h).floor());
            let (cs, ct) = (-1.0 + h * (j + 0.5), -1.0 + h * (k + 0.5));
            let ok = [(0.0, 0.0), (-0.5, -0.5), (0.5, 0.5), (-0.5, 0.5), (0.5, -0.5)].iter().all(|(dx, dy)| {
                let p = [cs + dx * h, ct + dy * h];
                eval_f64(&c.singular, &p).signum() as i8 == r.det_a_sign && eval_f64(&c.characteristic, &p).signum() as i8 == r.characteristic_sign
            });
            if !ok || cs * cs + ct * ct > 0.9 {
                continue;
            }
            if let Some(k) = count(&sys.f, &sys, cs, ct) {
                assert_eq!(Some(k), r.dkp_poses, "region {} at (s, t) = ({cs}, {ct})", r.id);
                checked += 1;
            }
        }
    }
    assert!(checked >= 10, "{checked}");
}
