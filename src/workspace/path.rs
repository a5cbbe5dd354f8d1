//! Certified non-singular trajectories: waypoints in the paper's projection space (z, q2, q3),
//! straight segments between them lifted with w = +sqrt(1 - q2^2 - q3^2), det A certified of one
//! sign along every segment, detours inserted where a straight segment would meet det A = 0, and
//! the named waypoints proven to be (boxes around) true DKP solutions of one joint position.
//! The result is a `rps3/path/1` certificate (see docs/workspace.md), checked by `verify::path`.

use super::endpoint::ReducedSystem;
use super::lift::{lift_f64, segment_point, Proj};
use super::named::{resolve, NamedPose};
use super::roadmap::{find_detour, RoadmapParams};
use super::segment::{certify_segment, in_open_disk, DetA, Piece, SegmentLimits, SegmentOutcome};
use crate::robot::{dkp_system, inverse_kinematics, Design, Om};
use crate::solve::exact;
use rug::Rational;

pub use crate::cert::path::PATH_SCHEMA;

/// A waypoint as the user gives it.
#[derive(Clone, Debug, PartialEq)]
pub enum WaypointSpec {
    /// A name of Table 1 (P1..P8), recomputed by the certified solver.
    Named(String),
    /// An explicit projection point (z, q2, q3), with the chart coordinate > 0 implied.
    Explicit(Proj),
}

/// Parses one waypoint: a name `P1`..`P8`, or `z:q2:q3` (three numbers separated by colons; the
/// chart coordinate, q4 in OM1 and q1 in OM2, is +sqrt(1 - q2^2 - q3^2)), or, to give the full
/// unknowns, `z:q2:q3:q4` (OM1) / `z:q1:q2:q3` (OM2), which must be a unit quaternion (within
/// 1e-9) with the chart coordinate > 0.
pub fn parse_waypoint(om: Om, s: &str) -> Result<WaypointSpec, String> {
    let t = s.trim();
    if t.starts_with(['P', 'p']) && !t.contains(':') {
        return Ok(WaypointSpec::Named(t.to_uppercase()));
    }
    let parts: Vec<&str> = t.split(':').collect();
    let nums: Result<Vec<f64>, String> = parts
        .iter()
        .map(|p| p.trim().parse::<f64>().ok().filter(|v| v.is_finite()).ok_or_else(|| format!("waypoint '{t}': '{p}' is not a number")))
        .collect();
    let nums = nums?;
    let proj = match nums.len() {
        3 => [nums[0], nums[1], nums[2]],
        4 => {
            let u = [nums[0], nums[1], nums[2], nums[3]];
            let n2 = u[1] * u[1] + u[2] * u[2] + u[3] * u[3];
            if (n2 - 1.0).abs() > 1e-9 {
                return Err(format!("waypoint '{t}': the quaternion part is not a unit vector (norm^2 = {n2})"));
            }
            let (_, wi) = super::lift::proj_indices(om);
            if u[wi] <= 0.0 {
                return Err(format!("waypoint '{t}': the chart coordinate {} must be > 0", om_chart_name(om)));
            }
            super::lift::project(om, &u)
        }
        _ => return Err(format!("waypoint '{t}': expected a name P1..P8, z:q2:q3 or the four unknowns")),
    };
    if !in_open_disk(&proj) {
        return Err(format!("waypoint '{t}': q2^2 + q3^2 must be < 1 (a unit quaternion with {} > 0)", om_chart_name(om)));
    }
    Ok(WaypointSpec::Explicit(proj))
}

pub fn om_chart_name(om: Om) -> &'static str {
    match om {
        Om::One => "q4",
        Om::Two => "q1",
    }
}

/// A box [lo, hi]^3 of the projection space holding exactly one DKP solution (Krawczyk).
#[derive(Clone, Debug)]
pub struct SolutionBox {
    pub lo: Proj,
    pub hi: Proj,
}

/// A waypoint of the planned path.
#[derive(Clone, Debug)]
pub struct Waypoint {
    pub label: String,
    pub proj: Proj,
    /// Inserted by the detour search (not given by the user).
    pub inserted: bool,
    /// For named waypoints: the box that holds the true DKP solution.
    pub solution_box: Option<SolutionBox>,
    pub named: Option<NamedPose>,
}

/// A certified segment between waypoints `from` and `to`.
#[derive(Clone, Debug)]
pub struct SegmentProof {
    pub from: usize,
    pub to: usize,
    pub pieces: Vec<Piece>,
}

/// A planned and certified path.
#[derive(Clone, Debug)]
pub struct PathPlan {
    pub design: Design,
    pub om: Om,
    pub sign: i8,
    pub rho: Option<[Rational; 3]>,
    pub waypoints: Vec<Waypoint>,
    pub segments: Vec<SegmentProof>,
}

