//! The writer of the four-unknown search's certificate (schema `rps3/dkp/3`): the search tree in
//! preorder as tokens, mirrored for the q -> -q half of the domain, high-precision subtrees
//! spliced in, and every number as an exact rational (`solve::exact`).

use super::{Node, SearchResult, SolutionBox};
use crate::cert::{DkpCertificate, DkpClaim, DkpSolutionBox, TreeToken, DKP_SCHEMA};
use crate::interval::F64I;
use crate::robot::DkpSystem;
use crate::solve::compiled::NV;
use crate::solve::exact_text::push_u128;
use crate::solve::{exact, exact_into};
use rug::Rational;

fn exact_pair(i: F64I) -> [String; 2] {
    [exact(i.lo), exact(i.hi)]
}

pub(crate) fn certificate(sys: &DkpSystem, rho: &[Rational; 3], res: &SearchResult) -> DkpCertificate {
    let mut tree = Vec::with_capacity(2 * res.upper_tree.len() + 1);
    tree.push(TreeToken::Split(NV - 1, "0".into()).encode());
    let ends = subtree_ends(&res.upper_tree);
    if !res.upper_tree.is_empty() {
        let hp: Vec<(usize, &[super::highprec::HpNode], Vec<usize>)> =
            res.highprec.iter().map(|(first, r)| (*first, r.tree.as_slice(), hp_subtree_ends(&r.tree))).collect();
        let ctx = EncodeCtx { nodes: &res.upper_tree, ends: &ends, sols: &res.solutions, hp: &hp };
        encode_tree(&ctx, 0, true, &mut tree);
        encode_tree(&ctx, 0, false, &mut tree);
    }
    let solutions = res
        .solutions
        .iter()
        .map(|s| match &s.exact {
            Some(h) => DkpSolutionBox {
                bx: std::array::from_fn(|i| [h.bx[i].0.to_string(), h.bx[i].1.to_string()]),
                center: std::array::from_fn(|i| h.center[i].to_string()),
                precond: std::array::from_fn(|i| std::array::from_fn(|j| h.precond[i][j].to_string())),
                mirror: s.mirror,
            },
            None => DkpSolutionBox {
                bx: std::array::from_fn(|i| exact_pair(s.bx[i])),
                center: std::array::from_fn(|i| exact(s.data.center[i])),
                precond: std::array::from_fn(|i| std::array::from_fn(|j| exact(s.data.precond[i][j]))),
                mirror: s.mirror,
            },
        })
        .collect();
    DkpCertificate {
        schema: DKP_SCHEMA.to_string(),
        g: sys.design.g.to_string(),
        h: sys.design.h.to_string(),
        rho: std::array::from_fn(|i| rho[i].to_string()),
        om: sys.om.number(),
        unknowns: std::array::from_fn(|i| sys.om.unknowns()[i].to_string()),
        domain: std::array::from_fn(|i| exact_pair(res.domain[i])),
        equations: crate::cert::dkp::DKP_EQUATIONS.iter().map(|s| s.to_string()).collect(),
        solutions,
        tree,
        claim: DkpClaim { real_solutions: res.solutions.len(), poses: res.solutions.len() / 2 },
    }
}

/// For a preorder binary tree of `len` nodes (`is_split(i)`: node i has two subtrees following
/// it), the index just past the subtree that starts at each node.
fn preorder_subtree_ends(len: usize, is_split: &dyn Fn(usize) -> bool) -> Vec<usize> {
    fn fill(i: usize, is_split: &dyn Fn(usize) -> bool, ends: &mut [usize]) -> usize {
        let e = if is_split(i) {
            let m = fill(i + 1, is_split, ends);
            fill(m, is_split, ends)
        } else {
            i + 1
        };
        ends[i] = e;
        e
    }
    let mut ends = vec![0; len + 1];
    if len > 0 {
        fill(0, is_split, &mut ends);
    }
    ends
}

fn subtree_ends(nodes: &[Node]) -> Vec<usize> {
    preorder_subtree_ends(nodes.len(), &|i| matches!(nodes[i], Node::Split { .. }))
}

/// Preorder tokens of the subtree at `nodes[i]`, or of its mirror image under q -> -q when `mirrored`: quaternion
/// splits change sign and swap sides, covered leaves point to the mirror box, Krawczyk
/// preconditioners become S Y with S = diag(1, -1, -1, -1) (J(z, -q) = J(z, q) S).
struct EncodeCtx<'a> {
    nodes: &'a [Node],
    ends: &'a [usize],
    sols: &'a [SolutionBox],
    hp: &'a [(usize, &'a [super::highprec::HpNode], Vec<usize>)],
}

/// `subtree_ends` for a high-precision subtree.
fn hp_subtree_ends(nodes: &[super::highprec::HpNode]) -> Vec<usize> {
    preorder_subtree_ends(nodes.len(), &|i| matches!(nodes[i], super::highprec::HpNode::Split { .. }))
}

