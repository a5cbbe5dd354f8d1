//! Table 1 of the paper (tests/fixtures/table1.json, a verbatim copy of
//! /work/shared/reference/table1.json): the printed poses solve the DKP to the printed precision,
//! the paper's S_OM is negative there and rps3's det A convention says det A > 0 (the table's
//! claim), and their mirror images are solutions with det A < 0. f64 checks, not certified.

use rps3::poly::{parse_poly, MPoly};
use rps3::robot::algebra::eval_f64;
use rps3::robot::kinematics::plane_residuals;
use rps3::robot::*;
use rug::Rational;

struct Case {
    om: Om,
    rho: [f64; 3],
    poses: Vec<(String, [f64; 4])>,
}

fn table1() -> Vec<Case> {
    let path = format!("{}/tests/fixtures/table1.json", env!("CARGO_MANIFEST_DIR"));
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let mut out = Vec::new();
    for (key, om) in [("om1", Om::One), ("om2", Om::Two)] {
        let t = &v[key];
        let unk: Vec<&str> = t["unknowns"].as_array().unwrap().iter().map(|x| x.as_str().unwrap()).collect();
        assert_eq!(unk, om.unknowns());
        let rho: Vec<f64> = t["rho"].as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        let mut poses = Vec::new();
        for (name, p) in t["poses"].as_object().unwrap() {
            let p: Vec<f64> = p.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
            poses.push((name.clone(), [p[0], p[1], p[2], p[3]]));
        }
        out.push(Case { om, rho: [rho[0], rho[1], rho[2]], poses });
    }
    out
}

fn paper_s(om: Om) -> MPoly {
    let path = format!("{}/tests/fixtures/paper_singularity.txt", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(path).unwrap();
    let prefix = format!("{} S =", om.number());
    let line = text.lines().find(|l| l.starts_with(&prefix)).unwrap();
    parse_poly(line[prefix.len()..].trim(), &om.unknowns()).unwrap()
}

/// Solves the 4x4 system a x = b (partial pivoting).
fn solve4(mut a: [[f64; 4]; 4], mut b: [f64; 4]) -> [f64; 4] {
    for k in 0..4 {
        let p = (k..4).max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs())).unwrap();
        a.swap(k, p);
        b.swap(k, p);
        for i in k + 1..4 {
            let f = a[i][k] / a[k][k];
            for j in k..4 {
                a[i][j] -= f * a[k][j];
            }
            b[i] -= f * b[k];
        }
    }
    let mut x = [0.0; 4];
    for k in (0..4).rev() {
        let s: f64 = (k + 1..4).map(|j| a[k][j] * x[j]).sum();
        x[k] = (b[k] - s) / a[k][k];
    }
    x
}

/// Newton's method on (F1 - a, F2 - b, F3 - c, N) from `u0`; returns the point and the final
/// residual (max norm).
fn newton(sys: &DkpSystem, rhs: [f64; 4], u0: [f64; 4]) -> ([f64; 4], f64) {
    let jac = sys.jacobian();
    let mut u = u0;
    for _ in 0..50 {
        let v = sys.eval_f64(&u);
        let r = [v[0] - rhs[0], v[1] - rhs[1], v[2] - rhs[2], v[3] - rhs[3]];
        let j = jac.clone().map(|row| row.map(|p| eval_f64(&p, &u)));
        let dx = solve4(j, r);
        for k in 0..4 {
            u[k] -= dx[k];
        }
    }
    let v = sys.eval_f64(&u);
    let res = (0..4).map(|k| (v[k] - rhs[k]).abs()).fold(0.0, f64::max);
    (u, res)
}

fn rhs(rho: &[f64; 3]) -> [f64; 4] {
    let r2 = rho.map(|r| r * r);
    [r2[0], (r2[1] + r2[2]) / 2.0, (r2[1] - r2[2]) / (2.0 * 3f64.sqrt()), 0.0]
}

