//! The error bounds of the floating-point filters, as formulas of ε = 2^-53.
//!
//! Every derived predicate evaluates its polynomial `s = X - Y` (or `X + Y`)
//! once in `f64`, as a tree of roundings, and computes alongside it the
//! *permanent* `P̂`: the same tree with every leaf and every product replaced
//! by its absolute value and every `-` by `+`. Let `k` be the *rounding
//! depth* of `X` and `Y`: a leaf `a - b` of input coordinates counts 1, an
//! input 0, a sum `max(k_left, k_right) + 1`, a product `k_left + k_right + 1`.
//! Then (derivation in `docs/predicates.md`, after Higham's γ_k lemma)
//!
//! ```text
//! |fl(s)| > fl(C_k · P̂)   with   C_k ≥ (1 + ε) γ_k / (1 - ε)^(k+2),  γ_k = kε / (1 - kε)
//! ```
//!
//! proves that `fl(s)` has the sign of `s`. We use
//! `C_k = (k + (2k² + 4k) ε) ε`; the test below checks `C_k` against the
//! exact right-hand side in rationals, for every constant used, with two
//! more factors `1/(1 - ε)` for the one addition of the absolute term below
//! (`C_k (1 - ε)² ≥` the right-hand side).
//!
//! # Every finite input
//! The relative analysis needs no overflow and no underflow. **Overflow**
//! makes a filter abstain: every node of the permanent's tree is at least
//! the magnitude of the matching node of `s`'s (rounding is monotone), so an
//! infinite node of `s` makes `P̂`, hence the bound, infinite (or NaN, from
//! `∞·0`), and `fl(s) > bound` fails for an infinite or NaN `fl(s)`.
//! **Underflow** adds an absolute error: a sum or difference that underflows
//! is exact (Hauser), a product that underflows is off by at most
//! `η = 2^-1075`, and each such error is then multiplied by the magnitudes
//! of the factors it meets on its way to the root. Each filter adds to its
//! bound a term `A` (`UNDERFLOW_*`, formula in each predicate) that covers
//! the sum of these, with a factor of at least 8 to spare (the roundings of
//! `A` itself and of `fl(C · P̂)`, which may underflow by `η` too, included;
//! the unit is in fact `2^-1022`, far more, so that the hot path never
//! computes with subnormals);
//! derivations in `docs/predicates.md`, "Every finite input". For degree-2
//! forms `A` is a constant; for degrees 4 and 6 it is a constant times a
//! power of a sum of the squared lengths the filter has computed anyway.
//!
//! The final `-` of `s` costs no ε: its rounding keeps the sign, and only
//! shrinks `|X - Y|` by a factor `1 + ε` (this is why Shewchuk's `orient2d`
//! bound is `3ε`, not `4ε`).

use crate::expansion::EPSILON;

/// `C_k = (k + (2k² + 6k) ε) ε`: the filter constant for rounding depth `k`
/// (`2kε²` more than the lemma needs, for the addition of the absolute term).
const fn bound(k: u32) -> f64 {
    (k as f64 + (2 * k * k + 6 * k) as f64 * EPSILON) * EPSILON
}

/// `2^-1022` (the least normal `f64`): the absolute term of the degree-2
/// filters (`orient2d`, the distance comparisons, the dot product), whose
/// evaluations have at most four products, each off by at most
/// `η = 2^-1075` when it underflows: `2^-1069 = 64η` would do. The term is
/// the least *normal* value instead, because arithmetic on subnormal
/// operands or results is slow on x86 (a microcode assist per operation:
/// with `2^-1066` as the unit of the degree-4 term, `in_circle` on random
/// points cost three times as much). Larger is sound, only more cautious, and
/// only for values below `2^-1022`.
pub(crate) const UNDERFLOW_2: f64 = f64::MIN_POSITIVE;

/// `2^-1022`: the unit of the absolute terms of the degree-4 and -6 filters,
/// multiplied by `(L + 1)` or `(S + 1)²` for a sum `L`, `S` of squared
/// lengths (`docs/predicates.md`; `2^-1066 = 512η` would do, see
/// [`UNDERFLOW_2`] for why a normal value). The factor is at least 1, so the
/// product is normal too (or infinite, and the filter abstains).
pub(crate) const UNDERFLOW_4: f64 = f64::MIN_POSITIVE;

