//! The fast domain: the inputs on which every stage of every predicate,
//! the expansion stages included, is exact; and the exact power-of-two
//! rescaling that moves a point set into it.
//!
//! Every predicate of this crate is exact for **every finite `f64` input**,
//! inside this domain or not: the filters are sound on all finite input
//! (overflow makes them abstain, underflow is covered by an absolute term of
//! their bound), and in front of each expansion stage (and of `robust`) a
//! per-call test ([`in_domain`] on the call's own arguments) sends the calls
//! outside the domain to the *dyadic* last stage instead: the same
//! polynomial on the arguments as exact integers in units of their common
//! lowest bit (arbitrary precision; it cannot overflow or underflow). The
//! domain is where the fast stages apply, which is why the triangulation
//! rescales a set into it whenever a power of two fits.
//!
//! # The criterion
//! Expansion arithmetic (and the floating-point filters in front of it) is
//! exact as long as no intermediate overflows and no rounding error is lost
//! to underflow. For a set of coordinates, let
//! * `G` be the smallest exponent of a lowest set bit: every coordinate is an
//!   integer multiple of `2^G` (zeros are ignored);
//! * `H` the smallest integer with `|x| < 2^H` for every coordinate.
//!
//! A predicate of degree `d` multiplies at most `d` coordinate differences,
//! so every intermediate value and every error term of its evaluation is an
//! integer multiple of `2^(d·G)` (sums, differences and rounding errors of
//! multiples of `2^k` are multiples of `2^k`; products multiply the grids).
//! **No underflow** can hurt when `d·G ≥ -1074`: every multiple of `2^-1074`
//! below `2^-1022` is a subnormal `f64`, so tiny results are exact, and
//! above `2^-1022` rounding is relative as usual. **No overflow** happens
//! when `d·(H + 1) + 36 ≤ 1022`: differences are below `2^(H+1)`, a degree-`d`
//! polynomial of ours has at most 64 terms of size `2^(d(H+1))` (6 bits),
//! Dekker's splitter multiplies by `2^27 + 1` (28 bits), and two-sums need
//! one more bit of headroom. Hence, for degree `d`,
//!
//! ```text
//! G ≥ lowest_exponent(d)  = ⌈-1074 / d⌉
//! H ≤ highest_exponent(d) = ⌊986 / d⌋ - 1
//! ```
//!
//! | degree | lowest `G` | highest `H` | span `H - G` | predicates |
//! |---|---|---|---|---|
//! | 2 | -537 | 492 | 1029 | orient2d, compare_distance, compare_lengths, compare_distance_to, diametral_side, lune_side, angle_sign |
//! | 4 | -268 | 245 | 513 | in_circle, in_circle_perturbed, beta_lune_side |
//! | 6 | -179 | 163 | 342 | compare_circumradius, beta_circle_side |
//!
//! The beta predicates multiply by `β` (`β ≥ 1` is a multiple of `2^-52`) and
//! `β²`; with `β ≤ MAX_BETA = 2^64` their extra factor fits in the slack of
//! the degree they are listed under (`docs/predicates.md` gives the numbers).
//! Scaling every coordinate by `2^s` multiplies a homogeneous predicate of
//! degree `d` by `2^(d·s) > 0`, so its sign is unchanged: rescaling is free of
//! error, and [`Scale::for_points`] finds such an `s` whenever the span
//! `H - G` fits the degree (and returns the identity otherwise).
//!
//! # Outside the domain
//! A call whose arguments fail the test (a set spanning more binary orders
//! than the table allows, `1e-200` beside `1e200`, or subnormal and huge
//! coordinates in one call) still runs the filter, the error-free stage and
//! the integer stage (sound on every finite input, `docs/predicates.md`);
//! only the expansion stage is replaced by the dyadic one. Typical inputs
//! never get there, and pay nothing for it.
//!
//! Orientation and in-circle (through `robust`) are covered by the same
//! argument: Shewchuk's filters and stages also need only "no overflow, no
//! underflow", and their degrees are 2 and 4.

use crate::point::Point;
use core::fmt;

