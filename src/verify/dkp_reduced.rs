//! Independent verification of reduced DKP certificates (schemas `rps3/dkp/4` and `/5`, see
//! `crate::cert::dkp_reduced` and docs/certificates.md).
//!
//! The checker derives the reduction itself, exactly, from the geometry (`crate::robot` and the
//! polynomial normal form `algebra::reduce_square`): it reduces F1, F3 and the leg sum modulo
//! v^2 = 1 - u^2 - w^2 and z^2 = ((a + 2b) - T) / 3 for the roles the certificate names, checks the
//! shape G1 - a = alpha z u v + R1(w^2, u^2), G3 = w (beta z u + v M(w^2, u^2)) with alpha, beta
//! nonzero, builds C1 and C3 with its own big-rational arithmetic (num-rational), and re-runs every
//! leaf and Krawczyk test in exact rational interval arithmetic. Nothing from `crate::solve` is
//! used. Why the count is 4 per solution box: docs/certificates.md ("schema 4").

use super::exact::{from_rug, parse_q, QI};
use super::VerifyError;
use crate::cert::dkp_reduced::{ReducedDkpCertificate, TreeTokens, DKP_SCHEMA_V4, DKP_SCHEMA_V5};
use crate::poly::MPoly;
use crate::robot::{algebra, dkp_system, parse_positive_rational, Design, Om};
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::collections::BTreeMap;

fn malformed(m: impl Into<String>) -> VerifyError {
    VerifyError::Malformed(m.into())
}
fn invalid(m: impl Into<String>) -> VerifyError {
    VerifyError::Invalid(m.into())
}

/// A polynomial in (W, U) with exact coefficients.
#[derive(Clone, Debug, Default, PartialEq)]
struct Bi(BTreeMap<(u32, u32), BigRational>);

impl Bi {
    fn c(x: BigRational) -> Bi {
        let mut m = BTreeMap::new();
        if !x.is_zero() {
            m.insert((0, 0), x);
        }
        Bi(m)
    }
    fn mono(i: u32, j: u32, x: BigRational) -> Bi {
        let mut m = BTreeMap::new();
        m.insert((i, j), x);
        Bi(m)
    }
    fn add(&self, o: &Bi) -> Bi {
        let mut m = self.0.clone();
        for (k, v) in &o.0 {
            let e = m.entry(*k).or_insert_with(BigRational::zero);
            *e += v;
            if e.is_zero() {
                m.remove(k);
            }
        }
        Bi(m)
    }
    fn scale(&self, k: &BigRational) -> Bi {
        Bi(self.0.iter().filter(|_| !k.is_zero()).map(|(e, v)| (*e, v * k)).collect())
    }
    fn sub(&self, o: &Bi) -> Bi {
        self.add(&o.scale(&-BigRational::one()))
    }
    fn mul(&self, o: &Bi) -> Bi {
        let mut r = Bi::default();
        for ((i, j), a) in &self.0 {
            for ((k, l), b) in &o.0 {
                r = r.add(&Bi::mono(i + k, j + l, a * b));
            }
        }
        r
    }
    fn deriv(&self, var: usize) -> Bi {
        let mut r = Bi::default();
        for ((i, j), a) in &self.0 {
            let k = if var == 0 { *i } else { *j };
            if k > 0 {
                let (i2, j2) = if var == 0 { (i - 1, *j) } else { (*i, j - 1) };
                r = r.add(&Bi::mono(i2, j2, a * BigRational::from_integer(k.into())));
            }
        }
        r
    }
    /// Exact natural interval extension over a box (W, U).
    fn eval(&self, b: &[QI; 2]) -> QI {
        let mut acc = QI::point(BigRational::zero());
        for ((i, j), a) in &self.0 {
            acc = acc.add(&b[0].powi(*i).mul(&b[1].powi(*j)).scale(a));
        }
        acc
    }
}

