//! Spatially coherent vertex ids for the graph engine: LOCAL ids
//! `0..num_vertices` in the order in which vertices first appear in the
//! quad-edge's edge array, with the points copied into that order.
//!
//! The divide and conquer creates its quads in the order of its sorted
//! recursion, so the first appearances follow space: vertices that are near
//! each other in the plane get nearby local ids, and an array indexed by
//! local id (the points, Kruskal's forest) is read at nearby addresses by a
//! pass that follows the quads or a Delaunay edge's two ends. Input indices
//! (the triangulation's vertex ids) are scattered: a point is as likely to
//! be anywhere in the input as next to the last one read.
//!
//! # Invariants
//! - `global[l]` is the input index of local id `l`, `local[global[l]] = l`;
//!   `local[i] = NONE` for an input index that is not a vertex (a duplicate).
//! - `pts[l] = t.points()[global[l]]`, bit for bit.
//! - The numbering is the sequential first-appearance order whatever the
//!   thread count (each range of quads lists its own first appearances; the
//!   lists are chained in range order keeping only the vertices not already
//!   listed, which is the one-thread order).
//! - No result depends on the numbering: every tie that an order or a
//!   search breaks by vertex id is broken by INPUT index (`global`), and
//!   results are mapped back to input indices once, at the end.
//!
//! # Costs
//! `O(n + E)`: one pass over the quads' origins (sequential) with a bit per
//! input index (`n/8` bytes, cache-resident), one scattered write per
//! vertex (`local`) and one scattered read per vertex (the points):
//! `4 + 4 + 16` bytes per vertex.

use super::par::{cut, over_quads};
use lune_delaunay::{Point, Triangulation};

/// Not a vertex (a duplicate input index).
pub(crate) const NONE: u32 = u32::MAX;

pub(crate) struct Ids {
    /// Input index of each local id.
    pub(crate) global: Vec<u32>,
    /// Local id of each input index ([`NONE`]: a duplicate).
    pub(crate) local: Vec<u32>,
    /// Points by local id.
    pub(crate) pts: Vec<Point>,
}

impl Ids {
    pub(crate) fn new(t: &Triangulation) -> Ids {
        let input = t.points();
        let n_in = input.len();
        let words = n_in.div_ceil(64);
        // Per range of quads: its first appearances, in order.
        let firsts: Vec<Vec<u32>> = over_quads(t, |r| {
            let mut seen = vec![0u64; words];
            let mut out = Vec::new();
            for e in t.edge_refs_in(r) {
                for v in [t.org(e).index(), t.dest(e).index()] {
                    let (w, bit) = (v / 64, 1u64 << (v % 64));
                    if seen[w] & bit == 0 {
                        seen[w] |= bit;
                        out.push(v as u32);
                    }
                }
            }
            out
        });
        let mut global: Vec<u32> = Vec::with_capacity(t.num_vertices());
        let mut local = vec![NONE; n_in];
        for part in firsts {
            for v in part {
                if local[v as usize] == NONE {
                    local[v as usize] = global.len() as u32;
                    global.push(v);
                }
            }
        }
        // A vertex on no edge (one distinct point).
        if global.len() < t.num_vertices() {
            for v in t.vertices() {
                if local[v.index()] == NONE {
                    local[v.index()] = global.len() as u32;
                    global.push(v.index() as u32);
                }
            }
        }
        // The points, gathered in consecutive chunks of local ids.
        let threads = t.threads().get();
        let k = if global.len() < super::par::PARALLEL_QUADS {
            1
        } else {
            threads
        };
        let global_ref = &global;
        let pts: Vec<Point> =
            lune_delaunay::parallel_map(cut(global.len(), k), |r: core::ops::Range<usize>| {
                global_ref[r]
                    .iter()
                    .map(|&g| input[g as usize])
                    .collect::<Vec<Point>>()
            })
            .concat();
        Ids { global, local, pts }
    }

    /// The input indices of a local edge.
    #[inline]
    pub(crate) fn to_input(&self, (a, b): (u32, u32)) -> (u32, u32) {
        (self.global[a as usize], self.global[b as usize])
    }
}
