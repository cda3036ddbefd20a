//! Deterministic curve samplers with ground truth.
//!
//! A [`Shape`] is one or more parametric curve components (closed or open).
//! [`Shape::prepare`] tabulates it once (a dense parameter table, its arc
//! length, and an estimate of the local feature size); the [`Prepared`] shape
//! then draws samples from a seed:
//!
//! - [`Prepared::uniform`]: `n` points, evenly spaced in arc length (a random
//!   phase per component, optional jitter);
//! - [`Prepared::adaptive`]: an eps-sample, each step as long as the local
//!   feature size allows (`2 * eps * min f` over the step, so every curve point
//!   has a sample within `eps * f`);
//! - [`Prepared::noisy`]: the thesis's noise model around a reference sample,
//!   with optional outliers.
//!
//! The ground truth is the curve's own order: consecutive samples of a
//! component are joined, a closed component wraps around. Edges are `(i, j)`
//! with `i < j`, sorted.
//!
//! # Exactness
//! Everything here is a *construction* in `f64` (curve evaluation, arc-length
//! inversion, the feature-size estimate). Nothing here decides topology: the
//! ground truth comes from the parametrisation, not from geometry.
//!
//! # Local feature size
//! `f(x)` is the distance from `x` to the medial axis. For each point of a dense
//! parameter table (2048 points per component) lune computes the two medial
//! balls tangent there (the largest empty disk on each side of the curve,
//! `r = min |y-x|^2 / (2 (y-x).n)` over the other dense points `y` on that
//! side, with the analytic normal `n`); their centres approximate the medial
//! axis (they are what the Voronoi *poles* of a dense sample approximate,
//! Amenta–Bern 1999), and `f(x)` is the distance from `x` to the nearest
//! centre. For the circle this gives `r` (checked in a test). Shapes with sharp
//! corners or a self-intersection have `f = 0` there; [`Prepared::adaptive`]
//! refuses them with [`SampleError::NotSmooth`].

use core::f64::consts::{PI, TAU};
use core::fmt;

use lune_predicates::Point;
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

/// An undirected edge between two point indices, `i < j`.
pub type Edge = (usize, usize);

/// Number of dense table points per component.
const DENSE: usize = 2048;

/// Errors of the samplers.
#[derive(Clone, Debug, PartialEq)]
pub enum SampleError {
    /// The shape name is not in [`Shape::catalog`].
    UnknownShape(String),
    /// A parameter is out of range (not finite, or not positive where it must be).
    BadParameter(&'static str),
    /// Adaptive (eps) sampling asked of a shape whose local feature size
    /// vanishes somewhere (a sharp corner or a self-intersection).
    NotSmooth(String),
    /// The sample (eps-adaptive or piecewise) would need more than this many points.
    TooManyPoints(usize),
}

impl fmt::Display for SampleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SampleError::UnknownShape(s) => {
                write!(f, "unknown shape `{s}` (known: {})", Shape::catalog().join(", "))
            }
            SampleError::BadParameter(p) => write!(f, "bad sampling parameter: {p}"),
            SampleError::NotSmooth(s) => write!(
                f,
                "shape `{s}` has sharp corners or crossings (local feature size 0): use uniform or piecewise sampling"
            ),
            SampleError::TooManyPoints(n) => {
                write!(f, "the sample would need more than {n} points (use a larger eps or spacing)")
            }
        }
    }
}

impl std::error::Error for SampleError {}

/// One parametric curve component, `t` in `[0, 1]`.
#[derive(Clone, Debug, PartialEq)]
pub enum Curve {
    /// Polar curve `r(θ) = a0 + Σ a_k cos(k θ + φ_k)`, centred at `c`, closed.
    /// Covers the circle, limaçon, rose-like flowers and smooth blobs.
    Polar {
        /// Centre.
        c: Point,
        /// Constant term.
        a0: f64,
        /// Harmonics `(k, a_k, φ_k)`.
        harmonics: Vec<(f64, f64, f64)>,
    },
    /// Ellipse with semi-axes `a`, `b`, centred at `c`, closed.
    Ellipse {
        /// Centre.
        c: Point,
        /// Semi-axis along x.
        a: f64,
        /// Semi-axis along y.
        b: f64,
    },
    /// Superellipse `|x/a|^n + |y/b|^n = 1`, closed, smooth for `n >= 2`.
    Superellipse {
        /// Semi-axis along x.
        a: f64,
        /// Semi-axis along y.
        b: f64,
        /// Exponent.
        n: f64,
    },
    /// Circular arc of radius `r` from angle `from` to `to`, open.
    Arc {
        /// Centre.
        c: Point,
        /// Radius.
        r: f64,
        /// Start angle (radians).
        from: f64,
        /// End angle (radians).
        to: f64,
    },
    /// Archimedean spiral `r = r0 + k θ`, `θ` in `[0, turns * 2π]`, open.
    Spiral {
        /// Start radius.
        r0: f64,
        /// Growth per radian.
        k: f64,
        /// Number of turns.
        turns: f64,
    },
    /// Closed polygon through the vertices (sharp corners).
    Polygon(Vec<Point>),
    /// Open polyline through the vertices (sharp corners, two ends).
    Polyline(Vec<Point>),
    /// Lemniscate of Gerono `(sin 2πt, sin 2πt cos 2πt)` scaled by `s`: a
    /// self-intersecting figure eight, closed.
    FigureEight {
        /// Scale.
        s: f64,
    },
}

impl Curve {
    /// Whether the component is closed (its last sample joins its first).
    pub fn is_closed(&self) -> bool {
        !matches!(
            self,
            Curve::Arc { .. } | Curve::Spiral { .. } | Curve::Polyline(_)
        )
    }

    /// Whether the local feature size is positive everywhere.
    pub fn is_smooth(&self) -> bool {
        !matches!(
            self,
            Curve::Polygon(_) | Curve::Polyline(_) | Curve::FigureEight { .. }
        )
    }

