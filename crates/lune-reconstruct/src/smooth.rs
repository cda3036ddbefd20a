//! Smoothing along a reconstructed curve (the last step of
//! [`crate::curve::curve_noisy`]): once the edges are fixed, every component
//! is an ordered path or cycle, and each of its points moves onto a circle
//! fitted to a window of its neighbours *along the curve*, a 1-D problem.
//!
//! # Method
//! 1. **Chains**: the components of the (maximum degree 2) graph, each as
//!    its vertex order: paths from their lower-indexed end, then cycles from
//!    their lowest vertex. Isolated vertices and chains of fewer than
//!    `2 MIN_HALF_WINDOW + 1` vertices are not smoothed.
//! 2. **Fit**: the window of half-width `k` around position `j` is the
//!    `2k + 1` consecutive vertices centred on `j` (wrapping on a cycle; on
//!    a path shifted inwards near the ends, so that it keeps `2k + 1`
//!    vertices: one-sided at the ends). Taubin's algebraic circle fit
//!    (G. Taubin, IEEE PAMI 13(11):1115–1138, 1991) of the window's *data*
//!    points: `a (x² + y²) + b x + c y + d = 0` minimising the mean squared
//!    algebraic residual subject to a unit mean squared gradient, i.e. the
//!    smallest eigenvector of a 3×3 moment matrix (centred, scaled). It is a
//!    circle or, when `a` vanishes, a line, so straight parts carry no
//!    curvature and arcs no curvature bias (a local quadratic in arc length,
//!    Savitzky–Golay style, is biased on arcs: its error grows with the
//!    fourth derivative, which a circle has).
//! 3. **Window size from the data**: one `k` per chain, in
//!    `MIN_HALF_WINDOW..=MAX_HALF_WINDOW` (and `2k + 1` at most the chain
//!    length), minimising the leave-one-out cross-validation error: the sum,
//!    over up to `CV_POSITIONS` evenly spaced positions `j`, of the squared
//!    distance from data point `j` to the circle fitted to its window
//!    without it. That estimates noise plus the error of the fit at an
//!    unseen point, so it balances the variance of small windows against the
//!    curvature change that large ones cannot follow, with no noise model
//!    and no tuned scale.
//! 4. **Projection**: vertex `j` moves to the closest point of the circle
//!    fitted to its window (Pratt-normalised signed distance
//!    `2F / (1 + sqrt(1 + 4aF))`, along the gradient). For `k >= 4` one fit
//!    serves a block of `k / 2` consecutive positions (its window centred on
//!    the block, so each point is at most `k / 4` positions off the centre):
//!    neighbouring windows share all but a few points, and this halves the
//!    cost at 10⁶ points. For `k <= 3` every position has its own fit.
//!
//! 5. **Refinement**: every edge of a smoothed chain gets a midpoint by the
//!    four-point interpolatory rule of Dyn, Levin and Gregory,
//!    `(9 (p₁ + p₂) − (p₀ + p₃)) / 16` on the smoothed vertices (on a path's
//!    end edge the quadratic rule `(6 p₁ + 12 p₂ − 2 p₃) / 16` through the
//!    end `p₁` and the next two), and the edge becomes two. A polygon with
//!    one vertex per sample cuts every arc by its sagitta, `r (1 − cos θ/2)`
//!    for an edge subtending `θ`: at the sweep's eps 0.2 (19–20 samples on a
//!    circle) that is 0.5% of the bounding-box diagonal, half the 1% goal
//!    for a noisy sample. The four-point rule
//!    reproduces cubics, so the midpoint of a circle's edge is off by
//!    `O(θ⁴ r)` (0.05% of the radius at 16 edges) instead of `θ² r / 8`;
//!    one level is enough. Measured on the noisy sweep (50 instances per
//!    level, seeds 0–4): median Hausdorff/diagonal 0.79 → 0.67% (D 0.05),
//!    1.49 → 1.40% (D 0.1), 2.87 → 2.52% (D 0.2).
//!
//! Windows whose data points are exactly collinear (exact
//! [`lune_predicates::orient2d`] on every consecutive triple, with distinct
//! points) are not fitted: their centre vertex keeps its position, so exactly
//! collinear input does not move (and the midpoints of evenly spaced
//! collinear points are their midpoints, up to the rounding of the rule's
//! sums: bit for bit on small integer coordinates). The vertices keep their
//! indices and the graph's shape: the refinement only subdivides edges, so
//! contracting the midpoints gives back `curve`'s edges.
//!
//! # References
//! G. Taubin, "Estimation of planar curves, surfaces and nonplanar space
//! curves defined by implicit equations", IEEE PAMI 13(11):1115–1138, 1991.
//! V. Pratt, "Direct least-squares fitting of algebraic surfaces", SIGGRAPH
//! 1987 (the normalisation). N. Chernov, *Circular and Linear Regression*,
//! CRC 2010 (Newton's method on the characteristic polynomial, geometric
//! distances from algebraic parameters). I.-K. Lee, CAGD 17(2):161–177, 2000 (curve smoothing after
//! ordering). N. Dyn, D. Levin, J. A. Gregory, "A 4-point interpolatory
//! subdivision scheme for curve design", CAGD 4(4):257–268, 1987.
//!
//! # Complexity
//! Window moments are power sums up to degree 4, sliding (one point in, one
//! out per step, recomputed from scratch every `2k + 1` steps around a new
//! local origin so that rounding does not accumulate): `O(1)` per fit and
//! `O(n)` for the projections; the cross-validation is
//! `O(CV_POSITIONS · k²)` per chain with `k <= MAX_HALF_WINDOW`. `O(n)`
//! overall, `O(n · k)` in the worst case of many short chains. At 10⁶ noisy
//! points (394,297 kept, one component, `k = 4`) the step costs about 40 ms
//! and `curve_noisy`'s pass over the groups 4–5 ms; the Taubin pair it
//! replaced cost 9 ms (`curve_timing`, temporary timers).
//!
//! # Exactness
//! The output points are inexact `f64` constructions. The only decision,
//! "is this window exactly collinear", is an exact predicate; the choice of
//! `k` compares `f64` errors (a construction parameter, not topology).

