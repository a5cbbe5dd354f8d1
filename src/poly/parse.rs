//! Text syntax for polynomials: `3*q2^2*z - 1/2`, `**` accepted for `^`, parentheses, unary minus,
//! integer and decimal constants read exactly. The printer (`MPoly::to_string_with`) writes what
//! the parser reads.
//!
//! Grammar (whitespace allowed between tokens; no implicit multiplication):
//! ```text
//! expr    := term (('+' | '-') term)*
//! term    := unary (('*' | '/') unary)*          division only by a nonzero constant
//! unary   := ('+' | '-') unary | power
//! power   := atom (('^' | '**') uint)?           -x^2 is -(x^2); x^2^3 is rejected
//!                                                (uint <= 1000 for a sum; degrees <= 2^30)
//! atom    := number | name | '(' expr ')'
//! number  := digits ('.' digits)? (('e' | 'E') ('+' | '-')? digits)?    read exactly
//! ```

use super::MPoly;
use rug::{Integer, Rational};
use serde::{Deserialize, Serialize};

/// A parse error with the byte position where it was found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ParseError {
    pub pos: usize,
    pub msg: String,
}

impl std::fmt::Display for ParseError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "at position {}: {}", self.pos, self.msg)
    }
}
impl std::error::Error for ParseError {}

/// Nesting depth of parentheses and unary signs accepted (keeps hostile input off the stack).
const MAX_DEPTH: usize = 256;
/// Largest degree in one variable accepted (exponents are u32; this leaves room for products).
const MAX_DEGREE: u32 = 1 << 30;
/// Largest power of a polynomial with several terms accepted (`(x + 1)^1000`): keeps a short
/// text from asking for an enormous expansion.
const MAX_POWER_OF_SUM: u32 = 1000;
/// Largest number of terms an expansion may be asked to produce (a bound computed before
/// expanding, so that a short text cannot ask for an enormous polynomial; found by fuzzing).
const MAX_EXPANSION_TERMS: f64 = 100_000.0;
/// Largest decimal exponent accepted in a number (`1e1000`).
const MAX_DECIMAL_EXPONENT: u32 = 1000;
/// Largest size (terms times coefficient bits, bounded before expanding) of a product or power:
/// a term count alone lets `(u1 + 1e1000)^1000` (125 bytes) ask for 1001 coefficients of 3.3
/// million bits each (found by an adversarial certificate; 2^26 bits is 8 MB of coefficients).
const MAX_EXPANSION_BITS: f64 = (1u64 << 26) as f64;

/// The largest coefficient size of `p` in bits (numerator plus denominator).
fn max_coeff_bits(p: &MPoly) -> f64 {
    p.terms().map(|(_, c)| (c.numer().significant_bits() + c.denom().significant_bits()) as f64).fold(0.0, f64::max)
}

/// An upper bound on the number of terms of base^k: the smaller of the dense-box bound
/// prod_i (k deg_i + 1) and the multinomial bound C(t + k - 1, k) for t terms.
fn expansion_bound(base: &MPoly, k: u32) -> f64 {
    let t = base.num_terms() as f64;
    if t <= 1.0 || k <= 1 {
        return t;
    }
    let mut dense = 1.0f64;
    for i in 0..base.nvars() {
        dense *= (k as f64) * base.degree_in(i).unwrap_or(0) as f64 + 1.0;
    }
    let mut multinomial = 1.0f64;
    for i in 1..(base.num_terms() as u64) {
        multinomial *= (k as f64 + i as f64) / i as f64;
        if multinomial > 1e300 {
            break;
        }
    }
    dense.min(multinomial)
}

/// Parses `text` as a polynomial in the variables `names` (in that order).
///
/// # Examples
///
/// Numbers are read exactly, and the printer writes what the parser reads:
///
/// ```
/// use rps3::poly::parse_poly;
/// use rug::Rational;
///
/// let names = ["z", "q2"];
/// let p = parse_poly("3*q2^2*z - 1/2 + (z - q2)^2", &names).unwrap();
/// // At z = 1, q2 = 1/3: 1/3 - 1/2 + 4/9 = 5/18, exactly.
/// assert_eq!(p.eval(&[Rational::from(1), Rational::from((1, 3))]), Rational::from((5, 18)));
/// assert_eq!(parse_poly(&p.to_string_with(&names), &names).unwrap(), p);
/// // 0.1 is the rational 1/10, not the nearest binary64 number.
/// let tenth = parse_poly("0.1", &names).unwrap();
/// assert_eq!(tenth.as_constant(), Some(Rational::from((1, 10))));
/// // Errors carry the byte position; unknown names are errors, not new variables.
/// assert_eq!(parse_poly("z + * q2", &names).unwrap_err().pos, 4);
/// assert!(parse_poly("z + w", &names).is_err());
/// ```
pub fn parse_poly(text: &str, names: &[&str]) -> Result<MPoly, ParseError> {
    let mut p = Parser { s: text.as_bytes(), pos: 0, names, depth: 0 };
    p.skip_ws();
    if p.pos == p.s.len() {
        return Err(p.err(p.pos, "empty input"));
    }
    let v = p.expr()?;
    p.skip_ws();
    if p.pos < p.s.len() {
        return Err(p.err(p.pos, &format!("unexpected {}", p.describe(p.pos))));
    }
    Ok(v)
}