    /// The point at parameter `t` in `[0, 1]` (inexact construction).
    pub fn eval(&self, t: f64) -> Point {
        match self {
            Curve::Polar { c, a0, harmonics } => {
                let th = TAU * t;
                let r = a0
                    + harmonics
                        .iter()
                        .map(|&(k, a, ph)| a * (k * th + ph).cos())
                        .sum::<f64>();
                Point::new(c.x + r * th.cos(), c.y + r * th.sin())
            }
            Curve::Ellipse { c, a, b } => {
                let th = TAU * t;
                Point::new(c.x + a * th.cos(), c.y + b * th.sin())
            }
            Curve::Superellipse { a, b, n } => {
                let th = TAU * t;
                let (s, co) = th.sin_cos();
                let e = 2.0 / n;
                Point::new(
                    a * co.signum() * co.abs().powf(e),
                    b * s.signum() * s.abs().powf(e),
                )
            }
            Curve::Arc { c, r, from, to } => {
                let th = from + (to - from) * t;
                Point::new(c.x + r * th.cos(), c.y + r * th.sin())
            }
            Curve::Spiral { r0, k, turns } => {
                let th = turns * TAU * t;
                let r = r0 + k * th;
                Point::new(r * th.cos(), r * th.sin())
            }
            Curve::Polygon(v) => {
                let m = v.len() as f64;
                let u = (t.rem_euclid(1.0)) * m;
                let i = (u.floor() as usize).min(v.len() - 1);
                let f = u - i as f64;
                let (a, b) = (v[i], v[(i + 1) % v.len()]);
                Point::new(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y))
            }
            Curve::Polyline(v) => {
                let m = (v.len() - 1).max(1) as f64;
                let u = t.clamp(0.0, 1.0) * m;
                let i = (u.floor() as usize).min(v.len().saturating_sub(2));
                let f = u - i as f64;
                let (a, b) = (v[i], v[(i + 1).min(v.len() - 1)]);
                Point::new(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y))
            }
            Curve::FigureEight { s } => {
                let th = TAU * t;
                Point::new(s * th.sin(), s * th.sin() * th.cos())
            }
        }
    }

    /// The straight pieces of a polygon or polyline, in order (`None` for a
    /// smooth component).
    fn pieces(&self) -> Option<Vec<(Point, Point)>> {
        match self {
            Curve::Polygon(v) => Some((0..v.len()).map(|i| (v[i], v[(i + 1) % v.len()])).collect()),
            Curve::Polyline(v) => Some(v.windows(2).map(|w| (w[0], w[1])).collect()),
            _ => None,
        }
    }

    /// Unit tangent at `t` (central difference; inexact construction).
    fn tangent(&self, t: f64) -> (f64, f64) {
        let h = 1e-6;
        let (t0, t1) = if self.is_closed() {
            (t - h, t + h)
        } else {
            ((t - h).max(0.0), (t + h).min(1.0))
        };
        let (a, b) = (self.eval(t0), self.eval(t1));
        let (dx, dy) = (b.x - a.x, b.y - a.y);
        let l = dx.hypot(dy);
        if l > 0.0 {
            (dx / l, dy / l)
        } else {
            (1.0, 0.0)
        }
    }
}

/// A named set of curve components.
#[derive(Clone, Debug, PartialEq)]
pub struct Shape {
    /// Name (as in [`Shape::catalog`], or user-chosen).
    pub name: String,
    /// The components.
    pub components: Vec<Curve>,
}

impl Shape {
    /// The names [`Shape::named`] knows.
    pub fn catalog() -> &'static [&'static str] {
        &[
            "circle",
            "ellipse",
            "limacon",
            "rose",
            "superellipse",
            "blob",
            "spiral",
            "arc",
            "two-circles",
            "annulus",
            "square",
            "star",
            "zigzag",
            "figure-eight",
        ]
    }

    /// The shapes of the catalog with sharp corners (closed and open), sampled
    /// by [`Prepared::piecewise`].
    pub fn with_corners() -> &'static [&'static str] {
        &["square", "star", "zigzag"]
    }

    /// The smooth closed shapes of the catalog (the ones Theorem 3.1 covers).
    pub fn smooth_closed() -> &'static [&'static str] {
        &[
            "circle",
            "ellipse",
            "limacon",
            "rose",
            "superellipse",
            "blob",
            "two-circles",
            "annulus",
        ]
    }

    /// A catalog shape by name.
    pub fn named(name: &str) -> Result<Shape, SampleError> {
        let o = Point::new(0.0, 0.0);
        let components = match name {
            "circle" => vec![Curve::Polar {
                c: o,
                a0: 1.0,
                harmonics: vec![],
            }],
            "ellipse" => vec![Curve::Ellipse {
                c: o,
                a: 2.0,
                b: 1.0,
            }],
            // r = b + a cos θ with b = 1.5, a = 1: a dimpled limaçon, no inner loop.
            "limacon" => vec![Curve::Polar {
                c: o,
                a0: 1.5,
                harmonics: vec![(1.0, 1.0, 0.0)],
            }],
            // A five-petal rose on a base circle (r = 1 + 0.5 cos 5θ): smooth, simple.
            "rose" => vec![Curve::Polar {
                c: o,
                a0: 1.0,
                harmonics: vec![(5.0, 0.5, 0.0)],
            }],
            "superellipse" => vec![Curve::Superellipse {
                a: 1.5,
                b: 1.0,
                n: 4.0,
            }],
            "blob" => vec![Curve::Polar {
                c: o,
                a0: 1.0,
                harmonics: vec![(2.0, 0.15, 1.0), (3.0, 0.2, 0.3), (5.0, 0.06, 2.0)],
            }],
            "spiral" => vec![Curve::Spiral {
                r0: 0.3,
                k: 0.12,
                turns: 2.0,
            }],
            "arc" => vec![Curve::Arc {
                c: o,
                r: 1.0,
                from: 0.0,
                to: 1.5 * PI,
            }],
            "two-circles" => vec![
                Curve::Polar {
                    c: o,
                    a0: 1.0,
                    harmonics: vec![],
                },
                Curve::Polar {
                    c: Point::new(2.6, 0.3),
                    a0: 0.5,
                    harmonics: vec![],
                },
            ],
            "annulus" => vec![
                Curve::Polar {
                    c: o,
                    a0: 1.0,
                    harmonics: vec![],
                },
                Curve::Polar {
                    c: o,
                    a0: 0.6,
                    harmonics: vec![],
                },
            ],
            "square" => vec![Curve::Polygon(vec![
                Point::new(-1.0, -1.0),
                Point::new(1.0, -1.0),
                Point::new(1.0, 1.0),
                Point::new(-1.0, 1.0),
            ])],
            "star" => {
                let v = (0..10)
                    .map(|k| {
                        let th = PI / 2.0 + k as f64 * PI / 5.0;
                        let r = if k % 2 == 0 { 1.0 } else { 0.5 };
                        Point::new(r * th.cos(), r * th.sin())
                    })
                    .collect();
                vec![Curve::Polygon(v)]
            }
            // An open polyline with right-angle corners.
            "zigzag" => vec![Curve::Polyline(vec![
                Point::new(-1.5, -0.5),
                Point::new(-0.5, 0.5),
                Point::new(0.5, -0.5),
                Point::new(1.5, 0.5),
            ])],
            "figure-eight" => vec![Curve::FigureEight { s: 1.0 }],
            _ => return Err(SampleError::UnknownShape(name.to_string())),
        };
        Ok(Shape {
            name: name.to_string(),
            components,
        })
    }

    /// Whether every component is smooth.
    pub fn is_smooth(&self) -> bool {
        self.components.iter().all(Curve::is_smooth)
    }

    /// Tabulates the shape: dense table, arc length, local feature size.
    /// `O(N^2)` in the dense size `N = 2048 * components`; do it once and
    /// sample many times.
    pub fn prepare(&self) -> Prepared {
        let comps: Vec<Table> = self.components.iter().map(Table::new).collect();
        let mut p = Prepared {
            shape: self.clone(),
            comps,
        };
        p.estimate_lfs();
        p
    }
}