use lune_predicates::{orient2d, Orientation, Point};

use crate::Edge;

/// Smallest half-width of a window (5 points: a circle has 3 parameters).
pub const MIN_HALF_WINDOW: usize = 2;

/// Largest half-width of a window (17 points). On the noisy sweep the
/// cross-validation picks the cap on a few chains only; 16 gave the same
/// figures.
pub const MAX_HALF_WINDOW: usize = 8;

/// Positions per chain at which the cross-validation error is evaluated.
pub const CV_POSITIONS: usize = 64;

/// The components of a graph of maximum degree 2 as ordered vertex lists:
/// `order[start[c]..start[c + 1]]` is component `c` (a path from an end, or a
/// cycle), `closed[c]` says which. Isolated vertices are left out.
struct Chains {
    order: Vec<u32>,
    start: Vec<usize>,
    closed: Vec<bool>,
}

fn chains(n: usize, edges: &[Edge]) -> Chains {
    let mut nb = vec![[u32::MAX; 2]; n];
    let mut len = vec![0u8; n];
    for &(a, b) in edges {
        for (u, v) in [(a, b), (b, a)] {
            debug_assert!(len[u] < 2, "smooth: degree above 2 at {u}");
            if len[u] < 2 {
                nb[u][usize::from(len[u])] = v as u32;
                len[u] += 1;
            }
        }
    }
    let mut seen = vec![false; n];
    let mut out = Chains {
        order: Vec::with_capacity(n),
        start: vec![0],
        closed: Vec::new(),
    };
    // Paths first (from their lower-indexed end), then cycles.
    for (want, closed) in [(1u8, false), (2u8, true)] {
        for s in 0..n {
            if seen[s] || len[s] != want {
                continue;
            }
            let (mut prev, mut cur) = (u32::MAX, s as u32);
            loop {
                seen[cur as usize] = true;
                out.order.push(cur);
                let c = cur as usize;
                let next = nb[c][..usize::from(len[c])]
                    .iter()
                    .copied()
                    .find(|&x| x != prev && !seen[x as usize]);
                match next {
                    Some(x) => {
                        prev = cur;
                        cur = x;
                    }
                    None => break,
                }
            }
            out.start.push(out.order.len());
            out.closed.push(closed);
        }
    }
    out
}

/// Power sums `sum u^a v^b` (`a + b <= 4`) of points in a local frame
/// `u = (x - o.x) / s`, `v = (y - o.y) / s`.
#[derive(Clone, Copy)]
struct Sums {
    o: Point,
    s: f64,
    inv_s: f64,
    m: f64,
    /// `p[a][b]` for `a + b <= 4`.
    p: [[f64; 5]; 5],
}

