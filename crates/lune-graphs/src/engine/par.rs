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

/// Edges (any orientation, no repeats) with 4-bit flags, gathered from the
/// items of `parts` by `get` (`None`: not an edge to sort), sorted: `(i, j)`
/// with `i < j`, increasing, with their flags. On `threads` threads: each
/// takes a consecutive range of smaller ends and reads every item, keeping
/// those of its range; in a range, a counting sort on the smaller end, then
/// a sort of each bucket (a handful of entries) by the larger end. The
/// ranges' outputs, in order, are the sorted sequence whatever `threads`.
/// O(n + E) work per range (the reads of the items are shared, the scattered
/// writes split).
pub(crate) fn sort_by_smaller_end<T: Sync>(
    n: usize,
    threads: usize,
    parts: &[Vec<T>],
    get: impl Fn(&T) -> Option<((u32, u32), u8)> + Sync,
) -> Vec<Vec<((u32, u32), u8)>> {
    let total: usize = parts.iter().map(Vec::len).sum();
    let k = if total < PARALLEL_EDGES { 1 } else { threads };
    let one = |r: Range<usize>| sort_range(r, parts, &get);
    if k < 2 {
        return vec![one(0..n)];
    }
    lune_delaunay::parallel_map(cut(n, k), one)
}

/// [`sort_by_smaller_end`] of the edges whose smaller end is in `lo`.
fn sort_range<T>(
    lo: Range<usize>,
    parts: &[Vec<T>],
    get: &impl Fn(&T) -> Option<((u32, u32), u8)>,
) -> Vec<((u32, u32), u8)> {
    let items = || {
        parts
            .iter()
            .flatten()
            .filter_map(get)
            .filter(|&((a, b), _)| lo.contains(&(a.min(b) as usize)))
    };
    // end[i] = start of bucket i after the prefix sums; it becomes the end
    // of bucket i after the scatter.
    let base = lo.start;
    let mut end = vec![0u32; lo.len()];
    let mut total = 0usize;
    for ((a, b), _) in items() {
        end[a.min(b) as usize - base] += 1;
        total += 1;
    }
    let mut acc = 0u32;
    for c in end.iter_mut() {
        acc += *c;
        *c = acc - *c;
    }
    let mut packed = vec![0u32; total];
    for ((a, b), f) in items() {
        let i = a.min(b) as usize - base;
        debug_assert!(
            a.max(b) <= INDEX_MASK && f < 16,
            "packing: index < 2^28, 4 flag bits"
        );
        packed[end[i] as usize] = a.max(b) | (u32::from(f) << INDEX_BITS);
        end[i] += 1;
    }
    let mut out = Vec::with_capacity(total);
    let mut start = 0usize;
    for (i, &stop) in end.iter().enumerate() {
        let bucket = &mut packed[start..stop as usize];
        start = stop as usize;
        if bucket.len() > 1 {
            bucket.sort_unstable_by_key(|&x| x & INDEX_MASK);
        }
        let a = (base + i) as u32;
        out.extend(
            bucket
                .iter()
                .map(|&x| ((a, x & INDEX_MASK), (x >> INDEX_BITS) as u8)),
        );
    }
    out
}

/// The edges of [`sort_by_smaller_end`]'s output, flags dropped, chained.
pub(crate) fn edges_of(sorted: Vec<Vec<((u32, u32), u8)>>) -> Vec<(u32, u32)> {
    let mut out = Vec::with_capacity(sorted.iter().map(Vec::len).sum());
    for part in sorted {
        out.extend(part.into_iter().map(|(e, _)| e));
    }
    out
}

/// Edges without repeats (any orientation) as a sorted [`crate::Graph`] of
/// `t`, the sort on `t`'s threads.
pub(crate) fn graph(t: &Triangulation, parts: &[Vec<(u32, u32)>]) -> crate::Graph {
    let sorted = sort_by_smaller_end(t.points().len(), t.threads().get(), parts, |&e| {
        Some((e, 0))
    });
    crate::Graph::from_sorted(crate::engine::chunked::is_vertex(t), edges_of(sorted))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sort_by_smaller_end_orders_and_keeps_flags_on_any_cut() {
        let items = vec![
            vec![((4u32, 0u32), 1u8), ((1, 3), 2)],
            vec![((0, 2), 3), ((3, 0), 0), ((2, 1), 9), ((4, 3), 15)],
        ];
        let want = vec![
            ((0, 2), 3),
            ((0, 3), 0),
            ((0, 4), 1),
            ((1, 2), 9),
            ((1, 3), 2),
            ((3, 4), 15),
        ];
        for k in 1..=6 {
            let ranges = cut(5, k);
            let got: Vec<_> = ranges
                .into_iter()
                .flat_map(|r| sort_range(r, &items, &|&x| Some(x)))
                .collect();
            assert_eq!(got, want, "{k} ranges");
        }
        let dropped: Vec<_> = sort_range(0..5, &items, &|&(e, f)| (f != 9).then_some((e, f)));
        assert_eq!(dropped.len(), 5);
        assert!(!dropped.contains(&((1, 2), 9)));
    }
}
