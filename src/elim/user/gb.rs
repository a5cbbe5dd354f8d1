//! A small Groebner-basis engine (Buchberger with the Gebauer-Moeller criteria, graded reverse
//! lexicographic order) over any field: F_p (u64 residues, for sampling the DV of a user system)
//! and Q (`rug::Rational`, for the exact membership proofs in `user_proof`).
//!
//! Why our own: `poly` has no Groebner bases, and the user's systems are small (at most 8
//! variables, degrees below 256), so a plain Buchberger is enough. Monomials are packed into one
//! u64 whose *integer order is the grevlex order* and whose addition is monomial multiplication:
//! bytes, from the top, hold the total degree d and the partial sums s_{n-1}, ..., s_1
//! (s_j = e_1 + ... + e_j). Grevlex compares d, then the smaller e_n is larger, i.e. the larger
//! s_{n-1} = d - e_n, and so on, so comparing (d, s_{n-1}, ..., s_1) lexicographically is grevlex,
//! and all these are linear in the exponents (no carry while each stays below 256).
//!
//! Nothing computed mod p here is trusted as a proof: the modular results feed a lift that is
//! then checked exactly (`user_proof`).

use crate::poly::modp::Zp;
use rug::Rational;

/// The operations the engine needs from a coefficient field.
pub trait Field {
    type E: Clone + PartialEq + std::fmt::Debug;
    fn zero(&self) -> Self::E;
    fn one(&self) -> Self::E;
    fn is_zero(&self, a: &Self::E) -> bool;
    fn add(&self, a: &Self::E, b: &Self::E) -> Self::E;
    fn sub(&self, a: &Self::E, b: &Self::E) -> Self::E;
    fn mul(&self, a: &Self::E, b: &Self::E) -> Self::E;
    /// Inverse of a nonzero element.
    fn inv(&self, a: &Self::E) -> Self::E;
}

/// F_p with u64 residues.
#[derive(Clone, Copy, Debug)]
pub struct Fp(pub Zp);

impl Field for Fp {
    type E = u64;
    fn zero(&self) -> u64 {
        0
    }
    fn one(&self) -> u64 {
        1
    }
    fn is_zero(&self, a: &u64) -> bool {
        *a == 0
    }
    fn add(&self, a: &u64, b: &u64) -> u64 {
        self.0.add(*a, *b)
    }
    fn sub(&self, a: &u64, b: &u64) -> u64 {
        self.0.sub(*a, *b)
    }
    fn mul(&self, a: &u64, b: &u64) -> u64 {
        self.0.mul(*a, *b)
    }
    fn inv(&self, a: &u64) -> u64 {
        self.0.inv(*a)
    }
}

/// Q with exact rationals.
#[derive(Clone, Copy, Debug)]
pub struct Qq;

impl Field for Qq {
    type E = Rational;
    fn zero(&self) -> Rational {
        Rational::new()
    }
    fn one(&self) -> Rational {
        Rational::from(1)
    }
    fn is_zero(&self, a: &Rational) -> bool {
        *a == 0
    }
    fn add(&self, a: &Rational, b: &Rational) -> Rational {
        Rational::from(a + b)
    }
    fn sub(&self, a: &Rational, b: &Rational) -> Rational {
        Rational::from(a - b)
    }
    fn mul(&self, a: &Rational, b: &Rational) -> Rational {
        Rational::from(a * b)
    }
    fn inv(&self, a: &Rational) -> Rational {
        a.clone().recip()
    }
}

/// The most variables a packed monomial holds.
pub const MAX_VARS: usize = 8;

/// Packing and unpacking of monomials in `n` variables (see the module doc).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Ring {
    pub n: usize,
}

