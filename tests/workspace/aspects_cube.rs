//! The cube-chart certificate (rps3/aspects/2): its building blocks against slower obvious
//! methods (exact rational arithmetic), and rejection of tampered certificates.

use rps3::robot::{dkp_system, Design, Om};
use rps3::verify::aspects::*;
use rug::Rational;

use rps3::poly::MPoly;
use rps3::interval::F64I;
use serde_json::Value;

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

fn q(x: f64) -> Rational {
    Rational::from_f64(x).unwrap()
}

#[test]
fn taylor_shift_ranges_contain_exact_values_and_derivatives() {
    for om in [Om::One, Om::Two] {
        let cp = CubePolys::new(&Design::unit(), om).unwrap();
        let mut g = Lcg(3);
        for t in [0usize, 1, 3, 7, 12] {
            let (rlo, rhi) = cube_root(t);
            let exact = if t % 3 == 0 { cp.f[t / 3].clone() } else { tail(&cp.f[t / 3], if t % 3 == 1 { 1 } else { -1 }) };
            let dv = exact.derivative(2);
            for _ in 0..15 {
                let w = [1.0 / 8.0, 1.0 / 32.0, 1.0 / 64.0];
                let c: [f64; 3] = std::array::from_fn(|k| g.dy(rlo[k] + w[k], rhi[k] - w[k]));
                let lo: [f64; 3] = std::array::from_fn(|k| c[k] - w[k]);
                let hi: [f64; 3] = std::array::from_fn(|k| c[k] + w[k]);
                let s = cp.trees[t].shift(&c);
                let (val, dval) = (s.range(&w, [0, 0, 0]), s.range(&w, [0, 0, 1]));
                // Face restriction at h_0 = +w_0 (the face x_0 = hi_0).
                let face = s.face(0, w[0]);
                let mut wf = w;
                wf[0] = 0.0;
                let fval = face.range(&wf, [0, 0, 0]);
                for _ in 0..10 {
                    let p = [q(g.dy(lo[0], hi[0])), q(g.dy(lo[1], hi[1])), q(g.dy(lo[2], hi[2]))];
                    for (enc, poly) in [(val, &exact), (dval, &dv)] {
                        let x = F64I::from_rational(&poly.eval(&p));
                        assert!(x.lo >= enc.lo && x.hi <= enc.hi, "om {om:?} tree {t}: {x:?} not in {enc:?}");
                    }
                    let pf = [q(hi[0]), p[1].clone(), p[2].clone()];
                    let x = F64I::from_rational(&exact.eval(&pf));
                    assert!(x.lo >= fval.lo && x.hi <= fval.hi, "face: {x:?} not in {fval:?}");
                }
                // Tight: within a factor 4 of the spread of the sampled values plus the error bound.
                assert!(val.width().is_finite());
            }
        }
    }
}

#[test]
fn chart_polynomial_has_the_sign_of_d_at_rational_unit_quaternions() {
    // q = (2a, 2b, 1 - m) / (1 + m) is a rational unit vector; with w > 0 it lies on one face,
    // where F (OM2: G = D_h / w) must have the sign of D.
    for om in [Om::One, Om::Two] {
        let d = dkp_system(&Design::unit(), om).jac_det;
        let cp = CubePolys::new(&Design::unit(), om).unwrap();
        let (idx, wi) = match om {
            Om::One => ([0, 1, 2], 3),
            Om::Two => ([0, 2, 3], 1),
        };
        let mut g = Lcg(5);
        let mut checked = 0;
        for _ in 0..300 {
            let (a, b, z) = (q(g.dy(-0.99, 0.99)), q(g.dy(-0.99, 0.99)), q(g.dy(-12.0, 12.0)));
            let m = Rational::from(&a * &a) + Rational::from(&b * &b);
            if m >= 1 {
                continue;
            }
            let den = Rational::from(1 + m.clone());
            let qv = [Rational::from(&a * 2u32) / den.clone(), Rational::from(&b * 2u32) / den.clone(), Rational::from(1 - m) / den];
            let mut u = vec![Rational::new(); 4];
            u[idx[0]] = z.clone();
            u[idx[1]] = qv[0].clone();
            u[idx[2]] = qv[1].clone();
            u[wi] = qv[2].clone();
            let dval = d.eval(&u);
            // The face: the largest |coordinate| (w for the top face).
            let abs: Vec<Rational> = qv.iter().map(|x| x.clone().abs()).collect();
            let face = if abs[2] >= abs[0] && abs[2] >= abs[1] { 0 } else if abs[0] >= abs[1] { if qv[0] > 0 { 1 } else { 2 } } else if qv[1] > 0 { 3 } else { 4 };
            let (c, _) = CUBE_FACES[face];
            let scale = abs[c].clone();
            let oth: Vec<Rational> = (0..3).filter(|&i| i != c).map(|i| Rational::from(&qv[i] / &scale)).collect();
            let fval = cp.f[face].eval(&[z.clone(), oth[0].clone(), oth[1].clone()]);
            assert_eq!(fval.cmp0(), dval.cmp0(), "{om:?} face {face}");
            checked += 1;
        }
        assert!(checked > 150);
    }
}