#[test]
fn table1_poses_solve_the_dkp_to_the_printed_precision() {
    let design = Design::unit();
    for case in table1() {
        let sys = dkp_system(&design, case.om);
        let target = rhs(&case.rho);
        for (name, printed) in &case.poses {
            let (u, res) = newton(&sys, target, *printed);
            assert!(res < 1e-10, "{name}: Newton did not converge (residual {res})");
            // The paper rounds to two decimals, not always correctly (P4: q2 = -0.3565 printed
            // -0.35; P6: q2 = 0.5782 printed 0.586): 0.01 is the printed precision here.
            let dist = (0..4).map(|k| (u[k] - printed[k]).abs()).fold(0.0, f64::max);
            assert!(dist <= 0.01, "{name}: solution {u:?} is {dist} away from the printed {printed:?}");
            // Independent geometry: legs of that pose have the joint lengths, B_i in its plane.
            let ik = inverse_kinematics(&design, case.om, &u);
            for i in 0..3 {
                assert!((ik[i] - case.rho[i]).abs() < 1e-9, "{name}: rho{} = {}", i + 1, ik[i]);
            }
            let pz = pose(&design, case.om, &u);
            assert!(plane_residuals(&design, &pz).iter().all(|r| r.abs() < 1e-12));
        }
    }
}

#[test]
fn table1_det_a_positive_is_papers_s_negative() {
    let design = Design::unit();
    for case in table1() {
        let sys = dkp_system(&design, case.om);
        let s = paper_s(case.om);
        let target = rhs(&case.rho);
        for (name, printed) in &case.poses {
            // All printed poses are in the paper's chart (q4 > 0 in OM1, q1 > 0 in OM2).
            assert_eq!(chart_orientation(case.om, printed), Some(1), "{name}");
            let (u, _) = newton(&sys, target, *printed);
            for at in [printed, &u] {
                assert!(eval_f64(&s, at) < 0.0, "{name}: paper's S >= 0 at {at:?}");
                assert_eq!(sys.det_a_sign_chart(at), Some(1), "{name}: det A not > 0 at {at:?}");
                assert!(sys.det_a_chart(at).unwrap() > 0.0);
                // Same pose, other quaternion sign: D flips, det A (a property of the pose) not.
                let neg = [at[0], -at[1], -at[2], -at[3]];
                assert!(eval_f64(&sys.jac_det, &neg) < 0.0);
                assert_eq!(sys.det_a_sign_chart(&neg), Some(1), "{name}: det A depends on the representative");
            }
        }
    }
}

/// The mirror symmetry of a mode: (z, q2, q3, q4) -> (-z, q2, q3, -q4) in OM1 and
/// (z, q1, q2, q3) -> (-z, -q1, q2, q3) in OM2.
fn mirror(om: Om, u: &[f64; 4]) -> [f64; 4] {
    match om {
        Om::One => [-u[0], u[1], u[2], -u[3]],
        Om::Two => [-u[0], -u[1], u[2], u[3]],
    }
}

#[test]
fn mirror_images_of_table1_poses_are_solutions_with_det_a_negative() {
    let design = Design::unit();
    for case in table1() {
        let sys = dkp_system(&design, case.om);
        let target = rhs(&case.rho);
        let mut zs = Vec::new();
        for (name, printed) in &case.poses {
            let (u, _) = newton(&sys, target, *printed);
            let m = mirror(case.om, &u);
            let v = sys.eval_f64(&m);
            assert!((0..4).all(|k| (v[k] - target[k]).abs() < 1e-9), "{name}: mirror not a solution");
            assert_eq!(sys.det_a_sign_chart(&m), Some(-1), "{name}: mirror has det A > 0");
            zs.push(m[0]);
        }
        // model.md: the other four poses have z about -3 (three of them) or +2.88 / +3.42.
        zs.sort_by(f64::total_cmp);
        assert!(zs[..3].iter().all(|z| (z + 3.0).abs() < 0.1), "{zs:?}");
        assert!(zs[3] > 2.8, "{zs:?}");
    }
}

#[test]
fn mirror_is_an_exact_symmetry_preserving_d() {
    // F o sigma = F, N o sigma = N and D o sigma = D (sigma has Jacobian determinant +1), while
    // sigma flips the chart coordinate: mirror poses have the opposite det A.
    for d in [Design::unit(), Design::new(Rational::from(2), Rational::from((3, 5))).unwrap()] {
        for om in Om::ALL {
            let sys = dkp_system(&d, om);
            let v = |i| MPoly::var(4, i);
            let images = match om {
                Om::One => [-v(0), v(1), v(2), -v(3)],
                Om::Two => [-v(0), -v(1), v(2), v(3)],
            };
            for p in sys.equations() {
                assert_eq!(p.compose(&images), p);
            }
            assert_eq!(sys.jac_det.compose(&images), sys.jac_det);
        }
    }
}

