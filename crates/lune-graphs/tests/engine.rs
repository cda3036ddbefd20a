//! The graph engine (issue 18: its scans in parallel ranges of quads, its
//! output sorts in parallel ranges of input indices; and the coherent-id
//! variant that was measured and dropped, which this test checked too) gives
//! exactly the graphs of the plain definitions on the triangulation,
//! whatever the thread count: Gabriel, Urquhart and the NNG against a direct pass over the
//! Delaunay edges (input indices, public API), the EMST against Kruskal over
//! every Delaunay edge in exact length order with ties by input indices (the
//! tree under that strict order is unique), the RNG against the oracle
//! (small inputs) or the one-thread result (large ones), and
//! `proximity_graphs` against the four graphs computed alone.
//!
//! Families: uniform, grid (exact ties, cocircular quadruples), points on
//! circles, collinear, and duplicate-heavy. Case counts: `PROPTEST_CASES`.

use core::cmp::Ordering;
use lune_delaunay::{triangulate, Algorithm, Point, Threads, Triangulation};
use lune_graphs as g;
use lune_predicates::{compare_distance, compare_lengths, diametral_side, lune_side, DiskSide};
use proptest::prelude::*;

fn sorted(mut e: Vec<(u32, u32)>) -> Vec<(u32, u32)> {
    for x in &mut e {
        if x.0 > x.1 {
            *x = (x.1, x.0);
        }
    }
    e.sort_unstable();
    e
}

/// Every Delaunay edge once, in quad order and orientation, with its apexes.
fn edges_with_apexes(t: &Triangulation) -> Vec<(u32, u32, Vec<u32>)> {
    t.edge_refs()
        .map(|e| {
            let (a, b) = (t.org(e).index() as u32, t.dest(e).index() as u32);
            let mut apex = Vec::new();
            for s in [e, t.sym(e)] {
                if t.left_face(s).is_some() {
                    apex.push(t.dest(t.lnext(s)).index() as u32);
                }
            }
            (a, b, apex)
        })
        .collect()
}

fn reference_gabriel(t: &Triangulation) -> Vec<(u32, u32)> {
    let p = |v: u32| t.points()[v as usize];
    sorted(
        edges_with_apexes(t)
            .into_iter()
            .filter(|(a, b, c)| {
                c.iter()
                    .all(|&c| diametral_side(p(*a), p(*b), p(c)) == DiskSide::Outside)
            })
            .map(|(a, b, _)| (a, b))
            .collect(),
    )
}

fn reference_urquhart(t: &Triangulation) -> Vec<(u32, u32)> {
    let p = |v: u32| t.points()[v as usize];
    sorted(
        edges_with_apexes(t)
            .into_iter()
            .filter(|(a, b, c)| {
                c.iter()
                    .all(|&c| lune_side(p(*a), p(*b), p(c)) != DiskSide::Inside)
            })
            .map(|(a, b, _)| (a, b))
            .collect(),
    )
}

fn reference_nng(t: &Triangulation) -> Vec<(u32, u32)> {
    let p = |v: u32| t.points()[v as usize];
    let edges: Vec<(u32, u32)> = edges_with_apexes(t)
        .into_iter()
        .map(|(a, b, _)| (a, b))
        .collect();
    let mut best: Vec<Option<u32>> = vec![None; t.points().len()];
    for &(a, b) in &edges {
        for (x, y) in [(a, b), (b, a)] {
            match best[x as usize] {
                Some(c) if compare_distance(p(x), p(y), p(c)) != Ordering::Less => {}
                _ => best[x as usize] = Some(y),
            }
        }
    }
    let tied = |x: u32, y: u32| {
        let c = best[x as usize].expect("an end of an edge has a best");
        compare_distance(p(x), p(y), p(c)) == Ordering::Equal
    };
    sorted(
        edges
            .into_iter()
            .filter(|&(a, b)| tied(a, b) || tied(b, a))
            .collect(),
    )
}

/// Kruskal over every Delaunay edge (scan orientation), exact length order,
/// exactly equal lengths by `(a, b)`: the unique MST under that order.
fn reference_emst(t: &Triangulation) -> Vec<(u32, u32)> {
    let p = |v: u32| t.points()[v as usize];
    let mut edges: Vec<(u32, u32)> = edges_with_apexes(t)
        .into_iter()
        .map(|(a, b, _)| (a, b))
        .collect();
    edges.sort_by(|&(a, b), &(c, d)| {
        compare_lengths(p(a), p(b), p(c), p(d)).then((a, b).cmp(&(c, d)))
    });
    let mut parent: Vec<u32> = (0..t.points().len() as u32).collect();
    fn find(parent: &mut [u32], mut x: u32) -> u32 {
        while parent[x as usize] != x {
            parent[x as usize] = parent[parent[x as usize] as usize];
            x = parent[x as usize];
        }
        x
    }
    let mut tree = Vec::new();
    for (a, b) in edges {
        let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
        if ra != rb {
            parent[ra as usize] = rb;
            tree.push((a, b));
        }
    }
    sorted(tree)
}

