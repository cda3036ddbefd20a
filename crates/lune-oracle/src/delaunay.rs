//! Oracles: the Delaunay triangulation, its hull and its Voronoi vertices,
//! by their definitions, in exact rationals.
//!
//! * [`empty_circle_violations`]: the Delaunay property of a given set of
//!   triangles (no input point strictly inside any circumcircle; every
//!   triangle strictly counter-clockwise). O(T · n).
//! * [`perturbed_delaunay_triangles`]: *the* triangulation that the
//!   symbolically perturbed in-circle test defines, by brute force over every
//!   triple (a non-collinear triple is a triangle iff no other point is
//!   inside its perturbed circle). O(n⁴): small inputs only.
//! * [`perturbed_delaunay_edges`]: its edges, with lune's conventions for
//!   duplicates (first occurrence) and collinear sets (the sorted path).
//! * [`hull_points`]: the points on the boundary of the convex hull
//!   (collinear boundary points included). O(n³).

use crate::predicates::{
    in_circle_perturbed, in_circle_z, orient_z, point_q, points_z, PointQ, PointZ,
};
use core::cmp::Ordering;
use num_bigint::BigInt;
use num_traits::Zero;

/// The sign of an integer as an [`Ordering`] against zero.
fn sign_z(x: &BigInt) -> Ordering {
    x.cmp(&BigInt::zero())
}

/// An undirected edge `(i, j)` with `i < j`, over input indices.
pub type Edge = (usize, usize);

/// The input index of the first occurrence of each point (exact equality;
/// `-0 == 0`), and the indices of the distinct points in input order.
pub fn first_occurrences(points: &[[f64; 2]]) -> (Vec<usize>, Vec<usize>) {
    let mut rep = vec![0; points.len()];
    let mut distinct: Vec<usize> = Vec::new();
    for (i, p) in points.iter().enumerate() {
        match distinct
            .iter()
            .find(|&&j| points[j][0] == p[0] && points[j][1] == p[1])
        {
            Some(&j) => rep[i] = j,
            None => {
                rep[i] = i;
                distinct.push(i);
            }
        }
    }
    (rep, distinct)
}

/// A triangle rotated so that its smallest index comes first (orientation kept).
pub fn normalise_triangle(t: [usize; 3]) -> [usize; 3] {
    let k = (0..3).min_by_key(|&k| t[k]).unwrap_or(0);
    [t[k], t[(k + 1) % 3], t[(k + 2) % 3]]
}

/// Every `(triangle, point)` pair where the triangle is not strictly
/// counter-clockwise (reported with point `usize::MAX`) or the point lies
/// strictly inside its circumcircle. Empty iff the triangles have the Delaunay
/// (empty-circle) property with respect to `points`.
pub fn empty_circle_violations(
    points: &[[f64; 2]],
    triangles: &[[usize; 3]],
) -> Vec<([usize; 3], usize)> {
    let q: Vec<PointZ> = points_z(points);
    let mut out = Vec::new();
    for &t in triangles {
        let [a, b, c] = t;
        if sign_z(&orient_z(&q[a], &q[b], &q[c])) != Ordering::Greater {
            out.push((t, usize::MAX));
            continue;
        }
        for (i, p) in q.iter().enumerate() {
            if sign_z(&in_circle_z(&q[a], &q[b], &q[c], p)) == Ordering::Greater {
                out.push((t, i));
            }
        }
    }
    out
}

/// The perturbed Delaunay triangulation of the distinct points among
/// `points` (duplicates stand for their first occurrence and are ignored),
/// by brute force: every non-collinear triple, oriented counter-clockwise,
/// whose perturbed circle (see `predicates::in_circle_perturbed`) has no
/// other distinct point inside. Triangles normalised
/// ([`normalise_triangle`]) and sorted.
pub fn perturbed_delaunay_triangles(points: &[[f64; 2]]) -> Vec<[usize; 3]> {
    let (_, d) = first_occurrences(points);
    let q: Vec<PointZ> = points_z(points);
    let mut out = Vec::new();
    for x in 0..d.len() {
        for y in x + 1..d.len() {
            for z in y + 1..d.len() {
                let (a, mut b, mut c) = (d[x], d[y], d[z]);
                match sign_z(&orient_z(&q[a], &q[b], &q[c])) {
                    Ordering::Equal => continue,
                    Ordering::Less => core::mem::swap(&mut b, &mut c),
                    Ordering::Greater => {}
                }
                // The exact determinant first; the perturbation only on a tie.
                let empty = d.iter().all(|&p| {
                    if p == a || p == b || p == c {
                        return true;
                    }
                    match sign_z(&in_circle_z(&q[a], &q[b], &q[c], &q[p])) {
                        Ordering::Equal => {
                            in_circle_perturbed(points[a], points[b], points[c], points[p])
                                != Ordering::Greater
                        }
                        s => s != Ordering::Greater,
                    }
                });
                if empty {
                    out.push(normalise_triangle([a, b, c]));
                }
            }
        }
    }
    out.sort_unstable();
    out
}

