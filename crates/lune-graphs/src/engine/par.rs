//! The deterministic parallel pieces every substrate shares: scans in
//! consecutive ranges of quads, and the output sort by the smaller end in
//! consecutive ranges of input indices.
//!
//! Both cut the work by the INPUT (quad ranges, index ranges), run the pieces
//! on [`Triangulation::threads`] threads ([`lune_delaunay::parallel_map`])
//! and chain the results in piece order: with one piece the result is the
//! sequential pass's, and with `k` pieces it is the same sequence, since each
//! piece computes from the triangulation alone (read-only) and the pieces
//! partition the sequential order.

use core::ops::Range;
use lune_delaunay::Triangulation;

/// Below this many quads a scan runs on one thread (the threads' start-up
/// would cost more than they save).
pub(crate) const PARALLEL_QUADS: usize = 1 << 16;

/// Below this many edges the output sort runs on one thread.
const PARALLEL_EDGES: usize = 1 << 16;

/// Input indices fit in 28 bits ([`lune_delaunay::MAX_POINTS`] `< 2²⁸`): the
/// top four bits of a packed entry carry the flags.
const INDEX_BITS: u32 = 28;
const INDEX_MASK: u32 = (1 << INDEX_BITS) - 1;

/// `0..len` cut into `k` consecutive ranges (`k ≥ 1`), in order.
pub(crate) fn cut(len: usize, k: usize) -> Vec<Range<usize>> {
    let k = k.max(1);
    (0..k).map(|c| c * len / k..(c + 1) * len / k).collect()
}

/// `f` on consecutive ranges of the quads `0..t.num_quads()` (one range
/// below [`PARALLEL_QUADS`] quads or with one thread), each on its own
/// thread, the results in range order.
pub(crate) fn over_quads<R: Send>(
    t: &Triangulation,
    f: impl Fn(Range<usize>) -> R + Sync,
) -> Vec<R> {
    let nq = t.num_quads();
    let threads = t.threads().get();
    if threads < 2 || nq < PARALLEL_QUADS {
        return vec![f(0..nq)];
    }
    lune_delaunay::parallel_map(cut(nq, threads), f)
}

/// Edges (any orientation, no repeats) with 4-bit flags (`flags[p][i]` of
/// `edges[p][i]`; no `flags`: all 0), sorted as `(i, j)` with `i < j`,
/// increasing: one list per entry of `select` (`None`: every edge;
/// `Some(bit)`: the edges with that flag). On `threads` threads: each takes
/// a consecutive range of smaller ends and reads every edge, keeping those
/// of its range; in a range, a counting sort on the smaller end, then a sort
/// of each bucket (a handful of entries) by the larger end. The ranges'
/// outputs chained in order are the sorted lists whatever `threads`.
/// O(n + E) per range (the sequential reads are shared, the scattered
/// writes split).
pub(crate) fn sort_by_smaller_end(
    n: usize,
    threads: usize,
    edges: &[&[(u32, u32)]],
    flags: &[&[u8]],
    select: &[Option<u8>],
) -> Vec<Vec<(u32, u32)>> {
    let total: usize = edges.iter().map(|e| e.len()).sum();
    let k = if total < PARALLEL_EDGES { 1 } else { threads };
    let one = |r: Range<usize>| sort_range(r, edges, flags, select);
    if k < 2 {
        return one(0..n);
    }
    let parts = lune_delaunay::parallel_map(cut(n, k), one);
    (0..select.len())
        .map(|s| {
            let mut out = Vec::with_capacity(parts.iter().map(|p| p[s].len()).sum());
            for p in &parts {
                out.extend_from_slice(&p[s]);
            }
            out
        })
        .collect()
}

/// [`sort_by_smaller_end`] of the edges whose smaller end is in `lo`.
fn sort_range(
    lo: Range<usize>,
    edges: &[&[(u32, u32)]],
    flags: &[&[u8]],
    select: &[Option<u8>],
) -> Vec<Vec<(u32, u32)>> {
    let keep = |f: u8, s: Option<u8>| s.is_none_or(|bit| f & bit != 0);
    let wanted = |f: u8| select.iter().any(|&s| keep(f, s));
    // end[i] = start of bucket i after the prefix sums; it becomes the end
    // of bucket i after the scatter.
    let base = lo.start;
    let mut end = vec![0u32; lo.len()];
    let mut total = 0usize;
    for_each_in(&lo, edges, flags, &wanted, |a, b, _| {
        end[a.min(b) as usize - base] += 1;
        total += 1;
    });
    let mut acc = 0u32;
    for c in end.iter_mut() {
        acc += *c;
        *c = acc - *c;
    }
    let mut packed = vec![0u32; total];
    for_each_in(&lo, edges, flags, &wanted, |a, b, f| {
        let i = a.min(b) as usize - base;
        debug_assert!(
            a.max(b) <= INDEX_MASK && f < 16,
            "packing: index < 2^28, 4 flag bits"
        );
        packed[end[i] as usize] = a.max(b) | (u32::from(f) << INDEX_BITS);
        end[i] += 1;
    });
    let mut out: Vec<Vec<(u32, u32)>> = select
        .iter()
        .map(|&s| Vec::with_capacity(if s.is_none() { total } else { total / 2 }))
        .collect();
    let mut start = 0usize;
    for (i, &stop) in end.iter().enumerate() {
        let bucket = &mut packed[start..stop as usize];
        start = stop as usize;
        if bucket.len() > 1 {
            bucket.sort_unstable_by_key(|&x| x & INDEX_MASK);
        }
        let a = (base + i) as u32;
        for &x in bucket.iter() {
            let f = (x >> INDEX_BITS) as u8;
            for (o, &s) in out.iter_mut().zip(select) {
                if keep(f, s) {
                    o.push((a, x & INDEX_MASK));
                }
            }
        }
    }
    out
}

