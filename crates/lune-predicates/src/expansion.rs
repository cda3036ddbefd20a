//! Shewchuk's expansion arithmetic: exact sums and products of `f64`s.
//!
//! An *expansion* is a sum `e_0 + e_1 + ... + e_{n-1}` of `f64` components,
//! ordered by increasing magnitude, that are pairwise *nonoverlapping* (the
//! lowest set bit of each component lies above the highest set bit of the
//! previous one). Its value is the exact real sum; its sign is the sign of the
//! largest component. This module keeps expansions *zero-eliminated*: no
//! component is `0.0`, and the empty expansion is the number zero.
//!
//! Every operation is exact as long as no intermediate overflows or
//! underflows; [`crate::domain`] states the input range where that holds.
//! The arithmetic assumes IEEE 754 binary64 with round-to-nearest-even, which
//! Rust guarantees for `f64`.
//!
//! # References
//! J. R. Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast
//! Robust Geometric Predicates", Discrete & Computational Geometry
//! 18(3):305–363, 1997 (Theorems 6–8, 13, 19, and the `compress` routine of
//! `predicates.c`). T. J. Dekker, "A floating-point technique for extending
//! the available precision", Numer. Math. 18:224–242, 1971 (splitting).

use core::cmp::Ordering;

/// The unit roundoff ε = 2^-53 of `f64` (Shewchuk's `epsilon`: half an ulp of 1).
pub(crate) const EPSILON: f64 = f64::EPSILON / 2.0;

/// Dekker's splitter 2^27 + 1: splits a 53-bit significand into two 26-bit halves.
const SPLITTER: f64 = 134_217_729.0;

/// `(x, y)` with `x = fl(a + b)` and `x + y = a + b` exactly (Knuth; Shewchuk Theorem 7).
#[inline]
pub(crate) fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let x = a + b;
    let b_virtual = x - a;
    let a_virtual = x - b_virtual;
    let b_roundoff = b - b_virtual;
    let a_roundoff = a - a_virtual;
    (x, a_roundoff + b_roundoff)
}

/// [`two_sum`] for `|a| >= |b|` (or `a == 0`), in three operations (Dekker; Shewchuk Theorem 6).
#[inline]
pub(crate) fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
    let x = a + b;
    let b_virtual = x - a;
    (x, b - b_virtual)
}

/// `(x, y)` with `x = fl(a - b)` and `x + y = a - b` exactly.
#[inline]
pub(crate) fn two_diff(a: f64, b: f64) -> (f64, f64) {
    let x = a - b;
    let b_virtual = a - x;
    let a_virtual = x + b_virtual;
    let b_roundoff = b_virtual - b;
    let a_roundoff = a - a_virtual;
    (x, a_roundoff + b_roundoff)
}

/// `(x, y)` with `x = fl(a·b)` and `x + y = a·b` exactly.
///
/// With a hardware fused multiply-add (`target_feature = "fma"`), `y` is
/// `fma(a, b, -x)`: the FMA rounds `a·b - x` once, and that value is a float
/// (the error of a rounded product is representable when nothing
/// underflows), so `y` is exact. Without one, Dekker's splitting is used
/// ([`two_product_dekker`]), because a software `fma` call is much slower.
#[inline]
pub(crate) fn two_product(a: f64, b: f64) -> (f64, f64) {
    #[cfg(target_feature = "fma")]
    {
        two_product_fma(a, b)
    }
    #[cfg(not(target_feature = "fma"))]
    {
        two_product_dekker(a, b)
    }
}

/// [`two_product`] through `f64::mul_add` (exact whenever nothing underflows).
#[inline]
#[cfg_attr(not(any(test, target_feature = "fma")), allow(dead_code))]
pub(crate) fn two_product_fma(a: f64, b: f64) -> (f64, f64) {
    let x = a * b;
    (x, a.mul_add(b, -x))
}

/// `(hi, lo)` with `hi + lo = a`, each with at most 26 significant bits (Dekker; Shewchuk Theorem 17).
#[inline]
fn split(a: f64) -> (f64, f64) {
    let c = SPLITTER * a;
    let a_big = c - a;
    let hi = c - a_big;
    (hi, a - hi)
}

