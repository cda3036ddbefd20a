//! lune's own curve reconstruction (`curve`, `curve_noisy`): degenerate
//! input, exact match on smooth closed curves, open-curve ends, and a
//! proptest against a brute-force exact-rational reimplementation of the
//! repairs on the oracle's conservative crust.
//!
//! Long mode: `PROPTEST_CASES=100000 cargo test -p lune-reconstruct --test curve --release`.
use core::cmp::Ordering;

use lune_delaunay::{triangulate, Algorithm, Point, Triangulation, VertexId};
use lune_oracle::predicates::{dist2_q, dot_q, point_q, sign, PointQ};
use lune_reconstruct::curve::{denoise, CORNER_RATIO, MATCH_RATIO, RATIO};
use lune_reconstruct::CurveError;
use lune_workbench::metrics::{graph_shape, normalize, pairs};

// The tests compare edge lists as `usize` pairs with the oracles'.
type Edges = Vec<(usize, usize)>;

fn curve(t: &Triangulation) -> Edges {
    pairs(&lune_reconstruct::curve(t))
}

fn curve_points(p: &[Point]) -> Result<Edges, CurveError> {
    lune_reconstruct::curve_points(p).map(|g| pairs(&g))
}

fn curve_noisy(p: &[Point]) -> Result<(Vec<Point>, Edges), CurveError> {
    lune_reconstruct::curve_noisy(p).map(|r| (r.points, pairs(&r.graph)))
}

fn curve_noisy_on(t: &Triangulation) -> Result<(Vec<Point>, Edges), CurveError> {
    lune_reconstruct::curve_noisy_on(t).map(|r| (r.points, pairs(&r.graph)))
}
use lune_workbench::{Noise, NoiseKind, Shape};
use num_rational::BigRational;
use proptest::prelude::*;

fn pts(v: &[[f64; 2]]) -> Vec<Point> {
    v.iter().map(|&[x, y]| Point::new(x, y)).collect()
}

/// `curve_noisy`'s edges with its midpoints (the points from index `n` on,
/// each between two vertices below `n`) contracted: the edges of `curve` on
/// the denoised points. Panics if a midpoint is not of that form.
fn coarse(n: usize, e: &[(usize, usize)]) -> Vec<(usize, usize)> {
    let mut mid: std::collections::BTreeMap<usize, Vec<usize>> = Default::default();
    let mut out = Vec::new();
    for &(a, b) in e {
        assert!(a < n, "edge ({a}, {b}) between two midpoints");
        if b < n {
            out.push((a, b));
        } else {
            mid.entry(b).or_default().push(a);
        }
    }
    for (m, ends) in mid {
        assert_eq!(ends.len(), 2, "midpoint {m} has neighbours {ends:?}");
        out.push((ends[0].min(ends[1]), ends[0].max(ends[1])));
    }
    normalize(&out)
}

fn degrees(n: usize, e: &[(usize, usize)]) -> Vec<usize> {
    let mut d = vec![0; n];
    for &(a, b) in e {
        d[a] += 1;
        d[b] += 1;
    }
    d
}

#[test]
fn no_points_one_point_give_no_edges() {
    assert_eq!(curve_points(&[]), Ok(vec![]));
    assert_eq!(curve_points(&pts(&[[1.0, 2.0]])), Ok(vec![]));
}

#[test]
fn two_points_are_one_segment() {
    assert_eq!(
        curve_points(&pts(&[[0.0, 0.0], [1.0, 0.0]])),
        Ok(vec![(0, 1)])
    );
}

#[test]
fn three_points_of_a_thin_triangle_give_the_path_along_the_short_sides() {
    // An obtuse triangle: the long side is not Gabriel, so the path remains.
    let e = curve_points(&pts(&[[0.0, 0.0], [1.0, 0.1], [2.0, 0.0]])).unwrap();
    assert_eq!(e, vec![(0, 1), (1, 2)]);
}

