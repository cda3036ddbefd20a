//! The error-free stage: when the floating-point evaluation made no rounding
//! error at all, its value *is* the exact value, and so is its sign.
//!
//! On grids, integer and other low-precision input, the float evaluation of
//! a predicate's polynomial is often exact, yet the filter cannot know it: an
//! exact tie gives `fl(s) = 0`, which no error bound certifies. This stage
//! proves exactness instead, without any extended arithmetic, in a handful of
//! integer operations on the exponents of the coordinate differences. It runs
//! after the filter and before any expansion arithmetic, answers in tens of
//! nanoseconds, and otherwise declines (`None`).
//!
//! # The argument (a fixed-point view of the evaluation)
//! Call a pair of integers `[lo, hi)` a *span*; a real `v` *lies in* it if
//! `v` is an integer multiple of `2^lo` and `|v| < 2^hi` (zero lies in every
//! span). For a non-zero finite `f64` `x`, `Span::of` gives the exponent of
//! its lowest set bit and the least `hi` with `|x| < 2^hi`. Spans propagate
//! through exact arithmetic:
//!
//! * `u ∈ [l₁, h₁)`, `v ∈ [l₂, h₂)` ⇒ `u·v ∈ [l₁ + l₂, h₁ + h₂)`;
//! * `u ± v ∈ [min(l₁, l₂), max(h₁, h₂) + 1)`.
//!
//! **Lemma.** Every real in a span with `hi - lo ≤ 53`, `lo ≥ -1074` and
//! `hi ≤ 1024` is an `f64` (an integer below `2^53` times `2^lo`, normal or
//! subnormal, finite); we say the span *fits*. Rounding such a real is the
//! identity.
//!
//! **Theorem.** Evaluate a polynomial in `f64` as an expression tree whose
//! leaves are exact (input values, or differences `a - b` whose
//! `two_diff` tail is zero), and give every node the span computed from
//! the leaves' spans by the rules above. If every node's span fits, every
//! operation of the evaluation is exact, and the computed value equals the
//! exact value of the polynomial. *Proof*, by induction from the leaves: an
//! operation whose operands are exact has an exact result lying in the node's
//! span, which fits, so by the lemma it is an `f64` and the rounded operation
//! returns it unchanged. ∎
//!
//! The sign of the computed value is then the exact sign. Nothing here
//! depends on the input being in [`crate::domain`]: the span tests exclude
//! overflow and underflow themselves, and a NaN or infinite difference has a
//! NaN tail, so the stage declines.
//!
//! The leaves of one predicate get one common span (the union of the spans
//! of its differences), so the tree's spans are a few integer additions and
//! the compiler folds most of them. For the degree-4 `in_circle` the test
//! reads `hi - lo ≤ 12` over the six differences: every integer grid up to
//! `4096 × 4096` passes, whatever its offset and power-of-two scale.
//!
//! # References
//! J. R. Shewchuk, DCG 18(3):305–363, 1997: Theorem 5 (Sterbenz, exact
//! differences) and the `two_diff` tails that `incircleadapt` and
//! `orient2dadapt` also test for zero (there, after computing the exact
//! products; here, the products are proven exact before any is computed).

use crate::expansion::two_diff;
use core::cmp::Ordering;

/// Far outside every exponent: the span of zero is `[BIG, -BIG)` (empty, fits).
const BIG: i32 = 1 << 16;

/// `[lo, hi)`: integer multiples of `2^lo` of magnitude below `2^hi` (module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Span {
    lo: i32,
    hi: i32,
}

impl Span {
    /// The span of zero: contributes nothing to a union, and fits.
    pub(crate) const ZERO: Span = Span { lo: BIG, hi: -BIG };
    /// A span that never fits (NaN, infinities), even multiplied by [`Span::ZERO`].
    const NEVER: Span = Span {
        lo: -BIG,
        hi: 4 * BIG,
    };

    /// The tightest span of one `f64`.
    #[inline]
    pub(crate) fn of(x: f64) -> Span {
        let bits = x.to_bits();
        let exp = ((bits >> 52) & 0x7ff) as i32;
        let man = bits & ((1u64 << 52) - 1);
        if exp == 0x7ff {
            return Span::NEVER;
        }
        let (m, e) = if exp == 0 {
            (man, -1074)
        } else {
            (man | (1u64 << 52), exp - 1075)
        };
        if m == 0 {
            return Span::ZERO;
        }
        Span {
            lo: e + m.trailing_zeros() as i32,
            hi: e + 64 - m.leading_zeros() as i32,
        }
    }

    /// The smallest span holding both.
    #[inline]
    pub(crate) fn union(self, o: Span) -> Span {
        Span {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }

    /// The span of a product.
    #[inline]
    pub(crate) fn mul(self, o: Span) -> Span {
        Span {
            lo: self.lo + o.lo,
            hi: self.hi + o.hi,
        }
    }

    /// The span of a sum or difference.
    #[inline]
    pub(crate) fn add(self, o: Span) -> Span {
        Span {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi) + 1,
        }
    }

    /// `lo`, the exponent every value of the span is a multiple of.
    #[inline]
    pub(crate) fn lo(self) -> i32 {
        self.lo
    }

