//! The DKP certificate in four unknowns (schema `rps3/dkp/3`; the superseded `rps3/dkp/1` and
//! `rps3/dkp/2`, without some of the narrowed leaves, are refused by the checker).
//!
//! Claim: for the robot (g, h) at joint lengths rho, in operation mode `om`, the rational-form
//! system F1 = a, F2 = b, F3 = c, N = 0 has exactly `claim.real_solutions` real solutions
//! (`claim.poses` = half of it: q and -q are one pose).
//!
//! Proof: `domain` holds every real solution (|z| <= min rho_i + h, |q_i| <= 1); `tree` is a
//! binary split tree, in preorder, whose leaves tile the domain exactly; each leaf is excluded by
//! one equation (interval evaluation misses 0) or lies inside a solution box; each solution box
//! passes the Krawczyk test with the recorded center and preconditioner (so holds exactly one
//! solution, in its interior); solution boxes have pairwise disjoint interiors and come in
//! mirror pairs under q -> -q.
//!
//! Every number is an exact rational written as a string ("-3/8", "5"): endpoints are dyadic
//! rationals (f64 values written exactly), so nothing is lost in printing.

use serde::{Deserialize, Serialize};

pub const DKP_SCHEMA: &str = "rps3/dkp/3";

/// The equations an exclusion leaf may name, by index. The verifier rebuilds them itself.
pub const DKP_EQUATIONS: [&str; 8] = [
    "F1 - a",
    "F2 - b",
    "F3 - c",
    "N",
    "3 z^2 + Q(q) - (a + 2 b), the remainder of F1 + 2 F2 - (a + 2 b) modulo N",
    "G1 - a, G_k = F_k reduced modulo N (q2^2 -> 1 - other squares) then z^2 -> ((a + 2 b) - Q(q)) / 3",
    "G2 - b",
    "G3 - c",
];

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DkpCertificate {
    pub schema: String,
    /// Design parameters g, h (exact rationals).
    pub g: String,
    pub h: String,
    /// Joint lengths, exact rationals.
    pub rho: [String; 3],
    /// 1 (q1 = 0) or 2 (q4 = 0).
    pub om: u8,
    /// Names of the unknowns, z first.
    pub unknowns: [String; 4],
    /// The search domain, one [lo, hi] per unknown.
    pub domain: [[String; 2]; 4],
    /// The equations, for the human reader (indices used by the tree).
    pub equations: Vec<String>,
    /// Solution boxes with their Krawczyk data.
    pub solutions: Vec<DkpSolutionBox>,
    /// The split tree in preorder, one token per node; see [`TreeToken`].
    pub tree: Vec<String>,
    pub claim: DkpClaim,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DkpSolutionBox {
    #[serde(rename = "box")]
    pub bx: [[String; 2]; 4],
    /// Krawczyk center y (must lie in the box).
    pub center: [String; 4],
    /// Krawczyk preconditioner Y, row by row (any matrix works; a good one makes the test pass).
    pub precond: [[String; 4]; 4],
    /// Index of the mirror box (q -> -q) in `solutions`.
    pub mirror: usize,
}

#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct DkpClaim {
    pub real_solutions: usize,
    pub poses: usize,
}

