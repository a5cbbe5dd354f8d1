//! Determinants of small square matrices of polynomials.
use super::MPoly;

/// Exact determinant (fraction-free); panics on an empty or non-square matrix.
pub fn det(m: &[Vec<MPoly>]) -> MPoly {
    let _ = m;
    todo!()
}
