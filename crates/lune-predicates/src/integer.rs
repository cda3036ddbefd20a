//! The integer stage: the exact polynomial in integer arithmetic when the
//! coordinate differences are exact and share a span of at most 62 bits
//! (`in_circle` in 256-bit integers; the degree-2 `compare_lengths` and dot
//! product in `i128`).
//!
//! Near-cocircular input (points on a circle, the 10^5-point circle row of
//! the benchmarks) defeats both the filter and the error-free stage: the
//! determinant is genuinely tiny and its float evaluation rounds. Shewchuk's
//! adaptive `incircle` then computes it exactly in expansion arithmetic
//! (stage B: about a dozen scale-expansions and merges of up to 96
//! components, plus zeroed scratch arrays in `robust`). When the differences
//! are exact, a cheaper exact route exists: they are integers in units of a
//! common power of two, and the determinant is an integer polynomial.
//!
//! # The argument
//! Let the six differences `adx … cdy` be exact (zero `two_diff` tails) and
//! let `[g, h)` be their common span ([`crate::errorfree`]): each is
//! `n·2^g` with an integer `|n| < 2^(h-g)`. With `h - g ≤ 62`, each `n` fits
//! an `i64` with a bit to spare; the lifts `n_x² + n_y²` and the 2×2 minors
//! are below `2^125` (exact `i128`), their products below `2^250`, and the
//! sum of three below `2^252`, exact in the 256-bit two's-complement type
//! below. The integer determinant is the real one divided by `2^(4g) > 0`,
//! so its sign is the exact sign. The degree-2 forms (`|a-b|² - |c-d|²`,
//! `(a-o)·(b-o)`) are sums of at most four products below `2^124`, exact in
//! `i128`. No rounding happens anywhere; the
//! conversion from `f64` to the integer `n` is a shift of the significand
//! (exact because `n·2^g` is the `f64`'s value and `|n| < 2^62`).
//!
//! # References
//! J. R. Shewchuk, DCG 18(3):305–363, 1997 (the determinant and its
//! evaluation order; stage B, which this stage replaces when it applies).
//! The idea of exact integer evaluation of geometric predicates: S. Fortune
//! and C. J. Van Wyk, "Static analysis yields efficient exact integer
//! arithmetic for computational geometry", ACM TOG 15(3):223–248, 1996.

use crate::errorfree::Span;
use core::cmp::Ordering;

/// `x / 2^g` as an integer, for an `f64` `x` that is a multiple of `2^g` with
/// `|x| < 2^(g + 63)` (both guaranteed by the caller's span test).
#[inline]
fn to_int(x: f64, g: i32) -> i64 {
    if x == 0.0 {
        return 0;
    }
    let bits = x.to_bits();
    let exp = ((bits >> 52) & 0x7ff) as i32;
    let man = bits & ((1u64 << 52) - 1);
    let (m, e) = if exp == 0 {
        (man, -1074)
    } else {
        (man | (1u64 << 52), exp - 1075)
    };
    // x = ±m·2^e. e - g ≤ 62 - 1 and g - e ≤ 52 (the low bits shifted out are zero).
    let mag = if e >= g { m << (e - g) } else { m >> (g - e) };
    if x < 0.0 {
        -(mag as i64)
    } else {
        mag as i64
    }
}

/// A 256-bit two's-complement integer `hi·2^128 + lo`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct I256 {
    hi: i128,
    lo: u128,
}

impl I256 {
    /// The exact product of two `i128` of magnitude below `2^126`.
    #[inline]
    fn mul(a: i128, b: i128) -> I256 {
        const M: u128 = u64::MAX as u128;
        let (ua, ub) = (a.unsigned_abs(), b.unsigned_abs());
        let (a1, a0) = (ua >> 64, ua & M);
        let (b1, b0) = (ub >> 64, ub & M);
        // a1, b1 < 2^62: the two middle products sum below 2^127.
        let mid = a0 * b1 + a1 * b0;
        let (lo, carry) = (a0 * b0).overflowing_add(mid << 64);
        let hi = a1 * b1 + (mid >> 64) + carry as u128;
        let p = I256 { hi: hi as i128, lo };
        if (a < 0) != (b < 0) {
            p.neg()
        } else {
            p
        }
    }

