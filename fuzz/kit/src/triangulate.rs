//! The `triangulate` target: small point sets full of ties, triangulated by
//! divide and conquer (and Bowyer–Watson once it is available), checked by
//! the exact checker and by brute-force oracles in exact rationals.
//!
//! # Inputs
//! Up to [`MAX_POINTS`] points from one of seven families: a small grid
//! (k×k, k ≤ 8); a base configuration (grid, lattice circle, line) with every
//! coordinate moved by a few ulps; points of the lattice circle `x² + y² = 65²`
//! with its centre; a lattice line; a few distinct points repeated (with
//! `-0.0` copies); random coordinates spread over the whole domain
//! (lowest bit `2^-150` and up, below `2^150`); Kettner et al.'s ulp grid next to the line through
//! `(12, 12)` and `(24, 24)`. Each family is translated (up to 2^30 units) and
//! scaled by `2^e`; a few inputs are scaled out of the domain on purpose.
//!
//! # Property
//! * Input outside the domain is rescaled by `triangulate` (an exact power of
//!   two) and triangulated like any other; a set whose coordinates span more
//!   binary orders than the domain holds is triangulated as given (issue 19
//!   item 1: the predicates are exact on every finite input); only a
//!   non-finite coordinate is refused (`NonFinite`, recomputed here), never
//!   with a panic.
//! * Every finite set: `check()` passes; duplicates map to their first occurrence;
//!   no input point is strictly inside any triangle's circumcircle
//!   (`empty_circle_violations`, exact); the edges are those of the triangles,
//!   or the sorted path when all points are collinear; for at most
//!   [`HULL_ORACLE_MAX`] points the hull equals the oracle's hull points; for
//!   at most [`PERTURBED_ORACLE_MAX`] distinct points the triangles and edges
//!   equal the brute-force perturbed Delaunay triangulation (O(n⁴)).
//! * Bowyer–Watson (when it does not return `Unsupported`): `check()` passes
//!   and its edges and triangles are identical to divide and conquer's;
//!   inserting the last point into the triangulation of the others gives the
//!   same triangulation too.
//! * Two threads, at the default windows and at windows from 16 points:
//!   the one-thread arrays ([`crate::threads`]).

use crate::bytes::{circle65, pow2, spread_coordinate, ulps, Bytes, Frame};
use crate::print::{points_lit, test_fn};
use lune_delaunay::{triangulate, Algorithm, Point, Triangulation, TriangulationError};
use lune_oracle::delaunay as oracle;

/// The largest number of points decoded.
pub const MAX_POINTS: usize = 40;
/// The largest number of distinct points checked against the O(n⁴) oracle.
pub const PERTURBED_ORACLE_MAX: usize = 14;
/// The largest number of points checked against the O(n³) hull oracle.
pub const HULL_ORACLE_MAX: usize = 24;

/// One decoded input of the `triangulate` target.
#[derive(Clone, PartialEq)]
pub struct TriangulateCase {
    /// The points, in input order.
    pub points: Vec<[f64; 2]>,
}

/// Prints the case as a regression test for `crates/lune-delaunay/tests/fuzz_regressions.rs`.
impl core::fmt::Debug for TriangulateCase {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let body = format!("check_triangulation(&{});", points_lit(&self.points));
        f.write_str(&test_fn("triangulate", &body))
    }
}

impl<'a> arbitrary::Arbitrary<'a> for TriangulateCase {
    fn arbitrary(u: &mut arbitrary::Unstructured<'a>) -> arbitrary::Result<Self> {
        let n = u.len();
        Ok(TriangulateCase::decode(u.bytes(n)?))
    }
}

/// A frame inside the triangulation domain `[2^-150, 2^150]` (coordinates up
/// to 2^31 lattice units, ulp moves of zero at 2^(e-52)), or, for one input
/// in 16, anywhere.
fn domain_frame(b: &mut Bytes<'_>) -> Frame {
    if b.below(16) == 0 {
        Frame::read(b, -1000, 990)
    } else {
        Frame::read(b, -98, 118)
    }
}

