//! The preparation path shared by both algorithms: the input is checked
//! once (size, finite coordinates, the exact domain), then sorted
//! lexicographically with exact duplicates merged.
//!
//! ```text
//!   validate          count <= MAX_POINTS; every coordinate finite and
//!                     inside the degree-MAX_DEGREE domain
//!   sort_and_dedup    integer keys, radix or comparison sort, duplicate
//!                     runs merged into their first occurrence (rep)
//! ```
//!
//! Divide and conquer sorts every point here; Bowyer–Watson sorts here only
//! the sets without a triangle (the path it returns must be the one divide
//! and conquer builds).

use crate::error::TriangulationError;
use lune_predicates::domain::{in_domain, MAX_DEGREE};
use lune_predicates::Point;

/// The largest number of input points: every label must fit in a `u32`
/// and the `≈ 12 n` quad-edge slots must be addressable.
pub const MAX_POINTS: usize = (u32::MAX / 16) as usize;

/// Check one point: finite, then in the domain.
pub(crate) fn validate_point(index: usize, p: Point) -> Result<(), TriangulationError> {
    if !p.is_finite() {
        return Err(TriangulationError::NonFinite { index });
    }
    if !in_domain(&[p], MAX_DEGREE) {
        return Err(TriangulationError::OutOfDomain { index });
    }
    Ok(())
}

/// Check every point once, at entry. Non-finite points are reported before
/// out-of-domain ones only per point (the first bad point wins).
pub(crate) fn validate(points: &[Point]) -> Result<(), TriangulationError> {
    if points.len() > MAX_POINTS {
        return Err(TriangulationError::TooManyPoints {
            count: points.len(),
            max: MAX_POINTS,
        });
    }
    for (i, &p) in points.iter().enumerate() {
        validate_point(i, p)?;
    }
    Ok(())
}

/// A point as two order-preserving integer keys, with its input index.
///
/// `key(c)` maps the finite `f64`s monotonically onto `u64` (the usual
/// sign-flip trick), with `-0` and `0` mapped alike (IEEE equality), so the
/// lexicographic order of points is the order of `(kx, ky)` and sorting
/// compares integers, not floats.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Keyed {
    pub(crate) kx: u64,
    pub(crate) ky: u64,
    pub(crate) id: u32,
}

#[inline]
fn key(c: f64) -> u64 {
    let b = (c + 0.0).to_bits(); // -0 + 0 = +0
    if b >> 63 == 1 {
        !b
    } else {
        b | (1 << 63)
    }
}

#[inline]
fn unkey(k: u64) -> f64 {
    f64::from_bits(if k >> 63 == 1 { k & !(1 << 63) } else { !k })
}

impl Keyed {
    #[inline]
    pub(crate) fn point(&self) -> Point {
        Point::new(unkey(self.kx), unkey(self.ky))
    }
}

/// Sort lexicographically, merge duplicates, and return `(distinct points
/// with their input indices, rep)` where `rep[i]` is the input index of the
/// first occurrence of `points[i]`. The distinct points come out sorted.
pub(crate) fn sort_and_dedup_keyed(points: &[Point]) -> (Vec<Keyed>, Vec<u32>) {
    let n = points.len();
    let mut keyed: Vec<Keyed> = points
        .iter()
        .enumerate()
        .map(|(i, p)| Keyed {
            kx: key(p.x),
            ky: key(p.y),
            id: i as u32,
        })
        .collect();
    // Ties (duplicates) by input index, so the first occurrence leads its run.
    sort_keyed(&mut keyed);
    let mut rep = vec![0u32; n];
    let mut w = 0;
    for i in 0..keyed.len() {
        let k = keyed[i];
        if w > 0 && keyed[w - 1].kx == k.kx && keyed[w - 1].ky == k.ky {
            rep[k.id as usize] = keyed[w - 1].id;
        } else {
            rep[k.id as usize] = k.id;
            keyed[w] = k;
            w += 1;
        }
    }
    keyed.truncate(w);
    (keyed, rep)
}

/// Below this many points [`sort_keyed`] is a comparison sort (the radix
/// passes' fixed cost, six 2048-bucket histograms, would dominate).
const RADIX_MIN: usize = 1 << 10;
/// Above this many points [`sort_keyed`] is a comparison sort too: once the
/// two 24-byte-record arrays outgrow the cache, each radix pass's scattered
/// writes cost more than pattern-defeating quicksort's cache-friendly
/// partitions (measured: radix 2x faster at 10^5 uniform points, 1.4–2x
/// slower from 3·10^5 up).
const RADIX_MAX: usize = 1 << 17;
/// Bits per digit of the radix passes on `kx` (six passes cover 64 bits).
const DIGIT_BITS: u32 = 11;
const BUCKETS: usize = 1 << DIGIT_BITS;
const PASSES: usize = 64_usize.div_ceil(DIGIT_BITS as usize);

