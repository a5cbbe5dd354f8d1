//! Reading user-given lengths (g, h, rho_i) exactly.
//!
//! Accepted (after trimming surrounding whitespace), always read *exactly* as a rational:
//! - an integer `3`, an optional leading `+`;
//! - a decimal `3.24`, `.5`, `5.` (at least one digit);
//! - a decimal or integer with a decimal exponent `1e-2`, `3.24E1` (|exponent| <= 1000);
//! - a fraction of two integers `81/25`.
//!
//! The value must be positive. Rejected: empty text, signs other than one leading `+`, `0`,
//! negative values, `nan`, `inf`, a zero denominator, anything else.

use rug::ops::Pow;
use rug::{Integer, Rational};

const MAX_EXPONENT: i64 = 1000;

fn digits_only(s: &str) -> bool {
    !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit())
}

/// Parses an unsigned decimal (mantissa and optional exponent) exactly.
fn parse_unsigned_decimal(s: &str) -> Option<Rational> {
    let (mant, exp) = match s.find(['e', 'E']) {
        Some(i) => (&s[..i], Some(&s[i + 1..])),
        None => (s, None),
    };
    let (int_part, frac_part) = match mant.find('.') {
        Some(i) => (&mant[..i], &mant[i + 1..]),
        None => (mant, ""),
    };
    if int_part.is_empty() && frac_part.is_empty() {
        return None;
    }
    if !(int_part.is_empty() || digits_only(int_part)) || !(frac_part.is_empty() || digits_only(frac_part)) {
        return None;
    }
    let mut e10: i64 = -(frac_part.len() as i64);
    if let Some(e) = exp {
        let (sign, body) = match e.strip_prefix('-') {
            Some(b) => (-1i64, b),
            None => (1i64, e.strip_prefix('+').unwrap_or(e)),
        };
        if !digits_only(body) || body.len() > 6 {
            return None;
        }
        let v: i64 = body.parse().ok()?;
        if v > MAX_EXPONENT {
            return None;
        }
        e10 += sign * v;
    }
    let digits = format!("{int_part}{frac_part}");
    let n = Integer::from_str_radix(&digits, 10).ok()?;
    let p = Integer::from(10u32).pow(e10.unsigned_abs() as u32);
    Some(if e10 >= 0 { Rational::from(n * p) } else { Rational::from((n, p)) })
}

/// A positive rational from text (see the module doc for the accepted syntax).
///
/// # Examples
///
/// ```
/// use rps3::robot::parse_positive_rational;
/// use rug::Rational;
///
/// assert_eq!(parse_positive_rational("3.24").unwrap(), Rational::from((81, 25)));
/// assert_eq!(parse_positive_rational("81/25").unwrap(), Rational::from((81, 25)));
/// assert_eq!(parse_positive_rational("1e-2").unwrap(), Rational::from((1, 100)));
/// for bad in ["0", "-1", "nan", "inf", "3,24", ""] {
///     assert!(parse_positive_rational(bad).is_err(), "{bad}");
/// }
/// ```
pub fn parse_positive_rational(text: &str) -> Result<Rational, String> {
    let s = text.trim();
    let body = s.strip_prefix('+').unwrap_or(s);
    let value = if let Some((num, den)) = body.split_once('/') {
        if !digits_only(num) || !digits_only(den) {
            None
        } else {
            let n = Integer::from_str_radix(num, 10).ok();
            let d = Integer::from_str_radix(den, 10).ok();
            match (n, d) {
                (Some(n), Some(d)) if d != 0 => Some(Rational::from((n, d))),
                (Some(_), Some(_)) => return Err(format!("'{s}': zero denominator")),
                _ => None,
            }
        }
    } else {
        parse_unsigned_decimal(body)
    };
    match value {
        None if body.starts_with('-') && parse_positive_rational(&body[1..]).is_ok() => {
            Err(format!("'{s}' must be positive"))
        }
        None => Err(format!(
            "'{s}' is not a positive number (use e.g. 3, 3.24, 81/25 or 1e-2)"
        )),
        Some(v) if v <= 0 => Err(format!("'{s}' must be positive")),
        Some(v) => Ok(v),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> Rational {
        Rational::from((n, d))
    }

    #[test]
    fn accepts_exact_forms() {
        assert_eq!(parse_positive_rational("3.24").unwrap(), q(81, 25));
        assert_eq!(parse_positive_rational("81/25").unwrap(), q(81, 25));
        assert_eq!(parse_positive_rational("3").unwrap(), q(3, 1));
        assert_eq!(parse_positive_rational("1e-2").unwrap(), q(1, 100));
        assert_eq!(parse_positive_rational("3.24E1").unwrap(), q(162, 5));
        assert_eq!(parse_positive_rational(" +0.5 ").unwrap(), q(1, 2));
        assert_eq!(parse_positive_rational(".5").unwrap(), q(1, 2));
        assert_eq!(parse_positive_rational("5.").unwrap(), q(5, 1));
        assert_eq!(parse_positive_rational("6/4").unwrap(), q(3, 2));
        assert_eq!(parse_positive_rational("2e+3").unwrap(), q(2000, 1));
    }

    #[test]
    fn rejects_bad_input() {
        for s in [
            "nan", "NaN", "inf", "-inf", "infinity", "-1", "0", "0.0", "0/5", "", "  ", "abc", "1/0", "1e", "e5",
            ".", "1..2", "1.2.3", "--1", "+-1", "1/-2", "-1/2", "1e99999999", "1e1001", "3,24", "0x10", "1/2/3",
            "1 2",
        ] {
            assert!(parse_positive_rational(s).is_err(), "accepted {s:?}");
        }
    }
}
