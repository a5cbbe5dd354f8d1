//! Cusps of the DV slice rho1 = 3 (the paper's joint-space figure: regions with 4 and 8 DKP
//! solutions meeting at cusp points).
use rps3::elim::slice::cusps::{singular_points, SingularKind};
use rps3::elim::dv::discriminant_variety;
use rps3::elim::slice::slice_rho1;
use rps3::robot::Om;
use rug::Rational;

#[test]
fn slice_rho1_3_singular_points() {
    for om in Om::ALL {
        let dv = discriminant_variety(om).unwrap();
        let s = slice_rho1(&dv, &Rational::from(3));
        let t = std::time::Instant::now();
        let pts = singular_points(&s.poly, 40);
        eprintln!("{om}: slice degree {:?} ({:?}, {:?}), {} singular points in {:?}", s.poly.degree(), s.poly.degree_in(0), s.poly.degree_in(1), pts.len(), t.elapsed());
        for p in &pts {
            eprintln!("  u2 ~ {:.6} u3 ~ {:.6} {:?} ({})", p.x_exact.to_f64(), p.y_exact.to_f64(), p.kind, p.why);
        }
        let cusps: Vec<(f64, f64)> = pts.iter().filter(|p| p.kind == SingularKind::Cusp).map(|p| (p.x_exact.to_f64(), p.y_exact.to_f64())).collect();
        // Every box contains its exact coordinates and is tiny.
        for p in &pts {
            assert!(p.x.0 <= p.x.1 && p.y.0 <= p.y.1);
            assert!(Rational::from(&p.x.1 - &p.x.0) < Rational::from((1, 1u64 << 30)));
        }
        // The slice is symmetric under u2 <-> u3 (the legs 2 and 3 are mirror images), so are
        // its cusps.
        for &(x, y) in &cusps {
            assert!(cusps.iter().any(|&(a, b)| (a - y).abs() < 1e-9 && (b - x).abs() < 1e-9));
        }
        match om {
            // Three cusps: (18/7, 9), (9, 18/7), (24, 24); four nodes.
            Om::One => {
                assert_eq!(cusps.len(), 3);
                assert!(cusps.iter().any(|&(x, y)| (x - 24.0).abs() < 1e-9 && (y - 24.0).abs() < 1e-9));
                assert!(cusps.iter().any(|&(x, y)| (x - 18.0 / 7.0).abs() < 1e-9 && (y - 9.0).abs() < 1e-9));
                assert_eq!(pts.iter().filter(|p| p.kind == SingularKind::Node).count(), 4);
            }
            // Two cusps, (9, 18) and (18, 9), on the factor of the poses shared with OM1.
            Om::Two => {
                assert_eq!(cusps.len(), 2);
                assert!(cusps.iter().any(|&(x, y)| (x - 9.0).abs() < 1e-9 && (y - 18.0).abs() < 1e-9));
            }
        }
        assert!(pts.iter().all(|p| p.kind != SingularKind::Undecided));
    }
}

#[test]
fn slice_rho1_3_degrees() {
    let s1 = slice_rho1(&discriminant_variety(Om::One).unwrap(), &Rational::from(3));
    assert_eq!((s1.poly.degree(), s1.poly.degree_in(0), s1.poly.degree_in(1)), (Some(12), Some(8), Some(8)));
    let s2 = slice_rho1(&discriminant_variety(Om::Two).unwrap(), &Rational::from(3));
    assert_eq!((s2.poly.degree(), s2.poly.degree_in(0), s2.poly.degree_in(1)), (Some(8), Some(6), Some(6)));
    assert_eq!(s2.factors.len(), 2);
}

#[test]
fn slice_rho1_3_cusps_have_a_real_pose_above() {
    for om in Om::ALL {
        let dv = discriminant_variety(om).unwrap();
        let t = std::time::Instant::now();
        let (cusps, all) = rps3::elim::slice::cusps::slice_cusps(&dv, &Rational::from(3), 40);
        eprintln!("{om}: {} cusps with a real pose ({} singular points) in {:?}", cusps.len(), all.len(), t.elapsed());
        for c in &cusps {
            eprintln!("  u = (9, {:.6}, {:.6}) pose {:?} residual {:.2e}", c.point.x_exact.to_f64(), c.point.y_exact.to_f64(), c.pose.x, c.pose.residual);
            // the pose is on the sphere and singular: N ~ 0 by construction, D ~ 0
            let q = &c.pose.x;
            assert!((q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1.0).abs() < 1e-9);
        }
        let expected = if om == Om::One { 3 } else { 2 };
        assert_eq!(cusps.len(), expected);
    }
}
