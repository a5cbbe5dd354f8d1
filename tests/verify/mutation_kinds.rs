//! Mutation testing of the checkers other than DKP (`tests/verify/mutation_dkp.rs` does DKP): DV,
//! slice, path, separation and aspects. Each mutant changes one thing in a committed certificate
//! (a number, an index, an entry dropped or duplicated, a text) or makes one *consistent*
//! change (e.g. a factor changed and the DV polynomial recomputed as the product, so that the
//! proof steps behind the product have to catch it). Every mutant must be rejected by
//! `verify_value`, or be accepted with the same claim; a few kinds of mutant may be accepted with
//! a *weaker* claim that is still proven (a Table 1 name replaced by a descriptive label, a
//! slice region split into parts that are each proven connected: maximality is not claimed).
//! An accepted mutant with any other claim is a checker defect and fails the test.
//!
//! The default tests run every mutant except for the OM1 DV (half of them, by a fixed hash) and stay
//! within about two minutes of CPU in release; `cargo test --release --test
//! verify_mutation_kinds -- --ignored --nocapture` runs every OM1 DV mutant, the larger OM1
//! slice and every workspace slice mutant. `MUTATION_REASONS=1` prints why each mutant was refused.
use rayon::prelude::*;
use rps3::poly::{parse_poly, MPoly};
use rps3::verify::verify_value;
use rug::Rational;
use serde_json::{json, Value};
use std::collections::BTreeSet;

type Mutate = Box<dyn Fn(&mut Value) + Send + Sync>;

fn load(name: &str) -> Value {
    let p = format!("{}/certs/{name}", env!("CARGO_MANIFEST_DIR"));
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn q(s: &str) -> Rational {
    s.parse().unwrap_or_else(|_| panic!("not a rational: {s}"))
}

/// An exact rational of a certificate field, None if it is not one.
fn rat(v: &Value) -> Option<Rational> {
    v.as_str().and_then(|s| s.parse().ok())
}

/// s + (|s| + 1) * f: a change of relative size f.
fn nudge(s: &str, f: &Rational) -> String {
    let x = q(s);
    let d = Rational::from(x.clone().abs() + 1u32) * f;
    (x + d).to_string()
}

fn at<'a>(v: &'a mut Value, ptr: &str) -> &'a mut Value {
    v.pointer_mut(ptr).unwrap_or_else(|| panic!("no {ptr} in the certificate"))
}

fn arr_mut<'a>(v: &'a mut Value, ptr: &str) -> &'a mut Vec<Value> {
    at(v, ptr).as_array_mut().unwrap_or_else(|| panic!("{ptr} is not an array"))
}

/// The mutants of one certificate: a name "group: detail" (survivors are reported by group) and
/// the change.
#[derive(Default)]
struct Mutants(Vec<(String, Mutate)>);

impl Mutants {
    fn add(&mut self, name: impl Into<String>, f: impl Fn(&mut Value) + Send + Sync + 'static) {
        self.0.push((name.into(), Box::new(f)));
    }
    fn set(&mut self, name: impl Into<String>, ptr: &str, new: Value) {
        let p = ptr.to_string();
        self.add(name, move |v| *at(v, &p) = new.clone());
    }
    /// A rational field bumped by (|x|+1)/1024, negated (if not 0) and zeroed (if not 0).
    fn numbers(&mut self, group: &str, orig: &Value, ptr: &str) {
        let s = orig.pointer(ptr).and_then(|x| x.as_str()).unwrap_or_else(|| panic!("{ptr}: not a string"));
        self.set(format!("{group}: {ptr} bumped"), ptr, json!(nudge(s, &Rational::from((1, 1024)))));
        if q(s) != 0 {
            self.set(format!("{group}: {ptr} negated"), ptr, json!((-q(s)).to_string()));
            self.set(format!("{group}: {ptr} zeroed"), ptr, json!("0"));
        }
    }
    /// An unsigned integer field +1 and, if positive, -1.
    fn counts(&mut self, group: &str, orig: &Value, ptr: &str) {
        let n = orig.pointer(ptr).and_then(|x| x.as_u64()).unwrap_or_else(|| panic!("{ptr}: not a count"));
        self.set(format!("{group}: {ptr} +1"), ptr, json!(n + 1));
        if n > 0 {
            self.set(format!("{group}: {ptr} -1"), ptr, json!(n - 1));
        }
    }
    fn remove(&mut self, name: impl Into<String>, ptr: &str, i: usize) {
        let p = ptr.to_string();
        self.add(name, move |v| {
            arr_mut(v, &p).remove(i);
        });
    }
    fn duplicate(&mut self, name: impl Into<String>, ptr: &str, i: usize) {
        let p = ptr.to_string();
        self.add(name, move |v| {
            let a = arr_mut(v, &p);
            let x = a[i].clone();
            a.insert(i, x);
        });
    }
    fn swap(&mut self, name: impl Into<String>, ptr: &str, i: usize, j: usize) {
        let p = ptr.to_string();
        self.add(name, move |v| arr_mut(v, &p).swap(i, j));
    }
    /// About one mutant in `stride`, chosen by a fixed hash of its position (deterministic; not
    /// every `stride`-th, which would always pick the same variant of a pair such as +w/4, -w/4).
    fn every(self, stride: usize) -> Mutants {
        let keep = |i: usize| ((i as u64 + 1).wrapping_mul(0x9E37_79B9_7F4A_7C15) >> 40) % stride.max(1) as u64 == 0;
        Mutants(self.0.into_iter().enumerate().filter(|(i, _)| keep(*i)).map(|(_, m)| m).collect())
    }
}

