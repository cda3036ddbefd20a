//! Inputs from the `graphs` fuzz target (`fuzz/`), as named tests.
//!
//! Paste the `Debug` of a failing `GraphsCase` (printed by the target and by
//! `cargo fuzz fmt graphs <artifact>`) below; it calls [`check_graphs`], the
//! target's property in short: every graph equals its brute-force definition
//! in exact arithmetic (`lune_oracle::graphs`). The first test is a seed of
//! the fuzz corpus, kept as an example.

use lune_delaunay::{triangulate, Algorithm, Point};
use lune_graphs as g;
use lune_oracle::graphs as o;

/// The `graphs` fuzz target's property on one case (see the module docs).
fn check_graphs(a: &[[f64; 2]], beta_lune: f64, beta_circle: f64) {
    let pts: Vec<Point> = a.iter().map(|&p| Point::from(p)).collect();
    let Ok(t) = triangulate(&pts, Algorithm::DivideAndConquer) else {
        return; // out of the domain
    };
    let de: Vec<(u32, u32)> = t
        .edges()
        .into_iter()
        .map(|(p, q)| (p.index() as u32, q.index() as u32))
        .collect();
    let (strong, weak) = o::delaunay_edge_bounds(a);
    assert!(
        strong.iter().all(|e| de.contains(e)) && de.iter().all(|e| weak.contains(e)),
        "delaunay bounds"
    );
    assert_eq!(g::gabriel(&t).edges(), o::gabriel(a).as_slice(), "gabriel");
    assert_eq!(g::rng(&t).edges(), o::rng(a).as_slice(), "rng");
    assert_eq!(
        g::beta_skeleton(&t, beta_lune).expect("beta").edges(),
        o::beta_lune(a, beta_lune).as_slice(),
        "beta"
    );
    assert_eq!(
        g::beta_circle_skeleton(&t, beta_circle)
            .expect("beta-circle")
            .edges(),
        o::beta_circle(a, beta_circle).as_slice(),
        "beta-circle"
    );
    assert_eq!(g::nng(&t).edges(), o::nng(a).as_slice(), "nng");
    assert_eq!(g::sig(&t).edges(), o::sig(a).as_slice(), "sig");
    let emst = g::emst(&t);
    assert!(o::is_spanning_tree(a, emst.edges()), "emst spans");
    assert_eq!(
        o::squared_lengths(a, emst.edges()),
        o::mst_squared_lengths(a),
        "emst minimum"
    );
    let tris: Vec<[u32; 3]> = t
        .triangles()
        .iter()
        .map(|x| x.map(|v| v.index() as u32))
        .collect();
    assert_eq!(
        g::urquhart(&t).edges(),
        o::urquhart(a, &de, &tris).as_slice(),
        "urquhart"
    );
    assert_eq!(
        g::nn_crust(&t).edges(),
        o::nn_crust(a, &de).as_slice(),
        "nn-crust"
    );
    // The conservative crust over the finite Voronoi vertices (a non-finite one, the
    // circumcentre of a nearly flat triangle, lies in no disk).
    let finite: Vec<[f64; 2]> = t
        .voronoi()
        .vertices()
        .iter()
        .filter(|v| v.is_finite())
        .map(|v| [v.x, v.y])
        .collect();
    assert_eq!(
        g::conservative_crust(&t).edges(),
        o::conservative_crust(a, &finite).as_slice(),
        "conservative-crust"
    );
    assert!(g::hierarchy(&t).expect("hierarchy").is_valid(), "hierarchy");
}

/// Found by the `graphs` fuzz target (docs/robustness.md, finding 1): a nearly flat Delaunay
/// triangle whose computed circumcentre is not finite made the conservative crust drop the
/// edges (0, 1) and (2, 3).
#[test]
fn fuzz_graphs_conservative_crust_nonfinite_voronoi_vertex() {
    check_graphs(
        &[
            [1.0913936421275139e-11, 1.0913936421275139e-11],
            [2.1827872842550278e-11, 2.1827872842550278e-11],
            [4.5474735088646276e-13, 4.5474735088646265e-13],
            [4.547473508864615e-13, 4.547473508864635e-13],
            [4.5474735088645766e-13, 4.5474735088645766e-13],
            [4.5474735088645766e-13, 4.5474735088645766e-13],
            [4.5474735088645766e-13, 4.5474735088645766e-13],
            [4.5474735088645766e-13, 4.5474735088645766e-13],
            [4.5474735088645766e-13, 4.5474735088645766e-13],
            [4.5474735088645766e-13, 4.5474735088645766e-13],
            [4.5474735088645766e-13, 4.5474735088645766e-13],
            [4.5474735088645766e-13, 4.5474735088645766e-13],
        ],
        1.000000000000012,
        2.0000000000000067,
    );
}

/// Seed `corpus/graphs/mode-3`-style input: a lattice line with one point off it.
#[test]
fn seed_collinear_with_one_off_line_point() {
    check_graphs(
        &[
            [0.0, 1.0],
            [1.0, 3.0],
            [2.0, 5.0],
            [3.0, 7.0],
            [-1.0, -1.0],
            [1.0, 3.0],
            [5.0, 0.0],
        ],
        1.5,
        1.25,
    );
}