/// Why a path was not certified.
#[derive(Clone, Debug)]
pub enum PathError {
    /// Bad user input (exit 2).
    Input(String),
    /// Proven: det A vanishes on the way (exit 1).
    Crossing(String),
    /// Nothing proven either way (exit 3).
    Undecided(String),
}

/// Options of the planner.
#[derive(Clone, Debug)]
pub struct PathOptions {
    /// Insert detours where a straight segment is not certified (otherwise report it).
    pub detour: bool,
    pub roadmap: RoadmapParams,
    pub limits: SegmentLimits,
}

impl Default for PathOptions {
    fn default() -> Self {
        PathOptions { detour: true, roadmap: RoadmapParams::default(), limits: SegmentLimits::default() }
    }
}

fn fmt_proj(p: &Proj) -> String {
    format!("(z, q2, q3) = ({:.4}, {:.4}, {:.4})", p[0], p[1], p[2])
}

/// Plans and certifies the path through `specs`.
pub fn plan_path(design: &Design, om: Om, specs: &[WaypointSpec], opts: &PathOptions) -> Result<PathPlan, PathError> {
    if specs.len() < 2 {
        return Err(PathError::Input("a path needs at least two waypoints".into()));
    }
    let sys = dkp_system(design, om);
    let det = DetA::new(&sys);
    let mut rho: Option<[Rational; 3]> = None;
    let mut given: Vec<Waypoint> = Vec::new();
    // Named poses are resolved once each (a closed path repeats its first name).
    let mut cache: Vec<(String, Waypoint)> = Vec::new();
    for (k, s) in specs.iter().enumerate() {
        let w = match s {
            WaypointSpec::Explicit(p) => Waypoint { label: format!("W{}", k + 1), proj: *p, inserted: false, solution_box: None, named: None },
            WaypointSpec::Named(n) => {
                if let Some((_, w)) = cache.iter().find(|(m, _)| m == n) {
                    w.clone()
                } else {
                    let np = resolve(design, om, n).map_err(PathError::Input)?;
                    if let Some(r) = &rho {
                        if r != &np.rho {
                            return Err(PathError::Input("named waypoints of different joint positions".into()));
                        }
                    }
                    rho = Some(np.rho.clone());
                    let red = ReducedSystem::new(&sys, &np.rho);
                    let (c, r) = red.isolating_box(&np.proj()).ok_or_else(|| {
                        PathError::Undecided(format!("could not prove a unique DKP solution in a box around {}", np.name))
                    })?;
                    let lo: Proj = std::array::from_fn(|i| c[i] - r);
                    let hi: Proj = std::array::from_fn(|i| c[i] + r);
                    let w = Waypoint { label: np.name.clone(), proj: c, inserted: false, solution_box: Some(SolutionBox { lo, hi }), named: Some(np) };
                    cache.push((n.clone(), w.clone()));
                    w
                }
            }
        };
        if !in_open_disk(&w.proj) {
            return Err(PathError::Input(format!("waypoint {} is not inside the chart (q2^2 + q3^2 < 1)", w.label)));
        }
        given.push(w);
    }
    // Certified sign at each waypoint (on the whole solution box for named ones).
    let mut signs = Vec::new();
    for w in &given {
        let s = match &w.solution_box {
            Some(b) => det.sign_on_proj_box(&std::array::from_fn(|i| crate::interval::F64I::new(b.lo[i], b.hi[i]))),
            None => det.sign_at(&w.proj),
        };
        let s = s.ok_or_else(|| PathError::Undecided(format!("det A at waypoint {} is 0 or too close to 0 to certify", w.label)))?;
        signs.push(s);
    }
    let sign = signs[0];
    if let Some(k) = signs.iter().position(|&s| s != sign) {
        return Err(PathError::Crossing(format!(
            "waypoints {} (det A {}) and {} (det A {}) have opposite certified signs: every path between them inside the chart crosses det A = 0",
            given[0].label, sgn(sign), given[k].label, sgn(signs[k])
        )));
    }
    // Segments, with detours.
    let mut waypoints: Vec<Waypoint> = vec![given[0].clone()];
    let mut segments = Vec::new();
    for k in 1..given.len() {
        let (a, b) = (given[k - 1].proj, given[k].proj);
        let straight = certify_segment(&det, &a, &b, &opts.limits);
        let chain: Vec<Proj> = match straight {
            SegmentOutcome::Certified(_) => vec![a, b],
            other => {
                let what = match other {
                    SegmentOutcome::Crossing { t_pos, t_neg } => format!(
                        "the straight segment {} -> {} crosses det A = 0 (certified det A > 0 at t = {t_pos}, < 0 at t = {t_neg})",
                        given[k - 1].label, given[k].label
                    ),
                    SegmentOutcome::Undecided { t } => format!(
                        "the straight segment {} -> {} could not be certified near t = {t} ({}: det A = 0 or nearly)",
                        given[k - 1].label, given[k].label, fmt_proj(&segment_point(&a, &b, t))
                    ),
                    SegmentOutcome::Certified(_) => unreachable!(),
                };
                if !opts.detour {
                    return Err(match other {
                        SegmentOutcome::Crossing { .. } => PathError::Crossing(what),
                        _ => PathError::Undecided(what),
                    });
                }
                find_detour(&det, &a, &b, sign, &opts.roadmap, &opts.limits)
                    .ok_or_else(|| PathError::Undecided(format!("{what}; no detour found on the roadmap grid")))?
            }
        };
        for (j, p) in chain.iter().enumerate().skip(1) {
            let last = j == chain.len() - 1;
            let w = if last {
                given[k].clone()
            } else {
                Waypoint { label: format!("M{}", waypoints.len()), proj: *p, inserted: true, solution_box: None, named: None }
            };
            let from = waypoints.len() - 1;
            let pieces = match certify_segment(&det, &waypoints[from].proj, &w.proj, &opts.limits) {
                SegmentOutcome::Certified(p) => p,
                _ => return Err(PathError::Undecided("a detour segment failed re-certification".into())),
            };
            waypoints.push(w);
            segments.push(SegmentProof { from, to: from + 1, pieces });
        }
    }
    Ok(PathPlan { design: design.clone(), om, sign, rho, waypoints, segments })
}

