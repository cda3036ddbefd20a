//! A compact, read-only adjacency view of a triangulation, built once per
//! graph computation: the ccw neighbour ring of every vertex in one array
//! (CSR), and for each ring slot the triangle on its left.
//!
//! Slot `s` of vertex `a` is the directed edge `a → nbr[s]`. The next slot
//! counter-clockwise round `a` is `next(a, s)` (cyclic within `a`'s range).
//! The face on the left of `a → nbr[s]` is bounded by `a`, `nbr[s]` and
//! `nbr[next(a, s)]`; `face[s]` is its [`FaceId`](lune_delaunay::FaceId)
//! index, or [`NO_FACE`] for the outer face. So for the edge `ab = a → nbr[s]`:
//! - the triangle on its LEFT is `(a, b, nbr[next(a, s)])` if `face[s] != NO_FACE`;
//! - the triangle on its RIGHT is `(a, nbr[prev(a, s)], b)` if
//!   `face[prev(a, s)] != NO_FACE`.

use lune_delaunay::{EdgeRef, Triangulation, VertexId};
use lune_predicates::Point;

/// No triangle on this side (the outer face).
pub(crate) const NO_FACE: u32 = u32::MAX;

pub(crate) struct Rings {
    /// Points by LOCAL id.
    pub(crate) points: Vec<Point>,
    pub(crate) off: Vec<u32>,
    pub(crate) nbr: Vec<u32>,
    pub(crate) face: Vec<u32>,
    /// Input index of each local id.
    pub(crate) global: Vec<u32>,
    /// Per input index: first occurrence of its point.
    pub(crate) is_vertex: Vec<bool>,
}

impl Rings {
    /// Build the view. Vertices get LOCAL ids `0..num_vertices` in the order
    /// they first appear in the quad-edge's edge array, which the divide and
    /// conquer fills in spatially coherent order: the algorithms then touch
    /// memory mostly locally instead of at random input indices.
    pub(crate) fn new(t: &Triangulation) -> Self {
        let input = t.points();
        let n_in = input.len();
        let mut local = vec![u32::MAX; n_in];
        let mut global: Vec<u32> = Vec::with_capacity(t.num_vertices());
        // "Seen" as one bit per input index (n/8 bytes, cache-resident where
        // `local` is not): `local` is then written once per vertex.
        let mut seen = vec![0u64; n_in.div_ceil(64)];
        for e in t.edge_refs() {
            for v in [t.org(e).index(), t.dest(e).index()] {
                let (word, bit) = (v / 64, 1u64 << (v % 64));
                if seen[word] & bit == 0 {
                    seen[word] |= bit;
                    local[v] = global.len() as u32;
                    global.push(v as u32);
                }
            }
        }
        drop(seen);
        let mut is_vertex = vec![false; n_in];
        for v in t.vertices() {
            is_vertex[v.index()] = true;
            if local[v.index()] == u32::MAX {
                local[v.index()] = global.len() as u32;
                global.push(v.index() as u32);
            }
        }
        // The rest in separate passes, each a loop of independent loads: the
        // points and the ring starts are read at scattered input indices,
        // and loads that do not wait for one another are in flight together
        // (interleaved with the ring walks they would queue behind them).
        let points: Vec<Point> = global.iter().map(|&g| input[g as usize]).collect();
        let start: Vec<Option<EdgeRef>> = global
            .iter()
            .map(|&g| t.out_edges(VertexId::from_index(g as usize)).next())
            .collect();
        // The rings, counter-clockwise from each vertex's `out_edges` start,
        // with input indices, then relabelled.
        let mut off = Vec::with_capacity(global.len() + 1);
        let mut nbr = Vec::with_capacity(2 * t.num_edges());
        let mut face = Vec::with_capacity(2 * t.num_edges());
        for s in start {
            off.push(nbr.len() as u32);
            let Some(s) = s else { continue };
            let mut e = s;
            loop {
                nbr.push(t.dest(e).index() as u32);
                face.push(t.left_face(e).map_or(NO_FACE, |f| f.index() as u32));
                e = t.onext(e);
                if e == s {
                    break;
                }
            }
        }
        off.push(nbr.len() as u32);
        for v in &mut nbr {
            *v = local[*v as usize];
        }
        Rings {
            points,
            off,
            nbr,
            face,
            global,
            is_vertex,
        }
    }

    #[inline]
    pub(crate) fn n(&self) -> usize {
        self.points.len()
    }

    #[inline]
    pub(crate) fn pt(&self, v: u32) -> Point {
        self.points[v as usize]
    }

    #[inline]
    pub(crate) fn range(&self, a: u32) -> core::ops::Range<usize> {
        self.off[a as usize] as usize..self.off[a as usize + 1] as usize
    }

    #[inline]
    pub(crate) fn neighbors(&self, a: u32) -> &[u32] {
        &self.nbr[self.range(a)]
    }

    #[inline]
    pub(crate) fn next(&self, a: u32, s: usize) -> usize {
        if s + 1 == self.off[a as usize + 1] as usize {
            self.off[a as usize] as usize
        } else {
            s + 1
        }
    }

    #[inline]
    pub(crate) fn prev(&self, a: u32, s: usize) -> usize {
        if s == self.off[a as usize] as usize {
            self.off[a as usize + 1] as usize - 1
        } else {
            s - 1
        }
    }

    /// The (at most two) vertices opposite the edge `a → nbr[s]`: the apex
    /// of the triangle on its left, then of the one on its right.
    #[inline]
    pub(crate) fn opposite(&self, a: u32, s: usize) -> [Option<u32>; 2] {
        let nx = self.next(a, s);
        let pv = self.prev(a, s);
        let left = (self.face[s] != NO_FACE).then(|| self.nbr[nx]);
        let right = (self.face[pv] != NO_FACE).then(|| self.nbr[pv]);
        [left, right]
    }

    /// The points of the apexes [`Self::opposite`] the edge `a → nbr[s]`,
    /// left first, each read when the iterator reaches it.
    #[inline]
    pub(crate) fn apex_points(&self, a: u32, s: usize) -> impl Iterator<Item = Point> + '_ {
        self.opposite(a, s)
            .into_iter()
            .flatten()
            .map(|c| self.pt(c))
    }

    /// Every undirected edge once, from its smaller endpoint: `(a, b, s)`.
    pub(crate) fn for_each_edge(&self, mut f: impl FnMut(u32, u32, usize)) {
        for a in 0..self.n() as u32 {
            for s in self.range(a) {
                let b = self.nbr[s];
                if a < b {
                    f(a, b, s);
                }
            }
        }
    }

    pub(crate) fn graph(&self, mut edges: Vec<(u32, u32)>) -> crate::Graph {
        for e in &mut edges {
            *e = (self.global[e.0 as usize], self.global[e.1 as usize]);
        }
        crate::Graph::from_edges(self.is_vertex.clone(), edges)
    }
}