#[test]
fn collinear_points_give_the_sorted_path() {
    let p = pts(&[[3.0, 0.0], [0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [4.0, 0.0]]);
    let e = curve_points(&p).unwrap();
    assert_eq!(e, vec![(0, 3), (0, 4), (1, 2), (2, 3)]);
}

#[test]
fn duplicates_are_represented_by_their_first_occurrence() {
    let p = pts(&[[0.0, 0.0], [1.0, 0.0], [0.0, 0.0], [2.0, 0.0], [1.0, 0.0]]);
    let e = curve_points(&p).unwrap();
    assert_eq!(e, vec![(0, 1), (1, 3)]);
}

#[test]
fn non_finite_input_is_a_typed_error() {
    assert!(curve_points(&pts(&[[0.0, 0.0], [f64::NAN, 1.0], [1.0, 1.0]])).is_err());
    assert!(curve_noisy(&pts(&[[0.0, 0.0], [f64::INFINITY, 1.0], [1.0, 1.0]])).is_err());
}

#[test]
fn smooth_closed_curves_at_eps_0_3_are_reconstructed_exactly() {
    for name in [
        "circle",
        "ellipse",
        "limacon",
        "blob",
        "two-circles",
        "annulus",
    ] {
        let prep = Shape::named(name).unwrap().prepare();
        for seed in 0..3 {
            let s = prep.adaptive(0.3, 0.3, seed).unwrap();
            let e = curve_points(&s.points).unwrap();
            assert_eq!(e, normalize(&s.edges), "{name} seed {seed}");
        }
    }
}

#[test]
fn open_curve_ends_keep_degree_one() {
    for name in ["arc", "spiral"] {
        let prep = Shape::named(name).unwrap().prepare();
        for eps in [0.1, 0.2, 0.3] {
            for seed in 0..3 {
                let s = prep.adaptive(eps, 0.3, seed).unwrap();
                let e = curve_points(&s.points).unwrap();
                let truth = degrees(s.points.len(), &s.edges);
                let out = degrees(s.points.len(), &e);
                for v in 0..s.points.len() {
                    if truth[v] == 1 {
                        assert_eq!(out[v], 1, "{name} eps {eps} seed {seed} end {v}");
                    }
                }
                assert_eq!(e, normalize(&s.edges), "{name} eps {eps} seed {seed}");
            }
        }
    }
}

#[test]
fn right_angle_corners_of_the_square_and_zigzag_are_joined() {
    // Piecewise samples (every corner sampled): the conservative crust drops
    // the longer leg at each 90-degree corner; the corner-pair rule restores it.
    // Measured on the sweep: 20/20 squares and 17/20 zigzags exact (15 and 17
    // with one round of end matching); here the instances of seed 1 at
    // spacing 0.1 and 0.3 of the shortest side.
    for name in ["square", "zigzag"] {
        let p = Shape::named(name).unwrap().prepare();
        for f in [0.1, 0.3] {
            let s = p.piecewise(f * p.shortest_piece(), 0.3, 1).unwrap();
            let e = curve_points(&s.points).unwrap();
            assert_eq!(e, normalize(&s.edges), "{name} spacing {f}");
        }
    }
}

#[test]
fn end_matching_runs_in_rounds_until_no_end_joins() {
    // A square with two steps per side (8 points): the conservative crust
    // keeps three edges; in the first round of end matching one corner's
    // nearest candidate is taken by a closer pair, and the corner is joined
    // in the second round. One round left every one of these squares open
    // (0 of 5 at this spacing on the sweep).
    let p = Shape::named("square").unwrap().prepare();
    for seed in 0..5 {
        let s = p.piecewise(0.5 * p.shortest_piece(), 0.3, seed).unwrap();
        assert_eq!(s.points.len(), 8);
        let e = curve_points(&s.points).unwrap();
        assert_eq!(e, normalize(&s.edges), "seed {seed}");
    }
}

#[test]
fn the_star_tips_are_routed_through() {
    // At a 36-degree tip the conservative crust drops both true edges and
    // keeps the short cut between the tip's neighbours (or leaves them as
    // two ends); step 5 puts the isolated tip back (without it, every star
    // instance here has five isolated tips).
    let p = Shape::named("star").unwrap().prepare();
    for f in [0.1, 0.2, 0.35, 0.5] {
        let s = p.piecewise(f * p.shortest_piece(), 0.0, 0).unwrap();
        let e = curve_points(&s.points).unwrap();
        assert_eq!(e, normalize(&s.edges), "star spacing {f}, no jitter");
    }
    // With the sweep's jitter (0.3 of the spacing): measured 15 of 16 (12
    // with one round of end matching).
    let mut exact = 0;
    for seed in 0..4 {
        for f in [0.1, 0.2, 0.35, 0.5] {
            let s = p.piecewise(f * p.shortest_piece(), 0.3, seed).unwrap();
            let e = curve_points(&s.points).unwrap();
            exact += usize::from(e == normalize(&s.edges));
            assert!(degrees(s.points.len(), &e).iter().all(|&d| d <= 2));
        }
    }
    assert!(exact >= 14, "{exact} of 16 jittered stars exact");
}

#[test]
fn the_long_edge_between_two_open_curves_is_cut() {
    // Two dense parallel-free segments whose ends face each other across a
    // gap much longer than the spacing.
    let mut v = Vec::new();
    for i in 0..10 {
        v.push([f64::from(i) * 0.1, 0.0]);
    }
    for i in 0..10 {
        v.push([5.0 + f64::from(i) * 0.1, 0.0]);
    }
    let e = curve_points(&pts(&v)).unwrap();
    assert!(!e.contains(&(9, 10)));
    assert_eq!(e.len(), 18);
}

fn noisy(
    name: &str,
    eps: f64,
    d: f64,
    per: usize,
    kind: NoiseKind,
    seed: u64,
) -> lune_workbench::Sample {
    let prep = Shape::named(name).unwrap().prepare();
    let clean = prep.adaptive(eps, 0.3, seed).unwrap();
    let noise = Noise {
        factor: d,
        per_sample: per,
        kind,
        outliers: 0,
    };
    prep.noisy(&clean, &noise, seed).unwrap()
}

fn radial_rms(v: &[Point]) -> f64 {
    (v.iter()
        .map(|q| (q.x.hypot(q.y) - 1.0).powi(2))
        .sum::<f64>()
        / v.len() as f64)
        .sqrt()
}

#[test]
fn denoise_moves_a_noisy_circle_toward_the_curve() {
    // Unit circle, normal noise U(-1,1) * 0.1 (lfs = 1), about 20 points;
    // 5 seeds. The radial RMS error must drop by more than 15% on each (seed
    // 0: 21%; one round of the projection over 5-point neighbourhoods on so
    // sparse a sample removes only part of the noise).
    for seed in 0..5 {
        let s = noisy("circle", 0.2, 0.1, 1, NoiseKind::Normal, seed);
        let t = triangulate(&s.points, Algorithm::DivideAndConquer).unwrap();
        let d = denoise(&t);
        let (before, after) = (radial_rms(&s.points), radial_rms(&d.points));
        assert!(after < 0.85 * before, "seed {seed}: {after} vs {before}");
        assert!(d.source.windows(2).all(|w| w[0] < w[1]));
    }
}

#[test]
fn denoise_merges_thesis_style_clusters_and_curve_noisy_closes_the_circle() {
    // Three points per sample in the disk of radius 0.1 lfs: `curve` alone
    // breaks into many pieces; after denoising, one piece (measured: closed
    // on seeds 0 and 1, one edge short of closed on seed 2), and the radial
    // RMS error drops by 24-39%.
    let mut closed = 0;
    for seed in 0..3 {
        let s = noisy("circle", 0.2, 0.1, 3, NoiseKind::Disk, seed);
        let (p, e) = curve_noisy(&s.points).unwrap();
        let t = triangulate(&s.points, Algorithm::DivideAndConquer).unwrap();
        let n = denoise(&t).points.len();
        assert!(n < s.points.len(), "seed {seed}: nothing merged");
        assert_eq!(
            coarse(n, &e).len() * 2,
            e.len(),
            "seed {seed}: every edge split"
        );
        assert!(radial_rms(&p) < 0.8 * radial_rms(&s.points), "seed {seed}");
        let g = graph_shape(p.len(), &e);
        assert!(
            g.components == 1 && g.isolated == 0 && g.degree_at_most_2,
            "seed {seed}: {g:?}"
        );
        closed += usize::from(e.len() == p.len());
        let raw = graph_shape(s.points.len(), &curve_points(&s.points).unwrap());
        assert!(raw.components > 5, "seed {seed}: curve alone gave {raw:?}");
    }
    assert!(closed >= 2);
}

#[test]
fn denoise_keeps_a_clean_sample_nearly_in_place() {
    let s = Shape::named("ellipse")
        .unwrap()
        .prepare()
        .adaptive(0.2, 0.3, 1)
        .unwrap();
    let t = triangulate(&s.points, Algorithm::DivideAndConquer).unwrap();
    let d = denoise(&t);
    assert_eq!(d.points.len(), s.points.len());
    for (q, &i) in d.points.iter().zip(&d.source) {
        let p = s.points[i];
        assert!((q.x - p.x).hypot(q.y - p.y) < 0.01, "{i} moved");
    }
    let (_, e) = curve_noisy(&s.points).unwrap();
    assert_eq!(coarse(s.points.len(), &e), normalize(&s.edges));
}

#[test]
fn curve_noisy_on_noisy_open_curves_keeps_two_ends_of_degree_one() {
    for name in ["arc", "spiral"] {
        for seed in 0..3 {
            let s = noisy(name, 0.1, 0.05, 1, NoiseKind::Normal, seed);
            let (p, e) = curve_noisy(&s.points).unwrap();
            let d = degrees(p.len(), &e);
            assert_eq!(
                d.iter().filter(|&&x| x == 1).count(),
                2,
                "{name} seed {seed}"
            );
            assert!(d.iter().all(|&x| x == 1 || x == 2), "{name} seed {seed}");
            assert_eq!(e.len(), p.len() - 1, "{name} seed {seed}: not one path");
        }
    }
}

#[test]
fn curve_noisy_degenerate_input() {
    assert_eq!(curve_noisy(&[]), Ok((vec![], vec![])));
    let one = pts(&[[1.0, 2.0]]);
    assert_eq!(curve_noisy(&one), Ok((one.clone(), vec![])));
    let two = pts(&[[0.0, 0.0], [1.0, 0.0]]);
    assert_eq!(curve_noisy(&two), Ok((two.clone(), vec![(0, 1)])));
    // Three points: too few for a fit, and a chain of fewer than 5 points is
    // not smoothed: the points stay.
    let three = pts(&[[0.0, 0.0], [1.0, 0.1], [2.0, 0.0]]);
    let (p, e) = curve_noisy(&three).unwrap();
    assert_eq!(e, vec![(0, 1), (1, 2)]);
    assert_eq!(p, three);
    // Collinear: every neighbourhood and every smoothing window is exactly
    // collinear, so no point moves; the output is the sorted path.
    let line = pts(&[
        [3.0, 0.0],
        [0.0, 0.0],
        [1.0, 0.0],
        [2.0, 0.0],
        [4.0, 0.0],
        [5.0, 0.0],
    ]);
    // The refinement splits each edge at its exact midpoint (the four-point
    // rule, and the quadratic one at the ends, on evenly spaced collinear
    // points), appended in path order from the lower-indexed end (x = 0).
    let (p, e) = curve_noisy(&line).unwrap();
    assert_eq!(p[..6], line);
    assert_eq!(
        p[6..],
        pts(&[[0.5, 0.0], [1.5, 0.0], [2.5, 0.0], [3.5, 0.0], [4.5, 0.0]])
    );
    assert_eq!(
        e,
        vec![
            (0, 8),
            (0, 9),
            (1, 6),
            (2, 6),
            (2, 7),
            (3, 7),
            (3, 8),
            (4, 9),
            (4, 10),
            (5, 10)
        ]
    );
    assert_eq!(coarse(6, &e), vec![(0, 3), (0, 4), (1, 2), (2, 3), (4, 5)]);
    // Duplicates: represented by their first occurrence (merged away).
    let dup = pts(&[[0.0, 0.0], [1.0, 0.0], [0.0, 0.0], [2.0, 0.0], [1.0, 0.0]]);
    let (p, e) = curve_noisy(&dup).unwrap();
    assert_eq!(p, pts(&[[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]));
    assert_eq!(e, vec![(0, 1), (1, 2)]);
}

/// Hausdorff distance / bbox diagonal of the polyline `(p, e)` to the true
/// curve of `s`.
fn hausdorff_to_truth(s: &lune_workbench::Sample, p: &[Point], e: &[(usize, usize)]) -> f64 {
    let (cp, ce) = lune_workbench::metrics::curve_polyline(&s.curve);
    lune_workbench::metrics::distances(p, e, &cp, &ce)
        .unwrap()
        .hausdorff
}

#[test]
fn smoothing_along_the_curve_lowers_the_error_on_noisy_circles_and_arcs() {
    // Normal noise 0.1 lfs at eps 0.2 (the sweep's D = 0.1): the circle fits
    // along each component must lower the Hausdorff distance to the true
    // curve below that of the denoised points joined by the same edges (the
    // output without the smoothing, ratio 1). Measured ratios over these 10
    // instances: 0.48-1.002, mean 0.71 (the circle with seed 1 is a tie).
    let mut ratios = Vec::new();
    for name in ["circle", "arc"] {
        for seed in 0..5 {
            let s = noisy(name, 0.2, 0.1, 1, NoiseKind::Normal, seed);
            let (p, e) = curve_noisy(&s.points).unwrap();
            let t = triangulate(&s.points, Algorithm::DivideAndConquer).unwrap();
            let d = denoise(&t);
            let n = d.points.len();
            let e = coarse(n, &e);
            assert_eq!(e, curve_points(&d.points).unwrap());
            // The smoothing alone: the smoothed vertices, without the
            // refinement's midpoints (tested below).
            let (after, before) = (
                hausdorff_to_truth(&s, &p[..n], &e),
                hausdorff_to_truth(&s, &d.points, &e),
            );
            assert!(
                after < 1.05 * before,
                "{name} seed {seed}: {after} vs {before}"
            );
            ratios.push(after / before);
        }
    }
    let mean = ratios.iter().sum::<f64>() / ratios.len() as f64;
    assert!(mean < 0.8, "mean ratio {mean}: {ratios:?}");
}

#[test]
fn refinement_removes_the_sagitta_of_a_sparse_circle() {
    // A clean circle with 16 samples: the polygon through them is off the
    // circle by its sagitta 1 - cos(pi/16) = 0.0192 (0.68% of the diagonal);
    // with one four-point midpoint per edge, by that of 32 edges, 0.0048,
    // plus the rule's error at the midpoints, 1 - (9 cos(pi/16) -
    // cos(3 pi/16)) / 8 = 5.5e-4: a ratio of about 0.28.
    let s = Shape::named("circle")
        .unwrap()
        .prepare()
        .uniform(16, 0.0, 0)
        .unwrap();
    let (p, e) = curve_noisy(&s.points).unwrap();
    assert_eq!((p.len(), e.len()), (32, 32));
    let coarse_e = coarse(16, &e);
    let (fine, rough) = (
        hausdorff_to_truth(&s, &p, &e),
        hausdorff_to_truth(&s, &p[..16], &coarse_e),
    );
    let sag = (1.0 - (std::f64::consts::PI / 16.0).cos()) / 8f64.sqrt();
    assert!((rough - sag).abs() < 0.01 * sag, "{rough} vs {sag}");
    assert!(fine < 0.3 * rough, "{fine} vs {rough}");
    // Every midpoint is on the circle to the rule's accuracy.
    for m in &p[16..] {
        assert!((m.x.hypot(m.y) - 1.0).abs() < 1e-3, "{m:?}");
    }
}

#[test]
fn refinement_lowers_the_error_on_noisy_sparse_curves() {
    // The sweep's D = 0.1 on three shapes, five seeds: the midpoints lower
    // the Hausdorff distance of the smoothed polygon on average (measured
    // ratios over these 15 instances: 0.57-1.05, mean 0.84; 1 without it).
    let mut ratios = Vec::new();
    for name in ["circle", "blob", "arc"] {
        for seed in 0..5 {
            let s = noisy(name, 0.2, 0.1, 1, NoiseKind::Normal, seed);
            let (p, e) = curve_noisy(&s.points).unwrap();
            let t = triangulate(&s.points, Algorithm::DivideAndConquer).unwrap();
            let n = denoise(&t).points.len();
            let fine = hausdorff_to_truth(&s, &p, &e);
            let rough = hausdorff_to_truth(&s, &p[..n], &coarse(n, &e));
            ratios.push(fine / rough);
        }
    }
    let mean = ratios.iter().sum::<f64>() / ratios.len() as f64;
    assert!(mean < 0.9, "mean ratio {mean}: {ratios:?}");
}

#[test]
fn smoothing_keeps_path_ends_at_degree_one_and_reaches_the_true_ends() {
    // The arc at D = 0.1: one path, two ends of degree 1, and each true end
    // of the arc within 3% of the diagonal of an output end (the thinning
    // pulls a merged end inwards; the end is projected from its outermost
    // group member).
    for seed in 0..5 {
        let s = noisy("arc", 0.2, 0.1, 1, NoiseKind::Normal, seed);
        let (p, e) = curve_noisy(&s.points).unwrap();
        let d = degrees(p.len(), &e);
        assert_eq!(d.iter().filter(|&&x| x == 1).count(), 2, "seed {seed}");
        assert_eq!(e.len(), p.len() - 1, "seed {seed}: not one path");
        let (cp, _) = lune_workbench::metrics::curve_polyline(&s.curve);
        let diag = {
            let (mut lo, mut hi) = ((f64::MAX, f64::MAX), (f64::MIN, f64::MIN));
            for q in &cp {
                lo = (lo.0.min(q.x), lo.1.min(q.y));
                hi = (hi.0.max(q.x), hi.1.max(q.y));
            }
            (hi.0 - lo.0).hypot(hi.1 - lo.1)
        };
        let ends: Vec<Point> = (0..p.len()).filter(|&i| d[i] == 1).map(|i| p[i]).collect();
        for t in [cp[0], cp[cp.len() - 1]] {
            let gap = ends
                .iter()
                .map(|q| (q.x - t.x).hypot(q.y - t.y))
                .fold(f64::INFINITY, f64::min);
            assert!(
                gap < 0.03 * diag,
                "seed {seed}: true end {t:?} is {gap} from the output"
            );
        }
    }
}

#[test]
fn exactly_collinear_stretches_do_not_move_under_the_smoothing() {
    // A "D": 21 points exactly on the x axis (x = 0..20, y = 0) closed by a
    // noisy half circle of radius 10 above it. The windows that lie on the
    // straight side are exactly collinear, so their centre points keep their
    // denoised positions, which are on the axis.
    let mut v: Vec<[f64; 2]> = (0..=20).map(|i| [f64::from(i), 0.0]).collect();
    for i in 1..30 {
        let a = f64::from(i) * std::f64::consts::PI / 30.0;
        let r = 10.0 + 0.3 * f64::from(i % 3) - 0.3;
        v.push([10.0 + r * a.cos(), r * a.sin()]);
    }
    let p = pts(&v);
    let (q, e) = curve_noisy(&p).unwrap();
    assert_eq!(e.len(), q.len(), "one closed curve");
    let t = triangulate(&p, Algorithm::DivideAndConquer).unwrap();
    let d = denoise(&t);
    let mut still = 0;
    for (k, &src) in d.source.iter().enumerate() {
        // Points 9..=11 of the axis: every window of half-width at most
        // MAX_HALF_WINDOW = 8 around them (or around a neighbour, when one
        // fit serves two or four points) lies on the axis.
        if (9..=11).contains(&src) {
            assert_eq!(q[k], d.points[k], "axis point {src} moved");
            assert_eq!(q[k].y, 0.0);
            still += 1;
        }
    }
    assert_eq!(still, 3);
}

#[test]
fn curve_noisy_commutes_with_power_of_two_scaling() {
    // No absolute tolerance anywhere: scaling the input by 2^40 or 2^-40
    // (exact in f64) scales every output point exactly and keeps the edges.
    for (name, per, kind) in [("blob", 1, NoiseKind::Normal), ("arc", 3, NoiseKind::Disk)] {
        let s = noisy(name, 0.2, 0.1, per, kind, 3);
        let (p, e) = curve_noisy(&s.points).unwrap();
        for f in [2f64.powi(40), 2f64.powi(-40)] {
            let scaled: Vec<Point> = s
                .points
                .iter()
                .map(|q| Point::new(q.x * f, q.y * f))
                .collect();
            let (ps, es) = curve_noisy(&scaled).unwrap();
            assert_eq!(es, e, "{name} x{f}");
            for (a, b) in ps.iter().zip(&p) {
                assert_eq!((a.x, a.y), (b.x * f, b.y * f), "{name} x{f}");
            }
        }
    }
}

// ---- exact oracle -------------------------------------------------------

fn q(x: f64) -> BigRational {
    lune_oracle::predicates::to_rational(x)
}

/// Brute-force reimplementation of steps 2–5 in exact rationals, from the
/// oracle's conservative crust and the triangulation's Delaunay neighbours
/// `dn` and triangles `tri` round each vertex (pairs of corners).
fn oracle_curve(
    p: &[[f64; 2]],
    voronoi: &[[f64; 2]],
    dn: &[Vec<usize>],
    tri: &[Vec<(usize, usize)>],
) -> Vec<(usize, usize)> {
    let n = p.len();
    let pq: Vec<PointQ> = p.iter().map(|&x| point_q(x)).collect();
    let d2 = |a: usize, b: usize| dist2_q(&pq[a], &pq[b]);
    let by = |v: usize, x: usize, y: usize| d2(v, x).cmp(&d2(v, y)).then(x.cmp(&y));
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (a, b) in lune_oracle::graphs::conservative_crust(p, voronoi) {
        adj[a as usize].push(b as usize);
        adj[b as usize].push(a as usize);
    }
    let kept: Vec<Vec<usize>> = (0..n)
        .map(|v| {
            let mut s = adj[v].clone();
            s.sort_by(|&x, &y| by(v, x, y));
            s.truncate(2);
            s
        })
        .collect();
    for v in 0..n {
        adj[v].retain(|&x| kept[v].contains(&x) && kept[x].contains(&v));
    }
    // Longest other edge at either end; ratio test on squared lengths.
    let too_long = |adj: &[Vec<usize>], a: usize, b: usize, ratio: f64| -> Option<bool> {
        let mut best: Option<BigRational> = None;
        for (v, s) in [(a, b), (b, a)] {
            for &o in &adj[v] {
                if o != s {
                    let l = d2(v, o);
                    if best.as_ref().is_none_or(|m| l > *m) {
                        best = Some(l);
                    }
                }
            }
        }
        best.map(|m| d2(a, b) > q(ratio * ratio) * m)
    };
    let mut cut = Vec::new();
    for a in 0..n {
        for &b in &adj[a] {
            if a < b && too_long(&adj, a, b, RATIO) == Some(true) {
                cut.push((a, b));
            }
        }
    }
    for (a, b) in cut {
        adj[a].retain(|&x| x != b);
        adj[b].retain(|&x| x != a);
    }
    let obtuse =
        |v: usize, a: usize, b: usize| sign(&dot_q(&pq[v], &pq[a], &pq[b])) == Ordering::Less;
    // r strictly beyond the perpendicular at v to v's edge (or v has none).
    let half =
        |adj: &[Vec<usize>], v: usize, r: usize| adj[v].first().is_none_or(|&qq| obtuse(v, qq, r));
    let prop = |adj: &[Vec<usize>], v: usize| -> Option<usize> {
        if adj[v].len() > 1 {
            return None;
        }
        dn[v]
            .iter()
            .copied()
            .filter(|&r| adj[r].len() <= 1 && !adj[v].contains(&r))
            .filter(|&r| !(adj[v].is_empty() && adj[r].is_empty()))
            .filter(|&r| half(adj, v, r) || half(adj, r, v))
            .min_by(|&x, &y| by(v, x, y))
    };
    // Rounds of mutual proposals until none joins.
    loop {
        let props: Vec<Option<usize>> = (0..n).map(|v| prop(&adj, v)).collect();
        let mut joins = Vec::new();
        for v in 0..n {
            if let Some(r) = props[v] {
                let ratio = if half(&adj, v, r) && half(&adj, r, v) {
                    MATCH_RATIO
                } else {
                    CORNER_RATIO
                };
                if v < r && props[r] == Some(v) && too_long(&adj, v, r, ratio) == Some(false) {
                    joins.push((v, r));
                }
            }
        }
        if joins.is_empty() {
            break;
        }
        for (a, b) in joins {
            adj[a].push(b);
            adj[b].push(a);
        }
    }
    let mut out: Vec<(usize, usize)> = (0..n)
        .flat_map(|a| adj[a].iter().filter(move |&&b| a < b).map(move |&b| (a, b)))
        .collect();
    out.sort_unstable();
    // 5. Each isolated vertex, in index order: the output edge it faces
    // across a Delaunay triangle, or two ends among its Delaunay neighbours,
    // whichever has the nearer far corner (ties: the edge; then the smaller
    // pair); the edge is replaced by the two new ones, the ends are bridged.
    let far = |v: usize, (a, b): (usize, usize)| d2(v, a).max(d2(v, b));
    for v in 0..n {
        let deg = |out: &[(usize, usize)], u: usize| {
            out.iter().filter(|&&(a, b)| a == u || b == u).count()
        };
        if deg(&out, v) > 0 {
            continue;
        }
        let by =
            |e: &(usize, usize), f: &(usize, usize)| far(v, *e).cmp(&far(v, *f)).then(e.cmp(f));
        let insert = tri[v]
            .iter()
            .map(|&(a, b)| (a.min(b), a.max(b)))
            .filter(|e| out.contains(e))
            .min_by(by);
        let ends: Vec<usize> = dn[v]
            .iter()
            .copied()
            .filter(|&u| deg(&out, u) == 1)
            .collect();
        let mut pairs = Vec::new();
        for (i, &a) in ends.iter().enumerate() {
            for &b in &ends[i + 1..] {
                let e = (a.min(b), a.max(b));
                if !out.contains(&e) {
                    pairs.push(e);
                }
            }
        }
        let bridge = pairs.into_iter().min_by(by);
        let use_bridge = bridge.is_some_and(|e| insert.is_none_or(|f| far(v, e) < far(v, f)));
        let (a, b) = match (use_bridge, bridge, insert) {
            (true, Some(e), _) => e,
            (false, _, Some(e)) => {
                out.retain(|&x| x != e);
                e
            }
            _ => continue,
        };
        out.extend([(v.min(a), v.max(a)), (v.min(b), v.max(b))]);
        out.sort_unstable();
        out.dedup();
    }
    out
}

fn distinct(mut v: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    let mut seen = Vec::new();
    v.retain(|p| {
        let k = (p[0].to_bits(), p[1].to_bits());
        if seen.contains(&k) {
            false
        } else {
            seen.push(k);
            true
        }
    });
    v
}

fn points_strategy() -> impl Strategy<Value = Vec<[f64; 2]>> {
    prop_oneof![
        prop::collection::vec(prop::array::uniform2(-100.0f64..100.0), 0..14),
        // Grid-snapped: collinear and cocircular ties.
        prop::collection::vec(prop::array::uniform2((0i32..5).prop_map(f64::from)), 0..14),
        prop::collection::vec(
            prop::array::uniform2((0i32..9).prop_map(|k| f64::from(k) * 0.125)),
            0..12
        ),
    ]
    .prop_map(distinct)
}

proptest! {
    #![proptest_config(ProptestConfig::default())]
    #[test]
    fn curve_matches_the_exact_oracle_and_is_a_delaunay_subgraph_of_degree_two(v in points_strategy()) {
        let p = pts(&v);
        let Ok(t) = triangulate(&p, Algorithm::DivideAndConquer) else {
            prop_assert!(p.is_empty());
            return Ok(());
        };
        let e = curve(&t);
        // Subgraph of the Delaunay graph (weak bound: every chord of a
        // cocircular cell), max degree 2.
        let (_, weak) = lune_oracle::graphs::delaunay_edge_bounds(&v);
        for &(a, b) in &e {
            prop_assert!(weak.binary_search(&(a as u32, b as u32)).is_ok(), "{a}-{b} not Delaunay");
        }
        prop_assert!(degrees(v.len(), &e).iter().all(|&d| d <= 2));
        let voronoi: Vec<[f64; 2]> = t.voronoi().vertices().iter().map(|c| [c.x, c.y]).collect();
        let dn: Vec<Vec<usize>> = (0..v.len())
            .map(|i| t.neighbors(VertexId::from_index(i)).map(|w| w.index()).collect())
            .collect();
        let tri: Vec<Vec<(usize, usize)>> = (0..v.len())
            .map(|i| {
                t.triangles_around(VertexId::from_index(i))
                    .map(|(a, b)| (a.index(), b.index()))
                    .collect()
            })
            .collect();
        prop_assert_eq!(e, oracle_curve(&v, &voronoi, &dn, &tri));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::default())]
    #[test]
    fn curve_noisy_never_panics_and_outputs_a_graph_of_degree_two(v in points_strategy()) {
        let p = pts(&v);
        let (q, e) = curve_noisy(&p).unwrap();
        prop_assert!(q.iter().all(|c| c.x.is_finite() && c.y.is_finite()));
        prop_assert!(e.windows(2).all(|w| w[0] < w[1]));
        prop_assert!(e.iter().all(|&(a, b)| a < b && b < q.len()));
        prop_assert!(degrees(q.len(), &e).iter().all(|&d| d <= 2));
        // The reconstruction step is `curve` on the denoised points (the
        // smoothing after it moves points and decides nothing; the
        // refinement only splits edges).
        if !p.is_empty() {
            let t = triangulate(&p, Algorithm::DivideAndConquer).unwrap();
            let d = denoise(&t);
            let n = d.points.len();
            prop_assert!(n <= p.len() && n <= q.len());
            let c = coarse(n, &e);
            prop_assert_eq!(q.len() - n, e.len() - c.len(), "one midpoint per split edge");
            prop_assert_eq!(c, curve_points(&d.points).unwrap());
        }
    }
}

#[test]
fn curve_noisy_on_a_triangulation_equals_curve_noisy_of_its_points() {
    // `curve_noisy_on` skips the first triangulation; on the divide and
    // conquer's triangulation it is `curve_noisy` bit for bit (noisy blobs,
    // thesis-style clusters, outliers, a grid-snapped sample with many
    // equal lengths, duplicates). On Bowyer–Watson's triangulation of points
    // in general position (no exactly equal lengths) it is the same too.
    let mut inputs = Vec::new();
    for seed in 0..3 {
        inputs.push(noisy("blob", 0.2, 0.05, 1, NoiseKind::Normal, seed).points);
        inputs.push(noisy("two-circles", 0.3, 0.1, 3, NoiseKind::Disk, seed).points);
    }
    let grid: Vec<Point> = noisy("circle", 0.2, 0.1, 2, NoiseKind::Disk, 7)
        .points
        .iter()
        .map(|p| Point::new((p.x * 64.0).round() / 64.0, (p.y * 64.0).round() / 64.0))
        .collect();
    let mut dup = inputs[0].clone();
    dup.extend_from_slice(&inputs[0][..10]);
    for (k, p) in inputs.iter().chain([&grid, &dup]).enumerate() {
        let t = triangulate(p, Algorithm::DivideAndConquer).unwrap();
        let whole = curve_noisy(p).unwrap();
        assert!(!whole.1.is_empty(), "input {k}");
        assert_eq!(curve_noisy_on(&t).unwrap(), whole, "input {k}");
        if k < inputs.len() {
            let bw = triangulate(p, Algorithm::BowyerWatson).unwrap();
            assert_eq!(
                curve_noisy_on(&bw).unwrap(),
                whole,
                "input {k}, Bowyer-Watson"
            );
        }
    }
    // No points: nothing, as `curve_noisy(&[])`.
    let t = triangulate(&[], Algorithm::DivideAndConquer).unwrap();
    assert_eq!(curve_noisy_on(&t), Ok((vec![], vec![])));
}
