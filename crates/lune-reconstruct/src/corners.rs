//! `curve-corners`: [`curve_closing`](crate::closing::curve_closing), then the defects that
//! sharp corners leave repaired by *reroutes* (alternating paths of length three between two
//! ends), then the ends closed again — the corner-aware rule of issue 20.
//!
//! # Why
//! At a sharp tip (20°–40°) or a reflex corner the conservative crust keeps a short *chord*
//! between the two sides (the thin triangle's circumcentre lies in the true edges' diametral
//! disks), and `curve`'s repairs leave the same pattern every time (measured on the tuning
//! half of the held-out star family): a chord `uv` that skips a true edge, and two ends `s`
//! and `t` next to it, one Delaunay edge away from `u` and from `v`. Tip `t` with its edge
//! `tu`, chord `uv` across the tip, end `s` one sample down the other side from `u`: the
//! truth is `s u t v`. Or a rung `uv` across a thin tip with the tip's path `s … t` cut off
//! beside it: the truth is `u s … t v`. In both, removing `uv` and adding `su` and `tv`
//! turns two ends into two vertices of degree 2 — the augmenting path of length three of a
//! degree-2 matching. `curve`'s own end matching cannot do it: it only adds edges.
//!
//! The idea of deciding from *pairs of ends and half-neighbours* is HNN-crust's
//! (Ohrhallinger, Mitchell, Wimmer, SGP 2016), as in `curve-closing`; the reroute itself was
//! derived from the tuning-half failures.
//!
//! # Rule (one pass, ends in increasing index order; later ends see earlier reroutes)
//! For an end `s` (degree 1, edge `s s'`) a *reroute* `(u, v, t)` is: a Delaunay neighbour
//! `u ≠ s'` of `s` of degree 2, an output neighbour `v ≠ s` of `u`, a Delaunay neighbour `t`
//! of `v` of degree 1, `t ∉ {s, u}`, `tv` not an edge (edge `t t'`), such that
//! 1. `|su| ≤ RATIO·|ss'|` and `|tv| ≤ RATIO·|tt'|` ([`REROUTE_RATIO`], exact);
//! 2. either (a) **both ends face their new edges**: `u` strictly beyond the perpendicular
//!    at `s` to `ss'` and `v` strictly beyond the perpendicular at `t` to `tt'` (exact
//!    [`angle_sign`]); or (b) **a corner**: `|su| < |st|` and `|tv| < |ts|` (each new edge is
//!    shorter than joining the two ends directly; exact [`compare_distance`]) and each new
//!    edge passes the half-neighbour test at one of its ends (at `u` and `v` against the edge
//!    they keep). (b) is what a tip of at most 90° needs (the tip sees its other leg at the
//!    tip angle), and its length condition refuses the fold that would close an open arc
//!    round its own end (the far vertex of the other end is farther than that end).
//!
//! Of `s`'s reroutes the one whose longer new edge is shortest is applied (exact
//! [`compare_lengths`], ties by `(u, v, t)`): `uv` is removed, `su` and `tv` added. Degrees
//! stay at most 2 (`s` and `t` go from 1 to 2, `u` keeps 2, `v` loses `u` and gains `t`).
//! New edges are Delaunay edges. After the pass, `curve-closing`'s end
//! closing runs again on the result (a rung removal can leave an end next to another).
//!
//! # Complexity
//! O(n) for the closing steps (see [`crate::closing`]); the pass examines each end's
//! Delaunay neighbours, their (≤ 2) output neighbours and those vertices' Delaunay
//! neighbours: O(Σ over ends of deg·deg), O(n) for bounded degrees.

use core::cmp::Ordering;

use lune_delaunay::{Triangulation, VertexId};
use lune_graphs::Graph;
use lune_predicates::{angle_sign, compare_distance, compare_lengths};

use crate::closing::{close_ends_on, CLOSE_RATIO};
use crate::curve::{curve_edges, longer_than_ratio};
use crate::Edge;

/// The length bound of rule 1 (a power of two: the comparison is exact).
pub const REROUTE_RATIO: f64 = 2.0;

