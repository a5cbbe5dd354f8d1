//! Criterion bench of point location in the committed 3D decompositions (`certs/cad3_om*.json*`):
//! one exact location (sector by comparison, column and cell by two exact root counts) of a
//! random rational joint position, with the certificate prepared once (`Locator3`). Run with
//! `cargo bench --bench locate3`; the target is 50 us per point.
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use rps3::cad::locate::Locator3;
use rps3::cert::cad3::Cad3Certificate;
use rug::Rational;

fn points(n: usize) -> Vec<[Rational; 3]> {
    let mut s = 0x10ca7e_u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s
    };
    (0..n)
        .map(|_| {
            let r1 = Rational::from(((101 + next() % 398) as i64, 100));
            let r2 = Rational::from(((2 + next() % 597) as i64, 100));
            let r3 = Rational::from(((2 + next() % 597) as i64, 100));
            [r1, r2, r3]
        })
        .collect()
}

fn locate(c: &mut Criterion) {
    for (name, file) in [("OM2", "cad3_om2.json"), ("OM1", "cad3_om1.json.gz")] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("certs").join(file);
        let v = rps3::verify::input::read_certificate(&path).expect("committed certificate");
        let cert: Cad3Certificate = serde_json::from_value(v).expect("typed");
        let loc = Locator3::new(&cert).expect("locator");
        let pts = points(64);
        let mut i = 0;
        c.bench_function(&format!("locate3 {name} (one random point, prepared certificate)"), |b| {
            b.iter(|| {
                i = (i + 1) % pts.len();
                black_box(loc.locate(black_box(&pts[i])).map(|l| l.proof.len()))
            })
        });
        c.bench_function(&format!("locate3 {name} quiet (no proof text, as batch uses it)"), |b| {
            b.iter(|| {
                i = (i + 1) % pts.len();
                black_box(loc.locate_quiet(black_box(&pts[i])).map(|l| l.proof.len()))
            })
        });
    }
}

criterion_group!(benches, locate);
criterion_main!(benches);