impl Ring {
    pub fn new(n: usize) -> Result<Ring, String> {
        if n == 0 || n > MAX_VARS {
            return Err(format!("the Groebner engine handles 1 to {MAX_VARS} variables, not {n}"));
        }
        Ok(Ring { n })
    }
    /// `None` when the total degree exceeds 255.
    pub fn encode(&self, e: &[u32]) -> Option<u64> {
        let d: u32 = e.iter().sum();
        if d > 255 {
            return None;
        }
        let mut key = (d as u64) << 56;
        let mut s = 0u32;
        // s_j (j = 1..n-1) at byte 7 - (n - j)
        for j in 1..self.n {
            s += e[j - 1];
            key |= (s as u64) << (8 * (7 - (self.n - j)));
        }
        Some(key)
    }
    pub fn decode(&self, m: u64) -> [u32; MAX_VARS] {
        let mut e = [0u32; MAX_VARS];
        let d = (m >> 56) as u32;
        let mut prev = 0u32;
        for j in 1..self.n {
            let s = ((m >> (8 * (7 - (self.n - j)))) & 0xff) as u32;
            e[j - 1] = s - prev;
            prev = s;
        }
        e[self.n - 1] = d - prev;
        e
    }
    pub fn degree(&self, m: u64) -> u32 {
        (m >> 56) as u32
    }
    pub fn divides(&self, a: u64, b: u64) -> bool {
        if self.degree(a) > self.degree(b) {
            return false;
        }
        let (ea, eb) = (self.decode(a), self.decode(b));
        (0..self.n).all(|i| ea[i] <= eb[i])
    }
    pub fn lcm(&self, a: u64, b: u64) -> Option<u64> {
        let (ea, eb) = (self.decode(a), self.decode(b));
        let e: Vec<u32> = (0..self.n).map(|i| ea[i].max(eb[i])).collect();
        self.encode(&e)
    }
    pub fn coprime(&self, a: u64, b: u64) -> bool {
        let (ea, eb) = (self.decode(a), self.decode(b));
        (0..self.n).all(|i| ea[i] == 0 || eb[i] == 0)
    }
    /// b / a for a | b: the packed difference (the encoding is linear).
    pub fn quotient(&self, b: u64, a: u64) -> u64 {
        b - a
    }
    /// The variable x_i.
    pub fn var(&self, i: usize) -> u64 {
        let mut e = vec![0u32; self.n];
        e[i] = 1;
        self.encode(&e).unwrap_or(0)
    }
    /// Whether m is a pure power of x_i (or 1).
    pub fn is_pure_power_of(&self, m: u64, i: usize) -> bool {
        let e = self.decode(m);
        (0..self.n).all(|j| j == i || e[j] == 0)
    }
}

/// A polynomial: terms in strictly decreasing monomial order, no zero coefficients.
pub type Poly<E> = Vec<(u64, E)>;

fn check_degree(m: u64, a: u64) -> Result<u64, String> {
    // the top byte is the degree: an overflow would carry into nothing (top) or corrupt bytes
    let s = m.checked_add(a).ok_or("monomial degree above 255")?;
    if (s >> 56) < (m >> 56) || (s >> 56) > 255 {
        return Err("monomial degree above 255".into());
    }
    Ok(s)
}

/// p - c * mono * q (merging two sorted term lists).
fn sub_mul<F: Field>(fl: &F, p: &[(u64, F::E)], c: &F::E, mono: u64, q: &[(u64, F::E)]) -> Result<Poly<F::E>, String> {
    let mut out = Vec::with_capacity(p.len() + q.len());
    let (mut i, mut j) = (0, 0);
    while i < p.len() || j < q.len() {
        let qm = if j < q.len() { Some(check_degree(q[j].0, mono)?) } else { None };
        match (p.get(i), qm) {
            (Some((pm, pc)), Some(qm)) if *pm == qm => {
                let v = fl.sub(pc, &fl.mul(c, &q[j].1));
                if !fl.is_zero(&v) {
                    out.push((qm, v));
                }
                i += 1;
                j += 1;
            }
            (Some((pm, pc)), Some(qm)) if *pm > qm => {
                out.push((*pm, pc.clone()));
                i += 1;
            }
            (_, Some(qm)) => {
                let v = fl.sub(&fl.zero(), &fl.mul(c, &q[j].1));
                out.push((qm, v));
                j += 1;
            }
            (Some((pm, pc)), None) => {
                out.push((*pm, pc.clone()));
                i += 1;
            }
            (None, None) => break,
        }
    }
    Ok(out)
}

