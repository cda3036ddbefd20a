//! Squared lengths as float keys, and what they may decide: the certified
//! comparison of two keys and the EXACT length order of a list of edges
//! (Kruskal's order, the RNG's and the searches' early exits).
//!
//! # The float key and what it may decide
//! `key = fl(fl(dx²) + fl(dy²))` with `dx = fl(b.x - a.x)`, `dy = fl(b.y - a.y)`.
//! Every term is non-negative and passes through at most four roundings, so
//! `|key - |ab|²| ≤ γ₄ |ab|²` (`γ₄ = 4u/(1-4u)`, `u = 2⁻⁵³`) plus, near
//! the bottom of the range, the absolute error of subnormal results (at most
//! `2⁻¹⁰⁷⁴` per rounding). [`certainly_shorter`] compares two keys with the
//! wider margin `6u` per key plus `2⁻¹⁰⁷⁰`, which also absorbs the roundings
//! of the comparison itself: when it says `true`, the first segment is
//! EXACTLY shorter. When it cannot say, the caller asks the exact predicate
//! ([`compare_distance`](lune_predicates::compare_distance) or [`compare_lengths`], filter + expansion
//! fallback). No decision rests on a float comparison that is not certified.

use core::cmp::Ordering;
use lune_predicates::{compare_lengths, Point};

/// Relative error margin of one key, `6u = 3·2⁻⁵²` (the bound is `γ₄ ≈ 4u`).
const KEY_REL_ERR: f64 = 3.0 * f64::EPSILON;
/// Absolute error margin of one key (subnormal roundings), `2⁻¹⁰⁷⁰`.
const KEY_ABS_ERR: f64 = f64::from_bits(16);

/// The squared length key `fl(fl(dx²) + fl(dy²))` of the segment `ab`.
#[inline]
pub(crate) fn key(a: Point, b: Point) -> f64 {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    dx * dx + dy * dy
}

#[inline]
fn key_err(k: f64) -> f64 {
    KEY_REL_ERR * k + KEY_ABS_ERR
}

/// `true` only if the segment with key `k0` is EXACTLY shorter than the one
/// with key `k1` (see the module docs); `false` means "not certain".
#[inline]
pub(crate) fn certainly_shorter(k0: f64, k1: f64) -> bool {
    k1 - k0 > key_err(k0) + key_err(k1)
}

/// A sort record: the key's bits in the high 64 bits, the edge `(a, b)` in
/// the low 64 (the edge rides through the sort: no scattered look-up after).
#[inline]
pub(crate) fn record(k: f64, a: u32, b: u32) -> u128 {
    u128::from(k.to_bits()) << 64 | u128::from(a) << 32 | u128::from(b)
}

/// The records `rec` (see [`record`]) sorted by the EXACT length of their
/// edges, ties by `(a, b)`.
///
/// 1. LSD radix sort (11-bit digits, constant digits skipped) by the top 32
///    bits of the key's bit pattern (its `prefix`): keys are `≥ +0.0` (sums
///    of squares, never NaN in the domain), so their bit patterns order like
///    the values, and the prefix orders them up to equal prefixes.
/// 2. Cut the sequence into runs: a cut before position `i` when its prefix
///    differs from the previous one AND the largest key of the current run is
///    [`certainly_shorter`] than the smallest key with `i`'s prefix
///    (`prefix << 32`), which every later key reaches. So every edge of a run
///    is exactly shorter than every edge after it.
/// 3. Sort each run of two or more by (exact length, edge): the keys decide
///    when certain, [`compare_lengths`] otherwise.
pub(crate) fn length_order(pts: &[Point], mut rec: Vec<u128>) -> Vec<u128> {
    radix_sort_high(&mut rec);
    let prefix = |x: u128| (x >> 96) as u32;
    let edge = |x: u128| ((x >> 32) as u32, x as u32);
    let k = |x: u128| f64::from_bits((x >> 64) as u64);
    let exact = |x: &u128, y: &u128| {
        let (ki, kj) = (k(*x), k(*y));
        let by_length = if certainly_shorter(ki, kj) {
            Ordering::Less
        } else if certainly_shorter(kj, ki) {
            Ordering::Greater
        } else {
            let ((a, b), (c, d)) = (edge(*x), edge(*y));
            let p = |v: u32| pts[v as usize];
            compare_lengths(p(a), p(b), p(c), p(d))
        };
        by_length.then(edge(*x).cmp(&edge(*y)))
    };
    let mut start = 0;
    let mut run_max = f64::NEG_INFINITY;
    for i in 0..=rec.len() {
        let cut = i == rec.len()
            || (i > 0 && prefix(rec[i]) != prefix(rec[i - 1]) && {
                let floor = f64::from_bits(u64::from(prefix(rec[i])) << 32);
                certainly_shorter(run_max, floor)
            });
        if cut {
            if i - start > 1 {
                rec[start..i].sort_unstable_by(exact);
            }
            start = i;
            run_max = f64::NEG_INFINITY;
        }
        if i < rec.len() {
            run_max = run_max.max(k(rec[i]));
        }
    }
    rec
}

/// The edge `(a, b)` and key of a [`record`].
#[inline]
pub(crate) fn unpack(x: u128) -> (u32, u32, f64) {
    ((x >> 32) as u32, x as u32, f64::from_bits((x >> 64) as u64))
}

