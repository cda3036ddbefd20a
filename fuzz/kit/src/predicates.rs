//! The `predicates` target: every lune predicate against its exact-rational
//! definition (`lune_oracle::predicates`), on inputs built to sit on or a few
//! ulps off a degenerate configuration, and on coordinates whose exponents
//! spread over the whole `f64` range.
//!
//! # Property
//! For a decoded case (predicate, points, β, radius):
//! 1. `domain::Scale::for_points` on the points (and the radius, for
//!    `compare_distance_to`) at the predicate's degree gives a scale `s` for
//!    every finite case; scaling must be exact (`s.invert(s.apply(p)) == p`)
//!    and land inside the domain, unless the span (recomputed here
//!    independently from the bits) exceeds what the domain allows, and then
//!    `s` must be the identity (issue 19 item 1: the predicates are exact
//!    outside the domain too).
//! 2. The predicate on the scaled points equals the oracle's sign on the
//!    ORIGINAL points (sign invariance under positive power-of-two scaling is
//!    part of what is tested).
//! 3. Each derived predicate's filter stage, when it answers, and its exact
//!    stage (`lune_predicates::stages`) agree with the oracle too; so do the
//!    stages that may decline, whenever they answer: the error-free stage of
//!    every predicate, `in_circle`'s filter, and the integer stages
//!    (`in_circle`, `compare_lengths`, the dot product).
//! 4. `in_circle_perturbed` (distinct points) equals the oracle's perturbed
//!    sign, agrees with `in_circle` off ties, and is never `On` for a
//!    non-collinear `a, b, c`.

use crate::bytes::{circle65, pow2, spread_coordinate, ulps, Bytes, Frame};
use crate::print::{f64_lit, points_lit, test_fn};
use core::cmp::Ordering;
use lune_oracle::predicates as oracle;
use lune_predicates::domain::{self, Scale, MAX_BETA};
use lune_predicates::{self as lp, stages, CircleSide, Orientation, Point};

/// The predicates under test.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pred {
    /// `orient2d(a, b, c)`.
    Orient2d,
    /// `in_circle(a, b, c, d)`.
    InCircle,
    /// `in_circle_perturbed(a, b, c, d)`.
    InCirclePerturbed,
    /// `compare_distance(p, q, r)`.
    CompareDistance,
    /// `compare_lengths(a, b, c, d)`.
    CompareLengths,
    /// `diametral_side(p, q, r)`.
    DiametralSide,
    /// `angle_sign(p, a, b)`.
    AngleSign,
    /// `lune_side(p, q, r)`.
    LuneSide,
    /// `beta_lune_side(p, q, r, β)`.
    BetaLuneSide,
    /// `beta_circle_side(p, q, r, β)`.
    BetaCircleSide,
    /// `compare_circumradius(a, b, c, p, q)`.
    CompareCircumradius,
    /// `compare_distance_to(c, r, x)`.
    CompareDistanceTo,
}

impl Pred {
    /// Every predicate, in decoding order.
    pub const ALL: [Pred; 12] = [
        Pred::Orient2d,
        Pred::InCircle,
        Pred::InCirclePerturbed,
        Pred::CompareDistance,
        Pred::CompareLengths,
        Pred::DiametralSide,
        Pred::AngleSign,
        Pred::LuneSide,
        Pred::BetaLuneSide,
        Pred::BetaCircleSide,
        Pred::CompareCircumradius,
        Pred::CompareDistanceTo,
    ];

    /// The function's name in `lune_predicates`.
    pub fn name(self) -> &'static str {
        match self {
            Pred::Orient2d => "orient2d",
            Pred::InCircle => "in_circle",
            Pred::InCirclePerturbed => "in_circle_perturbed",
            Pred::CompareDistance => "compare_distance",
            Pred::CompareLengths => "compare_lengths",
            Pred::DiametralSide => "diametral_side",
            Pred::AngleSign => "angle_sign",
            Pred::LuneSide => "lune_side",
            Pred::BetaLuneSide => "beta_lune_side",
            Pred::BetaCircleSide => "beta_circle_side",
            Pred::CompareCircumradius => "compare_circumradius",
            Pred::CompareDistanceTo => "compare_distance_to",
        }
    }

    /// The predicate with this name.
    pub fn from_name(name: &str) -> Option<Pred> {
        Pred::ALL.into_iter().find(|p| p.name() == name)
    }

    /// Number of points it takes.
    pub fn arity(self) -> usize {
        match self {
            Pred::CompareDistanceTo => 2,
            Pred::Orient2d
            | Pred::CompareDistance
            | Pred::DiametralSide
            | Pred::AngleSign
            | Pred::LuneSide
            | Pred::BetaLuneSide
            | Pred::BetaCircleSide => 3,
            Pred::InCircle | Pred::InCirclePerturbed | Pred::CompareLengths => 4,
            Pred::CompareCircumradius => 5,
        }
    }

    /// The degree of its domain (`lune_predicates::domain`'s table).
    pub fn degree(self) -> u32 {
        match self {
            Pred::InCircle | Pred::InCirclePerturbed | Pred::BetaLuneSide => 4,
            Pred::BetaCircleSide | Pred::CompareCircumradius => 6,
            _ => 2,
        }
    }
}