/// [`two_product`] by Dekker's splitting (Shewchuk Theorem 18): 17 flops, no FMA.
#[inline]
#[cfg_attr(all(not(test), target_feature = "fma"), allow(dead_code))]
pub(crate) fn two_product_dekker(a: f64, b: f64) -> (f64, f64) {
    let x = a * b;
    let (a_hi, a_lo) = split(a);
    let (b_hi, b_lo) = split(b);
    let err1 = x - a_hi * b_hi;
    let err2 = err1 - a_lo * b_hi;
    let err3 = err2 - a_hi * b_lo;
    (x, a_lo * b_lo - err3)
}

/// Fast-Expansion-Sum with zero elimination (Shewchuk Theorem 13, and
/// `fast_expansion_sum_zeroelim` of `predicates.c`): writes the exact sum
/// `e + f` into `h` (which must hold `e.len() + f.len()` components) and
/// returns its length. The components are merged by magnitude on the fly
/// (Shewchuk's test `(f > e) == (f > -e)` is `|f| > |e|` without the
/// absolute values), then summed in one pass of [`two_sum`]; the inputs must
/// be strongly nonoverlapping, which every routine here produces.
fn sum_into(e: &[f64], f: &[f64], h: &mut [f64]) -> usize {
    if e.is_empty() || f.is_empty() {
        let g = if e.is_empty() { f } else { e };
        h[..g.len()].copy_from_slice(g);
        return g.len();
    }
    let (mut i, mut j, mut n) = (0, 0, 0);
    // The next component by increasing magnitude.
    let next = |i: &mut usize, j: &mut usize| -> f64 {
        if *j == f.len() || (*i < e.len() && (f[*j] > e[*i]) == (f[*j] > -e[*i])) {
            *i += 1;
            e[*i - 1]
        } else {
            *j += 1;
            f[*j - 1]
        }
    };
    let mut q = next(&mut i, &mut j);
    let mut first = true;
    while i < e.len() || j < f.len() {
        let g = next(&mut i, &mut j);
        // |g| ≥ |q| for the first pair only (merge order); afterwards two_sum.
        let (sum, err) = if first {
            first = false;
            fast_two_sum(g, q)
        } else {
            two_sum(q, g)
        };
        if err != 0.0 {
            h[n] = err;
            n += 1;
        }
        q = sum;
    }
    if q != 0.0 {
        h[n] = q;
        n += 1;
    }
    n
}

/// Scale-Expansion with zero elimination (Shewchuk Theorem 19): writes the
/// exact product `e · b` into `h` (room for `2 e.len()` components) and
/// returns its length: `n` [`two_product`]s, `2n - 1` sums.
fn scale_into(e: &[f64], b: f64, h: &mut [f64]) -> usize {
    if e.is_empty() || b == 0.0 {
        return 0;
    }
    let mut n = 0;
    let (mut q, err) = two_product(e[0], b);
    if err != 0.0 {
        h[n] = err;
        n += 1;
    }
    for &ei in &e[1..] {
        let (p1, p0) = two_product(ei, b);
        let (sum, err) = two_sum(q, p0);
        if err != 0.0 {
            h[n] = err;
            n += 1;
        }
        let (qn, err) = fast_two_sum(p1, sum);
        if err != 0.0 {
            h[n] = err;
            n += 1;
        }
        q = qn;
    }
    if q != 0.0 {
        h[n] = q;
        n += 1;
    }
    n
}

/// The sign of an expansion: the sign of its largest component.
#[inline]
fn sign_of(e: &[f64]) -> Ordering {
    match e.last() {
        None => Ordering::Equal,
        Some(&c) if c > 0.0 => Ordering::Greater,
        Some(_) => Ordering::Less,
    }
}

/// An expansion of at most `N` components on the stack: the exact stage
/// without allocation.
///
/// Every operation states its output capacity as a type and checks at
/// compile time that it suffices (a sum of `N` and `M` components has at most
/// `N + M`, a scale at most `2N`, a product at most `2NM`: Shewchuk Theorems
/// 13 and 19), so a predicate of bounded degree has a bounded, checked size.
/// Used for the degree-2 predicates, whose exact stages need at most 48
/// components; the degree-4 and -6 ones stay with [`Expansion`], whose
/// products compress.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Stack<const N: usize> {
    c: [f64; N],
    n: usize,
}

