//! Exact signed integers for the *dyadic* last stage of every predicate:
//! the stage that runs when a call's arguments lie outside the fast domain
//! of [`crate::domain`] (where the expansion stages could overflow or lose
//! an error term to underflow), and the last stage of
//! [`crate::compare_distance_sum`] on every input.
//!
//! Every finite `f64` is a dyadic value `±m · 2^e` (`m < 2^53`,
//! `-1074 ≤ e ≤ 971`). Shifting a set of such values to their common lowest
//! exponent `e₀` turns each into the integer `±m · 2^(e - e₀)`, exactly, and
//! a polynomial with integer coefficients that is homogeneous of degree `d`
//! gets multiplied by `2^(-d·e₀) > 0`: its sign is that of the same
//! polynomial on the integers. The integers here have at most
//! `53 + 971 + 1074 = 2098` bits, their degree-6 products (the circumradius
//! test) about 12,600: sign-magnitude with little-endian `u64` limbs,
//! schoolbook multiplication, nothing can overflow or underflow. `β` in the
//! beta predicates is converted with its own unit (`β = n·2^e`), and the
//! power of two moved to the side where it is an integer factor.
//!
//! Only what the predicates need: conversion, `+`, `-`, `×`, shift, sign.
//! Small and slow by design (microseconds a call); it runs only on calls
//! that the filter, the error-free and the integer stages cannot decide and
//! whose arguments lie outside the fast domain.

use core::cmp::Ordering;

/// An exact signed integer. Invariant: `mag` has no most-significant zero
/// limb, and zero is `{ negative: false, mag: [] }`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Int {
    negative: bool,
    mag: Vec<u64>,
}

/// Sign, 53-bit mantissa and exponent of a finite `f64`: `x = ±m · 2^e`
/// (subnormals included, `m = 0` for `±0`).
pub(crate) fn decode(x: f64) -> (bool, u64, i32) {
    debug_assert!(x.is_finite(), "dyadic::decode: {x} is not finite");
    let bits = x.to_bits();
    let negative = bits >> 63 == 1;
    let biased = ((bits >> 52) & 0x7ff) as i32;
    let fraction = bits & ((1u64 << 52) - 1);
    if biased == 0 {
        (negative, fraction, -1074)
    } else {
        (negative, fraction | (1u64 << 52), biased - 1075)
    }
}

/// The least exponent `e₀` over the non-zero values (`0` if all are zero):
/// every value is then an integer multiple of `2^e₀`.
pub(crate) fn lowest_exponent(values: &[f64]) -> i32 {
    values
        .iter()
        .filter(|&&x| x != 0.0)
        .map(|&x| {
            let (_, m, e) = decode(x);
            e + m.trailing_zeros() as i32
        })
        .min()
        .unwrap_or(0)
}

/// The values as exact integers in units of their common lowest exponent
/// (see [`lowest_exponent`]): `out[i] = values[i] / 2^e₀`. A homogeneous
/// polynomial of degree `d` in the values has the sign of the same
/// polynomial in these integers (it is multiplied by `2^(-d·e₀) > 0`).
pub(crate) fn integers<const N: usize>(values: [f64; N]) -> [Int; N] {
    let e0 = lowest_exponent(&values);
    values.map(|x| Int::from_f64(x, e0))
}

impl Int {
    /// Zero.
    pub(crate) fn zero() -> Int {
        Int {
            negative: false,
            mag: Vec::new(),
        }
    }

    fn from_parts(negative: bool, mut mag: Vec<u64>) -> Int {
        while mag.last() == Some(&0) {
            mag.pop();
        }
        let negative = negative && !mag.is_empty();
        Int { negative, mag }
    }

    /// The integer `x / 2^e0`, exactly; `x` must be a multiple of `2^e0`
    /// (see [`lowest_exponent`]).
    pub(crate) fn from_f64(x: f64, e0: i32) -> Int {
        let (negative, m, e) = decode(x);
        if m == 0 {
            return Int::zero();
        }
        let tz = m.trailing_zeros() as i32;
        let (m, e) = (m >> tz, e + tz);
        debug_assert!(e >= e0, "dyadic::from_f64: {x} is not a multiple of 2^{e0}");
        Int::from_parts(negative, vec![m]).shl((e - e0) as u32)
    }

