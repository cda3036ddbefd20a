//! Hand-made cases, one per tie convention, and the degenerate catalogue.

use lune_delaunay::{triangulate, Algorithm, Point, Triangulation};
use lune_graphs::{self as g, Graph};
use lune_methods::{Family, Spec};

fn tri(p: &[(f64, f64)]) -> Triangulation {
    let pts: Vec<Point> = p.iter().map(|&(x, y)| Point::new(x, y)).collect();
    triangulate(&pts, Algorithm::DivideAndConquer).expect("valid input")
}

const SQUARE: [(f64, f64); 4] = [(0., 0.), (1., 0.), (1., 1.), (0., 1.)];

#[test]
fn square_closed_gabriel_has_no_diagonal_open_gabriel_has_both() {
    let t = tri(&SQUARE);
    let sides = [(0, 1), (0, 3), (1, 2), (2, 3)];
    assert_eq!(g::gabriel(&t).edges(), &sides);
    assert_eq!(
        g::beta_skeleton(&t, 1.0).unwrap().edges(),
        &[(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
    );
    assert_eq!(g::beta_circle_skeleton(&t, 1.0).unwrap().len(), 6);
    // The open-disk Gabriel graph is not planar here, and not in the DT.
    assert!(!g::beta_skeleton(&t, 1.0)
        .unwrap()
        .is_subgraph_of(&g::delaunay(&t)));
}

#[test]
fn square_nng_keeps_all_ties_and_emst_three() {
    let t = tri(&SQUARE);
    assert_eq!(g::nng(&t).len(), 4);
    assert_eq!(g::emst(&t).len(), 3);
    let cert = g::hierarchy(&t).unwrap();
    let nng_emst = &cert.inclusions[0];
    assert!(!nng_emst.holds() && !nng_emst.theorem && nng_emst.explained_by_ties);
    assert!(cert.is_valid());
}

#[test]
fn square_rng_and_urquhart_keep_the_sides() {
    let t = tri(&SQUARE);
    assert_eq!(g::rng(&t).len(), 4);
    // The diagonal is strictly longest in both triangles.
    assert_eq!(g::urquhart(&t).len(), 4);
}

#[test]
fn point_on_the_lune_boundary_is_no_rng_witness() {
    // |p r| = |p q| = 2 exactly: r is on the boundary circle of p's disk.
    let t = tri(&[(0., 0.), (2., 0.), (0., 2.)]);
    assert!(g::rng(&t).contains(0, 1));
    assert!(g::rng(&t).contains(0, 2));
    assert!(!g::rng(&t).contains(1, 2));
    // Strictly inside the lune: (1, 1).
    let t = tri(&[(0., 0.), (2., 0.), (1., 1.)]);
    assert!(!g::rng(&t).contains(0, 1));
}

#[test]
fn rng_witness_near_the_lune_tip_beyond_the_apex_circle_is_found() {
    // ab = (0,0)-(1,0). The left apex c sees ab at 60.48°, just over the
    // 60° certificate, and is not in the lune (|cb|² ≈ 1.235). The witness w
    // is in the lune, 0.004 below its tip (0.5, 0.866), outside the circumcircle
    // of abc (top at y ≈ 0.8577). The search disk through a and b centred
    // 0.2887 above the midpoint reaches y = 0.86606 and admits w; a centre
    // 0.285 above (top 0.8605) would miss it. d certifies the right side.
    let t = tri(&[
        (0., 0.),
        (1., 0.),
        (-0.0746, 0.2831),
        (0.5, 0.862),
        (0.5, -2.),
    ]);
    assert!(g::gabriel(&t).contains(0, 1));
    assert!(g::urquhart(&t).contains(0, 1), "no apex is a witness");
    assert!(!g::rng(&t).contains(0, 1));
    assert!(!g::proximity_graphs(&t).rng.contains(0, 1));
    assert!(!g::beta_skeleton(&t, 2.0).unwrap().contains(0, 1));
}

#[test]
fn point_on_the_diametral_circle_kills_gabriel_not_open_gabriel() {
    let t = tri(&[(0., 0.), (2., 0.), (1., 1.)]);
    assert!(!g::gabriel(&t).contains(0, 1));
    assert!(g::beta_skeleton(&t, 1.0).unwrap().contains(0, 1));
}

#[test]
fn rhombus_of_two_isosceles_triangles_urquhart_tie() {
    // (0,0),(4,0),(2,3),(2,-3): |(0,0)-(4,0)| = 4, sides sqrt(13) ≈ 3.6:
    // the short diagonal (0,0)-(4,0) is strictly longest in both triangles.
    let t = tri(&[(0., 0.), (4., 0.), (2., 3.), (2., -3.)]);
    assert!(!g::urquhart(&t).contains(0, 1));
    // Isosceles with two equal longest sides: (0,0),(2,0),(1,2): |01| = 2,
    // |02| = |12| = sqrt 5: the two tied longest edges both stay.
    let t = tri(&[(0., 0.), (2., 0.), (1., 2.)]);
    assert_eq!(g::urquhart(&t).len(), 3);
    // and the RNG keeps them too: no point strictly in their lunes.
    assert_eq!(g::rng(&t).len(), 3);
}

#[test]
fn nn_crust_half_neighbour_needs_a_strictly_obtuse_angle() {
    // p = (0,0) with NN n = (1,0). q = (0,3) makes a RIGHT angle q-p-n: not a
    // half neighbour although it is the closer one; r = (-4,-1) makes an
    // obtuse angle: it is p's half neighbour. s = (-5,-1) keeps r's own
    // nearest neighbour away from p, so p-r is not an NNG edge.
    let t = tri(&[(0., 0.), (1., 0.), (0., 3.), (-4., -1.), (-5., -1.)]);
    let c = g::nn_crust(&t);
    assert!(!g::nng(&t).contains(0, 3));
    assert!(g::delaunay(&t).contains(0, 3));
    assert!(
        c.contains(0, 3),
        "half neighbour by the strict obtuse rule: {:?}",
        c.edges()
    );
}

#[test]
fn beta_two_is_the_rng_and_beta_grows_monotone() {
    let pts: Vec<(f64, f64)> = (0..60)
        .map(|i| ((i * 37 % 61) as f64, (i * 53 % 59) as f64))
        .collect();
    let t = tri(&pts);
    assert_eq!(g::beta_skeleton(&t, 2.0).unwrap(), g::rng(&t));
    let mut prev = g::beta_skeleton(&t, 1.0).unwrap();
    for beta in [1.1, 1.5, 2.0, 2.5, 4.0, 17.0] {
        let cur = g::beta_skeleton(&t, beta).unwrap();
        assert!(cur.is_subgraph_of(&prev), "beta={beta}");
        assert!(
            g::beta_circle_skeleton(&t, beta)
                .unwrap()
                .is_subgraph_of(&cur),
            "circle ⊆ lune at beta={beta}"
        );
        prev = cur;
    }
}

/// Every graph of lune-graphs without a parameter, from the method table.
fn simple() -> Vec<Spec> {
    lune_methods::methods()
        .iter()
        .filter(|m| m.family == Family::Graph && m.params.is_empty())
        .map(|m| Spec::named(m.name).unwrap())
        .collect()
}

fn build(spec: Spec, t: &lune_delaunay::Triangulation) -> Graph {
    spec.run(t).unwrap().graph
}

#[test]
fn degenerate_catalogue() {
    for (pts, edges) in [
        (vec![], 0),
        (vec![(1., 1.)], 0),
        (vec![(1., 1.), (1., 1.)], 0),
        (vec![(0., 0.), (3., 0.)], 1),
        (vec![(0., 0.), (3., 0.), (1., 0.)], 2),
        (vec![(0., 0.), (1., 0.), (0., 1.)], 3),
    ] {
        let t = tri(&pts);
        for kind in simple() {
            let gr = build(kind, &t);
            // The SIG is no Delaunay subgraph: (0,0), (3,0), (1,0) has the
            // tie |(0,0)(3,0)| = 1 + 2, a third edge.
            if kind.method().name != "sig" {
                assert!(gr.len() <= edges, "{kind} on {pts:?}");
            }
            assert_eq!(gr.num_points(), pts.len());
        }
        assert!(g::nng(&t).is_subgraph_of(&g::sig(&t)));
        assert_eq!(g::delaunay(&t).len(), edges);
        assert!(g::hierarchy(&t).unwrap().is_valid());
    }
}

#[test]
fn collinear_points_every_graph_is_the_path() {
    let t = tri(&[(0., 0.), (3., 3.), (1., 1.), (2., 2.), (5., 5.)]);
    let path = [(0, 2), (1, 3), (1, 4), (2, 3)];
    for kind in ["delaunay", "gabriel", "rng", "emst", "urquhart"] {
        let spec = Spec::named(kind).unwrap();
        assert_eq!(build(spec, &t).edges(), &path, "{kind}");
    }
    // NNG: 4 is the only point whose NN (1) is at distance 2√2; all others tie or not.
    assert!(g::nng(&t).is_subgraph_of(&g::delaunay(&t)));
}

#[test]
fn duplicates_are_in_no_edge_and_not_counted() {
    let t = tri(&[(0., 0.), (1., 0.), (0., 1.), (-0.0, 0.), (1., 0.)]);
    for kind in simple() {
        let gr = build(kind, &t);
        assert!(gr.edges().iter().all(|&(i, j)| i < 3 && j < 3), "{kind}");
        assert_eq!(gr.num_vertices(), 3);
        assert!(!gr.is_vertex(3) && !gr.is_vertex(4));
    }
}

#[test]
fn same_graphs_from_1e_minus_9_to_1e9() {
    let base: Vec<(f64, f64)> = (0..40)
        .map(|i| (((i * 7919) % 101) as f64, ((i * 104_729) % 97) as f64))
        .collect();
    let reference: Vec<_> = {
        let t = tri(&base);
        simple()
            .into_iter()
            .filter(|k| !k.method().name.contains("crust") || k.method().name == "nn-crust")
            .map(|k| build(k, &t))
            .collect()
    };
    for s in [-30, -10, 10, 30] {
        // Powers of two: exact scaling, so every exact graph is identical.
        let f = 2f64.powi(s);
        let t = tri(&base
            .iter()
            .map(|&(x, y)| (x * f, y * f))
            .collect::<Vec<_>>());
        let got: Vec<_> = simple()
            .into_iter()
            .filter(|k| !k.method().name.contains("crust") || k.method().name == "nn-crust")
            .map(|k| build(k, &t))
            .collect();
        assert_eq!(got, reference, "scale 2^{s}");
    }
}

#[test]
fn proximity_graphs_equal_the_separate_functions() {
    let pts: Vec<(f64, f64)> = (0..300)
        .map(|i| {
            (
                ((i * 7919) % 1009) as f64 * 0.25,
                ((i * 104_729) % 997) as f64 * 0.5,
            )
        })
        .collect();
    let t = tri(&pts);
    let p = g::proximity_graphs(&t);
    assert_eq!(p.gabriel, g::gabriel(&t));
    assert_eq!(p.rng, g::rng(&t));
    assert_eq!(p.nng, g::nng(&t));
    assert_eq!(p.emst, g::emst(&t));
}

#[test]
fn graph_stats_on_a_square() {
    let t = tri(&SQUARE);
    let gab = g::gabriel(&t);
    assert_eq!(gab.total_length(t.points()), 4.0);
    assert_eq!(gab.degree_histogram(), vec![0, 0, 4]);
    assert_eq!(gab.components(), 1);
    assert_eq!(
        g::nng(&tri(&[(0., 0.), (1., 0.), (10., 0.), (11., 0.)])).components(),
        2
    );
}

#[test]
fn sig_touching_disks_on_square_and_grid() {
    // Square: r = 1 everywhere; the diagonals (√2 ≤ 2) are edges too.
    assert_eq!(g::sig(&tri(&SQUARE)).len(), 6);
    // 3×3 unit grid: r = 1 everywhere; |pq| = 2 two steps along a row or a
    // column touches (closed: an edge), √5 and √8 do not.
    let grid: Vec<(f64, f64)> = (0..9).map(|i| ((i % 3) as f64, (i / 3) as f64)).collect();
    let t = tri(&grid);
    let sig = g::sig(&t);
    let d2 = |(i, j): (u32, u32)| {
        let (a, b) = (grid[i as usize], grid[j as usize]);
        (a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)
    };
    assert!(
        sig.edges().iter().all(|&e| d2(e) <= 4.0),
        "{:?}",
        sig.edges()
    );
    // 12 unit sides, 8 diagonals of the unit cells, 6 touching pairs 2 apart.
    assert_eq!(sig.len(), 12 + 8 + 6);
    assert!(g::nng(&t).is_subgraph_of(&sig));
}