/// The reduced instance rebuilt from the geometry.
struct Reduced {
    c1: Bi,
    c3: Bi,
    grads: [[Bi; 2]; 2],
    /// (d/dW d/dW, d/dW d/dU, d/dU d/dU) of each equation.
    hess: [[Bi; 3]; 2],
    zsq: Bi,
    r1: Bi,
    m: Bi,
    alpha_sq: BigRational,
    beta_sq: BigRational,
    two_beta_over_alpha: BigRational,
    c2: BigRational,
    alpha: BigRational,
    beta: BigRational,
    /// rho2 = rho3: the 2D equations are (L, K), and C1(0, U) on the line W = 0 is searched too.
    c_zero: bool,
    line: Bi,
    line_d: Bi,
}

fn unknown_index(om: Om, name: &str) -> Option<usize> {
    om.unknowns().iter().position(|n| *n == name).filter(|&i| i > 0)
}

fn build(design: &Design, om: Om, rho: &[rug::Rational; 3], roles: [usize; 3]) -> Result<Reduced, VerifyError> {
    let [u, v, w] = roles;
    let sys = dkp_system(design, om);
    let n = 4;
    let mut unit_rest = MPoly::one(n);
    for k in [u, w] {
        let mut e = vec![0u32; n];
        e[k] = 2;
        unit_rest.add_term(e, rug::Rational::from(-1));
    }
    let mut z2 = MPoly::zero(n);
    z2.add_term(vec![2, 0, 0, 0], rug::Rational::from(3));
    let sum = algebra::sub(&algebra::add(&sys.f[0], &algebra::scale(&sys.f[1], &rug::Rational::from(2))), &z2);
    let t = algebra::reduce_square(&sum, v, &unit_rest);
    let sq = |r: &rug::Rational| rug::Rational::from(r * r);
    let a = sq(&rho[0]);
    let b = rug::Rational::from(sq(&rho[1]) + sq(&rho[2])) / 2u32;
    let d = rug::Rational::from(sq(&rho[1]) - sq(&rho[2]));
    let ab2 = rug::Rational::from(&a + rug::Rational::from(&b * 2u32));
    // z^2 -> (ab2 - T) / 3
    let zimg = algebra::scale(&algebra::sub(&MPoly::constant(n, ab2.clone()), &t), &rug::Rational::from((1, 3)));
    let reduce = |p: &MPoly| algebra::reduce_square(&algebra::reduce_square(p, v, &unit_rest), 0, &zimg);
    let g1 = algebra::sub(&reduce(&sys.f[0]), &MPoly::constant(n, a.clone()));
    let g3 = reduce(&sys.f[2]);
    let shape = |m: &str| invalid(format!("the reduced form does not hold for roles u, v, w = {}: {m}", roles.map(|i| om.unknowns()[i]).join(", ")));
    // T in u^2 only
    let mut zsq = Bi::c(from_rug(&ab2) / BigRational::from_integer(3.into()));
    for (e, c) in t.terms() {
        if (0..n).any(|k| k != u && e[k] != 0) || e[u] % 2 != 0 {
            return Err(shape("the leg sum involves more than u^2"));
        }
        zsq = zsq.sub(&Bi::mono(0, e[u] / 2, from_rug(c) / BigRational::from_integer(3.into())));
    }
    let mut alpha = BigRational::zero();
    let mut r1 = Bi::default();
    for (e, c) in g1.terms() {
        if e[0] == 1 && e[u] == 1 && e[v] == 1 && e[w] == 0 {
            alpha = from_rug(c);
        } else if e[0] == 0 && e[v] == 0 && e[u] % 2 == 0 && e[w] % 2 == 0 {
            r1 = r1.add(&Bi::mono(e[w] / 2, e[u] / 2, from_rug(c)));
        } else {
            return Err(shape("G1 has a term outside alpha z u v + R1(w^2, u^2)"));
        }
    }
    let mut beta = BigRational::zero();
    let mut m = Bi::default();
    for (e, c) in g3.terms() {
        if e[0] == 1 && e[u] == 1 && e[w] == 1 && e[v] == 0 {
            beta = from_rug(c);
        } else if e[0] == 0 && e[v] == 1 && e[u] % 2 == 0 && e[w] % 2 == 1 {
            m = m.add(&Bi::mono((e[w] - 1) / 2, e[u] / 2, from_rug(c)));
        } else {
            return Err(shape("G3 has a term outside w (beta z u + v M(w^2, u^2))"));
        }
    }
    if alpha.is_zero() || beta.is_zero() {
        return Err(shape("alpha or beta is zero"));
    }
    let d = from_rug(&d);
    let c_zero = d.is_zero();
    let c2 = &d * &d / BigRational::from_integer(12.into());
    let one = BigRational::one();
    let vv = Bi::c(one.clone()).sub(&Bi::mono(1, 0, one.clone())).sub(&Bi::mono(0, 1, one.clone()));
    let pq = Bi::mono(0, 1, one.clone()).mul(&zsq);
    let alpha_sq = &alpha * &alpha;
    let beta_sq = &beta * &beta;
    let two_beta_over_alpha = BigRational::from_integer(2.into()) * &beta / &alpha;
    let c1 = pq.mul(&vv).scale(&alpha_sq).sub(&r1.mul(&r1));
    let k3 = pq.scale(&beta_sq).sub(&r1.mul(&m).scale(&two_beta_over_alpha)).add(&vv.mul(&m).mul(&m));
    let c3 = Bi::mono(1, 0, one).mul(&k3).sub(&Bi::c(c2.clone()));
    let line = Bi(c1.0.iter().filter(|((i, _), _)| *i == 0).map(|(k, v)| (*k, v.clone())).collect());
    let line_d = line.deriv(1);
    // c = 0: L = beta R1 - alpha V M, K = beta^2 U Zsq - V M^2 in place of (C1, C3)
    let (c1, c3) = if c_zero { (r1.scale(&beta).sub(&vv.mul(&m).scale(&alpha)), pq.scale(&beta_sq).sub(&vv.mul(&m).mul(&m))) } else { (c1, c3) };
    let grads = [[c1.deriv(0), c1.deriv(1)], [c3.deriv(0), c3.deriv(1)]];
    let hess = [0, 1].map(|k| [grads[k][0].deriv(0), grads[k][0].deriv(1), grads[k][1].deriv(1)]);
    Ok(Reduced { c1, c3, grads, hess, zsq, r1, m, alpha_sq, beta_sq, two_beta_over_alpha, c2, alpha, beta, c_zero, line, line_d })
}