/// Dense table of one component.
#[derive(Clone, Debug)]
struct Table {
    curve: Curve,
    /// Parameters `t_k = k / (DENSE - 1)` (open) or `k / DENSE` (closed).
    t: Vec<f64>,
    pts: Vec<Point>,
    /// Cumulative arc length; for a closed curve one more entry (the wrap).
    s: Vec<f64>,
    /// Local feature size at each table point.
    lfs: Vec<f64>,
}

impl Table {
    fn new(curve: &Curve) -> Table {
        let closed = curve.is_closed();
        let t: Vec<f64> = (0..DENSE)
            .map(|k| {
                if closed {
                    k as f64 / DENSE as f64
                } else {
                    k as f64 / (DENSE - 1) as f64
                }
            })
            .collect();
        let pts: Vec<Point> = t.iter().map(|&t| curve.eval(t)).collect();
        let mut s = vec![0.0];
        let m = if closed { DENSE } else { DENSE - 1 };
        for k in 0..m {
            let (a, b) = (pts[k], pts[(k + 1) % DENSE]);
            s.push(s[k] + (b.x - a.x).hypot(b.y - a.y));
        }
        Table {
            curve: curve.clone(),
            t,
            pts,
            s,
            lfs: vec![f64::INFINITY; DENSE],
        }
    }

    fn length(&self) -> f64 {
        *self.s.last().expect("table is non-empty")
    }

    /// Parameter at arc length `u` in `[0, length]` (linear in the table).
    fn param_at(&self, u: f64) -> f64 {
        let k = self
            .s
            .partition_point(|&x| x <= u)
            .clamp(1, self.s.len() - 1)
            - 1;
        let (s0, s1) = (self.s[k], self.s[k + 1]);
        let f = if s1 > s0 {
            ((u - s0) / (s1 - s0)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let t0 = self.t[k];
        let t1 = if k + 1 < self.t.len() {
            self.t[k + 1]
        } else {
            1.0
        };
        t0 + f * (t1 - t0)
    }

    /// Local feature size at arc length `u` (linear in the table).
    fn lfs_at(&self, u: f64) -> f64 {
        let k = self
            .s
            .partition_point(|&x| x <= u)
            .clamp(1, self.s.len() - 1)
            - 1;
        let (s0, s1) = (self.s[k], self.s[k + 1]);
        let f = if s1 > s0 {
            ((u - s0) / (s1 - s0)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let a = self.lfs[k];
        let b = self.lfs[(k + 1) % DENSE];
        a + f * (b - a)
    }

    /// Minimum of the table's lfs over arc lengths `[u0, u1]` (`u1` may pass
    /// the length of a closed curve: it wraps).
    fn min_lfs(&self, u0: f64, u1: f64) -> f64 {
        let len = self.length();
        let mut m = self
            .lfs_at(u0.min(len))
            .min(self.lfs_at(u1.rem_euclid(len.max(f64::MIN_POSITIVE))));
        let k0 = self.s.partition_point(|&x| x < u0);
        let mut k = k0;
        let mut off = 0.0;
        // One period visits every table entry: more cannot lower the minimum. (The loop
        // once ran `u1 / len` periods when `u0` lay past the last entry: `lune sample circle
        // --eps 1e10` never finished.)
        for _ in 0..=DENSE {
            if k >= DENSE {
                if !self.curve.is_closed() {
                    break;
                }
                k -= DENSE;
                off += len;
            }
            if self.s[k] + off > u1 {
                break;
            }
            m = m.min(self.lfs[k]);
            k += 1;
        }
        m
    }
}

/// A tabulated shape, ready to sample (see [`Shape::prepare`]).
#[derive(Clone, Debug)]
pub struct Prepared {
    shape: Shape,
    comps: Vec<Table>,
}

/// A sample with its ground truth.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// The sample points.
    pub points: Vec<Point>,
    /// Ground-truth edges `(i, j)`, `i < j`, sorted: consecutive samples of a
    /// component, closed components wrapped. Empty for a noisy sample with
    /// several points per reference sample (then only [`Sample::curve`] is the
    /// truth). Outliers are in no edge.
    pub edges: Vec<Edge>,
    /// For each component, the index range of its points in `points`
    /// (reference and moved samples; outliers come after all components).
    pub ranges: Vec<core::ops::Range<usize>>,
    /// For each point, the estimated local feature size at the curve point
    /// that generated it (`NaN` for an outlier).
    pub lfs: Vec<f64>,
    /// The true curve as dense polylines, one per component, with its closure
    /// flag (for distance metrics on noisy input).
    pub curve: Vec<(Vec<Point>, bool)>,
}

/// Parameters of the noise model (see [`Prepared::noisy`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Noise {
    /// Displacement bound as a multiple of `f(p)`: a noise point lies within
    /// `factor * f(p)` of its generating sample `p`. The thesis's model is
    /// `factor = eps / 2`.
    pub factor: f64,
    /// Noise points generated per reference sample (the reference sample
    /// itself is not kept). At least 1.
    pub per_sample: usize,
    /// Where the displacement goes.
    pub kind: NoiseKind,
    /// Number of outliers, uniform in the bounding box of the curve enlarged
    /// by 10% on each side.
    pub outliers: usize,
}

/// Direction of the noise displacement.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NoiseKind {
    /// Along the curve normal, `U(-1, 1) * factor * f(p)` (the convention of
    /// the curve-data noisy files).
    Normal,
    /// Uniform in the disk of radius `factor * f(p)` around `p`.
    Disk,
}

impl Prepared {
    /// The shape.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// Total arc length of all components.
    pub fn length(&self) -> f64 {
        self.comps.iter().map(Table::length).sum()
    }

    /// The estimated local feature size at parameter `t` of component `c`
    /// (linear interpolation in the table).
    pub fn lfs(&self, c: usize, t: f64) -> f64 {
        let tab = &self.comps[c];
        let k = tab.t.partition_point(|&x| x <= t).clamp(1, DENSE) - 1;
        tab.lfs[k]
    }

    /// The smallest estimated local feature size over the shape.
    pub fn min_lfs(&self) -> f64 {
        self.comps
            .iter()
            .flat_map(|t| t.lfs.iter().copied())
            .fold(f64::INFINITY, f64::min)
    }

    fn estimate_lfs(&mut self) {
        // Medial-ball centres of every dense point, both sides.
        let all: Vec<(Point, (f64, f64))> = self
            .comps
            .iter()
            .flat_map(|tab| {
                tab.t.iter().zip(&tab.pts).map(move |(&t, &p)| {
                    let (tx, ty) = tab.curve.tangent(t);
                    (p, (-ty, tx))
                })
            })
            .collect();
        let (lo, hi) = bbox(all.iter().map(|a| a.0));
        let diag = (hi.x - lo.x).hypot(hi.y - lo.y).max(f64::MIN_POSITIVE);
        let pts: Vec<Point> = all.iter().map(|a| a.0).collect();
        let tree = BoxTree::new(&pts);
        let mut centres = Vec::with_capacity(2 * all.len());
        for (i, &(x, n)) in all.iter().enumerate() {
            for sign in [1.0, -1.0] {
                let (nx, ny) = (sign * n.0, sign * n.1);
                let r = tree.ball_radius(&pts, i, (nx, ny), diag);
                if r < 10.0 * diag {
                    centres.push(Point::new(x.x + r * nx, x.y + r * ny));
                }
            }
        }
        let cgrid = Grid::new(&centres);
        for tab in &mut self.comps {
            for (k, &p) in tab.pts.iter().enumerate() {
                tab.lfs[k] = cgrid.nearest_distance(&centres, p).unwrap_or(diag);
            }
        }
    }