/// The monic multiple of p.
pub fn monic<F: Field>(fl: &F, p: &Poly<F::E>) -> Poly<F::E> {
    match p.first() {
        None => Vec::new(),
        Some((_, lc)) => {
            let inv = fl.inv(lc);
            p.iter().map(|(m, c)| (*m, fl.mul(c, &inv))).collect()
        }
    }
}

/// Builds a polynomial from unsorted terms (adds equal monomials).
pub fn from_terms<F: Field>(fl: &F, mut terms: Vec<(u64, F::E)>) -> Poly<F::E> {
    terms.sort_by_key(|t| std::cmp::Reverse(t.0));
    let mut out: Poly<F::E> = Vec::with_capacity(terms.len());
    for (m, c) in terms {
        match out.last_mut() {
            Some((lm, lc)) if *lm == m => *lc = fl.add(lc, &c),
            _ => out.push((m, c)),
        }
    }
    out.retain(|(_, c)| !fl.is_zero(c));
    out
}

/// Multiplies by a monomial.
pub fn mul_mono<F: Field>(p: &Poly<F::E>, mono: u64) -> Result<Poly<F::E>, String> {
    p.iter().map(|(m, c)| Ok((check_degree(*m, mono)?, c.clone()))).collect()
}

/// Product of two polynomials.
pub fn mul<F: Field>(fl: &F, a: &Poly<F::E>, b: &Poly<F::E>) -> Result<Poly<F::E>, String> {
    let mut terms = Vec::with_capacity(a.len() * b.len());
    for (ma, ca) in a {
        for (mb, cb) in b {
            terms.push((check_degree(*ma, *mb)?, fl.mul(ca, cb)));
        }
    }
    Ok(from_terms(fl, terms))
}

/// A limit on the work of one computation (number of S-polynomial reductions, and the size of
/// any intermediate polynomial): exceeding it is an error, never a wrong answer.
#[derive(Clone, Copy, Debug)]
pub struct Budget {
    pub max_pairs: usize,
    pub max_terms: usize,
    /// Wall-clock limit.
    pub deadline: Option<std::time::Instant>,
}

impl Default for Budget {
    fn default() -> Self {
        Budget { max_pairs: 20_000, max_terms: 200_000, deadline: None }
    }
}

impl Budget {
    pub fn with_seconds(secs: f64) -> Budget {
        Budget { deadline: Some(std::time::Instant::now() + std::time::Duration::from_secs_f64(secs)), ..Budget::default() }
    }
    fn check_time(&self) -> Result<(), String> {
        match self.deadline {
            Some(d) if std::time::Instant::now() > d => Err("time budget exceeded".into()),
            _ => Ok(()),
        }
    }
}

/// Full normal form of p modulo the polynomials `g` (monic, any set; a Groebner basis gives the
/// unique normal form).
pub fn normal_form<F: Field>(ring: &Ring, fl: &F, p: &Poly<F::E>, g: &[Poly<F::E>], budget: &Budget) -> Result<Poly<F::E>, String> {
    let mut rem: Poly<F::E> = Vec::new();
    let mut cur: Poly<F::E> = p.clone();
    let mut start = 0usize;
    let mut steps = 0usize;
    while start < cur.len() {
        let (m, c) = cur[start].clone();
        match g.iter().find(|gi| !gi.is_empty() && ring.divides(gi[0].0, m)) {
            Some(gi) => {
                let q = ring.quotient(m, gi[0].0);
                cur = sub_mul(fl, &cur[start..], &c, q, gi)?;
                start = 0;
                if cur.len() > budget.max_terms {
                    return Err(format!("normal form exceeds {} terms", budget.max_terms));
                }
                steps += 1;
                if steps.is_multiple_of(256) {
                    budget.check_time()?;
                }
            }
            None => {
                rem.push((m, c));
                start += 1;
            }
        }
    }
    Ok(rem)
}

struct Pair {
    i: usize,
    j: usize,
    lcm: u64,
}

