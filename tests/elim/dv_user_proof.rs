//! The exact checks of `elim::user::proof` reject wrong answers (so a "proven" can fail):
//! a perturbed DV fails vanishing, a superfluous factor fails minimality, and a polynomial only
//! in the radical (not the ideal) is still proven by the Rabinowitsch test.
use rps3::elim::user::parse_system;
use rps3::elim::user::gb::Budget;
use rps3::elim::user::proof::{prove_minimality, prove_vanishing, solve_linear_parameters};
use rps3::elim::user::sample::CriticalSystem;
use rps3::poly::{det, parse_poly, MPoly};

fn critical(text: &str) -> (Vec<MPoly>, MPoly, usize, usize) {
    let sys = parse_system(text).unwrap();
    let n = sys.unknowns.len();
    let jac: Vec<Vec<MPoly>> = sys.equations.iter().map(|f| (0..n).map(|v| f.derivative(v)).collect()).collect();
    (sys.equations.clone(), det(&jac), n, sys.parameters.len())
}

const CIRCLES: &str = "unknowns: x, y\nparameters: a, b\nequations:\nx^2 + y^2 = a\n(x - 1)^2 + y^2 = b\n";
const ARM: &str = "unknowns: c1, s1, c2, s2\nparameters: px, py\nequations:\nc1^2 + s1^2 = 1\nc2^2 + s2^2 = 1\n2*c1 + c1*c2 - s1*s2 = px\n2*s1 + s1*c2 + c1*s2 = py\n";

#[test]
fn linear_structure_is_recovered() {
    let (eqs, _, n, k) = critical(CIRCLES);
    let (g, h) = solve_linear_parameters(&eqs, n, k).unwrap();
    assert!(h.is_empty());
    assert_eq!(g[0], parse_poly("x^2 + y^2", &["x", "y"]).unwrap());
    assert_eq!(g[1], parse_poly("(x - 1)^2 + y^2", &["x", "y"]).unwrap());
    let (eqs, _, n, k) = critical(ARM);
    let (_, h) = solve_linear_parameters(&eqs, n, k).unwrap();
    assert_eq!(h.len(), 2, "the two unit circles are parameter-free");
    let (eqs, _, n, k) = critical("unknowns: x, y\nparameters: a, b\nequations:\nx^2 + a*y = 1\ny^2 + b*x = 1\n");
    assert!(solve_linear_parameters(&eqs, n, k).is_none(), "parameters multiply unknowns");
}

#[test]
fn vanishing_accepts_the_dv_and_rejects_perturbations() {
    let v = ["a", "b"];
    let (eqs, j, n, k) = critical(CIRCLES);
    let good = parse_poly("(a - b + 1)^2 - 4*a", &v).unwrap();
    assert!(prove_vanishing(&eqs, &j, n, k, &good, &Budget::default()).proven);
    for bad in ["(a - b + 1)^2 - 4*a + a", "(a - b + 1)^2 - 4*b", "a - b"] {
        let c = prove_vanishing(&eqs, &j, n, k, &parse_poly(bad, &v).unwrap(), &Budget::default());
        assert!(!c.proven && c.how.contains("NOT"), "{bad}: {}", c.how);
    }
    // through the Groebner route (h = the unit circles): one factor alone does not vanish on W
    let w = ["px", "py"];
    let (eqs, j, n, k) = critical(ARM);
    let both = parse_poly("(px^2 + py^2 - 9)*(px^2 + py^2 - 1)", &w).unwrap();
    assert!(prove_vanishing(&eqs, &j, n, k, &both, &Budget::default()).proven);
    let one = parse_poly("px^2 + py^2 - 9", &w).unwrap();
    let c = prove_vanishing(&eqs, &j, n, k, &one, &Budget::default());
    assert!(!c.proven && c.how.contains("NOT in the radical"), "{}", c.how);
}

/// (f, J) need not be radical along W: then the DV is in the radical but not in the ideal, and
/// only the Rabinowitsch test proves it.
#[test]
fn radical_membership_by_rabinowitsch() {
    // f1 = x^2 - a^3 (a^3: not linear in the parameters, general route), f2 = y - b:
    // J = 2x, W = {x = 0, a = 0, y = b}; P = a: a^3 is in (f, J) but a is not, a is in the radical.
    let (eqs, j, n, k) = critical("unknowns: x, y\nparameters: a, b\nequations:\nx^2 - a^3\ny - b\n");
    let c = prove_vanishing(&eqs, &j, n, k, &parse_poly("a", &["a", "b"]).unwrap(), &Budget::default());
    assert!(c.proven && c.how.contains("radical"), "{}", c.how);
}

#[test]
fn minimality_rejects_a_superfluous_factor() {
    let v = ["a", "b"];
    let (eqs, j, n, k) = critical(CIRCLES);
    let mut polys = eqs.clone();
    polys.push(j);
    let crit = CriticalSystem { n, k, polys };
    let dv = parse_poly("(a - b + 1)^2 - 4*a", &v).unwrap();
    let (ok, w) = prove_minimality(&crit, &[dv.clone()], 1, &Budget::default());
    assert!(ok.proven && w.len() == 1);
    // a + b + 7 vanishes nowhere on pi(W) generically: no witness for it
    let extra = parse_poly("a + b + 7", &v).unwrap();
    let (bad, _) = prove_minimality(&crit, &[dv, extra], 1, &Budget::default());
    assert!(!bad.proven, "{}", bad.how);
}
