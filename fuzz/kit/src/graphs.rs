//! The `graphs` target: every neighbourhood graph of `lune-graphs` against its
//! brute-force definition in exact arithmetic (`lune_oracle::graphs`), on the
//! small tie-heavy point sets of the `triangulate` target (at most
//! [`MAX_POINTS`] points) and two β values from the bytes.
//!
//! # Property
//! Delaunay edges between the oracle's strong and weak bounds; Gabriel, RNG,
//! lune- and circle-based β-skeletons, NNG, the sphere-of-influence graph,
//! Urquhart, NN-crust and the conservative crust equal to their oracles edge
//! for edge; NNG ⊆ SIG; the EMST a
//! spanning tree with the oracle's multiset of squared lengths; the crust
//! (at most [`CRUST_ORACLE_MAX`] points) between its bounds; the hierarchy
//! certificate valid; all of it on the two-thread triangulation, which has
//! the one-thread arrays ([`crate::threads`]). Out-of-domain sets are the `triangulate` target's
//! business and are skipped here.

use crate::bytes::{ulps, Bytes};
use crate::print::{f64_lit, points_lit, test_fn};
use crate::triangulate::TriangulateCase;
use lune_delaunay::{triangulate, Algorithm, Point, Triangulation};
use lune_graphs as g;
use lune_oracle::graphs as o;

/// The largest number of points decoded.
pub const MAX_POINTS: usize = 24;
/// The largest number of points for which the O(m³) crust oracle runs.
pub const CRUST_ORACLE_MAX: usize = 16;

/// One decoded input of the `graphs` target.
#[derive(Clone, PartialEq)]
pub struct GraphsCase {
    /// The points, in input order.
    pub points: Vec<[f64; 2]>,
    /// β for the lune-based skeleton (`≥ 1`).
    pub beta_lune: f64,
    /// β for the circle-based skeleton (`≥ 1`).
    pub beta_circle: f64,
}

/// Prints the case as a regression test for `crates/lune-graphs/tests/fuzz_regressions.rs`.
impl core::fmt::Debug for GraphsCase {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let body = format!(
            "check_graphs(&{}, {}, {});",
            points_lit(&self.points),
            f64_lit(self.beta_lune),
            f64_lit(self.beta_circle)
        );
        f.write_str(&test_fn("graphs", &body))
    }
}

impl<'a> arbitrary::Arbitrary<'a> for GraphsCase {
    fn arbitrary(u: &mut arbitrary::Unstructured<'a>) -> arbitrary::Result<Self> {
        let n = u.len();
        Ok(GraphsCase::decode(u.bytes(n)?))
    }
}

fn read_beta(b: &mut Bytes<'_>) -> f64 {
    let k = b.u8();
    match k % 4 {
        0 => [1.0, 1.25, 1.5, 2.0, 2.125, 3.0, 4.0625, 5.5][(k as usize / 4) % 8],
        1 => ulps(1.0, (k / 4) as i32),
        2 => ulps(2.0, (k / 4) as i32 - 32),
        _ => 1.0 + (k / 4) as f64 / 8.0,
    }
}

impl GraphsCase {
    /// Decode a case from fuzz bytes (never fails): two β bytes, then the
    /// points as in [`TriangulateCase::decode`], cut to [`MAX_POINTS`].
    pub fn decode(data: &[u8]) -> GraphsCase {
        let mut b = Bytes::new(data);
        let beta_lune = read_beta(&mut b);
        let beta_circle = read_beta(&mut b);
        let rest = data.get(2..).unwrap_or(&[]);
        let mut points = TriangulateCase::decode(rest).points;
        points.truncate(MAX_POINTS);
        GraphsCase {
            points,
            beta_lune,
            beta_circle,
        }
    }
}

fn edges_of(t: &Triangulation) -> Vec<(u32, u32)> {
    t.edges()
        .into_iter()
        .map(|(a, b)| (a.index() as u32, b.index() as u32))
        .collect()
}