impl Sums {
    fn new(o: Point, s: f64) -> Self {
        Sums {
            o,
            s,
            inv_s: 1.0 / s,
            m: 0.0,
            p: [[0.0; 5]; 5],
        }
    }

    fn update(&mut self, q: Point, sign: f64) {
        let (u, v) = ((q.x - self.o.x) * self.inv_s, (q.y - self.o.y) * self.inv_s);
        let us = [1.0, u, u * u, u * u * u, u * u * u * u];
        let vs = [1.0, v, v * v, v * v * v, v * v * v * v];
        self.m += sign;
        for (a, &ua) in us.iter().enumerate() {
            for (b, &vb) in vs[..5 - a].iter().enumerate() {
                self.p[a][b] += sign * ua * vb;
            }
        }
    }

    /// Taubin's circle fit of the points summed (see the module docs).
    fn fit(&self) -> Option<Fit> {
        let m = self.m;
        if m < 3.0 {
            return None;
        }
        let im = 1.0 / m;
        let e = |a: usize, b: usize| self.p[a][b] * im;
        let (a, b) = (e(1, 0), e(0, 1));
        let (uu, uv, vv) = (e(2, 0), e(1, 1), e(0, 2));
        let (uuu, uuv, uvv, vvv) = (e(3, 0), e(2, 1), e(1, 2), e(0, 3));
        // Central moments from the raw ones (binomial expansion).
        let mxx = uu - a * a;
        let mxy = uv - a * b;
        let myy = vv - b * b;
        let c30 = uuu - 3.0 * a * uu + 2.0 * a * a * a;
        let c03 = vvv - 3.0 * b * vv + 2.0 * b * b * b;
        let c21 = uuv - b * uu - 2.0 * a * uv + 2.0 * a * a * b;
        let c12 = uvv - a * vv - 2.0 * b * uv + 2.0 * a * b * b;
        let c40 = e(4, 0) - 4.0 * a * uuu + 6.0 * a * a * uu - 3.0 * a * a * a * a;
        let c04 = e(0, 4) - 4.0 * b * vvv + 6.0 * b * b * vv - 3.0 * b * b * b * b;
        let c22 =
            e(2, 2) - 2.0 * b * uuv - 2.0 * a * uvv + b * b * uu + a * a * vv + 4.0 * a * b * uv
                - 3.0 * a * a * b * b;
        let (mu, mv) = (a, b);
        let mxz = c30 + c12;
        let myz = c21 + c03;
        let mzz = c40 + 2.0 * c22 + c04;
        let mz = mxx + myy;
        if !(mz > 0.0 && mz.is_finite()) {
            return None;
        }
        // Minimise mean F^2 subject to mean |grad F|^2 = 4 a^2 mz + b^2 + c^2
        // = 1, with d = -a mz eliminated; in a' = 2 sqrt(mz) a this is the
        // smallest eigenvector of a symmetric PSD matrix.
        let h = 1.0 / (2.0 * mz.sqrt());
        let vz = (mzz - mz * mz).max(0.0);
        let e = smallest_eigen([
            [vz * h * h, mxz * h, myz * h],
            [mxz * h, mxx, mxy],
            [myz * h, mxy, myy],
        ])?;
        let a = e[0] * h;
        Some(Fit {
            o: Point::new(self.o.x + mu * self.s, self.o.y + mv * self.s),
            s: self.s,
            a,
            b: e[1],
            c: e[2],
            d: -a * mz,
        })
    }
}

/// An algebraic circle (or line) `a (x² + y²) + b x + c y + d = 0` in a
/// local frame (origin `o`, coordinates divided by `s`), with
/// `b² + c² − 4ad = 1` (Pratt's normalisation, which Taubin's constraint
/// equals for centred data).
#[derive(Clone, Copy, Debug)]
struct Fit {
    o: Point,
    s: f64,
    a: f64,
    b: f64,
    c: f64,
    d: f64,
}