/// The reduced Groebner basis (monic, sorted by leading monomial) of the ideal generated by
/// `gens`. `[1]` for the unit ideal.
pub fn groebner<F: Field>(ring: &Ring, fl: &F, gens: &[Poly<F::E>], budget: &Budget) -> Result<Vec<Poly<F::E>>, String> {
    budget.check_time()?;
    let mut store: Vec<Poly<F::E>> = Vec::new();
    let mut active: Vec<usize> = Vec::new();
    let mut pairs: Vec<Pair> = Vec::new();
    // inputs are re-normalised (sorted, no zero coefficients): a zero term would pass for "1"
    let mut inputs: Vec<Poly<F::E>> =
        gens.iter().map(|p| from_terms(fl, p.clone())).filter(|p| !p.is_empty()).map(|p| monic(fl, &p)).collect();
    inputs.sort_by(|a, b| a[0].0.cmp(&b[0].0));
    for p in inputs {
        let h = normal_form(ring, fl, &p, &active.iter().map(|&k| store[k].clone()).collect::<Vec<_>>(), budget)?;
        if h.is_empty() {
            continue;
        }
        if h[0].0 == 0 {
            return Ok(vec![vec![(0, fl.one())]]);
        }
        update(ring, &mut store, &mut active, &mut pairs, monic(fl, &h))?;
    }
    let mut done = 0usize;
    while !pairs.is_empty() {
        // normal strategy: least lcm
        let k = (0..pairs.len()).min_by_key(|&k| pairs[k].lcm).unwrap_or(0);
        let pr = pairs.swap_remove(k);
        done += 1;
        if done > budget.max_pairs {
            return Err(format!("Groebner basis: more than {} S-polynomials", budget.max_pairs));
        }
        budget.check_time()?;
        let (a, b) = (&store[pr.i], &store[pr.j]);
        let ma = ring.quotient(pr.lcm, a[0].0);
        let mb = ring.quotient(pr.lcm, b[0].0);
        // S = ma a - mb b (both monic): drop the cancelling leading terms
        let sa = mul_mono::<F>(&a[1..].to_vec(), ma)?;
        let s = sub_mul(fl, &sa, &fl.one(), mb, &b[1..])?;
        let basis: Vec<Poly<F::E>> = active.iter().map(|&k| store[k].clone()).collect();
        let h = normal_form(ring, fl, &s, &basis, budget)?;
        if h.is_empty() {
            continue;
        }
        if h[0].0 == 0 {
            return Ok(vec![vec![(0, fl.one())]]);
        }
        update(ring, &mut store, &mut active, &mut pairs, monic(fl, &h))?;
    }
    // reduce: every element by the others
    let mut basis: Vec<Poly<F::E>> = active.iter().map(|&k| store[k].clone()).collect();
    basis.sort_by(|a, b| a[0].0.cmp(&b[0].0));
    let mut out: Vec<Poly<F::E>> = Vec::with_capacity(basis.len());
    for i in 0..basis.len() {
        let others: Vec<Poly<F::E>> = basis.iter().enumerate().filter(|(j, _)| *j != i).map(|(_, p)| p.clone()).collect();
        let lead = basis[i][0].clone();
        let tail = normal_form(ring, fl, &basis[i][1..].to_vec(), &others, budget)?;
        let mut p = vec![lead];
        p.extend(tail);
        out.push(p);
    }
    Ok(out)
}