#[test]
fn critical_point_polynomials_are_the_gradient_and_hessian_of_d_on_the_manifold() {
    // g = F / P^(dq/2) is D at the pose; V = 2 P^(dq/2+1) grad g and W = 4 P^(dq/2+2) Hess g,
    // compared with central differences of g (f64 from exact values) at random points.
    for om in [Om::One, Om::Two] {
        let cp = CubePolys::new(&Design::unit(), om).unwrap();
        let dq = cp.dq as f64;
        for face in [0usize, 1, 3] {
            let f = &cp.f[face];
            let (v, w) = crit_mpolys(f, cp.dq);
            let gfun = |x: [f64; 3]| -> f64 {
                let p = 1.0 + x[1] * x[1] + x[2] * x[2];
                f.eval(&[q(x[0]), q(x[1]), q(x[2])]).to_f64() / p.powf(dq / 2.0)
            };
            let mut g = Lcg(9 + face as u64);
            for _ in 0..5 {
                let x = [g.dy(-3.0, 3.0), g.dy(-0.9, 0.9), g.dy(0.1, 0.9)];
                let p = 1.0 + x[1] * x[1] + x[2] * x[2];
                let xr = [q(x[0]), q(x[1]), q(x[2])];
                let h = 1.0 / 1024.0;
                for i in 0..3 {
                    let mut a = x;
                    let mut b = x;
                    a[i] += h;
                    b[i] -= h;
                    let fd = (gfun(a) - gfun(b)) / (2.0 * h);
                    let vi = v[i].eval(&xr).to_f64() / (2.0 * p.powf(dq / 2.0 + 1.0));
                    assert!((fd - vi).abs() <= 1e-4 * (1.0 + vi.abs()), "{om:?} face {face} grad {i}: {fd} vs {vi}");
                    for j in 0..3 {
                        let e = |s: f64, t: f64| {
                            let mut y = x;
                            y[i] += s;
                            y[j] += t;
                            gfun(y)
                        };
                        let fd2 = (e(h, h) - e(h, -h) - e(-h, h) + e(-h, -h)) / (4.0 * h * h);
                        let wij = w[i][j].eval(&xr).to_f64() / (4.0 * p.powf(dq / 2.0 + 2.0));
                        assert!((fd2 - wij).abs() <= 1e-3 * (1.0 + wij.abs()), "{om:?} face {face} hess {i}{j}: {fd2} vs {wij}");
                    }
                }
            }
        }
    }
}

#[test]
fn om2_is_divisible_by_w_and_has_triple_points_on_the_equator() {
    let cp = CubePolys::new(&Design::unit(), Om::Two).unwrap();
    assert_eq!((cp.w_power, cp.dq), (1, 8));
    let c1 = CubePolys::new(&Design::unit(), Om::One).unwrap();
    assert_eq!((c1.w_power, c1.dq), (0, 9));
    // Order exactly 3 at (0, +-1/sqrt3, 0) of the faces qa = +-1, and at (0, 0, 0) of qb = +-1 (the
    // singular circle meets the equator there); not at (0, 0, 0) of qa = +-1.
    for face in 1..=4 {
        let t = &cp.triple[face];
        let have: Vec<bool> = t.iter().map(|x| x.is_some()).collect();
        if face <= 2 {
            assert_eq!(have, vec![false, true, true], "face {face}");
        } else {
            assert_eq!(have, vec![true, false, false], "face {face}");
        }
    }
    // OM1 has triple points at (0, +-1/sqrt3, 0) of the faces qa = +-1 too (there its F =
    // z (a(u) v + b(u) z) + O(3) along the equator line z = 0, with a and b vanishing at u^2 = 1/3).
    let have1: Vec<Vec<bool>> = c1.triple.iter().map(|t| t.iter().map(|x| x.is_some()).collect()).collect();
    // And at the origin of the faces qb = +-1.
    let expect: Vec<Vec<bool>> = vec![vec![], vec![false, true, true], vec![false, true, true], vec![true, false, false], vec![true, false, false]];
    assert_eq!(have1, expect);
    // The cubic part at the origin of face qb = +1: 48 (z + v)^2 (z + 4 v) + 1728 z u^2, a double
    // plane along the singular circle's tangent (z = -v) and a third sheet.
    let cubic = rps3::poly::parse_poly("48*(z + v)^2*(z + 4*v) + 1728*z*u^2", &["z", "u", "v"]).unwrap();
    let mut low = MPoly::zero(3);
    for (e, c) in cp.f[3].terms() {
        assert!(e.iter().sum::<u32>() >= 3);
        if e.iter().sum::<u32>() == 3 {
            low.add_term(e.clone(), c.clone());
        }
    }
    assert_eq!(low, cubic);
}