    /// `n` points evenly spaced in arc length over all components (each gets
    /// `round(n * its length / total length)` points, at least 3 for a closed
    /// and 2 for an open component). A closed component starts at a random
    /// phase drawn from `seed`; an open one has both endpoints. `jitter` in
    /// `[0, 1)` moves each sample by up to `jitter / 2` of a spacing.
    pub fn uniform(&self, n: usize, jitter: f64, seed: u64) -> Result<Sample, SampleError> {
        if !(0.0..1.0).contains(&jitter) {
            return Err(SampleError::BadParameter("jitter must be in [0, 1)"));
        }
        let mut rng = Pcg64::seed_from_u64(seed);
        let total = self.length();
        let mut comps = Vec::new();
        for tab in &self.comps {
            let min = if tab.curve.is_closed() { 3 } else { 2 };
            let k = (((n as f64) * tab.length() / total).round() as usize).max(min);
            comps.push(self.uniform_one(tab, k, jitter, &mut rng));
        }
        Ok(self.assemble_points(comps))
    }

    /// An eps-sample: along each component, the step from a sample at arc
    /// length `u` is the largest `h` with `h <= 2 * eps * min f` over
    /// `[u, u + h]` (found by three fixed-point rounds, then shrunk by a
    /// random factor in `[1 - jitter, 1]`). Every curve point is then within
    /// arc length `h / 2 <= eps * f` of a sample. Closed components start at a
    /// random phase; open ones at their start, with the end point added.
    pub fn adaptive(&self, eps: f64, jitter: f64, seed: u64) -> Result<Sample, SampleError> {
        self.adaptive_at_most(eps, jitter, seed, 20_000_000)
    }

    /// [`Prepared::adaptive`], stopped with [`SampleError::TooManyPoints`]
    /// as soon as the sample would pass `max_points` points (so a front end
    /// with a smaller limit never builds the millions of points a tiny
    /// `eps` asks for: the work is bounded by `max_points`).
    pub fn adaptive_at_most(
        &self,
        eps: f64,
        jitter: f64,
        seed: u64,
        max_points: usize,
    ) -> Result<Sample, SampleError> {
        if !(eps > 0.0 && eps.is_finite()) {
            return Err(SampleError::BadParameter("eps must be positive and finite"));
        }
        if !(0.0..1.0).contains(&jitter) {
            return Err(SampleError::BadParameter("jitter must be in [0, 1)"));
        }
        if !self.shape.is_smooth() {
            return Err(SampleError::NotSmooth(self.shape.name.clone()));
        }
        let mut rng = Pcg64::seed_from_u64(seed);
        let mut per_comp = Vec::new();
        // Every sample pushed so far (the start of each component included).
        let mut count = 0usize;
        for tab in &self.comps {
            let len = tab.length();
            let closed = tab.curve.is_closed();
            let step = |u: f64, rng: &mut Pcg64| {
                // A step longer than the component ends the walk anyway.
                let mut h = (2.0 * eps * tab.lfs_at(u.rem_euclid(len))).min(len);
                for _ in 0..3 {
                    h = h.min(2.0 * eps * tab.min_lfs(u, u + h));
                }
                let shrink = if jitter > 0.0 {
                    1.0 - jitter * rng.random::<f64>()
                } else {
                    1.0
                };
                (h * shrink).max(len * 1e-9)
            };
            let start = if closed {
                let s0 = step(0.0, &mut rng);
                rng.random::<f64>() * s0
            } else {
                0.0
            };
            let mut us = vec![start];
            count += 1;
            let end = if closed { start + len } else { len };
            loop {
                let u = *us.last().expect("non-empty");
                let h = step(u, &mut rng);
                if u + h >= end {
                    break;
                }
                us.push(u + h);
                count += 1;
                if count > max_points {
                    return Err(SampleError::TooManyPoints(max_points));
                }
            }
            if !closed {
                us.push(len);
            }
            while closed && us.len() < 3 {
                // A tiny component at a large eps: take three evenly spaced.
                us = (0..3).map(|i| start + i as f64 * len / 3.0).collect();
            }
            if closed {
                for u in &mut us {
                    *u = u.rem_euclid(len.max(f64::MIN_POSITIVE));
                }
            }
            per_comp.push(us);
        }
        Ok(self.assemble(&per_comp))
    }

    /// The length of the shortest straight piece of any polygon or polyline
    /// component (the total length when there is none).
    pub fn shortest_piece(&self) -> f64 {
        let m = self
            .comps
            .iter()
            .filter_map(|t| t.curve.pieces())
            .flatten()
            .map(|(a, b)| (b.x - a.x).hypot(b.y - a.y))
            .fold(f64::INFINITY, f64::min);
        if m.is_finite() {
            m
        } else {
            self.length()
        }
    }

