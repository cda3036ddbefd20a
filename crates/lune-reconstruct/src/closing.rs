//! `curve-closing`: [`curve`](crate::curve::curve), then ends closed by mutual
//! half-neighbour RNG edges — the noise-aware variant of issue 20.
//!
//! # Why
//! Under noise, `curve`'s base (the conservative crust) drops a true edge where a noisy
//! sample puts a Voronoi vertex in the edge's diametral disk, and `curve`'s end matching
//! refuses to rejoin the two ends because the gap is longer than the edges beside it
//! (`MATCH_RATIO = 1`, which is what keeps an open curve's two facing ends apart). The
//! dropped edge is still an RNG edge (Theorem 3.1; under the sweep's noise the RNG holds the
//! truth in 42–47 of 50 instances), and the two ends face each other: each lies beyond the
//! perpendicular at the other to its edge — the mutual half-neighbour relation that
//! HNN-crust (Ohrhallinger, Mitchell, Wimmer, SGP 2016) builds its edges from.
//!
//! # Rule
//! Start from `curve`'s edges (maximum degree 2). An **end** is a vertex of degree ≤ 1. Each
//! end `p` proposes its nearest (exact [`compare_distance`](lune_predicates::compare_distance), ties by index) RNG neighbour
//! `r` such that
//! 1. `r` is an end and `pr` is not an edge yet; `p` or `r` has degree 1 (two isolated
//!    points are never joined);
//! 2. **mutual half-neighbours**: `r` lies strictly beyond the perpendicular at `p` to `p`'s
//!    edge, and `p` strictly beyond the perpendicular at `r` to `r`'s edge (exact
//!    [`angle_sign`]; vacuous for a vertex without an edge);
//! 3. `pr` is at most [`CLOSE_RATIO`] times the longest edge at `p` or `r` (the long-edge
//!    cut's ratio of `curve`: an edge `curve` would cut is not put back; exact, a power of
//!    two).
//!
//! Mutual proposals are joined; rounds repeat until one joins nothing. Degrees stay ≤ 2
//! (both ends had degree ≤ 1, and an end is in one join per round). The output is a
//! subgraph of the Delaunay graph (`curve`'s edges and RNG edges), so it is planar.
//!
//! # What it trades
//! It prefers closing: an open curve whose end gap is an RNG edge within the ratio (an arc
//! of a large opening at a coarse eps) is closed. That is why it is a row of its own and
//! `curve` keeps its `MATCH_RATIO = 1` for clean samples.
//!
//! # Complexity
//! After `curve` and the RNG (O(n) after the triangulation): the first round examines every
//! end at the cost of its RNG degree; a later round only the ends at or next to a vertex
//! joined in the round before. There are fewer than n joins, so all rounds together cost
//! O(Σ over joins of the RNG degrees around the two joined vertices), O(n) for bounded
//! degrees.

use core::cmp::Ordering;

use lune_delaunay::Triangulation;
use lune_graphs::Graph;
use lune_predicates::{angle_sign, compare_lengths};

use crate::curve::{by_distance, curve_edges, longer_than_ratio};
use crate::Edge;

/// The length bound of rule 3 (a power of two: the comparison is exact).
pub const CLOSE_RATIO: f64 = 2.0;

/// `curve-closing` of the triangulation's points (see the module docs).
pub fn curve_closing(t: &Triangulation) -> Graph {
    let edges = closing_edges(t, CLOSE_RATIO);
    Graph::on(t, edges.iter().map(|&(i, j)| (i as u32, j as u32)))
        .expect("curve-closing invariant: edges join distinct input vertices")
}

/// The edges of [`curve_closing`] with the length bound `ratio` (a power of two), `(i < j)`,
/// sorted.
pub fn closing_edges(t: &Triangulation, ratio: f64) -> Vec<Edge> {
    let base = curve_edges(t);
    close_ends(t, &base, ratio)
}

/// The longest edge at `v` (by exact length comparison, ties by index), other than to `skip`.
fn longest(
    pts: &[lune_predicates::Point],
    adj: &[Vec<usize>],
    v: usize,
    skip: usize,
) -> Option<usize> {
    adj[v]
        .iter()
        .copied()
        .filter(|&x| x != skip)
        .max_by(|&x, &y| by_distance(pts, v, x, y))
}