struct Parser<'a> {
    s: &'a [u8],
    pos: usize,
    names: &'a [&'a str],
    depth: usize,
}

impl Parser<'_> {
    fn nvars(&self) -> usize {
        self.names.len()
    }
    fn err(&self, pos: usize, msg: &str) -> ParseError {
        ParseError { pos, msg: msg.to_string() }
    }
    fn describe(&self, pos: usize) -> String {
        match std::str::from_utf8(&self.s[pos..]).ok().and_then(|t| t.chars().next()) {
            Some(c) => format!("'{c}'"),
            None if pos >= self.s.len() => "end of input".to_string(),
            None => "non-UTF-8 byte".to_string(),
        }
    }
    fn skip_ws(&mut self) {
        while self.pos < self.s.len() && self.s[self.pos].is_ascii_whitespace() {
            self.pos += 1;
        }
    }
    fn peek(&self) -> Option<u8> {
        self.s.get(self.pos).copied()
    }
    fn enter(&mut self) -> Result<(), ParseError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(self.err(self.pos, "expression nested too deeply"));
        }
        Ok(())
    }

    fn expr(&mut self) -> Result<MPoly, ParseError> {
        let mut acc = self.term()?;
        loop {
            self.skip_ws();
            match self.peek() {
                Some(b'+') => {
                    self.pos += 1;
                    acc += self.term()?;
                }
                Some(b'-') => {
                    self.pos += 1;
                    acc -= self.term()?;
                }
                _ => return Ok(acc),
            }
        }
    }

    /// After a '*': true when it is the first half of `**`.
    fn at_double_star(&self) -> bool {
        self.s.get(self.pos) == Some(&b'*') && self.s.get(self.pos + 1) == Some(&b'*')
    }

    fn term(&mut self) -> Result<MPoly, ParseError> {
        let mut acc = self.unary()?;
        loop {
            self.skip_ws();
            match self.peek() {
                Some(b'*') if !self.at_double_star() => {
                    self.pos += 1;
                    self.skip_ws();
                    let start = self.pos;
                    let rhs = self.unary()?;
                    for i in 0..self.nvars() {
                        let d = acc.degree_in(i).unwrap_or(0) as u64 + rhs.degree_in(i).unwrap_or(0) as u64;
                        if d > MAX_DEGREE as u64 {
                            return Err(self.err(start, &format!("degree above {MAX_DEGREE}")));
                        }
                    }
                    if (acc.num_terms() as f64) * (rhs.num_terms() as f64) > 10.0 * MAX_EXPANSION_TERMS {
                        return Err(self.err(start, "expansion too large (product of more than 1000000 term pairs)"));
                    }
                    let (ta, tb) = (acc.num_terms() as f64, rhs.num_terms() as f64);
                    let bits = max_coeff_bits(&acc) + max_coeff_bits(&rhs) + ta.min(tb).max(1.0).log2() + 1.0;
                    if ta * tb * bits > MAX_EXPANSION_BITS {
                        return Err(self.err(start, "expansion too large (more than 2^26 bits of coefficients)"));
                    }
                    acc = &acc * &rhs;
                }
                Some(b'/') => {
                    self.pos += 1;
                    self.skip_ws();
                    let start = self.pos;
                    let rhs = self.unary()?;
                    match rhs.as_constant() {
                        None => return Err(self.err(start, "division by a non-constant polynomial")),
                        Some(c) if c == 0 => return Err(self.err(start, "division by zero")),
                        Some(c) => acc = acc * &c.recip(),
                    }
                }
                _ => return Ok(acc),
            }
        }
    }

    fn unary(&mut self) -> Result<MPoly, ParseError> {
        self.skip_ws();
        match self.peek() {
            Some(b'-') => {
                self.pos += 1;
                self.enter()?;
                let v = -self.unary()?;
                self.depth -= 1;
                Ok(v)
            }
            Some(b'+') => {
                self.pos += 1;
                self.enter()?;
                let v = self.unary()?;
                self.depth -= 1;
                Ok(v)
            }
            _ => self.power(),
        }
    }

    /// Consumes `^` or `**` if present.
    fn power_operator(&mut self) -> bool {
        self.skip_ws();
        if self.peek() == Some(b'^') {
            self.pos += 1;
            true
        } else if self.at_double_star() {
            self.pos += 2;
            true
        } else {
            false
        }
    }

    fn power(&mut self) -> Result<MPoly, ParseError> {
        let base = self.atom()?;
        if !self.power_operator() {
            return Ok(base);
        }
        self.skip_ws();
        let start = self.pos;
        while self.peek().is_some_and(|b| b.is_ascii_digit()) {
            self.pos += 1;
        }
        if start == self.pos {
            return Err(self.err(start, "exponent must be a non-negative integer"));
        }
        // Digits only, so the slice is ASCII.
        let digits = std::str::from_utf8(&self.s[start..self.pos]).unwrap_or("");
        let k: u32 = digits.parse().map_err(|_| self.err(start, "exponent too large"))?;
        if matches!(self.peek(), Some(b'.') | Some(b'e') | Some(b'E')) {
            return Err(self.err(start, "exponent must be a non-negative integer"));
        }
        let save = self.pos;
        if self.power_operator() {
            return Err(self.err(save, "chained exponents are ambiguous: use parentheses"));
        }
        if base.num_terms() > 1 && k > MAX_POWER_OF_SUM {
            return Err(self.err(start, &format!("exponent above {MAX_POWER_OF_SUM} for a sum")));
        }
        for i in 0..self.nvars() {
            if base.degree_in(i).unwrap_or(0) as u64 * k as u64 > MAX_DEGREE as u64 {
                return Err(self.err(start, &format!("degree above {MAX_DEGREE}")));
            }
        }
        let terms = expansion_bound(&base, k);
        if terms > MAX_EXPANSION_TERMS {
            return Err(self.err(start, "expansion too large (more than 100000 terms)"));
        }
        // Each coefficient of base^k is at most t^k max|c|^k (and its denominator divides the
        // k-th power of the lcm of the denominators).
        // (A single term c m: c^k alone, whose size is k times that of c, nothing for c = +-1.)
        let bits = if base.num_terms() <= 1 {
            k as f64 * (max_coeff_bits(&base) - 2.0).max(0.0)
        } else {
            k as f64 * (max_coeff_bits(&base) + (base.num_terms() as f64).log2() + 1.0)
        };
        if terms.max(1.0) * bits > MAX_EXPANSION_BITS {
            return Err(self.err(start, "expansion too large (more than 2^26 bits of coefficients)"));
        }
        Ok(base.pow(k))
    }

    fn atom(&mut self) -> Result<MPoly, ParseError> {
        self.skip_ws();
        let start = self.pos;
        match self.peek() {
            None => Err(self.err(start, "unexpected end of input: expected a number, a variable or '('")),
            Some(b'(') => {
                self.pos += 1;
                self.enter()?;
                let v = self.expr()?;
                self.depth -= 1;
                self.skip_ws();
                if self.peek() != Some(b')') {
                    return Err(self.err(self.pos, &format!("expected ')' but found {}", self.describe(self.pos))));
                }
                self.pos += 1;
                Ok(v)
            }
            Some(b) if b.is_ascii_digit() || b == b'.' => {
                let c = self.number()?;
                Ok(MPoly::constant(self.nvars(), c))
            }
            Some(b) if b.is_ascii_alphabetic() || b == b'_' => {
                while self.peek().is_some_and(|b| b.is_ascii_alphanumeric() || b == b'_') {
                    self.pos += 1;
                }
                let name = std::str::from_utf8(&self.s[start..self.pos]).unwrap_or("");
                match self.names.iter().position(|n| *n == name) {
                    Some(i) => Ok(MPoly::var(self.nvars(), i)),
                    None => Err(self.err(
                        start,
                        &format!("unknown variable '{name}' (known: {})", self.names.join(", ")),
                    )),
                }
            }
            Some(_) => Err(self.err(
                start,
                &format!("expected a number, a variable or '(' but found {}", self.describe(start)),
            )),
        }
    }

    fn digits(&mut self) -> &str {
        let start = self.pos;
        while self.peek().is_some_and(|b| b.is_ascii_digit()) {
            self.pos += 1;
        }
        std::str::from_utf8(&self.s[start..self.pos]).unwrap_or("")
    }

    /// An unsigned decimal number, exactly: `12`, `3.24` = 81/25, `1.5e-3`.
    fn number(&mut self) -> Result<Rational, ParseError> {
        let start = self.pos;
        let int_part = self.digits().to_string();
        if int_part.is_empty() {
            return Err(self.err(start, "a number must start with a digit"));
        }
        let mut frac = String::new();
        if self.peek() == Some(b'.') {
            self.pos += 1;
            frac = self.digits().to_string();
            if frac.is_empty() {
                return Err(self.err(self.pos, "expected a digit after the decimal point"));
            }
        }
        let mut e10: i64 = -(frac.len() as i64);
        if matches!(self.peek(), Some(b'e') | Some(b'E')) {
            let epos = self.pos;
            self.pos += 1;
            let negative = match self.peek() {
                Some(b'-') => {
                    self.pos += 1;
                    true
                }
                Some(b'+') => {
                    self.pos += 1;
                    false
                }
                _ => false,
            };
            let dpos = self.pos;
            let d = self.digits().to_string();
            if d.is_empty() {
                return Err(self.err(epos, "expected digits in the decimal exponent"));
            }
            let v: u32 = d
                .parse()
                .ok()
                .filter(|&v| v <= MAX_DECIMAL_EXPONENT)
                .ok_or_else(|| self.err(dpos, "decimal exponent too large"))?;
            e10 += if negative { -(v as i64) } else { v as i64 };
        }
        if self.peek().is_some_and(|b| b == b'.' || b.is_ascii_alphanumeric() || b == b'_') {
            return Err(self.err(self.pos, &format!("unexpected {} after a number", self.describe(self.pos))));
        }
        let mantissa = Integer::from_str_radix(&format!("{int_part}{frac}"), 10)
            .map_err(|_| self.err(start, "invalid number"))?;
        let p = Integer::from(Integer::u_pow_u(10, e10.unsigned_abs() as u32));
        Ok(if e10 >= 0 { Rational::from(mantissa * p) } else { Rational::from((mantissa, p)) })
    }
}

