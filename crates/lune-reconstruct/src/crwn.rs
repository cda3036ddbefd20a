//! CRWN: the thesis's noise filter (a moving prune circle), then CR.
//!
//! # Definition (Das, MSc thesis, ch. 4), with lune's choices
//! 1. **Radius.** `rho` = the mean, over the samples, of the smallest
//!    distance from a sample to the vertices of its Voronoi cell; the
//!    thesis's prune circle has radius `r = rho / 2` ([`RadiusRule::Thesis`]).
//!    lune's default ([`RadiusRule::Select`]) tries `r = rho/2 · √2^j` for
//!    `j = 0 … 6` and keeps the smallest radius whose result (CR on `S'`) has
//!    the fewest vertices of degree other than 2 (see [`RadiusRule`] for why);
//!    [`CrwnParams::radius`] overrides both.
//!    The smallest distance to a cell vertex is the smallest circumradius of
//!    the Delaunay triangles at the sample. Hull cells follow the CR policy
//!    ([`HullPolicy`]): `Finite` takes the finite vertices (samples with none
//!    are left out of the mean); `Infinite` leaves hull samples out of the
//!    mean; `Clip` takes the corners of the cell clipped to the enlarged box.
//!    If no sample has a cell vertex (fewer than three non-collinear
//!    distinct points) and no radius is given, the filter is the identity.
//! 2. **Seed** `SP` = the remaining sample with the smallest `y`; ties: the
//!    smallest `x` (distinct points cannot tie further).
//! 3. **Inside.** The remaining samples in the circle of radius `r` about
//!    `SP`; by default the *closed* disk ([`Boundary`]), so a point exactly on
//!    the circle is inside. Decided by the exact [`compare_distance_to`].
//! 4. **Candidate.** The pairs of inside points, farthest first (exact
//!    [`compare_lengths`]; equal lengths: the pair with the smaller sorted
//!    input indices first). A pair's midpoint `p*` is *valid* if it is not
//!    inside the previous prune circle (same [`Boundary`] convention, exact
//!    [`compare_distance_to`] on the constructed midpoint); the first valid
//!    pair wins. The first circle has no previous one: its farthest pair wins.
//!    - One point inside (only `SP`): [`SinglePoint::Keep`] (default) adds
//!      `SP` itself; `Drop` adds nothing (it is treated as an outlier).
//!    - No valid pair: [`NoValidPair::Seed`] (default) adds `SP` itself,
//!      which is always valid (every remaining point lies outside the
//!      previous circle, since the points inside it were discarded);
//!      `Skip` adds nothing.
//! 5. Add `p*` to `S'`; discard every inside point.
//! 6. **Next seed** = the remaining point closest to the current circle.
//!    Every remaining point is outside it, so this is the remaining point
//!    closest to its centre (exact [`compare_distance`]; ties: smaller input
//!    index). When a component is used up the walk *jumps* to the nearest
//!    point of another (recorded as [`PruneCircle::jump`]: the new seed is
//!    farther than `2r` from the old centre).
//! 7. Repeat until no point remains. 8. CR on `S'`.
//!
//! # Exactness
//! `rho` and the midpoints are `f64` *constructions* (inexact). Given them,
//! every decision (inside, validity, farthest pair, nearest seed) is an exact
//! predicate on those `f64` values, so the walk is reproducible.
//!
//! # Complexity
//! The triangulation (O(n log n)) gives `rho`. The walk keeps the remaining
//! points in a static 2-d tree with a count of remaining points per subtree:
//! "inside the circle" is a range search, "nearest remaining" a pruned
//! nearest-neighbour search, both O(log n + output) expected. The tree is
//! built once per point set (the radius selection copies it for each of its
//! walks); its nodes hold their points (no indirection); the range search
//! tests a point exactly only inside the circle's bounding square, and the
//! nearest search compares `f64` squared distances first, falling back to
//! the exact predicate within their rounding error. Step 4 in a
//! circle of `k` points, with the same decisions as the definition:
//! 1. **The longest pairs**, O(k log k): the convex hull of the circle's
//!    positions (exact [`orient2d`]), every antipodal pair by rotating
//!    calipers (exact [`compare_directions`]), their exact maximum
//!    ([`compare_lengths`]): every pair at the diameter, ties and duplicate
//!    points included. When one of them is valid, the first valid one and the
//!    count of those before it (binary searches over each position's
//!    indices) are the answer. This is the case on clean samples, where a
//!    circle holds Θ(n) points (the seed lies at the previous circle and the
//!    points behind it are gone: the farthest pair is valid).
//! 2. **A branch and bound** (the private module `search`) when every longest pair is
//!    invalid, for circles of at least 48 points (a circle in a
//!    two-dimensional cloud: its farthest points are the tips of the crescent
//!    the previous circle left, their midpoint inside it; or a dense arc just
//!    outside the previous circle, whose long chords all have their midpoints
//!    inside it): pairs of nodes of a 2-d tree over the circle's points,
//!    skipped whole only on a proof about every pair in them (every rounded
//!    midpoint inside the previous disk: four exact predicates on the
//!    corners of a box, by monotone rounding and convexity; or every pair
//!    exactly shorter, or for the count longer, than the answer: `f64`
//!    bounds through `surely_shorter`); every other pair is decided as the
//!    definition decides it. It finds the first valid pair, then counts the
//!    pairs before it without listing them. O(k) memory.
//! 3. **The quadratic passes**, for circles of fewer than 48 points whose
//!    longest pairs are invalid: one pass keeps the 32 pairs with the largest
//!    `f64` length keys; their exact order gives the answer when the
//!    certificate holds (every pair left out is exactly shorter than the
//!    chosen one), else the definition's exact sort of every pair.
//!
//! The adversarial family (a dense arc just outside the previous circle,
//! radius about the arc's: all but Θ(k) of the circle's Θ(k²) pairs are
//! rejected) took O(k² log k) time and O(k²) memory (the definition's sort:
//! 1.2 s, 3.9 s, 14 s CPU at 10³, 2·10³, 4·10³ points, more than 300 s at
//! 10⁴, 80 GB of pairs at 10⁵); the branch and bound visits O(k log k) node
//! and point pairs there (counted by
//! `issue_19_item_5_crwn_adversarial_arc_does_no_quadratic_work`; under
//! 0.01 s, 0.07 s, 0.9–1.3 s CPU at 10³, 10⁴, 10⁵, `crwn_timing arc`, loaded
//! machine).
//!
//! **No O(k log k) worst case is claimed, and why.** The rejected count is
//! part of the output (the viewer shows it), and it is a distance count.
//! With the previous centre `p` at the origin, a pair's (true) midpoint is
//! inside the previous circle iff `|a + b| ≤ 2r`. Put two clusters `A` and
//! `B` of `k/2` points each, of diameter `δ`, at angles `±α` on the circle of
//! radius `R` about `p`, with `R cos α < r` (every `A × B` chord has its
//! midpoint inside the previous circle); a pair `u`, `v` at radius `R'`
//! beside `A` and `B` with `R' cos α > r > (R + R')/2 · cos α` (its midpoint
//! is outside, those of `u × B` and `v × A` are inside), `|uv| = L` anywhere
//! between the shortest and longest `A × B` distance; and the seed `c` at
//! radius in `(r, R]` between them (rotated so that `p` is the lowest point
//! and `c` the nearest to it). For small `δ` and `α` no valid pair is
//! longer than `L`, so the answer has length `L` and `rejected` is `#{(a, b) ∈ A × B :
//! |ab| > L}` plus O(k) pairs of `u`, `v`, `c`, each countable in O(1). `A`
//! and `B` are arbitrary up to a similarity: computing `rejected` is offline
//! counting of points outside congruent disks (for each `a ∈ A`, the points
//! of `B` farther than `L`), for which the best known algorithms take about
//! k^{4/3} time (partition trees); none near-linear is known. The branch and
//! bound keeps the definition's output and O(k) memory; its worst case is
//! the O(k²) point pairs. Measured (`crwn_timing`, default radius
//! rule, loaded machine; `docs/performance.md`): a clean circle of 2·10⁵
//! points 46 s → 1.1 s, 10⁶ points 6.7 s (more than 900 s before), the
//! 524,288 lattice points of one circle 383 s → 9.5 s. [`crwn_naive`] is
//! the quadratic reference (linear scans, always the exact sort) with the
//! same decisions, used by the tests.

use core::cmp::Ordering;
use core::fmt;

use lune_delaunay::{triangulate, Algorithm, Triangulation, TriangulationError};
use lune_predicates::{
    compare_directions, compare_distance, compare_distance_to, compare_lengths, lexicographic,
    orient2d, Orientation, Point,
};

use crate::cr::{cr_points, Cells, CrError, CrOutput, HullPolicy};

mod search;

/// Whether a point exactly on a prune circle counts as inside it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Boundary {
    /// Closed disk: on the circle is inside (default).
    #[default]
    Closed,
    /// Open disk: on the circle is outside.
    Open,
}

/// What to do when the circle holds only its seed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum SinglePoint {
    /// Add the seed itself to `S'` (default).
    #[default]
    Keep,
    /// Add nothing (the seed is taken for an outlier).
    Drop,
}

/// What to do when no pair's midpoint passes the validity test.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum NoValidPair {
    /// Add the seed itself (always valid; default).
    #[default]
    Seed,
    /// Add nothing.
    Skip,
}

/// How the prune radius is chosen when [`CrwnParams::radius`] gives none.
///
/// # Why `Select` is the default
/// Under the thesis's noise model (several points per sample, within
/// `eps/2 · f(p)` of it) the nearest-neighbour spacing, and with it `rho`,
/// shrinks with the number of points per sample: `rho/2` circles then hold
/// one point each and the filter does nothing (a 120-point blob with three
/// noise points per sample: 321 circles of one point, CR with degree 4). A
/// radius that filters there merges the samples of a curve sampled once per
/// point, where `rho/2` is right. No single multiple of a spacing statistic
/// serves both (measured: `docs/reconstruction.md`, "CRWN's radius"); the
/// self-consistency rule does: among `rho/2 · √2^j`, `j = 0 … 6`, the smallest
/// radius whose CR result has the fewest vertices of degree ≠ 2 (an
/// unsupervised score: a curve has degree 2 everywhere but at its ends). It
/// stops early at a score of 0. It is chosen on a tuning half of the noisy
/// sweep (shapes circle, limaçon, superellipse, two circles; seeds 0–3) and
/// reported on a held-out half (ellipse, rose, blob, annulus; seeds 100–103):
/// `cargo run --profile test -p lune-workbench --example crwn_radius -- test`.
///
/// Cost: up to [`SELECT_STEPS`] filters and CRs instead of one.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum RadiusRule {
    /// The self-consistent radius among `rho/2 · √2^j` (default).
    #[default]
    Select,
    /// The thesis's `rho / 2`.
    Thesis,
}

/// The candidates [`RadiusRule::Select`] tries: `rho/2 · √2^j`, `j < SELECT_STEPS`.
pub const SELECT_STEPS: u32 = 7;

/// CRWN's options; `Default` is the documented default of each.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CrwnParams {
    /// Hull policy for `rho` and for the final CR.
    pub hull: HullPolicy,
    /// Prune-circle radius; `None` for the radius of [`CrwnParams::rule`].
    pub radius: Option<f64>,
    /// The rule that picks the radius when `radius` is `None`.
    pub rule: RadiusRule,
    /// Points on a circle: inside or not.
    pub boundary: Boundary,
    /// A circle holding only its seed.
    pub single: SinglePoint,
    /// No valid pair.
    pub no_valid_pair: NoValidPair,
}