impl Fit {
    /// Signed geometric distance of `p` to the circle (in input units) and
    /// its closest point on it.
    fn closest(&self, p: Point) -> Option<(f64, Point)> {
        let (x, y) = ((p.x - self.o.x) / self.s, (p.y - self.o.y) / self.s);
        let f = self.a * (x * x + y * y) + self.b * x + self.c * y + self.d;
        let g = (1.0 + 4.0 * self.a * f).max(0.0);
        let dist = 2.0 * f / (1.0 + g.sqrt());
        let (gx, gy) = (2.0 * self.a * x + self.b, 2.0 * self.a * y + self.c);
        let gn = (gx * gx + gy * gy).sqrt();
        if !(gn > 0.0 && dist.is_finite()) {
            return None;
        }
        let q = Point::new(
            self.o.x + (x - dist * gx / gn) * self.s,
            self.o.y + (y - dist * gy / gn) * self.s,
        );
        (q.x.is_finite() && q.y.is_finite()).then_some((dist * self.s, q))
    }
}

/// A unit eigenvector of the smallest eigenvalue of a symmetric positive
/// semi-definite 3×3 matrix: Newton's method on the characteristic
/// polynomial from 0 (monotone: the polynomial is increasing and concave left
/// of its smallest root), then the largest cross product of two rows of
/// `M − λI`. `None` when the eigenvector is not determined (a double
/// smallest eigenvalue, or a zero matrix).
fn smallest_eigen(m: [[f64; 3]; 3]) -> Option<[f64; 3]> {
    let (a, b, c) = (m[0][0], m[1][1], m[2][2]);
    let (d, e, f) = (m[0][1], m[0][2], m[1][2]);
    let tr = a + b + c;
    if !(tr > 0.0 && tr.is_finite()) {
        return None;
    }
    let c1 = a * b + a * c + b * c - d * d - e * e - f * f;
    let c0 = a * (b * c - f * f) - d * (d * c - f * e) + e * (d * f - b * e);
    // q(x) = x^3 - tr x^2 + c1 x - c0, increasing and concave on [0, root].
    let mut x: f64 = 0.0;
    for _ in 0..64 {
        let q = ((x - tr) * x + c1) * x - c0;
        let dq = (3.0 * x - 2.0 * tr) * x + c1;
        if dq.is_nan() || dq <= 0.0 {
            break;
        }
        let nx = x - q / dq;
        if nx.is_nan() || nx <= x {
            break;
        }
        // Converged when the step is below 1e-13 of the root (or of the
        // trace, for a root at 0).
        let done = nx - x <= 1e-13 * nx.max(1e-3 * tr);
        x = nx;
        if done {
            break;
        }
    }
    let r = [[a - x, d, e], [d, b - x, f], [e, f, c - x]];
    let cross = |u: [f64; 3], v: [f64; 3]| {
        [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ]
    };
    let n2 = |v: [f64; 3]| v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
    let best = [cross(r[0], r[1]), cross(r[0], r[2]), cross(r[1], r[2])]
        .into_iter()
        .max_by(|u, v| n2(*u).total_cmp(&n2(*v)))?;
    let nn = n2(best).sqrt();
    if nn.is_nan() || nn <= 1e-24 * tr * tr {
        return None;
    }
    Some([best[0] / nn, best[1] / nn, best[2] / nn])
}

/// One chain: its data points in order, and for each position whether the
/// window test "exactly collinear" can pass there.
struct Chain<'a> {
    data: &'a [Point],
    closed: bool,
    /// `bent[t]` counts the positions before `t` (cyclically from 0) whose
    /// triple `(t-1, t, t+1)` is not exactly collinear with distinct points.
    bent: Vec<u32>,
}

impl<'a> Chain<'a> {
    fn new(data: &'a [Point], closed: bool) -> Self {
        let m = data.len();
        let mut bent = Vec::with_capacity(m + 1);
        bent.push(0);
        for t in 0..m {
            let straight = if closed || (t > 0 && t + 1 < m) {
                let (a, b, c) = (data[(t + m - 1) % m], data[t], data[(t + 1) % m]);
                a != b && b != c && orient2d(a, b, c) == Orientation::Collinear
            } else {
                true // an end of a path has no triple of its own
            };
            bent.push(bent[t] + u32::from(!straight));
        }
        Chain { data, closed, bent }
    }

    fn len(&self) -> usize {
        self.data.len()
    }

    /// First position of the window of half-width `k` around `j`.
    fn lo(&self, j: usize, k: usize) -> usize {
        let m = self.len();
        if self.closed {
            (j + m - k) % m
        } else {
            j.saturating_sub(k).min(m - (2 * k + 1))
        }
    }

    fn at(&self, t: usize) -> Point {
        self.data[t % self.len()]
    }