/// Gebauer-Moeller update: adds h to the basis and the useful new pairs.
fn update<E: Clone>(ring: &Ring, store: &mut Vec<Poly<E>>, active: &mut Vec<usize>, pairs: &mut Vec<Pair>, h: Poly<E>) -> Result<(), String> {
    let lh = h[0].0;
    let hi = store.len();
    store.push(h);
    // candidate pairs (g, h)
    let mut cand: Vec<(usize, u64, bool)> = Vec::new();
    for &g in active.iter() {
        let lg = store[g][0].0;
        let l = ring.lcm(lg, lh).ok_or("monomial degree above 255")?;
        cand.push((g, l, ring.coprime(lg, lh)));
    }
    // keep (g, h) unless another candidate's lcm properly divides it (chain criterion); among
    // equal lcms keep one, preferring a coprime one (which is then dropped: product criterion)
    let mut keep: Vec<(usize, u64, bool)> = Vec::new();
    for (idx, &(g, l, cop)) in cand.iter().enumerate() {
        let dominated = cand.iter().enumerate().any(|(j, &(_, l2, cop2))| {
            j != idx && ring.divides(l2, l) && (l2 != l || (cop2 && !cop) || (cop2 == cop && j < idx))
        });
        if !dominated {
            keep.push((g, l, cop));
        }
    }
    // old pairs (a, b) whose lcm is divisible by lh strictly (Buchberger's chain criterion)
    pairs.retain(|p| {
        let la = store[p.i][0].0;
        let lb = store[p.j][0].0;
        let lah = ring.lcm(la, lh);
        let lbh = ring.lcm(lb, lh);
        !(ring.divides(lh, p.lcm) && lah != Some(p.lcm) && lbh != Some(p.lcm))
    });
    for (g, l, cop) in keep {
        if !cop {
            pairs.push(Pair { i: g, j: hi, lcm: l });
        }
    }
    active.retain(|&g| !ring.divides(lh, store[g][0].0));
    active.push(hi);
    Ok(())
}

/// Whether the ideal with reduced basis `g` is zero-dimensional (a pure power of every
/// variable is a leading monomial) and proper.
pub fn is_zero_dimensional<E>(ring: &Ring, g: &[Poly<E>]) -> bool {
    if g.iter().any(|p| p.first().map(|t| t.0 == 0).unwrap_or(false)) {
        return false;
    }
    (0..ring.n).all(|i| g.iter().any(|p| p.first().map(|t| ring.is_pure_power_of(t.0, i)).unwrap_or(false)))
}

/// Whether the basis is `[1]` (no solutions over the algebraic closure).
pub fn is_unit<E>(g: &[Poly<E>]) -> bool {
    g.len() == 1 && g[0].len() == 1 && g[0][0].0 == 0
}