/// Sign of a sum of two products of coordinate differences,
/// `(a-o)·(b-o)`: products of two depth-1 leaves, depth 3. `(3 + 36ε)ε`.
pub(crate) const DOT_ERRBOUND: f64 = bound(3);

/// Difference of two squared distances, `(dx² + dy²) - (ex² + ey²)`:
/// squares depth 3, sums depth 4; also `|x-c|² - r²` (`r²` has depth 1). `(4 + 56ε)ε`.
pub(crate) const DIST2_ERRBOUND: f64 = bound(4);

/// The lune-based beta test `β (r-p)·(q-p) - |r-p|²`: the dot product has
/// depth 4, `β·dot` depth 5, `|r-p|²` depth 4. `(5 + 80ε)ε`.
pub(crate) const BETA_LUNE_ERRBOUND: f64 = bound(5);

/// The circle-based beta test `(β-1)(β+1)·|p-r|²|q-r|² - β·β·D²`:
/// `(β-1)(β+1)` depth 3, `|p-r|²|q-r|²` depth 4+4+1 = 9, their product 13;
/// `β·β` depth 1, `D²` depth 9, their product 11. `(13 + 416ε)ε`.
pub(crate) const BETA_CIRCLE_ERRBOUND: f64 = bound(13);

/// The circumradius test `|ab|²·|bc|²·|ca|² - 4·O²·|pq|²`: lengths depth 4,
/// the triple product 4+4+1 = 9 then 9+4+1 = 14; `O` depth 4, `O²` 9, `4·O²`
/// exact, times `|pq|²` 9+4+1 = 14. `(14 + 476ε)ε`.
pub(crate) const CIRCUMRADIUS_ERRBOUND: f64 = bound(14);

/// The sign of `D = (C - A) - B` in [`crate::compare_distance_sum`] (three
/// squared lengths of depth 4: `C - A` depth 5, `D` depth 5 for the lemma).
/// One depth more than needed, `(6 + 108ε)ε`: the extra `ε·P̂` covers the
/// absolute underflow errors of the rescaled evaluation (`docs/predicates.md`).
pub(crate) const DISTANCE_SUM_D_ERRBOUND: f64 = bound(6);

/// The sign of `D·D - 4·(A·B)` in [`crate::compare_distance_sum`]: `D` is a
/// node of depth 6, `D·D` 6+6+1 = 13, `A·B` 9. One depth more than needed,
/// `(14 + 476ε)ε`, for the same reason as [`DISTANCE_SUM_D_ERRBOUND`].
pub(crate) const DISTANCE_SUM_ERRBOUND: f64 = bound(14);

/// Shewchuk's `ccwerrboundA = (3 + 16ε)ε` for `orient2d`, times
/// `|detleft| + |detright|` (DCG 18(3), 1997, §4.3; `predicates.c`). Our
/// own filter in front of the error-free stage; `robust` (the fallback)
/// runs its own filter again, a few flops on the rare calls that get there.
///
/// Here `(3 + 32ε)ε`: Shewchuk's constant times more than `(1 - ε)^-2`, for the
/// one addition of the absolute term [`UNDERFLOW_2`] to the bound.
pub(crate) const ORIENT_ERRBOUND_A: f64 = (3.0 + 32.0 * EPSILON) * EPSILON;

/// Shewchuk's `iccerrboundA = (10 + 96ε)ε` for `incircle`, times the
/// permanent (DCG 18(3), 1997, §4.5; `predicates.c`), the bound `robust`
/// uses too.
///
/// Both are Shewchuk's, proven in his paper by a finer analysis than the
/// rounding-depth lemma above, which would ask for `(3 + 27ε)ε` and
/// `(10 + 230ε)ε`; so they are not in the depth test below. Here
/// `(10 + 128ε)ε`, Shewchuk's times more than `(1 - ε)^-2`, for the addition
/// of the absolute term (`robust` keeps its own `(10 + 96ε)ε`).
pub(crate) const INCIRCLE_ERRBOUND_A: f64 = (10.0 + 128.0 * EPSILON) * EPSILON;