/// How a mutant's claim compares with the original's.
enum Cmp {
    Same,
    /// Still proven and implied by what the checker proved: the reason.
    Weaker(&'static str),
    Different,
}

struct Outcome {
    name: String,
    total: usize,
    rejected: usize,
    /// Mutants of fields the checker reads (not descriptive), and how many of them were refused.
    read: usize,
    read_rejected: usize,
    survivors: Vec<String>,
    weaker: Vec<String>,
    defects: Vec<String>,
}

impl Outcome {
    fn kill_rate(&self) -> f64 {
        self.rejected as f64 / self.total.max(1) as f64
    }
    fn read_kill_rate(&self) -> f64 {
        self.read_rejected as f64 / self.read.max(1) as f64
    }
}

/// A mutant of a field the checker does not read or that is optional text for people (its group
/// says so): expected to survive, not counted in the kill rate that is bounded.
fn descriptive(name: &str) -> bool {
    let g = group(name);
    g.contains("not read") || g.contains("descriptive") || g.contains("optional")
}

/// Group of a mutant name: the text before ": ".
fn group(name: &str) -> &str {
    name.split(": ").next().unwrap_or(name)
}

fn run(name: &str, orig: &Value, ms: Mutants, cmp: fn(&Value, &Value) -> Cmp) -> Outcome {
    let t = std::time::Instant::now();
    verify_value(orig).unwrap_or_else(|e| panic!("{name}: the original does not verify: {e}"));
    assert!(matches!(cmp(orig, orig), Cmp::Same), "{name}: the claim of the original is not read");
    let results: Vec<(String, Result<String, String>, Cmp)> = ms
        .0
        .par_iter()
        .map(|(desc, f)| {
            let mut v = orig.clone();
            f(&mut v);
            assert!(v != *orig, "{name}: mutant {desc} changed nothing");
            let r = std::panic::catch_unwind(|| verify_value(&v)).unwrap_or_else(|_| panic!("{name}: the checker panicked on mutant {desc}"));
            (desc.clone(), r.map_err(|e| e.to_string()), cmp(orig, &v))
        })
        .collect();
    let mut o = Outcome { name: name.into(), total: results.len(), rejected: 0, read: 0, read_rejected: 0, survivors: vec![], weaker: vec![], defects: vec![] };
    for (desc, r, c) in results {
        if !descriptive(&desc) {
            o.read += 1;
            o.read_rejected += usize::from(r.is_err());
        }
        match (r, c) {
            (Err(e), _) => {
                o.rejected += 1;
                // MUTATION_REASONS=1 prints why each mutant was refused.
                if std::env::var_os("MUTATION_REASONS").is_some() {
                    eprintln!("  rejected {desc}: {e}");
                }
            }
            (Ok(_), Cmp::Same) => o.survivors.push(desc),
            (Ok(_), Cmp::Weaker(why)) => o.weaker.push(format!("{desc} ({why})")),
            (Ok(s), Cmp::Different) => o.defects.push(format!("{desc}: accepted with a different claim: {s}")),
        }
    }
    eprintln!(
        "{name}: {} mutants, {} rejected ({:.1}%; of the {} mutants of read fields {:.1}%), {} survivors with the same claim, {} with a weaker proven claim, {} accepted with a different claim ({:.1} s wall)",
        o.total,
        o.rejected,
        100.0 * o.kill_rate(),
        o.read,
        100.0 * o.read_kill_rate(),
        o.survivors.len(),
        o.weaker.len(),
        o.defects.len(),
        t.elapsed().as_secs_f64()
    );
    let mut groups: Vec<(&str, usize)> = Vec::new();
    for s in &o.survivors {
        match groups.iter_mut().find(|(g, _)| *g == group(s)) {
            Some(e) => e.1 += 1,
            None => groups.push((group(s), 1)),
        }
    }
    for (g, n) in &groups {
        eprintln!("  survivors (same claim), {g}: {n}");
    }
    for s in &o.survivors {
        eprintln!("    {s}");
    }
    for s in o.weaker.iter().chain(&o.defects) {
        eprintln!("  {s}");
    }
    o
}

/// No accepted mutant with a different claim, and at least `min_rate` of the mutants of read
/// fields rejected.
fn check(o: &Outcome, min_rate: f64) {
    assert!(o.defects.is_empty(), "{}: accepted mutants with a different claim:\n{}", o.name, o.defects.join("\n"));
    assert!(o.read_kill_rate() >= min_rate, "{}: kill rate {:.3} (mutants of read fields) below {min_rate}", o.name, o.read_kill_rate());
}

fn cmp_by<T: PartialEq>(claim: fn(&Value) -> Option<T>) -> impl Fn(&Value, &Value) -> Cmp {
    move |a, b| if claim(a) == claim(b) { Cmp::Same } else { Cmp::Different }
}

// ---------------------------------------------------------------------------------------------
// Polynomials of a certificate (DV factors, slice projection).

const U: [&str; 3] = ["u1", "u2", "u3"];

fn poly_at(v: &Value, ptr: &str, names: &[&str]) -> MPoly {
    parse_poly(v.pointer(ptr).and_then(|x| x.as_str()).unwrap(), names).unwrap()
}

/// p with term k (in the polynomial's own order) replaced by `f(coefficient)`, or dropped.
fn edit_term(p: &MPoly, k: usize, f: Option<fn(&Rational) -> Rational>) -> MPoly {
    MPoly::from_terms(
        p.nvars(),
        p.terms().enumerate().filter_map(|(i, (e, c))| {
            if i != k {
                Some((e.clone(), c.clone()))
            } else {
                f.map(|f| (e.clone(), f(c)))
            }
        }),
    )
}

/// c + 1, or c + 2 where c + 1 = 0: the coefficient changes and the term stays.
fn coeff_plus_one(c: &Rational) -> Rational {
    let d = Rational::from(c + 1u32);
    if d == 0 { Rational::from(c + 2u32) } else { d }
}

/// First, middle and last index of n items (deduplicated).
fn spread(n: usize) -> Vec<usize> {
    let mut v = vec![0, n / 2, n.saturating_sub(1)];
    v.dedup();
    v
}

// ---------------------------------------------------------------------------------------------
// DV (rps3/dv/1). Claim: (om, g, h, poly).

fn dv_claim(v: &Value) -> Option<(i64, Rational, Rational, MPoly)> {
    Some((v["om"].as_i64()?, rat(&v["g"])?, rat(&v["h"])?, parse_poly(v["poly"].as_str()?, &U).ok()?))
}

/// The DV with `factors` in place of its own, `poly` recomputed as their primitive product and
/// the irreducibility witnesses `witnesses` (a consistent change: step 1 of the checker passes).
fn set_factors(v: &mut Value, factors: &[MPoly], witnesses: Vec<Value>) {
    let mut prod = MPoly::one(3);
    for f in factors {
        prod = &prod * f;
    }
    v["poly"] = json!(prod.primitive_part().to_string_with(&U));
    v["factors"] = json!(factors.iter().map(|f| f.to_string_with(&U)).collect::<Vec<_>>());
    v["irreducibility_witnesses"] = json!(witnesses);
}

fn dv_mutants(orig: &Value) -> Mutants {
    let mut m = Mutants::default();
    let om = orig["om"].as_u64().unwrap();
    for new in [3 - om, 0, 3] {
        m.set(format!("header: om {new}"), "/om", json!(new));
    }
    m.set("header: schema rps3/dv/2", "/schema", json!("rps3/dv/2"));
    m.swap("header: vars swapped", "/vars", 1, 2);
    for f in ["/g", "/h"] {
        m.numbers("header", orig, f);
    }
    // The claimed polynomial: one coefficient changed, one term dropped, scaled, negated.
    let poly = poly_at(orig, "/poly", &U);
    for k in spread(poly.num_terms()) {
        let (a, b) = (edit_term(&poly, k, Some(coeff_plus_one)), edit_term(&poly, k, None));
        m.set(format!("poly: term {k} coefficient +1"), "/poly", json!(a.to_string_with(&U)));
        m.set(format!("poly: term {k} dropped"), "/poly", json!(b.to_string_with(&U)));
    }
    m.set("poly: scaled by 2", "/poly", json!(poly.scale(&Rational::from(2)).to_string_with(&U)));
    m.set("poly: negated", "/poly", json!(poly.scale(&Rational::from(-1)).to_string_with(&U)));
    // Factors: alone (step 1 catches it) and consistently with poly (the proof steps must).
    let factors: Vec<MPoly> = (0..orig["factors"].as_array().unwrap().len()).map(|i| poly_at(orig, &format!("/factors/{i}"), &U)).collect();
    let wits: Vec<Value> = orig["irreducibility_witnesses"].as_array().unwrap().clone();
    for (i, f) in factors.iter().enumerate() {
        let alone = edit_term(f, 0, Some(coeff_plus_one));
        m.set(format!("factor alone: factor {i} term 0 coefficient +1"), &format!("/factors/{i}"), json!(alone.to_string_with(&U)));
        for k in spread(f.num_terms()) {
            for (what, g) in [("coefficient +1", edit_term(f, k, Some(coeff_plus_one))), ("dropped", edit_term(f, k, None))] {
                let mut fs = factors.clone();
                fs[i] = g;
                let w = wits.clone();
                m.add(format!("factor consistent: factor {i} term {k} {what}, poly recomputed"), move |v| set_factors(v, &fs, w.clone()));
            }
        }
        let mut fs = factors.clone();
        fs[i] = f.scale(&Rational::from(-1));
        let w = wits.clone();
        m.add(format!("factor consistent: factor {i} negated"), move |v| set_factors(v, &fs, w.clone()));
        let mut fs = factors.clone();
        fs.push(f.clone());
        let mut w = wits.clone();
        w.push(wits[i].clone());
        m.add(format!("factor consistent: factor {i} repeated (poly times it)"), move |v| set_factors(v, &fs, w.clone()));
    }
    if factors.len() > 1 {
        m.swap("factor: factors reordered (witnesses not)", "/factors", 0, 1);
        // The last factor dropped everywhere it is named: poly, witnesses, planes, surfaces.
        let n = factors.len() - 1;
        let (fs, w) = (factors[..n].to_vec(), wits[..n].to_vec());
        m.add(format!("factor consistent: factor {n} dropped everywhere (its plane given to factor 0)"), move |v| {
            set_factors(v, &fs, w.clone());
            for p in arr_mut(v, "/checks/membership/vertical/planes") {
                p["factor"] = json!(0);
            }
            arr_mut(v, "/checks/membership/surfaces").retain(|s| s["factor"].as_u64() != Some(n as u64));
        });
    }
    // A spurious linear factor u1 - 7 (irreducible, content 1) with a surface witness copied
    // from each existing one: minimality (a surface witness per factor) must refuse it.
    let nf = factors.len();
    for s in 0..orig["checks"]["membership"]["surfaces"].as_array().unwrap().len() {
        let mut fs = factors.clone();
        fs.push(parse_poly("u1 - 7", &U).unwrap());
        let mut w = wits.clone();
        w.push(json!({"main_var": 0, "point": [0, 0, 0], "prime": 3, "degree": 1, "constant_coefficient": 1, "content_steps": []}));
        m.add(format!("factor consistent: spurious factor u1 - 7 added, surface witness {s} copied for it"), move |v| {
            set_factors(v, &fs, w.clone());
            let a = arr_mut(v, "/checks/membership/surfaces");
            let mut c = a[s].clone();
            c["factor"] = json!(nf);
            a.push(c);
        });
    }
    // Irreducibility witnesses.
    for (i, w) in wits.iter().enumerate() {
        let p = format!("/irreducibility_witnesses/{i}");
        let mv = w["main_var"].as_u64().unwrap();
        m.set(format!("irreducibility: witness {i} main_var changed"), &format!("{p}/main_var"), json!((mv + 1) % 3));
        m.set(format!("irreducibility: witness {i} main_var out of range"), &format!("{p}/main_var"), json!(3));
        for k in 0..3 {
            let x = w["point"][k].as_i64().unwrap();
            m.set(format!("irreducibility: witness {i} point[{k}] +1"), &format!("{p}/point/{k}"), json!(x + 1));
        }
        m.add(format!("irreducibility: witness {i} point entry dropped"), {
            let p = p.clone();
            move |v| {
                arr_mut(v, &format!("{p}/point")).pop();
            }
        });
        let pr = w["prime"].as_u64().unwrap();
        m.set(format!("irreducibility: witness {i} prime +2"), &format!("{p}/prime"), json!(pr + 2));
        m.set(format!("irreducibility: witness {i} prime -> 9"), &format!("{p}/prime"), json!(9));
        m.set(format!("irreducibility: witness {i} prime -> 2"), &format!("{p}/prime"), json!(2));
        m.counts("irreducibility (degree, not read)", orig, &format!("{p}/degree"));
        match w["constant_coefficient"].as_u64() {
            Some(j) => {
                m.set(format!("irreducibility: witness {i} constant_coefficient changed"), &format!("{p}/constant_coefficient"), json!(j.saturating_sub(1)));
                m.set(format!("irreducibility: witness {i} constant_coefficient out of range"), &format!("{p}/constant_coefficient"), json!(99));
                m.set(format!("irreducibility: witness {i} constant_coefficient removed"), &format!("{p}/constant_coefficient"), Value::Null);
            }
            None => m.set(format!("irreducibility: witness {i} constant_coefficient 0 claimed"), &format!("{p}/constant_coefficient"), json!(0)),
        }
        let steps = w["content_steps"].as_array().unwrap();
        for (j, st) in steps.iter().enumerate() {
            let sp = format!("{p}/content_steps/{j}");
            let var = st["var"].as_u64().unwrap();
            m.set(format!("content step: witness {i} step {j} var changed"), &format!("{sp}/var"), json!(if var == 1 { 2 } else { 1 }));
            for k in 0..3 {
                let x = st["point"][k].as_i64().unwrap();
                m.set(format!("content step: witness {i} step {j} point[{k}] +1"), &format!("{sp}/point/{k}"), json!(x + 1));
            }
            let spr = st["prime"].as_u64().unwrap();
            m.set(format!("content step: witness {i} step {j} prime +2"), &format!("{sp}/prime"), json!(spr + 2));
            m.set(format!("content step: witness {i} step {j} prime -> 15"), &format!("{sp}/prime"), json!(15));
            m.counts("content step", orig, &format!("{sp}/keeper"));
            m.set(format!("content step: witness {i} step {j} keeper out of range"), &format!("{sp}/keeper"), json!(99));
            m.remove(format!("content step: witness {i} step {j} dropped"), &format!("{p}/content_steps"), j);
        }
    }
    if wits.len() > 1 {
        m.swap("irreducibility: witnesses reordered", "/irreducibility_witnesses", 0, 1);
    }
    // The dominant-component proof.
    let d = "/checks/membership/dominant";
    let dom = &orig["checks"]["membership"]["dominant"];
    if nf > 1 {
        m.set("dominant: factor index changed", &format!("{d}/factor"), json!((dom["factor"].as_u64().unwrap() + 1) % nf as u64));
    }
    m.set(format!("dominant: factor index out of range"), &format!("{d}/factor"), json!(nf));
    m.counts("dominant", orig, &format!("{d}/bounds/lc_exponent"));
    let cb = dom["bounds"]["coefficient_bound"].as_str().unwrap();
    m.set("dominant: coefficient_bound +1", &format!("{d}/bounds/coefficient_bound"), json!((q(cb) + 1u32).to_string()));
    m.set("dominant: coefficient_bound halved", &format!("{d}/bounds/coefficient_bound"), json!((q(cb) / 2u32).floor().to_string()));
    m.counts("dominant (not read)", orig, &format!("{d}/bounds/coefficient_bound_bits"));
    m.counts("dominant (not read)", orig, &format!("{d}/bounds/degrees/0"));
    m.counts("dominant", orig, &format!("{d}/grid_degree"));
    m.counts("dominant (not read)", orig, &format!("{d}/grid_points_per_prime"));
    let np = dom["primes"].as_array().unwrap().len();
    let p0 = dom["primes"][0].as_u64().unwrap();
    m.remove("dominant: last prime dropped", &format!("{d}/primes"), np - 1);
    m.duplicate("dominant: first prime repeated", &format!("{d}/primes"), 0);
    m.set("dominant: first prime -> p - 1 (even)", &format!("{d}/primes/0"), json!(p0 - 1));
    m.set("dominant: first prime -> 1000003 (< 2^20)", &format!("{d}/primes/0"), json!(1_000_003u64));
    m.add("dominant (order not read): primes reversed", move |v| arr_mut(v, &format!("{d}/primes")).reverse());
    m.set("dominant (not read): ok false", &format!("{d}/ok"), json!(false));
    m.set("dominant (not read): statement changed", &format!("{d}/statement"), json!("nothing"));
    m.set("dominant (not read): symmetries emptied", &format!("{d}/symmetries"), json!([]));
    // Vertical components.
    let vt = "/checks/membership/vertical";
    let planes = orig["checks"]["membership"]["vertical"]["planes"].as_array().unwrap().clone();
    for (i, p) in planes.iter().enumerate() {
        m.remove(format!("vertical: plane {i} dropped"), &format!("{vt}/planes"), i);
        m.set(format!("vertical: plane {i} factor changed"), &format!("{vt}/planes/{i}/factor"), json!((p["factor"].as_u64().unwrap() + 1) % nf as u64));
        m.set(format!("vertical: plane {i} variable q2"), &format!("{vt}/planes/{i}/variable"), json!("q2"));
    }
    m.add("vertical: plane q3 added (factor 0)", move |v| arr_mut(v, &format!("{vt}/planes")).push(json!({"variable": "q3", "factor": 0})));
    m.set("vertical (not read): ok false", &format!("{vt}/ok"), json!(false));
    // Surface witnesses.
    let ss = "/checks/membership/surfaces";
    let surfaces = orig["checks"]["membership"]["surfaces"].as_array().unwrap().clone();
    for (i, s) in surfaces.iter().enumerate() {
        let sp = format!("{ss}/{i}");
        if nf > 1 {
            m.set(format!("surface: {i} factor changed"), &format!("{sp}/factor"), json!((s["factor"].as_u64().unwrap() + 1) % nf as u64));
        }
        m.set(format!("surface: {i} factor out of range"), &format!("{sp}/factor"), json!(nf));
        let other = if s["kind"] == "dominant" { "plane" } else { "dominant" };
        m.set(format!("surface: {i} kind -> {other}"), &format!("{sp}/kind"), json!(other));
        m.numbers("surface", orig, &format!("{sp}/q0/0"));
        // Another point of the sphere: the coordinates rotated.
        let mut q0: Vec<Value> = s["q0"].as_array().unwrap().clone();
        q0.rotate_left(1);
        m.set(format!("surface: {i} q0 rotated (still on the sphere)"), &format!("{sp}/q0"), json!(q0));
        if s["z0"].is_string() {
            m.numbers("surface", orig, &format!("{sp}/z0"));
        }
        for rows in [[0, 2], [1, 2], [0, 0]] {
            m.set(format!("surface: {i} minor_rows -> {rows:?}"), &format!("{sp}/minor_rows"), json!(rows));
        }
        m.remove(format!("surface: {i} dropped"), ss, i);
        m.duplicate(format!("surface (duplicate of a checked one): {i} duplicated"), ss, i);
    }
    // Fields the checker does not read (descriptive; reported, not counted as claims).
    m.counts("descriptive (not read)", orig, "/degree");
    m.counts("descriptive (not read)", orig, "/terms");
    m.set("descriptive (not read): checks.ok false", "/checks/ok", json!(false));
    m.set("descriptive (not read): checks.failures", "/checks/failures", json!(["a failure"]));
    m.counts("descriptive (not read)", orig, "/checks/exact_points");
    m.counts("descriptive (not read)", orig, "/lift/weighted_degree");
    m.set("descriptive (not read): kind changed", "/kind", json!("rps3-dv-other"));
    m.set("descriptive (not read): poly_abc changed", "/poly_abc", json!("a"));
    m.set("descriptive (not read): irreducibility text changed", "/irreducibility/0", json!("not irreducible"));
    m.set("descriptive (not read): variables_meaning changed", "/variables_meaning", json!("u_i = rho_i, design g = 2"));
    m
}

fn dv(name: &str, stride: usize) -> Outcome {
    let orig = load(name);
    let ms = dv_mutants(&orig).every(stride);
    run(name, &orig, ms, |a, b| cmp_by(dv_claim)(a, b))
}

#[test]
fn dv_om2_mutants_are_rejected_or_prove_the_same_claim() {
    check(&dv("dv_om2.json", 1), 0.75);
}

#[test]
fn dv_om1_mutants_are_rejected_or_prove_the_same_claim() {
    check(&dv("dv_om1.json", 2), 0.75);
}

#[test]
#[ignore = "every DV mutant of OM1 (about two minutes)"]
fn dv_om1_full_mutation_run() {
    check(&dv("dv_om1.json", 1), 0.75);
}

// ---------------------------------------------------------------------------------------------
// Slice (rps3/slice/1). Claim: (om, g, h, fixed, its length, per-cell counts, regions).

type SliceBase = (i64, Rational, Rational, String, Rational, Vec<Option<u64>>);
type Regions = BTreeSet<(u64, BTreeSet<u64>)>;

fn slice_base(v: &Value) -> Option<SliceBase> {
    let fixed = v["fixed"].as_str()?.to_string();
    let counts = v["cells"].as_array()?.iter().map(|c| c["count"].as_u64()).collect();
    Some((v["om"].as_i64()?, rat(&v["g"])?, rat(&v["h"])?, fixed.clone(), rat(&v[fixed.as_str()])?, counts))
}

fn slice_regions(v: &Value) -> Option<Regions> {
    v["regions"]
        .as_array()?
        .iter()
        .map(|r| Some((r["count"].as_u64()?, r["cells"].as_array()?.iter().map(|c| c.as_u64()).collect::<Option<BTreeSet<u64>>>()?)))
        .collect()
}

/// Same header and counts, and the mutant's regions split the original's: every mutant region
/// lies in an original one of its count, and together they hold the same cells.
fn slice_cmp(a: &Value, b: &Value) -> Cmp {
    if slice_base(a).is_none() || slice_base(a) != slice_base(b) {
        return Cmp::Different;
    }
    let (Some(ra), Some(rb)) = (slice_regions(a), slice_regions(b)) else { return Cmp::Different };
    if ra == rb {
        return Cmp::Same;
    }
    let all = |r: &Regions| r.iter().flat_map(|(_, c)| c.iter().copied()).collect::<BTreeSet<u64>>();
    let refines = rb.iter().all(|(n, cs)| ra.iter().any(|(m, big)| m == n && cs.is_subset(big)));
    if refines && all(&ra) == all(&rb) {
        Cmp::Weaker("a region split into parts, each proven connected: maximality is not claimed")
    } else {
        Cmp::Different
    }
}

/// An isolating interval {lo, hi} at `ptr`: narrowed from below by a quarter width (may still
/// isolate) and shifted up by its width (moved).
fn interval_mutants(m: &mut Mutants, group: &str, orig: &Value, ptr: &str) {
    let x = orig.pointer(ptr).unwrap();
    if let Some(e) = x.get("exact").and_then(|e| e.as_str()) {
        m.set(format!("{group}: {ptr} exact value bumped"), &format!("{ptr}/exact"), json!(nudge(e, &Rational::from((1, 1024)))));
        return;
    }
    let (lo, hi) = (q(x["lo"].as_str().unwrap()), q(x["hi"].as_str().unwrap()));
    let w = Rational::from(&hi - &lo);
    m.set(format!("{group}: {ptr} narrowed by w/4 from below"), &format!("{ptr}/lo"), json!((lo.clone() + Rational::from(&w / 4u32)).to_string()));
    m.set(format!("{group}: {ptr} moved up by its width"), ptr, json!({"lo": hi.to_string(), "hi": Rational::from(&hi + &w).to_string()}));
}

fn slice_mutants(orig: &Value) -> Mutants {
    let mut m = Mutants::default();
    let om = orig["om"].as_u64().unwrap();
    m.set(format!("header: om {}", 3 - om), "/om", json!(3 - om));
    m.set("header: schema rps3/slice/2", "/schema", json!("rps3/slice/2"));
    for f in ["/g", "/h"] {
        m.numbers("header", orig, f);
    }
    let fixed = orig["fixed"].as_str().unwrap().to_string();
    m.numbers("header", orig, &format!("/{fixed}"));
    m.set("header: fixed rho2 (rho2 absent)", "/fixed", json!("rho2"));
    m.add("header: fixed rho2 with rho2 = rho1", {
        let fixed = fixed.clone();
        move |v| {
            v["rho2"] = v[fixed.as_str()].clone();
            v["fixed"] = json!("rho2");
        }
    });
    m.swap("header: vars swapped", "/vars", 0, 1);
    for e in 0..4 {
        let s = orig["box"][e].as_str().unwrap();
        for (what, f) in [("shrunk by 1/64", Rational::from((63, 64))), ("grown by 1/64", Rational::from((65, 64)))] {
            let f = if e % 2 == 0 { f.recip() } else { f };
            m.set(format!("box: [{e}] {what}"), &format!("/box/{e}"), json!(Rational::from(q(s) * &f).to_string()));
        }
    }
    m.swap("box: lo and hi of x swapped", "/box", 0, 1);
    // The DV the slice rests on.
    m.set("dv: dv_certificate of the other mode", "/dv_certificate", load(&format!("dv_om{}.json", 3 - om)));
    m.add("dv: dv_certificate removed", |v| {
        v.as_object_mut().unwrap().remove("dv_certificate");
    });
    let dvp = poly_at(orig, "/dv_certificate/poly", &U);
    let dv_changed = edit_term(&dvp, 1, Some(coeff_plus_one)).to_string_with(&U);
    m.set("dv: dv_certificate poly coefficient +1", "/dv_certificate/poly", json!(dv_changed));
    let vars: Vec<&str> = orig["vars"].as_array().unwrap().iter().map(|x| x.as_str().unwrap()).collect();
    let sp = poly_at(orig, "/slice_poly", &vars);
    for k in spread(sp.num_terms()) {
        m.set(format!("slice_poly: term {k} coefficient +1"), "/slice_poly", json!(edit_term(&sp, k, Some(coeff_plus_one)).to_string_with(&vars)));
        m.set(format!("slice_poly: term {k} dropped"), "/slice_poly", json!(edit_term(&sp, k, None).to_string_with(&vars)));
    }
    m.set("slice_poly: negated", "/slice_poly", json!(sp.scale(&Rational::from(-1)).to_string_with(&vars)));
    let pr = poly_at(orig, "/projection", &["x"]);
    m.set("projection (up to a constant): scaled by 3", "/projection", json!(pr.scale(&Rational::from(3)).to_string_with(&["x"])));
    m.set("projection (up to a constant): negated", "/projection", json!(pr.scale(&Rational::from(-1)).to_string_with(&["x"])));
    for k in spread(pr.num_terms()) {
        m.set(format!("projection: term {k} coefficient +1"), "/projection", json!(edit_term(&pr, k, Some(coeff_plus_one)).to_string_with(&["x"])));
        m.set(format!("projection: term {k} dropped"), "/projection", json!(edit_term(&pr, k, None).to_string_with(&["x"])));
    }
    // Critical values.
    let ncrit = orig["critical"].as_array().unwrap().len();
    for k in 0..ncrit {
        interval_mutants(&mut m, "critical", orig, &format!("/critical/{k}"));
        m.remove(format!("critical: {k} dropped"), "/critical", k);
        m.duplicate(format!("critical: {k} duplicated"), "/critical", k);
    }
    m.swap("critical: 0 and 1 swapped", "/critical", 0, 1);
    // Columns: sample, sections, cell lists.
    let cols = orig["columns"].as_array().unwrap();
    for (c, col) in cols.iter().enumerate() {
        let p = format!("/columns/{c}");
        let next = &cols[(c + 1) % cols.len()]["sample_rho"];
        m.set(format!("column: {c} sample moved to the next column's"), &format!("{p}/sample_rho"), next.clone());
        m.set(format!("column: {c} sample nudged (cells keep theirs)"), &format!("{p}/sample_rho"), json!(nudge(col["sample_rho"].as_str().unwrap(), &Rational::from((1, 1 << 20)))));
        let ns = col["sections"].as_array().unwrap().len();
        for s in spread(ns).into_iter().filter(|_| ns > 0) {
            interval_mutants(&mut m, "section", orig, &format!("{p}/sections/{s}"));
            m.remove(format!("section: column {c} section {s} dropped"), &format!("{p}/sections"), s);
            m.duplicate(format!("section: column {c} section {s} duplicated"), &format!("{p}/sections"), s);
        }
        if ns > 0 {
            m.swap(format!("column: {c} first two cells swapped"), &format!("{p}/cells"), 0, 1);
        }
        m.set(format!("column: {c} cell id out of range"), &format!("{p}/cells/0"), json!(99));
    }
    // Cells.
    let cells = orig["cells"].as_array().unwrap();
    let n = cells.len();
    for id in [0usize, 4, 9, 14, 18, 20].into_iter().filter(|&i| i < n) {
        let p = format!("/cells/{id}");
        // The neighbour in the same column (the cell above, else below).
        let col = cells[id]["column"].as_u64().unwrap() as usize;
        let ids: Vec<usize> = cols[col]["cells"].as_array().unwrap().iter().map(|x| x.as_u64().unwrap() as usize).collect();
        let k = ids.iter().position(|&x| x == id).unwrap();
        if ids.len() > 1 {
            let nb = if k + 1 < ids.len() { ids[k + 1] } else { ids[k - 1] };
            m.set(format!("cell: {id} sample moved into cell {nb}"), &format!("{p}/sample"), cells[nb]["sample"].clone());
            m.add(format!("cell: {id} sample, certificate and count taken from cell {nb}"), move |v| {
                for f in ["sample", "certificate", "count"] {
                    v["cells"][id][f] = v["cells"][nb][f].clone();
                }
            });
        }
        let sy = cells[id]["sample"][1].as_str().unwrap();
        m.set(format!("cell: {id} sample nudged inside its cell (certificate kept)"), &format!("{p}/sample/1"), json!(nudge(sy, &Rational::from((1, 1 << 20)))));
        m.counts("cell", orig, &format!("{p}/count"));
        m.set(format!("cell: {id} count null"), &format!("{p}/count"), Value::Null);
        let poses = cells[id]["certificate"]["claim"]["poses"].as_u64().unwrap();
        m.add(format!("cell: {id} count and certificate claim +2 solutions"), move |v| {
            v["cells"][id]["count"] = json!(poses + 1);
            let c = &mut v["cells"][id]["certificate"]["claim"];
            c["poses"] = json!(poses + 1);
            c["real_solutions"] = json!(2 * poses + 2);
        });
        m.add(format!("cell: {id} certificate removed"), move |v| {
            v["cells"][id].as_object_mut().unwrap().remove("certificate");
        });
        m.set(format!("cell: {id} id changed"), &format!("{p}/id"), json!((id + 1) % n));
        m.add(format!("cell: {id} certificate of another cell"), move |v| v["cells"][id]["certificate"] = v["cells"][(id + 1) % n]["certificate"].clone());
        m.set(format!("cell (descriptive): {id} description changed"), &format!("{p}/description"), json!("anywhere"));
        m.add(format!("cell (descriptive): {id} sample_poses removed"), move |v| {
            v["cells"][id].as_object_mut().unwrap().remove("sample_poses");
        });
    }
    m.remove("cell: last cell dropped", "/cells", n - 1);
    m.remove("cell: cell 3 dropped", "/cells", 3);
    // Adjacencies.
    let adjs = orig["adjacencies"].as_array().unwrap();
    let na = adjs.len();
    for k in [0usize, 2, 7, na / 2, na - 4, na - 1] {
        let p = format!("/adjacencies/{k}");
        let a = &adjs[k];
        m.remove(format!("adjacency: {k} dropped"), "/adjacencies", k);
        m.duplicate(format!("adjacency (duplicate of a checked one): {k} duplicated"), "/adjacencies", k);
        m.swap(format!("adjacency: {k} cells swapped"), &format!("{p}/cells"), 0, 1);
        let cb = a["cells"][1].as_u64().unwrap();
        m.set(format!("adjacency: {k} second cell changed"), &format!("{p}/cells/1"), json!((cb + 1) % n as u64));
        if a["kind"] == "section" {
            m.counts("adjacency", orig, &format!("{p}/section"));
            m.counts("adjacency", orig, &format!("{p}/column"));
        } else {
            m.counts("adjacency", orig, &format!("{p}/critical"));
            m.numbers("adjacency path", orig, &format!("{p}/y"));
            m.set(format!("adjacency path: {k} x0 moved to x1"), &format!("{p}/x/0"), a["x"][1].clone());
            m.set(format!("adjacency path: {k} x1 moved to x0"), &format!("{p}/x/1"), a["x"][0].clone());
            m.set(format!("adjacency: {k} kind section"), &format!("{p}/kind"), json!("section"));
        }
    }
    // Added adjacencies: non-consecutive cells of one column, and a path across two sectors.
    m.add("adjacency: section adjacency of cells 0 and 2 added", |v| arr_mut(v, "/adjacencies").push(json!({"kind": "section", "cells": [0, 2], "column": 0, "section": 0})));
    let a0 = adjs.iter().find(|a| a["kind"] == "path").unwrap().clone();
    m.add("adjacency: path adjacency to cell 7 (two sectors away) added", move |v| {
        let mut a = a0.clone();
        a["cells"][1] = json!(7);
        arr_mut(v, "/adjacencies").push(a);
    });
    // Regions.
    let regions = orig["regions"].as_array().unwrap().clone();
    m.add("region: regions 0 and 1 merged (different counts)", |v| {
        let r1 = v["regions"][1]["cells"].as_array().unwrap().clone();
        arr_mut(v, "/regions/0/cells").extend(r1);
        arr_mut(v, "/regions").remove(1);
    });
    for (r, reg) in regions.iter().enumerate() {
        let cs = reg["cells"].as_array().unwrap().clone();
        m.counts("region", orig, &format!("/regions/{r}/count"));
        m.remove(format!("region: {r} dropped"), "/regions", r);
        m.duplicate(format!("region: {r} duplicated"), "/regions", r);
        m.duplicate(format!("region: {r} first cell listed twice"), &format!("/regions/{r}/cells"), 0);
        m.remove(format!("region: {r} first cell removed"), &format!("/regions/{r}/cells"), 0);
        m.set(format!("region (id not read): {r} id changed"), &format!("/regions/{r}/id"), json!(reg["id"].as_u64().unwrap() + 10));
        m.add(format!("region: {r} first cell moved to the next region"), move |v| {
            let c = arr_mut(v, &format!("/regions/{r}/cells")).remove(0);
            let nr = (r + 1) % v["regions"].as_array().unwrap().len();
            arr_mut(v, &format!("/regions/{nr}/cells")).push(c);
        });
        if cs.len() > 2 {
            // Split in two along the listed order, and into {first, last} and the rest.
            for (what, part) in [("halves", cs[..cs.len() / 2].to_vec()), ("first and last vs the rest", vec![cs[0].clone(), cs[cs.len() - 1].clone()])] {
                let count = reg["count"].clone();
                m.add(format!("region split: {r} into {what}"), move |v| {
                    arr_mut(v, &format!("/regions/{r}/cells")).retain(|c| !part.contains(c));
                    arr_mut(v, "/regions").push(json!({"id": 99, "count": count.clone(), "cells": part.clone()}));
                });
            }
        }
    }
    // cells_with_solutions.
    m.remove("cells_with_solutions: first dropped", "/cells_with_solutions", 0);
    m.add("cells_with_solutions: a cell with 0 poses added", |v| arr_mut(v, "/cells_with_solutions").push(json!(20)));
    m.swap("cells_with_solutions: first two swapped", "/cells_with_solutions", 0, 1);
    // Descriptive fields (optional, not read).
    m.add("descriptive: cusps removed", |v| {
        v.as_object_mut().unwrap().remove("cusps");
    });
    m.set("descriptive: inconsistencies listed", "/inconsistencies", json!(["none"]));
    m.set("descriptive: column 0 sample_u changed", "/columns/0/sample_u", json!("1"));
    m
}

fn slice(name: &str, stride: usize) -> Outcome {
    let orig = load(name);
    run(name, &orig, slice_mutants(&orig).every(stride), slice_cmp)
}

#[test]
fn slice_om2_mutants_are_rejected_or_prove_the_same_claim() {
    check(&slice("slice_rho1_3_om2.json", 1), 0.8);
}

#[test]
#[ignore = "the larger OM1 slice (its cells have larger DKP certificates; minutes)"]
fn slice_om1_full_mutation_run() {
    check(&slice("slice_rho1_3_om1.json", 1), 0.8);
}

// ---------------------------------------------------------------------------------------------
// Path (rps3/path/1) and separation (rps3/path/separation/1).
// Claim of a path: (om, g, h, rho, the Table 1 names of the waypoints, claim); of a separation:
// (om, g, h, rho, the Table 1 names inside and outside, the claim text). Other labels are
// descriptive (never printed by the checker).

/// A label that names a Table 1 pose (what the checker proves), else None.
fn pose_name(label: &Value) -> Option<String> {
    let s = label.as_str()?;
    (s.len() == 2 && s.starts_with('P') && ('1'..='8').contains(&s.chars().nth(1)?)).then(|| s.to_string())
}

fn header(v: &Value) -> Option<(i64, Rational, Rational, Option<Vec<Rational>>)> {
    let rho = v["rho"].as_array().map(|a| a.iter().map(rat).collect::<Option<Vec<_>>>()).flatten();
    Some((v["om"].as_i64()?, rat(&v["g"])?, rat(&v["h"])?, rho))
}

/// Same except names turned into descriptive labels (or removed): a weaker claim.
fn names_cmp<T: PartialEq>(a: (T, Vec<Option<String>>), b: (T, Vec<Option<String>>)) -> Cmp {
    if a.0 != b.0 || a.1.len() != b.1.len() {
        return Cmp::Different;
    }
    if a.1 == b.1 {
        return Cmp::Same;
    }
    if a.1.iter().zip(&b.1).all(|(x, y)| x == y || y.is_none()) {
        Cmp::Weaker("a Table 1 name replaced by a descriptive label: the pose is no longer named")
    } else {
        Cmp::Different
    }
}

fn path_cmp(a: &Value, b: &Value) -> Cmp {
    let claim = |v: &Value| {
        let c = &v["claim"];
        (header(v), c["det_a_sign"].as_i64(), c["closed"].as_bool(), c["distinct_solutions"].as_u64())
    };
    let names = |v: &Value| v["waypoints"].as_array().map(|w| w.iter().map(|w| pose_name(&w["label"])).collect()).unwrap_or_default();
    names_cmp((claim(a), names(a)), (claim(b), names(b)))
}

fn separation_cmp(a: &Value, b: &Value) -> Cmp {
    let names = |v: &Value| vec![pose_name(&v["inside"]["label"]), pose_name(&v["outside"]["label"])];
    // An absent claim text is allowed (the checker states the claim itself): weaker only.
    let text_same = a.get("claim") == b.get("claim");
    match names_cmp((header(a), names(a)), (header(b), names(b))) {
        Cmp::Different => Cmp::Different,
        _ if !text_same && b.get("claim").is_some() => Cmp::Different,
        Cmp::Same if !text_same => Cmp::Weaker("the claim text removed (optional; the summary states the claim)"),
        c => c,
    }
}

/// A solution box (rows [lo, hi]) at `ptr`: each endpoint of `rows` moved by -+ width/4.
fn box_mutants(m: &mut Mutants, group: &str, orig: &Value, ptr: &str, rows: &[usize]) {
    for &r in rows {
        let lo = q(orig.pointer(&format!("{ptr}/{r}/0")).unwrap().as_str().unwrap());
        let hi = q(orig.pointer(&format!("{ptr}/{r}/1")).unwrap().as_str().unwrap());
        let w4 = Rational::from(&hi - &lo) / 4u32;
        for (e, base) in [(0, &lo), (1, &hi)] {
            for (what, val) in [("+w/4", Rational::from(base + &w4)), ("-w/4", Rational::from(base - &w4))] {
                m.set(format!("{group}: {ptr}/{r}/{e} {what}"), &format!("{ptr}/{r}/{e}"), json!(val.to_string()));
            }
        }
    }
}

fn rho_mutants(m: &mut Mutants, orig: &Value) {
    for i in 0..3 {
        m.numbers("header", orig, &format!("/rho/{i}"));
    }
    m.add("header: rho rotated", |v| arr_mut(v, "/rho").rotate_left(1));
}

fn path_mutants(orig: &Value) -> Mutants {
    let mut m = Mutants::default();
    let om = orig["om"].as_u64().unwrap();
    m.set(format!("header: om {}", 3 - om), "/om", json!(3 - om));
    m.set("header: schema separation", "/schema", json!("rps3/path/separation/1"));
    for f in ["/g", "/h"] {
        m.numbers("header", orig, f);
    }
    rho_mutants(&mut m, orig);
    m.set("header: coordinates text changed", "/coordinates", json!(["z", "q3", "q2"]));
    m.set("header: lift text changed", "/lift", json!("q4 = -sqrt(1 - q2^2 - q3^2)"));
    m.add("header (optional text): coordinates removed", |v| {
        v.as_object_mut().unwrap().remove("coordinates");
    });
    let wps = orig["waypoints"].as_array().unwrap();
    let nw = wps.len();
    for (k, w) in wps.iter().enumerate() {
        let p = format!("/waypoints/{k}");
        for c in 0..3 {
            let s = w["point"][c].as_str().unwrap();
            let tiny = nudge(s, &Rational::from((1, 1u64 << 40)));
            let big = nudge(s, &Rational::from((1, 16)));
            m.set(format!("waypoint: {k} point[{c}] moved by 2^-40"), &format!("{p}/point/{c}"), json!(tiny));
            m.set(format!("waypoint: {k} point[{c}] moved by 1/16"), &format!("{p}/point/{c}"), json!(big));
        }
        if w["solution_box"].is_array() {
            box_mutants(&mut m, "solution box", orig, &format!("{p}/solution_box"), &[0, 2]);
            m.set(format!("solution box: {k} removed"), &format!("{p}/solution_box"), Value::Null);
            let other = wps.iter().enumerate().find(|(j, o)| *j != k && o["solution_box"].is_array() && o["label"] != w["label"]).unwrap().1;
            m.set(format!("solution box: {k} replaced by {}'s", other["label"]), &format!("{p}/solution_box"), other["solution_box"].clone());
            let label = w["label"].as_str().unwrap();
            let other_name = if label == "P2" { "P3" } else { "P2" };
            m.set(format!("label: {k} {label} -> {other_name}"), &format!("{p}/label"), json!(other_name));
            m.set(format!("label: {k} {label} -> X{k} (descriptive)"), &format!("{p}/label"), json!(format!("X{k}")));
            m.set(format!("label: {k} {label} -> P9"), &format!("{p}/label"), json!("P9"));
        } else {
            m.set(format!("label (descriptive): {k} renamed"), &format!("{p}/label"), json!("M99"));
            m.set(format!("label: {k} -> P4 (no box)"), &format!("{p}/label"), json!("P4"));
            let named = wps.iter().find(|o| o["solution_box"].is_array()).unwrap();
            m.set(format!("solution box: {k} given {}'s box", named["label"]), &format!("{p}/solution_box"), named["solution_box"].clone());
        }
    }
    // The last waypoint repeats the first (closed path): its box and name dropped together.
    m.add("label: last waypoint's box and name removed (the first keeps them)", move |v| {
        v["waypoints"][nw - 1]["solution_box"] = Value::Null;
        v["waypoints"][nw - 1]["label"] = json!("end");
    });
    m.remove("waypoint: 1 dropped", "/waypoints", 1);
    m.duplicate("waypoint: 1 duplicated", "/waypoints", 1);
    m.swap("waypoint: 1 and 2 swapped", "/waypoints", 1, 2);
    for (k, s) in orig["segments"].as_array().unwrap().iter().enumerate() {
        let p = format!("/segments/{k}");
        m.counts("segment", orig, &format!("{p}/from"));
        m.set(format!("segment: {k} first sign flipped"), &format!("{p}/signs/0"), json!(-s["signs"][0].as_i64().unwrap()));
        let br = s["breaks"].as_array().unwrap();
        let nb = br.len();
        m.set(format!("break: segment {k} first break 0 -> 1/1024"), &format!("{p}/breaks/0"), json!("1/1024"));
        m.set(format!("break: segment {k} last break 1 -> 1023/1024"), &format!("{p}/breaks/{}", nb - 1), json!("1023/1024"));
        if nb > 2 {
            for i in spread(nb - 2).into_iter().map(|i| i + 1) {
                let mid = (q(br[i - 1].as_str().unwrap()) + q(br[i].as_str().unwrap())) / 2u32;
                m.set(format!("break: segment {k} break {i} moved halfway to the previous"), &format!("{p}/breaks/{i}"), json!(mid.to_string()));
                m.set(format!("break: segment {k} break {i} moved past the next"), &format!("{p}/breaks/{i}"), br[i + 1].clone());
                let pp = p.clone();
                m.add(format!("break: segment {k} break {i} dropped (with a sign)"), move |v| {
                    arr_mut(v, &format!("{pp}/breaks")).remove(i);
                    arr_mut(v, &format!("{pp}/signs")).pop();
                });
                let pp = p.clone();
                m.add(format!("break: segment {k} break {i} duplicated (with a sign)"), move |v| {
                    let b = arr_mut(v, &format!("{pp}/breaks"));
                    let x = b[i].clone();
                    b.insert(i, x);
                    arr_mut(v, &format!("{pp}/signs")).push(json!(1));
                });
            }
        }
    }
    m.remove("segment: last dropped", "/segments", orig["segments"].as_array().unwrap().len() - 1);
    m.set("claim: det_a_sign -1", "/claim/det_a_sign", json!(-1));
    m.set("claim: closed false", "/claim/closed", json!(false));
    m.counts("claim", orig, "/claim/distinct_solutions");
    m
}

fn separation_mutants(orig: &Value) -> Mutants {
    let mut m = Mutants::default();
    let om = orig["om"].as_u64().unwrap();
    m.set(format!("header: om {}", 3 - om), "/om", json!(3 - om));
    m.set("header: schema path", "/schema", json!("rps3/path/1"));
    for f in ["/g", "/h"] {
        m.numbers("header", orig, f);
    }
    rho_mutants(&mut m, orig);
    m.set("claim: text changed", "/claim", json!("every path meets det A = 0"));
    m.add("claim: text removed", |v| {
        v.as_object_mut().unwrap().remove("claim");
    });
    m.add("poses: inside and outside swapped", |v| {
        let i = v["inside"].clone();
        v["inside"] = v["outside"].clone();
        v["outside"] = i;
    });
    for key in ["inside", "outside"] {
        let label = orig[key]["label"].as_str().unwrap();
        let other = orig[if key == "inside" { "outside" } else { "inside" }]["label"].as_str().unwrap();
        let other_mode = if om == 1 { "P5" } else { "P1" };
        m.set(format!("label: {key} {label} -> {other}"), &format!("/{key}/label"), json!(other));
        m.set(format!("label: {key} {label} -> {other_mode} (other mode)"), &format!("/{key}/label"), json!(other_mode));
        m.set(format!("label: {key} {label} -> descriptive"), &format!("/{key}/label"), json!("start"));
        let s = orig[key]["point"][0].as_str().unwrap();
        m.set(format!("pose: {key} point[0] moved by 1/16"), &format!("/{key}/point/0"), json!(nudge(s, &Rational::from((1, 16)))));
        box_mutants(&mut m, "solution box", orig, &format!("/{key}/solution_box"), &[0, 1]);
    }
    let w = &orig["wall"];
    m.set("wall: coordinates text changed", "/wall/coordinates", json!("z"));
    m.counts("wall depth", orig, "/wall/max_depth");
    let knots = w["knots"].as_array().unwrap();
    let f = Rational::from((1, 64));
    for (k, kn) in knots.iter().enumerate() {
        for c in 0..2 {
            let s = kn[c].as_str().unwrap();
            m.set(format!("wall knot: {k}[{c}] moved by 1/64"), &format!("/wall/knots/{k}/{c}"), json!(nudge(s, &f)));
            m.set(format!("wall knot: {k}[{c}] moved by 1/4"), &format!("/wall/knots/{k}/{c}"), json!(nudge(s, &Rational::from((1, 4)))));
        }
    }
    for k in spread(knots.len()) {
        m.remove(format!("wall knot: {k} dropped"), "/wall/knots", k);
        m.duplicate(format!("wall knot: {k} duplicated"), "/wall/knots", k);
    }
    if om == 1 {
        for p in ["/wall/apex/mu", "/wall/apex/rho0", "/wall/t_max", "/wall/singular_point/kappa", "/wall/singular_point/du", "/wall/singular_point/dt"] {
            m.set(format!("wall: {p} moved by 1/64"), p, json!(nudge(orig.pointer(p).unwrap().as_str().unwrap(), &f)));
        }
        for c in 0..3 {
            let p = format!("/wall/singular_point/point/{c}");
            m.set(format!("wall singular point: [{c}] moved by 1/64"), &p, json!(nudge(orig.pointer(&p).unwrap().as_str().unwrap(), &f)));
        }
    } else {
        m.numbers("wall", orig, "/wall/delta");
        m.set("wall: kind changed", "/wall/kind", json!("revolution"));
    }
    m
}

fn path(name: &str, stride: usize) -> Outcome {
    let orig = load(name);
    if orig["schema"] == "rps3/path/separation/1" {
        run(name, &orig, separation_mutants(&orig).every(stride), separation_cmp)
    } else {
        run(name, &orig, path_mutants(&orig).every(stride), path_cmp)
    }
}

#[test]
fn path_mutants_are_rejected_or_prove_the_same_claim() {
    check(&path("path_om1.json", 1), 0.7);
    check(&path("path_om2.json", 1), 0.7);
}

#[test]
fn separation_mutants_are_rejected_or_prove_the_same_claim() {
    // Walls are robust: a knot moved a little, a deeper bisection or a smaller t_max leave a
    // valid wall, so fewer mutants are refused than for the other kinds.
    check(&path("path_om1_p1p4.json", 1), 0.5);
    check(&path("path_om2_p5p8.json", 1), 0.5);
}


// ---------------------------------------------------------------------------------------------
// Aspects (rps3/aspects/2, cube charts). Claim: (om, g, h, space, at_most). Each check takes
// about 1.7 s, so only a few mutants, each aimed at one rule.

fn aspects_claim(v: &Value) -> Option<(i64, Rational, Rational, String, u64)> {
    Some((v["om"].as_i64()?, rat(&v["g"])?, rat(&v["h"])?, v["space"].as_str()?.to_string(), v["claim"]["at_most"].as_u64()?))
}

/// Tree `t` with the characters at `pos..pos + len` replaced by `by`.
fn splice_tree(m: &mut Mutants, name: String, t: usize, pos: usize, len: usize, by: &'static str, drop_classes: bool) {
    m.add(name, move |v| {
        let s = v["trees"][t].as_str().unwrap();
        let new = format!("{}{by}{}", &s[..pos], &s[pos + len..]);
        v["trees"][t] = json!(new);
        if drop_classes {
            v.as_object_mut().unwrap().remove("classes");
        }
    });
}

fn aspects_mutants(orig: &Value) -> Mutants {
    let mut m = Mutants::default();
    let at_most = orig["claim"]["at_most"].as_u64().unwrap();
    m.set("claim: at_most -1", "/claim/at_most", json!(at_most - 1));
    m.set("claim: at_most +1", "/claim/at_most", json!(at_most + 1));
    m.set("header: space pose", "/space", json!("pose"));
    m.set("header: om 1", "/om", json!(1));
    m.set("header: g bumped", "/g", json!(nudge(orig["g"].as_str().unwrap(), &Rational::from((1, 1024)))));
    m.set("header: coordinates text changed", "/coordinates", json!("cube charts"));
    m.set("classes: sign of class 0 flipped", "/classes/0/sign", json!(-orig["classes"][0]["sign"].as_i64().unwrap()));
    m.counts("classes", orig, "/classes/0/pieces");
    m.remove("classes: class 3 dropped", "/classes", 3);
    m.add("claim: class 3 dropped and at_most -1 (consistent)", move |v| {
        arr_mut(v, "/classes").remove(3);
        v["claim"]["at_most"] = json!(at_most - 1);
    });
    m.add("classes (optional): removed", |v| {
        v.as_object_mut().unwrap().remove("classes");
    });
    let tree0 = orig["trees"][0].as_str().unwrap();
    let first = |pat: &str| tree0.find(pat).unwrap_or_else(|| panic!("no {pat} in tree 0"));
    let n = first("N");
    splice_tree(&mut m, "tree leaf: tree 0 first N -> P".into(), 0, n, 1, "P", false);
    splice_tree(&mut m, "tree token: tree 0 first N deleted".into(), 0, n, 1, "", false);
    splice_tree(&mut m, "tree token: tree 0 first N doubled".into(), 0, n, 1, "NN", false);
    let mono = first("m21");
    splice_tree(&mut m, "tree leaf: tree 0 first m21 -> m20".into(), 0, mono, 3, "m20", false);
    splice_tree(&mut m, "tree leaf: tree 0 first m21 -> m01".into(), 0, mono, 3, "m01", false);
    splice_tree(&mut m, "tree leaf: tree 0 first m21 -> N".into(), 0, mono, 3, "N", false);
    let c = first("C");
    splice_tree(&mut m, "tree leaf: tree 0 first C -> N".into(), 0, c, 1, "N", false);
    // A split of eight leaves of one sign merged into one leaf: the pieces change, so the
    // listed classes must refuse it; without them the merged leaf is checked and may pass.
    let split = (0..tree0.len() - 9).find(|&i| &tree0[i..i + 1] == "S" && tree0[i + 1..i + 9].chars().all(|ch| ch == 'N')).unwrap();
    splice_tree(&mut m, "tree split: tree 0 split of 8 N leaves merged into N".into(), 0, split, 9, "N", false);
    splice_tree(&mut m, "tree split (classes removed): tree 0 split of 8 N leaves merged into N".into(), 0, split, 9, "N", true);
    splice_tree(&mut m, "tree split: tree 0 first N split into 8 N leaves".into(), 0, n, 1, "SNNNNNNNN", false);
    m.swap("trees: trees 1 and 2 swapped", "/trees", 1, 2);
    m.set("trees: tree 14 replaced by a single P leaf", "/trees/14", json!("P"));
    m.remove("trees: last tree dropped", "/trees", 14);
    m
}

#[test]
fn aspects_om2_mutants_are_rejected_or_prove_the_same_claim() {
    let orig = load("aspects_om2_chart.json");
    check(&run("aspects_om2_chart.json", &orig, aspects_mutants(&orig), |a, b| cmp_by(aspects_claim)(a, b)), 0.8);
}

// ---------------------------------------------------------------------------------------------
// Aspect walls (rps3/aspects/walls/1). Claim: (om, g, h, chart_at_least, pose_at_least,
// pose_at_most_given_chart_exact).

fn walls_claim(v: &Value) -> Option<(i64, Rational, Rational, u64, u64, u64)> {
    let c = &v["claim"];
    Some((v["om"].as_i64()?, rat(&v["g"])?, rat(&v["h"])?, c["chart_at_least"].as_u64()?, c["pose_at_least"].as_u64()?, c["pose_at_most_given_chart_exact"].as_u64()?))
}

fn walls_mutants(orig: &Value) -> Mutants {
    let mut m = Mutants::default();
    m.set("header: om 2", "/om", json!(2));
    m.set("header: schema separation", "/schema", json!("rps3/path/separation/1"));
    for f in ["/g", "/h"] {
        m.numbers("header", orig, f);
    }
    for c in ["chart_at_least", "pose_at_least", "pose_at_most_given_chart_exact"] {
        m.counts("claim", orig, &format!("/claim/{c}"));
    }
    m.set("wall: coordinates text changed", "/wall/coordinates", json!("z"));
    m.add("wall (descriptive): coordinates text removed", |v| {
        v["wall"].as_object_mut().unwrap().remove("coordinates");
    });
    m.counts("wall depth", orig, "/wall/max_depth");
    let knots = orig["wall"]["knots"].as_array().unwrap();
    for (k, kn) in knots.iter().enumerate() {
        for c in 0..2 {
            let s = kn[c].as_str().unwrap();
            m.set(format!("wall knot: {k}[{c}] moved by 1/64"), &format!("/wall/knots/{k}/{c}"), json!(nudge(s, &Rational::from((1, 64)))));
            m.set(format!("wall knot: {k}[{c}] moved by 1/4"), &format!("/wall/knots/{k}/{c}"), json!(nudge(s, &Rational::from((1, 4)))));
        }
    }
    for k in spread(knots.len()) {
        m.remove(format!("wall knot: {k} dropped"), "/wall/knots", k);
    }
    for p in ["/wall/apex/mu", "/wall/apex/rho0", "/wall/t_max", "/wall/singular_point/kappa"] {
        m.set(format!("wall: {p} moved by 1/64"), p, json!(nudge(orig.pointer(p).unwrap().as_str().unwrap(), &Rational::from((1, 64)))));
    }
    let mut points = vec!["/witnesses/outside".to_string(), "/witnesses/inside".to_string()];
    points.extend((0..3).map(|i| format!("/witnesses/sectors/{i}")));
    points.extend((0..orig["pose_join"]["points"].as_array().unwrap().len()).map(|i| format!("/pose_join/points/{i}")));
    for p in &points {
        for c in 0..4 {
            m.numbers("witness", orig, &format!("{p}/{c}"));
        }
    }
    m.swap("witness: sectors 0 and 1 swapped", "/witnesses/sectors", 0, 1);
    m.add("witness: outside and inside swapped", |v| {
        let i = v["witnesses"]["inside"].clone();
        v["witnesses"]["inside"] = v["witnesses"]["outside"].clone();
        v["witnesses"]["outside"] = i;
    });
    m.remove("pose join: last point dropped", "/pose_join/points", 1);
    m.duplicate("pose join: first point doubled", "/pose_join/points", 0);
    m
}

#[test]
fn aspect_walls_mutants_are_rejected_or_prove_the_same_claim() {
    let orig = load("aspect_walls_om1.json");
    check(&run("aspect_walls_om1.json", &orig, walls_mutants(&orig), |a, b| cmp_by(walls_claim)(a, b)), 0.5);
}

// ---------------------------------------------------------------------------------------------
// Certified workspace slices (rps3/workspace/slice/1). Claim: (om, g, h, z, grid, the claim
// object, and per region its signs, cells and count; not its sample cell, which any cell of the
// region could be).

fn workspace_slice_claim(v: &Value) -> Option<(i64, Rational, Rational, Rational, u64, Value, Vec<(i64, i64, u64, u64)>)> {
    let regions = v["regions"].as_array()?.iter().map(|r| Some((r["det_a_sign"].as_i64()?, r["characteristic_sign"].as_i64()?, r["cells"].as_u64()?, r["poses"].as_u64()?))).collect::<Option<Vec<_>>>()?;
    Some((v["om"].as_i64()?, rat(&v["g"])?, rat(&v["h"])?, rat(&v["z"])?, v["grid"].as_u64()?, v["claim"].clone(), regions))
}

/// The polynomial at `key` (variables s, t) with one term edited.
fn slice_poly_mutant(m: &mut Mutants, orig: &Value, key: &'static str) {
    let p = poly_at(orig, &format!("/{key}"), &["s", "t"]);
    for k in spread(p.num_terms()) {
        let plus = edit_term(&p, k, Some(coeff_plus_one)).to_string_with(&["s", "t"]);
        m.set(format!("{key}: term {k} coefficient + 1"), &format!("/{key}"), json!(plus));
        let dropped = edit_term(&p, k, None).to_string_with(&["s", "t"]);
        m.set(format!("{key}: term {k} dropped"), &format!("/{key}"), json!(dropped));
    }
}

fn workspace_slice_mutants(orig: &Value) -> Mutants {
    let mut m = Mutants::default();
    m.set("header: om 1", "/om", json!(1));
    m.set("header: schema slice", "/schema", json!("rps3/slice/1"));
    for f in ["/g", "/h", "/z"] {
        m.numbers("header", orig, f);
    }
    m.set("grid: halved", "/grid", json!(orig["grid"].as_u64().unwrap() / 2));
    m.set("grid: doubled", "/grid", json!(orig["grid"].as_u64().unwrap() * 2));
    slice_poly_mutant(&mut m, orig, "singular");
    slice_poly_mutant(&mut m, orig, "characteristic");
    // a consistent change: K_s times 2 (the identity holds with c / 2): the same claim
    let k2 = poly_at(orig, "/characteristic", &["s", "t"]).scale(&Rational::from(2)).to_string_with(&["s", "t"]);
    m.set("characteristic (consistent): times 2", "/characteristic", json!(k2));
    m.set("dv certificate: another polynomial", "/dv_certificate/poly", json!("u1 + u2 + u3"));
    let regions = orig["regions"].as_array().unwrap();
    for i in spread(regions.len()) {
        let r = format!("/regions/{i}");
        let j = regions[i]["sample_cell"][0].as_u64().unwrap();
        m.set(format!("region sample: {i} moved by one cell"), &format!("{r}/sample_cell/0"), json!(j + 1));
        m.set(format!("region sample: {i} moved to a corner"), &format!("{r}/sample_cell"), json!([0, 0]));
        for s in ["det_a_sign", "characteristic_sign"] {
            m.set(format!("region signs: {i} {s} flipped"), &format!("{r}/{s}"), json!(-regions[i][s].as_i64().unwrap()));
        }
        m.counts("region cells", orig, &format!("{r}/cells"));
        let p = regions[i]["poses"].as_u64().unwrap();
        m.set(format!("region count: {i} poses + 4"), &format!("{r}/poses"), json!(p + 4));
        m.set(format!("region count: {i} poses - 4"), &format!("{r}/poses"), json!(p.saturating_sub(4)));
        for c in 0..3 {
            m.numbers("region rho", orig, &format!("{r}/rho/{c}"));
        }
        let other = (i + 1) % regions.len();
        let cert = regions[other]["certificate"].clone();
        m.set(format!("region certificate: {i} takes region {other}'s"), &format!("{r}/certificate"), cert);
        m.set(format!("region certificate: {i} claims 8 poses"), &format!("{r}/certificate/claim/poses"), json!(if p == 8 { 4 } else { 8 }));
        m.remove(format!("region list: {i} dropped"), "/regions", i);
        m.duplicate(format!("region list: {i} doubled"), "/regions", i);
        m.set(format!("region id: {i} renumbered"), &format!("{r}/id"), json!(i + 1));
    }
    let joins = orig["joins"].as_array().unwrap();
    for k in spread(joins.len()) {
        let jn = format!("/joins/{k}");
        m.add(format!("join points: {k} detour through the centre"), {
            let jn = jn.clone();
            move |v: &mut Value| arr_mut(v, &format!("{jn}/points")).insert(1, json!(["0", "0"]))
        });
        m.numbers("join points", orig, &format!("{jn}/points/0/0"));
        m.swap(format!("join ends: {k} regions swapped"), &format!("{jn}/regions"), 0, 1);
        m.remove(format!("join list: {k} dropped"), "/joins", k);
        m.set(format!("join ends: {k} to region 0"), &format!("{jn}/regions/1"), json!(0));
    }
    for c in ["disk_cells", "certified_cells", "region_cells", "basic_regions_at_least"] {
        m.counts("claim", orig, &format!("/claim/{c}"));
    }
    m.set("claim: aspect groups merged", "/claim/aspect_groups", json!([(0..regions.len()).collect::<Vec<_>>()]));
    m.set("claim: no separating stars", "/claim/separating_stars", json!([]));
    m.add("claim: another star", |v: &mut Value| arr_mut(v, "/claim/separating_stars").push(json!({"class": [-1, -1], "ray": [1, 0]})));
    m
}

/// About a quarter of the mutants (each verification re-derives K_s and the counts: ~3 s).
#[test]
fn workspace_slice_mutants_are_rejected_or_prove_the_same_claim() {
    let orig = load("workspace_slice_z3_om2.json");
    check(&run("workspace_slice_z3_om2.json", &orig, workspace_slice_mutants(&orig).every(4), |a, b| cmp_by(workspace_slice_claim)(a, b)), 0.8);
}

#[test]
#[ignore = "every workspace slice mutant (125, about 200 s on 2 cores)"]
fn workspace_slice_full_mutation_run() {
    let orig = load("workspace_slice_z3_om2.json");
    check(&run("workspace_slice_z3_om2.json", &orig, workspace_slice_mutants(&orig), |a, b| cmp_by(workspace_slice_claim)(a, b)), 0.9);
}

// ---------------------------------------------------------------------------------------------
// Cusp tubes (`rps3/cusp-tubes/1`).

/// The committed OM2 tubes cut to their first 12 boxes each (still a valid certificate: the
/// claimed u1 ranges follow, the claimed u2, u3 hulls of the whole tubes still contain these).
fn cusp_tubes_orig() -> Value {
    let mut v = load("cusp_tubes_om2.json");
    let tubes = v["tubes"].as_array().unwrap().len();
    for t in 0..tubes {
        arr_mut(&mut v, &format!("/tubes/{t}/boxes")).truncate(12);
        let hi = v["tubes"][t]["boxes"][11]["u1"][1].clone();
        v["claim"]["tubes"][t]["u1"][1] = hi;
        v["claim"]["tubes"][t]["boxes"] = json!(12);
    }
    v
}

/// Same claim (mode, design, claim), or weaker: the same u1 ranges and box counts with hulls
/// that contain the original's (a wider u2 or u3 range proves less).
fn cusp_tubes_cmp(a: &Value, b: &Value) -> Cmp {
    let head = |v: &Value| (v["om"].clone(), rat(&v["g"]), rat(&v["h"]));
    if head(a) != head(b) {
        return Cmp::Different;
    }
    if a["claim"] == b["claim"] {
        return Cmp::Same;
    }
    let (ta, tb) = (a["claim"]["tubes"].as_array(), b["claim"]["tubes"].as_array());
    let (Some(ta), Some(tb)) = (ta, tb) else { return Cmp::Different };
    let wider = |x: &Value, y: &Value, k: &str| match (rat(&x[k][0]), rat(&x[k][1]), rat(&y[k][0]), rat(&y[k][1])) {
        (Some(a0), Some(a1), Some(b0), Some(b1)) => b0 <= a0 && a1 <= b1,
        _ => false,
    };
    let weaker = ta.len() == tb.len() && ta.iter().zip(tb).all(|(x, y)| x["u1"] == y["u1"] && x["boxes"] == y["boxes"] && wider(x, y, "u2") && wider(x, y, "u3"));
    if weaker {
        Cmp::Weaker("a wider claimed u2 or u3 range")
    } else {
        Cmp::Different
    }
}

fn cusp_tubes_mutants(orig: &Value) -> Mutants {
    let mut m = Mutants::default();
    m.set("header: om 1", "/om", json!(1));
    m.set("header: schema dv", "/schema", json!("rps3/dv/1"));
    m.numbers("header", orig, "/g");
    m.numbers("header", orig, "/h");
    let tubes = orig["tubes"].as_array().unwrap().len();
    for t in 0..tubes {
        let tp = format!("/tubes/{t}");
        m.set(format!("kernel column: tube {t} -> 4"), &format!("{tp}/kernel_column"), json!(4));
        for k in [0usize, 5, 11] {
            let b = format!("{tp}/boxes/{k}");
            for ptr in ["u1/0", "u1/1", "x/0/0", "x/1/1", "x/2/0", "x/3/1", "centre/0", "centre/3"] {
                m.numbers("box numbers", orig, &format!("{b}/{ptr}"));
            }
            if k > 0 {
                m.numbers("box link", orig, &format!("{b}/link/1"));
                m.set(format!("box link: tube {t} box {k} dropped"), &format!("{b}/link"), Value::Null);
            } else {
                m.set(format!("box link: tube {t} first box gets one"), &format!("{b}/link"), orig.pointer(&format!("{tp}/boxes/1/link")).unwrap().clone());
            }
            m.remove(format!("box list: tube {t} box {k} dropped"), &format!("{tp}/boxes"), k);
            m.duplicate(format!("box list: tube {t} box {k} doubled"), &format!("{tp}/boxes"), k);
        }
        m.swap(format!("box list: tube {t} boxes 3 and 4 swapped"), &format!("{tp}/boxes"), 3, 4);
        let c = format!("/claim/tubes/{t}");
        for ptr in ["u1/0", "u1/1", "u2/0", "u2/1", "u3/0", "u3/1"] {
            m.numbers("claim", orig, &format!("{c}/{ptr}"));
        }
        m.counts("claim", orig, &format!("{c}/boxes"));
    }
    m.remove("tube list: tube 0 dropped", "/tubes", 0);
    m.swap("claim list: tubes 0 and 2 swapped", "/claim/tubes", 0, 2);
    m
}

#[test]
fn cusp_tube_mutants_are_rejected_or_prove_the_same_claim() {
    let orig = cusp_tubes_orig();
    check(&run("cusp_tubes_om2.json (12 boxes per tube)", &orig, cusp_tubes_mutants(&orig), cusp_tubes_cmp), 0.9);
}
