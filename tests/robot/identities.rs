//! Exact polynomial identities of the 3-RPS model (robot module), checked with the `poly`
//! module's own arithmetic (operators, `rem_monic`, `det`, `compose`, `div_exact`): the model is
//! derived with the small routines of `robot::algebra`, so these tests also check one
//! implementation against the other. Facts and printed polynomials come from
//! /work/shared/reference/model.md and the paper, typed into tests/fixtures/.

use rps3::poly::{self, parse_poly, MPoly};
use rps3::robot::geometry::{self, FULL_NAMES, FULL_NVARS, VAR_Q, VAR_S};
use rps3::robot::*;
use rug::Rational;

fn rat(n: i64, d: i64) -> Rational {
    Rational::from((n, d))
}

fn designs() -> Vec<Design> {
    vec![Design::unit(), Design::new(rat(2, 1), rat(3, 5)).unwrap(), Design::new(rat(7, 3), rat(5, 2)).unwrap()]
}

/// Lines `<om> <name> = <poly>` of a fixture file.
fn fixture(file: &str, om: Om, name: &str) -> MPoly {
    let path = format!("{}/tests/fixtures/{}", env!("CARGO_MANIFEST_DIR"), file);
    let text = std::fs::read_to_string(&path).unwrap();
    for line in text.lines() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let (head, body) = line.split_once('=').unwrap();
        let mut it = head.split_whitespace();
        let o: u8 = it.next().unwrap().parse().unwrap();
        let n = it.next().unwrap();
        if o == om.number() && n == name {
            return parse_poly(body.trim(), &om.unknowns()).unwrap();
        }
    }
    panic!("{name} for {om} not in {file}");
}

fn var4(i: usize) -> MPoly {
    MPoly::var(4, i)
}

fn c4(n: i64) -> MPoly {
    MPoly::constant(4, Rational::from(n))
}

/// Normal form modulo N with poly's own `rem_monic`, with respect to quaternion unknown `var`.
fn rem_n(sys: &DkpSystem, p: &MPoly, var: usize) -> MPoly {
    p.rem_monic(&sys.n, var)
}

/// s^2 - 3 in a ring where s is variable `s`.
fn sqrt3_relation(nvars: usize, s: usize) -> MPoly {
    let v = MPoly::var(nvars, s);
    &(&v * &v) - &MPoly::constant(nvars, Rational::from(3))
}

/// p(z, -q): the quaternion negated.
fn negate_quaternion(p: &MPoly) -> MPoly {
    let images = [var4(0), -var4(1), -var4(2), -var4(3)];
    p.compose(&images)
}

#[test]
fn rotation_matrix_is_a_rotation_on_the_unit_sphere() {
    let r = geometry::rotation_matrix();
    let n = geometry::unit_quaternion_relation();
    for i in 0..3 {
        for j in 0..3 {
            let mut rtr = MPoly::zero(FULL_NVARS);
            for k in 0..3 {
                rtr += &(&r[k][i] * &r[k][j]);
            }
            if i == j {
                rtr -= &MPoly::one(FULL_NVARS);
            }
            assert!(rtr.rem_monic(&n, VAR_Q[1]).is_zero(), "R^T R != I at ({i},{j})");
        }
    }
    let rows: Vec<Vec<MPoly>> = r.iter().map(|row| row.to_vec()).collect();
    let det = &poly::det(&rows) - &MPoly::one(FULL_NVARS);
    assert!(det.rem_monic(&n, VAR_Q[1]).is_zero(), "det R != 1 on the sphere");
}