/// Stable LSD radix sort of `v` by its top 32 bits (three digits of 11, 11
/// and 10 bits; a digit shared by every entry costs only its histogram).
fn radix_sort_high(v: &mut Vec<u128>) {
    if v.len() < 64 {
        v.sort_by_key(|&x| x >> 96);
        return;
    }
    let mut tmp = vec![0u128; v.len()];
    for (shift, bits) in [(96u32, 11u32), (107, 11), (118, 10)] {
        let mask = (1u128 << bits) - 1;
        let digit = |x: u128| ((x >> shift) & mask) as usize;
        let mut count = vec![0usize; 1 << bits];
        for &x in v.iter() {
            count[digit(x)] += 1;
        }
        if count.contains(&v.len()) {
            continue;
        }
        let mut acc = 0;
        for c in count.iter_mut() {
            acc += *c;
            *c = acc - *c;
        }
        for &x in v.iter() {
            let d = digit(x);
            tmp[count[d]] = x;
            count[d] += 1;
        }
        core::mem::swap(v, &mut tmp);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: f64, y: f64) -> Point {
        Point::new(x, y)
    }

    /// The plain exact order: (compare_lengths, edge).
    fn plain(pts: &[Point], edges: &[(u32, u32)]) -> Vec<(u32, u32)> {
        let mut e = edges.to_vec();
        let q = |v: u32| pts[v as usize];
        e.sort_by(|&(a, b), &(c, d)| {
            compare_lengths(q(a), q(b), q(c), q(d)).then((a, b).cmp(&(c, d)))
        });
        e
    }

    fn order(pts: &[Point], edges: &[(u32, u32)]) -> Vec<(u32, u32)> {
        let rec = edges
            .iter()
            .map(|&(a, b)| record(key(pts[a as usize], pts[b as usize]), a, b))
            .collect();
        length_order(pts, rec)
            .into_iter()
            .map(|x| {
                let (a, b, _) = unpack(x);
                (a, b)
            })
            .collect()
    }

    /// Segments from point 0 to each other point.
    fn star(pts: &[Point]) -> Vec<(u32, u32)> {
        (1..pts.len() as u32).map(|j| (0, j)).collect()
    }

    #[test]
    fn length_order_with_exact_ties_and_one_ulp_near_ties() {
        // |o q| = 5 for (3,4), (5,0), (4,3), (0,5); one ulp above and below 5
        // along an axis; and far apart lengths. Many runs of 64+ entries
        // exercise the radix path.
        let o = p(0.0, 0.0);
        let up = f64::from_bits(5f64.to_bits() + 1);
        let down = f64::from_bits(5f64.to_bits() - 1);
        let mut pts = vec![o];
        for r in 0..40 {
            pts.extend([
                p(3.0, 4.0),
                p(5.0, 0.0),
                p(up, 0.0),
                p(0.0, down),
                p(4.0, 3.0),
                p(0.5 * r as f64, 1.0),
                p(1e-3 * r as f64, 2e-3),
            ]);
        }
        let edges = star(&pts);
        assert_eq!(order(&pts, &edges), plain(&pts, &edges));
    }

    #[test]
    fn length_order_near_a_big_offset() {
        // Lengths that differ only in the last bits of the key, at 2^30.
        let t = 2f64.powi(30);
        let mut pts = vec![p(t, t)];
        for i in 0..200u64 {
            let x = f64::from_bits((t + 5.0).to_bits() + (i % 7));
            pts.push(p(x, t));
            pts.push(p(t + 3.0, t + 4.0));
            pts.push(p(t, t + (i as f64) * 0.25));
        }
        let edges = star(&pts);
        assert_eq!(order(&pts, &edges), plain(&pts, &edges));
    }

    #[test]
    fn length_order_tiny_and_subnormal_lengths() {
        // Inside the degree-2 domain (coordinates multiples of 2^-537), so
        // the squares are exact even where they are subnormal (k² · 2^-1074).
        let g = 2f64.powi(-537);
        let mut pts = vec![p(0.0, 0.0)];
        for i in 0..100 {
            pts.push(p(g * (1 + i % 5) as f64, 0.0));
            pts.push(p(g * (i % 7) as f64, g * 3.0));
            pts.push(p(0.0, 2f64.powi(-430 - i)));
        }
        assert!(lune_predicates::domain::in_domain(&pts, 2));
        let edges = star(&pts);
        assert_eq!(order(&pts, &edges), plain(&pts, &edges));
    }

    proptest::proptest! {
        /// Grid points (exact ties), some moved by one ulp or by 2^-40 (near
        /// ties); every pair is an edge. Case count: `PROPTEST_CASES`.
        #[test]
        fn length_order_matches_the_plain_exact_sort(
            raw in proptest::collection::vec((0u8..8, 0u8..8, 0u8..3, 0u8..3), 2..40)
        ) {
            let nudge = |v: u8, how: u8| {
                let x = f64::from(v);
                match how {
                    1 if x != 0.0 => f64::from_bits(x.to_bits() + 1),
                    2 => x + 2f64.powi(-40),
                    _ => x,
                }
            };
            let pts: Vec<Point> = raw
                .iter()
                .map(|&(x, y, hx, hy)| p(nudge(x, hx), nudge(y, hy)))
                .collect();
            let mut edges = Vec::new();
            for i in 0..pts.len() as u32 {
                for j in i + 1..pts.len() as u32 {
                    edges.push((i, j));
                }
            }
            proptest::prop_assert_eq!(order(&pts, &edges), plain(&pts, &edges));
        }
    }

    #[test]
    fn certainly_shorter_is_never_wrong_on_exact_ties() {
        let o = p(0.0, 0.0);
        let (a, b) = (p(3.0, 4.0), p(5.0, 0.0));
        assert!(!certainly_shorter(key(o, a), key(o, b)));
        assert!(!certainly_shorter(key(o, b), key(o, a)));
        assert!(certainly_shorter(key(o, p(1.0, 0.0)), key(o, p(1.0, 1e-7))));
    }
}