#[test]
fn polynomial_leg_lengths_match_the_direct_geometry() {
    // Pseudo-random unit quaternions (fixed LCG), two designs.
    let mut state: u64 = 0x9E3779B97F4A7C15;
    let mut next = || {
        state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    };
    for d in [Design::unit(), Design::new(Rational::from(2), Rational::from((3, 5))).unwrap()] {
        for om in Om::ALL {
            let sys = dkp_system(&d, om);
            for _ in 0..50 {
                let u = normalize_unknowns(&[3.0 * next(), next(), next(), next()]).unwrap();
                let ik = inverse_kinematics(&d, om, &u);
                let sq = sys.squared_leg_lengths_f64(&u);
                for i in 0..3 {
                    assert!((ik[i] * ik[i] - sq[i]).abs() < 1e-11 * (1.0 + sq[i]), "{om}: {u:?}");
                }
                let pz = pose(&d, om, &u);
                assert!((pz.p[0] - eval_f64(&sys.x, &u)).abs() < 1e-14);
                assert!((pz.p[1] - eval_f64(&sys.y, &u)).abs() < 1e-14);
                assert!(plane_residuals(&d, &pz).iter().all(|r| r.abs() < 1e-12));
                let q = om.quaternion(&u);
                let sum_legs: f64 = sq.iter().sum();
                let qv = eval_f64(&sys.sum_q, &u);
                assert!((sum_legs - 3.0 * u[0] * u[0] - qv).abs() < 1e-11 * (1.0 + sum_legs), "{q:?}");
            }
        }
    }
}

#[test]
fn chart_orientation_on_the_boundary() {
    // OM1 order (q4, q2, q3); OM2 order (q1, q2, q3).
    assert_eq!(chart_orientation(Om::One, &[1.0, 0.6, 0.8, 0.0]), Some(1));
    assert_eq!(chart_orientation(Om::One, &[1.0, -0.6, 0.8, 0.0]), Some(-1));
    assert_eq!(chart_orientation(Om::One, &[1.0, 0.0, -1.0, 0.0]), Some(-1));
    assert_eq!(chart_orientation(Om::One, &[1.0, 0.9, 0.1, -0.1]), Some(-1));
    assert_eq!(chart_orientation(Om::Two, &[1.0, 0.0, -0.6, 0.8]), Some(-1));
    assert_eq!(chart_orientation(Om::Two, &[1.0, 0.0, 0.0, 1.0]), Some(1));
    assert_eq!(chart_orientation(Om::Two, &[1.0, 0.0, 0.0, 0.0]), None);
    assert_eq!(chart_orientation(Om::Two, &[1.0, f64::NAN, 0.0, 0.0]), None);
    assert_eq!(chart_representative(Om::One, &[1.0, -0.6, 0.8, 0.0]), Some([1.0, 0.6, -0.8, 0.0]));
    let q = |n: i64| Rational::from(n);
    assert_eq!(chart_orientation_exact(Om::One, &[q(1), q(0), q(-1), q(0)]), Some(-1));
    // Exact sign on the singularity: in OM1 every term of D has a factor z or q4, so D = 0 at
    // z = 0, (q2, q3, q4) = (1, 0, 0); reported as 0 (exact) and as undecided (f64).
    let sys = dkp_system(&Design::unit(), Om::One);
    let pt = [q(0), q(1), q(0), q(0)];
    assert_eq!(sys.jac_det.eval(&pt), Rational::new());
    assert_eq!(sys.det_a_sign_exact(&pt), Some(0));
    assert_eq!(sys.det_a_sign_chart(&[0.0, 1.0, 0.0, 0.0]), None, "f64 sign at an exact zero of D");
}

#[test]
fn table1_solutions_respect_the_z_bound() {
    let design = Design::unit();
    for case in table1() {
        let sys = dkp_system(&design, case.om);
        let rho = case.rho.map(|r| Rational::from_f64(r).unwrap());
        let bound = z_abs_bound(&design, &rho).to_f64();
        assert!((bound - (3.24 + 1.0)).abs() < 1e-12);
        for (_, printed) in &case.poses {
            let (u, _) = newton(&sys, rhs(&case.rho), *printed);
            assert!(u[0].abs() <= bound);
        }
    }
}
