//! Dense univariate polynomials over Z (being built by the roots owner).
