//! Measurement (ignored by default; `--ignored --nocapture`): the exact 3D projection of the OM1
//! DV over the default box, with the size of every level-1 polynomial and the time to isolate
//! its real roots in the u1-range separately (`Projection3d::critical` isolates them
//! through their coprime basis).
use rps3::cad::cad3d::ubox;
use rps3::cad::dvcache::dv_poly;
use rps3::cad::project3d::project3d_logged;
use rps3::cad::slice::roots_inside;
use rps3::robot::Om;
use rug::Rational;
use std::time::{Duration, Instant};

#[test]
#[ignore]
fn om1_projection_sizes_and_isolation_times() {
    let dv = dv_poly(Om::One).unwrap();
    let b: [Rational; 6] = ["1", "5", "1/100", "6", "1/100", "6"].map(|s| s.parse::<Rational>().unwrap());
    let u = ubox(&b);
    let t = Instant::now();
    let proj = project3d_logged(&dv.factors, &u, Duration::from_secs(3000), true).expect("projection");
    let degree: usize = proj.level1.iter().map(|p| p.degree().unwrap_or(0)).sum();
    println!("projection: {:.1} s wall; {} level-2, {} level-1 of total degree {degree}", t.elapsed().as_secs_f64(), proj.level2.len(), proj.level1.len());
    for (k, g) in proj.level2.iter().enumerate() {
        println!("level2 g{k}: {} terms, degree {:?}, deg_u2 {:?}", g.num_terms(), g.degree(), g.degree_in(1));
    }
    let mut total = 0usize;
    for (k, p) in proj.level1.iter().enumerate() {
        let t = Instant::now();
        let r = roots_inside(p, &u[0], &u[1]);
        total += r.len();
        println!("level1 {k}: degree {:?}, {} bits, {} roots in the u1-range, isolated in {:.2} s", p.degree(), p.max_coeff_bits(), r.len(), t.elapsed().as_secs_f64());
    }
    println!("sum of per-polynomial root counts: {total} (common roots counted once per polynomial)");
}

/// Measurement: the u3-discriminant of the OM1 DV, its square-free part and that part's
/// irreducible factors over Q (`elim::user::factor`, product checked exactly), with times: the
/// lever for `disc_u2` (the costly step of level 1 when done on the unfactored part).
#[test]
#[ignore]
fn om1_level2_factors() {
    use rps3::poly::modgcd::squarefree_part_modular;
    use rps3::poly::modres::discriminant_modular;
    let dv = dv_poly(Om::One).unwrap();
    let p = &dv.factors[0];
    let t = Instant::now();
    let d = discriminant_modular(p, 2).truncate_vars(2);
    println!("disc_u3 P: {} terms, degree {:?}, {:.1} s", d.num_terms(), d.degree(), t.elapsed().as_secs_f64());
    let t = Instant::now();
    let g = squarefree_part_modular(&d).primitive_part();
    println!("square-free part: {} terms, degree {:?}, deg_u2 {:?}, {:.1} s", g.num_terms(), g.degree(), g.degree_in(1), t.elapsed().as_secs_f64());
    let t = Instant::now();
    let (fs, how) = rps3::elim::user::factor::factor_squarefree(&g);
    println!("{how}: {:.1} s", t.elapsed().as_secs_f64());
    for f in &fs {
        println!("  factor: {} terms, degree {:?}, deg_u2 {:?}", f.num_terms(), f.degree(), f.degree_in(1));
    }
}
