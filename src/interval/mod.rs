//! Outward-rounded interval arithmetic and the f64 rounding-error models: the only place where
//! rounding directions are chosen or rounding errors bounded a priori.
//!
//! - `f64iv`: a fast f64 interval; every operation rounds to nearest and then moves one ulp
//!   outward (`next_down` / `next_up`), which encloses the exact result (see the file's notes).
//! - `mpfr`: MPFR intervals at a caller-chosen precision; every endpoint is one correctly rounded
//!   MPFR operation with the direction written at the call site (`Round::Down` for lo,
//!   `Round::Up` for hi).
//! - `traits`: the `Interval` trait both implement, so solvers and the verifier are generic.
//! - `boxes`: boxes as slices of intervals: bisection, widths, containment.
//! - `eval`: polynomials over boxes: the natural extension in the canonical monomial form (the
//!   verifier uses the same form; the exact recipe is in `eval`'s module docs), a compiled form
//!   that returns the same intervals faster, gradients, the centred form.
//! - `poly3`: dense trivariate f64 polynomials with a priori error bounds (round to nearest,
//!   gamma_K models), for the aspects checker's Taylor expansions.
//!
//! Two producers' fast paths also bound f64 rounding a priori, near the code they speed up and
//! never in the checker: `solve::compiled` (a relative 2^-44 per evaluation) and
//! `cad::locate`'s outward f64 root counts (one ulp outward per operation, as `f64iv`).
//!
//! # Guarantees and assumptions
//! Guarantee: every arithmetic operation returns an interval that contains the exact real result
//! of the operation on every choice of reals in the operand intervals; conversions from
//! rationals enclose the rational; rational views of endpoints (`lo_rational`, `mid_rational`)
//! are exact. Hence every polynomial evaluation here encloses the range of the polynomial over
//! the box (inclusion isotonicity, applied step by step).
//! - `F64I` assumes IEEE 754 binary64 arithmetic with round-to-nearest (the Rust default; no code
//!   here or elsewhere may change the FPU rounding mode, and x87 extended precision is not used
//!   on the supported 64-bit targets). `+ - * / sqrt` are then correctly rounded, so one ulp
//!   outward encloses. `powi` uses only such products.
//! - `MpfrI` assumes MPFR's documented correct rounding (`mpfr_add`, `mpfr_mul`, `mpfr_pow_ui`,
//!   `mpfr_sqrt`, `mpfr_set_q`, ...) in the requested direction, and the default exponent range
//!   (overflow rounds to an infinity or the largest finite number on the correct side).
//! - NaN never escapes: `inf - inf` and `0 * inf` widen to the whole line.
//! - Results are not guaranteed tight: the natural extension overestimates ranges (dependency),
//!   which costs only bisections, never correctness.

pub mod f64iv;
pub mod mpfr;
pub mod traits;
pub mod eval;
pub mod boxes;
pub mod poly3;

pub use eval::{
    certified_sign, derivative_terms, eval_at_rational_point, eval_best, eval_centered, eval_centered_at, eval_natural, eval_partial_natural,
    gradient_natural, CompiledPoly, CompiledWithGradient,
};
pub use boxes::{
    box_bisect, box_contains_rational, box_from_rational_bounds, box_from_rational_point, box_hull, box_interior_of,
    box_intersect, box_max_width, box_mid_point, box_mid_rational, box_subset_of, box_widest_dim,
};
pub use f64iv::F64I;
pub use mpfr::MpfrI;
pub use traits::{Interval, Prec};