    /// A sample of a shape with sharp corners, at arc-length spacing at most
    /// `spacing`: every corner (vertex of a polygon or polyline) is a sample;
    /// each straight piece of length `L` gets `k = ceil(L / spacing)` equal
    /// steps, and each sample inside a piece is moved by up to `jitter / 2`
    /// of a step (the corners never move). A smooth component gets
    /// `ceil(length / spacing)` points evenly spaced in arc length (at least
    /// 3 closed, 2 open), as [`Prepared::uniform`] does. This is a uniform
    /// sample per piece, not an eps-sample: the local feature size of a
    /// polygon vanishes at its corners, so no finite eps-sample exists
    /// there.
    ///
    /// # Errors
    /// [`SampleError::BadParameter`] for a spacing that is not positive and
    /// finite or a jitter outside `[0, 1)`; [`SampleError::TooManyPoints`]
    /// beyond 20 million points.
    pub fn piecewise(&self, spacing: f64, jitter: f64, seed: u64) -> Result<Sample, SampleError> {
        if !(spacing > 0.0 && spacing.is_finite()) {
            return Err(SampleError::BadParameter(
                "spacing must be positive and finite",
            ));
        }
        if !(0.0..1.0).contains(&jitter) {
            return Err(SampleError::BadParameter("jitter must be in [0, 1)"));
        }
        const LIMIT: usize = 20_000_000;
        let total: f64 = self
            .comps
            .iter()
            .map(|t| match t.curve.pieces() {
                Some(p) => p
                    .iter()
                    .map(|(a, b)| ((b.x - a.x).hypot(b.y - a.y) / spacing).ceil())
                    .sum(),
                None => (t.length() / spacing).ceil(),
            })
            .sum();
        if total.is_nan() || total > LIMIT as f64 {
            return Err(SampleError::TooManyPoints(LIMIT));
        }
        let mut rng = Pcg64::seed_from_u64(seed);
        let mut comps = Vec::new();
        for tab in &self.comps {
            let Some(pieces) = tab.curve.pieces() else {
                let closed = tab.curve.is_closed();
                let k = ((tab.length() / spacing).ceil() as usize).max(if closed { 3 } else { 2 });
                let s = self.uniform_one(tab, k, jitter, &mut rng);
                comps.push(s);
                continue;
            };
            let true_len: f64 = pieces
                .iter()
                .map(|(a, b)| (b.x - a.x).hypot(b.y - a.y))
                .sum();
            let scale = if true_len > 0.0 {
                tab.length() / true_len
            } else {
                0.0
            };
            let mut pts = Vec::new();
            let mut lfs = Vec::new();
            let mut u0 = 0.0;
            for &(a, b) in &pieces {
                let l = (b.x - a.x).hypot(b.y - a.y);
                let k = ((l / spacing).ceil() as usize).max(1);
                for j in 0..k {
                    let f = if j == 0 {
                        0.0
                    } else if jitter > 0.0 {
                        (j as f64 + jitter * (rng.random::<f64>() - 0.5)) / k as f64
                    } else {
                        j as f64 / k as f64
                    };
                    pts.push(if j == 0 {
                        a
                    } else {
                        Point::new(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y))
                    });
                    lfs.push(tab.lfs_at((u0 + f * l) * scale));
                }
                u0 += l;
            }
            if !tab.curve.is_closed() {
                if let Some(&(_, b)) = pieces.last() {
                    pts.push(b);
                    lfs.push(tab.lfs_at(tab.length()));
                }
            }
            comps.push((pts, lfs));
        }
        Ok(self.assemble_points(comps))
    }

    /// `k` points of one smooth component evenly spaced in arc length, as
    /// [`Prepared::uniform`] places them.
    fn uniform_one(
        &self,
        tab: &Table,
        k: usize,
        jitter: f64,
        rng: &mut Pcg64,
    ) -> (Vec<Point>, Vec<f64>) {
        let len = tab.length();
        let mut us = Vec::with_capacity(k);
        if tab.curve.is_closed() {
            let phase: f64 = rng.random();
            let h = len / k as f64;
            for i in 0..k {
                let j = if jitter > 0.0 {
                    jitter * (rng.random::<f64>() - 0.5)
                } else {
                    0.0
                };
                us.push(((phase + i as f64 + j) * h).rem_euclid(len));
            }
        } else {
            let h = len / (k - 1) as f64;
            for i in 0..k {
                let j = if jitter > 0.0 && i > 0 && i + 1 < k {
                    jitter * (rng.random::<f64>() - 0.5)
                } else {
                    0.0
                };
                us.push(((i as f64 + j) * h).clamp(0.0, len));
            }
        }
        let pts = us
            .iter()
            .map(|&u| tab.curve.eval(tab.param_at(u)))
            .collect();
        let lfs = us.iter().map(|&u| tab.lfs_at(u)).collect();
        (pts, lfs)
    }

    fn assemble(&self, per_comp: &[Vec<f64>]) -> Sample {
        let comps = self
            .comps
            .iter()
            .zip(per_comp)
            .map(|(tab, us)| {
                (
                    us.iter()
                        .map(|&u| tab.curve.eval(tab.param_at(u)))
                        .collect(),
                    us.iter().map(|&u| tab.lfs_at(u)).collect(),
                )
            })
            .collect();
        self.assemble_points(comps)
    }

    /// A sample from the points (and their lfs) of each component, in curve
    /// order: consecutive points are joined, closed components wrap.
    fn assemble_points(&self, per_comp: Vec<(Vec<Point>, Vec<f64>)>) -> Sample {
        let mut points = Vec::new();
        let mut edges = Vec::new();
        let mut ranges = Vec::new();
        let mut lfs = Vec::new();
        for (tab, (p, f)) in self.comps.iter().zip(per_comp) {
            let b = points.len();
            points.extend(p);
            lfs.extend(f);
            let e = points.len();
            for i in b..e.saturating_sub(1) {
                edges.push((i, i + 1));
            }
            if tab.curve.is_closed() && e - b >= 3 {
                edges.push((b, e - 1));
            }
            ranges.push(b..e);
        }
        edges.sort_unstable();
        Sample {
            points,
            edges,
            ranges,
            lfs,
            curve: self.curve(),
        }
    }

    fn curve(&self) -> Vec<(Vec<Point>, bool)> {
        self.comps
            .iter()
            .map(|t| (t.pts.clone(), t.curve.is_closed()))
            .collect()
    }

    /// The thesis's noise model around a reference sample `reference` drawn
    /// from this shape: each reference point `p` is replaced by
    /// `noise.per_sample` points within `noise.factor * f(p)` of `p`
    /// ([`NoiseKind`] says in which direction), at random distances. With one
    /// point per sample the ground-truth edges stay those of the reference
    /// (consecutive moved samples); with more, [`Sample::edges`] is empty.
    /// Outliers are appended after all components.
    pub fn noisy(
        &self,
        reference: &Sample,
        noise: &Noise,
        seed: u64,
    ) -> Result<Sample, SampleError> {
        if !(noise.factor >= 0.0 && noise.factor.is_finite()) {
            return Err(SampleError::BadParameter(
                "noise factor must be finite and >= 0",
            ));
        }
        if noise.per_sample == 0 {
            return Err(SampleError::BadParameter("noise per_sample must be >= 1"));
        }
        let mut rng = Pcg64::seed_from_u64(seed ^ 0x9E37_79B9_7F4A_7C15);
        let mut points = Vec::new();
        let mut lfs = Vec::new();
        let mut ranges = Vec::new();
        for (c, r) in reference.ranges.iter().enumerate() {
            let b = points.len();
            let tab = &self.comps[c];
            for i in r.clone() {
                let p = reference.points[i];
                let f = reference.lfs[i];
                let d = noise.factor * f;
                for _ in 0..noise.per_sample {
                    let q = match noise.kind {
                        NoiseKind::Normal => {
                            // Normal from the nearest table point's tangent.
                            let k = nearest_in(&tab.pts, p);
                            let (tx, ty) = tab.curve.tangent(tab.t[k]);
                            let u = 2.0 * rng.random::<f64>() - 1.0;
                            Point::new(p.x - ty * u * d, p.y + tx * u * d)
                        }
                        NoiseKind::Disk => {
                            let rho = d * rng.random::<f64>().sqrt();
                            let th = TAU * rng.random::<f64>();
                            Point::new(p.x + rho * th.cos(), p.y + rho * th.sin())
                        }
                    };
                    points.push(q);
                    lfs.push(f);
                }
            }
            ranges.push(b..points.len());
        }
        let edges = if noise.per_sample == 1 {
            reference.edges.clone()
        } else {
            Vec::new()
        };
        if noise.outliers > 0 {
            let (lo, hi) = bbox(self.comps.iter().flat_map(|t| t.pts.iter().copied()));
            let m = 0.1 * (hi.x - lo.x).max(hi.y - lo.y);
            for _ in 0..noise.outliers {
                let x = lo.x - m + (hi.x - lo.x + 2.0 * m) * rng.random::<f64>();
                let y = lo.y - m + (hi.y - lo.y + 2.0 * m) * rng.random::<f64>();
                points.push(Point::new(x, y));
                lfs.push(f64::NAN);
            }
        }
        Ok(Sample {
            points,
            edges,
            ranges,
            lfs,
            curve: self.curve(),
        })
    }
}