    /// Whether the `size` points from `lo` are exactly collinear: every
    /// interior triple is collinear with distinct points (so all lie on the
    /// line through the first two).
    fn straight(&self, lo: usize, size: usize) -> bool {
        let m = self.len();
        if size < 3 {
            return true;
        }
        // Interior positions lo+1 ..= lo+size-2 (cyclic).
        let (first, count) = ((lo + 1) % m, size - 2);
        let end = first + count;
        let n = if end <= m {
            self.bent[end] - self.bent[first]
        } else {
            (self.bent[m] - self.bent[first]) + self.bent[end - m]
        };
        n == 0
    }

    fn sums(&self, lo: usize, size: usize, skip: Option<usize>) -> Sums {
        let o = self.at(lo + size / 2);
        let s = (0..size)
            .map(|t| self.at(lo + t))
            .map(|q| (q.x - o.x).abs().max((q.y - o.y).abs()))
            .fold(0.0, f64::max);
        let mut sums = Sums::new(o, if s > 0.0 && s.is_finite() { s } else { 1.0 });
        for t in 0..size {
            if Some((lo + t) % self.len()) != skip {
                sums.update(self.at(lo + t), 1.0);
            }
        }
        sums
    }

    /// The half-width minimising the leave-one-out error (ties: the smaller).
    fn choose_k(&self) -> usize {
        let m = self.len();
        let kmax = MAX_HALF_WINDOW.min((m - 1) / 2);
        let step = m.div_ceil(CV_POSITIONS).max(1);
        let mut best = (f64::INFINITY, MIN_HALF_WINDOW);
        for k in MIN_HALF_WINDOW..=kmax {
            let size = 2 * k + 1;
            let mut err = 0.0;
            for j in (0..m).step_by(step) {
                let lo = self.lo(j, k);
                if self.straight(lo, size) {
                    continue; // the point lies on its neighbours' line
                }
                let fit = self.sums(lo, size, Some(j)).fit();
                if let Some((dist, _)) = fit.and_then(|f| f.closest(self.data[j])) {
                    err += dist * dist;
                }
            }
            if err < best.0 {
                best = (err, k);
            }
        }
        best.1
    }
}

/// Smooths along the chains of `edges` (maximum degree 2): each vertex `v`
/// of a chain long enough moves to the closest point, to `pos[v]`, of the
/// circle fitted to the points `data` of its window (see the module docs);
/// other vertices, and those whose window is exactly collinear, get
/// `keep[v]`. Then every edge of those chains is split at its four-point
/// midpoint. Returns the vertices (indices kept) followed by the midpoints,
/// and the edges over them (`i < j`, sorted).
pub(crate) fn smooth_along(
    data: &[Point],
    pos: &[Point],
    keep: &[Point],
    edges: &[Edge],
) -> (Vec<Point>, Vec<Edge>) {
    let ch = chains(keep.len(), edges);
    let mut out = keep.to_vec();
    let mut cd: Vec<Point> = Vec::new();
    for c in 0..ch.closed.len() {
        let order = &ch.order[ch.start[c]..ch.start[c + 1]];
        let m = order.len();
        if m < 2 * MIN_HALF_WINDOW + 1 {
            continue;
        }
        cd.clear();
        cd.extend(order.iter().map(|&v| data[v as usize]));
        let chain = Chain::new(&cd, ch.closed[c]);
        let k = chain.choose_k();
        let size = 2 * k + 1;
        // One fit per block of `b` consecutive positions, its window centred
        // on the block. Sliding sums over the window [lo, lo + size),
        // recomputed from scratch (around the window's middle) every `size`
        // slides.
        let b = (k / 2).max(1);
        let mut lo = chain.lo((b - 1) / 2, k);
        let mut sums = chain.sums(lo, size, None);
        let mut since = 0;
        for j0 in (0..m).step_by(b) {
            let next = chain.lo((j0 + (b - 1) / 2).min(m - 1), k);
            while lo != next {
                if since < size {
                    sums.update(chain.at(lo), -1.0);
                    sums.update(chain.at(lo + size), 1.0);
                    since += 1;
                    lo = (lo + 1) % m;
                } else {
                    lo = next;
                    sums = chain.sums(lo, size, None);
                    since = 0;
                }
            }
            if chain.straight(lo, size) {
                continue;
            }
            let Some(fit) = sums.fit() else { continue };
            for &v in &order[j0..(j0 + b).min(m)] {
                let v = v as usize;
                if let Some((_, q)) = fit.closest(pos[v]) {
                    out[v] = q;
                }
            }
        }
    }
    refine(out, &ch, edges)
}