/// How a circle's filtered point was chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Choice {
    /// The midpoint of [`PruneCircle::pair`].
    Pair,
    /// The seed, alone in its circle ([`SinglePoint::Keep`]).
    Single,
    /// The seed, no pair being valid ([`NoValidPair::Seed`]).
    SeedFallback,
    /// Nothing was added.
    Nothing,
}

/// One step of the walk (the viewer animates these).
#[derive(Clone, Debug, PartialEq)]
pub struct PruneCircle {
    /// The seed's input index; the centre is that point.
    pub seed: usize,
    /// The centre (= the seed point).
    pub centre: Point,
    /// The radius.
    pub radius: f64,
    /// Input indices of the points inside (discarded), increasing; the seed
    /// is one of them.
    pub inside: Vec<usize>,
    /// The pair whose midpoint was taken, if any.
    pub pair: Option<(usize, usize)>,
    /// Pairs rejected by the validity test before a choice was made.
    pub rejected: usize,
    /// The point added to `S'`, if any.
    pub filtered: Option<Point>,
    /// How it was chosen.
    pub choice: Choice,
    /// The seed is farther than `2r` from the previous centre (the walk
    /// jumped to another part of the sample).
    pub jump: bool,
}

/// The filter's result (before CR).
#[derive(Clone, Debug, PartialEq)]
pub struct Filtered {
    /// `rho` (`None` if no sample has a cell vertex).
    pub rho: Option<f64>,
    /// The radius used (`None` when the filter was the identity).
    pub radius: Option<f64>,
    /// The walk, in order.
    pub circles: Vec<PruneCircle>,
    /// `S'`, in the order the circles produced it.
    pub points: Vec<Point>,
}

/// CRWN's result: the filter and CR on `S'` (edges index `points`).
#[derive(Clone, Debug, PartialEq)]
pub struct CrwnOutput {
    /// The filter's result.
    pub filtered: Filtered,
    /// CR on `filtered.points`.
    pub cr: CrOutput,
}

/// Why CRWN could not run.
#[derive(Clone, Debug, PartialEq)]
pub enum CrwnError {
    /// The triangulation refused the input or the filtered points.
    Triangulation(TriangulationError),
    /// The radius override is not finite and positive.
    BadRadius(f64),
}

impl fmt::Display for CrwnError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CrwnError::Triangulation(e) => write!(f, "{e}"),
            CrwnError::BadRadius(r) => {
                write!(f, "prune radius must be finite and positive, got {r}")
            }
        }
    }
}

impl std::error::Error for CrwnError {}

impl From<TriangulationError> for CrwnError {
    fn from(e: TriangulationError) -> Self {
        CrwnError::Triangulation(e)
    }
}

impl From<CrError> for CrwnError {
    fn from(e: CrError) -> Self {
        match e {
            CrError::Triangulation(t) => CrwnError::Triangulation(t),
        }
    }
}

/// `rho`: the mean over samples of the smallest distance to a vertex of the
/// sample's Voronoi cell, under `hull` (see the module docs). `None` if no
/// sample counts. An `f64` construction.
pub fn rho(t: &Triangulation, hull: HullPolicy) -> Option<f64> {
    let (mut sum, mut count) = (0.0, 0usize);
    let cells = Cells::new(t, hull);
    for v in t.vertices() {
        let cell = cells.cell(v);
        let m = cells
            .distances(v, &cell)
            .into_iter()
            .fold(f64::INFINITY, f64::min);
        if m.is_finite() {
            sum += m;
            count += 1;
        }
    }
    (count > 0).then(|| sum / count as f64)
}

/// CRWN on `points`: the filter ([`crwn_filter`]) then CR on `S'`.
///
/// # Errors
/// [`CrwnError::Triangulation`] for points the triangulation refuses;
/// [`CrwnError::BadRadius`] for a bad override.
///
/// # Example
/// ```
/// use lune_predicates::Point;
/// use lune_reconstruct::crwn::{crwn, CrwnParams};
/// // Three noisy points per position along a circle.
/// let mut pts = Vec::new();
/// for k in 0..60 {
///     let a = k as f64 * std::f64::consts::TAU / 60.0;
///     for d in [-0.01, 0.0, 0.012] {
///         pts.push(Point::new((1.0 + d) * a.cos(), (1.0 + d) * a.sin()));
///     }
/// }
/// let out = crwn(&pts, &CrwnParams { radius: Some(0.06), ..CrwnParams::default() })?;
/// assert!(out.filtered.points.len() < pts.len());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn crwn(points: &[Point], params: &CrwnParams) -> Result<CrwnOutput, CrwnError> {
    check_radius(params)?;
    crwn_on(&triangulate(points, Algorithm::DivideAndConquer)?, params)
}

/// [`crwn`] of a triangulation's points, on that triangulation (for a caller
/// that has already triangulated them, as `lune graph` has: it saves the
/// filter's triangulation of the input). On the divide and conquer's
/// triangulation the result is [`crwn`]'s, bit for bit. The filter reads the
/// triangulation only through the vertex set and [`rho`], an `f64`
/// construction over the Voronoi vertices: on another triangulation of
/// cocircular points its last bits, and so the prune radius, can differ.
///
/// # Errors
/// As [`crwn`] (`S'` is triangulated for CR).
pub fn crwn_on(t: &Triangulation, params: &CrwnParams) -> Result<CrwnOutput, CrwnError> {
    check_radius(params)?;
    let rho = rho(t, params.hull);
    match (params.radius, params.rule, rho) {
        (None, RadiusRule::Select, Some(rho)) if rho > 0.0 => select(t, params, rho),
        _ => {
            let filtered = walk_on(t, params, false, rho, &mut Work::default())?;
            let cr = cr_points(&filtered.points, params.hull)?;
            Ok(CrwnOutput { filtered, cr })
        }
    }
}

/// [`RadiusRule::Select`]: CRWN at `rho/2 · √2^j` for `j < SELECT_STEPS`, the
/// first result with the fewest vertices of degree other than 2.
fn select(t: &Triangulation, params: &CrwnParams, rho: f64) -> Result<CrwnOutput, CrwnError> {
    let mut best: Option<(usize, CrwnOutput)> = None;
    let mut r = rho / 2.0;
    let ids: Vec<usize> = t.vertices().map(|v| v.index()).collect();
    let tree = KdTree::new(t.points(), &ids);
    for _ in 0..SELECT_STEPS {
        let fixed = CrwnParams {
            radius: Some(r),
            ..*params
        };
        let filtered = walk_with(
            t,
            &fixed,
            false,
            Some(rho),
            Some(&tree),
            &mut Work::default(),
        )?;
        let cr = cr_points(&filtered.points, params.hull)?;
        let score = off_degree_two(cr.graph.num_vertices(), cr.graph.edges());
        if best.as_ref().is_none_or(|(b, _)| score < *b) {
            best = Some((score, CrwnOutput { filtered, cr }));
        }
        if score == 0 {
            break;
        }
        r *= core::f64::consts::SQRT_2;
    }
    Ok(best.expect("SELECT_STEPS > 0").1)
}

/// The number of vertices (of `n`) whose degree is not 2.
fn off_degree_two(n: usize, edges: &[(u32, u32)]) -> usize {
    let mut degree = vec![0u32; n];
    for &(a, b) in edges {
        degree[a as usize] += 1;
        degree[b as usize] += 1;
    }
    degree.iter().filter(|&&d| d != 2).count()
}

/// The radius [`crwn_on`] uses on `t` (for the filter-only entry points).
fn resolved(t: &Triangulation, params: &CrwnParams) -> Result<CrwnParams, CrwnError> {
    Ok(match (params.radius, params.rule) {
        (None, RadiusRule::Select) => CrwnParams {
            radius: crwn_on(t, params)?.filtered.radius,
            ..*params
        },
        _ => *params,
    })
}

/// The filter alone (steps 1–7), with the 2-d-tree walk ([`RadiusRule::Select`]
/// runs CR to choose the radius).
///
/// # Errors
/// As [`crwn`].
pub fn crwn_filter(points: &[Point], params: &CrwnParams) -> Result<Filtered, CrwnError> {
    check_radius(params)?;
    let t = triangulate(points, Algorithm::DivideAndConquer)?;
    walk(&t, &resolved(&t, params)?, false)
}

/// The same filter with linear scans for "inside" and "nearest remaining"
/// (O(n²)): the reference the tests compare [`crwn_filter`] with.
///
/// # Errors
/// As [`crwn`].
pub fn crwn_naive(points: &[Point], params: &CrwnParams) -> Result<Filtered, CrwnError> {
    check_radius(params)?;
    let t = triangulate(points, Algorithm::DivideAndConquer)?;
    walk(&t, &resolved(&t, params)?, true)
}

/// [`CrwnError::BadRadius`] for an override that is not finite and positive
/// (checked before the points are triangulated).
fn check_radius(params: &CrwnParams) -> Result<(), CrwnError> {
    match params.radius {
        Some(r) if !(r.is_finite() && r > 0.0) => Err(CrwnError::BadRadius(r)),
        _ => Ok(()),
    }
}

/// The filter on the triangulation `t` of its points (steps 1–7).
fn walk(t: &Triangulation, params: &CrwnParams, naive: bool) -> Result<Filtered, CrwnError> {
    let rho = rho(t, params.hull);
    walk_on(t, params, naive, rho, &mut Work::default())
}

/// [`walk`], adding the work of step 4 to `work`.
#[cfg(test)]
fn walk_counted(
    t: &Triangulation,
    params: &CrwnParams,
    naive: bool,
    work: &mut Work,
) -> Result<Filtered, CrwnError> {
    walk_on(t, params, naive, rho(t, params.hull), work)
}

/// [`walk`] given `rho = `[`rho`]`(t, params.hull)` (the radius selection
/// computes it once for its seven walks).
fn walk_on(
    t: &Triangulation,
    params: &CrwnParams,
    naive: bool,
    rho: Option<f64>,
    work: &mut Work,
) -> Result<Filtered, CrwnError> {
    walk_with(t, params, naive, rho, None, work)
}