/// The filter: the sign of `det` when `|det|` exceeds
/// `errbound · permanent + absolute`, else `None` (also for NaN and
/// infinite values: overflow abstains).
#[inline]
pub(crate) fn certified_sign(
    det: f64,
    permanent: f64,
    errbound: f64,
    absolute: f64,
) -> Option<core::cmp::Ordering> {
    let bound = errbound * permanent + absolute;
    if det > bound {
        Some(core::cmp::Ordering::Greater)
    } else if -det > bound {
        Some(core::cmp::Ordering::Less)
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use lune_oracle::predicates::to_rational;
    use num_bigint::BigInt;
    use num_rational::BigRational;
    use num_traits::One;

    /// `(1 + ε) γ_k / (1 - ε)^(k+2)` exactly.
    fn required(k: u32) -> BigRational {
        let e = BigRational::new(BigInt::one(), BigInt::one() << 53usize);
        let one = BigRational::one();
        let kq = BigRational::from_integer(k.into());
        let gamma = &kq * &e / (&one - &kq * &e);
        let mut denom = one.clone();
        for _ in 0..k + 2 {
            denom *= &one - &e;
        }
        (&one + &e) * gamma / denom
    }

    #[test]
    fn every_filter_constant_covers_its_rounding_depth() {
        for (k, c) in [
            (3, DOT_ERRBOUND),
            (4, DIST2_ERRBOUND),
            (5, BETA_LUNE_ERRBOUND),
            (13, BETA_CIRCLE_ERRBOUND),
            (14, CIRCUMRADIUS_ERRBOUND),
            (6, DISTANCE_SUM_D_ERRBOUND),
            (14, DISTANCE_SUM_ERRBOUND),
        ] {
            let e = BigRational::new(BigInt::one(), BigInt::one() << 53usize);
            let slack = (BigRational::one() - &e) * (BigRational::one() - &e);
            assert!(
                to_rational(c) * slack >= required(k),
                "C_{k} = {c:e} is below its required value"
            );
            // And the constant is tight: less than (k + 1)ε.
            assert!(c < (k + 1) as f64 * EPSILON);
        }
        for k in 1..40 {
            assert!(to_rational(bound(k)) >= required(k), "bound({k}) too small");
        }
        // Shewchuk's two constants, raised for the one extra addition.
        let e = BigRational::new(BigInt::one(), BigInt::one() << 53usize);
        let slack = (BigRational::one() - &e) * (BigRational::one() - &e);
        let shewchuk = |a: i64, b: i64| {
            (BigRational::from_integer(a.into()) + BigRational::from_integer(b.into()) * &e) * &e
        };
        assert!(to_rational(ORIENT_ERRBOUND_A) * &slack >= shewchuk(3, 16));
        assert!(to_rational(INCIRCLE_ERRBOUND_A) * &slack >= shewchuk(10, 96));
        // The absolute terms are at least the 64η and 512η units the derivation needs.
        let unit = |k: usize| BigRational::new(BigInt::one(), BigInt::one() << k);
        assert!(to_rational(UNDERFLOW_2) >= unit(1069));
        assert!(to_rational(UNDERFLOW_4) >= unit(1066));
        assert!(UNDERFLOW_2.is_normal() && UNDERFLOW_4.is_normal());
    }

    #[test]
    fn filter_abstains_on_ties_and_answers_clear_signs() {
        use core::cmp::Ordering::*;
        let a = UNDERFLOW_2;
        assert_eq!(certified_sign(1.0, 1.0, DOT_ERRBOUND, a), Some(Greater));
        assert_eq!(certified_sign(-1.0, 1.0, DOT_ERRBOUND, a), Some(Less));
        assert_eq!(certified_sign(0.0, 1.0, DOT_ERRBOUND, a), None);
        assert_eq!(certified_sign(0.0, 0.0, DOT_ERRBOUND, a), None);
        assert_eq!(certified_sign(1e-17, 1.0, DOT_ERRBOUND, a), None);
        // Underflow: a value at the absolute term is not certified, overflow abstains.
        assert_eq!(certified_sign(a, 0.0, DOT_ERRBOUND, a), None);
        assert_eq!(certified_sign(2.0 * a, 0.0, DOT_ERRBOUND, a), Some(Greater));
        assert_eq!(
            certified_sign(f64::INFINITY, f64::INFINITY, DOT_ERRBOUND, a),
            None
        );
        assert_eq!(certified_sign(f64::NAN, f64::NAN, DOT_ERRBOUND, a), None);
        assert_eq!(
            certified_sign(-f64::INFINITY, f64::NAN, DOT_ERRBOUND, a),
            None
        );
    }
}
