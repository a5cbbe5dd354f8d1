//! Certificates hold every f64 of the search as its exact rational value; this is the fast
//! formatter they are written with.

use rug::Rational;

/// The exact rational value of an f64, as a string "p" or "p/q" in lowest terms.
/// A hand-written fast path for the dyadic values of moderate exponent that fill certificates
/// (formatting through rug took half of a solve); rug for the rest.
pub fn exact(x: f64) -> String {
    let mut s = String::new();
    exact_into(&mut s, x);
    s
}

/// Appends the decimal digits of `v`.
pub(crate) fn push_u128(out: &mut String, v: u128) {
    // u128 division is a library call per digit: most values fit in 64 bits
    if let Ok(v) = u64::try_from(v) {
        return push_u64(out, v);
    }
    push_u128_slow(out, v)
}

/// Appends the decimal digits of `v`.
fn push_u64(out: &mut String, mut v: u64) {
    let mut buf = [0u8; 20];
    let mut i = buf.len();
    loop {
        i -= 1;
        buf[i] = b'0' + (v % 10) as u8;
        v /= 10;
        if v == 0 {
            break;
        }
    }
    out.extend(buf[i..].iter().map(|&d| d as char));
}

/// Above 64 bits: the high part, then the low 19 digits zero-padded (10^19 < 2^64).
fn push_u128_slow(out: &mut String, v: u128) {
    const TEN19: u128 = 10_000_000_000_000_000_000;
    let (hi, lo) = (v / TEN19, (v % TEN19) as u64);
    push_u128(out, hi);
    let start = out.len();
    push_u64(out, lo);
    let pad = 19 - (out.len() - start);
    out.insert_str(start, &"0".repeat(pad));
}

/// Appends `exact(x)` to `out`.
pub fn exact_into(out: &mut String, x: f64) {
    if x == 0.0 {
        out.push('0');
        return;
    }
    if x.is_finite() {
        let bits = x.abs().to_bits();
        let exp = ((bits >> 52) & 0x7ff) as i32;
        if exp != 0 {
            let mut m: u64 = (bits & ((1u64 << 52) - 1)) | (1u64 << 52);
            let mut e = exp - 1075; // x = m * 2^e
            let tz = m.trailing_zeros().min(if e < 0 { (-e) as u32 } else { 0 });
            m >>= tz;
            e += tz as i32;
            if (0..=60).contains(&e) || (-127..0).contains(&e) {
                if x < 0.0 {
                    out.push('-');
                }
                if e >= 0 {
                    push_u128(out, (m as u128) << e);
                } else {
                    push_u128(out, m as u128);
                    out.push('/');
                    push_u128(out, 1u128 << (-e));
                }
                return;
            }
        }
    }
    out.push_str(&Rational::from_f64(x).map(|r| r.to_string()).unwrap_or_else(|| "nan".into()));
}


#[cfg(test)]
mod tests {
    use super::exact;
    use rug::Rational as Q;
    #[test]
    fn exact_formatting_agrees_with_rug() {
        let xs = [1.0, -1.0, 0.5, -0.375, 3.011376889728769, 1e-30, 5e-324, 1e300, 17.0 / 4.0, -0.055115910282295344, 2f64.powi(60), 2f64.powi(61), 3.0 * 2f64.powi(-100), -2f64.powi(-126), 2f64.powi(60) * 11.0, 0.1 * 2f64.powi(-70)];
        for &x in &xs {
            let r: Q = exact(x).parse().unwrap();
            assert_eq!(r, Q::from_f64(x).unwrap(), "{x}");
            assert_eq!(exact(x), Q::from_f64(x).unwrap().to_string(), "{x}");
        }
    }
}