    /// `hi - lo`: the bits an integer needs for the values of the span.
    #[inline]
    pub(crate) fn width(self) -> i32 {
        self.hi - self.lo
    }

    /// Every real in the span is an `f64` (the lemma of the module docs).
    #[inline]
    pub(crate) fn fits(self) -> bool {
        self.hi - self.lo <= 53 && self.lo >= -1074 && self.hi <= 1024
    }
}

/// Collects the exactness of the leaves and the spans of every node.
///
/// `exact` stays true while every leaf difference was exact and every node
/// span fits; [`Proof::sign`] then returns the sign of the computed value.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Proof {
    exact: bool,
    leaves_exact: bool,
    leaves: Span,
}

impl Proof {
    /// No leaf yet.
    #[inline]
    pub(crate) fn new() -> Self {
        Proof {
            exact: true,
            leaves_exact: true,
            leaves: Span::ZERO,
        }
    }

    /// The difference `a - b` as a leaf: its value, recorded exact iff the
    /// `two_diff` tail is zero.
    #[inline]
    pub(crate) fn diff(&mut self, a: f64, b: f64) -> f64 {
        let (x, tail) = two_diff(a, b);
        self.exact &= tail == 0.0;
        self.leaves_exact &= tail == 0.0;
        self.leaves = self.leaves.union(Span::of(x));
        x
    }

    /// A leaf difference computed elsewhere (`x = fl(a - b)`): checked the same way.
    #[inline]
    pub(crate) fn diff_computed(&mut self, a: f64, b: f64, x: f64) -> f64 {
        let b_virtual = a - x;
        let a_virtual = x + b_virtual;
        let tail = (a - a_virtual) + (b_virtual - b);
        self.exact &= tail == 0.0;
        self.leaves_exact &= tail == 0.0;
        self.leaves = self.leaves.union(Span::of(x));
        x
    }

    /// An input value (exact by definition) as a leaf.
    #[inline]
    pub(crate) fn value(&mut self, x: f64) -> f64 {
        self.leaves = self.leaves.union(Span::of(x));
        x
    }

    /// Every leaf so far is exact (whatever the node spans).
    #[inline]
    pub(crate) fn leaves_exact(&self) -> bool {
        self.leaves_exact
    }

    /// The common span of the leaves so far.
    #[inline]
    pub(crate) fn leaves(&self) -> Span {
        self.leaves
    }

    /// Requires a node span to fit.
    #[inline]
    pub(crate) fn node(&mut self, s: Span) {
        self.exact &= s.fits();
    }

    /// Requires a value computed elsewhere (for instance `β - 1`) to be exact:
    /// `x = fl(a + b)` with a zero `two_sum` tail.
    #[inline]
    pub(crate) fn exact_sum(&mut self, a: f64, b: f64, x: f64) {
        let b_virtual = x - a;
        let a_virtual = x - b_virtual;
        let tail = (a - a_virtual) + (b - b_virtual);
        self.exact &= tail == 0.0;
    }

    /// The exact sign of `value` if the proof holds, else `None`.
    #[inline]
    pub(crate) fn sign(self, value: f64) -> Option<Ordering> {
        if !self.exact {
            return None;
        }
        Some(if value > 0.0 {
            Ordering::Greater
        } else if value < 0.0 {
            Ordering::Less
        } else {
            Ordering::Equal
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn span_of_integers_and_halves() {
        assert_eq!(Span::of(1.0), Span { lo: 0, hi: 1 });
        assert_eq!(Span::of(-1000.0), Span { lo: 3, hi: 10 });
        assert_eq!(Span::of(0.75), Span { lo: -2, hi: 0 });
        assert_eq!(Span::of(0.0), Span::ZERO);
        assert_eq!(Span::of(-0.0), Span::ZERO);
        let tiny = f64::from_bits(1);
        assert_eq!(
            Span::of(tiny),
            Span {
                lo: -1074,
                hi: -1073
            }
        );
        assert_eq!(Span::of(f64::MAX), Span { lo: 971, hi: 1024 });
        assert!(!Span::of(f64::NAN).fits());
        assert!(!Span::of(f64::INFINITY).mul(Span::ZERO).fits());
    }

    #[test]
    fn fits_is_the_lemma_boundary() {
        // 2^53 - 1 fits, 2^53 + 1 would need 54 bits.
        let s = Span::of(9_007_199_254_740_991.0);
        assert_eq!(s, Span { lo: 0, hi: 53 });
        assert!(s.fits());
        assert!(!Span { lo: 0, hi: 54 }.fits());
        assert!(!Span {
            lo: -1075,
            hi: -1070
        }
        .fits());
        assert!(!Span { lo: 1000, hi: 1025 }.fits());
        assert!(Span::ZERO.fits() && Span::ZERO.mul(Span::ZERO).fits());
    }

    #[test]
    fn proof_declines_an_inexact_difference() {
        let mut p = Proof::new();
        p.diff(1.0, 1e-30);
        assert_eq!(p.sign(1.0), None);
        let mut p = Proof::new();
        p.diff(f64::INFINITY, 1.0);
        assert_eq!(p.sign(1.0), None);
        let mut p = Proof::new();
        assert_eq!(p.diff(3.0, 5.0), -2.0);
        assert_eq!(p.sign(-2.0), Some(Ordering::Less));
    }
}
