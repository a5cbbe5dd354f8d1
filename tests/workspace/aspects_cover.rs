//! The building blocks of the `rps3/aspects/1` checker against slower obvious methods, the local
//! criteria on known singular points of {D = 0}, and rejection of bad certificates.

use rps3::interval::F64I;
use rps3::robot::{dkp_system, Design, Om};
use rps3::verify::aspects::*;
use rug::Rational;
use serde_json::json;

fn q(x: f64) -> Rational {
    Rational::from_f64(x).unwrap()
}

/// A small deterministic generator (no dependency).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64)
    }
    /// A dyadic number in [a, b] (multiple of 2^-20).
    fn dy(&mut self, a: f64, b: f64) -> f64 {
        ((a + (b - a) * self.next()) * 1048576.0).round() / 1048576.0
    }
}

#[test]
fn stereographic_e_has_the_sign_of_d() {
    for om in [Om::One, Om::Two] {
        let d = dkp_system(&Design::unit(), om).jac_det;
        let cp = ChartPolys::new(&Design::unit(), om).unwrap();
        let mut g = Lcg(7);
        let (idx, wi) = match om {
            Om::One => ([0, 1, 2], 3),
            Om::Two => ([0, 2, 3], 1),
        };
        for _ in 0..200 {
            let p = [q(g.dy(-6.0, 6.0)), q(g.dy(-1.5, 1.5)), q(g.dy(-1.5, 1.5))];
            let m = Rational::from(&p[1] * &p[1]) + Rational::from(&p[2] * &p[2]);
            let opm = Rational::from(1 + m.clone());
            let mut u: Vec<Rational> = vec![Rational::new(); 4];
            u[idx[0]] = p[0].clone();
            u[idx[1]] = Rational::from(&p[1] * 2u32) / opm.clone();
            u[idx[2]] = Rational::from(&p[2] * 2u32) / opm.clone();
            u[wi] = Rational::from(1 - m) / opm;
            let (ev, dv) = (cp.e.eval(&p), d.eval(&u));
            assert_eq!(ev.cmp0(), dv.cmp0(), "sign E != sign D at {p:?}");
            // Tails: T(tau) = tau^3 E(+-1/tau) has the sign of E at z = +-1/tau.
            if p[0] != 0 {
                let tau = Rational::from(1 / p[0].clone()).abs();
                let t = tail(&cp.e, if p[0] > 0 { 1 } else { -1 });
                assert_eq!(t.eval(&[tau, p[1].clone(), p[2].clone()]).cmp0(), ev.cmp0());
            }
            // Antipode (z, -A, -B)/m is the pose -q: E changes sign (D is odd in q).
            let m = Rational::from(&p[1] * &p[1]) + Rational::from(&p[2] * &p[2]);
            if m != 0 {
                let a = [p[0].clone(), Rational::from(-&p[1]) / m.clone(), Rational::from(-&p[2]) / m.clone()];
                assert_eq!(cp.e.eval(&a).cmp0(), ev.cmp0().reverse());
            }
        }
    }
}

#[test]
fn dense_taylor_enclosures_contain_exact_values() {
    let cp = ChartPolys::new(&Design::unit(), Om::One).unwrap();
    let dense = &cp.dense[0];
    let dz = cp.e.derivative(0);
    let db = cp.e.derivative(2);
    let mut g = Lcg(11);
    for _ in 0..20 {
        let c = [g.dy(-7.0, 7.0), g.dy(-1.0, 1.0), g.dy(-1.0, 1.0)];
        let w = [1.0 / 16.0, 1.0 / 64.0, 1.0 / 32.0];
        let lo = [c[0] - w[0], c[1] - w[1], c[2] - w[2]];
        let hi = [c[0] + w[0], c[1] + w[1], c[2] + w[2]];
        let (v, vz, vb) = (dense.value(&lo, &hi), dense.deriv(0, &lo, &hi), dense.deriv(2, &lo, &hi));
        for _ in 0..10 {
            let p = [q(g.dy(lo[0], hi[0])), q(g.dy(lo[1], hi[1])), q(g.dy(lo[2], hi[2]))];
            for (enc, poly) in [(v, &cp.e), (vz, &dz), (vb, &db)] {
                let x = poly.eval(&p);
                assert!(F64I::from_rational(&x).lo >= enc.lo && F64I::from_rational(&x).hi <= enc.hi, "{x} not in {enc:?}");
            }
        }
        // Much tighter than the natural form of the expanded E (its whole point).
        let bx: [F64I; 3] = std::array::from_fn(|k| F64I::new(lo[k], hi[k]));
        let nat = cp.charts[0].f.eval(&bx);
        assert!(v.width() <= nat.width());
    }
}