impl<const N: usize> Stack<N> {
    /// `hi + lo` from an error-free transformation (`lo` the smaller part).
    #[inline]
    fn from_pair(hi: f64, lo: f64) -> Self {
        const { assert!(N >= 2) };
        let mut c = [0.0; N];
        let mut n = 0;
        if lo != 0.0 {
            c[n] = lo;
            n += 1;
        }
        if hi != 0.0 {
            c[n] = hi;
            n += 1;
        }
        Stack { c, n }
    }

    /// The exact difference `a - b`.
    #[inline]
    pub(crate) fn diff(a: f64, b: f64) -> Self {
        let (x, y) = two_diff(a, b);
        Stack::from_pair(x, y)
    }

    /// The exact product `a · b`.
    #[inline]
    pub(crate) fn product(a: f64, b: f64) -> Self {
        let (x, y) = two_product(a, b);
        Stack::from_pair(x, y)
    }

    /// The components, by increasing magnitude.
    #[inline]
    pub(crate) fn components(&self) -> &[f64] {
        &self.c[..self.n]
    }

    /// The exact sum, into a capacity `K ≥ N + M`.
    #[inline]
    pub(crate) fn add<const M: usize, const K: usize>(&self, o: &Stack<M>) -> Stack<K> {
        const { assert!(N + M <= K) };
        let mut c = [0.0; K];
        let n = sum_into(self.components(), o.components(), &mut c);
        Stack { c, n }
    }

    /// The exact negation.
    #[inline]
    pub(crate) fn neg(&self) -> Self {
        let mut r = *self;
        for x in &mut r.c[..r.n] {
            *x = -*x;
        }
        r
    }

    /// The exact difference, into a capacity `K ≥ N + M`.
    #[inline]
    pub(crate) fn sub<const M: usize, const K: usize>(&self, o: &Stack<M>) -> Stack<K> {
        self.add(&o.neg())
    }

    /// The exact product with one `f64`, into a capacity `K ≥ 2N`.
    #[inline]
    pub(crate) fn scale<const K: usize>(&self, b: f64) -> Stack<K> {
        const { assert!(2 * N <= K) };
        let mut c = [0.0; K];
        let n = scale_into(self.components(), b, &mut c);
        Stack { c, n }
    }

    /// The exact product, into a capacity `K ≥ 2NM`: one scale per
    /// component of `o`, summed.
    #[inline]
    pub(crate) fn mul<const M: usize, const K: usize>(&self, o: &Stack<M>) -> Stack<K> {
        const { assert!(2 * N * M <= K) };
        let mut acc = Stack::<K> { c: [0.0; K], n: 0 };
        let mut term = [0.0; K];
        let mut next = [0.0; K];
        for &s in o.components() {
            let t = scale_into(self.components(), s, &mut term);
            let n = sum_into(acc.components(), &term[..t], &mut next);
            acc.c[..n].copy_from_slice(&next[..n]);
            acc.n = n;
        }
        acc
    }

    /// The exact square, into a capacity `K ≥ 2N²`.
    #[inline]
    pub(crate) fn square<const K: usize>(&self) -> Stack<K> {
        self.mul(self)
    }

    /// The sign of the exact value.
    #[inline]
    pub(crate) fn sign(&self) -> Ordering {
        sign_of(self.components())
    }
}

/// An exact real number as a zero-eliminated, nonoverlapping expansion
/// (components by increasing magnitude; empty means zero).
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Expansion(Vec<f64>);

impl Expansion {
    /// The number zero.
    #[cfg(test)]
    pub(crate) fn zero() -> Self {
        Expansion(Vec::new())
    }

    /// The exact value of one `f64`.
    pub(crate) fn from_f64(a: f64) -> Self {
        Expansion::from_pair(a, 0.0)
    }