#[test]
fn plane_constraints_give_the_papers_x_and_y_and_q1_q4() {
    let r = geometry::rotation_matrix();
    let (ux, uy, vx, vy) = (&r[0][0], &r[1][0], &r[0][1], &r[1][1]);
    let s = MPoly::var(FULL_NVARS, VAR_S);
    let rel = sqrt3_relation(FULL_NVARS, VAR_S);
    let q = |k: usize| MPoly::var(FULL_NVARS, VAR_Q[k - 1]);
    for d in designs() {
        let sol = geometry::solve_plane_constraints(&d);
        let h = MPoly::constant(FULL_NVARS, d.h.clone());
        // y = -h u_y.
        assert_eq!(sol.y, -(&h * uy), "y for {d:?}");
        // x = h (sqrt3 u_x - sqrt3 v_y - 3 u_y + 3 v_x) sqrt3 / 6, modulo s^2 - 3.
        let three = MPoly::constant(FULL_NVARS, Rational::from(3));
        let inner = &(&(&(&s * ux) - &(&s * vy)) - &(&three * uy)) + &(&three * vx);
        let paper_x = &(&(&h * &inner) * &s) * &rat(1, 6);
        assert!((&sol.x - &paper_x).rem_monic(&rel, VAR_S).is_zero(), "x for {d:?}");
        // The remaining constraint is a nonzero constant multiple of q1 q4.
        let q1q4 = &q(1) * &q(4);
        let k = sol.residual.div_exact(&q1q4).expect("residual divisible by q1 q4");
        assert!(!k.is_zero() && k.terms().all(|(e, _)| e.iter().take(VAR_S).all(|&x| x == 0)), "{k:?}");
        let kq = sol.q1q4_multiple().expect("k q1 q4");
        assert_eq!(kq.to_poly(FULL_NVARS, VAR_S), k);
        // By hand: row 2 is -(g/2) (paper's eq. y2); with x, y from rows 1 and 3, eq. y2 equals
        // eq. y2 - eq. y3 = 3 h (v_x - u_y) = -12 h q1 q4, so the residual is 6 g h q1 q4.
        assert_eq!(kq.to_poly(FULL_NVARS, VAR_S), MPoly::constant(FULL_NVARS, Rational::from(&d.g * &d.h) * 6u32));
        // Explicitly: x = h (q2^2 - q3^2) - 2 sqrt3 h q1 q4, y = -2 h (q1 q4 + q2 q3).
        let two = MPoly::constant(FULL_NVARS, Rational::from(2));
        let x_expected = &(&h * &(&(&q(2) * &q(2)) - &(&q(3) * &q(3)))) - &(&(&(&two * &h) * &s) * &q1q4);
        assert_eq!(sol.x, x_expected);
        let y_expected = -(&(&two * &h) * &(&q1q4 + &(&q(2) * &q(3))));
        assert_eq!(sol.y, y_expected);
        // And every constraint holds with these x, y where q1 q4 = 0: check all three.
        for om in Om::ALL {
            let zero = VAR_Q[om.vanishing_coordinate() - 1];
            for i in 0..3 {
                let lhs = &(&sol.coeff_x[i].to_poly(FULL_NVARS, VAR_S) * &sol.x)
                    + &(&(&sol.coeff_y[i].to_poly(FULL_NVARS, VAR_S) * &sol.y) + &sol.rest[i]);
                let lhs = lhs.rem_monic(&rel, VAR_S).eval_var(zero, &Rational::new());
                assert!(lhs.is_zero(), "constraint {i} in {om}: {}", lhs.to_string_with(&FULL_NAMES));
            }
        }
    }
}

#[test]
fn x_and_y_in_each_operation_mode() {
    for d in designs() {
        let h = MPoly::constant(4, d.h.clone());
        for om in Om::ALL {
            let sys = dkp_system(&d, om);
            let (i2, i3) = match om {
                Om::One => (1, 2),
                Om::Two => (2, 3),
            };
            let x = &h * &(&(&var4(i2) * &var4(i2)) - &(&var4(i3) * &var4(i3)));
            let y = -(&(&c4(2) * &h) * &(&var4(i2) * &var4(i3)));
            assert_eq!(sys.x, x, "{om}");
            assert_eq!(sys.y, y, "{om}");
        }
    }
}