#[test]
fn apex_check_passes_in_every_octant_for_both_modes() {
    // OM1: the tangent cone of {D = 0} at the origin is three disjoint smooth sheets, so
    // grad E / r^2 does not vanish on the blow-up. OM2: it is three planes (E's cubic part is
    // -48 (z - 4B)((z + 2B)^2 - 12 A^2)) meeting in lines, where grad E / r^2 does vanish, but the
    // Hessian / r is indefinite there (two crossing planes): no local extremum either.
    let h = 1.0 / 64.0;
    for om in [Om::One, Om::Two] {
        let cp = ChartPolys::new(&Design::unit(), om).unwrap();
        let ap = cp.apex.as_ref().unwrap();
        for c in 0..8 {
            let l: [f64; 3] = std::array::from_fn(|k| if c >> k & 1 == 0 { -h } else { 0.0 });
            let u: [f64; 3] = std::array::from_fn(|k| if c >> k & 1 == 0 { 0.0 } else { h });
            assert!(check_a(ap, &l, &u, 10), "{om:?} octant {c}");
        }
        // A box that does not contain the origin is not an apex leaf.
        assert!(!check_a(ap, &[h, 0.0, 0.0], &[2.0 * h, h, h], 10));
    }
    // The OM2 cubic part, exactly.
    let cp = ChartPolys::new(&Design::unit(), Om::Two).unwrap();
    let names = ["z", "A", "B"];
    let cubic = rps3::poly::parse_poly("-48*(z - 4*B)*((z + 2*B)^2 - 12*A^2)", &names).unwrap();
    let mut low = rps3::poly::MPoly::zero(3);
    for (e, c) in cp.e.terms() {
        if e.iter().sum::<u32>() == 3 {
            low.add_term(e.clone(), c.clone());
        }
    }
    assert_eq!(low, cubic);
}

#[test]
fn om2_has_a_singular_circle_through_the_apex() {
    let d = dkp_system(&Design::unit(), Om::Two).jac_det;
    assert!(rps3::workspace::aspect_cover::om2_singular_circle_vanishes(&d));
    // Not an identity of any polynomial: OM1's D does not vanish on the analogous circle.
    let d1 = dkp_system(&Design::unit(), Om::One).jac_det;
    assert!(!rps3::workspace::aspect_cover::om2_singular_circle_vanishes(&d1));
}

#[test]
fn critical_free_check_accepts_a_saddle_cone_and_rejects_a_local_maximum() {
    let cp = ChartPolys::new(&Design::unit(), Om::One).unwrap();
    // The conical point (z, A, B) = (-16 sqrt5/9, 1/sqrt5, 0) of {E = 0}: a non-degenerate
    // critical point with an indefinite Hessian (no component can hide there).
    let (z, a) = (-16.0 * 5f64.sqrt() / 9.0, 1.0 / 5f64.sqrt());
    let r = 1.0 / 512.0;
    let lo = [((z - r) * 1024.0).floor() / 1024.0, ((a - r) * 1024.0).floor() / 1024.0, -r];
    let hi = [((z + r) * 1024.0).ceil() / 1024.0, ((a + r) * 1024.0).ceil() / 1024.0, r];
    assert!(check_c(&cp.charts[0], &lo, &hi, 8));
    // A local maximum of E with E > 0 near (z, A, B) = (-0.1135, 0.3639, 0.6302) (Hessian
    // negative definite): the kind of point around which a component could be trapped, so the
    // check must refuse it.
    let (c0, c1, c2) = (-0.11352, 0.363852, 0.63021);
    let lo = [c0 - r, c1 - r, c2 - r];
    let hi = [c0 + r, c1 + r, c2 + r];
    assert!(!check_c(&cp.charts[0], &lo, &hi, 8));
}

fn cert(trees: [&str; 3], at_most: u64) -> serde_json::Value {
    json!({"schema": SCHEMA, "g": "1", "h": "1", "om": 1, "space": "pose", "trees": trees, "claim": {"at_most": at_most}})
}

#[test]
fn bad_certificates_are_rejected() {
    use rps3::verify::{verify_value, VerifyError};
    // A single P leaf for the whole slab: det A changes sign in it.
    let r = verify_value(&cert(["P", "P", "P"], 1));
    assert!(matches!(r, Err(VerifyError::Invalid(_))), "{r:?}");
    // An O leaf (claims the box misses the disk) for the whole slab.
    let r = verify_value(&cert(["O", "O", "O"], 0));
    assert!(matches!(r, Err(VerifyError::Invalid(_))), "{r:?}");
    // A monotone leaf where D is not monotone; an apex leaf that is too big.
    let r = verify_value(&cert(["m00", "O", "O"], 2));
    assert!(matches!(r, Err(VerifyError::Invalid(_))), "{r:?}");
    let r = verify_value(&cert(["A", "O", "O"], 0));
    assert!(matches!(r, Err(VerifyError::Invalid(_))), "{r:?}");
    // Malformed trees.
    for bad in ["", "S", "X", "PP", "m9", "m0"] {
        let r = verify_value(&cert([bad, "P", "P"], 1));
        assert!(matches!(r, Err(VerifyError::Malformed(_))), "{bad:?}: {r:?}");
    }
    let mut c = cert(["P", "P", "P"], 1);
    c["space"] = json!("sphere");
    assert!(matches!(verify_value(&c), Err(VerifyError::Malformed(_))));
}

