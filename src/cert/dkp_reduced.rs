//! The reduced DKP certificate (schema `rps3/dkp/5`), from the search in two unknowns.
//!
//! Claim: as for `rps3/dkp/3`, the system F1 = a, F2 = b, F3 = c, N = 0 has exactly
//! `claim.real_solutions` real solutions (`claim.poses` = half).
//!
//! Proof: `roles` names the quaternion unknowns u, v, w (see `crate::solve::reduced::form` and
//! docs/certificates.md); the checker derives from the geometry, exactly, the two plane quartics
//! C1(W, U), C3(W, U) with W = w^2, U = u^2 and checks the structure that makes every common zero
//! in the open region {W, U > 0, V = 1 - U - W > 0, Zsq(U) > 0} the image of exactly 4 real
//! solutions and every real solution such an image. `tree` tiles [0, 1]^2 (preorder; tokens:
//! `s<d>:<v>` split, `v` V < 0, `z` Zsq < 0, `e<k>` natural extension, `t<k>` structured form,
//! `c<k>:<m1>,<m2>` centred form at m, `n:<m1>,<m2>,<Y11>,<Y12>,<Y21>,<Y22>` Krawczyk exclusion,
//! `l<j>` inside solution box j); each solution box passes the Krawczyk test and lies in the open
//! region; the boxes are disjoint; real_solutions = 4 x boxes.
//!
//! The tree is one string of tokens separated by single spaces, and a token may leave out a point
//! that is the exact midpoint of its box (`s<d>` splits at the midpoint of coordinate d, `h<k>` /
//! `c<k>` expand at the box's midpoint, `n:<Y11>,<Y12>,<Y21>,<Y22>` is Krawczyk at the midpoint;
//! in the line tree `s`, `c` and `n:<y>`). Most boxes of a bisection are such: writing and reading
//! the certificate costs about half as much as writing every point out. (The superseded
//! `rps3/dkp/4` wrote the tree as an array of full tokens; the checker refuses it.)

use serde::{Deserialize, Serialize};

/// Schema 5: the tree as one string, with midpoint abbreviations.
pub const DKP_SCHEMA_V5: &str = "rps3/dkp/5";

/// The tokens of a tree: one space-separated string.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum TreeTokens {
    Joined(String),
}

impl TreeTokens {
    /// The tokens in order (an empty string has none; a doubled space gives an empty token,
    /// which no reader accepts).
    pub fn tokens(&self) -> Vec<&str> {
        match self {
            TreeTokens::Joined(s) if s.is_empty() => Vec::new(),
            TreeTokens::Joined(s) => s.split(' ').collect(),
        }
    }
    pub fn len(&self) -> usize {
        match self {
            TreeTokens::Joined(s) if s.is_empty() => 0,
            TreeTokens::Joined(s) => s.split(' ').count(),
        }
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReducedDkpCertificate {
    pub schema: String,
    pub g: String,
    pub h: String,
    pub rho: [String; 3],
    pub om: u8,
    pub unknowns: [String; 4],
    /// Names of the unknowns playing u, v, w.
    pub roles: [String; 3],
    /// For the reader: what W, U, C1 and C3 are.
    pub equations: Vec<String>,
    /// [[0, 1], [0, 1]] in (W, U).
    pub domain: [[String; 2]; 2],
    pub solutions: Vec<ReducedSolutionBox>,
    pub tree: TreeTokens,
    /// rho2 = rho3 only: the tree of the line W = 0 (U in [0, 1]) and its root intervals; the 2D
    /// tree is then about (L, K) instead of (C1, C3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub line_tree: Option<TreeTokens>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub line_solutions: Option<Vec<LineSolution>>,
    pub claim: super::DkpClaim,
}

/// A root interval of C1(0, U) with its 1D Krawczyk data.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LineSolution {
    pub interval: [String; 2],
    pub center: String,
    pub precond: String,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReducedSolutionBox {
    #[serde(rename = "box")]
    pub bx: [[String; 2]; 2],
    pub center: [String; 2],
    pub precond: [[String; 2]; 2],
}

/// The equations' description written into every certificate.
pub const REDUCED_EQUATIONS: [&str; 5] = [
    "W = w^2, U = u^2, V = 1 - U - W, Zsq(U) = ((a + 2b) - T(U)) / 3 with E = 3 z^2 + T(u^2) - (a + 2b)",
    "G1 - a = alpha z u v + R1(W, U), G3 = w (beta z u + v M(W, U)) (F1, F3 modulo v^2 = 1 - u^2 - w^2 and E)",
    "C1 = alpha^2 U Zsq V - R1^2",
    "C3 = W (beta^2 U Zsq - (2 beta / alpha) R1 M + V M^2) - c^2, c^2 = (rho2^2 - rho3^2)^2 / 12",
    "if c = 0: L = beta R1 - alpha V M and K = beta^2 U Zsq - V M^2 replace (C1, C3), 8 real solutions per box, and C1(0, U) on the line W = 0, 4 per root",
];

/// A DKP certificate of either kind.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum DkpCert {
    Search(super::DkpCertificate),
    Reduced(ReducedDkpCertificate),
}

impl DkpCert {
    pub fn schema(&self) -> &str {
        match self {
            DkpCert::Search(c) => &c.schema,
            DkpCert::Reduced(c) => &c.schema,
        }
    }
    pub fn claim(&self) -> &super::DkpClaim {
        match self {
            DkpCert::Search(c) => &c.claim,
            DkpCert::Reduced(c) => &c.claim,
        }
    }
    /// Number of tree tokens (leaves and splits).
    pub fn tree_len(&self) -> usize {
        match self {
            DkpCert::Search(c) => c.tree.len(),
            DkpCert::Reduced(c) => c.tree.len(),
        }
    }
}