impl Reduced {
    fn eq(&self, k: usize) -> &Bi {
        if k == 0 { &self.c1 } else { &self.c3 }
    }
    fn v(b: &[QI; 2]) -> QI {
        QI::point(BigRational::one()).sub(&b[0]).sub(&b[1])
    }
    /// The structured form (the same formula as the producer's, in exact arithmetic).
    fn structured(&self, b: &[QI; 2], k: usize) -> QI {
        let v = Self::v(b);
        let pq = b[1].mul(&self.zsq.eval(b));
        let r1 = self.r1.eval(b);
        if self.c_zero {
            let m = self.m.eval(b);
            return if k == 0 { r1.scale(&self.beta).sub(&v.mul(&m).scale(&self.alpha)) } else { pq.scale(&self.beta_sq).sub(&v.mul(&m.powi(2))) };
        }
        if k == 0 {
            return pq.mul(&v).scale(&self.alpha_sq).sub(&r1.powi(2));
        }
        let m = self.m.eval(b);
        let k3 = pq.scale(&self.beta_sq).sub(&r1.mul(&m).scale(&self.two_beta_over_alpha)).add(&v.mul(&m.powi(2)));
        b[0].mul(&k3).sub(&QI::point(self.c2.clone()))
    }
    fn at(&self, k: usize, m: &[BigRational; 2]) -> QI {
        self.eq(k).eval(&[QI::point(m[0].clone()), QI::point(m[1].clone())])
    }
    fn centred(&self, b: &[QI; 2], k: usize, m: &[BigRational; 2]) -> QI {
        let mut acc = self.at(k, m);
        for d in 0..2 {
            acc = acc.add(&self.grads[k][d].eval(b).mul(&b[d].sub(&QI::point(m[d].clone()))));
        }
        acc
    }
    /// Taylor form C(m) + grad C(m) . d + (H00 d0^2 + 2 H01 d0 d1 + H11 d1^2) / 2, d = X - m,
    /// H over X (Taylor's theorem on the segment from m, inside the convex box).
    fn taylor(&self, b: &[QI; 2], k: usize, m: &[BigRational; 2]) -> QI {
        let mq = [QI::point(m[0].clone()), QI::point(m[1].clone())];
        let d0 = b[0].sub(&mq[0]);
        let d1 = b[1].sub(&mq[1]);
        let h: Vec<QI> = self.hess[k].iter().map(|p| p.eval(b)).collect();
        let two = BigRational::from_integer(2.into());
        let half = BigRational::new(1.into(), 2.into());
        let quad = h[0].mul(&d0.powi(2)).add(&h[1].mul(&d0.mul(&d1)).scale(&two)).add(&h[2].mul(&d1.powi(2))).scale(&half);
        let g0 = self.grads[k][0].eval(&mq);
        let g1 = self.grads[k][1].eval(&mq);
        self.at(k, m).add(&g0.mul(&d0)).add(&g1.mul(&d1)).add(&quad)
    }
    /// K(X) = m - Y f(m) + (I - Y J(X)) (X - m), in the producer's order of operations.
    fn krawczyk(&self, b: &[QI; 2], m: &[BigRational; 2], y: &[[BigRational; 2]; 2]) -> [QI; 2] {
        let fm = [self.at(0, m), self.at(1, m)];
        let j: [[QI; 2]; 2] = std::array::from_fn(|i| std::array::from_fn(|k| self.grads[i][k].eval(b)));
        let dx: [QI; 2] = std::array::from_fn(|d| b[d].sub(&QI::point(m[d].clone())));
        std::array::from_fn(|i| {
            let mut k = QI::point(m[i].clone());
            for r in 0..2 {
                k = k.sub(&fm[r].scale(&y[i][r]));
            }
            for c in 0..2 {
                let mut e = QI::point(if i == c { BigRational::one() } else { BigRational::zero() });
                for r in 0..2 {
                    e = e.sub(&j[r][c].scale(&y[i][r]));
                }
                k = k.add(&e.mul(&dx[c]));
            }
            k
        })
    }
    fn in_open_region(&self, b: &[QI; 2]) -> bool {
        b[0].lo.is_positive() && b[1].lo.is_positive() && Self::v(b).lo.is_positive() && self.zsq.eval(b).lo.is_positive()
    }
}