/// Every edge of `edges` (with its flags) whose smaller end is in `lo` and
/// whose flags are `wanted`, in order: the sort's sequential read (a plain
/// loop per part; it runs twice).
#[inline]
fn for_each_in(
    lo: &Range<usize>,
    edges: &[&[(u32, u32)]],
    flags: &[&[u8]],
    wanted: &impl Fn(u8) -> bool,
    mut visit: impl FnMut(u32, u32, u8),
) {
    let mut one = |a: u32, b: u32, f: u8| {
        let m = a.min(b) as usize;
        if m >= lo.start && m < lo.end && wanted(f) {
            visit(a, b, f);
        }
    };
    for (p, part) in edges.iter().enumerate() {
        match flags.get(p) {
            Some(fl) => part
                .iter()
                .zip(fl.iter())
                .for_each(|(&(a, b), &f)| one(a, b, f)),
            None => part.iter().for_each(|&(a, b)| one(a, b, 0)),
        }
    }
}

/// Whether the output sort of `edges` edges runs in parallel ranges: with
/// two threads or more and at least [`PARALLEL_EDGES`] edges. (On one
/// thread the callers keep their single counting sort: cachegrind counts
/// fewer instructions there than in [`sort_range`] over the whole range.)
pub(crate) fn parallel_sort(t: &Triangulation, edges: usize) -> bool {
    t.threads().get() >= 2 && edges >= PARALLEL_EDGES
}

/// Per input index: `true` if it is a vertex (the first occurrence of its point).
pub(crate) fn is_vertex(t: &Triangulation) -> Vec<bool> {
    let mut is_vertex = vec![false; t.points().len()];
    for v in t.vertices() {
        is_vertex[v.index()] = true;
    }
    is_vertex
}

/// Edges without repeats (any orientation), in parts, as a sorted
/// [`crate::Graph`] of `t`: the sort in parallel ranges
/// ([`parallel_sort`]), else [`crate::Graph::from_edges`]'s.
pub(crate) fn graph(t: &Triangulation, mut parts: Vec<Vec<(u32, u32)>>) -> crate::Graph {
    let is_vertex = is_vertex(t);
    let total = parts.iter().map(Vec::len).sum();
    if !parallel_sort(t, total) {
        let mut all = parts.swap_remove(0);
        for p in parts {
            all.extend(p);
        }
        return crate::Graph::from_edges(is_vertex, all);
    }
    let slices: Vec<&[(u32, u32)]> = parts.iter().map(Vec::as_slice).collect();
    let mut sorted =
        sort_by_smaller_end(t.points().len(), t.threads().get(), &slices, &[], &[None]);
    let edges = sorted.pop().expect("one list asked, one built");
    crate::Graph::from_sorted(is_vertex, edges)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sort_by_smaller_end_orders_and_keeps_flags_on_any_cut() {
        let e0 = [(4u32, 0u32), (1, 3)];
        let e1 = [(0, 2), (3, 0), (2, 1), (4, 3)];
        let (f0, f1) = ([1u8, 2], [3u8, 0, 9, 15]);
        let all = vec![(0, 2), (0, 3), (0, 4), (1, 2), (1, 3), (3, 4)];
        let bit1 = vec![(0, 2), (0, 4), (1, 2), (3, 4)];
        for k in 1..=6 {
            let mut got = vec![Vec::new(), Vec::new()];
            for r in cut(5, k) {
                let part = sort_range(r, &[&e0, &e1], &[&f0, &f1], &[None, Some(1)]);
                for (g, p) in got.iter_mut().zip(part) {
                    g.extend(p);
                }
            }
            assert_eq!(got, vec![all.clone(), bit1.clone()], "{k} ranges");
        }
        let no_flags = sort_range(0..5, &[&e0, &e1], &[], &[None, Some(1)]);
        assert_eq!(no_flags, vec![all, Vec::new()]);
    }
}
