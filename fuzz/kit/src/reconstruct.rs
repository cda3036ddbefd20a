//! The `reconstruct` target: every reconstruction of the method table (CR with each hull
//! policy, CRWN, `curve`, `curve-noisy`) on fuzzed point sets, from the `triangulate`
//! target's small tie-heavy sets up to [`MAX_CURVE_POINTS`] noisy samples of a curve.
//!
//! # Property
//! - **No refusal of valid input**: every method returns `Ok` on every finite point set
//!   that the triangulation accepts (the bug class of issue 19 item 2: constructions out of
//!   range made methods refuse valid input).
//! - **CR is its definition**: the kept and the deleted edges partition the RNG; with the
//!   `finite` and `infinite` hull policies an edge `pq` is deleted iff at both ends every
//!   triangle's circumradius is below `|pq|` (exact rationals up to [`RATIONAL_CR_MAX`]
//!   points, lune's exact `compare_circumradius` above; [`check_cr`]).
//! - **Output invariants**: `curve` has degree at most 2; the new points of CRWN and
//!   `curve-noisy` are finite and every edge joins two of them.
//! - All of it on the two-thread triangulation, which has the one-thread arrays, at the
//!   default windows and at windows from 16 points ([`crate::threads`]).

use core::cmp::Ordering;

use crate::bytes::Bytes;
use crate::print::{points_lit, test_fn};
use crate::triangulate::TriangulateCase;
use lune_delaunay::{triangulate, Algorithm, Point, VertexId};
use lune_methods::{Family, Spec};
use lune_reconstruct::HullPolicy;

/// The largest number of points of a decoded curve sample.
pub const MAX_CURVE_POINTS: usize = 3000;

/// Above this many points CR's definition is evaluated with lune's exact predicate
/// instead of exact rationals (see [`check_cr`]).
pub const RATIONAL_CR_MAX: usize = 300;

/// One decoded input of the `reconstruct` target.
#[derive(Clone, PartialEq)]
pub struct ReconstructCase {
    /// The points, in input order.
    pub points: Vec<[f64; 2]>,
}

/// Prints the case as a regression test for `crates/lune-reconstruct/tests/fuzz_regressions.rs`.
impl core::fmt::Debug for ReconstructCase {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let body = format!("check_reconstructions(&{});", points_lit(&self.points));
        f.write_str(&test_fn("reconstruct", &body))
    }
}

impl<'a> arbitrary::Arbitrary<'a> for ReconstructCase {
    fn arbitrary(u: &mut arbitrary::Unstructured<'a>) -> arbitrary::Result<Self> {
        let n = u.len();
        Ok(ReconstructCase::decode(u.bytes(n)?))
    }
}

impl ReconstructCase {
    /// Decode a case (never fails). First byte even: the `triangulate` target's points
    /// from the rest. Odd: a sample of a closed curve `r(t) = 1 + a cos(k t)` (lobes `k`,
    /// amplitude `a`), `n` points (up to [`MAX_CURVE_POINTS`]), each moved by noise and
    /// snapped to a grid of `2^-g` (ties), all read from the bytes; then scaled by `2^s`.
    pub fn decode(data: &[u8]) -> ReconstructCase {
        let mut b = Bytes::new(data);
        let mode = b.u8();
        if mode.is_multiple_of(2) {
            return ReconstructCase {
                points: TriangulateCase::decode(data.get(1..).unwrap_or(&[])).points,
            };
        }
        // Two bytes: one (`below`, at most 255) never reached the thousands.
        let n = 3 + b.u16() as usize % (MAX_CURVE_POINTS - 2);
        let lobes = f64::from(b.below(7));
        let amp = f64::from(b.below(8)) / 16.0;
        let noise = f64::from(b.below(64)) / 1024.0;
        let per = 1 + b.below(3) as usize; // points per sample position
        let grid = crate::bytes::pow2(-(b.range(4, 40)));
        let scale = crate::bytes::pow2(b.range(-60, 60));
        let mut seed = b.u64() | 1;
        let mut rnd = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let positions = n.div_ceil(per);
        let mut points = Vec::with_capacity(n);
        for i in 0..positions {
            let t = i as f64 * std::f64::consts::TAU / positions as f64;
            let r = 1.0 + amp * (lobes * t).cos();
            for _ in 0..per {
                if points.len() == n {
                    break;
                }
                let x = r * t.cos() + noise * rnd();
                let y = r * t.sin() + noise * rnd();
                let snap = |v: f64| (v / grid).round() * grid * scale;
                points.push([snap(x), snap(y)]);
            }
        }
        ReconstructCase { points }
    }
}