impl TriangulateCase {
    /// Decode a case from fuzz bytes (never fails).
    pub fn decode(data: &[u8]) -> TriangulateCase {
        let mut b = Bytes::new(data);
        let mode = b.below(7);
        let n = b.below(MAX_POINTS as u32 + 1) as usize;
        let points = match mode {
            0 => {
                let f = domain_frame(&mut b);
                let k = 2 + b.below(7) as i32;
                (0..n)
                    .map(|_| f.at((b.range(0, k - 1) as i64, b.range(0, k - 1) as i64), (0, 0)))
                    .collect()
            }
            1 => {
                let f = domain_frame(&mut b);
                let kmax = [1, 2, 3, 64][b.below(4) as usize];
                let base = b.below(3);
                (0..n)
                    .map(|_| {
                        let c = match base {
                            0 => (b.range(0, 5) as i64, b.range(0, 5) as i64),
                            1 => circle65()[b.below(36) as usize],
                            _ => {
                                let t = b.range(-20, 20) as i64;
                                (t, 2 * t + 1)
                            }
                        };
                        let k = if b.below(2) == 0 {
                            (0, 0)
                        } else {
                            (b.range(-kmax, kmax), b.range(-kmax, kmax))
                        };
                        f.at(c, k)
                    })
                    .collect()
            }
            2 => {
                let f = domain_frame(&mut b);
                (0..n)
                    .map(|_| {
                        let c = if b.below(8) == 0 {
                            (0, 0)
                        } else {
                            circle65()[b.below(36) as usize]
                        };
                        f.at(c, (b.kick(1), b.kick(1)))
                    })
                    .collect()
            }
            3 => {
                let f = domain_frame(&mut b);
                let o = (b.range(-50, 50) as i64, b.range(-50, 50) as i64);
                let d = (b.range(-7, 7) as i64, b.range(-7, 7) as i64);
                (0..n)
                    .map(|_| {
                        let t = b.range(-10, 10) as i64;
                        let k = if b.below(6) == 0 {
                            (b.kick(2), b.kick(2))
                        } else {
                            (0, 0)
                        };
                        f.at((o.0 + t * d.0, o.1 + t * d.1), k)
                    })
                    .collect()
            }
            4 => {
                let f = domain_frame(&mut b);
                let m = 1 + b.below(5) as usize;
                let base: Vec<[f64; 2]> = (0..m)
                    .map(|_| f.at((b.range(-2, 2) as i64, b.range(-2, 2) as i64), (0, 0)))
                    .collect();
                (0..n)
                    .map(|_| {
                        let p = base[b.below(m as u32) as usize];
                        // -0.0 is a duplicate of 0.0 (IEEE equality).
                        if b.below(3) == 0 {
                            [
                                if p[0] == 0.0 { -0.0 } else { p[0] },
                                if p[1] == 0.0 { -0.0 } else { p[1] },
                            ]
                        } else {
                            p
                        }
                    })
                    .collect()
            }
            5 => {
                let (lo, hi) = if b.below(4) == 0 {
                    (-150, 149)
                } else {
                    let base = b.range(-150, 100);
                    (base, base + 40)
                };
                (0..n)
                    .map(|_| {
                        [
                            spread_coordinate(&mut b, lo, hi),
                            spread_coordinate(&mut b, lo, hi),
                        ]
                    })
                    .collect()
            }
            _ => {
                // Kettner et al.: p near the line through (12, 12), (24, 24), on an ulp grid.
                let x0 = [0.5, 0.1, 1.0 / 3.0, 17.3][b.below(4) as usize];
                let step = 1 + b.below(8) as i32;
                let mut v = vec![[12.0, 12.0], [24.0, 24.0]];
                v.extend((2..n.max(2)).map(|_| {
                    let (i, j) = (b.range(-128, 127) * step, b.range(-128, 127) * step);
                    [ulps(x0, i), ulps(x0, j)]
                }));
                v.truncate(n);
                let s = pow2(b.range(-40, 40));
                v.into_iter().map(|p| [p[0] * s, p[1] * s]).collect()
            }
        };
        TriangulateCase { points }
    }
}

fn edges(t: &Triangulation) -> Vec<(usize, usize)> {
    t.edges()
        .into_iter()
        .map(|(a, b)| (a.index(), b.index()))
        .collect()
}

fn triangles(t: &Triangulation) -> Vec<[usize; 3]> {
    let mut v: Vec<[usize; 3]> = t
        .triangles()
        .into_iter()
        .map(|[a, b, c]| oracle::normalise_triangle([a.index(), b.index(), c.index()]))
        .collect();
    v.sort_unstable();
    v
}

/// The error `triangulate` must return: the first non-finite coordinate;
/// every finite set is triangulated, whatever its span.
fn expected_error(points: &[[f64; 2]]) -> Option<TriangulationError> {
    points
        .iter()
        .position(|p| !p[0].is_finite() || !p[1].is_finite())
        .map(|index| TriangulationError::NonFinite { index })
}

/// Run the property of the module docs on one case.
pub fn check(case: &TriangulateCase) -> Result<(), String> {
    check_points(&case.points)
}