    /// `self · 2^k`.
    pub(crate) fn shl(&self, k: u32) -> Int {
        if self.mag.is_empty() {
            return Int::zero();
        }
        let (limbs, bits) = ((k / 64) as usize, k % 64);
        let mut mag = vec![0u64; limbs];
        mag.reserve(self.mag.len() + 1);
        if bits == 0 {
            mag.extend_from_slice(&self.mag);
        } else {
            let mut carry = 0u64;
            for &w in &self.mag {
                mag.push(w << bits | carry);
                carry = w >> (64 - bits);
            }
            mag.push(carry);
        }
        Int::from_parts(self.negative, mag)
    }

    /// The sign: `Less` for negative, `Equal` for zero, `Greater` for positive.
    pub(crate) fn sign(&self) -> Ordering {
        match (self.mag.is_empty(), self.negative) {
            (true, _) => Ordering::Equal,
            (false, true) => Ordering::Less,
            (false, false) => Ordering::Greater,
        }
    }

    /// `self + other`.
    pub(crate) fn add(&self, other: &Int) -> Int {
        if self.negative == other.negative {
            return Int::from_parts(self.negative, mag_add(&self.mag, &other.mag));
        }
        // Opposite signs: subtract the smaller magnitude from the larger.
        match mag_cmp(&self.mag, &other.mag) {
            Ordering::Equal => Int::zero(),
            Ordering::Greater => Int::from_parts(self.negative, mag_sub(&self.mag, &other.mag)),
            Ordering::Less => Int::from_parts(other.negative, mag_sub(&other.mag, &self.mag)),
        }
    }

    /// `-self`.
    pub(crate) fn neg(&self) -> Int {
        Int::from_parts(!self.negative, self.mag.clone())
    }

    /// `self - other`.
    pub(crate) fn sub(&self, other: &Int) -> Int {
        self.add(&other.neg())
    }

    /// `self · other` (schoolbook).
    pub(crate) fn mul(&self, other: &Int) -> Int {
        if self.mag.is_empty() || other.mag.is_empty() {
            return Int::zero();
        }
        let mut mag = vec![0u64; self.mag.len() + other.mag.len()];
        for (i, &a) in self.mag.iter().enumerate() {
            let mut carry = 0u128;
            for (j, &b) in other.mag.iter().enumerate() {
                // a·b + mag + carry < 2^128: (2^64-1)² + 2(2^64-1) = 2^128 - 1.
                let t = u128::from(a) * u128::from(b) + u128::from(mag[i + j]) + carry;
                mag[i + j] = t as u64;
                carry = t >> 64;
            }
            mag[i + other.mag.len()] = carry as u64;
        }
        Int::from_parts(self.negative != other.negative, mag)
    }
}

fn mag_cmp(a: &[u64], b: &[u64]) -> Ordering {
    a.len()
        .cmp(&b.len())
        .then_with(|| a.iter().rev().cmp(b.iter().rev()))
}

fn mag_add(a: &[u64], b: &[u64]) -> Vec<u64> {
    let (long, short) = if a.len() >= b.len() { (a, b) } else { (b, a) };
    let mut out = Vec::with_capacity(long.len() + 1);
    let mut carry = false;
    for (i, &x) in long.iter().enumerate() {
        let y = short.get(i).copied().unwrap_or(0);
        let (s, c1) = x.overflowing_add(y);
        let (s, c2) = s.overflowing_add(u64::from(carry));
        out.push(s);
        carry = c1 || c2;
    }
    out.push(u64::from(carry));
    out
}