impl Reduced {
    fn line_structured(&self, u: &QI) -> QI {
        let b = [QI::point(BigRational::zero()), u.clone()];
        let pq = u.mul(&self.zsq.eval(&b));
        pq.scale(&self.alpha_sq).mul(&QI::point(BigRational::one()).sub(u)).sub(&self.r1.eval(&b).powi(2))
    }
    fn line_at(&self, p: &Bi, u: &QI) -> QI {
        p.eval(&[QI::point(BigRational::zero()), u.clone()])
    }
    fn line_krawczyk(&self, u: &QI, m: &BigRational, y: &BigRational) -> QI {
        let mq = QI::point(m.clone());
        let fm = self.line_at(&self.line, &mq);
        let d = self.line_at(&self.line_d, u);
        mq.sub(&fm.scale(y)).add(&QI::point(BigRational::one()).sub(&d.scale(y)).mul(&u.sub(&mq)))
    }
}

/// Checks the tree of the line W = 0 and its root intervals (c = 0); returns the number of roots.
fn verify_line(red: &Reduced, tree: &[&str], sols: &[crate::cert::LineSolution], short: bool) -> Result<usize, VerifyError> {
    let mut ivs: Vec<QI> = Vec::new();
    for (j, s) in sols.iter().enumerate() {
        let u = parse_pair(&s.interval, "line root interval")?;
        let m = parse_q(&s.center).map_err(malformed)?;
        let y = parse_q(&s.precond).map_err(malformed)?;
        if !(u.lo <= m && m <= u.hi) {
            return Err(invalid(format!("line root {j}: the Krawczyk center is not in the interval")));
        }
        let zsq = red.line_at(&red.zsq, &u);
        if !(u.lo.is_positive() && u.hi < BigRational::one() && zsq.lo.is_positive()) {
            return Err(invalid(format!("line root {j}: the interval is not inside 0 < U < 1, Zsq > 0")));
        }
        if !red.line_krawczyk(&u, &m, &y).interior_of(&u) {
            return Err(invalid(format!("line root {j}: the Krawczyk test fails")));
        }
        if ivs.iter().any(|o| o.lo < u.hi && u.lo < o.hi) {
            return Err(invalid(format!("line root {j} overlaps another")));
        }
        ivs.push(u);
    }
    let mut stack = vec![QI::new(BigRational::zero(), BigRational::one())];
    let mut p = 0usize;
    while let Some(u) = stack.pop() {
        let tok = *tree.get(p).ok_or_else(|| invalid("the line tree ends before [0, 1] is covered"))?;
        p += 1;
        let ok = if tok == "s" || tok.starts_with("s:") {
            let at = match tok.strip_prefix("s:") {
                Some(at) => parse_q(at).map_err(malformed)?,
                None if short => u.midpoint(),
                None => return Err(malformed("schema 4 writes the line split points")),
            };
            if !(u.lo < at && at < u.hi) {
                return Err(invalid(format!("line split point {at} outside the interval")));
            }
            stack.push(QI::new(at.clone(), u.hi.clone()));
            stack.push(QI::new(u.lo.clone(), at));
            continue;
        } else if tok == "z" {
            red.line_at(&red.zsq, &u).hi.is_negative()
        } else if tok == "t" {
            !red.line_structured(&u).contains_zero()
        } else if tok == "e" {
            !red.line_at(&red.line, &u).contains_zero()
        } else if tok == "c" || tok.starts_with("c:") {
            let m = match tok.strip_prefix("c:") {
                Some(m) => parse_q(m).map_err(malformed)?,
                None if short => u.midpoint(),
                None => return Err(malformed("schema 4 writes the line centers")),
            };
            if !(u.lo <= m && m <= u.hi) {
                return Err(invalid(format!("line leaf {p}: the center is not in the interval")));
            }
            let mq = QI::point(m);
            !red.line_at(&red.line, &mq).add(&red.line_at(&red.line_d, &u).mul(&u.sub(&mq))).contains_zero()
        } else if let Some(body) = tok.strip_prefix("n:") {
            let mut v = parse_list_of(body, if short { &[2, 1] } else { &[2] }, p)?;
            if v.len() == 1 {
                v.insert(0, u.midpoint());
            }
            if !(u.lo <= v[0] && v[0] <= u.hi) {
                return Err(invalid(format!("line leaf {p}: the center is not in the interval")));
            }
            let k = red.line_krawczyk(&u, &v[0], &v[1]);
            k.hi < u.lo || u.hi < k.lo
        } else if let Some(j) = tok.strip_prefix('l') {
            let j: usize = j.parse().map_err(|_| malformed(format!("bad line token {tok:?}")))?;
            let s = ivs.get(j).ok_or_else(|| malformed(format!("no line root {j}")))?;
            u.subset_of(s)
        } else {
            return Err(malformed(format!("bad line token {tok:?}")));
        };
        if !ok {
            return Err(invalid(format!("line leaf {p}: the test {tok} does not hold on its interval")));
        }
    }
    if p != tree.len() {
        return Err(invalid("the line tree has tokens left after [0, 1] is covered"));
    }
    Ok(ivs.len())
}