#[test]
fn rational_form_equals_the_original_form() {
    let rel = sqrt3_relation(5, 4);
    let s = MPoly::var(5, 4);
    let lift = |p: &MPoly| p.remap(5, &[0, 1, 2, 3]);
    for d in designs() {
        for om in Om::ALL {
            let sys = dkp_system(&d, om);
            let orig = original_system(&d, om);
            let (f1, f2, f3) = (lift(&sys.f[0]), lift(&sys.f[1]), lift(&sys.f[2]));
            assert_eq!(f1, orig.f[0], "F1 = f1 ({om}, {d:?})");
            assert_eq!(&f2 * &rat(2, 1), &orig.f[1] + &orig.f[2], "2 F2 = f2 + f3");
            let lhs = &(&s * &f3) * &rat(2, 1);
            assert!((&lhs - &(&orig.f[1] - &orig.f[2])).rem_monic(&rel, 4).is_zero(), "2 sqrt3 F3 = f2 - f3");
            // The original system's Jacobian determinant is -2 sqrt3 D.
            let expected = &(&s * &lift(&sys.jac_det)) * &rat(-2, 1);
            assert!((&orig.jac_det - &expected).rem_monic(&rel, 4).is_zero(), "det original = -2 sqrt3 D");
            // The same with poly's own Bareiss determinant of the original Jacobian.
            let eqs = [orig.f[0].clone(), orig.f[1].clone(), orig.f[2].clone(), orig.n.clone()];
            let jac: Vec<Vec<MPoly>> = eqs.iter().map(|p| (0..4).map(|v| p.derivative(v)).collect()).collect();
            assert!((&poly::det(&jac) - &expected).rem_monic(&rel, 4).is_zero());
        }
    }
}

#[test]
fn rational_form_equals_model_md_for_the_unit_robot() {
    for om in Om::ALL {
        let sys = dkp_system(&Design::unit(), om);
        for (i, name) in ["F1", "F2", "F3"].iter().enumerate() {
            assert_eq!(sys.f[i], fixture("model_md_unit.txt", om, name), "{name} of {om}");
        }
        assert_eq!(sys.n, fixture("model_md_unit.txt", om, "N"), "N of {om}");
    }
}

#[test]
fn equations_have_integer_coefficients_and_are_even_in_the_quaternion() {
    for d in designs() {
        for om in Om::ALL {
            let sys = dkp_system(&d, om);
            for p in sys.equations() {
                assert_eq!(negate_quaternion(&p), p, "not even in q ({om}, {d:?})");
            }
            // D is odd in q: q and -q are one pose with opposite signs of D (hence the chart).
            assert_eq!(negate_quaternion(&sys.jac_det), -sys.jac_det.clone());
            if d == Design::unit() {
                for p in sys.equations().iter().chain([&sys.jac_det]) {
                    assert!(p.has_integer_coeffs(), "{om}");
                }
            }
        }
    }
}

#[test]
fn jacobian_determinant_terms_degree_and_independent_det() {
    for (om, terms) in [(Om::One, 34), (Om::Two, 37)] {
        let sys = dkp_system(&Design::unit(), om);
        assert_eq!(sys.jac_det.num_terms(), terms, "{om}");
        assert_eq!(sys.jac_det.degree(), Some(9));
        assert!(sys.jac_det.has_integer_coeffs());
        // Content 48; no variable divides D (a necessary condition for model.md's
        // irreducibility, which is not tested here: no factorization in rps3).
        assert_eq!(sys.jac_det.content(), Rational::from(48));
        for v in 0..4 {
            assert!(sys.jac_det.div_exact(&var4(v)).is_none(), "{om}: x{v} divides D");
        }
        // Against poly's derivative + Bareiss determinant.
        let jac: Vec<Vec<MPoly>> =
            sys.equations().iter().map(|p| (0..4).map(|v| p.derivative(v)).collect()).collect();
        assert_eq!(poly::det(&jac), sys.jac_det, "{om}");
        // The Jacobian method agrees with the matrix used for D.
        let j = sys.jacobian();
        for (r, row) in j.iter().enumerate() {
            for (c, e) in row.iter().enumerate() {
                assert_eq!(*e, jac[r][c]);
            }
        }
    }
}