/// `curve-corners` of the triangulation's points (see the module docs).
pub fn curve_corners(t: &Triangulation) -> Graph {
    let edges = corner_edges(t);
    Graph::on(t, edges.iter().map(|&(i, j)| (i as u32, j as u32)))
        .expect("curve-corners invariant: edges join distinct input vertices")
}

/// The edges of [`curve_corners`], `(i < j)`, sorted.
pub fn corner_edges(t: &Triangulation) -> Vec<Edge> {
    // `closing_edges`, with the RNG kept for the second closing.
    let rng = lune_graphs::rng(t).adjacency();
    let base = close_ends_on(t, &rng, &curve_edges(t), CLOSE_RATIO);
    let moved = reroute(t, &base, REROUTE_RATIO);
    if moved == base {
        return base;
    }
    close_ends_on(t, &rng, &moved, CLOSE_RATIO)
}

/// A reroute `(u, v, t)` for the end `s` (module docs, rules 1–2), checked on `adj`.
/// `dt(a, b)`: `ab` is a Delaunay edge.
pub(crate) fn admissible(
    pts: &[lune_predicates::Point],
    adj: &[Vec<usize>],
    s: usize,
    (u, v, t): (usize, usize, usize),
    ratio: f64,
) -> bool {
    let [s1] = adj[s][..] else { return false };
    let [t1] = adj[t][..] else { return false };
    if u == s1 || adj[u].len() != 2 || !adj[u].contains(&v) || v == s || t == s || t == u {
        return false;
    }
    if adj[v].contains(&t) || adj[s].contains(&u) {
        return false;
    }
    if longer_than_ratio(pts[s], pts[u], pts[s], pts[s1], ratio)
        || longer_than_ratio(pts[t], pts[v], pts[t], pts[t1], ratio)
    {
        return false;
    }
    // `y` strictly beyond the perpendicular at `x` to each edge of `x` but the one to `skip`.
    let half = |x: usize, y: usize, skip: usize| {
        adj[x]
            .iter()
            .filter(|&&q| q != skip && q != y)
            .all(|&q| angle_sign(pts[x], pts[q], pts[y]) == Ordering::Less)
    };
    let at_s = half(s, u, usize::MAX);
    let at_t = half(t, v, usize::MAX);
    if at_s && at_t {
        return true;
    }
    compare_distance(pts[s], pts[u], pts[t]) == Ordering::Less
        && compare_distance(pts[t], pts[v], pts[s]) == Ordering::Less
        && (at_s || half(u, s, v))
        && (at_t || half(v, t, u))
}

/// `a` before `b` for the end `s`: the longer new edge of `a` is shorter; ties by `(u, v, t)`.
fn better(
    pts: &[lune_predicates::Point],
    s: usize,
    a: (usize, usize, usize),
    b: (usize, usize, usize),
) -> bool {
    let longer = |(u, v, t): (usize, usize, usize)| {
        if compare_lengths(pts[s], pts[u], pts[t], pts[v]) == Ordering::Greater {
            (s, u)
        } else {
            (t, v)
        }
    };
    let (la, lb) = (longer(a), longer(b));
    compare_lengths(pts[la.0], pts[la.1], pts[lb.0], pts[lb.1]).then(a.cmp(&b)) == Ordering::Less
}

