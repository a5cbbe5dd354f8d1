//! Parser and printer of `MPoly`: exact constants, error positions, round trips, serde, and the
//! OM1 polynomials of the reference model.

use proptest::prelude::*;
use rps3::poly::{parse_poly, MPoly, NamedPoly, ParseError};
use rug::Rational;

const XYZ: [&str; 3] = ["x", "y", "z"];
const OM1: [&str; 4] = ["z", "q2", "q3", "q4"];

fn p(s: &str) -> MPoly {
    parse_poly(s, &XYZ).unwrap()
}
fn q(n: i64, d: i64) -> Rational {
    Rational::from((n, d))
}
fn err(s: &str) -> ParseError {
    parse_poly(s, &XYZ).unwrap_err()
}

#[test]
fn constants_are_exact() {
    assert_eq!(p("3.24").as_constant(), Some(q(81, 25)));
    assert_eq!(p("0.1").as_constant(), Some(q(1, 10)));
    assert_eq!(p("1/2").as_constant(), Some(q(1, 2)));
    assert_eq!(p("-6/4").as_constant(), Some(q(-3, 2)));
    assert_eq!(p("1.5e-3").as_constant(), Some(q(3, 2000)));
    assert_eq!(p("2E3").as_constant(), Some(q(2000, 1)));
    assert_eq!(p("1/3 + 1/6").as_constant(), Some(q(1, 2)));
    assert_eq!(p("2/3/4").as_constant(), Some(q(1, 6)));
    assert_eq!(p("007").as_constant(), Some(q(7, 1)));
    let big = "123456789012345678901234567890";
    assert_eq!(p(big).as_constant(), Some(Rational::from(rug::Integer::from_str_radix(big, 10).unwrap())));
}

#[test]
fn syntax_variants() {
    assert_eq!(p("x**2"), p("x^2"));
    assert_eq!(p("x ** 2 * y"), p("y*x^2"));
    assert_eq!(p("-x^2"), p("-(x^2)"));
    assert_eq!(p("(-x)^2"), p("x^2"));
    assert_eq!(p("--x"), p("x"));
    assert_eq!(p("+x - -y"), p("x + y"));
    assert_eq!(p("2*(x + y)/4"), p("1/2*x + 1/2*y"));
    assert_eq!(p("(x + 1)^2 - (x - 1)^2"), p("4*x"));
    assert_eq!(p(" \t x\n*\ny "), p("x*y"));
    assert_eq!(p("x/1/2"), p("1/2*x"));
    assert_eq!(p("x/(1 + 1)"), p("1/2*x"));
    assert_eq!(p("x^0"), MPoly::one(3));
    assert_eq!(p("0*x"), MPoly::zero(3));
    // Names are whole identifiers: q2 is not q followed by 2.
    let names = ["q", "q2", "x_1"];
    assert_eq!(parse_poly("q2*q", &names).unwrap(), MPoly::var(3, 0) * MPoly::var(3, 1));
    assert_eq!(parse_poly("x_1", &names).unwrap(), MPoly::var(3, 2));
}

#[test]
fn errors_carry_positions() {
    let cases: [(&str, usize, &str); 19] = [
        ("(x + 1)^1001", 8, "exponent above 1000"),
        ("x^2000000000", 2, "degree above"),
        ("x^1000000000 * (x^1000000000)", 15, "degree above"),
        ("x + w", 4, "unknown variable 'w'"),
        ("3*", 2, "end of input"),
        ("x^-1", 2, "non-negative integer"),
        ("x/y", 2, "non-constant"),
        ("x/(y - y + 0)", 2, "division by zero"),
        ("", 0, "empty"),
        ("1..2", 2, "digit after the decimal point"),
        ("x y", 2, "unexpected 'y'"),
        ("(x + 1", 6, "expected ')'"),
        ("x + 1)", 5, "unexpected ')'"),
        ("x^2^3", 3, "chained"),
        ("2x", 1, "after a number"),
        ("x^1.5", 2, "non-negative integer"),
        ("x^", 2, "non-negative integer"),
        ("x + * y", 4, "expected a number"),
        ("x^99999999999", 2, "too large"),
    ];
    for (text, pos, needle) in cases {
        let e = parse_poly(text, &XYZ).unwrap_err();
        assert_eq!(e.pos, pos, "position for {text:?}: {e}");
        assert!(e.msg.contains(needle), "message for {text:?}: {e}");
    }
    assert_eq!(err("   ").msg, "empty input");
    // Within the limits:
    assert_eq!(p("(x + 1)^1000").num_terms(), 1001);
    assert_eq!(p("x^1000000000 * x^70000000").degree(), Some(1_070_000_000));
    // Deep nesting is an error, not a stack overflow.
    let deep = "(".repeat(100_000) + "x" + &")".repeat(100_000);
    assert!(err(&deep).msg.contains("nested too deeply"));
    let negs = "-".repeat(100_000) + "x";
    assert!(err(&negs).msg.contains("nested too deeply"));
    // Non-ASCII input is reported, not a panic.
    assert_eq!(err("x + é").pos, 4);
}

#[test]
fn printer_format() {
    let names = ["q2", "z"];
    let f = parse_poly("-1/2 + 3*z*q2^2", &names).unwrap();
    assert_eq!(f.to_string_with(&names), "3*q2^2*z - 1/2");
    let g = parse_poly("-q4*q2", &OM1).unwrap();
    assert_eq!(g.to_string_with(&OM1), "-q2*q4");
    assert_eq!(MPoly::zero(4).to_string_with(&OM1), "0");
    assert_eq!(p("-7/3").to_string_with(&XYZ), "-7/3");
    assert_eq!(p("y - x + x^2*z^3 - 2/5*x").to_string_with(&XYZ), "x^2*z^3 - 7/5*x + y");
    assert_eq!(MPoly::one(0).to_string_with(&[]), "1");
}

