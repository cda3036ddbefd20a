//! The last step of [`crate::curve::curve`]: a sample left isolated is put
//! back into the edge it sees across a Delaunay triangle.
//!
//! # Why
//! At a sharp tip `t` (a star's 36° point) with neighbours `u`, `v` on the
//! two sides, the circumcentre of the thin triangle `tuv` lies in the
//! diametral disks of `tu` and `tv`, so the conservative crust drops both
//! true edges and keeps the short cut `uv`: `t` ends isolated, `u` and `v`
//! keep degree 2, and the end matching has no end to work with. On a clean
//! sample every sample is a curve point, so an isolated one is a known
//! error, and the cheapest local repair that keeps every degree at most 2 is
//! to route the curve through it: replace `uv` by `tu` and `tv`.
//!
//! When the cut `uv` was itself removed (the long-edge cut, or the degree
//! cap elsewhere), `u` and `v` are two ends next to `t`, and the repair is a
//! bridge `u t v`.
//!
//! # Rule
//! For each isolated vertex `t` (degree 0 in the output, a representative),
//! in increasing index order, two kinds of candidates `(u, v)`:
//! - an *insertion*: a Delaunay triangle `tuv` round `t` whose edge `uv` is
//!   in the output; `uv` is replaced by `tu` and `tv` (`u`, `v` keep their
//!   degrees);
//! - a *bridge*: two Delaunay neighbours `u`, `v` of `t` of degree 1 not
//!   joined to each other; `tu` and `tv` are added.
//!
//! Of each kind the candidate whose farther corner is nearest to `t` (the
//! shortest longer new edge; exact [`compare_lengths`]; ties: the smaller
//! `(u, v)`); a bridge is taken only if its farther corner is strictly
//! nearer than the insertion's. `t` gets degree 2 and no degree exceeds 2. A
//! vertex with no candidate stays isolated. Changes made earlier in the order
//! are seen by later ones (deterministic).
//!
//! # Cost
//! O(n + Σ deg(t)²) over the isolated vertices (the pairs of ends), with a
//! binary search in the sorted edge list per candidate; an insertion into
//! the sorted list is O(E), and isolated vertices are rare.

use core::cmp::Ordering;

use lune_delaunay::{Triangulation, VertexId};
use lune_predicates::compare_lengths;

use crate::Edge;

/// No neighbour in a slot of [`insert_isolated`]'s adjacency.
const NONE: usize = usize::MAX;

/// `edges` (sorted, `i < j`, maximum degree 2) with every isolated vertex
/// repaired as the module docs say; sorted, `i < j`.
pub(crate) fn insert_isolated(t: &Triangulation, edges: Vec<Edge>) -> Vec<Edge> {
    let pts = t.points();
    // Degree at most 2: two neighbour slots per vertex.
    let mut nb = vec![[NONE; 2]; pts.len()];
    let push = |nb: &mut [[usize; 2]], a: usize, b: usize| {
        let s = &mut nb[a];
        if s[0] == NONE {
            s[0] = b;
        } else {
            debug_assert!(s[1] == NONE, "degree at most 2");
            s[1] = b;
        }
    };
    for &(a, b) in &edges {
        push(&mut nb, a, b);
        push(&mut nb, b, a);
    }
    let degree = |nb: &[[usize; 2]], v: usize| nb[v].iter().filter(|&&x| x != NONE).count();
    let joined = |nb: &[[usize; 2]], a: usize, b: usize| nb[a].contains(&b);
    let isolated: Vec<usize> = t
        .vertices()
        .map(VertexId::index)
        .filter(|&v| degree(&nb, v) == 0)
        .collect();
    if isolated.is_empty() {
        return edges;
    }
    let key = |a: usize, b: usize| (a.min(b), a.max(b));
    // The corner of `(a, b)` farther from `v` (ties: `b`).
    let far = |v: usize, (a, b): Edge| match compare_lengths(pts[v], pts[a], pts[v], pts[b]) {
        Ordering::Greater => a,
        _ => b,
    };
    // `e` before `f`: its farther corner is nearer to `v`; ties by the pair.
    let before = |v: usize, e: Edge, f: Edge| {
        let (x, y) = (far(v, e), far(v, f));
        compare_lengths(pts[v], pts[x], pts[v], pts[y]).then_with(|| e.cmp(&f)) == Ordering::Less
    };
    for v in isolated {
        let vid = VertexId::from_index(v);
        let mut insert: Option<Edge> = None;
        for (a, b) in t.triangles_around(vid) {
            let e = key(a.index(), b.index());
            if joined(&nb, e.0, e.1) && insert.is_none_or(|f| before(v, e, f)) {
                insert = Some(e);
            }
        }
        let ends: Vec<usize> = t
            .neighbors(vid)
            .map(VertexId::index)
            .filter(|&u| degree(&nb, u) == 1)
            .collect();
        let mut bridge: Option<Edge> = None;
        for (i, &a) in ends.iter().enumerate() {
            for &b in &ends[i + 1..] {
                let e = key(a, b);
                if !joined(&nb, a, b) && bridge.is_none_or(|f| before(v, e, f)) {
                    bridge = Some(e);
                }
            }
        }
        // A bridge only if its farther corner is strictly nearer.
        let strictly_nearer = |e: Edge, f: Edge| {
            compare_lengths(pts[v], pts[far(v, e)], pts[v], pts[far(v, f)]) == Ordering::Less
        };
        let (a, b) = match (bridge, insert) {
            (Some(e), f) if f.is_none_or(|f| strictly_nearer(e, f)) => e,
            (_, Some((a, b))) => {
                // Drop a–b; `a` and `b` get `v` in its slot.
                for (x, y) in [(a, b), (b, a)] {
                    if let Some(s) = nb[x].iter_mut().find(|s| **s == y) {
                        *s = v;
                    }
                }
                nb[v] = [a, b];
                continue;
            }
            _ => continue,
        };
        push(&mut nb, a, v);
        push(&mut nb, b, v);
        nb[v] = [a, b];
    }
    let mut out: Vec<Edge> = (0..pts.len())
        .flat_map(|a| {
            nb[a]
                .into_iter()
                .filter(move |&b| b != NONE && a < b)
                .map(move |b| (a, b))
        })
        .collect();
    out.sort_unstable();
    out
}