/// Sort `v`, given in increasing `id` order, by `(kx, ky, id)`: the same
/// (unique) order as `sort_unstable_by_key(|k| (k.kx, k.ky, k.id))`.
///
/// An LSD radix sort on `kx` (11-bit digits, a pass skipped when all keys
/// share its digit, as the sign and exponent bits of clustered input do) is
/// stable, so it leaves `(kx, id)` order; each run of equal `kx` is then
/// sorted by `(ky, id)`. O(n) for the passes plus O(r log r) per run of
/// length r (runs are long only on grid-like input). Outside
/// `RADIX_MIN..=RADIX_MAX` points it is `sort_unstable_by_key` itself.
fn sort_keyed(v: &mut Vec<Keyed>) {
    let n = v.len();
    if !(RADIX_MIN..=RADIX_MAX).contains(&n) {
        v.sort_unstable_by_key(|k| (k.kx, k.ky, k.id));
        return;
    }
    let mask = BUCKETS as u64 - 1;
    let mut hist = vec![0u32; PASSES * BUCKETS];
    for k in v.iter() {
        for (p, h) in hist.chunks_exact_mut(BUCKETS).enumerate() {
            h[((k.kx >> (p as u32 * DIGIT_BITS)) & mask) as usize] += 1;
        }
    }
    let mut buf = vec![
        Keyed {
            kx: 0,
            ky: 0,
            id: 0
        };
        n
    ];
    let mut offsets = vec![0usize; BUCKETS];
    for (p, h) in hist.chunks_exact(BUCKETS).enumerate() {
        if h.iter().any(|&c| c as usize == n) {
            continue; // every key has the same digit here: the pass is the identity
        }
        let mut sum = 0;
        for (o, &c) in offsets.iter_mut().zip(h) {
            *o = sum;
            sum += c as usize;
        }
        let shift = p as u32 * DIGIT_BITS;
        for k in v.iter() {
            let d = ((k.kx >> shift) & mask) as usize;
            buf[offsets[d]] = *k;
            offsets[d] += 1;
        }
        std::mem::swap(v, &mut buf);
    }
    let mut i = 0;
    while i < n {
        let x = v[i].kx;
        let mut j = i + 1;
        while j < n && v[j].kx == x {
            j += 1;
        }
        if j - i > 1 {
            v[i..j].sort_unstable_by_key(|k| (k.ky, k.id));
        }
        i = j;
    }
}

