//! Inputs from the `triangulate` fuzz target (`fuzz/`), as named tests.
//!
//! Paste the `Debug` of a failing `TriangulateCase` (printed by the target
//! and by `cargo fuzz fmt triangulate <artifact>`) below; it calls
//! [`check_triangulation`], the target's property in short: `check()`
//! passes, no point is strictly inside a circumcircle (exact rationals), the
//! triangles are the brute-force perturbed Delaunay triangles (small inputs),
//! and Bowyer–Watson, when available, is identical. The first test is a seed
//! of the fuzz corpus, kept as an example.

mod common;

use common::*;
use lune_delaunay::{triangulate, Algorithm, Point, TriangulationError};
use lune_oracle::delaunay as oracle;

/// The `triangulate` fuzz target's property on one point set (see the module docs).
fn check_triangulation(a: &[[f64; 2]]) {
    let pts: Vec<Point> = a.iter().map(|&p| Point::from(p)).collect();
    let t = match triangulate(&pts, Algorithm::DivideAndConquer) {
        Ok(t) => t,
        Err(e @ TriangulationError::NonFinite { .. }) => {
            eprintln!("rejected: {e}");
            return;
        }
        Err(e) => panic!("divide and conquer failed: {e}"),
    };
    t.check().expect("check()");
    let tris = triangles(&t);
    assert_eq!(
        oracle::empty_circle_violations(a, &tris),
        vec![],
        "empty circles"
    );
    if oracle::first_occurrences(a).1.len() <= 14 {
        assert_eq!(
            tris,
            oracle::perturbed_delaunay_triangles(a),
            "perturbed Delaunay triangles"
        );
    }
    match triangulate(&pts, Algorithm::BowyerWatson) {
        Ok(bw) => {
            bw.check().expect("Bowyer-Watson check()");
            assert_eq!(bw.edges(), t.edges(), "Bowyer-Watson edges");
            assert_eq!(triangles(&bw), tris, "Bowyer-Watson triangles");
        }
        Err(TriangulationError::Unsupported(_)) => {}
        Err(e) => panic!("Bowyer-Watson failed: {e}"),
    }
}

/// Seed `corpus/triangulate/mode-2`: lattice-circle points far out, kicked by one ulp.
#[test]
fn seed_lattice_circle_far_out_kicked() {
    check_triangulation(&[
        [36556.441467285156, -0.0015258789062500002],
        [36556.436279296875, -0.003662109375],
        [36556.43438720703, 0.00201416015625],
        [36556.44122314454, 0.00201416015625],
        [36556.44146728515, 0.00152587890625],
        [36556.4341430664, -0.00152587890625],
        [36556.434387207024, -0.00201416015625],
        [36556.43780517578, -0.00396728515625],
        [36556.4409790039, -0.0023803710937499996],
        [36556.440979003906, 0.0023803710937499996],
        [36556.434143066406, -0.00152587890625],
        [36556.44018554687, -0.003173828125],
        [36556.439819335945, -0.00341796875],
        [36556.43780517579, 1.3552527156068805e-20],
        [36556.43780517578, 0.0],
        [36556.43463134766, -0.00238037109375],
        [36556.43878173828, 0.00384521484375],
        [36556.43682861328, 0.00384521484375],
        [36556.435424804695, 0.003173828125],
        [36556.43682861328, -0.00384521484375],
    ]);
}