fn nearest_in(pts: &[Point], p: Point) -> usize {
    let mut best = (f64::INFINITY, 0);
    for (k, q) in pts.iter().enumerate() {
        let d = (q.x - p.x).powi(2) + (q.y - p.y).powi(2);
        if d < best.0 {
            best = (d, k);
        }
    }
    best.1
}

pub(crate) fn bbox(pts: impl Iterator<Item = Point>) -> (Point, Point) {
    let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
    let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in pts {
        lo.x = lo.x.min(p.x);
        lo.y = lo.y.min(p.y);
        hi.x = hi.x.max(p.x);
        hi.y = hi.y.max(p.y);
    }
    (lo, hi)
}

/// A 2-d tree over points whose nodes know their bounding boxes, for the medial-ball search of
/// the local feature size estimate (`f64` constructions for a sampler, never topology).
struct BoxTree {
    /// Point indices; each node owns a contiguous range.
    order: Vec<usize>,
    nodes: Vec<BoxNode>,
}

struct BoxNode {
    lo: Point,
    hi: Point,
    range: (usize, usize),
    /// The two children, or none for a leaf.
    kids: Option<(usize, usize)>,
}

impl BoxTree {
    const LEAF: usize = 8;

    /// O(n log n): median splits across the longer side of each box.
    fn new(pts: &[Point]) -> BoxTree {
        let mut t = BoxTree {
            order: (0..pts.len()).collect(),
            nodes: Vec::with_capacity(2 * pts.len() / Self::LEAF + 2),
        };
        if !pts.is_empty() {
            t.build(pts, 0, pts.len());
        }
        t
    }

    fn build(&mut self, pts: &[Point], a: usize, b: usize) -> usize {
        let (lo, hi) = bbox(self.order[a..b].iter().map(|&i| pts[i]));
        let k = self.nodes.len();
        self.nodes.push(BoxNode {
            lo,
            hi,
            range: (a, b),
            kids: None,
        });
        if b - a > Self::LEAF {
            let m = a + (b - a) / 2;
            let by_x = hi.x - lo.x >= hi.y - lo.y;
            self.order[a..b].select_nth_unstable_by(m - a, |&i, &j| {
                let (p, q) = (pts[i], pts[j]);
                if by_x {
                    p.x.total_cmp(&q.x)
                } else {
                    p.y.total_cmp(&q.y)
                }
            });
            let l = self.build(pts, a, m);
            let r = self.build(pts, m, b);
            self.nodes[k].kids = Some((l, r));
        }
        k
    }

    /// The radius of the largest ball touching `pts[i]` on the side `n` (a unit vector) that
    /// holds no point: the least `|d|² / (2 d·n)` over the points `i + d` with
    /// `d·n > 10⁻¹² |d|`, infinite if there is none. A box is skipped when no point of it can
    /// qualify (every corner at least `10⁻⁹ ·` the span behind the tangent, far beyond the
    /// rounding of `d·n`) or when it cannot improve the least value found (a value is at least
    /// half the distance, and at least the squared distance over twice the box's largest
    /// `d·n`; both bounds are taken `10⁻⁹` low against rounding). So the value is the minimum
    /// over all points, as a full scan would find it: O(n log n) typically, O(n) per point on
    /// a circle, whose medial ball touches every point.
    fn ball_radius(&self, pts: &[Point], i: usize, (nx, ny): (f64, f64), diag: f64) -> f64 {
        let x = pts[i];
        let tau = 1e-9 * (diag + x.x.abs().max(x.y.abs()));
        let mut best = f64::INFINITY;
        let mut stack = Vec::with_capacity(64);
        if !self.nodes.is_empty() {
            stack.push(0);
        }
        while let Some(k) = stack.pop() {
            let node = &self.nodes[k];
            let (lo, hi) = (node.lo, node.hi);
            let up = [lo.x, hi.x]
                .iter()
                .flat_map(|&cx| [lo.y, hi.y].map(|cy| (cx - x.x) * nx + (cy - x.y) * ny))
                .fold(f64::NEG_INFINITY, f64::max);
            if up < -tau {
                continue;
            }
            // Every value in the box is at least dist² / (2 · up) and dist / 2.
            let dx = (lo.x - x.x).max(x.x - hi.x).max(0.0);
            let dy = (lo.y - x.y).max(x.y - hi.y).max(0.0);
            let dist2 = dx * dx + dy * dy;
            let bound = if up > 0.0 {
                (dist2 / (2.0 * up)).max(0.5 * dist2.sqrt())
            } else {
                0.5 * dist2.sqrt()
            };
            if bound * (1.0 - 1e-9) > best {
                continue;
            }
            match node.kids {
                Some((l, r)) => {
                    stack.push(r);
                    stack.push(l);
                }
                None => {
                    for &j in &self.order[node.range.0..node.range.1] {
                        let y = pts[j];
                        let (dx, dy) = (y.x - x.x, y.y - x.y);
                        let d2 = dx * dx + dy * dy;
                        let dn = dx * nx + dy * ny;
                        if j != i && d2 > 0.0 && dn > 1e-12 * d2.sqrt() {
                            best = best.min(d2 / (2.0 * dn));
                        }
                    }
                }
            }
        }
        best
    }
}

/// A uniform bucket grid over points, for nearest-point distance queries
/// (an `f64` construction used by samplers and metrics, never by topology).
pub(crate) struct Grid {
    lo: Point,
    cell: f64,
    w: usize,
    h: usize,
    start: Vec<usize>,
    items: Vec<usize>,
}

impl Grid {
    /// About one point per cell.
    pub(crate) fn new(pts: &[Point]) -> Grid {
        let (lo, hi) = bbox(pts.iter().copied());
        let n = pts.len().max(1);
        let (wd, ht) = ((hi.x - lo.x).max(0.0), (hi.y - lo.y).max(0.0));
        let area = (wd * ht).max(f64::MIN_POSITIVE);
        // About one point per cell, and at most 2 sqrt(n) + 1 cells a side
        // (so a degenerate bounding box does not make a huge grid).
        let side = 2.0 * (n as f64).sqrt();
        let mut cell = (area / n as f64).sqrt().max(wd.max(ht) / side);
        if !(cell.is_finite() && cell > 0.0) {
            cell = 1.0;
        }
        let w = ((wd / cell) as usize + 1).min(side as usize + 1);
        let h = ((ht / cell) as usize + 1).min(side as usize + 1);
        let cell = cell.max(wd / w as f64).max(ht / h as f64);
        let mut g = Grid {
            lo,
            cell,
            w,
            h,
            start: vec![0; w * h + 1],
            items: vec![0; pts.len()],
        };
        if pts.is_empty() {
            return g;
        }
        let idx: Vec<usize> = pts.iter().map(|&p| g.cell_of(p)).collect();
        for &c in &idx {
            g.start[c + 1] += 1;
        }
        for c in 0..w * h {
            g.start[c + 1] += g.start[c];
        }
        let mut fill = g.start.clone();
        for (i, &c) in idx.iter().enumerate() {
            g.items[fill[c]] = i;
            fill[c] += 1;
        }
        g
    }

