//! Analysis probe: leaf kinds and widths of one search (tuning aid, not part of the product).
use rps3::robot::{dkp_system, Design, Om};
use rps3::solve::bnb::{search, Node, SearchLimits};
use rps3::solve::search_system;
use rug::Rational;
use std::collections::BTreeMap;

fn walk(nodes: &[Node], i: &mut usize, depth: usize, kinds: &mut BTreeMap<String, (usize, usize)>) {
    let n = &nodes[*i];
    *i += 1;
    let mut add = |k: String| {
        let e = kinds.entry(k).or_insert((0, 0));
        e.0 += 1;
        e.1 += depth;
    };
    match n {
        Node::Split { dim, .. } => {
            *kinds.entry(format!("split dim {dim}")).or_insert((0, 0)) = {
                let e = kinds.get(&format!("split dim {dim}")).cloned().unwrap_or((0, 0));
                (e.0 + 1, e.1 + depth)
            };
            walk(nodes, i, depth + 1, kinds);
            walk(nodes, i, depth + 1, kinds);
        }
        Node::Excluded(e) => add(format!("Excl{}", e)),
        Node::ExcludedCentred(e) => add(format!("Cent{}", e)),
        Node::ExcludedKrawczyk(_) => add("Kraw".into()),
        Node::Covered(_) => add("Cov".into()),
        Node::NarrowEmpty => add("NEmpty".into()),
        Node::NarrowExcluded(e) => add(format!("NExcl{}", e)),
        Node::NarrowCovered(_) => add("NCov".into()),
        Node::NarrowKrawczyk { .. } => add("NKraw".into()),
        Node::Unresolved => add("Unres".into()),
        Node::HighPrec(_) => add("HighPrec".into()),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let rho: [Rational; 3] = std::array::from_fn(|i| {
        rps3::robot::parse_positive_rational(args.get(i + 1).map(|s| s.as_str()).unwrap_or(["3.90", "3.24", "3.24"][i])).unwrap()
    });
    for om in [Om::One, Om::Two] {
        let sys = dkp_system(&Design::unit(), om);
        let ss = search_system(&sys, &rho);
        let res = search(&ss, &SearchLimits::default());
        let mut kinds = BTreeMap::new();
        walk(&res.upper_tree, &mut 0, 0, &mut kinds);
        println!("OM{} boxes {} sols {} krawczyk evaluations {}", om.number(), res.stats.boxes, res.solutions.len(), res.stats.krawczyk_classifications);
        for (k, (c, d)) in kinds {
            println!("  {k}: {c} leaves, mean depth {:.1}", d as f64 / c as f64);
        }
    }
}