/// The highest degree of any lune predicate: 6, for
/// [`compare_circumradius`](crate::compare_circumradius) (and
/// [`beta_circle_side`](crate::beta_circle_side), degree 4 times `β²`).
/// A point set inside the domain for `MAX_DEGREE` is inside it for every predicate.
pub const MAX_DEGREE: u32 = 6;

/// The largest `β` for which the beta predicates are exact in their domain: `2^64`.
pub const MAX_BETA: f64 = 18_446_744_073_709_551_616.0;

/// `⌈-1074 / degree⌉`: the smallest allowed lowest-bit exponent `G`.
pub const fn lowest_exponent(degree: u32) -> i32 {
    // Integer division truncates toward zero, which is the ceiling for negatives.
    -1074 / degree as i32
}

/// `⌊986 / degree⌋ - 1`: the largest allowed magnitude exponent `H` (`|x| < 2^H`).
pub const fn highest_exponent(degree: u32) -> i32 {
    986 / degree as i32 - 1
}

/// Why [`Scale::for_points`] cannot compute a scale: a non-finite
/// coordinate, or a degree no predicate has. (Every finite point set has a
/// scale; the predicates are exact on every finite input.)
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum DomainError {
    /// A coordinate is NaN or infinite.
    NotFinite {
        /// Index of the offending point in the slice.
        index: usize,
    },
    /// The degree is 0 or larger than [`MAX_DEGREE`].
    UnsupportedDegree {
        /// The degree asked for.
        degree: u32,
    },
}

impl fmt::Display for DomainError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            DomainError::NotFinite { index } => {
                write!(f, "point {index} has a non-finite coordinate")
            }
            DomainError::UnsupportedDegree { degree } => {
                write!(f, "predicate degree {degree} is not in 1..={MAX_DEGREE}")
            }
        }
    }
}

impl std::error::Error for DomainError {}

/// `(G, H)` of one non-zero finite value: it is an odd multiple of `2^G`, and
/// `2^(H-1) ≤ |x| < 2^H` (subnormals included). The domain of a point set is read off the
/// smallest `G` and the largest `H` of its coordinates.
///
/// # Example
/// ```
/// use lune_predicates::domain::exponents;
/// assert_eq!(exponents(1.0), (0, 1));
/// assert_eq!(exponents(-0.75), (-2, 0));
/// assert_eq!(exponents(f64::from_bits(1)), (-1074, -1073));
/// ```
pub fn exponents(x: f64) -> (i32, i32) {
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    let fraction = bits & ((1u64 << 52) - 1);
    let (m, e) = if biased == 0 {
        (fraction, -1074)
    } else {
        (fraction | (1u64 << 52), biased - 1075)
    };
    let low = e + m.trailing_zeros() as i32;
    let high = e + 64 - m.leading_zeros() as i32;
    (low, high)
}

/// `(G, H)` over all non-zero coordinates, `None` if all are zero.
fn span(points: &[Point]) -> Result<Option<(i32, i32)>, DomainError> {
    let mut acc: Option<(i32, i32)> = None;
    for (index, p) in points.iter().enumerate() {
        if !p.is_finite() {
            return Err(DomainError::NotFinite { index });
        }
        for c in [p.x, p.y] {
            if c != 0.0 {
                let (lo, hi) = exponents(c);
                acc = Some(match acc {
                    None => (lo, hi),
                    Some((g, h)) => (g.min(lo), h.max(hi)),
                });
            }
        }
    }
    Ok(acc)
}

/// `2^s` as an `f64`, for `-1022 ≤ s ≤ 1023` (exact).
fn pow2(s: i32) -> f64 {
    debug_assert!((-1022..=1023).contains(&s));
    f64::from_bits(((s + 1023) as u64) << 52)
}

/// `x · 2^k` for `-1023 ≤ k ≤ 1023`, in two steps when `2^k` is not a normal
/// `f64` (`2^-1023`): each step is exact whenever the intermediate and the
/// result are representable without rounding, as they are for coordinates
/// of a set [`Scale::for_points`] was computed for.
fn scale_by(x: f64, k: i32) -> f64 {
    if k == 0 {
        x
    } else if (-1022..=1023).contains(&k) {
        x * pow2(k)
    } else {
        x * pow2(k / 2) * pow2(k - k / 2)
    }
}