#[cfg(test)]
mod tests {
    use super::insert_isolated;
    use lune_delaunay::{triangulate, Algorithm, Point};

    /// A thin tip t = 0 at (0, 3) over u = 1, v = 2; u and v continue to
    /// w = 3 and x = 4.
    fn tip() -> lune_delaunay::Triangulation {
        let pts = [
            Point::new(0.0, 3.0),
            Point::new(-0.4, 0.0),
            Point::new(0.4, 0.0),
            Point::new(-1.5, -0.5),
            Point::new(1.5, -0.5),
        ];
        triangulate(&pts, Algorithm::DivideAndConquer).unwrap()
    }

    #[test]
    fn an_isolated_tip_is_routed_through() {
        // The cut u–v is an output edge: t is inserted into it.
        let got = insert_isolated(&tip(), vec![(1, 2), (1, 3), (2, 4)]);
        assert_eq!(got, vec![(0, 1), (0, 2), (1, 3), (2, 4)]);
    }

    #[test]
    fn an_isolated_tip_between_two_ends_bridges_them() {
        // The cut u–v is missing: u and v are ends, t bridges them.
        let got = insert_isolated(&tip(), vec![(1, 3), (2, 4)]);
        assert_eq!(got, vec![(0, 1), (0, 2), (1, 3), (2, 4)]);
    }

    #[test]
    fn nothing_changes_without_isolated_vertices_or_facing_edges() {
        // Two far triangles 0 1 2 and 3 4 5 (0, 1, 3, 4 on the x-axis).
        let pts = [
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(0.5, 1.0),
            Point::new(10.0, 0.0),
            Point::new(11.0, 0.0),
            Point::new(10.5, 1.0),
        ];
        let t = triangulate(&pts, Algorithm::DivideAndConquer).unwrap();
        // No isolated vertex: unchanged.
        let all = vec![(0, 1), (0, 2), (1, 3), (2, 5), (3, 4), (4, 5)];
        assert_eq!(insert_isolated(&t, all.clone()), all);
        // 0, 1, 2 face no output edge and stay isolated; 5 faces 3–4 only.
        assert_eq!(insert_isolated(&t, vec![(3, 4)]), vec![(3, 5), (4, 5)]);
        assert_eq!(insert_isolated(&t, Vec::new()), Vec::new());
    }

    #[test]
    fn the_nearest_facing_edge_wins_and_degrees_stay_at_most_two() {
        // t = 0 inside a quadrilateral 1..4 whose four sides are output
        // edges: the triangles round t face all four sides; the bottom side
        // 1–2 has the nearest far corner (√2 against 1.84 for the top) and
        // is replaced.
        let pts = [
            Point::new(0.0, 0.0),
            Point::new(-1.0, -1.0),
            Point::new(1.0, -1.0),
            Point::new(1.2, 1.4),
            Point::new(-1.2, 1.4),
        ];
        let t = triangulate(&pts, Algorithm::DivideAndConquer).unwrap();
        let square = vec![(1, 2), (1, 4), (2, 3), (3, 4)];
        let got = insert_isolated(&t, square);
        assert_eq!(got, vec![(0, 1), (0, 2), (1, 4), (2, 3), (3, 4)]);
        let mut degree = [0; 5];
        for &(a, b) in &got {
            degree[a] += 1;
            degree[b] += 1;
        }
        assert!(degree.iter().all(|&d| d == 2));
    }
}