/// The edges of the perturbed Delaunay triangulation (see
/// [`perturbed_delaunay_triangles`]), `(i < j)` sorted; when no three distinct
/// points are non-collinear, the path through the distinct points in
/// lexicographic order.
pub fn perturbed_delaunay_edges(points: &[[f64; 2]]) -> Vec<Edge> {
    let tris = perturbed_delaunay_triangles(points);
    let mut edges = if tris.is_empty() {
        sorted_path(points)
    } else {
        edges_of_triangles(&tris)
    };
    edges.sort_unstable();
    edges
}

/// The undirected edges of `triangles`, `(i < j)`, sorted, no repeats.
pub fn edges_of_triangles(triangles: &[[usize; 3]]) -> Vec<Edge> {
    let mut e: Vec<Edge> = triangles
        .iter()
        .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
        .map(|(a, b)| (a.min(b), a.max(b)))
        .collect();
    e.sort_unstable();
    e.dedup();
    e
}

/// The path through the distinct points in lexicographic order (exact), as
/// edges `(i < j)`, sorted.
pub fn sorted_path(points: &[[f64; 2]]) -> Vec<Edge> {
    let (_, mut d) = first_occurrences(points);
    let q: Vec<PointQ> = points.iter().map(|&p| point_q(p)).collect();
    d.sort_by(|&i, &j| (&q[i].0, &q[i].1).cmp(&(&q[j].0, &q[j].1)));
    let mut e: Vec<Edge> = d
        .windows(2)
        .map(|w| (w[0].min(w[1]), w[0].max(w[1])))
        .collect();
    e.sort_unstable();
    e
}

/// The distinct points that lie on the boundary of the convex hull
/// (vertices and points in the relative interior of hull edges), sorted.
/// A point `p` is on the boundary iff some other point `q` has every point on
/// or left of the line `p → q`. With one distinct point, that point.
pub fn hull_points(points: &[[f64; 2]]) -> Vec<usize> {
    let (_, d) = first_occurrences(points);
    let q: Vec<PointZ> = points_z(points);
    if d.len() <= 1 {
        return d;
    }
    let mut out: Vec<usize> = d
        .iter()
        .copied()
        .filter(|&p| {
            d.iter().any(|&r| {
                r != p
                    && d.iter()
                        .all(|&s| sign_z(&orient_z(&q[p], &q[r], &q[s])) != Ordering::Less)
            })
        })
        .collect();
    out.sort_unstable();
    out
}

/// Sign of `|x − c|² − |x − s|²` for rational `x` and input points: `Less`
/// when `x` is strictly closer to `c` than to `s`.
pub fn compare_distance_q(x: &PointQ, c: [f64; 2], s: [f64; 2]) -> Ordering {
    let (c, s) = (point_q(c), point_q(s));
    crate::predicates::dist2_q(x, &c).cmp(&crate::predicates::dist2_q(x, &s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_has_two_triangles_and_one_diagonal() {
        let pts = [[0., 0.], [1., 0.], [1., 1.], [0., 1.]];
        let t = perturbed_delaunay_triangles(&pts);
        assert_eq!(t.len(), 2);
        assert!(empty_circle_violations(&pts, &t).is_empty());
        assert_eq!(perturbed_delaunay_edges(&pts).len(), 5);
        assert_eq!(hull_points(&pts), vec![0, 1, 2, 3]);
    }

    #[test]
    fn collinear_is_the_sorted_path() {
        let pts = [[2., 2.], [0., 0.], [1., 1.], [1., 1.], [3., 3.]];
        assert!(perturbed_delaunay_triangles(&pts).is_empty());
        assert_eq!(perturbed_delaunay_edges(&pts), vec![(0, 2), (0, 4), (1, 2)]);
    }

    #[test]
    fn interior_point_is_not_on_the_hull() {
        let pts = [[0., 0.], [4., 0.], [0., 4.], [1., 1.], [2., 0.]];
        assert_eq!(hull_points(&pts), vec![0, 1, 2, 4]);
    }

    #[test]
    fn violation_is_reported() {
        // (0,0),(4,0),(0,4) has (1,1) strictly inside its circumcircle.
        let pts = [[0., 0.], [4., 0.], [0., 4.], [1., 1.]];
        assert_eq!(
            empty_circle_violations(&pts, &[[0, 1, 2]]),
            vec![([0, 1, 2], 3)]
        );
        assert_eq!(
            empty_circle_violations(&pts, &[[0, 2, 1]]),
            vec![([0, 2, 1], usize::MAX)]
        );
    }
}