/// One decoded input of the `predicates` target.
#[derive(Clone, PartialEq)]
pub struct PredicateCase {
    /// Which predicate.
    pub pred: Pred,
    /// Its points, in argument order (`arity` of them).
    pub points: Vec<[f64; 2]>,
    /// β for the beta predicates (1 otherwise).
    pub beta: f64,
    /// The radius for `compare_distance_to` (0 otherwise).
    pub radius: f64,
}

/// Prints the case as a regression test for `crates/lune-predicates/tests/fuzz_regressions.rs`.
impl core::fmt::Debug for PredicateCase {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let body = format!(
            "check_predicate(\"{}\", &{}, {}, {});",
            self.pred.name(),
            points_lit(&self.points),
            f64_lit(self.beta),
            f64_lit(self.radius)
        );
        f.write_str(&test_fn(self.pred.name(), &body))
    }
}

impl<'a> arbitrary::Arbitrary<'a> for PredicateCase {
    fn arbitrary(u: &mut arbitrary::Unstructured<'a>) -> arbitrary::Result<Self> {
        let n = u.len();
        Ok(PredicateCase::decode(u.bytes(n)?))
    }
}

/// β values whose boundaries are exact: dyadic `a / 2^j` (lune) and
/// `c / 2^k` with `c² = 4^k + s²` (circle, `sqrt(β² - 1)` rational).
const DYADIC_BETAS: [(i64, u32); 8] = [
    (1, 0),
    (3, 1),
    (2, 0),
    (5, 1),
    (3, 0),
    (5, 2),
    (7, 2),
    (25, 3),
];
const PYTHAGOREAN_BETAS: [(i64, u32, i64); 4] = [(1, 0, 0), (5, 2, 3), (17, 3, 15), (65, 4, 63)];

fn read_beta(b: &mut Bytes<'_>) -> f64 {
    match b.below(5) {
        0 => {
            let (a, j) = DYADIC_BETAS[b.below(8) as usize];
            a as f64 / (1u64 << j) as f64
        }
        1 => ulps(1.0, b.range(0, 64)),
        2 => 1.0 + (b.u32() as f64) / (1u64 << 30) as f64,
        3 => MAX_BETA / pow2(b.range(0, 63)),
        _ => {
            let (c, k, _) = PYTHAGOREAN_BETAS[b.below(4) as usize];
            c as f64 / (1u64 << k) as f64
        }
    }
}

fn lattice(b: &mut Bytes<'_>) -> (i64, i64) {
    circle65()[b.below(36) as usize]
}

fn small(b: &mut Bytes<'_>, k: i32) -> (i64, i64) {
    (b.range(-k, k) as i64, b.range(-k, k) as i64)
}

