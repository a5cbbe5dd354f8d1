//! The discriminant variety of both operation modes, checked against the independent
//! msolve/Singular elimination in tests/data (written by scripts/xcheck, not by rps3).
use rps3::elim::dv::{discriminant_variety, U_NAMES};
use rps3::poly::{parse_poly, MPoly};
use rps3::robot::Om;

fn reference(om: Om) -> Option<MPoly> {
    let path = format!("{}/tests/data/dv_om{}_u.txt", env!("CARGO_MANIFEST_DIR"), om.number());
    let text = std::fs::read_to_string(path).ok()?;
    Some(parse_poly(text.trim(), &U_NAMES).expect("reference parses").primitive_part())
}

#[test]
fn dv_equals_the_msolve_reference_for_both_modes() {
    for om in Om::ALL {
        let t = std::time::Instant::now();
        let dv = discriminant_variety(om).expect("dv");
        eprintln!(
            "{om}: {:?}, {} terms, degree {:?}, {} factors, primes {} (+{:?}), ansatz {}",
            t.elapsed(),
            dv.poly.num_terms(),
            dv.poly.degree(),
            dv.factors.len(),
            dv.lift.primes,
            dv.vertical_lift.as_ref().map(|l| l.primes),
            dv.lift.ansatz_size
        );
        for w in &dv.irreducibility {
            eprintln!("  {w}");
        }
        let r = reference(om).expect("tests/data/dv_om*_u.txt exists");
        assert_eq!(dv.poly, r, "{om}: DV differs from the msolve reference");
        // the product of the factors is the DV
        let prod = dv.factors.iter().fold(MPoly::one(3), |acc, f| &acc * f);
        assert_eq!(prod.primitive_part(), dv.poly);
    }
}

#[test]
fn dv_degrees_and_factor_structure() {
    let d1 = discriminant_variety(Om::One).unwrap();
    assert_eq!(d1.poly.degree(), Some(12));
    assert_eq!(d1.factors.len(), 1);
    let d2 = discriminant_variety(Om::Two).unwrap();
    assert_eq!(d2.poly.degree(), Some(8));
    assert_eq!(d2.factors.len(), 2);
    // OM2's second factor is the image of the poses shared with OM1 (q1 = q4 = 0).
    assert!(d2.vertical_lift.is_some() && d1.vertical_lift.is_none());
}

#[test]
fn dv_vanishes_exactly_on_algebraic_points_of_the_critical_variety() {
    for om in Om::ALL {
        let dv = discriminant_variety(om).unwrap();
        let t = std::time::Instant::now();
        let rep = rps3::elim::dv::proof::check_dv(&dv);
        eprintln!("{om}: proof checks {:?}: {:?}", t.elapsed(), rep);
        assert!(rep.ok, "{:?}", rep.failures);
        assert!(rep.exact_points >= 24);
        if om == Om::Two {
            assert!(rep.modular_points_vertical > 0);
        }
    }
}

#[test]
fn exact_check_rejects_a_wrong_polynomial() {
    // A perturbed DV must fail the exact check: the test can fail.
    let mut dv = discriminant_variety(Om::One).unwrap();
    dv.lift.poly = &dv.lift.poly + &MPoly::one(3);
    let rep = rps3::elim::dv::proof::check_dv(&dv);
    assert!(!rep.ok);
}