/// [`check`] on raw points.
pub fn check_points(a: &[[f64; 2]]) -> Result<(), String> {
    let pts: Vec<Point> = a.iter().map(|&p| Point::from(p)).collect();
    let dc = triangulate(&pts, Algorithm::DivideAndConquer);
    if let Some(want) = expected_error(a) {
        return match dc {
            Err(e) if e == want => Ok(()),
            Err(e) => Err(format!("expected {want:?}, got {e:?}")),
            Ok(_) => Err(format!("expected {want:?}, got a triangulation")),
        };
    }
    let t = dc.map_err(|e| format!("divide and conquer failed: {e}"))?;
    t.check().map_err(|e| format!("divide and conquer: {e}"))?;
    verify(&t, a)?;
    crate::threads::same_on_two_threads(&pts, &t)?;
    // Bowyer–Watson, when available.
    match triangulate(&pts, Algorithm::BowyerWatson) {
        Ok(bw) => {
            bw.check().map_err(|e| format!("Bowyer-Watson: {e}"))?;
            if edges(&bw) != edges(&t) || triangles(&bw) != triangles(&t) {
                return Err(format!(
                    "Bowyer-Watson differs from divide and conquer:\n bw edges {:?}\n dc edges {:?}",
                    edges(&bw),
                    edges(&t)
                ));
            }
        }
        Err(TriangulationError::Unsupported(_)) => {}
        Err(e) => return Err(format!("Bowyer-Watson failed: {e}")),
    }
    // Insertion of the last point, when available.
    if let Some((&last, rest)) = pts.split_last() {
        let mut t2 = triangulate(rest, Algorithm::DivideAndConquer)
            .map_err(|e| format!("prefix failed: {e}"))?;
        match t2.insert(last) {
            Ok(v) => {
                t2.check().map_err(|e| format!("after insert: {e}"))?;
                if v != t.representative(pts.len() - 1) {
                    return Err(format!(
                        "insert returned {v:?}, want {:?}",
                        t.representative(pts.len() - 1)
                    ));
                }
                if edges(&t2) != edges(&t) || triangles(&t2) != triangles(&t) {
                    return Err(format!(
                        "insert differs: {:?} vs {:?}",
                        edges(&t2),
                        edges(&t)
                    ));
                }
            }
            Err(TriangulationError::Unsupported(_)) => {}
            // The prefix has its own scale; the last point may not fit it.
            Err(TriangulationError::OutOfDomain { .. }) if t2.scale() != t.scale() => {}
            Err(e) => return Err(format!("insert failed: {e}")),
        }
    }
    Ok(())
}

fn verify(t: &Triangulation, a: &[[f64; 2]]) -> Result<(), String> {
    let (rep, distinct) = oracle::first_occurrences(a);
    for (i, &r) in rep.iter().enumerate() {
        if t.representative(i).index() != r {
            return Err(format!(
                "point {i}: representative {}, want {r}",
                t.representative(i).index()
            ));
        }
    }
    if t.num_vertices() != distinct.len() || t.duplicate_count() != a.len() - distinct.len() {
        return Err(format!(
            "{} vertices, want {}",
            t.num_vertices(),
            distinct.len()
        ));
    }
    let tris = triangles(t);
    let bad = oracle::empty_circle_violations(a, &tris);
    if !bad.is_empty() {
        return Err(format!(
            "{} empty-circle violations, e.g. {:?}",
            bad.len(),
            &bad[..bad.len().min(3)]
        ));
    }
    let e = edges(t);
    if tris.is_empty() {
        let mut path = oracle::sorted_path(a);
        path.sort_unstable();
        if e != path {
            return Err(format!(
                "collinear set: edges {e:?}, want the sorted path {path:?}"
            ));
        }
    } else if e != oracle::edges_of_triangles(&tris) {
        return Err(format!("edges {e:?} are not the edges of the triangles"));
    }
    if a.len() <= HULL_ORACLE_MAX {
        let mut hull: Vec<usize> = t.hull().into_iter().map(|v| v.index()).collect();
        hull.sort_unstable();
        let want = oracle::hull_points(a);
        if hull != want {
            return Err(format!("hull {hull:?}, want {want:?}"));
        }
    }
    if distinct.len() <= PERTURBED_ORACLE_MAX {
        let want = oracle::perturbed_delaunay_triangles(a);
        if tris != want {
            return Err(format!(
                "triangles {tris:?}\nwant the perturbed Delaunay triangles {want:?}"
            ));
        }
        let want = oracle::perturbed_delaunay_edges(a);
        if e != want {
            return Err(format!(
                "edges {e:?}\nwant the perturbed Delaunay edges {want:?}"
            ));
        }
    }
    Ok(())
}