/// Step 5 of the module docs: splits every edge of each chain of at least
/// `2 MIN_HALF_WINDOW + 1` vertices at its four-point midpoint (appended to
/// `pts`); other edges stay. The output edges are sorted by a pass over the
/// vertices (each has at most two), not by a general sort.
fn refine(mut pts: Vec<Point>, ch: &Chains, edges: &[Edge]) -> (Vec<Point>, Vec<Edge>) {
    let n = pts.len();
    // up[v]: the larger ends of v's edges (at most two), NONE if unused.
    const NONE: usize = usize::MAX;
    let mut up = vec![[NONE; 2]; n];
    let mut add = |a: usize, b: usize| {
        let (lo, hi) = (a.min(b), a.max(b));
        let slot = &mut up[lo];
        let i = usize::from(slot[0] != NONE);
        debug_assert!(slot[i] == NONE, "refine: degree above 2 at {lo}");
        slot[i] = hi;
    };
    let mut split = vec![false; n];
    let mut mids = Vec::new();
    for c in 0..ch.closed.len() {
        let order = &ch.order[ch.start[c]..ch.start[c + 1]];
        let m = order.len();
        if m < 2 * MIN_HALF_WINDOW + 1 {
            continue;
        }
        let closed = ch.closed[c];
        let at = |j: usize| pts[order[j % m] as usize];
        let edges_here = if closed { m } else { m - 1 };
        for j in 0..edges_here {
            let (p1, p2) = (at(j), at(j + 1));
            // (weights, points): the four-point rule, or the quadratic one
            // on a path's end edges.
            let q = if !closed && j == 0 {
                combine([(6.0, p1), (12.0, p2), (-2.0, at(2))])
            } else if !closed && j + 2 == m {
                combine([(12.0, p1), (6.0, p2), (-2.0, at(j + m - 1))])
            } else {
                combine([
                    (-1.0, at(j + m - 1)),
                    (9.0, p1),
                    (9.0, p2),
                    (-1.0, at(j + 2)),
                ])
            };
            let mid = n + mids.len();
            mids.push(q);
            let (u, w) = (order[j] as usize, order[(j + 1) % m] as usize);
            add(u, mid);
            add(w, mid);
        }
        for &v in order {
            split[v as usize] = true;
        }
    }
    for &(a, b) in edges {
        if !split[a] {
            add(a, b);
        }
    }
    pts.extend(mids);
    let mut out = Vec::with_capacity(edges.len() * 2);
    for (v, mut s) in up.into_iter().enumerate() {
        if s[1] < s[0] {
            s.swap(0, 1);
        }
        out.extend(s.iter().filter(|&&w| w != NONE).map(|&w| (v, w)));
    }
    (pts, out)
}