    fn coords(&self, p: Point) -> (usize, usize) {
        let cx = (((p.x - self.lo.x) / self.cell).max(0.0) as usize).min(self.w - 1);
        let cy = (((p.y - self.lo.y) / self.cell).max(0.0) as usize).min(self.h - 1);
        (cx, cy)
    }

    fn cell_of(&self, p: Point) -> usize {
        let (cx, cy) = self.coords(p);
        cy * self.w + cx
    }

    /// Distance from `p` to the nearest of `pts` (the points the grid was
    /// built on); `None` if there are none.
    pub(crate) fn nearest_distance(&self, pts: &[Point], p: Point) -> Option<f64> {
        if pts.is_empty() {
            return None;
        }
        let (cx, cy) = self.coords(p);
        let mut best = f64::INFINITY;
        let maxr = self.w.max(self.h);
        for r in 0..=maxr {
            // The ring r: cells at Chebyshev distance r from (cx, cy).
            let x0 = cx.saturating_sub(r);
            let x1 = (cx + r).min(self.w - 1);
            let y0 = cy.saturating_sub(r);
            let y1 = (cy + r).min(self.h - 1);
            for y in y0..=y1 {
                let full_row = y + r == cy || y == cy + r;
                let xs = (x0..=x1).filter(|&x| full_row || x + r == cx || x == cx + r);
                for x in xs {
                    let c = y * self.w + x;
                    for &i in &self.items[self.start[c]..self.start[c + 1]] {
                        let q = pts[i];
                        best = best.min((q.x - p.x).hypot(q.y - p.y));
                    }
                }
            }
            // Every unvisited cell lies beyond one of the square's sides that
            // is not on the grid border; its distance bounds theirs.
            let bound = unvisited_bound(p, self.lo, self.cell, (self.w, self.h), (x0, x1, y0, y1));
            if best <= bound || bound == f64::INFINITY {
                break;
            }
        }
        Some(best)
    }
}

