//! Analysis probe: leaf kinds and widths of one search (tuning aid, not part of the product).
use rps3::robot::{dkp_system, Design, Om};
use rps3::solve::bnb::{search, Node, SearchLimits};
use rps3::solve::search_system;
use rug::Rational;
use std::collections::BTreeMap;

fn walk(nodes: &[Node], i: &mut usize, depth: usize, kinds: &mut BTreeMap<String, (usize, usize)>, bx: rps3::solve::compiled::Box4, hist: &mut BTreeMap<(String, i32), usize>) {
    let n = &nodes[*i];
    *i += 1;
    let w = bx.iter().skip(1).map(|v| v.width()).fold(0.0f64, f64::max);
    let bucket = w.log2().floor() as i32;
    let mut add = |k: String| {
        *hist.entry((k.clone(), bucket)).or_insert(0) += 1;
        let e = kinds.entry(k).or_insert((0, 0));
        e.0 += 1;
        e.1 += depth;
    };
    match n {
        Node::Split { dim, at } => {
            *kinds.entry(format!("split dim {dim}")).or_insert((0, 0)) = {
                let e = kinds.get(&format!("split dim {dim}")).cloned().unwrap_or((0, 0));
                (e.0 + 1, e.1 + depth)
            };
            let (d, a) = (*dim as usize, *at);
            let mut lo = bx; lo[d] = rps3::interval::F64I::new(bx[d].lo, a);
            let mut hi = bx; hi[d] = rps3::interval::F64I::new(a, bx[d].hi);
            walk(nodes, i, depth + 1, kinds, lo, hist);
            walk(nodes, i, depth + 1, kinds, hi, hist);
        }
        Node::Excluded(e) => add(format!("Excl{}", e)),
        Node::ExcludedCentred(e) => add(format!("Cent{}", e)),
        Node::ExcludedKrawczyk(_) => add("Kraw".into()),
        Node::Covered(_) => add("Cov".into()),
        Node::NarrowEmpty => add("NEmpty".into()),
        Node::NarrowExcluded(e) => add(format!("NExcl{}", e)),
        Node::NarrowCovered(_) => add("NCov".into()),
        Node::NarrowKrawczyk { .. } => add("NKraw".into()),
        Node::NarrowCentred { eq, .. } => add(format!("NCent{eq}")),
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
        let mut hist = BTreeMap::new();
        let mut up = res.domain; up[3] = rps3::interval::F64I::new(0.0, up[3].hi);
        walk(&res.upper_tree, &mut 0, 0, &mut kinds, up, &mut hist);
        for ((k, b), c) in &hist { println!("   hist {k} width<2^{} : {c}", b + 1); }
        println!("OM{} boxes {} sols {} krawczyk evaluations {}", om.number(), res.stats.boxes, res.solutions.len(), res.stats.krawczyk_classifications);
        for (k, (c, d)) in kinds {
            println!("  {k}: {c} leaves, mean depth {:.1}", d as f64 / c as f64);
        }
    }
}