impl PredicateCase {
    /// Decode a case from fuzz bytes (never fails; see the module docs).
    pub fn decode(data: &[u8]) -> PredicateCase {
        let mut b = Bytes::new(data);
        let pred = Pred::ALL[b.below(12) as usize];
        let mode = b.below(5);
        let n = pred.arity();
        let d = pred.degree();
        // Frames: mostly inside the degree's domain, sometimes anywhere (then Scale is needed).
        let frame = |b: &mut Bytes<'_>| {
            if b.below(4) == 0 {
                Frame::read(b, -1000, 990)
            } else {
                Frame::read(
                    b,
                    domain::lowest_exponent(d) + 53,
                    domain::highest_exponent(d) - 32,
                )
            }
        };
        let kmax = |b: &mut Bytes<'_>| [1, 2, 4, 128][b.below(4) as usize];
        let mut beta: f64;
        let mut radius: f64;
        let points: Vec<[f64; 2]> = match mode {
            // Exponent spread: random significands, exponents over a window.
            0 => {
                let (lo, hi) = match b.below(4) {
                    0 => (-1074, 1023),
                    1 => (domain::lowest_exponent(d), domain::highest_exponent(d)),
                    2 => {
                        let base = b.range(-1074, 960);
                        (base, base + 63)
                    }
                    _ => (-1074 + b.range(0, 200), 1023 - b.range(0, 200)),
                };
                let pts = (0..n)
                    .map(|_| {
                        [
                            spread_coordinate(&mut b, lo, hi),
                            spread_coordinate(&mut b, lo, hi),
                        ]
                    })
                    .collect();
                radius = spread_coordinate(&mut b, lo, hi);
                beta = read_beta(&mut b);
                pts
            }
            // Small grid: exact ties everywhere (collinear, cocircular, equal, coincident).
            1 => {
                let f = frame(&mut b);
                let pts = (0..n).map(|_| f.at(small(&mut b, 6), (0, 0))).collect();
                radius = b.range(0, 8) as f64 * pow2(f.exp);
                beta = read_beta(&mut b);
                pts
            }
            // Kettner: points on a lattice line, moved by up to k ulps per coordinate.
            2 => {
                let f = frame(&mut b);
                let k = kmax(&mut b);
                let o = small(&mut b, 50);
                let dir = small(&mut b, 9);
                let pts = (0..n)
                    .map(|_| {
                        let t = b.range(-6, 6) as i64;
                        let kick = (b.range(-k, k), b.range(-k, k));
                        f.at((o.0 + t * dir.0, o.1 + t * dir.1), kick)
                    })
                    .collect();
                radius = 65.0 * pow2(f.exp);
                beta = read_beta(&mut b);
                pts
            }
            // Circle palette: lattice circle points, the centre, antipodes; kicked.
            3 => {
                let f = frame(&mut b);
                let pts = (0..n)
                    .map(|_| {
                        let c = match b.below(4) {
                            0 => (0, 0),
                            1 => {
                                let v = lattice(&mut b);
                                (-v.0, -v.1)
                            }
                            _ => lattice(&mut b),
                        };
                        f.at(c, (b.kick(2), b.kick(2)))
                    })
                    .collect();
                radius = ulps(65.0 * pow2(f.exp), b.kick(1));
                beta = read_beta(&mut b);
                pts
            }
            // The predicate's own exact tie, kicked.
            _ => {
                let (pts, be, r) = tie(pred, &mut b, frame);
                beta = be;
                radius = r;
                pts
            }
        };
        if !matches!(pred, Pred::BetaLuneSide | Pred::BetaCircleSide) {
            beta = 1.0;
        }
        if pred != Pred::CompareDistanceTo {
            radius = 0.0;
        }
        PredicateCase {
            pred,
            points,
            beta,
            radius,
        }
    }
}