#[test]
fn om1_f1_at_a_rational_point() {
    // F1 of OM1 from the reference model (explicit '*' added).
    let f1 = parse_poly(
        "9*q2^4 - 6*q2^2*q3^2 + 4*q2^2*q4^2 - 12*q2^2 + 4*q2*q4*z + q3^4 + 4*q3^2 + z^2 + 4",
        &OM1,
    )
    .unwrap();
    assert_eq!(f1.num_terms(), 9);
    assert_eq!(f1.degree(), Some(4));
    // At z = 1, q2 = 1/2, q3 = 1/3, q4 = 2, term by term:
    // 9/16 - 1/6 + 4 - 3 + 4 + 1/81 + 4/9 + 1 + 4 = 10 + (729 - 216 + 16 + 576)/1296 = 14065/1296.
    let point = [q(1, 1), q(1, 2), q(1, 3), q(2, 1)];
    assert_eq!(f1.eval(&point), q(14065, 1296));
    // The same point with decimals: q2 = 0.5.
    let f1_at = f1.eval_var(1, &p("0.5").as_constant().unwrap());
    assert_eq!(f1_at.eval(&point), q(14065, 1296));

    // The model's identity: modulo N, F1 + 2 F2 = 3 z^2 + 3 q4^4 + 9 (N is monic in q2).
    let f2 = parse_poly(
        "12*q2^2*q3^2 + q2^2*q4^2 - 2*q2*q4*z + 4*q3^4 + 3*q3^2*q4^2 - 8*q3^2 + z^2 + 4",
        &OM1,
    )
    .unwrap();
    let n = parse_poly("q2^2 + q3^2 + q4^2 - 1", &OM1).unwrap();
    let lhs = (&f1 + &f2.scale(&q(2, 1))).rem_monic(&n, 1);
    assert_eq!(lhs, parse_poly("3*z^2 + 3*q4^4 + 9", &OM1).unwrap());
}

#[test]
fn named_poly_serde_round_trip() {
    let f = parse_poly("3*z*q2^2 - 1/2*q4 + 81/25", &OM1).unwrap();
    let named = NamedPoly::from_mpoly(&f, &OM1);
    assert_eq!(named.vars, vec!["z", "q2", "q3", "q4"]);
    let json = serde_json::to_string(&named).unwrap();
    assert_eq!(json, r#"{"vars":["z","q2","q3","q4"],"poly":"3*z*q2^2 - 1/2*q4 + 81/25"}"#);
    let back: NamedPoly = serde_json::from_str(&json).unwrap();
    assert_eq!(back.to_mpoly().unwrap(), f);
    let bad: NamedPoly = serde_json::from_str(r#"{"vars":["x"],"poly":"x + y"}"#).unwrap();
    assert_eq!(bad.to_mpoly().unwrap_err().pos, 4);
}

fn arb_poly(nvars: usize) -> impl Strategy<Value = MPoly> {
    prop::collection::vec((prop::collection::vec(0u32..5, nvars), -1000i64..=1000, 1i64..=60), 0..8)
        .prop_map(move |ts| MPoly::from_terms(nvars, ts.into_iter().map(|(e, n, d)| (e, Rational::from((n, d))))))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn print_parse_round_trip(f in arb_poly(4)) {
        let text = f.to_string_with(&OM1);
        let back = parse_poly(&text, &OM1);
        prop_assert_eq!(back.as_ref().ok(), Some(&f), "text {}", text);
        // The printer is canonical: printing again gives the same text.
        prop_assert_eq!(back.unwrap().to_string_with(&OM1), text);
    }

    #[test]
    fn parser_never_panics(s in "[xyz0-9+*/^(). -]{0,24}") {
        let _ = parse_poly(&s, &XYZ);
    }
}

#[test]
fn om1_jacobian_determinant_matches_the_model() {
    // model.md: det of the 4x4 Jacobian of (F1, F2, F3, N) in (z, q2, q3, q4) has integer
    // coefficients, degree 9 and 34 terms (OM1).
    let sys = [
        "9*q2^4 - 6*q2^2*q3^2 + 4*q2^2*q4^2 - 12*q2^2 + 4*q2*q4*z + q3^4 + 4*q3^2 + z^2 + 4",
        "12*q2^2*q3^2 + q2^2*q4^2 - 2*q2*q4*z + 4*q3^4 + 3*q3^2*q4^2 - 8*q3^2 + z^2 + 4",
        "-8*q2*q3^3 - 2*q2*q3*q4^2 + 8*q2*q3 + 2*q3*q4*z",
        "q2^2 + q3^2 + q4^2 - 1",
    ];
    let f: Vec<MPoly> = sys.iter().map(|s| parse_poly(s, &OM1).unwrap()).collect();
    let jac: Vec<Vec<MPoly>> = f.iter().map(|fi| (0..4).map(|v| fi.derivative(v)).collect()).collect();
    let d = rps3::poly::det(&jac);
    assert_eq!(d, rps3::poly::matrix::det_cofactor(&jac));
    assert!(d.has_integer_coeffs());
    assert_eq!(d.degree(), Some(9));
    assert_eq!(d.num_terms(), 34);
    // Every F and N is even in q, so the z column of the Jacobian is even and the three q
    // columns are odd in q: D(z, -q) = (-1)^3 D(z, q).
    let pt = [q(3, 2), q(1, 3), q(-2, 5), q(5, 7)];
    let neg = [q(3, 2), q(-1, 3), q(2, 5), q(-5, 7)];
    assert_eq!(d.eval(&neg), -d.eval(&pt));
}