/// [`walk_on`] with the 2-d tree of `t`'s vertices built beforehand
/// (`Some`: the radius selection builds it once for its seven walks; `None`:
/// built here).
fn walk_with(
    t: &Triangulation,
    params: &CrwnParams,
    naive: bool,
    rho: Option<f64>,
    tree: Option<&KdTree>,
    work: &mut Work,
) -> Result<Filtered, CrwnError> {
    let points = t.points();
    let ids: Vec<usize> = t.vertices().map(|v| v.index()).collect();
    let radius = match (params.radius, rho) {
        (Some(r), _) => r,
        (None, Some(rho)) if rho > 0.0 => rho / 2.0,
        _ => {
            // No cell vertex: the identity filter.
            let pts = ids.iter().map(|&i| points[i]).collect();
            return Ok(Filtered {
                rho,
                radius: None,
                circles: Vec::new(),
                points: pts,
            });
        }
    };
    let inside_of = |c: Point, x: Point| -> bool {
        let s = compare_distance_to(c, radius, x);
        match params.boundary {
            Boundary::Closed => s != Ordering::Greater,
            Boundary::Open => s == Ordering::Less,
        }
    };
    let mut remaining: Box<dyn Remaining> = if naive {
        Box::new(Scan::new(points, &ids))
    } else {
        Box::new(tree.cloned().unwrap_or_else(|| KdTree::new(points, &ids)))
    };
    // Step 1: the lowest point (ties: smallest x).
    let mut seed = ids.iter().copied().min_by(|&a, &b| {
        points[a]
            .y
            .total_cmp(&points[b].y)
            .then_with(|| lexicographic(points[a], points[b]))
    });
    let mut prev: Option<Point> = None;
    let mut circles = Vec::new();
    let mut out = Vec::new();
    while let Some(s) = seed {
        let c = points[s];
        let mut inside = remaining.inside(points, c, radius, &inside_of);
        inside.sort_unstable();
        debug_assert!(
            inside.contains(&s),
            "CRWN invariant: the seed is inside its own circle"
        );
        let (mut pair, mut rejected, mut filtered, mut choice) = (None, 0, None, Choice::Nothing);
        if inside.len() == 1 {
            if params.single == SinglePoint::Keep {
                filtered = Some(c);
                choice = Choice::Single;
            }
        } else {
            let invalid = |m: Point| prev.is_some_and(|pc| inside_of(pc, m));
            let valid = |m: Point| !invalid(m);
            let found = if naive {
                None
            } else {
                match first_valid_on_hull(points, &inside, &valid, work) {
                    Ok(answer) => Some(answer),
                    Err(_) if inside.len() >= FAR_MIN_POINTS => Some(
                        search::first_valid_by_search(points, &inside, &invalid, work),
                    ),
                    Err(_) => {
                        work.quadratic_pairs += pairs_of(inside.len()) as u64;
                        work.quadratic_most = work.quadratic_most.max(inside.len());
                        first_valid_among_longest(points, &inside, &valid, LONGEST)
                    }
                }
            };
            let (chosen, skipped) = found.unwrap_or_else(|| {
                work.quadratic_pairs += pairs_of(inside.len()) as u64;
                work.quadratic_most = work.quadratic_most.max(inside.len());
                first_valid_pair(points, &inside, &valid)
            });
            rejected = skipped;
            if let Some((a, b)) = chosen {
                pair = Some((a, b));
                filtered = Some(midpoint(points[a], points[b]));
                choice = Choice::Pair;
            }
            if pair.is_none() && params.no_valid_pair == NoValidPair::Seed {
                filtered = Some(c);
                choice = Choice::SeedFallback;
            }
        }
        remaining.remove(points, &inside);
        if let Some(p) = filtered {
            out.push(p);
        }
        let jump =
            prev.is_some_and(|pc| compare_distance_to(pc, 2.0 * radius, c) == Ordering::Greater);
        circles.push(PruneCircle {
            seed: s,
            centre: c,
            radius,
            inside,
            pair,
            rejected,
            filtered,
            choice,
            jump,
        });
        prev = Some(c);
        seed = remaining.nearest(points, c);
    }
    Ok(Filtered {
        rho,
        radius: Some(radius),
        circles,
        points: out,
    })
}

/// The midpoint `p*` of a pair (an inexact construction).
fn midpoint(a: Point, b: Point) -> Point {
    Point::new(0.5 * (a.x + b.x), 0.5 * (a.y + b.y))
}

/// Step 4 by definition: every pair of `inside` (sorted input indices), in
/// the candidate order (exact length, longest first; equal lengths: smaller
/// `(a, b)` first), and the first whose midpoint is `valid`; with the number
/// of pairs rejected before it (all of them when none is valid).
/// O(k² log k) exact comparisons for `k` points.
fn first_valid_pair(
    points: &[Point],
    inside: &[usize],
    valid: &impl Fn(Point) -> bool,
) -> (Option<(usize, usize)>, usize) {
    let mut pairs: Vec<(usize, usize)> = Vec::with_capacity(inside.len() * (inside.len() - 1) / 2);
    for (k, &a) in inside.iter().enumerate() {
        for &b in &inside[k + 1..] {
            pairs.push((a, b));
        }
    }
    pairs.sort_by(|&p, &q| candidate_order(points, p, q));
    let first = pairs
        .iter()
        .position(|&(a, b)| valid(midpoint(points[a], points[b])));
    match first {
        Some(i) => (Some(pairs[i]), i),
        None => (None, pairs.len()),
    }
}

/// The candidate order of step 4: longer first (exact), then smaller `(a, b)`.
fn candidate_order(points: &[Point], (a, b): (usize, usize), (x, y): (usize, usize)) -> Ordering {
    compare_lengths(points[x], points[y], points[a], points[b]).then_with(|| (a, b).cmp(&(x, y)))
}

/// Work counters of the walk (for the tests' bounds on work done).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Work {
    /// Points put through the hull path ([`first_valid_on_hull`]).
    hull_points: u64,
    /// Antipodal pairs the hull path compared.
    antipodal_pairs: u64,
    /// Node pairs visited by the branch and bound ([`search`]).
    search_nodes: u64,
    /// Point pairs it compared.
    search_pairs: u64,
    /// Pairs visited by the quadratic passes ([`first_valid_among_longest`],
    /// [`first_valid_pair`]).
    quadratic_pairs: u64,
    /// The most points of a circle that went through a quadratic pass.
    quadratic_most: usize,
}

/// `x` with `-0` as `+0`: equal positions compare equal.
#[inline]
fn canonical(x: f64) -> f64 {
    if x == 0.0 {
        0.0
    } else {
        x
    }
}

/// The order of positions: `x`, then `y`, with `-0 = +0` (finite points).
fn by_position(a: Point, b: Point) -> Ordering {
    canonical(a.x)
        .total_cmp(&canonical(b.x))
        .then_with(|| canonical(a.y).total_cmp(&canonical(b.y)))
}

/// The number of pairs of `k` points.
#[inline]
fn pairs_of(k: usize) -> usize {
    k * k.saturating_sub(1) / 2
}

/// [`first_valid_pair`]'s answer in O(k log k) when the first valid pair is
/// one of the longest (every pair when the circle is a single position), or
/// the `f64` key of a longest pair when every longest pair is invalid (then
/// the caller runs the branch and bound of `search`, or the quadratic passes).
///
/// The longest pairs of a set are pairs of vertices of its convex hull that
/// are *antipodal* (on two parallel supporting lines), and the rotating
/// calipers list every antipodal pair of a convex polygon in O(h): for each
/// edge, the vertices farthest from its line (exact [`compare_directions`]
/// between the edge and the next edge of the far side), with both ends of
/// the edge. Their exact maximum ([`compare_lengths`]) is the diameter, and
/// the antipodal pairs at that exact length are *every* longest pair of
/// positions (a pair at the diameter is antipodal: the lines through its
/// ends perpendicular to it support the set). Positions hold one or more
/// input indices (duplicates); a position pair `(P, Q)` stands for the index
/// pairs `P × Q`, all with the same midpoint, so one validity test decides
/// all of them, and the first of them in the candidate order is
/// `(min P, min Q)`, sorted. The answer is the first of those over the
/// valid longest position pairs; the pairs before it in the candidate order
/// are the longest index pairs smaller than it (counted with binary
/// searches), all invalid: exactly the definition's pair and rejected count.
fn first_valid_on_hull(
    points: &[Point],
    inside: &[usize],
    valid: &impl Fn(Point) -> bool,
    work: &mut Work,
) -> Result<(Option<(usize, usize)>, usize), f64> {
    let k = inside.len();
    work.hull_points += k as u64;
    // Positions, lexicographic; each position's indices increasing (`inside` is).
    let mut order: Vec<usize> = inside.to_vec();
    order.sort_by(|&a, &b| by_position(points[a], points[b]).then(a.cmp(&b)));
    // `start[g]..start[g + 1]` are the indices (in `order`) of position `g`.
    let mut start: Vec<usize> = Vec::new();
    for (i, &a) in order.iter().enumerate() {
        if i == 0 || by_position(points[order[i - 1]], points[a]) != Ordering::Equal {
            start.push(i);
        }
    }
    let positions = start.len();
    start.push(k);
    let at = |g: usize| points[order[start[g]]];
    let indices = |g: usize| &order[start[g]..start[g + 1]];
    if positions == 1 {
        // Every pair has length 0 and the same midpoint (up to the sign of a zero).
        let (a, b) = (inside[0], inside[1]);
        return Ok(if valid(midpoint(points[a], points[b])) {
            (Some((a, b)), 0)
        } else {
            (None, pairs_of(k))
        });
    }
    // The convex hull of the positions (monotone chain, strict vertices), CCW.
    let mut hull: Vec<usize> = Vec::with_capacity(positions + 1);
    for pass in 0..2 {
        let floor = hull.len() + 1;
        let sweep: Box<dyn Iterator<Item = usize>> = if pass == 0 {
            Box::new(0..positions)
        } else {
            Box::new((0..positions - 1).rev())
        };
        for g in sweep {
            while hull.len() >= floor.max(2)
                && orient2d(at(hull[hull.len() - 2]), at(hull[hull.len() - 1]), at(g))
                    != Orientation::CounterClockwise
            {
                hull.pop();
            }
            hull.push(g);
        }
    }
    hull.pop(); // the first position, closing the chain
    let h = hull.len();
    // Antipodal pairs of hull positions.
    let mut antipodal: Vec<(usize, usize)> = Vec::new();
    if h == 2 {
        antipodal.push((hull[0], hull[1]));
    } else {
        let v = |i: usize| at(hull[i % h]);
        let mut j = 1;
        for i in 0..h {
            let (a, b) = (v(i), v(i + 1));
            // Advance while the far side's next vertex is farther from the
            // line ab (bounded: j goes round at most twice).
            let mut turn = compare_directions(a, b, v(j), v(j + 1));
            let mut steps = 0;
            while turn == Ordering::Greater && steps < 2 * h {
                j += 1;
                steps += 1;
                turn = compare_directions(a, b, v(j), v(j + 1));
            }
            for far in [j, j + 1]
                .into_iter()
                .take(if turn == Ordering::Equal { 2 } else { 1 })
            {
                for near in [i, i + 1] {
                    let (p, q) = (hull[near % h], hull[far % h]);
                    if p != q {
                        antipodal.push((p.min(q), p.max(q)));
                    }
                }
            }
        }
        antipodal.sort_unstable();
        antipodal.dedup();
    }
    work.antipodal_pairs += antipodal.len() as u64;
    // The longest (exact): the diametral position pairs.
    let (p0, q0) = antipodal[0];
    let mut best = (at(p0), at(q0));
    for &(p, q) in &antipodal[1..] {
        if compare_lengths(at(p), at(q), best.0, best.1) == Ordering::Greater {
            best = (at(p), at(q));
        }
    }
    antipodal.retain(|&(p, q)| compare_lengths(at(p), at(q), best.0, best.1) == Ordering::Equal);
    let longest = antipodal;
    // The first valid index pair among them.
    let mut answer: Option<(usize, usize)> = None;
    let mut total = 0usize;
    for &(p, q) in &longest {
        total += indices(p).len() * indices(q).len();
        let (a, b) = (indices(p)[0], indices(q)[0]);
        let first = (a.min(b), a.max(b));
        if answer.is_none_or(|w| first < w) && valid(midpoint(points[a], points[b])) {
            answer = Some(first);
        }
    }
    let Some((a, b)) = answer else {
        // Every longest pair is invalid: the answer is shorter, unless there is none.
        return if total == pairs_of(k) {
            Ok((None, total))
        } else {
            Err(key(best.0, best.1))
        };
    };
    // Longest index pairs before (a, b): smaller first index, or first index
    // a and second below b.
    let at_least = |s: &[usize], x: usize| s.len() - s.partition_point(|&i| i < x);
    let between = |s: &[usize]| s.partition_point(|&i| i < b) - s.partition_point(|&i| i <= a);
    let mut rejected = 0;
    for &(p, q) in &longest {
        let (sp, sq) = (indices(p), indices(q));
        rejected += sp.len() * sq.len() - at_least(sp, a) * at_least(sq, a);
        if sp.binary_search(&a).is_ok() {
            rejected += between(sq);
        } else if sq.binary_search(&a).is_ok() {
            rejected += between(sp);
        }
    }
    Ok((Some((a, b)), rejected))
}