/// Rules 1–3 on `base` (maximum degree 2), in rounds.
pub(crate) fn close_ends(t: &Triangulation, base: &[Edge], ratio: f64) -> Vec<Edge> {
    close_ends_on(t, &lune_graphs::rng(t).adjacency(), base, ratio)
}

/// [`close_ends`] with the triangulation's RNG given (`rng`, its adjacency), so that a caller
/// closing twice computes it once.
pub(crate) fn close_ends_on(
    t: &Triangulation,
    rng: &lune_graphs::Adjacency,
    base: &[Edge],
    ratio: f64,
) -> Vec<Edge> {
    let pts = t.points();
    let n = pts.len();
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
    for &(a, b) in base {
        adj[a].push(b);
        adj[b].push(a);
    }
    // `r` strictly beyond the perpendicular at `p` to `p`'s edge (vacuous without one).
    let half = |adj: &[Vec<usize>], p: usize, r: usize| {
        adj[p]
            .first()
            .is_none_or(|&q| angle_sign(pts[p], pts[q], pts[r]) == Ordering::Less)
    };
    let short_enough = |adj: &[Vec<usize>], p: usize, r: usize| {
        let at_p = longest(pts, adj, p, r).map(|o| (p, o));
        let at_r = longest(pts, adj, r, p).map(|o| (r, o));
        let reference = match (at_p, at_r) {
            (Some((a, b)), Some((c, d))) => {
                if compare_lengths(pts[a], pts[b], pts[c], pts[d]) == Ordering::Greater {
                    (a, b)
                } else {
                    (c, d)
                }
            }
            (Some(x), None) | (None, Some(x)) => x,
            (None, None) => return false,
        };
        !longer_than_ratio(pts[p], pts[r], pts[reference.0], pts[reference.1], ratio)
    };
    let propose = |adj: &[Vec<usize>], p: usize| -> Option<usize> {
        rng.neighbors(p)
            .iter()
            .map(|&r| r as usize)
            .filter(|&r| adj[r].len() <= 1 && !adj[p].contains(&r))
            .filter(|&r| adj[p].len() == 1 || adj[r].len() == 1)
            .filter(|&r| half(adj, p, r) && half(adj, r, p))
            .filter(|&r| short_enough(adj, p, r))
            .min_by(|&x, &y| by_distance(pts, p, x, y))
    };
    // Rounds until one joins nothing. A proposal of `p` depends only on the edges of `p` and
    // of its RNG neighbours, so a round re-examines only the ends at or next to (in the RNG) a
    // vertex joined in the round before; the others would propose as they did. A mutual pair
    // of two unchanged proposals was mutual the round before and joined then, so the joins of
    // a round are among the re-examined ends. Same result as re-examining every end each round
    // (the brute-force test checks the definition).
    const NONE: usize = usize::MAX;
    let mut prop = vec![NONE; n];
    let mut seen = vec![0usize; n];
    let mut dirty: Vec<usize> = (0..n)
        .filter(|&v| adj[v].len() <= 1 && rng.degree(v) > 0)
        .collect();
    // Each round joins at least one pair (two ends fewer) or stops: at most n rounds.
    for round in 1..=n {
        for &p in &dirty {
            prop[p] = propose(&adj, p).unwrap_or(NONE);
        }
        let mut joins: Vec<Edge> = dirty
            .iter()
            .copied()
            .filter(|&p| prop[p] != NONE && prop[prop[p]] == p)
            .map(|p| (p.min(prop[p]), p.max(prop[p])))
            .collect();
        joins.sort_unstable();
        joins.dedup();
        if joins.is_empty() {
            break;
        }
        for &(p, r) in &joins {
            adj[p].push(r);
            adj[r].push(p);
        }
        dirty.clear();
        for &(p, r) in &joins {
            for v in [p, r] {
                if adj[v].len() > 1 {
                    prop[v] = NONE;
                }
                for w in core::iter::once(v).chain(rng.neighbors(v).iter().map(|&w| w as usize)) {
                    if adj[w].len() <= 1 && seen[w] != round {
                        seen[w] = round;
                        dirty.push(w);
                    }
                }
            }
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

/// The length bound of the junction rule (a power of two: the comparison is exact).
pub const JUNCTION_RATIO: f64 = 2.0;

/// `curve-junctions`: [`curve_closing`], then every remaining end attached to the curve it
/// points at (see [`junction_edges`]); the output may have vertices of degree 3 or 4
/// (T-junctions), never crossing edges.
pub fn curve_junctions(t: &Triangulation) -> Graph {
    let base = closing_edges(t, CLOSE_RATIO);
    let edges = junction_edges(t, &base, JUNCTION_RATIO);
    Graph::on(t, edges.iter().map(|&(i, j)| (i as u32, j as u32)))
        .expect("curve-junctions invariant: edges join distinct input vertices")
}

/// The junction rule, one pass over `base` (maximum degree 2): each end `p` with one edge
/// `pq` is joined to its nearest (exact [`compare_distance`], ties by index) RNG neighbour
/// `j` of degree 2 that lies strictly beyond the perpendicular at `p` to `pq` (exact
/// [`angle_sign`]) with `|pj|` at most `ratio` times `|pq|` (exact). Every decision is taken
/// on `base`, so the pass does not depend on an order. The new edges are RNG edges, so the
/// output is still a planar subgraph of the Delaunay graph. O(Σ RNG degrees of the ends).
///
/// [`compare_distance`]: lune_predicates::compare_distance
pub fn junction_edges(t: &Triangulation, base: &[Edge], ratio: f64) -> Vec<Edge> {
    let pts = t.points();
    let n = pts.len();
    let rng = lune_graphs::rng(t).adjacency();
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
    for &(a, b) in base {
        adj[a].push(b);
        adj[b].push(a);
    }
    let mut out: Vec<Edge> = base.to_vec();
    for p in 0..n {
        let [q] = adj[p][..] else { continue };
        let best = rng
            .neighbors(p)
            .iter()
            .map(|&j| j as usize)
            .filter(|&j| adj[j].len() == 2 && j != q)
            .filter(|&j| angle_sign(pts[p], pts[q], pts[j]) == Ordering::Less)
            .filter(|&j| !longer_than_ratio(pts[p], pts[j], pts[p], pts[q], ratio))
            .min_by(|&x, &y| by_distance(pts, p, x, y));
        if let Some(j) = best {
            out.push((p.min(j), p.max(j)));
        }
    }
    out.sort_unstable();
    out.dedup();
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use lune_delaunay::{triangulate, Algorithm};
    use lune_predicates::Point;

    fn circle(n: usize) -> Vec<Point> {
        (0..n)
            .map(|i| {
                let a = i as f64 * core::f64::consts::TAU / n as f64;
                Point::new(a.cos(), a.sin())
            })
            .collect()
    }

    /// The brute-force definition: ends by degree, RNG by the empty-lune test over all points
    /// (exact `compare_distance` against both ends), all rules checked by direct scans, rounds
    /// until nothing joins.
    fn brute(pts: &[Point], base: &[Edge], ratio: f64) -> Vec<Edge> {
        use lune_predicates::compare_distance;
        let n = pts.len();
        let is_rng = |p: usize, r: usize| {
            (0..n).all(|s| {
                s == p
                    || s == r
                    || (pts[s] == pts[p] || pts[s] == pts[r])
                    || !(compare_distance(pts[p], pts[s], pts[r]) == Ordering::Less
                        && compare_distance(pts[r], pts[s], pts[p]) == Ordering::Less)
            })
        };
        let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
        for &(a, b) in base {
            adj[a].push(b);
            adj[b].push(a);
        }
        loop {
            let half = |adj: &Vec<Vec<usize>>, p: usize, r: usize| {
                adj[p]
                    .first()
                    .is_none_or(|&q| angle_sign(pts[p], pts[q], pts[r]) == Ordering::Less)
            };
            // Rule 3: pr within `ratio` of the longest other edge at p or r (none: refused).
            let ok = |adj: &Vec<Vec<usize>>, p: usize, r: usize| {
                let refs: Vec<(usize, usize)> = adj[p]
                    .iter()
                    .filter(|&&x| x != r)
                    .map(|&x| (p, x))
                    .chain(adj[r].iter().filter(|&&x| x != p).map(|&x| (r, x)))
                    .collect();
                let longest = refs.iter().copied().find(|&(a, b)| {
                    refs.iter().all(|&(c, d)| {
                        compare_lengths(pts[a], pts[b], pts[c], pts[d]) != Ordering::Less
                    })
                });
                longest
                    .is_some_and(|(a, b)| !longer_than_ratio(pts[p], pts[r], pts[a], pts[b], ratio))
            };
            // Later copies of a point are no vertices of the triangulation.
            let first = |v: usize| (0..v).all(|u| pts[u] != pts[v]);
            let cand = |adj: &Vec<Vec<usize>>, p: usize| -> Option<usize> {
                (0..n)
                    .filter(|&r| first(p) && first(r) && pts[r] != pts[p])
                    .filter(|&r| adj[p].len() <= 1 && adj[r].len() <= 1 && !adj[p].contains(&r))
                    .filter(|&r| adj[p].len() == 1 || adj[r].len() == 1)
                    .filter(|&r| is_rng(p, r))
                    .filter(|&r| half(adj, p, r) && half(adj, r, p) && ok(adj, p, r))
                    .min_by(|&x, &y| by_distance(pts, p, x, y))
            };
            let props: Vec<Option<usize>> = (0..n).map(|p| cand(&adj, p)).collect();
            let joins: Vec<Edge> = (0..n)
                .filter_map(|p| {
                    props[p]
                        .filter(|&r| p < r && props[r] == Some(p))
                        .map(|r| (p, r))
                })
                .collect();
            if joins.is_empty() {
                break;
            }
            for (p, r) in joins {
                adj[p].push(r);
                adj[r].push(p);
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

    #[test]
    fn a_loop_opened_at_one_long_edge_is_closed_within_the_ratio() {
        // A circle of 24 samples with one gap twice as long as the other edges, given as
        // an open path (what `curve` leaves when the conservative crust dropped the gap's
        // edge under noise): the two ends are mutual half-neighbours, the gap an RNG edge.
        let mut pts = circle(25);
        pts.remove(0);
        let t = triangulate(&pts, Algorithm::default()).unwrap();
        let path: Vec<Edge> = (0..23).map(|i| (i, i + 1)).collect();
        let closed = close_ends(&t, &path, 4.0);
        assert_eq!(closed.len(), 24);
        assert!(closed.contains(&(0, 23)));
        // Twice the edges beside it: kept open with ratio 1.
        assert_eq!(close_ends(&t, &path, 1.0), path);
        assert_eq!(closed, brute(&pts, &path, 4.0));
    }

    #[test]
    fn an_arc_of_small_opening_stays_open() {
        let pts: Vec<Point> = (0..=12)
            .map(|i| {
                let a = i as f64 * 0.1;
                Point::new(a.cos(), a.sin())
            })
            .collect();
        let t = triangulate(&pts, Algorithm::default()).unwrap();
        assert_eq!(curve_closing(&t).len(), 12);
    }

    #[test]
    fn rounds_equal_the_brute_force_definition() {
        use proptest::prelude::*;
        let changed = core::cell::Cell::new(0usize);
        let mut runner = proptest::test_runner::TestRunner::new(ProptestConfig::with_cases(256));
        // Grid points (ties, duplicates, collinear runs), and noisy circles (many ends and
        // several rounds once edges are removed).
        let grid = proptest::collection::vec((-8i32..8, -8i32..8), 3..14).prop_map(|v| {
            v.iter()
                .map(|&(x, y)| Point::new(f64::from(x), f64::from(y)))
                .collect::<Vec<_>>()
        });
        let noisy = (8usize..30, proptest::collection::vec(-0.2f64..0.2, 30)).prop_map(|(n, r)| {
            (0..n)
                .map(|i| {
                    let a = i as f64 * core::f64::consts::TAU / n as f64;
                    Point::new((1.0 + r[i]) * a.cos(), (1.0 + r[i]) * a.sin())
                })
                .collect::<Vec<_>>()
        });
        let strategy = (
            prop_oneof![grid, noisy],
            0u64..1000,
            prop_oneof![Just(1.0), Just(2.0), Just(4.0)],
        );
        runner
            .run(&strategy, |(pts, cut, ratio)| {
                let Ok(t) = triangulate(&pts, Algorithm::default()) else {
                    return Ok(());
                };
                // A base of maximum degree 2: curve's edges with every k-th removed.
                let k = (cut as usize % 3) + 2;
                let base: Vec<Edge> = curve_edges(&t)
                    .into_iter()
                    .enumerate()
                    .filter(|(i, _)| i % k != 0)
                    .map(|(_, e)| e)
                    .collect();
                let fast = close_ends(&t, &base, ratio);
                if fast != base {
                    changed.set(changed.get() + 1);
                }
                prop_assert_eq!(fast, brute(&pts, &base, ratio));
                Ok(())
            })
            .unwrap();
        assert!(
            changed.get() > 50,
            "joins happen in {} cases",
            changed.get()
        );
    }

    /// The junction rule by its definition: RNG by the empty lune over all points, every
    /// condition by a direct scan.
    fn brute_junctions(pts: &[Point], base: &[Edge], ratio: f64) -> Vec<Edge> {
        use lune_predicates::compare_distance;
        let n = pts.len();
        let first = |v: usize| (0..v).all(|u| pts[u] != pts[v]);
        let is_rng = |p: usize, r: usize| {
            (0..n).all(|s| {
                pts[s] == pts[p]
                    || pts[s] == pts[r]
                    || !(compare_distance(pts[p], pts[s], pts[r]) == Ordering::Less
                        && compare_distance(pts[r], pts[s], pts[p]) == Ordering::Less)
            })
        };
        let deg = |v: usize| base.iter().filter(|&&(a, b)| a == v || b == v).count();
        let mut out = base.to_vec();
        for p in (0..n).filter(|&p| first(p) && deg(p) == 1) {
            let q = base
                .iter()
                .find_map(|&(a, b)| {
                    if a == p {
                        Some(b)
                    } else if b == p {
                        Some(a)
                    } else {
                        None
                    }
                })
                .unwrap();
            let best = (0..n)
                .filter(|&j| first(j) && pts[j] != pts[p] && j != q && deg(j) == 2 && is_rng(p, j))
                .filter(|&j| angle_sign(pts[p], pts[q], pts[j]) == Ordering::Less)
                .filter(|&j| !longer_than_ratio(pts[p], pts[j], pts[p], pts[q], ratio))
                .min_by(|&x, &y| by_distance(pts, p, x, y));
            if let Some(j) = best {
                out.push((p.min(j), p.max(j)));
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    #[test]
    fn junctions_equal_the_brute_force_definition() {
        use proptest::prelude::*;
        let changed = core::cell::Cell::new(0usize);
        let mut runner = proptest::test_runner::TestRunner::new(ProptestConfig::with_cases(256));
        let strategy = (
            proptest::collection::vec((-8i32..8, -8i32..8), 3..16),
            prop_oneof![Just(1.0), Just(2.0), Just(4.0)],
        );
        runner
            .run(&strategy, |(raw, ratio)| {
                let pts: Vec<Point> = raw
                    .iter()
                    .map(|&(x, y)| Point::new(f64::from(x), f64::from(y)))
                    .collect();
                let Ok(t) = triangulate(&pts, Algorithm::default()) else {
                    return Ok(());
                };
                let base = curve_edges(&t);
                let fast = junction_edges(&t, &base, ratio);
                if fast != base {
                    changed.set(changed.get() + 1);
                }
                prop_assert_eq!(fast, brute_junctions(&pts, &base, ratio));
                Ok(())
            })
            .unwrap();
        assert!(
            changed.get() > 10,
            "junctions added in {} cases",
            changed.get()
        );
    }

    #[test]
    fn a_t_junction_gets_its_degree_3_vertex() {
        // A bar of 9 samples on y = 0 and a stem of 4 samples above its middle sample.
        let mut pts: Vec<Point> = (0..9)
            .map(|i| Point::new(f64::from(i) * 0.25, 0.0))
            .collect();
        pts.extend((1..=4).map(|i| Point::new(1.0, f64::from(i) * 0.25)));
        let t = triangulate(&pts, Algorithm::default()).unwrap();
        let g = curve_junctions(&t);
        assert_eq!(g.max_degree(), 3, "{:?}", g.edges());
        assert_eq!(g.len(), 12);
        assert!(g.contains(4, 9), "{:?}", g.edges());
    }
}