/// Whether these points lie in the *fast domain* of the predicates of degree
/// at most `degree` as they are (`G ≥ lowest_exponent(degree)` and
/// `H ≤ highest_exponent(degree)`, module docs): there, every stage of every
/// such predicate is exact, the expansion stages included. Outside it the
/// predicates are exact too, through their dyadic last stage (module docs,
/// "Outside the domain"). `false` for a non-finite coordinate or a degree
/// outside `1..=MAX_DEGREE`.
pub fn in_domain(points: &[Point], degree: u32) -> bool {
    (1..=MAX_DEGREE).contains(&degree)
        && points.iter().all(|p| p.is_finite())
        && fits(points.iter().flat_map(|p| [p.x, p.y]), degree)
}

/// Whether the values (finite, as a predicate's arguments are) lie in the
/// fast domain of degree `degree`: every non-zero one a multiple of
/// `2^lowest_exponent(degree)` and below `2^highest_exponent(degree)` in
/// magnitude. The per-call test in front of every expansion stage (and of
/// `robust`): a few integer operations per value, on the slow path only.
///
/// A value of magnitude at least `2^(lowest + 52)` is a normal `f64` whose
/// last significand bit is worth at least `2^lowest`, so its lowest set bit
/// passes; for such values (all but tiny ones) the test is two comparisons,
/// and only smaller non-zero ones have their exponents read.
#[inline]
pub(crate) fn fits(values: impl IntoIterator<Item = f64>, degree: u32) -> bool {
    let (g_min, h_max) = (lowest_exponent(degree), highest_exponent(degree));
    // 2^(g_min + 52) and 2^h_max are normal for every degree in 1..=MAX_DEGREE.
    let low = f64::from_bits(((g_min + 52 + 1023) as u64) << 52);
    let high = f64::from_bits(((h_max + 1023) as u64) << 52);
    values.into_iter().all(|x| {
        let a = x.abs();
        if a >= low {
            a < high
        } else if a == 0.0 {
            true
        } else {
            let (lo, hi) = exponents(x);
            lo >= g_min && hi <= h_max
        }
    })
}

/// An exact rescaling by a power of two, `p ↦ 2^exponent · p`.
///
/// Obtained from [`Scale::for_points`]; every lune predicate gives the same
/// answer on scaled points as the exact predicate on the original ones (each
/// is a homogeneous polynomial sign; the predicates with a given radius need
/// the radius scaled too, [`Scale::apply_value`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct Scale {
    exponent: i32,
}

impl Scale {
    /// No rescaling.
    pub const IDENTITY: Scale = Scale { exponent: 0 };