/// Circles of fewer than this many points go straight to the quadratic
/// passes when their longest pairs are all invalid (about a thousand pairs
/// at most); larger ones to the branch and bound ([`search`]).
const FAR_MIN_POINTS: usize = 48;

/// A 2-d tree over the points of one circle, for the branch and bound over
/// its pairs ([`search`]): node pairs are bounded by their bounding boxes.
struct FarTree<'a> {
    points: &'a [Point],
    /// Input indices, in tree order.
    idx: Vec<usize>,
    /// `(lo, hi, box, children)`: the node's range of `idx`, its bounding box
    /// `[min x, min y, max x, max y]`, and its children (`usize::MAX` for a leaf).
    nodes: Vec<(usize, usize, [f64; 4], [usize; 2])>,
}

/// Points of a leaf of [`FarTree`].
const FAR_LEAF: usize = 8;

impl<'a> FarTree<'a> {
    fn new(points: &'a [Point], inside: &[usize]) -> FarTree<'a> {
        let mut t = FarTree {
            points,
            idx: inside.to_vec(),
            nodes: Vec::with_capacity(2 * inside.len() / FAR_LEAF + 2),
        };
        t.build(0, inside.len());
        t
    }

    /// Builds the node of `idx[lo..hi]` (splitting the longer side of its
    /// box at the median); returns its number. Depth O(log k).
    fn build(&mut self, lo: usize, hi: usize) -> usize {
        let mut b = [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ];
        for &i in &self.idx[lo..hi] {
            let p = self.points[i];
            b = [b[0].min(p.x), b[1].min(p.y), b[2].max(p.x), b[3].max(p.y)];
        }
        let id = self.nodes.len();
        self.nodes.push((lo, hi, b, [usize::MAX; 2]));
        if hi - lo > FAR_LEAF {
            let mid = lo + (hi - lo) / 2;
            let along_x = b[2] - b[0] >= b[3] - b[1];
            let pts = self.points;
            let coord = |i: &usize| if along_x { pts[*i].x } else { pts[*i].y };
            self.idx[lo..hi].select_nth_unstable_by(mid - lo, |a, b| coord(a).total_cmp(&coord(b)));
            let left = self.build(lo, mid);
            let right = self.build(mid, hi);
            self.nodes[id].3 = [left, right];
        }
        id
    }

    /// An upper bound on the `f64` key of every pair between the boxes
    /// (their farthest corners, with a relative margin far above the
    /// roundings; infinite when it overflows, so nothing is skipped).
    fn reach(a: &[f64; 4], b: &[f64; 4]) -> f64 {
        let dx = (a[2] - b[0]).max(b[2] - a[0]);
        let dy = (a[3] - b[1]).max(b[3] - a[1]);
        (dx * dx + dy * dy) * (1.0 + MARGIN) + f64::MIN_POSITIVE
    }
}

/// Pairs kept by [`first_valid_among_longest`].
const LONGEST: usize = 32;

/// `fl(|ab|²)`: within `4u` of the exact value (`u = 2⁻⁵³`) plus, near
/// underflow, `2⁻¹⁰⁷⁴` per rounding.
#[inline]
fn key(a: Point, b: Point) -> f64 {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    dx * dx + dy * dy
}

/// `true` only if the segment with key `k0` is EXACTLY shorter than the one
/// with key `k1`: margins of `6u` per key plus `2⁻¹⁰⁷⁰`, above the `4u` bound
/// and the roundings of the test.
#[inline]
fn surely_shorter(k0: f64, k1: f64) -> bool {
    let err = |k: f64| 3.0 * f64::EPSILON * k + f64::from_bits(16);
    k1 - k0 > err(k0) + err(k1)
}

/// [`first_valid_pair`]'s answer from the `capacity` pairs with the largest
/// float keys ([`LONGEST`] in the walk), in one O(k²) pass with no exact comparison outside them, or
/// `None` when they cannot certify it (then the caller runs the definition).
///
/// The kept pairs are put in the exact candidate order and scanned for the
/// first valid one, `v`. Every pair left out has a key at most `m`, the
/// largest key left out; if `m` is [`surely_shorter`] than `v`'s key, every
/// such pair is exactly shorter than `v`, so the pairs before `v` in the
/// candidate order are all kept ones, and `v` (with the same rejected
/// count) is the definition's answer. On a clean dense sample the circle
/// holds many points but the longest pair is almost always valid (the seed
/// lies at the previous circle and the points behind it are gone), which is
/// where the definition's `k² log k` sort hurt.
fn first_valid_among_longest(
    points: &[Point],
    inside: &[usize],
    valid: &impl Fn(Point) -> bool,
    capacity: usize,
) -> Option<(Option<(usize, usize)>, usize)> {
    use std::collections::BinaryHeap;
    // A min-heap (by key bits: keys are ≥ +0, so their bits order like them).
    let mut kept: BinaryHeap<core::cmp::Reverse<(u64, usize, usize)>> =
        BinaryHeap::with_capacity(capacity + 1);
    let mut left_out = f64::NEG_INFINITY;
    for (i, &a) in inside.iter().enumerate() {
        let pa = points[a];
        for &b in &inside[i + 1..] {
            let k = key(pa, points[b]);
            if kept.len() == capacity.max(1) {
                let smallest = kept.peek().map_or(0, |r| r.0 .0);
                if k.to_bits() <= smallest {
                    left_out = left_out.max(k);
                    continue;
                }
                let out = kept.pop().map_or(0, |r| r.0 .0);
                left_out = left_out.max(f64::from_bits(out));
            }
            kept.push(core::cmp::Reverse((k.to_bits(), a, b)));
        }
    }
    let mut pairs: Vec<(u64, usize, usize)> = kept.into_iter().map(|r| r.0).collect();
    pairs.sort_by(|&(_, a, b), &(_, x, y)| candidate_order(points, (a, b), (x, y)));
    let i = pairs
        .iter()
        .position(|&(_, a, b)| valid(midpoint(points[a], points[b])))?;
    let (k, a, b) = pairs[i];
    (left_out == f64::NEG_INFINITY || surely_shorter(left_out, f64::from_bits(k)))
        .then_some((Some((a, b)), i))
}

/// The remaining points of the walk.
trait Remaining {
    /// Remaining points `x` with `inside(c, x)` (all lie within `r` of `c`).
    fn inside(
        &self,
        pts: &[Point],
        c: Point,
        r: f64,
        inside: &dyn Fn(Point, Point) -> bool,
    ) -> Vec<usize>;
    /// Removes these (remaining) points.
    fn remove(&mut self, pts: &[Point], which: &[usize]);
    /// The remaining point nearest `c` (ties: smaller index), if any.
    fn nearest(&self, pts: &[Point], c: Point) -> Option<usize>;
}

/// Exact "is `a` nearer `c` than `b`", ties by index.
fn nearer(pts: &[Point], c: Point, a: usize, b: usize) -> bool {
    match compare_distance(c, pts[a], pts[b]) {
        Ordering::Less => true,
        Ordering::Greater => false,
        Ordering::Equal => a < b,
    }
}

struct Scan {
    alive: Vec<usize>,
}

impl Scan {
    fn new(_pts: &[Point], ids: &[usize]) -> Scan {
        Scan {
            alive: ids.to_vec(),
        }
    }
}

impl Remaining for Scan {
    fn inside(
        &self,
        pts: &[Point],
        c: Point,
        _r: f64,
        inside: &dyn Fn(Point, Point) -> bool,
    ) -> Vec<usize> {
        self.alive
            .iter()
            .copied()
            .filter(|&i| inside(c, pts[i]))
            .collect()
    }
    fn remove(&mut self, _pts: &[Point], which: &[usize]) {
        self.alive.retain(|i| which.binary_search(i).is_err());
    }
    fn nearest(&self, pts: &[Point], c: Point) -> Option<usize> {
        let mut best: Option<usize> = None;
        for &i in &self.alive {
            if best.is_none_or(|b| nearer(pts, c, i, b)) {
                best = Some(i);
            }
        }
        best
    }
}

/// Remaining points in a static 2-d tree (median splits, x and y
/// alternating) with a count of the remaining points in every subtree, so
/// that removed points cost nothing to skip. Pruning uses `f64` bounds with a
/// relative margin (conservative); every candidate is then decided by the
/// exact predicates, so the answers equal the linear scan's.
///
/// The tree depends on the point set only, so the radius selection builds it
/// once and gives each of its walks a copy ([`Clone`]); each node holds its
/// point, index, count and flag together (one cache line visit per node).
#[derive(Clone)]
struct KdTree {
    /// Nodes in tree order: the node of the range `lo..hi` is at
    /// `mid = (lo + hi) / 2`, its children are `lo..mid` and `mid + 1..hi`.
    nodes: Vec<Node>,
    /// Position of each input index in `nodes` (`u32::MAX` for none).
    pos: Vec<u32>,
}

/// A node of [`KdTree`].
#[derive(Clone, Copy)]
struct Node {
    /// Its point.
    p: Point,
    /// Its input index.
    id: u32,
    /// Remaining points in the node's range (itself included).
    alive: u32,
    /// Is the node's point still remaining.
    here: bool,
}

/// Relative margin on `f64` pruning bounds (far above their rounding error).
const MARGIN: f64 = 1e-9;

impl KdTree {
    fn new(pts: &[Point], ids: &[usize]) -> KdTree {
        let mut idx: Vec<u32> = ids.iter().map(|&i| i as u32).collect();
        Self::build(pts, &mut idx, 0);
        let mut pos = vec![u32::MAX; pts.len()];
        for (k, &i) in idx.iter().enumerate() {
            pos[i as usize] = k as u32;
        }
        let mut nodes: Vec<Node> = idx
            .iter()
            .map(|&i| Node {
                p: pts[i as usize],
                id: i,
                alive: 0,
                here: true,
            })
            .collect();
        Self::count(&mut nodes, 0, idx.len());
        KdTree { nodes, pos }
    }

    fn build(pts: &[Point], idx: &mut [u32], depth: usize) {
        if idx.len() <= 1 {
            return;
        }
        let mid = idx.len() / 2;
        let key = |i: &u32| {
            if depth % 2 == 0 {
                pts[*i as usize].x
            } else {
                pts[*i as usize].y
            }
        };
        idx.select_nth_unstable_by(mid, |a, b| key(a).total_cmp(&key(b)));
        let (left, right) = idx.split_at_mut(mid);
        Self::build(pts, left, depth + 1);
        Self::build(pts, &mut right[1..], depth + 1);
    }

    fn count(nodes: &mut [Node], lo: usize, hi: usize) {
        if lo < hi {
            let mid = (lo + hi) / 2;
            nodes[mid].alive = (hi - lo) as u32;
            Self::count(nodes, lo, mid);
            Self::count(nodes, mid + 1, hi);
        }
    }