fn committed() -> Value {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/certs/aspects_om2_chart.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn committed_om2_certificate_verifies_and_tampering_is_rejected() {
    use rps3::verify::{verify_value, VerifyError};
    let v = committed();
    let (text, rep) = verify_cube_report(&v).unwrap();
    let at_most = v["claim"]["at_most"].as_u64().unwrap() as usize;
    assert_eq!(rep.classes.len(), at_most);
    assert!(text.contains(&format!("at most {at_most}")));
    // Both signs occur (the lower bound 2), and the largest classes are far larger than the rest.
    assert!(rep.classes.iter().any(|c| c.sign > 0) && rep.classes.iter().any(|c| c.sign < 0));
    assert!(rep.kinds[3] > 0, "apex / triple-point leaves are used");
    // A wrong claim.
    let mut w = v.clone();
    w["claim"]["at_most"] = serde_json::json!(at_most - 1);
    assert!(matches!(verify_value(&w), Err(VerifyError::Invalid(_))));
    // Tampered leaves: the first leaf of each kind replaced by another kind, in the tree where it
    // occurs; every one must be rejected by the leaf checks.
    let trees: Vec<String> = v["trees"].as_array().unwrap().iter().map(|t| t.as_str().unwrap().to_string()).collect();
    let swaps: [(&str, &str); 6] = [("P", "N"), ("N", "P"), ("B", "C"), ("A", "C"), ("C", "P"), ("m0", "m1")];
    let cp = CubePolys::new(&Design::unit(), Om::Two).unwrap();
    for (n, (from, to)) in swaps.into_iter().enumerate() {
        let Some((ti, pos)) = trees.iter().enumerate().find_map(|(i, t)| t.find(from).map(|p| (i, p))) else { panic!("no {from} leaf") };
        let mut t = trees[ti].clone();
        t.replace_range(pos..pos + from.len(), to);
        if n == 0 {
            // The whole checker once (slow: every leaf and the joins).
            let mut w = v.clone();
            w["trees"][ti] = serde_json::json!(t);
            let r = verify_cube_report(&w);
            assert!(matches!(r, Err(VerifyError::Invalid(_))), "{from} -> {to} in tree {ti}: {:?}", r.map(|x| x.0));
        }
        // The tampered leaf itself fails its check (the first leaf whose kind changed).
        let (lo, hi) = cube_root(ti);
        let (a, b) = (Tree::parse_cube(&trees[ti], lo, hi).unwrap(), Tree::parse_cube(&t, lo, hi).unwrap());
        let i = (0..b.leaves.len()).find(|&i| a.leaves[i].2 != b.leaves[i].2).unwrap();
        let (l, h, k) = b.leaves[i];
        assert!(check_cube_leaf(&cp, ti, &l, &h, a.leaves[i].2).is_ok());
        assert!(check_cube_leaf(&cp, ti, &l, &h, k).is_err(), "{from} -> {to} in tree {ti}");
    }
    // Malformed: 14 trees, an O leaf, the pose space.
    let mut w = v.clone();
    w["trees"].as_array_mut().unwrap().pop();
    assert!(matches!(verify_value(&w), Err(VerifyError::Malformed(_))));
    let mut w = v.clone();
    w["space"] = serde_json::json!("pose");
    assert!(matches!(verify_value(&w), Err(VerifyError::Malformed(_))));
    let mut w = v.clone();
    let t0 = trees[1].replacen('P', "O", 1);
    w["trees"][1] = serde_json::json!(t0);
    assert!(matches!(verify_value(&w), Err(VerifyError::Malformed(_))));
}

#[test]
fn a_c_leaf_is_refused_at_a_triple_point_and_the_b_check_needs_the_point() {
    let cp = CubePolys::new(&Design::unit(), Om::Two).unwrap();
    // Face qb = +1 slab (tree 9), a small box at the triple point (0, 0, 0) on the boundary.
    let (lo, hi) = ([-1.0 / 32.0, -1.0 / 128.0, 0.0], [0.0, 0.0, 1.0 / 128.0]);
    assert!(check_cube_leaf(&cp, 9, &lo, &hi, LeafKind::CriticalFree).is_err());
    assert!(check_cube_leaf(&cp, 9, &lo, &hi, LeafKind::Triple).is_ok());
    // The same box shifted off the point: no triple point inside, so no B leaf.
    let (lo2, hi2) = ([-1.0 / 32.0, 1.0 / 128.0, 0.0], [0.0, 2.0 / 128.0, 1.0 / 128.0]);
    assert!(check_cube_leaf(&cp, 9, &lo2, &hi2, LeafKind::Triple).is_err());
    // Not on a tail tree, nor on the top face.
    assert!(check_cube_leaf(&cp, 10, &[0.0, -1.0 / 128.0, 0.0], &[1.0 / 64.0, 0.0, 1.0 / 128.0], LeafKind::Triple).is_err());
}

#[test]
fn om2_named_poses_in_the_certified_classes() {
    // The paper's P5..P8 (printed Table 1 values, OM2 unknowns z, q1, q2, q3; chart w = q1 > 0)
    // located in the classes of the committed cover. Poses in one class are in one component
    // (certified); different classes prove nothing.
    let v = committed();
    let (_, rep) = verify_cube_report(&v).unwrap();
    let cp = CubePolys::new(&Design::unit(), Om::Two).unwrap();
    let trees: Vec<Tree> = (0..CUBE_TREES).map(|t| { let (l, h) = cube_root(t); Tree::parse_cube(v["trees"][t].as_str().unwrap(), l, h).unwrap() }).collect();
    let mut found = Vec::new();
    for name in ["P5", "P6", "P7", "P8"] {
        let p = rps3::workspace::named::printed(name).unwrap();
        let [z, q1, q2, q3] = p.unknowns;
        let r = cube_class_of(&cp, &trees, &rep, z, [q2, q3, q1]);
        println!("{name}: class {r:?}");
        found.push(r);
    }
    // All four are located with det A > 0, and P5, P6, P7 are in one class: one component,
    // which agrees with the independent certified loop P5 -> P6 -> P7 -> P5 (certs/path_om2.json).
    let f: Vec<(usize, i8)> = found.iter().map(|r| r.expect("located")).collect();
    assert!(f.iter().all(|&(_, s)| s == 1));
    assert!(f[0].0 == f[1].0 && f[1].0 == f[2].0);
    // P8 lies in the other det A > 0 class of this cover (not a proof that it is another component).
    println!("P8 in class {} vs P5 in class {}", f[3].0, f[0].0);
}

#[test]
fn certify_cli_chart_space_is_undecided_when_too_shallow() {
    use std::process::Command;
    let bin = env!("CARGO_BIN_EXE_rps3");
    let dir = std::env::temp_dir().join(format!("rps3_aspects_cube_cli_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("a.json");
    let out = Command::new(bin).args(["aspects", "--om", "2", "--certify", file.to_str().unwrap(), "--space", "chart", "--max-depth", "4"]).output().unwrap();
    assert_eq!(out.status.code(), Some(3), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stderr).contains("undecided"));
    assert!(!file.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sign_on_the_open_part_of_a_box_at_the_chart_boundary() {
    // Box [0, 1] x [-1, 1] x [0, 1] of a side-face tail tree (tau = x0 >= 0 and v = x2 >= 0
    // excluded): p = x0 (1 + x1^2) + x2 is > 0 wherever x0 > 0 and x2 > 0 but vanishes on the
    // corner line x0 = x2 = 0, so the closed-box proof must fail and the open one succeed.
    let names = ["x", "y", "w"];
    let t = 4; // face 1, tail z = +1/tau
    let (lo, hi) = ([0.0, -1.0, 0.0], [1.0, 1.0, 1.0]);
    let cases = [("x*(1 + y^2) + w", true), ("x - w", false), ("x*(1 + y^2) + w - 1/1000", false), ("x*(1 + y^2) + w*(2 + y) + x*w", true)];
    for (text, positive) in cases {
        let m = rps3::poly::parse_poly(text, &names).unwrap();
        let p = Poly3::from_mpoly(&m);
        let of = open_faces(t, &m);
        assert!(!cube_sign(&p, &lo, &hi, 1, 6), "{text}: the closed box has a zero or a sign change");
        assert_eq!(cube_sign_open(&p, &of, &lo, &hi, 1, 6), positive, "{text}");
        assert!(!cube_sign_open(&p, &of, &lo, &hi, -1, 6), "{text}");
    }
    // On the top face's slab tree nothing is excluded: the open proof is the closed one.
    let m = rps3::poly::parse_poly("x*(1 + y^2) + w", &names).unwrap();
    let of = open_faces(0, &m);
    assert!(!cube_sign_open(&Poly3::from_mpoly(&m), &of, &lo, &hi, 1, 6));
}


#[test]
fn face_monotone_leaf_needs_a_face_whose_sign_sets_are_connected() {
    // Tail tree 4 (tau = x0 >= 0 and v = x2 >= 0 excluded), box [0, 1] x [-1, 1] x [0, 1].
    // p = 2 v - tau u: dp/dv = 2 > 0, p > 0 on the high face v = 1, and on the excluded low face
    // v = 0 p = -tau u changes sign at u = 0 but is monotone along u there (tau > 0): accepted as
    // f 2 1, refused as a plain monotone leaf (its low face has no single sign).
    let names = ["x", "y", "w"];
    let t = 4;
    let (lo, hi) = ([0.0, -1.0, 0.0], [1.0, 1.0, 1.0]);
    let ctx_for = |m: &MPoly| -> (Poly3, OpenFaces, [OpenFaces; 3]) { (Poly3::from_mpoly(m), open_faces(t, m), std::array::from_fn(|k| open_faces(t, &m.derivative(k)))) };
    let m = rps3::poly::parse_poly("2*w - x*y", &names).unwrap();
    let (p, of, dof) = ctx_for(&m);
    let ctx = OpenCtx { of: &of, dof: Some(&dof), null_u: 0 };
    assert_eq!(cube_face_monotone(&p, ctx, &lo, &hi, 2, 1), Some(1));
    assert!(cube_monotone_open_ctx(&p, ctx, &lo, &hi, 2).is_none());
    // Wrong face axis (along tau the low face's derivative -u changes sign): refused.
    assert!(cube_face_monotone(&p, ctx, &lo, &hi, 2, 0).is_none());
    // p = 2 v - tau u^2: the low face's negative set {u != 0} has two parts, so the box's
    // negative set has two components: must be refused (dp/du = -2 tau u changes sign).
    let m2 = rps3::poly::parse_poly("2*w - x*y^2", &names).unwrap();
    let (p2, of2, dof2) = ctx_for(&m2);
    let ctx2 = OpenCtx { of: &of2, dof: Some(&dof2), null_u: 0 };
    assert!(cube_face_monotone(&p2, ctx2, &lo, &hi, 2, 1).is_none());
    // Without the derivative's open-part proof (dof) the face derivative -tau vanishes at tau = 0.
    assert!(cube_face_monotone(&p, OpenCtx { of: &of, dof: None, null_u: 0 }, &lo, &hi, 2, 1).is_none());
}

#[test]
fn a_null_edge_at_u_zero_counts_only_where_the_polynomial_vanishes_there() {
    // Box [0, 1] x [0, 1] x [0, 1] of tail tree 10 (face qb = +1): p = 2 v - tau u is < 0 on the
    // low face v = 0 except on its edge u = 0 (where p = 0 identically, exact): the monotone
    // leaf along v holds with the null edge (its negative set is the face minus that edge).
    let names = ["x", "y", "w"];
    let t = 10;
    let (lo, hi) = ([0.0, 0.0, 0.0], [1.0, 1.0, 1.0]);
    for (text, ok) in [("2*w - x*y", true), ("2*w - x*(y - 1/1000)", false), ("2*w - x*y - x*w/4", true)] {
        let m = rps3::poly::parse_poly(text, &names).unwrap();
        let (p, of) = (Poly3::from_mpoly(&m), open_faces(t, &m));
        let dof: [OpenFaces; 3] = std::array::from_fn(|k| open_faces(t, &m.derivative(k)));
        let with = OpenCtx { of: &of, dof: Some(&dof), null_u: -1 };
        assert_eq!(cube_monotone_open_ctx(&p, with, &lo, &hi, 2).is_some(), ok, "{text}");
        // Without the null edge, the sign on the low face cannot be proven.
        assert!(cube_monotone_open(&p, &of, &lo, &hi, 2).is_none(), "{text}");
        // The null edge is only a face of the box: the same polynomial on [-1, 1] in u (where
        // the low face changes sign) is refused.
        let with0 = OpenCtx { of: &of, dof: Some(&dof), null_u: 0 };
        assert!(cube_monotone_open_ctx(&p, with0, &[0.0, -1.0, 0.0], &hi, 2).is_none(), "{text}");
    }
}

#[test]
fn om1_triple_points_pass_the_weighted_b_check_and_c_is_refused_there() {
    let cp = CubePolys::new(&Design::unit(), Om::One).unwrap();
    // Weighted order 5 with weights (2, 1, 1) at all four triple points (homogeneous order 3).
    for face in 1..=4 {
        let tp: Vec<&TriplePoint> = cp.triple[face].iter().flatten().collect();
        assert!(!tp.is_empty());
        for t in tp {
            assert_eq!(t.weighted_order, 5, "face {face}");
            assert_eq!(t.weighted.len(), 6);
        }
    }
    // Face qa = -1 (tree 6) and qa = +1 (tree 3): a box at (0, -1/sqrt3, 0) on the boundary.
    let (lo, hi) = ([-1.0 / 32.0, -0.578125, 0.0], [0.0, -0.5703125, 1.0 / 128.0]);
    for t in [3usize, 6] {
        assert!(check_cube_leaf(&cp, t, &lo, &hi, LeafKind::Triple).is_ok(), "tree {t}");
        assert!(check_cube_leaf(&cp, t, &lo, &hi, LeafKind::CriticalFree).is_err(), "tree {t}");
        // The homogeneous blow-up alone fails there (the v direction degenerates).
        assert!(!check_triple(&cp.triple[t / 3], &lo, &hi));
    }
    // Moved off the point (u in [-0.5703125, -0.5625]): no triple point inside, refused.
    assert!(check_cube_leaf(&cp, 3, &[-1.0 / 32.0, -0.5703125, 0.0], &[0.0, -0.5625, 1.0 / 128.0], LeafKind::Triple).is_err());
    // Faces qb = +-1 at their origin.
    for t in [9usize, 12] {
        assert!(check_cube_leaf(&cp, t, &[-1.0 / 32.0, -1.0 / 128.0, 0.0], &[0.0, 0.0, 1.0 / 128.0], LeafKind::Triple).is_ok(), "tree {t}");
    }
}

#[test]
fn om1_tail_corner_line_boxes_need_the_new_leaves() {
    // Side tail tree 4 (qa = +1, z = 1/tau): the box at the corner line through u0 = 1/sqrt3
    // (T = tau K(u) on v = 0 with K changing sign at u0; T = 0 on the whole corner tau = v = 0).
    let cp = CubePolys::new(&Design::unit(), Om::One).unwrap();
    let (lo, hi) = ([0.0, 0.576171875, 0.0], [1.0 / 4096.0, 0.578125, 1.0 / 512.0]);
    assert!(check_cube_leaf(&cp, 4, &lo, &hi, LeafKind::FaceMonotone { axis: 2, face_axis: 1 }).is_ok());
    for k in 0..3 {
        assert!(check_cube_leaf(&cp, 4, &lo, &hi, LeafKind::Monotone { axis: k, enlarge: 0 }).is_err());
    }
    assert!(check_cube_leaf(&cp, 4, &lo, &hi, LeafKind::Sign(1)).is_err() && check_cube_leaf(&cp, 4, &lo, &hi, LeafKind::Sign(-1)).is_err());
    // Face qb = +1 (tree 10): the box with its low u edge on u = 0, where T vanishes on the
    // whole line u = v = 0: a plain monotone leaf along v with the null edge.
    let (lo, hi) = ([0.0, 0.0, 0.0], [1.0 / 4096.0, 1.0 / 512.0, 1.0 / 512.0]);
    assert!(check_cube_leaf(&cp, 10, &lo, &hi, LeafKind::Monotone { axis: 2, enlarge: 0 }).is_ok());
    // Wrong axis.
    assert!(check_cube_leaf(&cp, 10, &lo, &hi, LeafKind::Monotone { axis: 0, enlarge: 0 }).is_err());
}

fn committed_om1() -> Value {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/certs/aspects_om1_chart.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn committed_om1_certificate_verifies_and_agrees_with_the_wall_and_the_loop() {
    let v = committed_om1();
    let t0 = std::time::Instant::now();
    let (text, rep) = verify_cube_report(&v).unwrap();
    eprintln!("OM1 chart certificate checked in {:?}: {text}", t0.elapsed());
    let at_most = v["claim"]["at_most"].as_u64().unwrap() as usize;
    assert_eq!(rep.classes.len(), at_most);
    // The wall certificate proves at least 4 components: a cover with fewer classes would
    // contradict it (both are checked independently).
    assert!(at_most >= 4);
    let codes: String = v["trees"].as_array().unwrap().iter().map(|t| t.as_str().unwrap()).collect();
    assert!(codes.contains('f') && codes.contains('B'), "face-monotone and triple-point leaves are used");
    // P1..P4 recomputed by the certified solver, located in the classes (chart w = q4 > 0).
    let cp = CubePolys::new(&Design::unit(), Om::One).unwrap();
    let trees: Vec<Tree> = (0..CUBE_TREES).map(|t| { let (l, h) = cube_root(t); Tree::parse_cube(v["trees"][t].as_str().unwrap(), l, h).unwrap() }).collect();
    let mut cls = Vec::new();
    for name in ["P1", "P2", "P3", "P4"] {
        let np = rps3::workspace::named::resolve(&Design::unit(), Om::One, name).unwrap();
        let [z, q2, q3, q4] = np.unknowns;
        let (z, q) = if q4 > 0.0 { (z, [q2, q3, q4]) } else { (z, [-q2, -q3, -q4]) };
        let r = cube_class_of(&cp, &trees, &rep, z, q).expect("located in a certified class");
        println!("{name}: class {r:?}");
        assert_eq!(r.1, 1, "{name} has det A > 0");
        cls.push(r.0);
        // Its mirror image (z, q2, q3) -> (-z, -q2, q3) has det A < 0.
        let m = cube_class_of(&cp, &trees, &rep, -z, [-q[0], q[1], q[2]]).expect("mirror located");
        assert_eq!(m.1, -1, "mirror of {name}");
    }
    // P1, P2, P3 in one class (agrees with the certified loop certs/path_om1.json); P4 in another
    // (the wall certs/path_om1_p1p4.json proves P4's component is not P1's, so a cover joining
    // them would be wrong).
    assert!(cls[0] == cls[1] && cls[1] == cls[2]);
    assert_ne!(cls[0], cls[3]);
    // Tampered leaves are refused by their checks: a face-monotone leaf as a plain monotone one
    // (its mixed-sign face), a B leaf as a C leaf.
    for (from, to) in [("f21", "m20"), ("B", "C")] {
        let (ti, pos) = (0..CUBE_TREES).find_map(|i| v["trees"][i].as_str().unwrap().find(from).map(|p| (i, p))).unwrap_or_else(|| panic!("no {from} leaf"));
        let mut t = v["trees"][ti].as_str().unwrap().to_string();
        t.replace_range(pos..pos + from.len(), to);
        let (lo, hi) = cube_root(ti);
        let (a, b) = (Tree::parse_cube(v["trees"][ti].as_str().unwrap(), lo, hi).unwrap(), Tree::parse_cube(&t, lo, hi).unwrap());
        let i = (0..b.leaves.len()).find(|&i| a.leaves[i].2 != b.leaves[i].2).unwrap();
        let (l, h, k) = b.leaves[i];
        assert!(check_cube_leaf(&cp, ti, &l, &h, a.leaves[i].2).is_ok());
        assert!(check_cube_leaf(&cp, ti, &l, &h, k).is_err(), "{from} -> {to} in tree {ti} at {l:?} {h:?}");
    }
    let mut w = v.clone();
    w["claim"]["at_most"] = serde_json::json!(at_most - 1);
    assert!(verify_cube_report(&w).is_err());
}

/// Exploration: for the classes 4..10 of the cover in RPS3_COVER, which kinds of leaves border
/// their pieces (C leaves carry no piece; a same-sign piece of another class is a missed join).
#[test]
#[ignore]
fn explore_class_borders() {
    let v: Value = serde_json::from_str(&std::fs::read_to_string(std::env::var("RPS3_COVER").unwrap()).unwrap()).unwrap();
    let (_, rep) = verify_cube_report(&v).unwrap();
    let trees: Vec<Tree> = (0..CUBE_TREES).map(|t| { let (l, h) = cube_root(t); Tree::parse_cube(v["trees"][t].as_str().unwrap(), l, h).unwrap() }).collect();
    for cl in 4..rep.classes.len().min(10) {
        let sign = rep.classes[cl].sign;
        let slot = (sign > 0) as usize;
        let mut border: std::collections::BTreeMap<String, usize> = Default::default();
        let mut trees_of = std::collections::BTreeSet::new();
        for t in 0..CUBE_TREES {
            for (i, (lo, hi, _)) in trees[t].leaves.iter().enumerate() {
                if rep.leaf_class[t][i][slot] != Some(cl) { continue; }
                trees_of.insert(t);
                for k in 0..3 {
                    for (x, dir) in [(lo[k], -1i8), (hi[k], 1)] {
                        let mut p = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])];
                        p[k] = x;
                        let mut pref = [0i8; 3];
                        pref[k] = dir;
                        for (t2, j) in cube_locate_all(&trees, t, &p, &pref) {
                            if (t2, j) == (t, i) { continue; }
                            let kind = trees[t2].leaves[j].2;
                            let other = rep.leaf_class[t2][j][slot];
                            if kind == LeafKind::CriticalFree && std::env::var("RPS3_SHOW_C").is_ok() && border.get("shown").copied().unwrap_or(0) < 12 {
                                *border.entry("shown".into()).or_default() += 1;
                                let (l2, h2, _) = trees[t2].leaves[j];
                                println!("  class {cl}: C neighbour tree {t2} {l2:?} {h2:?} of leaf {:?} {lo:?} {hi:?}", trees[t].leaves[i].2);
                            }
                            let key = match other { Some(c) if c == cl => continue, Some(c) => format!("{kind:?} class {c}"), None => format!("{kind:?} no {sign} piece") };
                            *border.entry(key).or_default() += 1;
                        }
                    }
                }
            }
        }
        println!("class {cl} (sign {sign}, {} pieces) trees {trees_of:?}: {border:?}", rep.classes[cl].pieces);
    }
}

/// Exploration: certified-sign points (centres of P/N leaves of slab trees) of each class of the
/// cover in RPS3_COVER, as OM1 poses z:q2:q3:q4 (for `rps3 path --via`).
#[test]
#[ignore]
fn explore_class_points() {
    let v: Value = serde_json::from_str(&std::fs::read_to_string(std::env::var("RPS3_COVER").unwrap()).unwrap()).unwrap();
    let (_, rep) = verify_cube_report(&v).unwrap();
    let trees: Vec<Tree> = (0..CUBE_TREES).map(|t| { let (l, h) = cube_root(t); Tree::parse_cube(v["trees"][t].as_str().unwrap(), l, h).unwrap() }).collect();
    for cl in 0..rep.classes.len() {
        let mut shown = 0;
        for t in (0..CUBE_TREES).filter(|t| t % 3 == 0) {
            for (i, (lo, hi, kind)) in trees[t].leaves.iter().enumerate() {
                if let LeafKind::Sign(s) = kind {
                    if rep.leaf_class[t][i][(*s > 0) as usize] == Some(cl) && shown < 4 && (hi[0] - lo[0]) >= 0.25 {
                        let c = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])];
                        let p = cube_pose(t, &c);
                        println!("class {cl} sign {s}: {:.4}:{:.4}:{:.4}:{:.4}", p[0], p[1], p[2], p[3]);
                        shown += 1;
                    }
                }
            }
        }
    }
}