/// Tokens of a high-precision subtree (or its mirror image), as in `encode_tree`.
fn encode_hp(ctx: &EncodeCtx, k: usize, i: usize, mirrored: bool, out: &mut Vec<String>) {
    use super::highprec::HpNode;
    let (nodes, ends) = (ctx.hp[k].1, &ctx.hp[k].2);
    let neg = |q: &Rational| Rational::from(-q);
    match &nodes[i] {
        HpNode::Split { dim, at } => {
            let (lo, hi) = (i + 1, ends[i + 1]);
            if mirrored && *dim != 0 {
                out.push(format!("s{dim}:{}", neg(at)));
                encode_hp(ctx, k, hi, mirrored, out);
                encode_hp(ctx, k, lo, mirrored, out);
            } else {
                out.push(format!("s{dim}:{at}"));
                encode_hp(ctx, k, lo, mirrored, out);
                encode_hp(ctx, k, hi, mirrored, out);
            }
        }
        HpNode::NarrowEmpty => out.push("me".into()),
        HpNode::NarrowExcluded(e) => out.push(format!("m{e}")),
        HpNode::NarrowCovered(j) => {
            let g = *j as usize;
            let g = if mirrored { ctx.sols[g].mirror } else { g };
            out.push(format!("l{g}"))
        }
        HpNode::NarrowKrawczyk { row, center, y } => {
            let c: Vec<String> = center.iter().enumerate().map(|(d, v)| if mirrored && d > 0 { neg(v).to_string() } else { v.to_string() }).collect();
            let r: Vec<String> = y.iter().map(|v| if mirrored && *row > 0 { neg(v).to_string() } else { v.to_string() }).collect();
            out.push(format!("p{row}:{},{}", c.join(","), r.join(",")))
        }
    }
}

fn encode_tree(ctx: &EncodeCtx, i: usize, mirrored: bool, out: &mut Vec<String>) {
    let (nodes, ends, sols) = (ctx.nodes, ctx.ends, ctx.sols);
    match &nodes[i] {
        Node::Split { dim, at } => {
            let (lo, hi) = (i + 1, ends[i + 1]);
            let mut t = String::with_capacity(24);
            t.push('s');
            push_u128(&mut t, *dim as u128);
            t.push(':');
            if mirrored && *dim != 0 {
                exact_into(&mut t, -*at);
                out.push(t);
                encode_tree(ctx, hi, mirrored, out);
                encode_tree(ctx, lo, mirrored, out);
            } else {
                exact_into(&mut t, *at);
                out.push(t);
                encode_tree(ctx, lo, mirrored, out);
                encode_tree(ctx, hi, mirrored, out);
            }
        }
        Node::Excluded(e) => out.push(TreeToken::Excluded(*e as usize).encode()),
        Node::ExcludedCentred(e) => out.push(TreeToken::ExcludedCentred(*e as usize).encode()),
        Node::Covered(j) => {
            let j = if mirrored { sols[*j as usize].mirror } else { *j as usize };
            out.push(TreeToken::Covered(j).encode())
        }
        Node::ExcludedKrawczyk(y) => {
            // written straight into one string: the `n:<16 rationals>` token of TreeToken
            let mut t = String::with_capacity(160);
            t.push_str("n:");
            for (i, row) in y.iter().enumerate() {
                for (j, v) in row.iter().enumerate() {
                    if i + j > 0 {
                        t.push(',');
                    }
                    exact_into(&mut t, if mirrored && i > 0 { -*v } else { *v });
                }
            }
            out.push(t)
        }
        Node::NarrowEmpty => out.push("me".into()),
        Node::NarrowExcluded(e) => out.push(TreeToken::NarrowExcluded(*e as usize).encode()),
        Node::NarrowCovered(j) => {
            let j = if mirrored { sols[*j as usize].mirror } else { *j as usize };
            out.push(TreeToken::NarrowCovered(j).encode())
        }
        Node::NarrowKrawczyk { row, center, y } => {
            // mirror: center S y, row s_i Y_i with S = diag(1, -1, -1, -1) (see above)
            let mut t = String::with_capacity(96);
            t.push('p');
            push_u128(&mut t, *row as u128);
            t.push(':');
            let row_sign = if mirrored && *row > 0 { -1.0 } else { 1.0 };
            for (d, v) in center.iter().enumerate() {
                if d > 0 {
                    t.push(',');
                }
                exact_into(&mut t, if mirrored && d > 0 { -*v } else { *v });
            }
            for v in y.iter() {
                t.push(',');
                exact_into(&mut t, row_sign * *v);
            }
            out.push(t)
        }
        Node::NarrowCentred { eq, center } => {
            // mirror: the center's quaternion coordinates change sign (the G_k are even in q)
            let mut t = String::with_capacity(64);
            t.push('q');
            push_u128(&mut t, *eq as u128);
            t.push(':');
            for (d, v) in center.iter().enumerate() {
                if d > 0 {
                    t.push(',');
                }
                exact_into(&mut t, if mirrored && d > 0 { -*v } else { *v });
            }
            out.push(t)
        }
        Node::Unresolved => out.push("u".into()),
        Node::HighPrec(k) => encode_hp(ctx, *k as usize, 0, mirrored, out),
    }
}