/// Every check on `pts` at 1, 2 and 8 threads; `rng_want`: the RNG to
/// compare with (the oracle's on small inputs).
fn check(pts: &[Point], rng_want: Option<Vec<(u32, u32)>>) -> Result<(), String> {
    let base = triangulate(pts, Algorithm::DivideAndConquer).map_err(|e| e.to_string())?;
    let want = (
        reference_gabriel(&base),
        reference_urquhart(&base),
        reference_nng(&base),
        reference_emst(&base),
    );
    let rng_want = rng_want.unwrap_or_else(|| g::rng(&base).edges().to_vec());
    for k in [1, 2, 8] {
        let mut t = base.clone();
        t.set_threads(Threads::new(k).expect("at least one"));
        let got = (
            g::gabriel(&t).edges().to_vec(),
            g::urquhart(&t).edges().to_vec(),
            g::nng(&t).edges().to_vec(),
            g::emst(&t).edges().to_vec(),
        );
        if got != want {
            return Err(format!("{k} threads: gabriel/urquhart/nng/emst differ"));
        }
        if g::rng(&t).edges() != rng_want.as_slice() {
            return Err(format!("{k} threads: rng differs"));
        }
        let prox = g::proximity_graphs(&t);
        let alone = (
            prox.gabriel.edges() == want.0.as_slice(),
            prox.rng.edges() == rng_want.as_slice(),
            prox.emst.edges() == want.3.as_slice(),
            prox.nng.edges() == want.2.as_slice(),
        );
        if alone != (true, true, true, true) {
            return Err(format!("{k} threads: proximity_graphs {alone:?}"));
        }
        let del = g::delaunay(&t);
        if del.edges() != g::delaunay(&base).edges() {
            return Err(format!("{k} threads: delaunay differs"));
        }
    }
    Ok(())
}

fn arr(pts: &[Point]) -> Vec<[f64; 2]> {
    pts.iter().map(|p| [p.x, p.y]).collect()
}

fn small(pts: &[Point]) -> Result<(), String> {
    check(pts, Some(lune_oracle::graphs::rng(&arr(pts))))
}

/// Integer points on circles of radius 5, 25 and 65 about `(cx, cy)` (many
/// on each: Pythagorean triples), a cocircular family.
fn on_circles(cx: i32, cy: i32, take: usize) -> Vec<Point> {
    let mut v = Vec::new();
    for r in [5i32, 25, 65] {
        for x in -r..=r {
            for y in -r..=r {
                if x * x + y * y == r * r {
                    v.push(Point::new(f64::from(cx + x), f64::from(cy + y)));
                }
            }
        }
    }
    v.truncate(take);
    v
}

fn pt((x, y): (i32, i32)) -> Point {
    Point::new(f64::from(x), f64::from(y))
}

proptest! {
    #[test]
    fn uniform_matches_the_references(raw in prop::collection::vec((0.0f64..1.0, 0.0f64..1.0), 1..150)) {
        let pts: Vec<Point> = raw.into_iter().map(|(x, y)| Point::new(x, y)).collect();
        prop_assert_eq!(small(&pts), Ok(()));
    }

    #[test]
    fn grid_matches_the_references(raw in prop::collection::vec((0i32..9, 0i32..9), 1..120)) {
        let pts: Vec<Point> = raw.into_iter().map(pt).collect();
        prop_assert_eq!(small(&pts), Ok(()));
    }

    #[test]
    fn cocircular_matches_the_references(cx in -3i32..3, cy in -3i32..3, take in 3usize..80,
            extra in prop::collection::vec((-70i32..70, -70i32..70), 0..6)) {
        let mut pts = on_circles(cx, cy, take);
        pts.extend(extra.into_iter().map(pt));
        prop_assert_eq!(small(&pts), Ok(()));
    }

    #[test]
    fn collinear_matches_the_references(xs in prop::collection::vec(-50i32..50, 1..60),
            dir in (1i32..4, -3i32..4)) {
        let pts: Vec<Point> = xs.into_iter().map(|s| pt((s * dir.0, s * dir.1))).collect();
        prop_assert_eq!(small(&pts), Ok(()));
    }

    #[test]
    fn duplicate_heavy_matches_the_references(raw in prop::collection::vec((0i32..4, 0i32..4), 1..80),
            copies in 1usize..5) {
        let mut pts: Vec<Point> = raw.into_iter().map(pt).collect();
        let base = pts.clone();
        for _ in 0..copies {
            pts.extend(base.iter().rev().copied());
        }
        prop_assert_eq!(small(&pts), Ok(()));
    }
}

/// Large inputs: the parallel ranges (scans and sorts) run, on every family.
#[test]
fn large_inputs_match_the_references_on_1_2_8_threads() {
    let mut s = 0x2545_f491_4f6c_dd1du64;
    let mut r = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let uniform: Vec<Point> = (0..40_000).map(|_| Point::new(r(), r())).collect();
    // A 200 × 200 grid in a scrambled order.
    let mut grid: Vec<Point> = (0..40_000).map(|i| pt((i % 200, i / 200))).collect();
    for i in (1..grid.len()).rev() {
        let j = (r() * (i + 1) as f64) as usize;
        grid.swap(i, j.min(i));
    }
    // Circles round many centres, plus a collinear run and duplicates.
    let mut mixed: Vec<Point> = Vec::new();
    for c in 0..120 {
        mixed.extend(on_circles(200 * (c % 12), 200 * (c / 12), usize::MAX));
    }
    mixed.extend((0..8_000).map(|i| pt((3 * i - 12_000, -500))));
    let dups: Vec<Point> = mixed.iter().step_by(3).copied().collect();
    mixed.extend(dups);
    for pts in [uniform, grid, mixed] {
        assert_eq!(check(&pts, None), Ok(()), "{} points", pts.len());
    }
}