    /// The scale that brings `points` inside the fast domain of degree
    /// `degree`: the identity when they are inside already, else the power
    /// of two that brings the largest magnitude just below `2^1`, or as near
    /// to that as the domain allows (the middle of the domain, where
    /// constructions from the points, such as circumcentres, have room on
    /// both sides). When the coordinates span more binary orders of
    /// magnitude than the domain holds (`H - G` above the table's span, e.g.
    /// `1e-200` beside `1e200`), no power of two brings them all inside and
    /// the scale is the identity: the predicates are exact on such sets too
    /// (their dyadic last stage, module docs), and the identity keeps every
    /// coordinate as given and the bulk of a set with a few far outliers in
    /// the fast domain (a scale centred between the extremes would push the
    /// bulk out).
    ///
    /// # Errors
    /// [`DomainError::NotFinite`] for a NaN or infinite coordinate,
    /// [`DomainError::UnsupportedDegree`] for a degree outside `1..=MAX_DEGREE`.
    /// Every finite point set has a scale.
    ///
    /// # Complexity
    /// One pass over the coordinates, O(n).
    ///
    /// # Example
    /// ```
    /// use lune_predicates::{domain::{Scale, MAX_DEGREE}, Point};
    /// let pts = [Point::new(1e-300, 0.0), Point::new(0.0, 3e-300)];
    /// let s = Scale::for_points(&pts, MAX_DEGREE).unwrap();
    /// assert!(!s.is_identity());
    /// assert_eq!(s.invert(s.apply(pts[0])), pts[0]);
    /// // Too wide for any power of two: the identity, and still exact predicates.
    /// let wide = [Point::new(1e-200, 0.0), Point::new(1e200, 0.0)];
    /// assert!(Scale::for_points(&wide, MAX_DEGREE).unwrap().is_identity());
    /// ```
    pub fn for_points(points: &[Point], degree: u32) -> Result<Scale, DomainError> {
        if degree == 0 || degree > MAX_DEGREE {
            return Err(DomainError::UnsupportedDegree { degree });
        }
        let Some((g, h)) = span(points)? else {
            return Ok(Scale::IDENTITY);
        };
        let (g_min, h_max) = (lowest_exponent(degree), highest_exponent(degree));
        if h - g > h_max - g_min {
            return Ok(Scale::IDENTITY);
        }
        // The points times 2^k are inside iff k_lo <= k <= k_hi.
        let (k_lo, k_hi) = (g_min - g, h_max - h);
        let exponent = if (k_lo..=k_hi).contains(&0) {
            0
        } else {
            (1 - h).clamp(k_lo.max(-1022), k_hi.min(1023))
        };
        debug_assert!(
            (k_lo..=k_hi).contains(&exponent),
            "rescaling exponent {exponent} moves the points inside the domain"
        );
        Ok(Scale { exponent })
    }

    /// The scale `2^exponent` itself (exponents outside what
    /// [`Scale::for_points`] can return are clamped to `-1022..=1023`).
    pub fn from_exponent(exponent: i32) -> Scale {
        Scale {
            exponent: exponent.clamp(-1022, 1023),
        }
    }

    /// The exponent `s` of the factor `2^s`.
    pub fn exponent(self) -> i32 {
        self.exponent
    }

    /// Whether this is the identity (`s = 0`).
    pub fn is_identity(self) -> bool {
        self.exponent == 0
    }

    /// Multiplies one value by `2^s`; exact for the coordinates of the set
    /// the scale was computed for (they stay inside the domain).
    pub fn apply_value(self, x: f64) -> f64 {
        scale_by(x, self.exponent)
    }

    /// Divides one value by `2^s`; exact for values that [`Scale::apply_value`]
    /// produced. For other values (e.g. a circumcentre constructed from
    /// scaled points) it is one correctly rounded operation.
    pub fn invert_value(self, x: f64) -> f64 {
        scale_by(x, -self.exponent)
    }

    /// The point scaled by `2^s`.
    pub fn apply(self, p: Point) -> Point {
        Point::new(self.apply_value(p.x), self.apply_value(p.y))
    }

