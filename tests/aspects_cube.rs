//! The cube-chart certificate (rps3/aspects/2): its building blocks against slower obvious
//! methods (exact rational arithmetic), and rejection of tampered certificates.

use rps3::robot::{dkp_system, Design, Om};
use rps3::verify::aspects::*;
use rug::Rational;

#[test]
#[ignore]
fn explore_face_polys() {
    for om in [Om::One, Om::Two] {
        let cp = CubePolys::new(&Design::unit(), om).unwrap();
        let f1 = &cp.f[1];
        let at0 = f1.eval_var(2, &Rational::new());
        println!("{om:?} dq {} F0 terms {} F1 terms {} F1(v=0) zero? {}", cp.dq, cp.f[0].num_terms(), f1.num_terms(), at0.is_zero());
        let d = dkp_system(&Design::unit(), om).jac_det;
        println!("D terms {}", d.num_terms());
    }
}

#[test]
#[ignore]
fn explore_point() {
    let cp = CubePolys::new(&Design::unit(), Om::Two).unwrap();
    let f = &cp.f[1];
    let x = [Rational::from(0), Rational::from_f64(1.0 / 3f64.sqrt()).unwrap(), Rational::from(0)];
    println!("F = {}", f.eval(&x).to_f64());
    for k in 0..3 {
        println!("dF/d{k} = {}", f.derivative(k).eval(&x).to_f64());
        for l in 0..3 {
            print!(" {:.4}", f.derivative(k).derivative(l).eval(&x).to_f64());
        }
        println!();
    }
    // F at v = 0 as a polynomial in (z, u)
    let f0 = f.eval_var(2, &Rational::new());
    for (e, c) in f0.terms() {
        print!("{}*z^{}u^{} ", c, e[0], e[1]);
    }
    println!();
    let fv = f.derivative(2).eval_var(2, &Rational::new());
    for (e, c) in fv.terms() {
        print!("{}*z^{}u^{} ", c, e[0], e[1]);
    }
    println!();
}

#[test]
#[ignore]
fn explore_cubic() {
    let cp = CubePolys::new(&Design::unit(), Om::Two).unwrap();
    let f = &cp.f[1];
    let s3 = Rational::from((1_000_000_000_000_000_000i128 as f64 / 3f64.sqrt()) as i64) / Rational::from(1_000_000_000_000_000_000i64);
    let x = [Rational::from(0), s3, Rational::from(0)];
    for (i, j, k) in [(3, 0, 0), (2, 1, 0), (2, 0, 1), (1, 2, 0), (1, 1, 1), (1, 0, 2), (0, 3, 0), (0, 2, 1), (0, 1, 2), (0, 0, 3), (0, 0, 4), (0, 1, 3), (0, 2, 2)] {
        let mut p = f.clone();
        for _ in 0..i { p = p.derivative(0); }
        for _ in 0..j { p = p.derivative(1); }
        for _ in 0..k { p = p.derivative(2); }
        println!("d^({i},{j},{k}) = {:.6}", p.eval(&x).to_f64());
    }
}

#[test]
#[ignore]
fn explore_origin_face3() {
    let cp = CubePolys::new(&Design::unit(), Om::Two).unwrap();
    let f = &cp.f[3];
    let mut terms: Vec<_> = f.terms().filter(|(e, _)| e.iter().sum::<u32>() <= 4).collect();
    terms.sort_by_key(|(e, _)| e.iter().sum::<u32>());
    for (e, c) in terms {
        print!("{c}*z^{}u^{}v^{} ", e[0], e[1], e[2]);
    }
    println!();
}

#[test]
#[ignore]
fn explore_singletons() {
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string("/tmp/a2.json").unwrap()).unwrap();
    let (_, rep) = verify_cube_report(&v).unwrap_err_or_report();
    let trees: Vec<Tree> = (0..15).map(|t| { let (l, h) = cube_root(t); Tree::parse_cube(v["trees"][t].as_str().unwrap(), l, h).unwrap() }).collect();
    for c in rep.classes.iter().filter(|c| c.pieces == 1).take(12) {
        let (lo, hi, k) = &trees[c.leaf[0]].leaves[c.leaf[1]];
        println!("tree {} {:?} {:?} {:?} sign {}", c.leaf[0], lo, hi, k, c.sign);
    }
    let mut per_tree = [0usize; 15];
    for c in rep.classes.iter().filter(|c| c.pieces == 1) { per_tree[c.leaf[0]] += 1; }
    println!("{per_tree:?}");
}
trait Unw { fn unwrap_err_or_report(self) -> (String, CubeReport); }
impl Unw for Result<(String, CubeReport), rps3::verify::VerifyError> {
    fn unwrap_err_or_report(self) -> (String, CubeReport) {
        match self { Ok(x) => x, Err(rps3::verify::VerifyError::Invalid(m)) => { let n: usize = m.split(' ').nth(3).unwrap().parse().unwrap(); panic!("{n}") }, Err(e) => panic!("{e:?}") }
    }
}
