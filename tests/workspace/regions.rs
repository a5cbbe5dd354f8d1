//! Aspects and basic regions: checked against slower obvious methods (dense f64 sampling) and
//! the paper's qualitative facts.

use rps3::robot::{dkp_system, Design, Om};
use rps3::workspace::aspects::{aspect_cover, AspectGrid};
use rps3::workspace::lift::lift_f64;
use rps3::workspace::segment::DetA;
use rps3::workspace::slice::workspace_slice;

/// Every certified class has the sign that f64 evaluation finds at random points of its cells,
/// both signs occur (so at least two aspects), and det A < 0 <-> det A > 0 under z -> -z with
/// q2 -> -q2 (the symmetry the paper uses: "three roots with z = -3").
#[test]
fn aspect_cover_signs_agree_with_sampling_and_both_signs_occur() {
    for om in Om::ALL {
        let sys = dkp_system(&Design::unit(), om);
        let g = AspectGrid { z_max: 7.0, nz: 28, nq: 8, depth: 2 };
        let cover = aspect_cover(&sys, &g);
        assert!(cover.components[0] >= 1 && cover.components[1] >= 1, "{om}: both signs");
        let det = DetA::new(&sys);
        let mut checked = 0;
        let mut state = 12345u64;
        let mut rnd = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..20000 {
            let p = [-7.0 + 14.0 * rnd(), -1.0 + 2.0 * rnd(), -1.0 + 2.0 * rnd()];
            if p[1] * p[1] + p[2] * p[2] >= 1.0 {
                continue;
            }
            if let Some(c) = cover.locate(&p) {
                let v = det.value_f64(&p).unwrap();
                assert_eq!(v.signum() as i8, cover.classes[c].det_a_sign, "{om}: class {c} at {p:?}");
                checked += 1;
            }
        }
        assert!(checked > 4000, "{om}: only {checked} samples fell in certified cells");
        // Largest classes come in mirror pairs of opposite sign and equal size.
        let (a, b) = (&cover.classes[0], &cover.classes[1]);
        assert_eq!(a.cells, b.cells, "{om}");
        assert_eq!(a.det_a_sign, -b.det_a_sign, "{om}");
    }
}

/// The paper's slice z = 3, det A > 0: basic regions with 8 DKP poses and with 4; the three named
/// poses P1, P2, P3 (resp. P5, P6, P7) lie in three different 8-pose regions.
#[test]
fn slice_z3_has_8_and_4_pose_regions_and_the_named_poses_in_distinct_8_regions() {
    for (om, names) in [(Om::One, ["P1", "P2", "P3"]), (Om::Two, ["P5", "P6", "P7"])] {
        let sys = dkp_system(&Design::unit(), om);
        let s = workspace_slice(&sys, 3.0, 64, 6);
        let pos: Vec<_> = s.regions.iter().filter(|r| r.det_a_sign > 0 && r.dkp_poses.is_some()).collect();
        assert!(pos.iter().any(|r| r.dkp_poses == Some(8)), "{om}: an 8-pose region");
        assert!(pos.iter().any(|r| r.dkp_poses == Some(4)), "{om}: a 4-pose region");
        for r in s.regions.iter().filter(|r| r.dkp_poses.is_some()) {
            let n = r.dkp_poses.unwrap();
            assert!(n == 8 || n == 4, "{om}: region {} has {n} poses", r.id);
            // The sample's image is not on the DV: the count is certified; and the sample has the
            // region's det A sign in f64 too.
            let det = DetA::new(&sys);
            assert_eq!(det.value_f64(&r.sample).unwrap().signum() as i8, r.det_a_sign);
            assert!(lift_f64(om, &r.sample).is_some());
        }
        // Locate the named poses (printed values) in the grid: nearest grid point's region.
        let mut regs = Vec::new();
        for name in names {
            let p = rps3::workspace::named::printed(name).unwrap();
            let proj = rps3::workspace::lift::project(om, &p.unknowns);
            let best = s
                .points
                .iter()
                .filter(|q| q.region != usize::MAX)
                .min_by(|a, b| {
                    let da = (a.q2 - proj[1]).powi(2) + (a.q3 - proj[2]).powi(2);
                    let db = (b.q2 - proj[1]).powi(2) + (b.q3 - proj[2]).powi(2);
                    da.total_cmp(&db)
                })
                .unwrap();
            let r = &s.regions[best.region];
            assert_eq!(r.det_a_sign, 1, "{om} {name}");
            assert_eq!(r.dkp_poses, Some(8), "{om} {name}: region {}", r.id);
            regs.push(r.id);
        }
        regs.sort();
        regs.dedup();
        assert_eq!(regs.len(), 3, "{om}: the three named poses lie in distinct basic regions");
    }
}

/// Joining classes by certified paths only ever joins classes of one sign, and the groups
/// partition the classes; the mirror symmetry z -> -z (sign flipped) is kept.
#[test]
fn joining_classes_by_certified_paths_respects_signs() {
    use rps3::workspace::aspects::join_classes_by_paths;
    let sys = dkp_system(&Design::unit(), Om::One);
    let cover = aspect_cover(&sys, &AspectGrid { z_max: 7.0, nz: 28, nq: 8, depth: 2 });
    let (groups, joined) = join_classes_by_paths(&sys, &cover, 4);
    for &(a, b) in &joined {
        assert_eq!(cover.classes[a].det_a_sign, cover.classes[b].det_a_sign);
    }
    let mut all: Vec<usize> = groups.iter().flatten().copied().collect();
    all.sort();
    assert_eq!(all, (0..cover.classes.len()).collect::<Vec<_>>());
    for g in &groups {
        assert!(g.iter().all(|&c| cover.classes[c].det_a_sign == cover.classes[g[0]].det_a_sign));
    }
    let per_sign = |s: i8| groups.iter().filter(|g| cover.classes[g[0]].det_a_sign == s).count();
    assert_eq!(per_sign(1), per_sign(-1), "mirror symmetry");
}