    /// The exact value `hi + lo` of a pair from [`two_sum`], [`two_diff`] or
    /// [`two_product`] (`lo` is the smaller, nonoverlapping part).
    fn from_pair(hi: f64, lo: f64) -> Self {
        let mut v = Vec::with_capacity(2);
        if lo != 0.0 {
            v.push(lo);
        }
        if hi != 0.0 {
            v.push(hi);
        }
        Expansion(v)
    }

    /// The exact difference `a - b`.
    pub(crate) fn diff(a: f64, b: f64) -> Self {
        let (x, y) = two_diff(a, b);
        Expansion::from_pair(x, y)
    }

    /// The components, by increasing magnitude.
    #[cfg(test)]
    pub(crate) fn components(&self) -> &[f64] {
        &self.0
    }

    /// The exact sum `self + b` (Shewchuk's Grow-Expansion with zero
    /// elimination, Theorem 10): `n` [`two_sum`]s.
    pub(crate) fn grow(&self, b: f64) -> Self {
        let mut h = Vec::with_capacity(self.0.len() + 1);
        let mut q = b;
        for &e in &self.0 {
            let (sum, err) = two_sum(q, e);
            if err != 0.0 {
                h.push(err);
            }
            q = sum;
        }
        if q != 0.0 {
            h.push(q);
        }
        Expansion(h)
    }

    /// The exact sum `self + other` ([`sum_into`]: Shewchuk's
    /// Fast-Expansion-Sum with zero elimination, Theorem 13).
    pub(crate) fn add(&self, other: &Expansion) -> Self {
        let mut h = vec![0.0; self.0.len() + other.0.len()];
        let n = sum_into(&self.0, &other.0, &mut h);
        h.truncate(n);
        Expansion(h)
    }

    /// The exact value of a stack expansion.
    pub(crate) fn from_stack<const N: usize>(s: &Stack<N>) -> Self {
        Expansion(s.components().to_vec())
    }

    /// The exact negation.
    pub(crate) fn neg(&self) -> Self {
        Expansion(self.0.iter().map(|&c| -c).collect())
    }

    /// The exact difference `self - other`.
    pub(crate) fn sub(&self, other: &Expansion) -> Self {
        self.add(&other.neg())
    }

    /// The exact product `self · b` ([`scale_into`]: Shewchuk's
    /// Scale-Expansion with zero elimination, Theorem 19).
    pub(crate) fn scale(&self, b: f64) -> Self {
        let mut h = vec![0.0; 2 * self.0.len()];
        let n = scale_into(&self.0, b, &mut h);
        h.truncate(n);
        Expansion(h)
    }

    /// The exact product `self · other`: one [`Expansion::scale`] per
    /// component of the shorter factor, summed, then [`Expansion::compress`]ed
    /// so that products of products stay short.
    pub(crate) fn mul(&self, other: &Expansion) -> Self {
        let (long, short) = if self.0.len() >= other.0.len() {
            (self, other)
        } else {
            (other, self)
        };
        let mut acc = Expansion(Vec::new());
        for &s in &short.0 {
            acc = acc.add(&long.scale(s));
        }
        acc.compress()
    }

    /// The exact square.
    pub(crate) fn square(&self) -> Self {
        self.mul(self)
    }

    /// The same value with fewer components: Shewchuk's `compress` (two
    /// passes of [`fast_two_sum`]); the result is nonadjacent, and its largest
    /// component approximates the value to within one ulp.
    pub(crate) fn compress(&self) -> Self {
        let e = &self.0;
        if e.len() < 2 {
            return self.clone();
        }
        // Downward pass: accumulate from the top, setting aside the large parts.
        let mut g = vec![0.0; e.len()];
        let mut bottom = e.len() - 1;
        let mut q = e[bottom];
        for &enow in e[..e.len() - 1].iter().rev() {
            let (qnew, small) = fast_two_sum(q, enow);
            if small != 0.0 {
                g[bottom] = qnew;
                bottom -= 1;
                q = small;
            } else {
                q = qnew;
            }
        }
        // Upward pass: sweep the set-aside parts back up.
        let mut h = Vec::with_capacity(e.len() - bottom);
        for &gnow in &g[bottom + 1..] {
            let (qnew, small) = fast_two_sum(gnow, q);
            if small != 0.0 {
                h.push(small);
            }
            q = qnew;
        }
        if q != 0.0 {
            h.push(q);
        }
        Expansion(h)
    }