/// A lower bound on the distance from `p` to anything in a cell of a `w × h` grid (origin `lo`,
/// square cells of side `cell`) outside the visited block of cells `x0..=x1 × y0..=y1`: the
/// distance to the nearest side of the block that is not on the grid border, or infinity when
/// the block covers the grid. The ring searches of [`crate::metrics`] and of this module stop
/// when their best distance is at most this bound (an `f64` construction, for distances only).
pub(crate) fn unvisited_bound(
    p: Point,
    lo: Point,
    cell: f64,
    (w, h): (usize, usize),
    (x0, x1, y0, y1): (usize, usize, usize, usize),
) -> f64 {
    let mut bound = f64::INFINITY;
    if x0 > 0 {
        bound = bound.min(p.x - (lo.x + x0 as f64 * cell));
    }
    if x1 + 1 < w {
        bound = bound.min(lo.x + (x1 + 1) as f64 * cell - p.x);
    }
    if y0 > 0 {
        bound = bound.min(p.y - (lo.y + y0 as f64 * cell));
    }
    if y1 + 1 < h {
        bound = bound.min(lo.y + (y1 + 1) as f64 * cell - p.y);
    }
    bound
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue 19 item 3: `lune sample circle --eps 1e10` never finished (the lfs minimum
    /// walked `u1 / len` periods of the table). Every eps now ends at three points per closed
    /// component (and the two end points and fewer steps on open ones).
    #[test]
    fn a_huge_eps_is_sampled_in_bounded_time() {
        for name in Shape::smooth_closed() {
            let p = Shape::named(name).unwrap().prepare();
            for eps in [1e3, 1e6, 1e10, 1e300, f64::MAX] {
                for seed in 0..3 {
                    let s = p.adaptive(eps, 0.3, seed).unwrap();
                    assert_eq!(s.points.len(), 3 * s.ranges.len(), "{name} {eps}");
                }
            }
        }
        let arc = Shape::named("arc").unwrap().prepare();
        assert_eq!(arc.adaptive(1e10, 0.0, 0).unwrap().points.len(), 2);
    }

    #[test]
    fn circle_lfs_is_its_radius() {
        let p = Shape::named("circle").unwrap().prepare();
        for t in [0.0, 0.1, 0.37, 0.9] {
            let f = p.lfs(0, t);
            assert!((f - 1.0).abs() < 1e-3, "lfs {f} at {t}");
        }
    }

    #[test]
    fn ellipse_lfs_at_vertex_is_curvature_radius() {
        // At (a, 0) the radius of curvature is b^2 / a = 0.5 and the medial
        // axis ends there: lfs = 0.5.
        let p = Shape::named("ellipse").unwrap().prepare();
        let f = p.lfs(0, 0.0);
        assert!((f - 0.5).abs() < 2e-3, "lfs {f}");
        // At (0, b) the nearest medial point is the centre... not quite: the
        // medial axis is the segment |x| <= a - b^2/a, so lfs = b = 1.
        let f = p.lfs(0, 0.25);
        assert!((f - 1.0).abs() < 2e-3, "lfs {f}");
    }

    #[test]
    fn annulus_lfs_is_half_the_gap() {
        let p = Shape::named("annulus").unwrap().prepare();
        assert!((p.lfs(0, 0.3) - 0.2).abs() < 1e-3);
        assert!((p.lfs(1, 0.7) - 0.2).abs() < 1e-3);
    }

    #[test]
    fn uniform_truth_is_the_cycle() {
        let p = Shape::named("circle").unwrap().prepare();
        let s = p.uniform(10, 0.0, 7).unwrap();
        assert_eq!(s.points.len(), 10);
        let mut want: Vec<Edge> = (0..9).map(|i| (i, i + 1)).collect();
        want.push((0, 9));
        want.sort_unstable();
        assert_eq!(s.edges, want);
        for q in &s.points {
            assert!((q.x.hypot(q.y) - 1.0).abs() < 1e-12);
        }
        // Evenly spaced: every truth edge has the same length.
        let l: Vec<f64> = s
            .edges
            .iter()
            .map(|&(i, j)| (s.points[i].x - s.points[j].x).hypot(s.points[i].y - s.points[j].y))
            .collect();
        for x in &l {
            assert!((x - l[0]).abs() < 1e-6);
        }
    }

    #[test]
    fn open_curve_has_no_wrap_edge() {
        let p = Shape::named("arc").unwrap().prepare();
        let s = p.uniform(20, 0.3, 1).unwrap();
        assert_eq!(s.edges.len(), 19);
        assert!(!s.edges.contains(&(0, 19)));
        assert!((s.points[0].x - 1.0).abs() < 1e-12);
    }

    #[test]
    fn same_seed_same_sample() {
        let p = Shape::named("blob").unwrap().prepare();
        assert_eq!(
            p.uniform(100, 0.5, 3).unwrap(),
            p.uniform(100, 0.5, 3).unwrap()
        );
        assert_ne!(
            p.uniform(100, 0.5, 3).unwrap(),
            p.uniform(100, 0.5, 4).unwrap()
        );
        assert_eq!(
            p.adaptive(0.3, 0.2, 9).unwrap(),
            p.adaptive(0.3, 0.2, 9).unwrap()
        );
    }

    #[test]
    fn adaptive_is_an_eps_sample() {
        // Every dense curve point has a sample within eps * f.
        for name in ["ellipse", "rose", "blob", "annulus", "spiral"] {
            let shape = Shape::named(name).unwrap();
            let p = shape.prepare();
            let eps = 0.3;
            let s = p.adaptive(eps, 0.3, 5).unwrap();
            let g = Grid::new(&s.points);
            for tab in &p.comps {
                for (k, &x) in tab.pts.iter().enumerate() {
                    let d = g.nearest_distance(&s.points, x).unwrap();
                    assert!(
                        d <= eps * tab.lfs[k] * 1.01 + 1e-9,
                        "{name}: {d} > eps f = {}",
                        eps * tab.lfs[k]
                    );
                }
            }
        }
    }

    #[test]
    fn adaptive_open_curve_ends_at_its_end_point() {
        // Regression: the end point of an open curve was wrapped onto its
        // start (a duplicate), losing the last edge.
        for name in ["arc", "spiral"] {
            let p = Shape::named(name).unwrap().prepare();
            let s = p.adaptive(0.3, 0.2, 1).unwrap();
            let (a, b) = (s.points[0], *s.points.last().unwrap());
            assert_ne!(a, b, "{name}");
            assert_eq!(s.edges.len(), s.points.len() - 1);
            let end = p.shape().components[0].eval(1.0);
            assert!(
                (b.x - end.x).abs() < 1e-9 && (b.y - end.y).abs() < 1e-9,
                "{name}"
            );
        }
    }

    #[test]
    fn adaptive_density_grows_as_eps_falls() {
        let p = Shape::named("limacon").unwrap().prepare();
        let a = p.adaptive(0.4, 0.0, 1).unwrap().points.len();
        let b = p.adaptive(0.1, 0.0, 1).unwrap().points.len();
        assert!(b > 3 * a, "{a} {b}");
    }

    #[test]
    fn piecewise_samples_every_corner_and_respects_the_spacing() {
        for name in Shape::with_corners() {
            let shape = Shape::named(name).unwrap();
            let p = shape.prepare();
            let h = 0.3 * p.shortest_piece();
            let s = p.piecewise(h, 0.3, 4).unwrap();
            let (Curve::Polygon(v) | Curve::Polyline(v)) = &shape.components[0] else {
                panic!("{name} has no corners");
            };
            for c in v {
                assert!(s.points.contains(c), "{name}: corner {c:?} not sampled");
            }
            let closed = shape.components[0].is_closed();
            let n = s.points.len();
            assert_eq!(s.edges.len(), if closed { n } else { n - 1 }, "{name}");
            // Consecutive samples at most (1 + jitter/2) * spacing apart.
            for &(a, b) in &s.edges {
                let (pa, pb) = (s.points[a], s.points[b]);
                assert!(
                    (pb.x - pa.x).hypot(pb.y - pa.y) <= 1.15 * h,
                    "{name} {a}-{b}"
                );
            }
            if !closed {
                assert_eq!(s.points[0], v[0]);
                assert_eq!(s.points[n - 1], *v.last().unwrap());
            }
            assert_eq!(
                p.piecewise(h, 0.3, 4).unwrap(),
                s,
                "{name}: not deterministic"
            );
        }
    }

    #[test]
    fn piecewise_rejects_bad_parameters_and_samples_smooth_shapes_evenly() {
        let p = Shape::named("circle").unwrap().prepare();
        assert!(p.piecewise(0.0, 0.0, 0).is_err());
        assert!(p.piecewise(f64::NAN, 0.0, 0).is_err());
        assert!(p.piecewise(0.1, 1.0, 0).is_err());
        assert!(p.piecewise(1e-12, 0.0, 0).is_err());
        let s = p.piecewise(TAU / 20.0, 0.0, 0).unwrap();
        assert_eq!(s.points.len(), 20);
        assert_eq!(p.shortest_piece(), p.length());
    }

    #[test]
    fn adaptive_refuses_corners() {
        let p = Shape::named("square").unwrap().prepare();
        assert!(matches!(
            p.adaptive(0.2, 0.0, 1),
            Err(SampleError::NotSmooth(_))
        ));
        assert!(p.uniform(40, 0.0, 1).is_ok());
    }

    #[test]
    fn bad_parameters_are_errors() {
        let p = Shape::named("circle").unwrap().prepare();
        assert!(p.adaptive(0.0, 0.0, 1).is_err());
        assert!(p.adaptive(f64::NAN, 0.0, 1).is_err());
        assert!(p.uniform(10, 1.0, 1).is_err());
        assert!(Shape::named("nope").is_err());
    }

    #[test]
    fn noise_stays_within_the_bound() {
        let p = Shape::named("circle").unwrap().prepare();
        let r = p.uniform(200, 0.0, 1).unwrap();
        for kind in [NoiseKind::Normal, NoiseKind::Disk] {
            let noise = Noise {
                factor: 0.1,
                per_sample: 3,
                kind,
                outliers: 5,
            };
            let s = p.noisy(&r, &noise, 2).unwrap();
            assert_eq!(s.points.len(), 605);
            assert!(s.edges.is_empty());
            for (k, q) in s.points.iter().take(600).enumerate() {
                let o = r.points[k / 3];
                let d = (q.x - o.x).hypot(q.y - o.y);
                assert!(d <= 0.1 * 1.0 + 1e-3);
                if kind == NoiseKind::Normal {
                    // Along the normal of the unit circle: the radius changes by d.
                    assert!(((q.x.hypot(q.y) - 1.0).abs() - d).abs() < 1e-3);
                }
            }
        }
        let one = Noise {
            factor: 0.1,
            per_sample: 1,
            kind: NoiseKind::Normal,
            outliers: 0,
        };
        assert_eq!(p.noisy(&r, &one, 2).unwrap().edges, r.edges);
    }

    #[test]
    fn every_catalog_shape_samples() {
        for name in Shape::catalog() {
            let p = Shape::named(name).unwrap().prepare();
            let s = p.uniform(50, 0.2, 11).unwrap();
            assert!(
                s.points.len() >= 50 - 2 && s.points.iter().all(|q| q.is_finite()),
                "{name}"
            );
            for &(i, j) in &s.edges {
                assert!(i < j && j < s.points.len());
            }
        }
    }
}