/// Run the property of the module docs on one case.
pub fn check(case: &GraphsCase) -> Result<(), String> {
    let pts: Vec<Point> = case.points.iter().map(|&p| Point::from(p)).collect();
    let Ok(t1) = triangulate(&pts, Algorithm::DivideAndConquer) else {
        return Ok(()); // no power of two fits: the triangulate target checks the error
    };
    // Every graph below runs on the two-thread triangulation (the same
    // arrays, a budget of two threads for the graphs and the crust).
    let t = crate::threads::same_on_two_threads(&pts, &t1)?;
    // The oracles run on the triangulation's points: the input times the
    // exact power of two `triangulate` chose (the identity inside the
    // domain), so that they and lune see the same Voronoi vertices.
    let internal: Vec<[f64; 2]> = t.points().iter().map(|p| [p.x, p.y]).collect();
    let a = &internal;
    let same = |name: &str, got: &g::Graph, want: Vec<(u32, u32)>| -> Result<(), String> {
        if got.edges() == want.as_slice() {
            Ok(())
        } else {
            Err(format!("{name}: got {:?}\nwant {want:?}", got.edges()))
        }
    };
    let de = edges_of(&t);
    let (strong, weak) = o::delaunay_edge_bounds(a);
    if !strong.iter().all(|e| de.binary_search(e).is_ok())
        || !de.iter().all(|e| weak.binary_search(e).is_ok())
    {
        return Err(format!(
            "delaunay outside its bounds: {de:?} strong {strong:?} weak {weak:?}"
        ));
    }
    same("delaunay", &g::delaunay(&t), de.clone())?;
    same("gabriel", &g::gabriel(&t), o::gabriel(a))?;
    same("rng", &g::rng(&t), o::rng(a))?;
    let bl = g::beta_skeleton(&t, case.beta_lune)
        .map_err(|e| format!("beta={}: {e}", case.beta_lune))?;
    same(
        &format!("beta={}", case.beta_lune),
        &bl,
        o::beta_lune(a, case.beta_lune),
    )?;
    let bc = g::beta_circle_skeleton(&t, case.beta_circle)
        .map_err(|e| format!("beta-circle={}: {e}", case.beta_circle))?;
    same(
        &format!("beta-circle={}", case.beta_circle),
        &bc,
        o::beta_circle(a, case.beta_circle),
    )?;
    let nng = g::nng(&t);
    same("nng", &nng, o::nng(a))?;
    let sig = g::sig(&t);
    same("sig", &sig, o::sig(a))?;
    if !nng.is_subgraph_of(&sig) {
        return Err(format!("nng is not in sig: {:?}", nng.edges()));
    }
    let emst = g::emst(&t);
    if !o::is_spanning_tree(a, emst.edges()) {
        return Err(format!("emst is not a spanning tree: {:?}", emst.edges()));
    }
    if o::squared_lengths(a, emst.edges()) != o::mst_squared_lengths(a) {
        return Err(format!("emst is not minimum: {:?}", emst.edges()));
    }
    let tris: Vec<[u32; 3]> = t
        .triangles()
        .iter()
        .map(|tr| {
            [
                tr[0].index() as u32,
                tr[1].index() as u32,
                tr[2].index() as u32,
            ]
        })
        .collect();
    same("urquhart", &g::urquhart(&t), o::urquhart(a, &de, &tris))?;
    same("nn-crust", &g::nn_crust(&t), o::nn_crust(a, &de))?;
    let vor: Vec<[f64; 2]> = t.voronoi().vertices().iter().map(|p| [p.x, p.y]).collect();
    // Finding 1 of docs/robustness.md (fixed): the circumcentre of a near-flat
    // triangle can be ±inf or NaN (its float determinant rounds to 0). The
    // oracle takes finite vertices only; a non-finite one holds no point of
    // any disk, so lune must agree with the oracle over the finite ones.
    let finite: Vec<[f64; 2]> = vor
        .iter()
        .copied()
        .filter(|v| v[0].is_finite() && v[1].is_finite())
        .collect();
    let cc = g::conservative_crust(&t);
    same("conservative-crust", &cc, o::conservative_crust(a, &finite)).map_err(|e| {
        if finite.len() < vor.len() {
            format!(
                "{e}\n({} of {} Voronoi vertices are not finite)",
                vor.len() - finite.len(),
                vor.len()
            )
        } else {
            e
        }
    })?;
    if a.len() <= CRUST_ORACLE_MAX {
        // Every finite set has a crust: the samples and the finite Voronoi vertices,
        // triangulated (issue 19 item 2: a far circumcentre used to be refused).
        let c = g::crust(&t).map_err(|e| format!("crust failed: {e}"))?;
        let (cs, cw) = o::crust_bounds(a, &finite);
        let ce = c.edges();
        if !cs.iter().all(|e| ce.binary_search(e).is_ok())
            || !ce.iter().all(|e| cw.binary_search(e).is_ok())
        {
            return Err(format!(
                "crust outside its bounds: {ce:?} strong {cs:?} weak {cw:?}"
            ));
        }
    }
    let cert = g::hierarchy(&t).map_err(|e| e.to_string())?;
    if !cert.is_valid() {
        return Err(format!("hierarchy broken: {cert:?}"));
    }
    Ok(())
}