    /// The sign of the exact value: the sign of the largest component.
    pub(crate) fn sign(&self) -> Ordering {
        sign_of(&self.0)
    }

    /// An approximation of the value: the floating-point sum of the components.
    #[cfg(test)]
    pub(crate) fn estimate(&self) -> f64 {
        self.0.iter().sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use lune_oracle::predicates::to_rational;
    use num_rational::BigRational;
    use num_traits::{Signed, Zero};
    use proptest::prelude::*;

    fn value(e: &Expansion) -> BigRational {
        e.components()
            .iter()
            .fold(BigRational::zero(), |acc, &c| acc + to_rational(c))
    }

    fn q(a: f64) -> BigRational {
        to_rational(a)
    }

    /// The lowest set bit exponent and the top exponent, for the nonoverlapping check.
    fn bit_range(c: f64) -> (i32, i32) {
        let bits = c.to_bits();
        let exp = ((bits >> 52) & 0x7ff) as i32;
        let man = bits & ((1u64 << 52) - 1);
        let (m, e) = if exp == 0 {
            (man, -1074)
        } else {
            (man | (1 << 52), exp - 1075)
        };
        let low = e + m.trailing_zeros() as i32;
        let high = e + 63 - m.leading_zeros() as i32;
        (low, high)
    }

    /// The invariants of the representation: no zero, increasing magnitude, nonoverlapping.
    fn well_formed(e: &Expansion) -> bool {
        let c = e.components();
        c.iter().all(|&x| x != 0.0 && x.is_finite())
            && c.windows(2).all(|w| bit_range(w[0]).1 < bit_range(w[1]).0)
    }

    /// Floats with widely spread exponents, the cases where exactness is hard.
    fn spread() -> impl Strategy<Value = f64> {
        (any::<i64>(), -300i32..300).prop_map(|(m, e)| (m >> 11) as f64 * 2f64.powi(e))
    }

    #[test]
    fn two_sum_cancels_catastrophically() {
        let (x, y) = two_sum(1.0, 1e-30);
        assert_eq!((x, y), (1.0, 1e-30));
        let (x, y) = two_diff(1e16 + 2.0, 1e16);
        assert_eq!((x, y), (2.0, 0.0));
        let (x, y) = fast_two_sum(2f64.powi(60), 1.0);
        assert_eq!((x, y), (2f64.powi(60), 1.0));
    }

    #[test]
    fn two_product_of_odd_halves() {
        // (2^27+1)^2 = 2^54 + 2^28 + 1: the last 1 is the rounding error.
        let a = 134_217_729.0;
        for (x, y) in [
            two_product_fma(a, a),
            two_product_dekker(a, a),
            two_product(a, a),
        ] {
            assert_eq!(x, 2f64.powi(54) + 2f64.powi(28));
            assert_eq!(y, 1.0);
        }
    }

    #[test]
    fn compress_of_zero_and_one_component() {
        assert_eq!(Expansion::zero().compress(), Expansion::zero());
        assert_eq!(Expansion::from_f64(3.0).compress().components(), &[3.0]);
        assert_eq!(Expansion::zero().sign(), Ordering::Equal);
        assert_eq!(Expansion::diff(1.0, 1.0), Expansion::zero());
    }

    #[test]
    fn sign_follows_the_largest_component() {
        // 2^100 - 1 is positive although the small component is negative.
        let e = Expansion::from_f64(2f64.powi(100)).grow(-1.0);
        assert_eq!(e.sign(), Ordering::Greater);
        assert_eq!(e.components().len(), 2);
        assert_eq!(e.neg().sign(), Ordering::Less);
    }

    proptest! {
        #[test]
        fn two_sum_two_diff_two_product_are_exact(a in spread(), b in spread()) {
            let (x, y) = two_sum(a, b);
            prop_assert_eq!(q(x) + q(y), q(a) + q(b));
            prop_assert_eq!(x, a + b);
            let (x, y) = two_diff(a, b);
            prop_assert_eq!(q(x) + q(y), q(a) - q(b));
            let (x, y) = two_product_fma(a, b);
            prop_assert_eq!(q(x) + q(y), q(a) * q(b));
            let (x2, y2) = two_product_dekker(a, b);
            prop_assert_eq!((x2, y2), (x, y));
            let (lo, hi) = if a.abs() >= b.abs() { (b, a) } else { (a, b) };
            let (x, y) = fast_two_sum(hi, lo);
            prop_assert_eq!(q(x) + q(y), q(a) + q(b));
        }

        #[test]
        fn expansion_arithmetic_is_exact(
            xs in prop::collection::vec(spread(), 1..8),
            ys in prop::collection::vec(spread(), 1..8),
            s in spread(),
        ) {
            // Build expansions as exact sums of random floats.
            let build = |v: &[f64]| v.iter().fold(Expansion::zero(), |e, &x| e.grow(x));
            let sum_q = |v: &[f64]| v.iter().fold(BigRational::zero(), |acc, &x| acc + q(x));
            let (e, f) = (build(&xs), build(&ys));
            let (eq, fq) = (sum_q(&xs), sum_q(&ys));
            prop_assert!(well_formed(&e) && well_formed(&f));
            prop_assert_eq!(value(&e), eq.clone());

            let sum = e.add(&f);
            prop_assert!(well_formed(&sum));
            prop_assert_eq!(value(&sum), &eq + &fq);
            let diff = e.sub(&f);
            prop_assert_eq!(value(&diff), &eq - &fq);
            let scaled = e.scale(s);
            prop_assert!(well_formed(&scaled));
            prop_assert_eq!(value(&scaled), &eq * q(s));
            let prod = e.mul(&f);
            prop_assert!(well_formed(&prod));
            prop_assert_eq!(value(&prod), &eq * &fq);
            let compressed = sum.compress();
            prop_assert!(well_formed(&compressed));
            prop_assert_eq!(value(&compressed), &eq + &fq);

            let expected_sign = (&eq - &fq).signum();
            let sign = if expected_sign.is_positive() {
                Ordering::Greater
            } else if expected_sign.is_negative() {
                Ordering::Less
            } else {
                Ordering::Equal
            };
            prop_assert_eq!(diff.sign(), sign);
            // The stack expansions compute the same exact values, without allocation.
            let stack = |v: &[f64]| -> Stack<8> {
                v.iter().fold(Stack::<8>::from_pair(0.0, 0.0), |acc, &x| {
                    let t: Stack<16> = acc.add(&Stack::<2>::from_pair(x, 0.0));
                    let mut r = Stack::<8>::from_pair(0.0, 0.0);
                    r.c[..t.n].copy_from_slice(t.components());
                    r.n = t.n;
                    r
                })
            };
            let exact = |x: &Expansion| -> Result<BigRational, TestCaseError> {
                prop_assert!(well_formed(x));
                Ok(value(x))
            };
            let (es, fs) = (stack(&xs), stack(&ys));
            prop_assert_eq!(exact(&Expansion::from_stack(&es))?, eq.clone());
            let ssum: Stack<16> = es.add(&fs);
            prop_assert_eq!(exact(&Expansion::from_stack(&ssum))?, &eq + &fq);
            let sdiff: Stack<16> = es.sub(&fs);
            prop_assert_eq!(exact(&Expansion::from_stack(&sdiff))?, &eq - &fq);
            let sscaled: Stack<16> = es.scale(s);
            prop_assert_eq!(exact(&Expansion::from_stack(&sscaled))?, &eq * q(s));
            let sprod: Stack<128> = es.mul(&fs);
            prop_assert_eq!(exact(&Expansion::from_stack(&sprod))?, &eq * &fq);
            prop_assert_eq!(sdiff.sign(), sign);
            prop_assert_eq!(sprod.sign(), (&eq * &fq).cmp(&BigRational::zero()));
            // The estimate of a compressed expansion is within 2 ulps of the value.
            let est = compressed.estimate();
            let err = (q(est) - (&eq + &fq)).abs();
            prop_assert!(err <= q(est.abs()) * q(4.0 * EPSILON));
        }
    }
}