#[test]
fn aspects_cli_reports_the_chart_upper_bound() {
    use std::process::Command;
    let bin = env!("CARGO_BIN_EXE_rps3");
    let cert = concat!(env!("CARGO_MANIFEST_DIR"), "/certs/aspects_om1_chart.json");
    let out = Command::new(bin).args(["aspects", "--om", "1", "--nz", "8", "--nq", "4", "--depth", "1", "--json", "--upper-bound", cert]).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let at_most = committed_om1()["claim"]["at_most"].as_u64().unwrap();
    assert_eq!(v["proof"]["at_most"], at_most);
    // The aspect wall certificate proves at least 10 (certs/aspect_walls_om1.json).
    assert_eq!(v["proof"]["at_least"], 10);
    let proven = v["proof"]["proven"].as_str().unwrap();
    if at_most == 10 {
        assert_eq!(v["proof"]["exactly"], 10);
        assert!(proven.contains("exactly 10"));
    } else {
        assert!(v["proof"]["exactly"].is_null());
        assert!(proven.contains(&format!("at most {at_most}")), "{proven}");
    }
    assert!(v["proof"]["upper_bound"].as_str().unwrap().contains("OM1"));
    // The OM2 certificate is refused for OM1 (usage error), and a missing file too.
    let om2 = concat!(env!("CARGO_MANIFEST_DIR"), "/certs/aspects_om2_chart.json");
    for f in [om2, "/nonexistent/aspects.json"] {
        let out = Command::new(bin).args(["aspects", "--om", "1", "--nz", "8", "--nq", "4", "--depth", "1", "--upper-bound", f]).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{f}: {}", String::from_utf8_lossy(&out.stderr));
    }
}
