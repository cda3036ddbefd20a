//! The fast path: one sequential scan over the quad-edge's edges, reading
//! the two apexes through `lnext`, with points fetched by input index.
//!
//! The divide and conquer allocates quads in spatially coherent order, so a
//! scan in quad order touches points and rings that are near each other:
//! each point is fetched from memory about once. This is what Gabriel, NNG
//! and Urquhart use; RNG, EMST and [`crate::proximity_graphs`] use the
//! chunked variant ([`super::chunked`]); the rest use the CSR
//! [`Rings`](super::rings::Rings).

use crate::Graph;
use lune_delaunay::{Point, Triangulation};

pub(crate) struct Scan<'t> {
    pub(crate) t: &'t Triangulation,
    pub(crate) pts: &'t [Point],
}

impl<'t> Scan<'t> {
    pub(crate) fn new(t: &'t Triangulation) -> Self {
        Scan { t, pts: t.points() }
    }

    #[inline]
    pub(crate) fn pt(&self, v: u32) -> Point {
        self.pts[v as usize]
    }

    pub(crate) fn n(&self) -> usize {
        self.pts.len()
    }

    /// Every undirected edge among the quads `quads` once, in quad order
    /// (consecutive ranges chained give the whole pass): `(a, b, [left
    /// apex, right apex])`, where the left apex is the third corner of the
    /// triangle left of `a → b` (`None` for the outer face).
    #[inline]
    pub(crate) fn for_each_edge_in(
        &self,
        quads: core::ops::Range<usize>,
        mut f: impl FnMut(u32, u32, [Option<u32>; 2]),
    ) {
        let t = self.t;
        for e in t.edge_refs_in(quads) {
            let (a, b) = (t.org(e).index() as u32, t.dest(e).index() as u32);
            let left = t.left_face(e).map(|_| t.dest(t.lnext(e)).index() as u32);
            let s = t.sym(e);
            let right = t.left_face(s).map(|_| t.dest(t.lnext(s)).index() as u32);
            f(a, b, [left, right]);
        }
    }

    /// The edges `(a, b)` (scan orientation) for which `keep(a, b, apexes)`
    /// holds, per consecutive range of quads ([`super::par::over_quads`]:
    /// on the triangulation's threads), in range order: chained, the
    /// one-thread pass's list.
    pub(crate) fn select(
        &self,
        keep: impl Fn(u32, u32, [Option<u32>; 2]) -> bool + Sync,
    ) -> Vec<Vec<(u32, u32)>> {
        super::par::over_quads(self.t, |r| {
            let mut edges = Vec::new();
            self.for_each_edge_in(r, |a, b, apex| {
                if keep(a, b, apex) {
                    edges.push((a, b));
                }
            });
            edges
        })
    }

    /// The graph of edges without repeats (any orientation), the sort on the
    /// triangulation's threads.
    pub(crate) fn graph(&self, parts: Vec<Vec<(u32, u32)>>) -> Graph {
        super::par::graph(self.t, parts)
    }
}