/// [`sort_and_dedup_keyed`] split into `(sorted distinct points, their input
/// indices, rep)`. A `-0` coordinate comes out as `0` (the same number).
pub(crate) fn sort_and_dedup(points: &[Point]) -> (Vec<Point>, Vec<u32>, Vec<u32>) {
    let (keyed, rep) = sort_and_dedup_keyed(points);
    let pts = keyed.iter().map(Keyed::point).collect();
    let ids = keyed.iter().map(|k| k.id).collect();
    (pts, ids, rep)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nan_and_infinity_are_non_finite() {
        let pts = [
            Point::new(0., 0.),
            Point::new(f64::NAN, 1.),
            Point::new(f64::INFINITY, 0.),
        ];
        assert_eq!(
            validate(&pts),
            Err(TriangulationError::NonFinite { index: 1 })
        );
        let pts = [Point::new(0., f64::NEG_INFINITY)];
        assert_eq!(
            validate(&pts),
            Err(TriangulationError::NonFinite { index: 0 })
        );
    }

    #[test]
    fn huge_and_tiny_are_out_of_domain() {
        assert_eq!(
            validate(&[Point::new(1., 1.), Point::new(1e300, 0.)]),
            Err(TriangulationError::OutOfDomain { index: 1 })
        );
        assert_eq!(
            validate(&[Point::new(1e-300, 0.)]),
            Err(TriangulationError::OutOfDomain { index: 0 })
        );
        assert_eq!(
            validate(&[Point::new(-0.0, 1e40), Point::new(1e-30, 0.)]),
            Ok(())
        );
        // |x| < 2^163 and no bit below 2^-179 (degree-6 domain).
        assert_eq!(
            validate(&[Point::new(2f64.powi(162), 2f64.powi(-179))]),
            Ok(())
        );
        assert_eq!(
            validate(&[Point::new(2f64.powi(163), 0.)]),
            Err(TriangulationError::OutOfDomain { index: 0 })
        );
        assert_eq!(
            validate(&[Point::new(1.0, 2f64.powi(-180))]),
            Err(TriangulationError::OutOfDomain { index: 0 })
        );
    }

    /// The integer keys order finite floats as `<` does, with -0 == 0, and invert.
    #[test]
    fn keys_are_monotone_and_invertible() {
        let v = [
            f64::MIN,
            -1e300,
            -1.0,
            -f64::MIN_POSITIVE,
            -5e-324,
            -0.0,
            0.0,
            5e-324,
            1e-300,
            1.0,
            2.5,
            f64::MAX,
        ];
        for w in v.windows(2) {
            assert!(key(w[0]) <= key(w[1]), "{} {}", w[0], w[1]);
            assert_eq!(key(w[0]) == key(w[1]), w[0] == w[1]);
        }
        for &x in &v {
            assert_eq!(unkey(key(x)), x);
        }
    }

    use proptest::prelude::*;

    /// `PROPTEST_CASES` (default 256), as the integration tests read it.
    fn cases() -> ProptestConfig {
        let n = std::env::var("PROPTEST_CASES")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(256);
        ProptestConfig::with_cases(n)
    }

    fn keyed(pts: &[Point]) -> Vec<Keyed> {
        pts.iter()
            .enumerate()
            .map(|(i, p)| Keyed {
                kx: key(p.x),
                ky: key(p.y),
                id: i as u32,
            })
            .collect()
    }

    /// `sort_keyed` leaves exactly the order of the comparison sort on
    /// `(kx, ky, id)` (compared by id: the order is total, so unique).
    fn assert_sort_keyed_matches(pts: &[Point]) {
        let mut a = keyed(pts);
        let mut b = a.clone();
        sort_keyed(&mut a);
        b.sort_unstable_by_key(|k| (k.kx, k.ky, k.id));
        let ia: Vec<u32> = a.iter().map(|k| k.id).collect();
        let ib: Vec<u32> = b.iter().map(|k| k.id).collect();
        assert_eq!(ia, ib);
    }

    /// A coordinate: a small integer (ties, grids, duplicates), a uniform
    /// number in [0, 1), or any finite float (huge, tiny, subnormal, ±0).
    fn coord() -> impl Strategy<Value = f64> {
        prop_oneof![
            (-4i32..4).prop_map(f64::from),
            0.0..1.0f64,
            any::<f64>().prop_filter("finite", |x| x.is_finite()),
            Just(-0.0),
        ]
    }

    proptest! {
        #![proptest_config(cases())]

        /// Mixed inputs on the radix path (sizes around its bounds too).
        #[test]
        fn sort_keyed_matches_comparison_sort_on_mixed_coordinates(
            v in prop::collection::vec((coord(), coord()), 1000..2400),
        ) {
            let pts: Vec<Point> = v.iter().map(|&(x, y)| Point::new(x, y)).collect();
            assert_sort_keyed_matches(&pts);
        }

        /// A grid with many duplicates: long runs of equal x.
        #[test]
        fn sort_keyed_matches_comparison_sort_on_duplicate_laden_grids(
            v in prop::collection::vec((0u8..12, 0u8..12), 1024..3000),
            scale in prop_oneof![Just(1.0), Just(1e-300), Just(1e300), Just(-3.5)],
        ) {
            let pts: Vec<Point> = v
                .iter()
                .map(|&(x, y)| Point::new(f64::from(x) * scale, f64::from(y) * scale))
                .collect();
            assert_sort_keyed_matches(&pts);
        }
    }

    /// Uniform points at the radix path's upper bound and past it (the
    /// comparison sort takes over), and a constant-x column (one run).
    #[test]
    fn sort_keyed_matches_comparison_sort_at_size_bounds() {
        let mut s = 0x1234_5678_9abc_def0u64;
        let mut r = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for n in [RADIX_MIN - 1, RADIX_MIN, RADIX_MAX, RADIX_MAX + 1] {
            let pts: Vec<Point> = (0..n).map(|_| Point::new(r(), r())).collect();
            assert_sort_keyed_matches(&pts);
        }
        let column: Vec<Point> = (0..5000)
            .map(|i| Point::new(2.0, ((i * 37) % 101) as f64))
            .collect();
        assert_sort_keyed_matches(&column);
    }
}