/// The reroute pass on `base` (maximum degree 2); sorted edges `(i < j)`.
pub(crate) fn reroute(t: &Triangulation, base: &[Edge], ratio: f64) -> Vec<Edge> {
    let pts = t.points();
    let n = pts.len();
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
    for &(a, b) in base {
        adj[a].push(b);
        adj[b].push(a);
    }
    let nb = |v: usize| t.neighbors(VertexId::from_index(v)).map(VertexId::index);
    for s in t.vertices().map(VertexId::index) {
        if adj[s].len() != 1 {
            continue;
        }
        let mut best: Option<(usize, usize, usize)> = None;
        for u in nb(s) {
            if adj[u].len() != 2 {
                continue;
            }
            for &v in &adj[u] {
                for w in nb(v) {
                    let c = (u, v, w);
                    if admissible(pts, &adj, s, c, ratio)
                        && best.is_none_or(|b| better(pts, s, c, b))
                    {
                        best = Some(c);
                    }
                }
            }
        }
        if let Some((u, v, w)) = best {
            adj[u].retain(|&x| x != v);
            adj[v].retain(|&x| x != u);
            adj[u].push(s);
            adj[s].push(u);
            adj[v].push(w);
            adj[w].push(v);
        }
    }
    let mut out: Vec<Edge> = (0..n)
        .flat_map(|a| {
            adj[a]
                .iter()
                .copied()
                .filter(move |&b| a < b)
                .map(move |b| (a, b))
        })
        .collect();
    out.sort_unstable();
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::closing::closing_edges;
    use lune_delaunay::{triangulate, Algorithm};
    use lune_predicates::Point;

    /// The pass by its definition: every quadruple `(s, u, v, t)` of vertices scanned, the
    /// Delaunay edges from the triangulation's edge list, ends in increasing index order.
    fn brute(t: &Triangulation, base: &[Edge], ratio: f64) -> Vec<Edge> {
        let pts = t.points();
        let n = pts.len();
        let dt: std::collections::HashSet<Edge> = t
            .edges()
            .into_iter()
            .map(|(a, b)| (a.index().min(b.index()), a.index().max(b.index())))
            .collect();
        let is_dt = |a: usize, b: usize| dt.contains(&(a.min(b), a.max(b)));
        let reps: Vec<usize> = t.vertices().map(VertexId::index).collect();
        let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
        for &(a, b) in base {
            adj[a].push(b);
            adj[b].push(a);
        }
        for &s in &reps {
            if adj[s].len() != 1 {
                continue;
            }
            let mut best: Option<(usize, usize, usize)> = None;
            for &u in &reps {
                for &v in &reps {
                    for &w in &reps {
                        let c = (u, v, w);
                        if is_dt(s, u)
                            && is_dt(v, w)
                            && admissible(pts, &adj, s, c, ratio)
                            && best.is_none_or(|b| better(pts, s, c, b))
                        {
                            best = Some(c);
                        }
                    }
                }
            }
            if let Some((u, v, w)) = best {
                adj[u].retain(|&x| x != v);
                adj[v].retain(|&x| x != u);
                adj[u].push(s);
                adj[s].push(u);
                adj[v].push(w);
                adj[w].push(v);
            }
        }
        let mut out: Vec<Edge> = (0..n)
            .flat_map(|a| {
                adj[a]
                    .iter()
                    .copied()
                    .filter(move |&b| a < b)
                    .map(move |b| (a, b))
            })
            .collect();
        out.sort_unstable();
        out
    }

    fn degrees(n: usize, e: &[Edge]) -> Vec<usize> {
        let mut d = vec![0; n];
        for &(a, b) in e {
            d[a] += 1;
            d[b] += 1;
        }
        d
    }

    #[test]
    fn reroute_equals_the_brute_force_definition() {
        use proptest::prelude::*;
        let changed = core::cell::Cell::new(0usize);
        let mut runner = proptest::test_runner::TestRunner::new(ProptestConfig::with_cases(200));
        // Grid points (ties, duplicates, collinear runs) and star-like polygons sampled
        // along their sides (sharp tips: where reroutes happen).
        let grid = proptest::collection::vec((-6i32..6, -6i32..6), 3..12).prop_map(|v| {
            v.iter()
                .map(|&(x, y)| Point::new(f64::from(x), f64::from(y)))
                .collect::<Vec<_>>()
        });
        let star = (3usize..6, 0.2f64..0.6, 2usize..5, 0.0f64..1.0).prop_map(|(k, r, m, ph)| {
            let half = core::f64::consts::PI / k as f64;
            let corner = |i: usize| {
                let a = ph + i as f64 * half;
                let rr = if i % 2 == 0 { 1.0 } else { r };
                Point::new(rr * a.cos(), rr * a.sin())
            };
            (0..2 * k)
                .flat_map(|i| {
                    let (a, b) = (corner(i), corner((i + 1) % (2 * k)));
                    (0..m).map(move |j| {
                        let f = j as f64 / m as f64;
                        Point::new(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y))
                    })
                })
                .collect::<Vec<_>>()
        });
        let strategy = (prop_oneof![grid, star], 0u64..1000);
        runner
            .run(&strategy, |(pts, cut)| {
                let Ok(t) = triangulate(&pts, Algorithm::default()) else {
                    return Ok(());
                };
                // curve's edges, and with every k-th removed (more ends).
                let k = (cut as usize % 4) + 2;
                let full = curve_edges(&t);
                for base in [
                    full.clone(),
                    full.iter()
                        .enumerate()
                        .filter(|(i, _)| i % k != 0)
                        .map(|(_, &e)| e)
                        .collect(),
                ] {
                    let fast = reroute(&t, &base, REROUTE_RATIO);
                    if fast != base {
                        changed.set(changed.get() + 1);
                    }
                    prop_assert!(degrees(pts.len(), &fast).iter().all(|&d| d <= 2));
                    prop_assert_eq!(fast, brute(&t, &base, REROUTE_RATIO));
                }
                Ok(())
            })
            .unwrap();
        assert!(changed.get() > 10, "reroutes in {} cases", changed.get());
    }

    /// `corner_edges` (one RNG for both closings) is the composition of its steps, each
    /// computing its own RNG.
    #[test]
    fn corner_edges_is_the_composition_of_its_steps() {
        let k = 5;
        let half = core::f64::consts::PI / k as f64;
        let pts: Vec<Point> = (0..2 * k)
            .flat_map(|i| {
                let c = |i: usize| {
                    let a = 0.3 + i as f64 * half;
                    let r = if i % 2 == 0 { 1.0 } else { 0.3 };
                    Point::new(r * a.cos(), r * a.sin())
                };
                let (a, b) = (c(i), c((i + 1) % (2 * k)));
                (0..4).map(move |j| {
                    let f = f64::from(j) / 4.0 + 0.01 * f64::from((i * 7 + j as usize) as u32 % 3);
                    Point::new(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y))
                })
            })
            .collect();
        let t = triangulate(&pts, Algorithm::default()).unwrap();
        let base = closing_edges(&t, CLOSE_RATIO);
        let moved = reroute(&t, &base, REROUTE_RATIO);
        let want = if moved == base {
            base
        } else {
            crate::closing::close_ends(&t, &moved, CLOSE_RATIO)
        };
        assert_eq!(corner_edges(&t), want);
    }

    /// A tip `t` whose edge `tu` is kept, the chord `uv` across the tip, and the end `s` one
    /// sample down from `u`: rerouted to `s u t v`.
    #[test]
    fn a_chord_across_a_tip_is_rerouted() {
        // Tip 0 at the origin, side A along +x (1, 2, 3), side B at 40° (4, 5, 6).
        let a = 40f64.to_radians();
        let mut pts = vec![Point::new(0.0, 0.0)];
        pts.extend((1..=3).map(|i| Point::new(f64::from(i), 0.0)));
        pts.extend((1..=3).map(|i| Point::new(f64::from(i) * a.cos(), f64::from(i) * a.sin())));
        let t = triangulate(&pts, Algorithm::default()).unwrap();
        // Output: 0-1 (tip edge kept), 1-4 (the chord), 4-5, 5-6, 2-3 (end 2).
        let base = vec![(0, 1), (1, 4), (2, 3), (4, 5), (5, 6)];
        let got = reroute(&t, &base, REROUTE_RATIO);
        assert_eq!(got, vec![(0, 1), (0, 4), (1, 2), (2, 3), (4, 5), (5, 6)]);
        assert_eq!(got, brute(&t, &base, REROUTE_RATIO));
    }

    /// An open arc of 300° with a gap of two spacings stays open (no fold round an end).
    #[test]
    fn an_open_arc_is_not_folded() {
        let pts: Vec<Point> = (0..=25)
            .map(|i| {
                let a = f64::from(i) * 300f64.to_radians() / 25.0;
                Point::new(a.cos(), a.sin())
            })
            .collect();
        let t = triangulate(&pts, Algorithm::default()).unwrap();
        let path: Vec<Edge> = (0..25).map(|i| (i, i + 1)).collect();
        assert_eq!(reroute(&t, &path, REROUTE_RATIO), path);
    }
}