    /// The point scaled back by `2^-s` (see [`Scale::invert_value`]).
    pub fn invert(self, p: Point) -> Point {
        Point::new(self.invert_value(p.x), self.invert_value(p.y))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exponents_of_powers_and_subnormals() {
        assert_eq!(exponents(1.0), (0, 1));
        assert_eq!(exponents(0.75), (-2, 0));
        assert_eq!(exponents(-6.0), (1, 3));
        assert_eq!(exponents(f64::from_bits(1)), (-1074, -1073));
        assert_eq!(exponents(f64::MAX), (971, 1024));
    }

    #[test]
    fn limits_per_degree() {
        assert_eq!((lowest_exponent(2), highest_exponent(2)), (-537, 492));
        assert_eq!((lowest_exponent(4), highest_exponent(4)), (-268, 245));
        assert_eq!((lowest_exponent(6), highest_exponent(6)), (-179, 163));
        for d in 1..=MAX_DEGREE {
            assert!(d as i32 * lowest_exponent(d) >= -1074);
            assert!(d as i32 * (highest_exponent(d) + 1) + 36 <= 1022);
        }
    }

    #[test]
    fn unit_square_is_inside() {
        let pts = [
            Point::new(0., 0.),
            Point::new(1., 0.),
            Point::new(0.5, 0.25),
        ];
        assert_eq!(Scale::for_points(&pts, MAX_DEGREE), Ok(Scale::IDENTITY));
        assert!(in_domain(&pts, 6));
        assert_eq!(Scale::for_points(&[], 6), Ok(Scale::IDENTITY));
        assert_eq!(
            Scale::for_points(&[Point::new(0., -0.)], 6),
            Ok(Scale::IDENTITY)
        );
    }

    #[test]
    fn errors_are_typed() {
        let nan = [Point::new(0., 0.), Point::new(f64::NAN, 1.)];
        assert_eq!(
            Scale::for_points(&nan, 2),
            Err(DomainError::NotFinite { index: 1 })
        );
        assert_eq!(
            Scale::for_points(&[], 0),
            Err(DomainError::UnsupportedDegree { degree: 0 })
        );
        assert_eq!(
            Scale::for_points(&[], 7),
            Err(DomainError::UnsupportedDegree { degree: 7 })
        );
    }

    /// Issue 19 item 1: no finite set is refused; a set no power of two fits
    /// keeps its coordinates (the identity), and `in_domain` says it is
    /// outside the fast domain.
    #[test]
    fn a_span_wider_than_the_domain_keeps_the_identity() {
        for wide in [
            [Point::new(1e150, 0.), Point::new(1e-300, 0.)],
            [Point::new(0., 1.7976931348623157e308), Point::new(1., 0.)],
            [Point::new(1e-90, 1.), Point::new(1., 0.)],
            [Point::new(f64::from_bits(1), 0.), Point::new(f64::MAX, 0.)],
        ] {
            assert_eq!(Scale::for_points(&wide, 6), Ok(Scale::IDENTITY), "{wide:?}");
            assert!(!in_domain(&wide, 6), "{wide:?}");
        }
        // Too wide for degree 6, inside the degree-2 domain as it is.
        let pts = [Point::new(2f64.powi(400), 0.), Point::new(1., 0.)];
        assert!(Scale::for_points(&pts, 6).unwrap().is_identity());
        assert!(!in_domain(&pts, 6) && in_domain(&pts, 2));
        // Too wide for degree 6, rescaled for degree 2.
        let pts = [Point::new(2f64.powi(600), 0.), Point::new(1., 0.)];
        assert!(Scale::for_points(&pts, 6).unwrap().is_identity());
        assert!(!Scale::for_points(&pts, 2).unwrap().is_identity());
    }

    /// The comparison shortcut of `fits` agrees with the exponent test.
    #[test]
    fn fits_shortcut_agrees_with_the_exponents() {
        for d in 1..=MAX_DEGREE {
            let (g, h) = (lowest_exponent(d), highest_exponent(d));
            let slow = |x: f64| {
                x == 0.0 || {
                    let (lo, hi) = exponents(x);
                    lo >= g && hi <= h
                }
            };
            let mut v = vec![
                0.0,
                -0.0,
                f64::MAX,
                f64::MIN_POSITIVE,
                f64::from_bits(1),
                0.1,
                1e-100,
            ];
            for e in -1074..=1023 {
                let p = if e >= -1022 {
                    f64::from_bits(((e + 1023) as u64) << 52)
                } else {
                    f64::from_bits(1 << (e + 1074))
                };
                v.extend([
                    p,
                    -p,
                    p * 1.5,
                    p * (1.0 + f64::EPSILON),
                    p * 0.75,
                    (p * 3.0) / 7.0,
                ]);
            }
            for x in v.into_iter().filter(|x| x.is_finite()) {
                assert_eq!(fits([x], d), slow(x), "degree {d}, {x:e}");
            }
            assert!(!fits([f64::INFINITY], d) && !fits([f64::NAN], d));
        }
    }

    #[test]
    fn fits_matches_the_table() {
        assert!(fits([0.0, -0.0, 1.0, 2f64.powi(162), 2f64.powi(-179)], 6));
        assert!(!fits([2f64.powi(163)], 6));
        assert!(!fits([2f64.powi(-180)], 6));
        assert!(fits([2f64.powi(-180)], 4));
        assert!(!fits([f64::from_bits(1)], 2));
        assert!(!in_domain(&[Point::new(f64::NAN, 0.)], 2));
        assert!(!in_domain(&[], 0));
    }
}