/// Run the property of the module docs on one case.
pub fn check(case: &ReconstructCase) -> Result<(), String> {
    let pts: Vec<Point> = case.points.iter().map(|&p| Point::from(p)).collect();
    let t = match triangulate(&pts, Algorithm::DivideAndConquer) {
        Ok(t) => t,
        // The triangulation's own refusals are the `triangulate` target's business.
        Err(_) => return Ok(()),
    };
    // Every reconstruction runs on the two-thread triangulation (the same arrays).
    let t = crate::threads::same_on_two_threads(&pts, &t)?;
    let rng = lune_graphs::rng(&t);
    for m in lune_methods::methods()
        .iter()
        .filter(|m| m.family == Family::Reconstruction)
    {
        let base = Spec::named(m.name).map_err(|e| e.to_string())?;
        let hulls: &[HullPolicy] = if m.name == "cr" {
            &[HullPolicy::Finite, HullPolicy::Infinite, HullPolicy::Clip]
        } else {
            &[HullPolicy::Finite]
        };
        for &hull in hulls {
            let spec = base.with_hull(hull).unwrap_or(base);
            let out = spec
                .run(&t)
                .map_err(|e| format!("{}: refused valid input: {e}", spec.label()))?;
            let label = spec.label();
            match out.points.as_deref() {
                Some(new) => {
                    if let Some(k) = new.iter().position(|p| !p.is_finite()) {
                        return Err(format!("{label}: new point {k} is not finite"));
                    }
                    if out.graph.num_vertices() != new.len() {
                        return Err(format!("{label}: the graph is not over the new points"));
                    }
                }
                None if m.name == "curve" && out.graph.stats().max_degree > 2 => {
                    return Err(format!("{label}: a vertex of degree above 2"));
                }
                None => {}
            }
            if m.name == "cr" {
                check_cr(&t, &rng, hull)?;
            }
        }
    }
    Ok(())
}

/// CR against its definition: an RNG edge `pq` is deleted iff, at both ends `v`, the cell
/// has a vertex that counts and every one is nearer to `v` than `|pq|`. For the `finite`
/// and `infinite` policies a cell vertex is a circumcentre, and "nearer than `|pq|`" is the
/// circumradius of a triangle at `v` against `|pq|`: decided here in exact rationals
/// (`lune_oracle`), independently of lune's predicates. `clip` cells have constructed
/// corners: only the partition of the RNG is checked for them.
fn check_cr(
    t: &lune_delaunay::Triangulation,
    rng: &lune_graphs::Graph,
    hull: HullPolicy,
) -> Result<(), String> {
    let out = lune_reconstruct::cr(t, hull);
    let kept = out.graph.edges();
    let mut deleted: Vec<(u32, u32)> = out.deleted.iter().map(|d| d.edge).collect();
    deleted.sort_unstable();
    let mut union: Vec<(u32, u32)> = kept.iter().chain(&deleted).copied().collect();
    union.sort_unstable();
    if union != rng.edges() {
        return Err(format!("cr {hull}: kept ∪ deleted is not the RNG"));
    }
    if hull == HullPolicy::Clip {
        return Ok(());
    }
    // Exact rationals up to RATIONAL_CR_MAX points; above, lune's own exact
    // `compare_circumradius` (checked against the rationals by the `predicates` target):
    // the rationals under AddressSanitizer made a 3000-point curve take minutes.
    let rational = t.points().len() <= RATIONAL_CR_MAX;
    let q = |v: u32| -> [f64; 2] {
        let p = t.point(VertexId::from_index(v as usize));
        [p.x, p.y]
    };
    let below = |v: u32, i: u32, j: u32| -> bool {
        let vid = VertexId::from_index(v as usize);
        if hull == HullPolicy::Infinite && t.is_hull_vertex(vid) {
            return false;
        }
        let mut around = t.triangles_around(vid).peekable();
        around.peek().is_some()
            && around.all(|(a, b)| {
                let (pv, pa, pb, pi, pj) =
                    (q(v), q(a.index() as u32), q(b.index() as u32), q(i), q(j));
                let order = if rational {
                    lune_oracle::predicates::compare_circumradius(pv, pa, pb, pi, pj)
                } else {
                    let p = |c: [f64; 2]| Point::new(c[0], c[1]);
                    lune_predicates::compare_circumradius(p(pv), p(pa), p(pb), p(pi), p(pj))
                };
                order == Ordering::Less
            })
    };
    for &(i, j) in rng.edges() {
        let want = below(i, i, j) && below(j, i, j);
        let got = deleted.binary_search(&(i, j)).is_ok();
        if want != got {
            return Err(format!(
                "cr {hull}: edge ({i}, {j}) deleted {got}, by the definition {want}"
            ));
        }
    }
    Ok(())
}