#[test]
fn d_times_chart_coordinate_is_minus_48_times_the_papers_s() {
    for om in Om::ALL {
        let sys = dkp_system(&Design::unit(), om);
        let s_paper = fixture("paper_singularity.txt", om, "S");
        let t = var4(om.chart_index());
        let lhs = &(&sys.jac_det * &t) + &(&s_paper * &rat(48, 1));
        // Ideal membership in (N): the remainder modulo N (monic in any quaternion unknown)
        // vanishes; checked w.r.t. two different unknowns.
        for v in [om.q2_index(), 3] {
            assert!(rem_n(&sys, &lhs, v).is_zero(), "D t + 48 S not in (N) for {om} (var {v})");
        }
        // Without N it is not an identity (the paper's S used N): the test is not vacuous.
        assert!(!lhs.is_zero());
        // The chart form printed by rps3 is the paper's S reduced modulo N.
        assert_eq!(sys.singularity_chart(), rem_n(&sys, &s_paper, om.q2_index()), "{om}");
        // robot's own normal form agrees with poly's rem_monic.
        assert_eq!(sys.reduce_mod_n(&s_paper), rem_n(&sys, &s_paper, om.q2_index()));
    }
}

#[test]
fn sum_of_squared_leg_lengths() {
    // Unit robot: model.md's closed forms.
    let expected = [
        (Om::One, &(&c4(3) * &var4(3).pow(4)) + &c4(9)),
        (Om::Two, &(&(&c4(3) * &var4(1).pow(4)) - &(&c4(12) * &var4(1).pow(2))) + &c4(9)),
    ];
    for (om, q) in expected {
        let sys = dkp_system(&Design::unit(), om);
        let z2 = &var4(0) * &var4(0);
        let lhs = &(&(&sys.f[0] + &(&sys.f[1] * &rat(2, 1))) - &(&c4(3) * &z2)) - &q;
        assert!(rem_n(&sys, &lhs, om.q2_index()).is_zero(), "{om}");
        assert_eq!(sys.sum_q, q, "{om}");
    }
    // Other designs: F1 + 2 F2 - 3 z^2 is z-free modulo N and equals sum_q; a value check from
    // the geometry: at q = (0, 0, 0, 1) (OM1, R = diag(-1, -1, 1)) every leg has squared length
    // (g + h)^2 + z^2; at q = (1, 0, 0, 0) (OM2, R = I) it is (g - h)^2 + z^2.
    for d in designs() {
        for om in Om::ALL {
            let sys = dkp_system(&d, om);
            let z2 = &var4(0) * &var4(0);
            let rest = &(&sys.f[0] + &(&sys.f[1] * &rat(2, 1))) - &(&c4(3) * &z2);
            let nf = rem_n(&sys, &rest, om.q2_index());
            assert_eq!(nf.degree_in(0).unwrap_or(0), 0, "z in Q ({om}, {d:?})");
            assert_eq!(nf, sys.sum_q, "{om} {d:?}");
            let (point, gh) = match om {
                Om::One => ([0, 0, 0, 1], Rational::from(&d.g + &d.h)),
                Om::Two => ([0, 1, 0, 0], Rational::from(&d.g - &d.h)),
            };
            let point = point.map(Rational::from);
            assert_eq!(sys.sum_q.eval(&point), Rational::from(&gh * &gh) * 3u32, "{om} {d:?}");
        }
    }
}