/// The slow obvious method for the membership proof, on OM2's dominant factor (small enough):
/// build the remainder R of d3^e g modulo D with exact polynomials, reduce it modulo N, and
/// compare with what the fast proof claims (R = 0 mod N; the coefficient bound is a bound).
#[test]
fn membership_proof_agrees_with_exact_remainder_computation() {
    use rps3::elim::dv::membership::{remainder_bounds, u_to_abc};
    use rps3::robot::{dkp_system, Design};
    let sys = dkp_system(&Design::unit(), Om::Two);
    let dv = discriminant_variety(Om::Two).unwrap();
    let rep = rps3::elim::dv::proof::check_dv(&dv);
    let m = rep.membership.as_ref().expect("membership proof built");
    let f = &dv.factors[m.dominant.factor];
    let e = m.dominant.bounds.lc_exponent;
    let exact_nf_remainder = |f: &MPoly| -> Vec<MPoly> {
        let p = u_to_abc(f).unwrap();
        let f3 = &sys.f[2];
        let g = p.compose(&[sys.f[0].clone(), sys.f[1].clone(), f3 * f3]);
        let gz = g.coeffs_in(0);
        let d = sys.jac_det.coeffs_in(0);
        assert_eq!(d.len(), 4);
        // the proof's e is the z-degree bound of g minus 2 (the true degree may be lower)
        assert!(gz.len() as u32 <= e + 3);
        let z = MPoly::var(4, 0);
        let (mut a, mut b, mut c) = (MPoly::one(4), MPoly::zero(4), MPoly::zero(4));
        let mut r = MPoly::zero(4);
        for (mi, gm) in gz.iter().enumerate() {
            let mi = mi as u32;
            if mi < 2 {
                r = &r + &(&(gm * &d[3].pow(e)) * &z.pow(mi));
                continue;
            }
            if mi > 2 {
                let na = &(&d[3] * &b) - &(&d[2] * &a);
                let nb = &(&d[3] * &c) - &(&d[1] * &a);
                let nc = -(&d[0] * &a);
                a = na;
                b = nb;
                c = nc;
            }
            let k = gm * &d[3].pow(e + 2 - mi);
            r = &r + &(&k * &(&(&(&a * &z.pow(2)) + &(&b * &z)) + &c));
        }
        // d3^e g - R is a multiple of D: check with exact division
        let diff = &(&g * &d[3].pow(e)) - &r;
        assert!(diff.is_zero() || diff.div_exact(&sys.jac_det).is_some(), "d3^e g - R not divisible by D");
        r.coeffs_in(0).iter().map(|ri| ri.rem_monic(&sys.n, 1)).collect()
    };
    let nf = exact_nf_remainder(f);
    assert!(nf.iter().all(|p| p.is_zero()), "NF(R) != 0 for the dominant factor");
    // a perturbed factor: NF(R) != 0, and its coefficients are within the proof's bound
    let bad = &(f + &MPoly::var(3, 0)) + &MPoly::one(3); // still even in c (symmetric in u2, u3)
    let nf_bad = exact_nf_remainder(&bad);
    assert!(nf_bad.iter().any(|p| !p.is_zero()));
    let (_, bound) = remainder_bounds(&u_to_abc(&bad).unwrap(), &sys.f, &sys.jac_det).unwrap();
    let max = nf_bad.iter().flat_map(|p| p.terms().map(|(_, c)| c.clone().abs()).collect::<Vec<_>>()).max().unwrap();
    assert_eq!(*max.denom(), 1);
    assert!(rug::Integer::from(max.numer()) <= bound, "bound {bound} below an actual coefficient {max}");
    eprintln!("perturbed: max |coeff| {} bits <= bound {} bits", max.numer().significant_bits(), bound.significant_bits());
}

#[test]
fn membership_proof_rejects_a_wrong_factor_and_finds_the_vertical_plane() {
    use rps3::robot::{dkp_system, Design};
    let sys1 = dkp_system(&Design::unit(), Om::One);
    let sys2 = dkp_system(&Design::unit(), Om::Two);
    assert!((1..4).all(|k| !rps3::elim::dv::membership::is_vertical_plane(&sys1, k)));
    let planes2: Vec<usize> = (1..4).filter(|&k| rps3::elim::dv::membership::is_vertical_plane(&sys2, k)).collect();
    assert_eq!(planes2, vec![1], "OM2: the vertical component lies over q1 = 0");
    let dv = discriminant_variety(Om::One).unwrap();
    let wrong = vec![(&dv.factors[0] + &MPoly::var(3, 2)).primitive_part()];
    assert!(rps3::elim::dv::proof::prove_membership(&sys1, &wrong).is_err());
    let ok = rps3::elim::dv::proof::prove_membership(&sys1, &dv.factors).expect("OM1 proof");
    assert!(ok.vertical.planes.is_empty());
    assert!(ok.dominant.primes.len() >= 2);
}

/// The real triple points above the slice rho1 = 3 cusps, certified by the Krawczyk test on the
/// cusp system (src/elim/slice/cusp_cert.rs): a unique real solution in a small box whose image
/// (u2, u3) lies in the cusp's exact isolating box.
#[test]
fn slice_cusp_triple_points_are_interval_certified() {
    for om in Om::ALL {
        let dv = discriminant_variety(om).unwrap();
        let (cusps, _) = rps3::elim::slice::cusps::slice_cusps(&dv, &rug::Rational::from(3), 40);
        let sys = rps3::robot::dkp_system(&rps3::robot::Design::unit(), om);
        for c in &cusps {
            let t = std::time::Instant::now();
            let again = rps3::elim::slice::cusp_cert::certify_cusp_pose(&sys, &rug::Rational::from(9), c.pose.x, (&c.point.x_exact, &c.point.y_exact));
            assert_eq!(again.is_some(), c.certified.is_some());
            eprintln!("{om}: cusp u = (9, {:.6}, {:.6}): {:?} ({:?})", c.point.x_exact.to_f64(), c.point.y_exact.to_f64(), c.certified, t.elapsed());
        }
        let ok = cusps.iter().filter(|c| c.certified.as_ref().map(|k| k.inside_cusp_box).unwrap_or(false)).count();
        eprintln!("{om}: {ok} of {} cusps certified", cusps.len());
        // OM1: the two cusps off the symmetry line u2 = u3 are certified; the one on it,
        // (24, 24), has its triple point on q3 = 0 where the cusp system is singular (known
        // limitation, docs/dv.md).
        if om == Om::One {
            assert!(ok >= 2, "OM1: the cusps (18/7, 9) and (9, 18/7) certified");
        } else {
            assert_eq!(ok, 2, "OM2: both cusps (9, 18), (18, 9) certified");
        }
        for c in cusps.iter().filter_map(|c| c.certified.as_ref()) {
            // a certified enclosure is a genuine box around the f64 pose
            assert!(c.x_box.iter().all(|b| b[0] < b[1]));
        }
    }
}
