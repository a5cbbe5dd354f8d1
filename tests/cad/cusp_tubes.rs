//! Certified cusp tubes (`rps3/cusp-tubes/1`): the committed certificates verify, every box
//! agrees with the exact cusp curve equations found independently (the level-2 projection of
//! `rps3 cusps --curve`, docs/dv.md: OM2's three lines, OM1's three rational curves), tampering
//! is refused, and the producer reproduces a tube from one slice.
use rps3::cert::cusp_tubes::CuspTubesCertificate;
use rps3::interval::F64I;
use rps3::robot::{Design, Om};
use rps3::verify::cusp_tubes::CuspSystem;
use rps3::verify::{verify_value, VerifyError};
use rug::Rational;
use serde_json::Value;

fn committed(om: u8) -> Value {
    let path = match om {
        1 => "certs/cusp_tubes_om1.json.gz",
        _ => "certs/cusp_tubes_om2.json",
    };
    rps3::verify::input::read_certificate(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap()
}

fn iv(p: &[String; 2]) -> F64I {
    let q = |s: &String| s.parse::<Rational>().unwrap().to_f64();
    F64I::new(q(&p[0]), q(&p[1]))
}

fn meets(a: F64I, b: F64I) -> bool {
    a.lo <= b.hi && b.lo <= a.hi
}

/// For each box: (u1 interval, u2 enclosure, u3 enclosure), recomputed by the checker's system.
fn boxes(cert: &CuspTubesCertificate, om: Om) -> Vec<Vec<(F64I, F64I, F64I)>> {
    cert.tubes
        .iter()
        .map(|t| {
            let cs = CuspSystem::new(&Design::unit(), om, t.kernel_column);
            t.boxes
                .iter()
                .map(|b| {
                    let x: [F64I; 4] = std::array::from_fn(|i| iv(&b.x[i]));
                    let (u2, u3) = cs.u23(&x);
                    (iv(&b.u1), u2, u3)
                })
                .collect()
        })
        .collect()
}

#[test]
fn committed_tubes_verify_and_cover_the_om2_lines() {
    for om in [1u8, 2] {
        let v = committed(om);
        let s = verify_value(&v).unwrap_or_else(|e| panic!("OM{om}: {e}"));
        assert!(s.contains(&format!("cusp tubes OM{om}")), "{s}");
    }
    // OM2: the three lines of docs/dv.md, each followed over the whole box by one tube
    let cert: CuspTubesCertificate = serde_json::from_value(committed(2)).unwrap();
    let ranges: Vec<F64I> = cert.claim.tubes.iter().map(|t| iv(&t.u1)).collect();
    assert_eq!(ranges.iter().filter(|r| r.lo == 1.0 && r.hi == 25.0).count(), 2, "{ranges:?}");
    assert!(ranges.iter().any(|r| r.lo > 9.0 && r.lo < 9.01 && r.hi == 25.0), "{ranges:?}");
}

#[test]
fn every_om2_box_lies_on_one_of_the_three_exact_lines() {
    let cert: CuspTubesCertificate = serde_json::from_value(committed(2)).unwrap();
    let nine = F64I::point(9.0);
    for (t, tube) in boxes(&cert, Om::Two).iter().enumerate() {
        // u2 = u1, u3 = u1 + 9; its mirror; u2 = u3 = u1 - 9
        let lines: [&dyn Fn(F64I, F64I, F64I) -> bool; 3] = [
            &|u1, u2, u3| meets(u2, u1) && meets(u3, u1.add(nine)),
            &|u1, u2, u3| meets(u3, u1) && meets(u2, u1.add(nine)),
            &|u1, u2, u3| meets(u2, u1.sub(nine)) && meets(u3, u1.sub(nine)),
        ];
        let which: Vec<usize> = (0..3).filter(|&k| tube.iter().all(|&(u1, u2, u3)| lines[k](u1, u2, u3))).collect();
        let bad: Vec<_> = tube.iter().filter(|&&(u1, u2, u3)| !(0..3).any(|k| lines[k](u1, u2, u3))).take(3).collect();
        assert_eq!(which.len(), 1, "tube {t}: on lines {which:?}; boxes on none: {bad:?}");
        // and the boxes are narrow: the statement has content
        // (boxes are at most 11 times the spread of the zeros: the producer's widest margin)
        let worst = tube.iter().map(|(_, u2, u3)| (u2.hi - u2.lo).max(u3.hi - u3.lo)).fold(0.0f64, f64::max);
        assert!(worst < 3.0, "tube {t}: an enclosure {worst} wide");
    }
}

#[test]
fn every_om1_box_lies_on_one_of_the_three_exact_curves() {
    let cert: CuspTubesCertificate = serde_json::from_value(committed(1)).unwrap();
    let c = |v: f64| F64I::point(v);
    // r(s) = (s^2 - 15 s + 108) / (s + 12), enclosed over an interval s > 0
    let r = |s: F64I| s.mul(s).sub(c(15.0).mul(s)).add(c(108.0)).div_or_entire(s.add(c(12.0)));
    for (t, tube) in boxes(&cert, Om::One).iter().enumerate() {
        let curves: [&dyn Fn(F64I, F64I, F64I) -> bool; 3] = [
            &|u1, u2, u3| meets(u2, u1) && meets(u3, r(u1)),
            &|u1, u2, u3| meets(u3, u1) && meets(u2, r(u1)),
            // u2 = u3 and u1 (u2 + 12) = u2^2 - 15 u2 + 108
            &|u1, u2, u3| meets(u2, u3) && meets(u1, r(F64I::new(u2.lo.max(u3.lo), u2.hi.min(u3.hi).max(u2.lo.max(u3.lo))))),
        ];
        let which: Vec<usize> = (0..3).filter(|&k| tube.iter().all(|&(u1, u2, u3)| curves[k](u1, u2, u3))).collect();
        assert!(!which.is_empty(), "tube {t} ({} boxes) is on none of the three curves", tube.len());
    }
}

fn refused(v: &Value, what: &str) -> VerifyError {
    verify_value(v).err().unwrap_or_else(|| panic!("accepted: {what}"))
}

#[test]
fn tampered_tubes_are_refused() {
    let good = committed(2);
    // a box's u1-interval moved: the chain breaks (or its Krawczyk test fails)
    let mut v = good.clone();
    let hi = v["tubes"][0]["boxes"][3]["u1"][1].as_str().unwrap().parse::<Rational>().unwrap();
    v["tubes"][0]["boxes"][3]["u1"][1] = Value::String(rps3::solve::exact((hi.to_f64() + 0.5).round()));
    assert!(matches!(refused(&v, "u1 moved"), VerifyError::Invalid(_)));
    // a box dropped from the middle
    let mut v = good.clone();
    v["tubes"][0]["boxes"].as_array_mut().unwrap().remove(10);
    v["claim"]["tubes"][0]["boxes"] = Value::from(158);
    assert!(matches!(refused(&v, "box dropped"), VerifyError::Invalid(_)));
    // the claim's u1 range extended
    let mut v = good.clone();
    v["claim"]["tubes"][2]["u1"][0] = Value::String("9".into());
    assert!(matches!(refused(&v, "claim u1"), VerifyError::Invalid(_)));
    // a claimed u3 hull narrower than the boxes' enclosures
    let mut v = good.clone();
    v["claim"]["tubes"][0]["u3"][1] = Value::String("30".into());
    assert!(matches!(refused(&v, "claim u3"), VerifyError::Invalid(_)));
    // (another kernel column is not a tamper: on D = 0 the columns of adj(J) are proportional,
    // so the cusp systems of two columns share their zeros, and the boxes prove the same claim)
    let mut v = good.clone();
    v["tubes"][1]["kernel_column"] = Value::from(4);
    assert!(matches!(refused(&v, "kernel column 4"), VerifyError::Malformed(_)));
    // a centre outside its box
    let mut v = good.clone();
    let x0 = v["tubes"][0]["boxes"][0]["x"][0][1].as_str().unwrap().parse::<Rational>().unwrap();
    v["tubes"][0]["boxes"][0]["centre"][0] = Value::String(rps3::solve::exact(x0.to_f64() + 1.0));
    assert!(matches!(refused(&v, "centre outside"), VerifyError::Invalid(_)));
    // a link dropped, a number that is no f64, an unknown field, a false mode
    let mut v = good.clone();
    v["tubes"][0]["boxes"][5]["link"] = Value::Null;
    assert!(matches!(refused(&v, "link dropped"), VerifyError::Malformed(_)));
    let mut v = good.clone();
    v["tubes"][0]["boxes"][0]["x"][0][0] = Value::String("1/3".into());
    assert!(matches!(refused(&v, "not f64"), VerifyError::Malformed(_)));
    let mut v = good.clone();
    v["tubes"][0]["note"] = Value::String("trust me".into());
    assert!(matches!(refused(&v, "unknown field"), VerifyError::Malformed(_)));
    let mut v = good.clone();
    v["om"] = Value::from(1);
    assert!(verify_value(&v).is_err());
}

#[test]
fn the_producer_reproduces_the_tube_through_one_slice() {
    use rps3::cad::cusp_tubes::{cusp_tubes, starts};
    let s = starts(&Design::unit(), Om::Two, &[Rational::from(3)]).unwrap();
    assert!(!s.is_empty(), "no certified cusp on the slice rho1 = 3");
    // a narrow u1 window around rho1 = 3: short tubes, quick
    let cert = cusp_tubes(&Design::unit(), Om::Two, &s, &[8.5, 9.5, 1e-4, 36.0, 1e-4, 36.0]);
    let v = serde_json::to_value(&cert).unwrap();
    verify_value(&v).unwrap();
    assert!(cert.claim.tubes.iter().any(|t| iv(&t.u1).lo == 8.5 && iv(&t.u1).hi == 9.5), "{:?}", cert.claim);
    // the committed tubes through the same window agree with it: overlapping (u2, u3) hulls
    let committed: CuspTubesCertificate = serde_json::from_value(committed(2)).unwrap();
    for t in &cert.claim.tubes {
        assert!(committed.claim.tubes.iter().any(|c| meets(iv(&c.u2), iv(&t.u2)) && meets(iv(&c.u3), iv(&t.u3))), "{t:?}");
    }
}
