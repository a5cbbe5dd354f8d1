// Temporary prototype driver (removed once robot::dkp_system lands).
use rps3::poly::MPoly;
use rps3::solve::bnb::{search, SearchLimits};
use rps3::solve::system::{ParamEnclosure, SearchSystem, SystemSpec};
use rug::Rational;

fn mini(s: &str, names: &[&str]) -> MPoly {
    let mut p = MPoly::zero(4);
    let s = s.replace(' ', "").replace('-', "+-");
    for t in s.split('+').filter(|t| !t.is_empty()) {
        let (neg, t) = if let Some(r) = t.strip_prefix('-') { (true, r) } else { (false, t) };
        let mut coef = 1i64;
        let mut e = vec![0u32; 4];
        let mut rest = t.to_string();
        let digits: String = rest.chars().take_while(|c| c.is_ascii_digit()).collect();
        if !digits.is_empty() { coef = digits.parse().unwrap(); rest = rest[digits.len()..].to_string(); }
        // variables like q2^2q3 z
        let mut i = 0; let b = rest.as_bytes();
        while i < b.len() {
            let mut found = false;
            for (k, n) in names.iter().enumerate() {
                if rest[i..].starts_with(n) {
                    i += n.len(); let mut pw = 1;
                    if i < b.len() && b[i] == b'^' { i += 1; pw = (b[i] - b'0') as u32; i += 1; }
                    e[k] += pw; found = true; break;
                }
            }
            if !found { panic!("bad {t}"); }
        }
        p.add_term(e, Rational::from(if neg { -coef } else { coef }));
    }
    p
}

fn main() {
    let names = ["z", "q2", "q3", "q4"];
    let f1 = mini("9q2^4 - 6q2^2q3^2 + 4q2^2q4^2 - 12q2^2 + 4q2q4z + q3^4 + 4q3^2 + z^2 + 4", &names);
    let f2 = mini("12q2^2q3^2 + q2^2q4^2 - 2q2q4z + 4q3^4 + 3q3^2q4^2 - 8q3^2 + z^2 + 4", &names);
    let f3 = mini("-8q2q3^3 - 2q2q3q4^2 + 8q2q3 + 2q3q4z", &names);
    let n = mini("q2^2 + q3^2 + q4^2 - 1", &names);
    let sq = mini("3q4^4 + 9", &names);
    let args: Vec<String> = std::env::args().collect();
    let rho: [Rational; 3] = std::array::from_fn(|i| {
        let v: f64 = args.get(i + 1).map(|s| s.parse().unwrap()).unwrap_or([3.90, 3.24, 3.24][i]);
        Rational::from_f64(v).unwrap()
    });
    let spec = SystemSpec { f: [&f1, &f2, &f3], n: &n, sum_q: &sq };
    let p = ParamEnclosure::from_rho(&rho);
    let zb = Rational::from(rho.iter().min().unwrap() + Rational::from(1));
    let sys = SearchSystem::new(&spec, &p, &zb);
    let lim = SearchLimits::default();
    let t = std::time::Instant::now();
    let mut r = search(&sys, &lim);
    let reps = 200;
    for _ in 0..reps { r = search(&sys, &lim); }
    let dt = t.elapsed().as_secs_f64() / (reps + 1) as f64;
    println!("sols {} unresolved {} stats {:?} time {:.3} ms", r.solutions.len(), r.unresolved.len(), r.stats, dt * 1e3);
    let mut o = Vec::new(); deep(&r.tree, r.domain, 0, &mut o); let mut hh = std::collections::BTreeMap::<(usize,String),usize>::new(); for x in &o { *hh.entry((x.0 / 5 * 5, x.1.clone())).or_default() += 1; } println!("{:?}", hh); for x in o.iter().filter(|x| x.0 > 30).step_by(40) { println!("{:?}", x); }
}
#[allow(dead_code)]
pub fn hist(n: &rps3::solve::bnb::Node, depth: usize, h: &mut std::collections::BTreeMap<(usize, String), usize>) {
    use rps3::solve::bnb::Node;
    match n {
        Node::Split { lo, hi, .. } => { hist(lo, depth + 1, h); hist(hi, depth + 1, h); }
        Node::Excluded(e) | Node::ExcludedCentred(e) => *h.entry((depth, format!("x{e}"))).or_default() += 1,
        Node::Covered(_) => *h.entry((depth, "k".into())).or_default() += 1,
        Node::Unresolved => *h.entry((depth, "u".into())).or_default() += 1,
    }
}
#[allow(dead_code)]
pub fn deep(n: &rps3::solve::bnb::Node, bx: rps3::solve::compiled::Box4, depth: usize, out: &mut Vec<(usize, String, [(f64,f64);4])>) {
    use rps3::solve::bnb::Node;
    use rps3::interval::F64I;
    match n {
        Node::Split { dim, at, lo, hi } => {
            let d = *dim as usize;
            let mut l = bx; l[d] = F64I::new(bx[d].lo, *at);
            let mut h = bx; h[d] = F64I::new(*at, bx[d].hi);
            deep(lo, l, depth + 1, out); deep(hi, h, depth + 1, out);
        }
        other => if depth > 0 { out.push((depth, format!("{:?}", other), std::array::from_fn(|i| (bx[i].lo, bx[i].hi)))) }
    }
}