fn parse_pair(p: &[String; 2], what: &str) -> Result<QI, VerifyError> {
    let lo = parse_q(&p[0]).map_err(malformed)?;
    let hi = parse_q(&p[1]).map_err(malformed)?;
    if lo >= hi {
        return Err(invalid(format!("{what}: empty or degenerate interval [{}, {}]", p[0], p[1])));
    }
    Ok(QI::new(lo, hi))
}

/// `<d>` or `<d>:<body>`: the body is optional only in schema 5 (the box's midpoint).
fn split_point<'a>(rest: &'a str, short: bool, tok: &str) -> Result<(&'a str, Option<&'a str>), VerifyError> {
    match rest.split_once(':') {
        Some((d, body)) => Ok((d, Some(body))),
        None if short => Ok((rest, None)),
        None => Err(malformed(format!("bad token {tok:?}"))),
    }
}

/// A comma-separated list with one of the lengths `ns`.
fn parse_list_of(body: &str, ns: &[usize], pos: usize) -> Result<Vec<BigRational>, VerifyError> {
    let v: Vec<BigRational> = body.split(',').map(|t| parse_q(t).map_err(malformed)).collect::<Result<_, _>>()?;
    if !ns.contains(&v.len()) {
        let want = ns.iter().map(|n| n.to_string()).collect::<Vec<_>>().join(" or ");
        return Err(malformed(format!("leaf {pos}: expected {want} numbers")));
    }
    Ok(v)
}

