//! Exact real roots of univariate integer polynomials.
//!
//! - `descartes`: isolation by Descartes' rule of signs and bisection (`isolate_descartes`),
//!   the fast method used by the CAD.
//! - `rational`: all rational roots, exactly (modular roots, Hensel lifting, exact check).
//! - `fastsign`: certified signs by MPFR interval arithmetic, a filter before exact evaluation.
//! - `refine`: bisection of isolating intervals with exact signs.
//! - `algebraic`: `AlgebraicReal`, exact signs of polynomials at real algebraic numbers and
//!   exact comparisons.
//! - `sturm`: Sturm sequences and root counts, the slow obvious method the isolation is tested
//!   against.

pub mod bounds;
pub mod descartes;
pub mod refine;
pub mod rational;
pub mod fastsign;
pub mod algebraic;
pub mod sturm;

pub use bounds::root_bound_pow2;
pub use descartes::{isolate_descartes, isolate_descartes_in, IsolatedRoot};
pub use sturm::{count_real_roots_sturm, count_roots_sturm, sturm_sequence};
pub use algebraic::{real_roots, real_roots_in, AlgebraicReal, RealRoot};
pub use refine::refine_to_width;
pub use rational::rational_roots;