    fn coord(p: Point, depth: usize) -> f64 {
        if depth % 2 == 0 {
            p.x
        } else {
            p.y
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn range(
        &self,
        lo: usize,
        hi: usize,
        depth: usize,
        c: Point,
        reach: f64,
        inside: &dyn Fn(Point, Point) -> bool,
        out: &mut Vec<usize>,
    ) {
        if lo >= hi {
            return;
        }
        let mid = (lo + hi) / 2;
        let node = self.nodes[mid];
        if node.alive == 0 {
            return;
        }
        // Outside the square of half-side `reach` (a conservative bound on
        // the radius) is outside the circle: the exact test only within it.
        let near = (node.p.x - c.x).abs() <= reach && (node.p.y - c.y).abs() <= reach;
        if node.here && near && inside(c, node.p) {
            out.push(node.id as usize);
        }
        let (cc, q) = (Self::coord(c, depth), Self::coord(node.p, depth));
        if cc - reach <= q {
            self.range(lo, mid, depth + 1, c, reach, inside, out);
        }
        if cc + reach >= q {
            self.range(mid + 1, hi, depth + 1, c, reach, inside, out);
        }
    }

    /// The nearest remaining point of the subtree `lo..hi` into `best`
    /// (index and `f64` squared distance): the child on `c`'s side first,
    /// then the node's own point (so that `best` is usually close by then),
    /// then the other child if the splitting line is within `best`'s reach.
    /// A point is compared with `best` by the exact [`nearer`] unless their
    /// `f64` squared distances differ by more than their rounding error
    /// ([`clearly_apart`]); the visiting order changes the work, never the
    /// answer (the exact nearest, ties by smaller index).
    fn nearest_in(
        &self,
        pts: &[Point],
        lo: usize,
        hi: usize,
        depth: usize,
        c: Point,
        best: &mut Option<(usize, f64)>,
    ) {
        if lo >= hi {
            return;
        }
        let mid = (lo + hi) / 2;
        let node = self.nodes[mid];
        if node.alive == 0 {
            return;
        }
        let (i, p) = (node.id as usize, node.p);
        let diff = Self::coord(c, depth) - Self::coord(p, depth);
        let (first, second) = if diff < 0.0 {
            ((lo, mid), (mid + 1, hi))
        } else {
            ((mid + 1, hi), (lo, mid))
        };
        self.nearest_in(pts, first.0, first.1, depth + 1, c, best);
        if node.here {
            let d2 = (p.x - c.x).powi(2) + (p.y - c.y).powi(2);
            let take = match *best {
                None => true,
                Some((b, bd2)) => match clearly_apart(d2, bd2) {
                    Some(nearer_here) => nearer_here,
                    None => nearer(pts, c, i, b),
                },
            };
            if take {
                *best = Some((i, d2));
            }
        }
        if best.is_none_or(|(_, d2)| diff * diff <= d2 * (1.0 + MARGIN)) {
            self.nearest_in(pts, second.0, second.1, depth + 1, c, best);
        }
    }
}

/// `Some(a < b)` when the `f64` squared distances `a` and `b` (each computed
/// as `dx² + dy²` from `f64` differences) are apart by more than their
/// rounding error, so that the exact comparison of the true distances is
/// known; `None` otherwise. Both must lie in `[2^-900, f64::MAX]`: there the
/// relative error of each is below `5u` (`u = 2^-53`; no overflow, and an
/// underflowed term's absolute error is negligible), far below [`MARGIN`].
fn clearly_apart(a: f64, b: f64) -> Option<bool> {
    const TINY: f64 = 1.0e-270; // < 2^-896
    let ok = |x: f64| (TINY..=f64::MAX).contains(&x);
    if !(ok(a) && ok(b)) {
        return None;
    }
    if a < b * (1.0 - MARGIN) {
        Some(true)
    } else if a > b * (1.0 + MARGIN) {
        Some(false)
    } else {
        None
    }
}

impl Remaining for KdTree {
    fn inside(
        &self,
        _pts: &[Point],
        c: Point,
        r: f64,
        inside: &dyn Fn(Point, Point) -> bool,
    ) -> Vec<usize> {
        let reach = r * (1.0 + MARGIN) + (c.x.abs() + c.y.abs()) * f64::EPSILON;
        let mut out = Vec::new();
        self.range(0, self.nodes.len(), 0, c, reach, inside, &mut out);
        out
    }

    fn remove(&mut self, _pts: &[Point], which: &[usize]) {
        for &i in which {
            let target = self.pos[i] as usize;
            if target == u32::MAX as usize || !self.nodes[target].here {
                continue;
            }
            let (mut lo, mut hi) = (0, self.nodes.len());
            loop {
                let mid = (lo + hi) / 2;
                self.nodes[mid].alive -= 1;
                match target.cmp(&mid) {
                    Ordering::Equal => break,
                    Ordering::Less => hi = mid,
                    Ordering::Greater => lo = mid + 1,
                }
            }
            self.nodes[target].here = false;
        }
    }

    fn nearest(&self, pts: &[Point], c: Point) -> Option<usize> {
        let mut best = None;
        self.nearest_in(pts, 0, self.nodes.len(), 0, c, &mut best);
        best.map(|(i, _)| i)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use lune_workbench::sample::{Noise, NoiseKind, Shape};
    use proptest::prelude::*;

    /// Issue 17 item 1: with the thesis's `rho/2`, the thesis's own noise model (three
    /// points per sample) is barely filtered: most circles hold their seed alone and CR
    /// branches. The default rule filters it into a closed curve of degree 2.
    #[test]
    fn the_default_radius_filters_the_thesis_noise_model() {
        for (shape, n, seed) in [("blob", 120, 1), ("blob", 120, 2), ("ellipse", 60, 1)] {
            let p = Shape::named(shape).unwrap().prepare();
            let r = p.uniform(n, 0.0, seed).unwrap();
            let noise = Noise {
                factor: 0.1,
                per_sample: 3,
                kind: NoiseKind::Disk,
                outliers: 0,
            };
            let pts = p.noisy(&r, &noise, seed).unwrap().points;
            let thesis = CrwnParams {
                rule: RadiusRule::Thesis,
                ..CrwnParams::default()
            };
            let t = crwn(&pts, &thesis).unwrap();
            let single = t
                .filtered
                .circles
                .iter()
                .filter(|c| c.choice == Choice::Single);
            assert!(
                single.count() * 2 > t.filtered.circles.len(),
                "{shape} {seed}"
            );
            let g = &t.cr.graph;
            assert!(
                off_degree_two(g.num_vertices(), g.edges()) > n / 10,
                "{shape} {seed}"
            );
            let d = crwn(&pts, &CrwnParams::default()).unwrap();
            let g = &d.cr.graph;
            let stats = g.stats();
            assert!(stats.max_degree <= 3, "{shape} {seed}: {stats:?}");
            assert!(
                off_degree_two(g.num_vertices(), g.edges()) <= 2,
                "{shape} {seed}"
            );
            assert_eq!(stats.components, 1, "{shape} {seed}");
            assert!(d.filtered.points.len() < pts.len() / 2, "{shape} {seed}");
            assert!(d.filtered.radius.unwrap() > t.filtered.radius.unwrap());
        }
    }

    fn noisy_circle(n: usize, per: usize, factor: f64, seed: u64) -> Vec<Point> {
        let p = Shape::named("circle").unwrap().prepare();
        let r = p.uniform(n, 0.0, seed).unwrap();
        p.noisy(
            &r,
            &Noise {
                factor,
                per_sample: per,
                kind: NoiseKind::Disk,
                outliers: 0,
            },
            seed,
        )
        .unwrap()
        .points
    }

    #[test]
    fn tree_walk_equals_naive_walk_on_noisy_curves() {
        for seed in 0..6 {
            for name in ["circle", "two-circles", "spiral", "blob"] {
                let p = Shape::named(name).unwrap().prepare();
                let r = p.adaptive(0.15, 0.2, seed).unwrap();
                let s = p
                    .noisy(
                        &r,
                        &Noise {
                            factor: 0.075,
                            per_sample: 3,
                            kind: NoiseKind::Disk,
                            outliers: 2,
                        },
                        seed,
                    )
                    .unwrap();
                for params in [
                    CrwnParams::default(),
                    CrwnParams {
                        boundary: Boundary::Open,
                        single: SinglePoint::Drop,
                        ..CrwnParams::default()
                    },
                    CrwnParams {
                        hull: HullPolicy::Infinite,
                        no_valid_pair: NoValidPair::Skip,
                        ..CrwnParams::default()
                    },
                    CrwnParams {
                        radius: Some(0.05),
                        ..CrwnParams::default()
                    },
                ] {
                    let a = crwn_filter(&s.points, &params).unwrap();
                    let b = crwn_naive(&s.points, &params).unwrap();
                    assert_eq!(a, b, "{name} seed {seed} {params:?}");
                }
            }
        }
    }

    /// The `f64` shortcut of the nearest-remaining search never contradicts
    /// the exact comparison, at any scale (tiny, huge, mixed) and for near
    /// ties (`b` a few ulps from `a`), and declines outside its range.
    #[test]
    fn clearly_apart_agrees_with_the_exact_distance_comparison() {
        let d2 = |c: Point, p: Point| (p.x - c.x).powi(2) + (p.y - c.y).powi(2);
        let mut rng = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            (rng >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut decided, mut declined) = (0, 0);
        for scale in [
            1e-300, 1e-200, 1e-140, 1e-9, 1.0, 1e9, 1e140, 1e154, 1e200, 1e300,
        ] {
            for _ in 0..2000 {
                let c = Point::new(next() * scale, next() * scale);
                let a = Point::new(next() * scale, next() * scale);
                let b = if next() < 0.5 {
                    Point::new(next() * scale, next() * scale)
                } else {
                    // A near tie: a's mirror about c, nudged by a few ulps.
                    let (kx, ky) = ((next() * 8.0) as u64, (next() * 8.0) as u64);
                    let bump = |x: f64, k: u64| f64::from_bits(x.to_bits() + k);
                    Point::new(bump(2.0 * c.x - a.x, kx), bump(2.0 * c.y - a.y, ky))
                };
                match clearly_apart(d2(c, a), d2(c, b)) {
                    Some(less) => {
                        decided += 1;
                        assert_eq!(
                            less,
                            compare_distance(c, a, b) == Ordering::Less,
                            "{c:?} {a:?} {b:?}"
                        );
                        assert_ne!(compare_distance(c, a, b), Ordering::Equal);
                    }
                    None => declined += 1,
                }
            }
        }
        assert!(decided > 0 && declined > 0, "{decided} {declined}");
        assert_eq!(clearly_apart(0.0, 1.0), None);
        assert_eq!(clearly_apart(1.0, f64::INFINITY), None);
        assert_eq!(clearly_apart(f64::MIN_POSITIVE, 1.0), None);
        assert_eq!(clearly_apart(1.0, 2.0), Some(true));
        assert_eq!(clearly_apart(2.0, 1.0), Some(false));
    }

    proptest! {
        #![proptest_config(ProptestConfig::default())]
        #[test]
        fn tree_walk_equals_naive_walk_on_random_points(
            pts in prop::collection::vec(prop::array::uniform2(-50.0f64..50.0), 0..60),
            grid in prop::collection::vec(prop::array::uniform2((0i32..6).prop_map(f64::from)), 0..40),
            r in prop::option::of(0.3f64..20.0),
        ) {
            for set in [&pts, &grid] {
                let p: Vec<Point> = set.iter().map(|&[x, y]| Point::new(x, y)).collect();
                let params = CrwnParams { radius: r, ..CrwnParams::default() };
                prop_assert_eq!(crwn_filter(&p, &params).unwrap(), crwn_naive(&p, &params).unwrap());
            }
        }

        #[test]
        fn every_point_is_in_exactly_one_circle(
            pts in prop::collection::vec(prop::array::uniform2((0i32..8).prop_map(f64::from)), 0..50),
        ) {
            let p: Vec<Point> = pts.iter().map(|&[x, y]| Point::new(x, y)).collect();
            let f = crwn_filter(&p, &CrwnParams::default()).unwrap();
            let t = triangulate(&p, Algorithm::DivideAndConquer).unwrap();
            if f.radius.is_none() {
                prop_assert_eq!(f.points.len(), t.num_vertices());
            } else {
                let mut seen: Vec<usize> = f.circles.iter().flat_map(|c| c.inside.iter().copied()).collect();
                seen.sort_unstable();
                let want: Vec<usize> = t.vertices().map(|v| v.index()).collect();
                prop_assert_eq!(seen, want);
                // Each midpoint lies outside the previous circle.
                for w in f.circles.windows(2) {
                    if let (Some(m), Choice::Pair) = (w[1].filtered, w[1].choice) {
                        prop_assert_eq!(compare_distance_to(w[0].centre, w[0].radius, m), Ordering::Greater);
                    }
                }
            }
        }
    }

    proptest! {
        /// The one-pass selection among the longest pairs agrees with the
        /// definition (every pair, exactly sorted) whenever it answers, on
        /// grid points (many exactly equal lengths, at the cut too) and
        /// arbitrary validity rules; and it answers when the longest pair is
        /// valid and unique.
        #[test]
        fn longest_pairs_selection_matches_the_definition(
            cells in prop::collection::btree_set((0i32..12, 0i32..12), 2..70),
            rule in 0u8..4,
            cut in -2.0f64..14.0,
        ) {
            let points: Vec<Point> =
                cells.iter().map(|&(x, y)| Point::new(f64::from(x), f64::from(y))).collect();
            let inside: Vec<usize> = (0..points.len()).collect();
            let valid = |m: Point| match rule {
                0 => true,
                1 => m.x > cut,
                2 => m.x + m.y > cut,
                _ => (m.x * 2.0) as i64 % 3 != 0,
            };
            let want = first_valid_pair(&points, &inside, &valid);
            for capacity in [1, 2, 3, 5, 8, LONGEST] {
                if let Some(got) = first_valid_among_longest(&points, &inside, &valid, capacity) {
                    prop_assert_eq!(got, want, "capacity {}", capacity);
                }
            }
        }
    }

    #[test]
    fn longest_pairs_selection_with_ties_at_the_cut() {
        // 61 points on a line: d + 1 pairs of length 60 - d. The 32 longest
        // keys cut through the eight pairs of length 53 (the cut keeps
        // (2, 55) to (5, 58)); the first valid pair in the candidate order is
        // (0, 53), which the cut drops: the selection must defer to the
        // definition, not answer with a kept pair.
        let points: Vec<Point> = (0..61).map(|i| Point::new(f64::from(i), 0.0)).collect();
        let inside: Vec<usize> = (0..points.len()).collect();
        let valid = |m: Point| m.x < 27.0;
        let want = first_valid_pair(&points, &inside, &valid);
        assert_eq!(want.0, Some((0, 53)));
        if let Some(got) = first_valid_among_longest(&points, &inside, &valid, LONGEST) {
            assert_eq!(got, want);
        }
    }

    #[test]
    fn longest_pairs_selection_answers_on_a_dense_arc() {
        // 2000 points on a quarter arc: the longest pair is valid and unique.
        let points: Vec<Point> = (0..2000)
            .map(|i| {
                let t = f64::from(i) / 2000.0 * 1.5;
                Point::new(t.cos(), t.sin())
            })
            .collect();
        let inside: Vec<usize> = (0..points.len()).collect();
        let valid = |m: Point| m.y > 0.3;
        let got = first_valid_among_longest(&points, &inside, &valid, LONGEST);
        assert_eq!(got, Some(first_valid_pair(&points, &inside, &valid)));
    }

    /// The integer points of `x² + y² = N`, `N` the product of the first `m`
    /// primes `≡ 1 mod 4` (`4·2^m` points, all on one circle; exact `f64`).
    fn lattice_circle(m: usize) -> Vec<Point> {
        const FACTORS: [(i128, i128); 9] = [
            (1, 2),
            (2, 3),
            (1, 4),
            (2, 5),
            (1, 6),
            (4, 5),
            (2, 7),
            (5, 6),
            (3, 8),
        ];
        let mut out = Vec::new();
        for mask in 0u32..(1 << m) {
            let (mut x, mut y) = (1i128, 0i128);
            for (k, &(a, b)) in FACTORS[..m].iter().enumerate() {
                let b = if mask >> k & 1 == 1 { -b } else { b };
                (x, y) = (x * a - y * b, x * b + y * a);
            }
            for _ in 0..4 {
                out.push(Point::new(x as f64, y as f64));
                (x, y) = (-y, x);
            }
        }
        out
    }

    /// Step 4 by its definition in exact rationals (`lune-oracle`): every
    /// pair, longest first (ties: smaller indices), the first valid one.
    fn oracle_first_valid(
        points: &[Point],
        inside: &[usize],
        valid: &impl Fn(Point) -> bool,
    ) -> (Option<(usize, usize)>, usize) {
        use lune_oracle::predicates::{dist2_q, point_q};
        let q = |i: usize| point_q([points[i].x, points[i].y]);
        let mut pairs = Vec::new();
        for (k, &a) in inside.iter().enumerate() {
            for &b in &inside[k + 1..] {
                pairs.push((dist2_q(&q(a), &q(b)), a, b));
            }
        }
        pairs.sort_by(|x, y| y.0.cmp(&x.0).then((x.1, x.2).cmp(&(y.1, y.2))));
        match pairs
            .iter()
            .position(|&(_, a, b)| valid(midpoint(points[a], points[b])))
        {
            Some(i) => (Some((pairs[i].1, pairs[i].2)), i),
            None => (None, pairs.len()),
        }
    }

    /// Point sets for step 4: random, grid (duplicates, collinear and
    /// cocircular ties), cocircular lattice subsets (with copies), collinear
    /// (with copies) and a single repeated position.
    fn step4_points() -> impl Strategy<Value = Vec<Point>> {
        let random = prop::collection::vec(prop::array::uniform2(-50.0f64..50.0), 2..40)
            .prop_map(|v| v.iter().map(|&[x, y]| Point::new(x, y)).collect::<Vec<_>>());
        let grid = prop::collection::vec((0i32..7, 0i32..7), 2..50).prop_map(|v| {
            v.iter()
                .map(|&(x, y)| Point::new(f64::from(x), f64::from(y)))
                .collect()
        });
        let circle = (prop::collection::vec(0usize..64, 2..60), -3i32..3).prop_map(|(pick, e)| {
            let c = lattice_circle(4);
            let s = 2f64.powi(e);
            pick.iter()
                .map(|&i| Point::new(c[i].x * s + 7.0, c[i].y * s - 3.0))
                .collect()
        });
        let line = (prop::collection::vec(-20i32..20, 2..40), 0i32..4, -3i32..3).prop_map(
            |(t, dir, off)| {
                let (dx, dy) = [(1.0, 0.0), (0.0, 1.0), (1.0, 1.0), (3.0, -2.0)][dir as usize];
                t.iter()
                    .map(|&t| Point::new(f64::from(t) * dx + f64::from(off), f64::from(t) * dy))
                    .collect()
            },
        );
        let one = (2usize..30, any::<bool>()).prop_map(|(n, neg)| {
            (0..n)
                .map(|i| {
                    let z = if neg && i % 2 == 1 { -0.0 } else { 0.0 };
                    Point::new(z, 1.5)
                })
                .collect()
        });
        // A position at the diameter from several others (a fan of lattice
        // points of x² + y² = 625 within 60° of (25, 0)), points near it,
        // copies, in a random index order.
        let fan = (
            prop::collection::vec(0usize..4, 1..12),
            prop::collection::vec((1i32..6, 0i32..6), 0..10),
            1usize..4,
        )
            .prop_flat_map(|(pick, near, copies)| {
                let arc = [(25.0, 0.0), (24.0, 7.0), (20.0, 15.0), (15.0, 20.0)];
                let mut v: Vec<Point> = vec![Point::new(0.0, 0.0); copies];
                v.extend(pick.iter().map(|&i| Point::new(arc[i].0, arc[i].1)));
                v.extend(
                    near.iter()
                        .map(|&(x, y)| Point::new(f64::from(x), f64::from(y))),
                );
                Just(v).prop_shuffle()
            });
        prop_oneof![random, grid, circle, line, one, fan]
    }

    proptest! {
        /// The hull path answers as the definition (lune's exact comparisons
        /// and the exact-rational oracle) whenever it answers, and it answers
        /// whenever the definition's pair is one of the longest: on random,
        /// grid, cocircular, collinear and repeated points, under validity
        /// rules that reject the longest pairs (a disk, as in the walk, a
        /// half-plane, a parity rule).
        #[test]
        fn hull_selection_matches_the_definition(
            points in step4_points(),
            rule in 0u8..4,
            c in prop::array::uniform2(-10.0f64..20.0),
            r in 0.0f64..30.0,
        ) {
            let inside: Vec<usize> = (0..points.len()).collect();
            let centre = Point::new(c[0], c[1]);
            let valid = |m: Point| match rule {
                0 => true,
                1 => compare_distance_to(centre, r, m) == Ordering::Greater,
                2 => m.x + m.y > c[0],
                _ => (m.x * 2.0).rem_euclid(3.0) >= 1.0,
            };
            let want = first_valid_pair(&points, &inside, &valid);
            prop_assert_eq!(oracle_first_valid(&points, &inside, &valid), want);
            let got = first_valid_on_hull(&points, &inside, &valid, &mut Work::default());
            if let Ok(got) = got {
                prop_assert_eq!(got, want);
            }
            let longest = |(a, b): (usize, usize)| {
                inside.iter().all(|&x| inside.iter().all(|&y| {
                    compare_lengths(points[x], points[y], points[a], points[b]) != Ordering::Greater
                }))
            };
            if want.0.is_some_and(longest) {
                prop_assert!(got.is_ok(), "the longest pair {:?} is valid", want);
            }
        }

        /// The walk with the hull path equals the naive walk on cocircular,
        /// collinear and repeated points (the random and grid sets are above).
        #[test]
        fn tree_walk_equals_naive_walk_on_cocircular_collinear_and_repeated_points(
            pick in prop::collection::vec(0usize..128, 0..80),
            copies in prop::collection::vec(0usize..80, 0..20),
            kind in 0u8..3,
            r in prop::option::of(0.5f64..40.0),
        ) {
            let base: Vec<Point> = match kind {
                0 => { let c = lattice_circle(5); pick.iter().map(|&i| c[i]).collect() }
                1 => pick.iter().map(|&i| Point::new(i as f64, 0.5 * i as f64)).collect(),
                _ => pick.iter().map(|&i| Point::new((i % 4) as f64, (i % 3) as f64)).collect(),
            };
            let mut p = base.clone();
            for &i in &copies {
                if let Some(&q) = base.get(i) {
                    p.push(q);
                }
            }
            let scale = if kind == 0 { 1.0 } else { 0.25 };
            let params = CrwnParams { radius: r.map(|r| r * scale), ..CrwnParams::default() };
            prop_assert_eq!(crwn_filter(&p, &params).unwrap(), crwn_naive(&p, &params).unwrap());
        }
    }

    /// Issue 19 item 5: CRWN was quadratic on clean circles (every circle an
    /// O(k²) pass over its pairs). On 2·10⁵ points of a clean unit circle with
    /// prune circles holding about a sixth of them, the walk does its step 4
    /// on the hull (no quadratic pass at all, every point sorted once, at
    /// most a few antipodal pairs per point), where the pair pass would visit
    /// about 10⁹ pairs per circle; on a cocircular lattice (every pair of
    /// antipodes at the same exact length) likewise. Equal to the naive walk
    /// on smaller inputs of both kinds.
    #[test]
    fn issue_19_item_5_crwn_on_a_clean_circle_does_no_quadratic_work() {
        let circle = |n: usize| {
            Shape::named("circle")
                .unwrap()
                .prepare()
                .uniform(n, 0.0, 1)
                .unwrap()
                .points
        };
        let lattice = lattice_circle(9);
        let big = (lattice[0].x.powi(2) + lattice[0].y.powi(2)).sqrt();
        let cases: [(Vec<Point>, f64); 3] = [
            (circle(200_000), 0.5),
            (lattice.clone(), 0.5 * big),
            (circle(200_000), 3.0),
        ];
        for (pts, r) in &cases {
            let t = triangulate(pts, Algorithm::DivideAndConquer).unwrap();
            let params = CrwnParams {
                radius: Some(*r),
                ..CrwnParams::default()
            };
            let mut work = Work::default();
            let f = walk_counted(&t, &params, false, &mut work).unwrap();
            let n = pts.len() as u64;
            assert!(f.circles.iter().map(|c| c.inside.len()).max().unwrap() as u64 > n / 8);
            assert_eq!(work.quadratic_pairs, 0, "{work:?}");
            assert_eq!(
                work.hull_points,
                n - f.circles.iter().filter(|c| c.inside.len() == 1).count() as u64
            );
            assert!(work.antipodal_pairs <= 4 * n, "{work:?}");
        }
        // A cloud: circles of ~250 points, some with every longest pair
        // invalid (the branch and bound), none through a quadratic pass.
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_pcg::Pcg64::seed_from_u64(19);
        let cloud: Vec<Point> = (0..200_000)
            .map(|_| Point::new(rng.random_range(0.0..1.0), rng.random_range(0.0..1.0)))
            .collect();
        let t = triangulate(&cloud, Algorithm::DivideAndConquer).unwrap();
        let params = CrwnParams {
            radius: Some(0.02),
            ..CrwnParams::default()
        };
        let mut work = Work::default();
        let f = walk_counted(&t, &params, false, &mut work).unwrap();
        assert!(f.circles.len() > 1000);
        assert!(work.quadratic_most < FAR_MIN_POINTS, "{work:?}");
        assert!(work.search_nodes + work.search_pairs < 400_000, "{work:?}");
        let small = [circle(3000), lattice];
        for pts in &small {
            let radius = pts.iter().map(|p| p.x).fold(0.0, f64::max) * 0.5;
            let params = CrwnParams {
                radius: Some(radius),
                ..CrwnParams::default()
            };
            assert_eq!(
                crwn_filter(pts, &params).unwrap(),
                crwn_naive(pts, &params).unwrap()
            );
        }
    }

    #[test]
    fn hull_selection_counts_pairs_of_a_position_with_two_diametral_partners() {
        // P = (0, 0) is at the diameter 5 from Q = (5, 0) and from R = (4, 3)
        // (|QR| < 5); P has indices {0, 4}, R {2, 3}, Q {5}. The longest
        // index pairs in the candidate order: (0,2) (0,3) (0,5) (2,4) (3,4) (4,5).
        // PR's midpoint is invalid, PQ's valid: (0, 5), after 2 rejected.
        let points = [
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(4.0, 3.0),
            Point::new(4.0, 3.0),
            Point::new(0.0, 0.0),
            Point::new(5.0, 0.0),
        ];
        let inside: Vec<usize> = (0..points.len()).collect();
        let valid = |m: Point| m.y < 1.0;
        let want = first_valid_pair(&points, &inside, &valid);
        assert_eq!(want, (Some((0, 5)), 2));
        let got = first_valid_on_hull(&points, &inside, &valid, &mut Work::default());
        assert_eq!(got, Ok(want));
    }

    /// `n` points of a prune circle in a two-dimensional cloud: uniform in
    /// the disk of radius 1 about `c` (at distance `d` from the previous
    /// centre, the origin) outside the previous circle, snapped to a grid of
    /// step `2^-snap` (ties) when `snap > 0`.
    fn crescent(n: usize, d: f64, angle: f64, snap: i32, seed: u64) -> Vec<Point> {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
        let c = Point::new(d * angle.cos(), d * angle.sin());
        let unit = 2f64.powi(-snap);
        let mut out = Vec::with_capacity(n);
        while out.len() < n {
            let (x, y) = (rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
            let mut p = Point::new(c.x + x, c.y + y);
            if snap > 0 {
                p = Point::new((p.x / unit).round() * unit, (p.y / unit).round() * unit);
            }
            let o = Point::new(0.0, 0.0);
            if compare_distance_to(c, 1.0, p) != Ordering::Greater
                && compare_distance_to(o, 1.0, p) == Ordering::Greater
            {
                out.push(p);
            }
        }
        out
    }

    proptest! {
        /// The hull path, else the branch and bound, answers as the
        /// definition on prune circles of a cloud (the longest pairs join the
        /// two tips of the crescent and are invalid), with grid ties and copies.
        #[test]
        fn cloud_circle_selection_matches_the_definition(
            n in 48usize..130,
            d in 1.0f64..1.6,
            angle in 0.0f64..6.3,
            snap in 0i32..5,
            copies in 0usize..10,
            seed in 0u64..1000,
        ) {
            let mut points = crescent(n, d, angle, snap, seed);
            for i in 0..copies {
                points.push(points[i * 7 % n]);
            }
            let inside: Vec<usize> = (0..points.len()).collect();
            let o = Point::new(0.0, 0.0);
            let invalid = |m: Point| compare_distance_to(o, 1.0, m) != Ordering::Greater;
            let valid = |m: Point| !invalid(m);
            let want = first_valid_pair(&points, &inside, &valid);
            match first_valid_on_hull(&points, &inside, &valid, &mut Work::default()) {
                Ok(got) => prop_assert_eq!(got, want),
                Err(_) => {
                    let got = search::first_valid_by_search(&points, &inside, &invalid, &mut Work::default());
                    prop_assert_eq!(got, want);
                }
            }
        }
    }

    /// A uniform cloud with a radius override (prune circles of ~60 and ~200
    /// points, some with every longest pair invalid): equal to the naive
    /// walk; step 4 takes the branch and bound there, and a quadratic pass
    /// only on circles of fewer than [`FAR_MIN_POINTS`] points.
    #[test]
    fn tree_walk_equals_naive_walk_on_a_cloud_with_a_large_radius() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_pcg::Pcg64::seed_from_u64(7);
        let pts: Vec<Point> = (0..3000)
            .map(|_| Point::new(rng.random_range(0.0..1.0), rng.random_range(0.0..1.0)))
            .collect();
        let snapped: Vec<Point> = pts
            .iter()
            .map(|p| Point::new((p.x * 64.0).round() / 64.0, (p.y * 64.0).round() / 64.0))
            .collect();
        let mut far = 0;
        for (set, r) in [(&pts, 0.15), (&snapped, 0.15), (&pts, 0.08)] {
            let params = CrwnParams {
                radius: Some(r),
                ..CrwnParams::default()
            };
            let t = triangulate(set, Algorithm::DivideAndConquer).unwrap();
            let mut work = Work::default();
            let fast = walk_counted(&t, &params, false, &mut work).unwrap();
            assert_eq!(fast, crwn_naive(set, &params).unwrap(), "r = {r}");
            assert!(work.quadratic_most < FAR_MIN_POINTS, "{work:?}");
            far += work.search_pairs;
        }
        assert!(far > 0);
    }

    /// The adversarial family of step 4: the origin (the first seed) and `n`
    /// points on the arc of radius `1 + gap` about it, from `from` to `from +
    /// span` degrees, each moved radially outwards by up to `thick` (a band,
    /// from `seed`) and snapped to a grid of step `2^-snap` when `snap > 0`
    /// (ties). With radius 1 the second circle's long chords have their
    /// midpoints inside the first circle.
    fn adversarial_arc(
        n: usize,
        gap: f64,
        (from, span): (f64, f64),
        thick: f64,
        snap: i32,
        seed: u64,
    ) -> Vec<Point> {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
        let unit = 2f64.powi(-snap);
        let mut pts = vec![Point::new(0.0, 0.0)];
        for i in 0..n {
            let a = (from + span * i as f64 / n as f64).to_radians();
            let r = 1.0
                + gap
                + if thick > 0.0 {
                    rng.random_range(0.0..thick)
                } else {
                    0.0
                };
            let mut p = Point::new(r * a.cos(), r * a.sin());
            if snap > 0 {
                p = Point::new((p.x / unit).round() * unit, (p.y / unit).round() * unit);
            }
            // Snapping may move a point into the first circle: keep it out.
            if compare_distance_to(Point::new(0.0, 0.0), 1.0, p) == Ordering::Greater {
                pts.push(p);
            }
        }
        pts
    }

    /// The hard case of the definition: a dense arc just outside the previous
    /// circle (points at distance 1.0001 from the first seed, radius 1), whose
    /// long chords all have their midpoints inside it: most pairs of the
    /// second circle are rejected. The branch and bound ([`search`]) answers
    /// and equals the naive walk.
    #[test]
    fn tree_walk_equals_naive_walk_on_an_arc_around_the_previous_centre() {
        let pts = adversarial_arc(400, 1e-4, (30.0, 120.0), 0.0, 0, 0);
        let params = CrwnParams {
            radius: Some(1.0),
            ..CrwnParams::default()
        };
        let t = triangulate(&pts, Algorithm::DivideAndConquer).unwrap();
        let mut work = Work::default();
        let fast = walk_counted(&t, &params, false, &mut work).unwrap();
        assert_eq!(fast, crwn_naive(&pts, &params).unwrap());
        let c = &fast.circles[1];
        assert!(c.inside.len() > 100);
        assert!(
            c.rejected * 2 > pairs_of(c.inside.len()),
            "{} of {}",
            c.rejected,
            c.inside.len()
        );
        assert!(work.search_pairs > 0, "{work:?}");
        assert!(work.quadratic_most < FAR_MIN_POINTS, "{work:?}");
    }

    proptest! {
        /// The branch and bound answers as the definition (every pair,
        /// exactly sorted) on the adversarial arcs (thin or banded, grid
        /// ties, copies), on prune circles of a cloud and on the step-4 sets
        /// (random, grid, cocircular, collinear, repeated), with the
        /// previous disk closed or open anywhere near them.
        #[test]
        fn branch_and_bound_matches_the_definition(
            kind in 0u8..3,
            n in 48usize..260,
            gap in prop_oneof![Just(0.0), 1e-6f64..1e-2],
            span in 20.0f64..200.0,
            thick in prop_oneof![Just(0.0), 0.0f64..0.05],
            snap in prop_oneof![Just(0i32), 6i32..14],
            copies in 0usize..8,
            set in step4_points(),
            c in prop::array::uniform2(-10.0f64..20.0),
            r in 0.0f64..30.0,
            open in any::<bool>(),
            seed in 0u64..1000,
        ) {
            let (mut points, centre, radius) = match kind {
                0 => (adversarial_arc(n, gap, (30.0, span), thick, snap, seed), Point::new(0.0, 0.0), 1.0),
                1 => (crescent(n, 1.0 + gap * 50.0, span.to_radians(), snap.min(5), seed), Point::new(0.0, 0.0), 1.0),
                _ => (set, Point::new(c[0], c[1]), r),
            };
            let m = points.len();
            for i in 0..copies.min(m) {
                points.push(points[i * 7 % m]);
            }
            let inside: Vec<usize> = (0..points.len()).collect();
            let invalid = |p: Point| {
                let s = compare_distance_to(centre, radius, p);
                if open { s == Ordering::Less } else { s != Ordering::Greater }
            };
            let want = first_valid_pair(&points, &inside, &|p| !invalid(p));
            let got = search::first_valid_by_search(&points, &inside, &invalid, &mut Work::default());
            prop_assert_eq!(got, want);
        }

        /// The walk equals the naive walk on the adversarial arcs, with either
        /// boundary and a radius about the arc's.
        #[test]
        fn tree_walk_equals_naive_walk_on_adversarial_arcs(
            n in 100usize..500,
            gap in prop_oneof![Just(0.0), 1e-6f64..1e-2],
            span in 20.0f64..200.0,
            thick in prop_oneof![Just(0.0), 0.0f64..0.05],
            snap in prop_oneof![Just(0i32), 6i32..14],
            radius in prop_oneof![Just(1.0), 0.5f64..1.5],
            open in any::<bool>(),
            seed in 0u64..1000,
        ) {
            let pts = adversarial_arc(n, gap, (30.0, span), thick, snap, seed);
            let params = CrwnParams {
                radius: Some(radius),
                boundary: if open { Boundary::Open } else { Boundary::Closed },
                ..CrwnParams::default()
            };
            prop_assert_eq!(crwn_filter(&pts, &params).unwrap(), crwn_naive(&pts, &params).unwrap());
        }
    }

    /// Issue 19 item 5, the adversarial family: 40,000 points on an arc just
    /// outside the first circle, radius 1; the second circle holds more than
    /// 10,000 of them (the second seed, the arc point nearest the first,
    /// decides where), and more than nine tenths of its 10⁸ or more pairs are
    /// rejected before a valid one (the definition sorts them all). The
    /// branch and bound visits O(k log k) node and point pairs (bounded here
    /// by `64 n log₂ n` over the whole walk), no quadratic pass at all; equal
    /// to the naive walk on a smaller arc of the family (thin and banded).
    #[test]
    fn issue_19_item_5_crwn_adversarial_arc_does_no_quadratic_work() {
        let params = CrwnParams {
            radius: Some(1.0),
            ..CrwnParams::default()
        };
        let pts = adversarial_arc(40_000, 1e-4, (30.0, 120.0), 0.0, 0, 0);
        let t = triangulate(&pts, Algorithm::DivideAndConquer).unwrap();
        let mut work = Work::default();
        let f = walk_counted(&t, &params, false, &mut work).unwrap();
        let c = &f.circles[1];
        let k = c.inside.len();
        assert!(k > 10_000, "{k}");
        assert!(
            c.rejected * 10 > pairs_of(k) * 9,
            "{} of {}",
            c.rejected,
            pairs_of(k)
        );
        assert_eq!(work.quadratic_pairs, 0, "{work:?}");
        let n = pts.len() as f64;
        let bound = 64.0 * n * n.log2();
        assert!(
            ((work.search_nodes + work.search_pairs) as f64) < bound,
            "{work:?}"
        );
        for thick in [0.0, 1e-3] {
            let small = adversarial_arc(1500, 1e-4, (30.0, 120.0), thick, 0, 1);
            assert_eq!(
                crwn_filter(&small, &params).unwrap(),
                crwn_naive(&small, &params).unwrap()
            );
        }
    }

    #[test]
    fn seed_is_the_lowest_then_leftmost_point() {
        let p = [
            Point::new(3.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(2.0, 5.0),
            Point::new(0.0, 3.0),
        ];
        let f = crwn_filter(
            &p,
            &CrwnParams {
                radius: Some(0.5),
                ..CrwnParams::default()
            },
        )
        .unwrap();
        assert_eq!(f.circles[0].seed, 1);
        // Then the nearest remaining to (1, 0): (3, 0) at 2 (vs (0, 3) at sqrt 10).
        assert_eq!(f.circles[1].seed, 0);
        // Every circle holds one point: S' is the input in walk order.
        assert_eq!(f.points, vec![p[1], p[0], p[3], p[2]]);
        assert!(f.circles.iter().all(|c| c.choice == Choice::Single));
        assert!(f.circles[1].jump);
        let d = crwn_filter(
            &p,
            &CrwnParams {
                radius: Some(0.5),
                single: SinglePoint::Drop,
                ..CrwnParams::default()
            },
        );
        assert!(d.unwrap().points.is_empty());
    }

    #[test]
    fn point_on_the_circle_follows_the_boundary_option() {
        // Seed (0,0), radius 1: (1,0) is on the circle.
        let p = [
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(5.0, 5.0),
        ];
        let closed = crwn_filter(
            &p,
            &CrwnParams {
                radius: Some(1.0),
                ..CrwnParams::default()
            },
        )
        .unwrap();
        assert_eq!(closed.circles[0].inside, vec![0, 1]);
        assert_eq!(closed.points[0], Point::new(0.5, 0.0));
        let open = crwn_filter(
            &p,
            &CrwnParams {
                radius: Some(1.0),
                boundary: Boundary::Open,
                ..CrwnParams::default()
            },
        )
        .unwrap();
        assert_eq!(open.circles[0].inside, vec![0]);
    }

    #[test]
    fn farthest_valid_pair_is_taken() {
        // All on y = 0 but E: the seed is the leftmost, A = (0, 0). A's circle
        // (r = 1) holds A and B: p* = (0.45, 0). Next seed: C (1.2 from A).
        // C's circle holds D (0.8 away) and E (0.9 away); the farthest pair
        // is DE (sqrt 1.45), its midpoint (1.6, 0.45) is 1.66 from A: valid.
        let p = [
            Point::new(0.0, 0.0),
            Point::new(0.9, 0.0),
            Point::new(1.2, 0.0),
            Point::new(2.0, 0.0),
            Point::new(1.2, 0.9),
        ];
        let f = crwn_filter(
            &p,
            &CrwnParams {
                radius: Some(1.0),
                ..CrwnParams::default()
            },
        )
        .unwrap();
        assert_eq!(f.circles[0].seed, 0);
        assert_eq!(f.circles[0].filtered, Some(Point::new(0.45, 0.0)));
        assert_eq!(f.circles[1].seed, 2);
        assert_eq!(f.circles[1].inside, vec![2, 3, 4]);
        assert_eq!(f.circles[1].pair, Some((3, 4)));
        assert_eq!(f.circles[1].filtered, Some(Point::new(1.6, 0.45)));
        assert_eq!(f.circles.len(), 2);
    }

    #[test]
    fn no_valid_pair_uses_the_seed_or_skips() {
        // P0 = (0, -0.5) is the seed; with r = 1 it is alone. The next seed
        // P1 = (0.72, 0.72) (1.4166 from P0) holds P2 = (-0.1, 1.01) (0.87
        // away); their midpoint (0.31, 0.865) is 1.3998 from P0.
        let p = [
            Point::new(0.0, -0.5),
            Point::new(0.72, 0.72),
            Point::new(-0.1, 1.01),
        ];
        let f = crwn_filter(
            &p,
            &CrwnParams {
                radius: Some(1.0),
                ..CrwnParams::default()
            },
        )
        .unwrap();
        assert_eq!(f.circles.len(), 2);
        let c = &f.circles[1];
        assert_eq!(c.inside, vec![1, 2]);
        // With r = 1 the midpoint is outside P0's circle: valid.
        assert_eq!(c.choice, Choice::Pair);
        // With r = 1.41, P1 (1.4166) and P2 (1.513) are still outside P0's
        // circle, but the midpoint (1.3998) is inside it: rejected, and the
        // seed P1 stands in (or nothing, with Skip).
        let f = crwn_filter(
            &p,
            &CrwnParams {
                radius: Some(1.41),
                ..CrwnParams::default()
            },
        )
        .unwrap();
        let c = &f.circles[1];
        assert_eq!(c.inside, vec![1, 2]);
        assert_eq!(c.rejected, 1);
        assert_eq!(c.choice, Choice::SeedFallback);
        assert_eq!(c.filtered, Some(p[1]));
        let f = crwn_filter(
            &p,
            &CrwnParams {
                radius: Some(1.41),
                no_valid_pair: NoValidPair::Skip,
                ..CrwnParams::default()
            },
        )
        .unwrap();
        assert_eq!(f.circles[1].choice, Choice::Nothing);
        assert_eq!(f.points.len(), 1);
    }

    #[test]
    fn crwn_on_a_triangulation_equals_crwn_of_its_points() {
        // `crwn_on` skips the filter's triangulation of the input: the same
        // output as the filter then CR (and `crwn`) on noisy circles (each hull policy, the default and an
        // override radius), a grid-snapped sample and one with duplicates;
        // a bad radius is refused as by `crwn`.
        let mut inputs: Vec<Vec<Point>> = (0..4).map(|s| noisy_circle(80, 3, 0.1, s)).collect();
        inputs.push(
            noisy_circle(60, 2, 0.1, 9)
                .iter()
                .map(|p| Point::new((p.x * 32.0).round() / 32.0, (p.y * 32.0).round() / 32.0))
                .collect(),
        );
        let mut dup = inputs[0].clone();
        dup.extend_from_slice(&inputs[0][..7]);
        inputs.push(dup);
        for (k, pts) in inputs.iter().enumerate() {
            let t = triangulate(pts, Algorithm::DivideAndConquer).unwrap();
            for hull in [HullPolicy::Finite, HullPolicy::Infinite, HullPolicy::Clip] {
                for radius in [None, Some(0.05)] {
                    let params = CrwnParams {
                        hull,
                        radius,
                        ..CrwnParams::default()
                    };
                    // The definition: the filter, then CR on its points.
                    let filtered = crwn_filter(pts, &params).unwrap();
                    let cr = cr_points(&filtered.points, hull).unwrap();
                    let whole = CrwnOutput { filtered, cr };
                    assert_eq!(crwn(pts, &params).unwrap(), whole, "input {k} {hull:?}");
                    assert!(!whole.cr.edge_list().is_empty(), "input {k}");
                    assert_eq!(crwn_on(&t, &params).unwrap(), whole, "input {k} {hull:?}");
                }
            }
            let bad = CrwnParams {
                radius: Some(f64::NAN),
                ..CrwnParams::default()
            };
            assert!(matches!(crwn_on(&t, &bad), Err(CrwnError::BadRadius(_))));
        }
    }

    #[test]
    fn degenerate_inputs_are_well_defined() {
        let none = crwn(&[], &CrwnParams::default()).unwrap();
        assert!(none.filtered.points.is_empty() && none.cr.edge_list().is_empty());
        let one = crwn(&[Point::new(1.0, 1.0)], &CrwnParams::default()).unwrap();
        assert_eq!(one.filtered.points.len(), 1);
        // Collinear: no Voronoi vertex, rho undefined: identity filter.
        let line: Vec<Point> = (0..5).map(|k| Point::new(k as f64, 0.0)).collect();
        let l = crwn(&line, &CrwnParams::default()).unwrap();
        assert!(l.filtered.rho.is_none());
        assert_eq!(l.filtered.points, line);
        assert_eq!(l.cr.edge_list().len(), 4);
        let dup = [
            Point::new(0.0, 0.0),
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(0.0, 1.0),
        ];
        assert!(crwn(&dup, &CrwnParams::default()).is_ok());
        assert!(matches!(
            crwn(
                &dup,
                &CrwnParams {
                    radius: Some(-1.0),
                    ..CrwnParams::default()
                }
            ),
            Err(CrwnError::BadRadius(_))
        ));
        assert!(crwn(&[Point::new(f64::INFINITY, 0.0)], &CrwnParams::default()).is_err());
    }

    #[test]
    fn noisy_circle_is_thinned_and_reconstructed() {
        // 100 positions, 3 noise points each within 0.02 (f = 1): rho/2 is
        // about the noise scale; S' has far fewer points and CR on it gives
        // a closed curve with every degree 2.
        let pts = noisy_circle(100, 3, 0.02, 4);
        let out = crwn(
            &pts,
            &CrwnParams {
                radius: Some(0.04),
                ..CrwnParams::default()
            },
        )
        .unwrap();
        let n = out.filtered.points.len();
        assert!(n < 150 && n > 40, "{n}");
        let g = lune_workbench::metrics::graph_shape(n, &out.cr.edge_list());
        assert_eq!(g.components, 1);
    }
}