fn sgn(s: i8) -> &'static str {
    if s > 0 { "> 0" } else { "< 0" }
}

// ---------------------------------------------------------------------------------------------
// The certificate.

pub use crate::cert::path::{PathCertificate, PathClaim, SegmentCert, WaypointCert};

impl PathPlan {
    pub fn certificate(&self) -> PathCertificate {
        let waypoints = self
            .waypoints
            .iter()
            .map(|w| WaypointCert {
                label: w.label.clone(),
                point: w.proj.map(exact),
                solution_box: w.solution_box.as_ref().map(|b| std::array::from_fn(|i| [exact(b.lo[i]), exact(b.hi[i])])),
            })
            .collect();
        let segments = self
            .segments
            .iter()
            .map(|s| {
                let mut breaks = vec![exact(s.pieces[0].t0)];
                breaks.extend(s.pieces.iter().map(|p| exact(p.t1)));
                SegmentCert { from: s.from, to: s.to, breaks, signs: s.pieces.iter().map(|p| p.sign).collect() }
            })
            .collect();
        let first = &self.waypoints[0];
        let last = &self.waypoints[self.waypoints.len() - 1];
        let mut labels: Vec<&str> = self.waypoints.iter().filter(|w| w.solution_box.is_some()).map(|w| w.label.as_str()).collect();
        labels.sort();
        labels.dedup();
        PathCertificate {
            schema: PATH_SCHEMA.into(),
            g: self.design.g.to_string(),
            h: self.design.h.to_string(),
            om: self.om.number(),
            coordinates: Some(["z".into(), "q2".into(), "q3".into()]),
            lift: Some(crate::verify::path::lift_text(self.om)),
            rho: self.rho.as_ref().map(|r| r.clone().map(|x| x.to_string())),
            waypoints,
            segments,
            claim: PathClaim { det_a_sign: self.sign, closed: first.proj == last.proj, distinct_solutions: labels.len() },
        }
    }

    /// f64 samples along the path: (path parameter s in [0, #segments], det A, rho).
    pub fn samples(&self, per_segment: usize) -> Vec<(f64, f64, [f64; 3])> {
        let sys = dkp_system(&self.design, self.om);
        let det = DetA::new(&sys);
        let mut out = Vec::new();
        for (k, s) in self.segments.iter().enumerate() {
            let (a, b) = (self.waypoints[s.from].proj, self.waypoints[s.to].proj);
            for i in 0..=per_segment {
                if k > 0 && i == 0 {
                    continue;
                }
                let t = i as f64 / per_segment as f64;
                let p = segment_point(&a, &b, t);
                let Some(u) = lift_f64(self.om, &p) else { continue };
                let d = det.value_f64(&p).unwrap_or(f64::NAN);
                out.push((k as f64 + t, d, inverse_kinematics(&self.design, self.om, &u)));
            }
        }
        out
    }

    /// Total number of certified pieces.
    pub fn num_pieces(&self) -> usize {
        self.segments.iter().map(|s| s.pieces.len()).sum()
    }
}
