//! The dense bivariate resultants of `cad::bivariate` are exactly the sparse `MPoly` ones (the
//! slower, obvious implementation): on the DV slices rho1 = 3 of both OMs and on random
//! bivariate integer polynomials, including degree drops and common factors.
use rps3::cad::bivariate::{discriminant, resultant};
use rps3::cad::dvcache::{dv_poly, slice_poly};
use rps3::poly::upoly::UPoly;
use rps3::poly::MPoly;
use rps3::robot::Om;
use rug::Rational;

fn as_upoly(p: &MPoly, var: usize) -> UPoly {
    UPoly::from_mpoly(p, var).unwrap()
}

#[test]
fn dv_slices_agree_with_sparse_subresultants() {
    for om in [Om::One, Om::Two] {
        let f = slice_poly(dv_poly(om).unwrap(), 0, &Rational::from(3)).squarefree_part();
        for main in [0usize, 1] {
            let other = 1 - main;
            assert_eq!(discriminant(&f, main), as_upoly(&f.discriminant(main), other), "{om:?} disc in var {main}");
            let fd = f.derivative(other);
            assert_eq!(resultant(&f, &fd, main), as_upoly(&f.resultant(&fd, main), other), "{om:?} res in var {main}");
        }
    }
}

/// A small deterministic generator (no external randomness in tests).
fn next(s: &mut u64) -> i64 {
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    (*s % 11) as i64 - 5
}

fn random_poly(s: &mut u64, dx: u32, dy: u32) -> MPoly {
    let mut terms = Vec::new();
    for i in 0..=dx {
        for j in 0..=dy {
            let c = next(s);
            if c != 0 && next(s) > -2 {
                terms.push((vec![i, j], Rational::from(c)));
            }
        }
    }
    MPoly::from_terms(2, terms)
}

#[test]
fn random_inputs_agree_with_sparse_subresultants() {
    let mut s = 0x9e37_79b9_7f4a_7c15u64;
    for k in 0..60 {
        let (dx, dy) = (1 + (k % 4) as u32, 1 + (k % 5) as u32);
        let a = random_poly(&mut s, dx, dy);
        let mut b = random_poly(&mut s, dy, dx);
        if k % 7 == 0 {
            // a common factor: the resultant must vanish
            let c = random_poly(&mut s, 1, 1);
            b = &b * &c;
            let a2 = &a * &c;
            for main in [0usize, 1] {
                assert_eq!(resultant(&a2, &b, main), as_upoly(&a2.resultant(&b, main), 1 - main));
            }
        }
        if a.is_zero() || b.is_zero() {
            continue;
        }
        for main in [0usize, 1] {
            assert_eq!(resultant(&a, &b, main), as_upoly(&a.resultant(&b, main), 1 - main), "case {k} var {main}");
            assert_eq!(discriminant(&a, main), as_upoly(&a.discriminant(main), 1 - main), "case {k} disc var {main}");
        }
    }
}