#[test]
fn tree_parse_and_locate_agree_with_the_boxes() {
    // Z splits the slab in z, then S splits the upper half in 8: 1 + 8 leaves.
    let t = Tree::parse("ZOSPPPPPPPP", [-8.0, -1.0, -1.0], [8.0, 1.0, 1.0]).unwrap();
    assert_eq!(t.leaves.len(), 9);
    for (i, (lo, hi, _)) in t.leaves.iter().enumerate() {
        let c: [f64; 3] = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
        assert_eq!(t.locate(&c, &[0, 0, 0]), Some(i));
    }
    // A point on the split plane z = 0 goes where the preference says.
    assert_eq!(t.locate(&[0.0, 0.5, 0.5], &[-1, 0, 0]), Some(0));
    assert_ne!(t.locate(&[0.0, 0.5, 0.5], &[1, 0, 0]), Some(0));
    assert_eq!(t.locate(&[8.5, 0.0, 0.0], &[0, 0, 0]), None);
}

#[test]
fn certify_cli_reports_undecided_boxes_and_rejects_bad_options() {
    use std::process::Command;
    let bin = env!("CARGO_BIN_EXE_rps3");
    let dir = std::env::temp_dir().join(format!("rps3_aspects_cli_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("a.json");
    let f = file.to_str().unwrap();
    // Depth 4 is far too shallow: undecided (exit 3), and no certificate is written.
    let out = Command::new(bin).args(["aspects", "--om", "2", "--certify", f, "--max-depth", "4"]).output().unwrap();
    assert_eq!(out.status.code(), Some(3), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("undecided"));
    assert!(!file.exists());
    for bad in [vec!["--space", "sphere"], vec!["--max-depth", "2"]] {
        let mut args = vec!["aspects", "--om", "1", "--certify", f];
        args.extend(bad.iter());
        let out = Command::new(bin).args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn pieces_join_exactly_where_e_has_their_sign() {
    // Leaves as claimed (not checked): slab split at z = 0 into a P half (z < 0) and an N half;
    // both tails P. E > 0 somewhere on z = -8 (so the tail z = -1/tau joins the lower half), and
    // an N leaf never joins a P leaf: three classes. With the lower half monotone instead (two
    // pieces), its + piece joins the lower tail and its - piece the upper N half through z = 0
    // where E < 0: three classes in the chart; in the pose space a point with m > 1 and its
    // antipode (opposite signs, both in the lower half) join its two pieces: two classes.
    let cp = ChartPolys::new(&Design::unit(), Om::One).unwrap();
    let roots = [chart_root(0), chart_root(1), chart_root(2)];
    let mk = |codes: [&str; 3]| -> [Tree; 3] { std::array::from_fn(|c| Tree::parse(codes[c], roots[c].0, roots[c].1).unwrap()) };
    // Is there a sample with E > 0 on z = -8 and one with E < 0 on z = 0 (the test's premises)?
    let pos_at = |z: f64, s: i32| {
        [0.25, 0.5, 0.75].iter().any(|a| {
            [0.25, 0.5, 0.75].iter().any(|b| {
                let p = [q(z), q(-1.0 + 2.0 * a), q(-1.0 + 2.0 * b)];
                cp.e.eval(&p).cmp0() as i32 == s
            })
        })
    };
    assert!(pos_at(-8.0, 1) && pos_at(0.0, -1) && pos_at(0.0, 1));
    let rep = join_pieces(&cp, &mk(["ZPN", "P", "P"]), false).unwrap();
    assert_eq!(rep.classes.len(), 3);
    assert_eq!(join_pieces(&cp, &mk(["ZPN", "P", "P"]), true).unwrap().classes.len(), 3);
    assert_eq!(join_pieces(&cp, &mk(["Zm00N", "P", "P"]), true).unwrap().classes.len(), 3);
    assert_eq!(join_pieces(&cp, &mk(["Zm00N", "P", "P"]), false).unwrap().classes.len(), 2);
    // The claimed leaves are not true: the checked path rejects them.
    assert!(check_cover(&cp, &mk(["ZPN", "P", "P"]), false).is_err());
}