    #[inline]
    fn neg(self) -> I256 {
        I256 {
            hi: -self.hi - (self.lo != 0) as i128,
            lo: self.lo.wrapping_neg(),
        }
    }

    #[inline]
    fn add(self, o: I256) -> I256 {
        let (lo, carry) = self.lo.overflowing_add(o.lo);
        I256 {
            hi: self.hi + o.hi + carry as i128,
            lo,
        }
    }

    #[inline]
    fn sign(self) -> Ordering {
        if self.hi < 0 {
            Ordering::Less
        } else if self.hi > 0 || self.lo != 0 {
            Ordering::Greater
        } else {
            Ordering::Equal
        }
    }
}

/// The exact sign of the in-circle determinant from its six exact
/// differences `[adx, bdx, cdx, ady, bdy, cdy]` of common span `span`, or
/// `None` if the span is wider than 62 bits. The caller has checked that
/// the differences are exact.
#[inline]
pub(crate) fn in_circle_integer(diffs: [f64; 6], span: Span) -> Option<Ordering> {
    if span.width() > 62 {
        return None;
    }
    let g = span.lo();
    let n = diffs.map(|x| to_int(x, g) as i128);
    let [adx, bdx, cdx, ady, bdy, cdy] = n;
    let alift = adx * adx + ady * ady;
    let blift = bdx * bdx + bdy * bdy;
    let clift = cdx * cdx + cdy * cdy;
    let bc = bdx * cdy - cdx * bdy;
    let ca = cdx * ady - adx * cdy;
    let ab = adx * bdy - bdx * ady;
    let det = I256::mul(alift, bc)
        .add(I256::mul(blift, ca))
        .add(I256::mul(clift, ab));
    Some(det.sign())
}

/// The exact sign of a degree-2 form `f` of four exact differences of
/// common span `span` (each integer below `2^62`, `f` a signed sum of at
/// most four products of two of them), or `None` if the span is wider than
/// 62 bits. The caller has checked that the differences are exact.
#[inline]
pub(crate) fn quadratic_integer(
    diffs: [f64; 4],
    span: Span,
    f: impl Fn([i128; 4]) -> i128,
) -> Option<Ordering> {
    if span.width() > 62 {
        return None;
    }
    let g = span.lo();
    Some(f(diffs.map(|x| to_int(x, g) as i128)).cmp(&0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_bigint::BigInt;
    use proptest::prelude::*;

    fn big(x: I256) -> BigInt {
        (BigInt::from(x.hi) << 128) + BigInt::from(x.lo)
    }

    #[test]
    fn to_int_shifts_the_significand() {
        assert_eq!(to_int(3.0, 0), 3);
        assert_eq!(to_int(-3.0, -2), -12);
        assert_eq!(to_int(0.75, -2), 3);
        assert_eq!(to_int(0.0, -40), 0);
        assert_eq!(to_int(2f64.powi(61), 0), 1 << 61);
        assert_eq!(to_int(f64::from_bits(3), -1074), 3);
    }

    proptest! {
        #[test]
        fn i256_products_and_sums_are_exact(
            a in -(1i128 << 125)..(1i128 << 125),
            b in -(1i128 << 125)..(1i128 << 125),
            c in -(1i128 << 125)..(1i128 << 125),
            d in any::<i64>(),
        ) {
            let ab = I256::mul(a, b);
            prop_assert_eq!(big(ab), BigInt::from(a) * BigInt::from(b));
            let sum = ab.add(I256::mul(c, d as i128));
            let want = BigInt::from(a) * BigInt::from(b) + BigInt::from(c) * BigInt::from(d);
            prop_assert_eq!(big(sum), want.clone());
            prop_assert_eq!(big(sum.neg()), -want.clone());
            prop_assert_eq!(sum.sign(), want.cmp(&BigInt::from(0)));
        }
    }
}
