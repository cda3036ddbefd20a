//! Every graph against its brute-force definition in exact arithmetic
//! (`lune_oracle::graphs`), on random, grid-snapped, cocircular, collinear,
//! clustered and duplicate-laden inputs, plus the hierarchy certificate and
//! NNG ⊆ SIG.
//!
//! Case counts follow `PROPTEST_CASES` (default 256 per family). Long mode:
//! `PROPTEST_CASES=100000 cargo test -p lune-graphs --release --test oracle`.

use lune_delaunay::{triangulate, Algorithm, Point, Triangulation};
use lune_graphs as g;
use lune_oracle::graphs as o;
use proptest::prelude::*;

fn arr(points: &[Point]) -> Vec<[f64; 2]> {
    points.iter().map(|p| [p.x, p.y]).collect()
}

fn edges_of(t: &Triangulation) -> Vec<(u32, u32)> {
    t.edges()
        .into_iter()
        .map(|(a, b)| (a.index() as u32, b.index() as u32))
        .collect()
}

/// Check every graph of `points` against the oracles; `Err` names the graph.
fn check_all(points: &[Point]) -> Result<(), String> {
    let t = triangulate(points, Algorithm::DivideAndConquer).map_err(|e| e.to_string())?;
    let a = arr(points);
    let same = |name: &str, got: &g::Graph, want: Vec<(u32, u32)>| -> Result<(), String> {
        if got.edges() == want.as_slice() {
            Ok(())
        } else {
            Err(format!(
                "{name}: got {:?}\nwant {:?}\npoints {:?}",
                got.edges(),
                want,
                a
            ))
        }
    };
    // Delaunay: strong ⊆ E ⊆ weak.
    let del = g::delaunay(&t);
    let (strong, weak) = o::delaunay_edge_bounds(&a);
    let de = edges_of(&t);
    if !strong.iter().all(|e| de.binary_search(e).is_ok())
        || !de.iter().all(|e| weak.binary_search(e).is_ok())
    {
        return Err(format!(
            "delaunay outside its bounds: {de:?} strong {strong:?} weak {weak:?}"
        ));
    }
    same("delaunay", &del, de.clone())?;
    same("gabriel", &g::gabriel(&t), o::gabriel(&a))?;
    same("rng", &g::rng(&t), o::rng(&a))?;
    for beta in [1.0, 1.25, 1.5, 2.0, 3.0, 5.5] {
        let got = g::beta_skeleton(&t, beta).map_err(|e| e.to_string())?;
        same(&format!("beta={beta}"), &got, o::beta_lune(&a, beta))?;
        let got = g::beta_circle_skeleton(&t, beta).map_err(|e| e.to_string())?;
        same(
            &format!("beta-circle={beta}"),
            &got,
            o::beta_circle(&a, beta),
        )?;
    }
    let nng = g::nng(&t);
    same("nng", &nng, o::nng(&a))?;
    let sig = g::sig(&t);
    same("sig", &sig, o::sig(&a))?;
    // NNG ⊆ SIG (a theorem: |pq| = r_p ≤ r_p + r_q for a nearest neighbour q of p).
    if !nng.is_subgraph_of(&sig) {
        return Err(format!("nng is not in sig: {:?} of {a:?}", nng.edges()));
    }
    let emst = g::emst(&t);
    if !o::is_spanning_tree(&a, emst.edges()) {
        return Err(format!(
            "emst is not a spanning tree: {:?} of {a:?}",
            emst.edges()
        ));
    }
    if o::squared_lengths(&a, emst.edges()) != o::mst_squared_lengths(&a) {
        return Err(format!("emst is not minimum: {:?} of {a:?}", emst.edges()));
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
    same("urquhart", &g::urquhart(&t), o::urquhart(&a, &de, &tris))?;
    same("nn-crust", &g::nn_crust(&t), o::nn_crust(&a, &de))?;
    let vor = arr(t.voronoi().vertices());
    same(
        "conservative-crust",
        &g::conservative_crust(&t),
        o::conservative_crust(&a, &vor),
    )?;
    if points.len() <= 24 {
        // The crust oracle is O(m³) on m ≈ 3n points.
        // Every finite set has a crust (issue 19 item 2: a far circumcentre used to be
        // refused); the crust triangulates the samples and the finite Voronoi vertices.
        let c = g::crust(&t).map_err(|e| format!("crust failed: {e}"))?;
        let finite: Vec<[f64; 2]> = vor
            .iter()
            .copied()
            .filter(|v| v.iter().all(|c| c.is_finite()))
            .collect();
        let (cs, cw) = o::crust_bounds(&a, &finite);
        let ce = c.edges();
        if !cs.iter().all(|e| ce.binary_search(e).is_ok())
            || !ce.iter().all(|e| cw.binary_search(e).is_ok())
        {
            return Err(format!(
                "crust outside its bounds: {ce:?} strong {cs:?} weak {cw:?} of {a:?}"
            ));
        }
    }
    // The fused path (one scan, Kruskal on the RNG, NNG from the tree)
    // against the same oracles.
    let prox = g::proximity_graphs(&t);
    same("proximity.gabriel", &prox.gabriel, o::gabriel(&a))?;
    same("proximity.rng", &prox.rng, o::rng(&a))?;
    same("proximity.nng", &prox.nng, o::nng(&a))?;
    same("proximity.emst", &prox.emst, emst.edges().to_vec())?;
    if !o::is_spanning_tree(&a, prox.emst.edges())
        || o::squared_lengths(&a, prox.emst.edges()) != o::mst_squared_lengths(&a)
    {
        return Err(format!(
            "proximity.emst is not a minimum spanning tree: {:?} of {a:?}",
            prox.emst.edges()
        ));
    }
    let cert = g::hierarchy(&t).map_err(|e| e.to_string())?;
    if !cert.is_valid() {
        return Err(format!("hierarchy broken: {cert:?} of {a:?}"));
    }
    Ok(())
}

fn pts(v: Vec<(f64, f64)>) -> Vec<Point> {
    v.into_iter().map(|(x, y)| Point::new(x, y)).collect()
}

/// Scale by an exact power of two (tiny and huge coordinates).
fn scaled(v: Vec<Point>, s: i32) -> Vec<Point> {
    let f = 2f64.powi(s);
    v.into_iter()
        .map(|p| Point::new(p.x * f, p.y * f))
        .collect()
}

fn random() -> impl Strategy<Value = Vec<Point>> {
    (
        prop::collection::vec((-100.0f64..100.0, -100.0f64..100.0), 0..36),
        -60i32..60,
    )
        .prop_map(|(v, s)| scaled(pts(v), s))
}

fn grid() -> impl Strategy<Value = Vec<Point>> {
    (prop::collection::vec((0i32..6, 0i32..6), 0..36), -20i32..20).prop_map(|(v, s)| {
        scaled(
            pts(v.into_iter().map(|(x, y)| (x as f64, y as f64)).collect()),
            s,
        )
    })
}

/// The 12 integer points on x² + y² = 25, the 4 more on 5²·13 = 325 and
/// on 65², some of them, plus a few grid points.
fn cocircular() -> impl Strategy<Value = Vec<Point>> {
    let mut circle = Vec::new();
    for r2 in [25i64, 325, 4225] {
        let r = (r2 as f64).sqrt() as i64;
        for x in -r..=r {
            let y2 = r2 - x * x;
            let y = (y2 as f64).sqrt() as i64;
            if y * y == y2 {
                circle.push((x as f64, y as f64));
                if y != 0 {
                    circle.push((x as f64, -(y as f64)));
                }
            }
        }
    }
    (
        prop::sample::subsequence(circle.clone(), 0..circle.len().min(30)),
        prop::collection::vec((-3i32..4, -3i32..4), 0..5),
    )
        .prop_map(|(c, extra)| {
            let mut v = c;
            v.extend(extra.into_iter().map(|(x, y)| (x as f64, y as f64)));
            pts(v)
        })
}

fn collinear() -> impl Strategy<Value = Vec<Point>> {
    (
        prop::collection::vec(-50i32..50, 0..30),
        prop::option::of((-50i32..50, -50i32..50)),
    )
        .prop_map(|(ts, extra)| {
            let mut v: Vec<(f64, f64)> = ts
                .into_iter()
                .map(|t| (t as f64 * 0.5, t as f64 * 1.5 + 3.0))
                .collect();
            if let Some((x, y)) = extra {
                v.push((x as f64, y as f64));
            }
            pts(v)
        })
}

fn clustered() -> impl Strategy<Value = Vec<Point>> {
    prop::collection::vec(((0i32..3, 0i32..3), (-1.0f64..1.0, -1.0f64..1.0)), 0..36).prop_map(|v| {
        pts(v
            .into_iter()
            .map(|((cx, cy), (dx, dy))| {
                (cx as f64 * 10.0 + dx * 1e-9, cy as f64 * 10.0 + dy * 1e-9)
            })
            .collect())
    })
}

fn with_duplicates() -> impl Strategy<Value = Vec<Point>> {
    (
        prop::collection::vec((-10.0f64..10.0, -10.0f64..10.0), 1..20),
        prop::collection::vec(0usize..100, 0..20),
    )
        .prop_map(|(v, picks)| {
            let mut out = pts(v);
            let n = out.len();
            for k in picks {
                let p = out[k % n];
                // -0.0 duplicates 0.0 (IEEE equality).
                out.push(Point::new(if p.x == 0.0 { -0.0 } else { p.x }, p.y));
            }
            out
        })
}

/// Sets of 1 to 3 points, with duplicates and ties (SIG and the rest).
fn tiny() -> impl Strategy<Value = Vec<Point>> {
    prop::collection::vec((-2i32..3, -2i32..3), 1..4)
        .prop_map(|v| pts(v.into_iter().map(|(x, y)| (x as f64, y as f64)).collect()))
}

proptest! {
    #[test]
    fn one_to_three_points_match_oracles(p in tiny()) { check_all(&p).map_err(TestCaseError::fail)?; }
    #[test]
    fn random_points_match_oracles(p in random()) { check_all(&p).map_err(TestCaseError::fail)?; }
    #[test]
    fn grid_points_match_oracles(p in grid()) { check_all(&p).map_err(TestCaseError::fail)?; }
    #[test]
    fn cocircular_points_match_oracles(p in cocircular()) { check_all(&p).map_err(TestCaseError::fail)?; }
    #[test]
    fn collinear_points_match_oracles(p in collinear()) { check_all(&p).map_err(TestCaseError::fail)?; }
    #[test]
    fn clustered_points_match_oracles(p in clustered()) { check_all(&p).map_err(TestCaseError::fail)?; }
    #[test]
    fn duplicate_laden_points_match_oracles(p in with_duplicates()) { check_all(&p).map_err(TestCaseError::fail)?; }
}

/// Larger inputs, fixed seeds: n = 150 uniform and n = 150 on a 12×12 grid.
#[test]
fn larger_fixed_inputs_match_oracles() {
    let mut s = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let uniform: Vec<Point> = (0..150).map(|_| Point::new(next(), next())).collect();
    let grid: Vec<Point> = (0..150)
        .map(|_| Point::new((next() * 12.0).floor(), (next() * 12.0).floor()))
        .collect();
    for p in [uniform, grid] {
        let t = triangulate(&p, Algorithm::DivideAndConquer).unwrap();
        let a = arr(&p);
        assert_eq!(g::gabriel(&t).edges(), o::gabriel(&a).as_slice());
        assert_eq!(g::rng(&t).edges(), o::rng(&a).as_slice());
        assert_eq!(g::nng(&t).edges(), o::nng(&a).as_slice());
        assert_eq!(g::sig(&t).edges(), o::sig(&a).as_slice());
        assert_eq!(
            g::beta_skeleton(&t, 1.0).unwrap().edges(),
            o::beta_lune(&a, 1.0).as_slice()
        );
        assert_eq!(
            g::beta_circle_skeleton(&t, 1.7).unwrap().edges(),
            o::beta_circle(&a, 1.7).as_slice()
        );
        let e = g::emst(&t);
        assert!(o::is_spanning_tree(&a, e.edges()));
        assert_eq!(
            o::squared_lengths(&a, e.edges()),
            o::mst_squared_lengths(&a)
        );
        assert!(g::hierarchy(&t).unwrap().is_valid());
    }
}