fn parse_list(body: &str, n: usize, pos: usize) -> Result<Vec<BigRational>, VerifyError> {
    parse_list_of(body, &[n], pos)
}

/// The forms with a center m (centred, Taylor, Krawczyk) bound f over X only when m lies in X
/// (the mean value and Taylor theorems run along the segment from m).
fn center_inside(b: &[QI; 2], m: &[BigRational], p: usize) -> Result<(), VerifyError> {
    if (0..2).all(|d| b[d].lo <= m[d] && m[d] <= b[d].hi) {
        Ok(())
    } else {
        Err(invalid(format!("leaf {p}: the center is not in the box")))
    }
}

fn interiors_meet(a: &[QI; 2], b: &[QI; 2]) -> bool {
    (0..2).all(|d| a[d].lo < b[d].hi && b[d].lo < a[d].hi)
}

/// Checks a reduced DKP certificate (JSON value).
pub fn verify(v: &serde_json::Value) -> Result<String, VerifyError> {
    let cert: ReducedDkpCertificate =
        serde_json::from_value(v.clone()).map_err(|e| malformed(format!("not a reduced DKP certificate: {e}")))?;
    verify_certificate(&cert)
}

/// Checks a parsed reduced DKP certificate.
pub fn verify_certificate(cert: &ReducedDkpCertificate) -> Result<String, VerifyError> {
    // schema 4: the tree as an array of full tokens; schema 5: one string, and a point equal to
    // its box's exact midpoint may be left out
    let short = match (cert.schema.as_str(), &cert.tree) {
        (DKP_SCHEMA_V4, TreeTokens::List(_)) => false,
        (DKP_SCHEMA_V5, TreeTokens::Joined(_)) => true,
        (DKP_SCHEMA_V4 | DKP_SCHEMA_V5, _) => return Err(malformed(format!("schema {}: the tree is not written as that schema writes it (4: an array of tokens, 5: one string)", cert.schema))),
        _ => return Err(malformed(format!("schema {:?} is neither {DKP_SCHEMA_V4:?} nor {DKP_SCHEMA_V5:?}", cert.schema))),
    };
    if let Some(lt) = &cert.line_tree {
        if short != matches!(lt, TreeTokens::Joined(_)) {
            return Err(malformed(format!("schema {}: the line tree is not written as that schema writes it", cert.schema)));
        }
    }
    let pos = |s: &str, what: &str| parse_positive_rational(s).map_err(|e| malformed(format!("{what}: {e}")));
    let design = Design::new(pos(&cert.g, "g")?, pos(&cert.h, "h")?).map_err(malformed)?;
    let rho: [rug::Rational; 3] = [pos(&cert.rho[0], "rho1")?, pos(&cert.rho[1], "rho2")?, pos(&cert.rho[2], "rho3")?];
    let om = Om::from_number(cert.om).ok_or_else(|| malformed(format!("unknown operation mode {}", cert.om)))?;
    if cert.unknowns.iter().map(String::as_str).ne(om.unknowns().iter().copied()) {
        return Err(invalid(format!("unknowns {:?} are not those of OM{}", cert.unknowns, cert.om)));
    }
    let mut roles = [0usize; 3];
    for (k, name) in cert.roles.iter().enumerate() {
        roles[k] = unknown_index(om, name).ok_or_else(|| invalid(format!("role {name:?} is not a quaternion unknown of OM{}", cert.om)))?;
    }
    if roles[0] == roles[1] || roles[0] == roles[2] || roles[1] == roles[2] {
        return Err(invalid("the roles u, v, w must be three different unknowns"));
    }
    let red = build(&design, om, &rho, roles)?;

    // 1. The domain: every real solution has W = w^2 and U = u^2 in [0, 1].
    let dom = [parse_pair(&cert.domain[0], "domain")?, parse_pair(&cert.domain[1], "domain")?];
    for d in &dom {
        if d.lo.is_positive() || d.hi < BigRational::one() {
            return Err(invalid("the domain does not contain [0, 1]^2"));
        }
    }

    // 2. Solution boxes: Krawczyk in the open region, pairwise disjoint.
    let mut sols: Vec<[QI; 2]> = Vec::new();
    for (j, s) in cert.solutions.iter().enumerate() {
        let b = [parse_pair(&s.bx[0], "solution box")?, parse_pair(&s.bx[1], "solution box")?];
        let m = [parse_q(&s.center[0]).map_err(malformed)?, parse_q(&s.center[1]).map_err(malformed)?];
        if !(0..2).all(|d| b[d].lo <= m[d] && m[d] <= b[d].hi) {
            return Err(invalid(format!("solution {j}: the Krawczyk center is not in the box")));
        }
        let y: [[BigRational; 2]; 2] = [
            [parse_q(&s.precond[0][0]).map_err(malformed)?, parse_q(&s.precond[0][1]).map_err(malformed)?],
            [parse_q(&s.precond[1][0]).map_err(malformed)?, parse_q(&s.precond[1][1]).map_err(malformed)?],
        ];
        if !red.in_open_region(&b) {
            return Err(invalid(format!("solution {j}: the box is not inside the open region W, U, 1 - U - W, Zsq > 0")));
        }
        let k = red.krawczyk(&b, &m, &y);
        if !(0..2).all(|d| k[d].interior_of(&b[d])) {
            return Err(invalid(format!("solution {j}: the Krawczyk test fails")));
        }
        if let Some(i) = sols.iter().position(|o| interiors_meet(o, &b)) {
            return Err(invalid(format!("solution boxes {i} and {j} overlap")));
        }
        sols.push(b);
    }

    // 3. The tree tiles the domain; every leaf is outside the region, excluded, or covered.
    let tree = cert.tree.tokens();
    let mut stack: Vec<[QI; 2]> = vec![dom];
    let mut p = 0usize;
    let mut leaves = 0usize;
    while let Some(b) = stack.pop() {
        let tok = *tree.get(p).ok_or_else(|| invalid("the tree ends before the domain is covered"))?;
        p += 1;
        let (tag, rest) = tok.split_at(tok.char_indices().nth(1).map(|(i, _)| i).unwrap_or(tok.len()));
        let eq_of = |r: &str| match r {
            "0" => Ok(0usize),
            "1" => Ok(1usize),
            _ => Err(malformed(format!("leaf {p}: bad equation in {tok:?}"))),
        };
        let ok = match tag {
            "s" => {
                let (d, at) = split_point(rest, short, tok)?;
                let d: usize = match d {
                    "0" => 0,
                    "1" => 1,
                    _ => return Err(malformed(format!("split on unknown {d}"))),
                };
                let at = match at {
                    Some(at) => parse_q(at).map_err(malformed)?,
                    None => b[d].midpoint(),
                };
                if !(b[d].lo < at && at < b[d].hi) {
                    return Err(invalid(format!("split point {at} outside the box")));
                }
                let (mut lo, mut hi) = (b.clone(), b.clone());
                lo[d] = QI::new(b[d].lo.clone(), at.clone());
                hi[d] = QI::new(at, b[d].hi.clone());
                stack.push(hi);
                stack.push(lo);
                continue;
            }
            "v" if rest.is_empty() => Reduced::v(&b).hi.is_negative(),
            "z" if rest.is_empty() => red.zsq.eval(&b).hi.is_negative(),
            "e" => !red.eq(eq_of(rest)?).eval(&b).contains_zero(),
            "t" => !red.structured(&b, eq_of(rest)?).contains_zero(),
            "c" | "h" => {
                let (k, body) = split_point(rest, short, tok)?;
                let m = match body {
                    Some(body) => parse_list(body, 2, p)?,
                    None => vec![b[0].midpoint(), b[1].midpoint()],
                };
                center_inside(&b, &m, p)?;
                let m = [m[0].clone(), m[1].clone()];
                let form = if tag == "c" { red.centred(&b, eq_of(k)?, &m) } else { red.taylor(&b, eq_of(k)?, &m) };
                !form.contains_zero()
            }
            "n" => {
                let body = rest.strip_prefix(':').ok_or_else(|| malformed(format!("bad token {tok:?}")))?;
                let mut v = parse_list_of(body, &[6, 4], p)?;
                if v.len() == 4 {
                    if !short {
                        return Err(malformed(format!("leaf {p}: schema 4 writes the Krawczyk center")));
                    }
                    v.splice(0..0, [b[0].midpoint(), b[1].midpoint()]);
                }
                center_inside(&b, &v[..2], p)?;
                let k = red.krawczyk(&b, &[v[0].clone(), v[1].clone()], &[[v[2].clone(), v[3].clone()], [v[4].clone(), v[5].clone()]]);
                (0..2).any(|d| k[d].hi < b[d].lo || b[d].hi < k[d].lo)
            }
            "l" => {
                let j: usize = rest.parse().map_err(|_| malformed(format!("bad token {tok:?}")))?;
                let s = sols.get(j).ok_or_else(|| malformed(format!("no solution box {j}")))?;
                (0..2).all(|d| b[d].subset_of(&s[d]))
            }
            _ => return Err(malformed(format!("bad tree token {tok:?}"))),
        };
        if !ok {
            return Err(invalid(format!("leaf {p}: the test {tok} does not hold on its box")));
        }
        leaves += 1;
    }
    if p != tree.len() {
        return Err(invalid("the tree has tokens left after the domain is covered"));
    }

    // 4. c = 0: the line W = 0 (its roots carry 4 real solutions each, the boxes 8).
    let n = sols.len();
    let real = match (red.c_zero, &cert.line_tree, &cert.line_solutions) {
        (false, None, None) => 4 * n,
        (true, Some(t), Some(l)) => 8 * n + 4 * verify_line(&red, &t.tokens(), l, short)?,
        (false, _, _) => return Err(invalid("rho2 != rho3: a line tree does not belong in this certificate")),
        (true, _, _) => return Err(invalid("rho2 = rho3 (c = 0): the certificate needs the line W = 0 (line_tree, line_solutions)")),
    };
    // 5. The claim.
    if cert.claim.real_solutions != real || cert.claim.poses.checked_mul(2) != Some(real) {
        return Err(invalid(format!(
            "the claim ({} real solutions, {} poses) is not what the boxes prove ({} real solutions, {} poses)",
            cert.claim.real_solutions,
            cert.claim.poses,
            real,
            real / 2
        )));
    }
    Ok(format!(
        "DKP OM{} at rho = ({}, {}, {}): exactly {} real solutions = {} poses (reduced form, {} leaves checked)",
        cert.om, cert.rho[0], cert.rho[1], cert.rho[2], real, real / 2, leaves
    ))
}