/// The minimal polynomial of the variable x_v in the quotient by the ideal with Groebner basis
/// `g` (zero-dimensional): coefficients low to high, monic. Its roots are exactly the x_v
/// coordinates of the solutions over the algebraic closure. `max_degree` caps the search.
pub fn min_poly_of_var<F: Field>(ring: &Ring, fl: &F, g: &[Poly<F::E>], v: usize, max_degree: usize, budget: &Budget) -> Result<Vec<F::E>, String> {
    // echelon rows: (reduced vector with leading coefficient 1, its combination of powers)
    type Row<E> = (Poly<E>, Vec<E>);
    let mut rows: Vec<Row<F::E>> = Vec::new();
    let xv = ring.var(v);
    let mut power = normal_form(ring, fl, &vec![(0u64, fl.one())], g, budget)?;
    for j in 0..=max_degree {
        let mut vec = power.clone();
        let mut combo = vec![fl.zero(); j + 1];
        combo[j] = fl.one();
        loop {
            let Some((lm, lc)) = vec.first().cloned() else { break };
            match rows.iter().find(|(r, _)| r[0].0 == lm) {
                Some((r, rc)) => {
                    vec = sub_mul(fl, &vec, &lc, 0, r)?;
                    for (k, c) in rc.iter().enumerate() {
                        combo[k] = fl.sub(&combo[k], &fl.mul(&lc, c));
                    }
                }
                None => break,
            }
        }
        if vec.is_empty() {
            return Ok(combo);
        }
        let inv = fl.inv(&vec[0].1);
        let vec: Poly<F::E> = vec.iter().map(|(m, c)| (*m, fl.mul(c, &inv))).collect();
        let combo: Vec<F::E> = combo.iter().map(|c| fl.mul(c, &inv)).collect();
        rows.push((vec, combo));
        power = normal_form(ring, fl, &mul_mono::<F>(&power, xv)?, g, budget)?;
    }
    Err(format!("minimal polynomial of degree above {max_degree} (ideal not zero-dimensional?)"))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(ring: &Ring, terms: &[(&[u32], i64)]) -> Poly<Rational> {
        from_terms(&Qq, terms.iter().map(|(e, c)| (ring.encode(e).unwrap(), Rational::from(*c))).collect())
    }

    #[test]
    fn packing_is_grevlex_and_additive() {
        let r = Ring::new(3).unwrap();
        // grevlex x > y > z: x^2 > xy > y^2 > xz > yz > z^2; x y z^0 deg 2 < any deg 3
        let order = [[2, 0, 0], [1, 1, 0], [0, 2, 0], [1, 0, 1], [0, 1, 1], [0, 0, 2]];
        let keys: Vec<u64> = order.iter().map(|e| r.encode(e).unwrap()).collect();
        assert!(keys.windows(2).all(|w| w[0] > w[1]));
        assert!(r.encode(&[0, 0, 3]).unwrap() > keys[0]);
        let a = r.encode(&[1, 2, 3]).unwrap();
        let b = r.encode(&[4, 0, 1]).unwrap();
        assert_eq!(a + b, r.encode(&[5, 2, 4]).unwrap());
        assert_eq!(r.decode(a)[..3], [1, 2, 3]);
        assert!(r.divides(a, a + b) && !r.divides(b, a));
    }

    /// Against a hand computation: the ideal (x^2 + y^2 - 1, x - y) has the x-eliminant
    /// 2 y^2 - 1, and the minimal polynomial of y is y^2 - 1/2.
    #[test]
    fn circle_and_line() {
        let r = Ring::new(2).unwrap();
        let f = q(&r, &[(&[2, 0], 1), (&[0, 2], 1), (&[0, 0], -1)]);
        let g = q(&r, &[(&[1, 0], 1), (&[0, 1], -1)]);
        let gb = groebner(&r, &Qq, &[f.clone(), g.clone()], &Budget::default()).unwrap();
        assert!(is_zero_dimensional(&r, &gb));
        let mp = min_poly_of_var(&r, &Qq, &gb, 1, 10, &Budget::default()).unwrap();
        assert_eq!(mp, vec![Rational::from((-1, 2)), Rational::new(), Rational::from(1)]);
        // both generators reduce to 0
        for p in [&f, &g] {
            assert!(normal_form(&r, &Qq, p, &gb, &Budget::default()).unwrap().is_empty());
        }
        // inconsistent: x - y, x - y - 1
        let h = q(&r, &[(&[1, 0], 1), (&[0, 1], -1), (&[0, 0], -1)]);
        assert!(is_unit(&groebner(&r, &Qq, &[g, h], &Budget::default()).unwrap()));
    }

    /// Buchberger against the slow obvious method: random systems mod p, the basis reduces every
    /// generator and every S-polynomial of pairs in it to zero (Buchberger's criterion).
    #[test]
    fn random_bases_satisfy_buchberger_criterion() {
        use crate::poly::modp::SplitMix;
        let fl = Fp(Zp::new(1_000_003));
        let r = Ring::new(3).unwrap();
        let mut rng = SplitMix(5);
        for _ in 0..5 {
            let gens: Vec<Poly<u64>> = (0..3)
                .map(|_| {
                    let t: Vec<(u64, u64)> = (0..5)
                        .map(|_| {
                            let e = [rng.below(3) as u32, rng.below(3) as u32, rng.below(3) as u32];
                            (r.encode(&e).unwrap(), 1 + rng.below(1000))
                        })
                        .collect();
                    from_terms(&fl, t)
                })
                .collect();
            let b = Budget::default();
            let gb = groebner(&r, &fl, &gens, &b).unwrap();
            for g in &gens {
                assert!(normal_form(&r, &fl, g, &gb, &b).unwrap().is_empty());
            }
            for i in 0..gb.len() {
                for j in i + 1..gb.len() {
                    let l = r.lcm(gb[i][0].0, gb[j][0].0).unwrap();
                    let a = mul_mono::<Fp>(&gb[i], l - gb[i][0].0).unwrap();
                    let s = sub_mul(&fl, &a, &1, l - gb[j][0].0, &gb[j]).unwrap();
                    assert!(normal_form(&r, &fl, &s, &gb, &b).unwrap().is_empty());
                }
            }
        }
    }
}