/// `Σ wᵢ pᵢ / 16` (weights summing to 16).
fn combine<const K: usize>(t: [(f64, Point); K]) -> Point {
    let x = t.iter().map(|(w, p)| w * p.x).sum::<f64>() / 16.0;
    let y = t.iter().map(|(w, p)| w * p.y).sum::<f64>() / 16.0;
    Point::new(x, y)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn circle(n: usize, r: f64) -> Vec<Point> {
        (0..n)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / n as f64;
                Point::new(3.0 + r * a.cos(), -2.0 + r * a.sin())
            })
            .collect()
    }

    #[test]
    fn taubin_fit_recovers_an_exact_circle() {
        let p = circle(7, 2.5);
        let mut s = Sums::new(p[0], 1.0);
        for &q in &p {
            s.update(q, 1.0);
        }
        let f = s.fit().unwrap();
        // Every point is on the fit, and a point outside projects radially.
        for &q in &p {
            assert!(f.closest(q).unwrap().0.abs() < 1e-12);
        }
        let (d, q) = f.closest(Point::new(3.0 + 4.0, -2.0)).unwrap();
        assert!((d - 1.5).abs() < 1e-12 && (q.x - 5.5).abs() < 1e-12 && q.y.abs() - 2.0 < 1e-12);
    }

    #[test]
    fn taubin_fit_of_nearly_collinear_points_is_a_line() {
        let p: Vec<Point> = (0..9)
            .map(|i| Point::new(i as f64, 1e-9 * f64::from(i % 2)))
            .collect();
        let mut s = Sums::new(p[4], 4.0);
        for &q in &p {
            s.update(q, 1.0);
        }
        let f = s.fit().unwrap();
        let (_, q) = f.closest(Point::new(2.0, 1.0)).unwrap();
        assert!((q.x - 2.0).abs() < 1e-6 && q.y.abs() < 1e-6, "{q:?}");
    }

    #[test]
    fn sliding_sums_equal_fresh_sums() {
        let p = circle(40, 1e6);
        let mut s = Sums::new(p[3], 1e6);
        for &q in &p[0..9] {
            s.update(q, 1.0);
        }
        for t in 0..20 {
            s.update(p[t], -1.0);
            s.update(p[t + 9], 1.0);
        }
        let mut f = Sums::new(p[3], 1e6);
        for &q in &p[20..29] {
            f.update(q, 1.0);
        }
        for a in 0..5 {
            for b in 0..5 - a {
                assert!((s.p[a][b] - f.p[a][b]).abs() < 1e-9 * (1.0 + f.p[a][b].abs()));
            }
        }
    }

    #[test]
    fn refine_splits_the_edges_of_long_chains_only() {
        // Path 0-1-2-3-4-5 (6 points, on the x axis), cycle 6..=11 (a
        // hexagon), a 4-point path 12-13-14-15 (too short: left alone) and
        // an isolated vertex 16.
        let mut pts: Vec<Point> = (0..6).map(|i| Point::new(f64::from(i), 0.0)).collect();
        pts.extend(circle(6, 1.0));
        pts.extend((0..4).map(|i| Point::new(f64::from(i), 5.0)));
        pts.push(Point::new(9.0, 9.0));
        let mut edges = vec![(0, 1), (1, 2), (2, 3), (3, 4), (4, 5)];
        edges.extend(
            (0..6)
                .map(|i| (6 + i, 6 + (i + 1) % 6))
                .map(|(a, b)| (a.min(b), a.max(b))),
        );
        edges.extend([(12, 13), (13, 14), (14, 15)]);
        let ch = chains(pts.len(), &edges);
        let (out, e) = refine(pts.clone(), &ch, &edges);
        // 5 + 6 midpoints after the 17 vertices, which keep their positions.
        assert_eq!(out.len(), 17 + 11);
        assert_eq!(out[..17], pts[..]);
        // Sorted, no repeats, degree at most 2, every midpoint between the
        // two ends of the edge it split.
        assert!(e.windows(2).all(|w| w[0] < w[1]));
        let mut deg = vec![0; out.len()];
        for &(a, b) in &e {
            assert!(a < b && b < out.len());
            deg[a] += 1;
            deg[b] += 1;
        }
        assert!(deg.iter().all(|&d| d <= 2));
        assert_eq!(deg[16], 0);
        assert_eq!(e.len(), 2 * 11 + 3);
        assert!(e.contains(&(12, 13)) && e.contains(&(13, 14)) && e.contains(&(14, 15)));
        // The path's midpoints: the exact midpoints of its evenly spaced
        // collinear points (the quadratic rule at the ends, the four-point
        // rule inside); the hexagon's: on its circle to the rule's accuracy,
        // 1 - (9 cos 30° - cos 90°) / 8 = 2.6% of the radius for 6 edges.
        let mut path_mids: Vec<f64> = (17..28)
            .filter(|&m| out[m].y == 0.0)
            .map(|m| out[m].x)
            .collect();
        path_mids.sort_by(f64::total_cmp);
        assert_eq!(path_mids, vec![0.5, 1.5, 2.5, 3.5, 4.5]);
        for m in out[17..].iter().filter(|q| q.y != 0.0) {
            let r = (m.x - 3.0).hypot(m.y + 2.0);
            let expect = (9.0 * (std::f64::consts::PI / 6.0).cos()) / 8.0;
            assert!((r - expect).abs() < 1e-12, "{m:?}: radius {r}");
        }
    }

    #[test]
    fn chains_are_paths_then_cycles() {
        // Path 4-2-0, cycle 1-3-5, isolated 6.
        let c = chains(7, &[(0, 2), (2, 4), (1, 3), (3, 5), (1, 5)]);
        assert_eq!(c.order, vec![0, 2, 4, 1, 3, 5]);
        assert_eq!(c.start, vec![0, 3, 6]);
        assert_eq!(c.closed, vec![false, true]);
    }
}