/// `a - b` for `|a| ≥ |b|`.
fn mag_sub(a: &[u64], b: &[u64]) -> Vec<u64> {
    debug_assert!(mag_cmp(a, b) != Ordering::Less);
    let mut out = Vec::with_capacity(a.len());
    let mut borrow = false;
    for (i, &x) in a.iter().enumerate() {
        let y = b.get(i).copied().unwrap_or(0);
        let (d, b1) = x.overflowing_sub(y);
        let (d, b2) = d.overflowing_sub(u64::from(borrow));
        out.push(d);
        borrow = b1 || b2;
    }
    debug_assert!(!borrow, "mag_sub: |a| < |b|");
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_bigint::BigInt;
    use proptest::prelude::*;

    fn to_big(x: &Int) -> BigInt {
        let mut v = BigInt::from(0);
        for &w in x.mag.iter().rev() {
            v = (v << 64usize) + BigInt::from(w);
        }
        if x.negative {
            -v
        } else {
            v
        }
    }

    fn from_i128(x: i128) -> Int {
        let m = x.unsigned_abs();
        Int::from_parts(x < 0, vec![m as u64, (m >> 64) as u64])
    }

    #[test]
    fn decode_and_lowest_exponent() {
        assert_eq!(decode(1.0), (false, 1 << 52, -52));
        assert_eq!(decode(-0.0), (true, 0, -1074));
        assert_eq!(decode(f64::from_bits(1)), (false, 1, -1074));
        assert_eq!(lowest_exponent(&[0.75, 8.0, 0.0]), -2);
        assert_eq!(lowest_exponent(&[0.0, -0.0]), 0);
        assert_eq!(lowest_exponent(&[f64::MAX, f64::from_bits(1)]), -1074);
    }

    #[test]
    fn from_f64_is_exact_at_the_extremes() {
        let e0 = lowest_exponent(&[f64::MAX, f64::from_bits(1)]);
        let big = Int::from_f64(f64::MAX, e0);
        let want = ((BigInt::from(1) << 53usize) - 1) << (971 + 1074) as usize;
        assert_eq!(to_big(&big), want);
        assert_eq!(
            to_big(&Int::from_f64(-f64::from_bits(1), e0)),
            BigInt::from(-1)
        );
        assert_eq!(to_big(&Int::from_f64(-6.0, -1)), BigInt::from(-12));
        assert_eq!(Int::from_f64(-0.0, 0), Int::zero());
        assert_eq!(Int::from_f64(0.0, 3).sign(), Ordering::Equal);
    }

    #[test]
    fn carries_and_borrows_across_limbs() {
        let max = Int::from_parts(false, vec![u64::MAX, u64::MAX]);
        let one = from_i128(1);
        let s = max.add(&one);
        assert_eq!(s.mag, vec![0, 0, 1]);
        assert_eq!(s.sub(&one), max);
        assert_eq!(one.sub(&s).add(&max), from_i128(0).sub(&Int::zero()));
        assert_eq!(max.sub(&max), Int::zero());
        assert_eq!(max.sub(&max).sign(), Ordering::Equal);
        let sq = max.mul(&max);
        assert_eq!(to_big(&sq), to_big(&max) * to_big(&max));
        assert_eq!(one.neg().mul(&one.neg()), one);
    }

    proptest! {
        #[test]
        fn ring_operations_match_num_bigint(a in any::<i128>(), b in any::<i128>(), k in 0u32..200) {
            let (x, y) = (from_i128(a), from_i128(b));
            let (bx, by) = (BigInt::from(a), BigInt::from(b));
            prop_assert_eq!(to_big(&x.add(&y)), &bx + &by);
            prop_assert_eq!(to_big(&x.sub(&y)), &bx - &by);
            prop_assert_eq!(to_big(&x.mul(&y)), &bx * &by);
            prop_assert_eq!(to_big(&x.mul(&y).mul(&x)), &bx * &by * &bx);
            prop_assert_eq!(to_big(&x.shl(k)), &bx << k as usize);
            prop_assert_eq!(x.sign(), bx.sign().cmp(&num_bigint::Sign::NoSign));
        }

        #[test]
        fn from_f64_matches_the_oracle(x in any::<f64>().prop_filter("finite", |x| x.is_finite()), s in 0i32..40) {
            let e0 = lowest_exponent(&[x]) - s;
            let want = lune_oracle::predicates::to_rational(x)
                * num_rational::BigRational::from_integer(BigInt::from(2).pow((-e0).max(0) as u32))
                / num_rational::BigRational::from_integer(BigInt::from(2).pow(e0.max(0) as u32));
            prop_assert!(want.is_integer());
            prop_assert_eq!(to_big(&Int::from_f64(x, e0)), want.to_integer());
        }
    }
}