/// One node of the split tree.
#[derive(Clone, Debug, PartialEq)]
pub enum TreeToken {
    /// `s<d>:<v>`: split unknown d at the rational v (lo < v < hi); the low part's subtree
    /// follows, then the high part's.
    Split(usize, String),
    /// `x<e>`: equation e's natural interval extension over the box misses 0.
    Excluded(usize),
    /// `c<e>`: equation e's centred form at the box midpoint misses 0.
    ExcludedCentred(usize),
    /// `k<j>`: the box lies inside solution box j.
    Covered(usize),
    /// `n:<Y11>,...,<Y44>`: the Krawczyk operator with center the box midpoint and the given
    /// preconditioner (16 rationals, row by row) misses the box in some coordinate, so the box
    /// holds no solution of the square system.
    ExcludedKrawczyk(Vec<String>),
    /// `me`: the narrowing by N and E (docs/certificates.md) leaves nothing of the box.
    NarrowEmpty,
    /// `m<e>`: equation e's natural extension over the narrowed box misses 0.
    NarrowExcluded(usize),
    /// `l<j>`: the narrowed box lies inside solution box j.
    NarrowCovered(usize),
    /// `p<i>:<y1>,..,<y4>,<Y_i1>,..,<Y_i4>`: row i of the Krawczyk operator over the
    /// narrowed box, with center y (a point of the narrowed box) and preconditioner row Y_i,
    /// misses the narrowed box's coordinate i.
    NarrowKrawczyk(usize, Vec<String>),
    /// `q<e>:<m1>,..,<m4>`: the centred form of equation e at the point m,
    /// e(m) + sum_i de/dx_i(H) (X_i - m_i) with X the narrowed box and H the hull of X and m,
    /// misses 0.
    NarrowCentred(usize, Vec<String>),
}

impl TreeToken {
    pub fn encode(&self) -> String {
        match self {
            TreeToken::Split(d, v) => format!("s{d}:{v}"),
            TreeToken::Excluded(e) => format!("x{e}"),
            TreeToken::ExcludedCentred(e) => format!("c{e}"),
            TreeToken::Covered(j) => format!("k{j}"),
            TreeToken::ExcludedKrawczyk(y) => format!("n:{}", y.join(",")),
            TreeToken::NarrowEmpty => "me".to_string(),
            TreeToken::NarrowExcluded(e) => format!("m{e}"),
            TreeToken::NarrowCovered(j) => format!("l{j}"),
            TreeToken::NarrowKrawczyk(i, v) => format!("p{i}:{}", v.join(",")),
            TreeToken::NarrowCentred(e, m) => format!("q{e}:{}", m.join(",")),
        }
    }
    pub fn decode(s: &str) -> Result<TreeToken, String> {
        let bad = || format!("bad tree token {s:?}");
        let (tag, rest) = s.split_at(s.char_indices().nth(1).map(|(i, _)| i).unwrap_or(s.len()));
        let num = |r: &str| r.parse::<usize>().map_err(|_| bad());
        match tag {
            "s" => {
                let (d, v) = rest.split_once(':').ok_or_else(bad)?;
                Ok(TreeToken::Split(num(d)?, v.to_string()))
            }
            "x" => Ok(TreeToken::Excluded(num(rest)?)),
            "c" => Ok(TreeToken::ExcludedCentred(num(rest)?)),
            "k" => Ok(TreeToken::Covered(num(rest)?)),
            "m" if rest == "e" => Ok(TreeToken::NarrowEmpty),
            "m" => Ok(TreeToken::NarrowExcluded(num(rest)?)),
            "l" => Ok(TreeToken::NarrowCovered(num(rest)?)),
            "p" => {
                let (i, body) = rest.split_once(':').ok_or_else(bad)?;
                let v: Vec<String> = body.split(',').map(str::to_string).collect();
                if v.len() != 8 {
                    return Err(bad());
                }
                Ok(TreeToken::NarrowKrawczyk(num(i)?, v))
            }
            "q" => {
                let (e, body) = rest.split_once(':').ok_or_else(bad)?;
                let m: Vec<String> = body.split(',').map(str::to_string).collect();
                if m.len() != 4 {
                    return Err(bad());
                }
                Ok(TreeToken::NarrowCentred(num(e)?, m))
            }
            "n" => {
                let body = rest.strip_prefix(':').ok_or_else(bad)?;
                let y: Vec<String> = body.split(',').map(str::to_string).collect();
                if y.len() != 16 {
                    return Err(bad());
                }
                Ok(TreeToken::ExcludedKrawczyk(y))
            }
            _ => Err(bad()),
        }
    }
}