#[test]
fn local_algebra_agrees_with_poly() {
    // robot::algebra's routines against poly's, on the model's own polynomials.
    use rps3::robot::algebra;
    for om in Om::ALL {
        let sys = dkp_system(&Design::new(rat(2, 1), rat(3, 5)).unwrap(), om);
        let p = &sys.jac_det * &sys.f[2];
        assert_eq!(algebra::mul(&sys.jac_det, &sys.f[2]), p);
        assert_eq!(algebra::add(&sys.f[0], &sys.f[1]), &sys.f[0] + &sys.f[1]);
        assert_eq!(algebra::sub(&sys.f[0], &sys.f[1]), &sys.f[0] - &sys.f[1]);
        assert_eq!(sys.reduce_mod_n(&p), rem_n(&sys, &p, om.q2_index()));
        for v in 0..4 {
            assert_eq!(algebra::derivative(&p, v), p.derivative(v));
        }
        let pt = [rat(3, 2), rat(-1, 3), rat(2, 7), rat(5, 11)];
        assert_eq!(algebra::eval_exact(&p, &pt), p.eval(&pt));
        let ptf = pt.clone().map(|r| r.to_f64());
        let (v, err) = algebra::eval_f64_with_error(&p, &ptf);
        let exact = algebra::eval_exact(&p, &pt.clone().map(|r| Rational::from_f64(r.to_f64()).unwrap()));
        assert!((Rational::from_f64(v).unwrap() - exact).abs() <= Rational::from_f64(err).unwrap());
    }
}

#[test]
fn params_and_det_b() {
    let rho = [rat(39, 10), rat(81, 25), rat(81, 25)];
    let p = params(&rho);
    assert_eq!(p.a, rat(1521, 100));
    assert_eq!(p.b, rat(6561, 625));
    assert_eq!(p.d, rat(0, 1));
    assert_eq!(p.c_sign(), 0);
    let rho = [rat(1, 1), rat(2, 1), rat(3, 1)];
    let p = params(&rho);
    assert_eq!((p.a.clone(), p.b.clone(), p.d.clone()), (rat(1, 1), rat(13, 2), rat(-5, 1)));
    assert_eq!(p.c_squared(), rat(25, 12));
    assert_eq!(p.c_sign(), -1);
    assert!((p.c_f64() - (4.0 - 9.0) / (2.0 * 3f64.sqrt())).abs() < 1e-15);
    assert_eq!(p.rho_squared(), [rat(1, 1), rat(4, 1), rat(9, 1)]);
    assert_eq!(det_b(&rho), rat(-48, 1));
    assert_eq!(det_b(&[rat(1, 1), rat(0, 1), rat(3, 1)]), rat(0, 1));
}

#[test]
fn design_rejects_nonpositive_radii() {
    assert!(Design::new(rat(0, 1), rat(1, 1)).is_err());
    assert!(Design::new(rat(1, 1), rat(-1, 2)).is_err());
    assert_eq!(Design::new(rat(1, 1), rat(1, 1)).unwrap(), Design::unit());
}

#[test]
fn om_helpers() {
    assert_eq!(Om::from_number(1), Some(Om::One));
    assert_eq!(Om::from_number(2), Some(Om::Two));
    assert_eq!(Om::from_number(0), None);
    assert_eq!(Om::from_number(3), None);
    for om in Om::ALL {
        assert_eq!(Om::from_number(om.number()), Some(om));
    }
    assert_eq!(Om::One.unknowns(), ["z", "q2", "q3", "q4"]);
    assert_eq!(Om::Two.unknowns(), ["z", "q1", "q2", "q3"]);
    assert_eq!(Om::One.quaternion(&[9.0, 0.2, 0.3, 0.4]), [0.0, 0.2, 0.3, 0.4]);
    assert_eq!(Om::Two.quaternion(&[9.0, 0.2, 0.3, 0.4]), [0.2, 0.3, 0.4, 0.0]);
}