/// The printer behind `MPoly::to_string_with`: terms from the largest monomial down (lex order
/// of exponent vectors, variable 0 most significant), `c*x^k*y`, ` + ` and ` - ` between terms,
/// `0` for the zero polynomial.
pub(super) fn format_poly(p: &MPoly, names: &[&str]) -> String {
    assert_eq!(names.len(), p.nvars(), "to_string_with: one name per variable");
    if p.is_zero() {
        return "0".to_string();
    }
    let mut out = String::new();
    for (idx, (e, c)) in p.terms.iter().rev().enumerate() {
        let negative = *c < 0;
        if idx == 0 {
            if negative {
                out.push('-');
            }
        } else {
            out.push_str(if negative { " - " } else { " + " });
        }
        let abs = Rational::from(c.abs_ref());
        let mut factors: Vec<String> = Vec::new();
        for (i, &k) in e.iter().enumerate() {
            match k {
                0 => {}
                1 => factors.push(names[i].to_string()),
                _ => factors.push(format!("{}^{}", names[i], k)),
            }
        }
        if factors.is_empty() {
            out.push_str(&abs.to_string());
        } else {
            if abs != 1 {
                out.push_str(&abs.to_string());
                out.push('*');
            }
            out.push_str(&factors.join("*"));
        }
    }
    out
}

/// A polynomial with the names of its variables, as stored in JSON files and certificates:
/// `{"vars": ["z", "q2"], "poly": "3*q2^2*z - 1/2"}`.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct NamedPoly {
    pub vars: Vec<String>,
    pub poly: String,
}

impl NamedPoly {
    /// Prints `p` with the given names (one per variable).
    pub fn from_mpoly(p: &MPoly, vars: &[&str]) -> NamedPoly {
        NamedPoly { vars: vars.iter().map(|s| s.to_string()).collect(), poly: p.to_string_with(vars) }
    }
    /// Parses the text back (in as many variables as `vars` has).
    pub fn to_mpoly(&self) -> Result<MPoly, ParseError> {
        let names: Vec<&str> = self.vars.iter().map(|s| s.as_str()).collect();
        parse_poly(&self.poly, &names)
    }
}

/// The methods of [`MPoly`] for printing live here, beside their algorithms, so that
/// `mpoly.rs` (the type) does not import the modules built on it.
impl MPoly {
    /// Prints with the given variable names in the parser's syntax.
    pub fn to_string_with(&self, names: &[&str]) -> String {
        format_poly(self, names)
    }
}