/// An exact tie of `pred` built on the lattice circle of radius 65, kicked.
fn tie(
    pred: Pred,
    b: &mut Bytes<'_>,
    frame: impl Fn(&mut Bytes<'_>) -> Frame,
) -> (Vec<[f64; 2]>, f64, f64) {
    let f = frame(b);
    let k = |b: &mut Bytes<'_>| (b.kick(2), b.kick(2));
    let (c, beta, radius): (Vec<(i64, i64)>, f64, f64) = match pred {
        Pred::Orient2d => {
            let o = small(b, 50);
            let d = small(b, 9);
            let ts = [
                b.range(-6, 6) as i64,
                b.range(-6, 6) as i64,
                b.range(-6, 6) as i64,
            ];
            (
                ts.iter().map(|t| (o.0 + t * d.0, o.1 + t * d.1)).collect(),
                1.0,
                0.0,
            )
        }
        Pred::InCircle | Pred::InCirclePerturbed => {
            ((0..4).map(|_| lattice(b)).collect(), 1.0, 0.0)
        }
        Pred::CompareDistance => (vec![(0, 0), lattice(b), lattice(b)], 1.0, 0.0),
        Pred::CompareLengths => {
            let (v, w, o) = (lattice(b), lattice(b), small(b, 50));
            (vec![(0, 0), v, o, (o.0 + w.0, o.1 + w.1)], 1.0, 0.0)
        }
        Pred::DiametralSide | Pred::AngleSign => {
            let (v, w) = (lattice(b), lattice(b));
            let pts = vec![(-v.0, -v.1), v, w];
            // angle_sign(p, a, b): the angle at the point on the circle.
            let pts = if pred == Pred::AngleSign {
                vec![pts[2], pts[0], pts[1]]
            } else {
                pts
            };
            (pts, 1.0, 0.0)
        }
        Pred::LuneSide => {
            let (v, w) = (lattice(b), lattice(b));
            let pts = if b.u8() & 1 == 0 {
                vec![(0, 0), v, w]
            } else {
                vec![v, (0, 0), w]
            };
            (pts, 1.0, 0.0)
        }
        Pred::BetaLuneSide => {
            let (a, j) = DYADIC_BETAS[b.below(8) as usize];
            let (t, v) = (lattice(b), lattice(b));
            let p = (-a * t.0, -a * t.1);
            let q = (p.0 + (2 << j) * t.0, p.1 + (2 << j) * t.1);
            let r = (a * v.0, a * v.1);
            let pts = if b.u8() & 1 == 0 {
                vec![p, q, r]
            } else {
                vec![q, p, r]
            };
            (pts, a as f64 / (1u64 << j) as f64, 0.0)
        }
        Pred::BetaCircleSide => {
            let (cc, kk, s) = PYTHAGOREAN_BETAS[b.below(4) as usize];
            let (t, v) = (lattice(b), lattice(b));
            let h = 1i64 << kk;
            let side = if b.u8() & 1 == 0 { 1 } else { -1 };
            let centre = (-side * s * t.1, side * s * t.0);
            let r = (centre.0 + cc * v.0, centre.1 + cc * v.1);
            (
                vec![(-h * t.0, -h * t.1), (h * t.0, h * t.1), r],
                cc as f64 / (1u64 << kk) as f64,
                0.0,
            )
        }
        Pred::CompareCircumradius => {
            let (o, d) = (small(b, 50), lattice(b));
            (
                vec![
                    lattice(b),
                    lattice(b),
                    lattice(b),
                    o,
                    (o.0 + d.0, o.1 + d.1),
                ],
                1.0,
                0.0,
            )
        }
        Pred::CompareDistanceTo => (
            vec![(0, 0), lattice(b)],
            1.0,
            ulps(65.0 * pow2(f.exp), b.kick(1)),
        ),
    };
    let pts = c.into_iter().map(|c| f.at(c, k(b))).collect();
    (pts, beta, radius)
}

/// `(G, H)` of a coordinate set, from the bits: every coordinate a multiple of
/// `2^G`, every `|x| < 2^H`; `None` if all are zero. Written independently of
/// `lune_predicates::domain` (which the fuzzer checks against it).
pub fn span_of(coords: &[f64]) -> Option<(i32, i32)> {
    let mut acc: Option<(i32, i32)> = None;
    for &c in coords {
        if c == 0.0 {
            continue;
        }
        let bits = c.abs().to_bits();
        let field = (bits >> 52) as i32;
        let frac = bits & ((1 << 52) - 1);
        // |c| = m · 2^e with m an integer.
        let (m, e) = if field == 0 {
            (frac, -1074)
        } else {
            (frac | (1 << 52), field - 1075)
        };
        let g = e + m.trailing_zeros() as i32;
        let h = e + (64 - m.leading_zeros() as i32); // m < 2^(bits of m)
        acc = Some(acc.map_or((g, h), |(a, z)| (a.min(g), z.max(h))));
    }
    acc
}

fn orientation_sign(o: Orientation) -> Ordering {
    match o {
        Orientation::CounterClockwise => Ordering::Greater,
        Orientation::Clockwise => Ordering::Less,
        Orientation::Collinear => Ordering::Equal,
    }
}

fn circle_sign(s: CircleSide) -> Ordering {
    match s {
        CircleSide::Inside => Ordering::Greater,
        CircleSide::Outside => Ordering::Less,
        CircleSide::On => Ordering::Equal,
    }
}

/// lune's answer on (already scaled) points, as the oracle's `Ordering`.
pub fn lune_sign(pred: Pred, p: &[Point], beta: f64, radius: f64) -> Ordering {
    match pred {
        Pred::Orient2d => orientation_sign(lp::orient2d(p[0], p[1], p[2])),
        Pred::InCircle => circle_sign(lp::in_circle(p[0], p[1], p[2], p[3])),
        Pred::InCirclePerturbed => circle_sign(lp::in_circle_perturbed(p[0], p[1], p[2], p[3])),
        Pred::CompareDistance => lp::compare_distance(p[0], p[1], p[2]),
        Pred::CompareLengths => lp::compare_lengths(p[0], p[1], p[2], p[3]),
        Pred::DiametralSide => lp::diametral_side(p[0], p[1], p[2]).sign(),
        Pred::AngleSign => lp::angle_sign(p[0], p[1], p[2]),
        Pred::LuneSide => lp::lune_side(p[0], p[1], p[2]).sign(),
        Pred::BetaLuneSide => lp::beta_lune_side(p[0], p[1], p[2], beta).sign(),
        Pred::BetaCircleSide => lp::beta_circle_side(p[0], p[1], p[2], beta).sign(),
        Pred::CompareCircumradius => lp::compare_circumradius(p[0], p[1], p[2], p[3], p[4]),
        Pred::CompareDistanceTo => lp::compare_distance_to(p[0], radius, p[1]),
    }
}

/// The oracle's answer on the original points.
pub fn oracle_sign(pred: Pred, v: &[[f64; 2]], beta: f64, radius: f64) -> Ordering {
    match pred {
        Pred::Orient2d => oracle::orient2d(v[0], v[1], v[2]),
        Pred::InCircle => oracle::in_circle(v[0], v[1], v[2], v[3]),
        Pred::InCirclePerturbed => oracle::in_circle_perturbed(v[0], v[1], v[2], v[3]),
        Pred::CompareDistance => oracle::compare_distance(v[0], v[1], v[2]),
        Pred::CompareLengths => oracle::compare_lengths(v[0], v[1], v[2], v[3]),
        Pred::DiametralSide => oracle::diametral_side(v[0], v[1], v[2]),
        Pred::AngleSign => oracle::angle_sign(v[0], v[1], v[2]),
        Pred::LuneSide => oracle::lune_side(v[0], v[1], v[2]),
        Pred::BetaLuneSide => oracle::beta_lune_side(v[0], v[1], v[2], beta),
        Pred::BetaCircleSide => oracle::beta_circle_side(v[0], v[1], v[2], beta),
        Pred::CompareCircumradius => oracle::compare_circumradius(v[0], v[1], v[2], v[3], v[4]),
        Pred::CompareDistanceTo => oracle::compare_distance_to(v[0], radius, v[1]),
    }
}

/// The filter and exact stages of a derived predicate (when it has them) on scaled points.
fn stage_signs(
    pred: Pred,
    p: &[Point],
    beta: f64,
    radius: f64,
    v: &[[f64; 2]],
) -> Vec<(&'static str, Option<Ordering>, Ordering)> {
    match pred {
        Pred::CompareDistance => vec![(
            "lengths",
            stages::lengths_filter(p[0], p[1], p[0], p[2]),
            stages::lengths_exact(p[0], p[1], p[0], p[2]),
        )],
        Pred::CompareLengths => vec![(
            "lengths",
            stages::lengths_filter(p[0], p[1], p[2], p[3]),
            stages::lengths_exact(p[0], p[1], p[2], p[3]),
        )],
        Pred::DiametralSide => vec![(
            "dot",
            stages::dot_filter(p[2], p[0], p[1]),
            stages::dot_exact(p[2], p[0], p[1]),
        )],
        Pred::AngleSign => vec![(
            "dot",
            stages::dot_filter(p[0], p[1], p[2]),
            stages::dot_exact(p[0], p[1], p[2]),
        )],
        Pred::CompareDistanceTo => vec![(
            "distance_to",
            stages::distance_to_filter(p[0], radius, p[1]),
            stages::distance_to_exact(p[0], radius, p[1]),
        )],
        Pred::CompareCircumradius if lp::orient2d(p[0], p[1], p[2]) != Orientation::Collinear => {
            vec![(
                "circumradius",
                stages::circumradius_filter(p[0], p[1], p[2], p[3], p[4]),
                stages::circumradius_exact(p[0], p[1], p[2], p[3], p[4]),
            )]
        }
        Pred::BetaCircleSide => {
            // The stages decide the polynomial only where D = (p-r)·(q-r) >= 0.
            let d = oracle::angle_sign(v[2], v[0], v[1]);
            if d == Ordering::Less {
                return vec![];
            }
            vec![(
                "beta_circle",
                stages::beta_circle_filter(p[0], p[1], p[2], beta),
                stages::beta_circle_exact(p[0], p[1], p[2], beta),
            )]
        }
        _ => vec![],
    }
}

/// The stages that may decline (`None`), on scaled points: the error-free
/// stage of every predicate, `in_circle`'s filter, the integer stages. The
/// beta-lune disks are checked in [`check`] against their own oracle.
fn declining_stages(
    pred: Pred,
    p: &[Point],
    beta: f64,
    radius: f64,
    v: &[[f64; 2]],
) -> Vec<(&'static str, Option<Ordering>)> {
    match pred {
        Pred::Orient2d => vec![(
            "orient2d_error_free",
            stages::orient2d_error_free(p[0], p[1], p[2]),
        )],
        Pred::InCircle | Pred::InCirclePerturbed => vec![
            (
                "in_circle_filter",
                stages::in_circle_filter(p[0], p[1], p[2], p[3]),
            ),
            (
                "in_circle_error_free",
                stages::in_circle_error_free(p[0], p[1], p[2], p[3]),
            ),
            (
                "in_circle_integer",
                stages::in_circle_integer(p[0], p[1], p[2], p[3]),
            ),
        ],
        Pred::CompareDistance => vec![
            (
                "lengths_error_free",
                stages::lengths_error_free(p[0], p[1], p[0], p[2]),
            ),
            (
                "lengths_integer",
                stages::lengths_integer(p[0], p[1], p[0], p[2]),
            ),
        ],
        Pred::CompareLengths => vec![
            (
                "lengths_error_free",
                stages::lengths_error_free(p[0], p[1], p[2], p[3]),
            ),
            (
                "lengths_integer",
                stages::lengths_integer(p[0], p[1], p[2], p[3]),
            ),
        ],
        Pred::DiametralSide => vec![
            ("dot_error_free", stages::dot_error_free(p[2], p[0], p[1])),
            ("dot_integer", stages::dot_integer(p[2], p[0], p[1])),
        ],
        Pred::AngleSign => vec![
            ("dot_error_free", stages::dot_error_free(p[0], p[1], p[2])),
            ("dot_integer", stages::dot_integer(p[0], p[1], p[2])),
        ],
        Pred::CompareDistanceTo => vec![(
            "distance_to_error_free",
            stages::distance_to_error_free(p[0], radius, p[1]),
        )],
        Pred::CompareCircumradius if lp::orient2d(p[0], p[1], p[2]) != Orientation::Collinear => {
            vec![(
                "circumradius_error_free",
                stages::circumradius_error_free(p[0], p[1], p[2], p[3], p[4]),
            )]
        }
        Pred::BetaCircleSide if oracle::angle_sign(v[2], v[0], v[1]) != Ordering::Less => vec![(
            "beta_circle_error_free",
            stages::beta_circle_error_free(p[0], p[1], p[2], beta),
        )],
        _ => vec![],
    }
}

/// The oracle of one beta-lune disk: sign of `|r-p|² - β (r-p)·(q-p)`.
fn beta_disk_oracle(p: [f64; 2], q: [f64; 2], r: [f64; 2], beta: f64) -> Ordering {
    let (pq, qq, rq) = (oracle::point_q(p), oracle::point_q(q), oracle::point_q(r));
    let w2 = oracle::dist2_q(&rq, &pq);
    let dot = oracle::dot_q(&pq, &rq, &qq);
    oracle::sign(&(w2 - oracle::to_rational(beta) * dot))
}

/// Run the property of the module docs on one case. `Err` describes the disagreement.
pub fn check(case: &PredicateCase) -> Result<(), String> {
    let pred = case.pred;
    let v = &case.points;
    if v.len() != pred.arity() || v.iter().any(|p| !p[0].is_finite() || !p[1].is_finite()) {
        return Err(format!(
            "malformed case: {} points for {}",
            v.len(),
            pred.name()
        ));
    }
    let degree = pred.degree();
    let mut dom: Vec<Point> = v.iter().map(|&p| Point::from(p)).collect();
    if pred == Pred::CompareDistanceTo {
        dom.push(Point::new(case.radius, 0.0));
    }
    let scale = match Scale::for_points(&dom, degree) {
        Ok(s) => s,
        Err(e) => return Err(format!("Scale::for_points failed on finite points: {e}")),
    };
    // Too wide for any power of two (span recomputed from the bits): the identity.
    let coords: Vec<f64> = dom.iter().flat_map(|p| [p.x, p.y]).collect();
    let allowed = domain::highest_exponent(degree) - domain::lowest_exponent(degree);
    let too_wide = matches!(span_of(&coords), Some((g, h)) if h - g > allowed);
    if too_wide && !scale.is_identity() {
        return Err(format!(
            "span wider than {allowed} but Scale::for_points gave 2^{}",
            scale.exponent()
        ));
    }
    let p: Vec<Point> = v.iter().map(|&q| scale.apply(Point::from(q))).collect();
    let radius = scale.apply_value(case.radius);
    for (q, orig) in p.iter().zip(v) {
        let back = scale.invert(*q);
        if back.x.to_bits() != orig[0].to_bits() || back.y.to_bits() != orig[1].to_bits() {
            return Err(format!(
                "scale {} is not exact on {orig:?}: {q:?} back to {back:?}",
                scale.exponent()
            ));
        }
    }
    let mut scaled = p.clone();
    if pred == Pred::CompareDistanceTo {
        if scale.invert_value(radius).to_bits() != case.radius.to_bits() {
            return Err(format!(
                "scale {} is not exact on the radius {}",
                scale.exponent(),
                case.radius
            ));
        }
        scaled.push(Point::new(radius, 0.0));
    }
    if !too_wide && !domain::in_domain(&scaled, degree) {
        return Err(format!(
            "scale {} does not bring the points into the degree-{degree} domain",
            scale.exponent()
        ));
    }
    let distinct = (0..v.len()).all(|i| (0..i).all(|j| p[i] != p[j]));
    if pred == Pred::InCirclePerturbed && !distinct {
        // Precondition of in_circle_perturbed: distinct points. Check in_circle instead.
        return compare(
            "in_circle",
            lune_sign(Pred::InCircle, &p, 1.0, 0.0),
            oracle_sign(Pred::InCircle, v, 1.0, 0.0),
            scale,
        );
    }
    let want = oracle_sign(pred, v, case.beta, case.radius);
    compare(
        pred.name(),
        lune_sign(pred, &p, case.beta, radius),
        want,
        scale,
    )?;
    for (stage, filter, exact) in stage_signs(pred, &p, case.beta, radius, v) {
        if let Some(f) = filter {
            compare(&format!("{stage}_filter"), f, want, scale)?;
        }
        compare(&format!("{stage}_exact"), exact, want, scale)?;
    }
    // Against the plain oracle: in_circle's stages decide the unperturbed sign.
    let plain = if pred == Pred::InCirclePerturbed {
        oracle_sign(Pred::InCircle, v, 1.0, 0.0)
    } else {
        want
    };
    for (stage, sign) in declining_stages(pred, &p, case.beta, radius, v) {
        if let Some(s) = sign {
            compare(stage, s, plain, scale)?;
        }
    }
    match pred {
        Pred::BetaLuneSide => {
            for (i, j) in [(0, 1), (1, 0)] {
                let want = beta_disk_oracle(v[i], v[j], v[2], case.beta);
                if let Some(f) = stages::beta_lune_filter(p[i], p[j], p[2], case.beta) {
                    compare("beta_lune_filter", f, want, scale)?;
                }
                compare(
                    "beta_lune_exact",
                    stages::beta_lune_exact(p[i], p[j], p[2], case.beta),
                    want,
                    scale,
                )?;
                if let Some(s) = stages::beta_lune_error_free(p[i], p[j], p[2], case.beta) {
                    compare("beta_lune_error_free", s, want, scale)?;
                }
            }
        }
        Pred::InCirclePerturbed => {
            let plain = lune_sign(Pred::InCircle, &p, 1.0, 0.0);
            let got = lune_sign(pred, &p, 1.0, 0.0);
            if plain != Ordering::Equal && plain != got {
                return Err(format!(
                    "in_circle_perturbed {got:?} disagrees with in_circle {plain:?} off a tie"
                ));
            }
            if got == Ordering::Equal && lp::orient2d(p[0], p[1], p[2]) != Orientation::Collinear {
                return Err("in_circle_perturbed is On for a non-collinear triple".into());
            }
        }
        _ => {}
    }
    Ok(())
}

fn compare(what: &str, got: Ordering, want: Ordering, scale: Scale) -> Result<(), String> {
    if got == want {
        Ok(())
    } else {
        Err(format!(
            "{what}: lune {got:?}, exact oracle {want:?} (scale 2^{})",
            scale.exponent()
        ))
    }
}
