//! Scoring a reconstruction against the ground truth.
//!
//! - **Edge scores** (when the output is on the input points): exact match of
//!   the edge sets, true/false positives, precision, recall, F1. Exact
//!   (set comparison of index pairs).
//! - **Shape of the graph**: connected components (over the points that have
//!   at least one edge), isolated points, the largest degree and whether every
//!   degree is at most 2. Exact (combinatorial).
//! - **Distances** (for noisy input, where the output points are new):
//!   Hausdorff, mean and RMS distance between the output polyline `A` and the
//!   true polyline `B`, divided by the diagonal of `B`'s bounding box.
//!   These are `f64` *constructions*, computed as follows, and are not exact:
//!   every segment of `A` is cut into pieces of length at most `h = diag /
//!   2000`, and into at most [`MAX_PIECES`] pieces, so that the work is
//!   bounded by the number of segments whatever their lengths (a segment
//!   longer than `MAX_PIECES · h`, which is more than 30 diagonals, is cut
//!   into pieces of `l / MAX_PIECES`) (both endpoints and each cut point are sample points, each
//!   weighted by the length it stands for), and for each sample point the
//!   exact-in-`f64` point-to-segment distance to the nearest segment of `B`
//!   is taken (a bucket grid finds it; the search is complete, not
//!   approximate); likewise from `B` to `A`. The directed Hausdorff distance
//!   `A -> B` is the largest sampled distance, so it underestimates the true
//!   one by at most `h / 2` per direction. `hausdorff` is the larger of the
//!   two directions; `mean` and `rms` are length-weighted over both
//!   directions together: `(∫_A d_B + ∫_B d_A) / (|A| + |B|)`, and the same
//!   with squares under a root.

use crate::sample::{bbox, unvisited_bound, Edge};
use lune_predicates::Point;

/// The most pieces one segment is cut into for the distances (`2^16`).
pub const MAX_PIECES: usize = 1 << 16;

/// Edge-set comparison.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeScore {
    /// The two edge sets are equal.
    pub exact: bool,
    /// Output edges that are true edges.
    pub true_positives: usize,
    /// Output edges that are not true edges.
    pub false_positives: usize,
    /// True edges missing from the output.
    pub false_negatives: usize,
    /// `tp / (tp + fp)`; for an empty output, 1 if the truth is empty too and 0 otherwise.
    pub precision: f64,
    /// `tp / (tp + fn)`, 1 for an empty truth.
    pub recall: f64,
    /// Harmonic mean of precision and recall (0 when both are 0).
    pub f1: f64,
}

/// Distances between two polylines, divided by the truth's bbox diagonal
/// (see the module docs for how they are computed).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Distances {
    /// Symmetric Hausdorff distance (sampled, see module docs).
    pub hausdorff: f64,
    /// Directed: largest distance from the output to the truth.
    pub output_to_truth: f64,
    /// Directed: largest distance from the truth to the output.
    pub truth_to_output: f64,
    /// Length-weighted mean distance, both directions.
    pub mean: f64,
    /// Length-weighted root-mean-square distance, both directions.
    pub rms: f64,
}

/// Connected components, isolated points and degrees of a graph.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GraphShape {
    /// Components of the graph restricted to points with at least one edge.
    pub components: usize,
    /// Points with no edge.
    pub isolated: usize,
    /// Largest degree (0 for no edges).
    pub max_degree: usize,
    /// Every degree is at most 2 (a set of paths and cycles).
    pub degree_at_most_2: bool,
}

/// Everything [`evaluate`] measures.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation {
    /// Edge scores, when output and truth are on the same point set
    /// (same length and equal coordinates); `None` otherwise.
    pub edges: Option<EdgeScore>,
    /// Shape of the output graph.
    pub output: GraphShape,
    /// Shape of the truth graph.
    pub truth: GraphShape,
    /// Polyline distances (`None` if either graph has no edge).
    pub distances: Option<Distances>,
}

/// The edges of a [`Graph`](lune_graphs::Graph) as this module's `usize` pairs.
pub fn pairs(g: &lune_graphs::Graph) -> Vec<Edge> {
    g.edges()
        .iter()
        .map(|&(i, j)| (i as usize, j as usize))
        .collect()
}

/// Normalises edges to sorted `(i < j)` pairs without repeats or loops
/// (loops dropped, then [`Graph::new`](lune_graphs::Graph::new)'s normalisation).
pub fn normalize(edges: &[Edge]) -> Vec<Edge> {
    let n = edges.iter().map(|&(a, b)| a.max(b) + 1).max().unwrap_or(0);
    pairs(&graph(n, edges))
}

/// The graph on `n` points of `edges` (loops dropped).
///
/// # Panics
/// For an index `>= n` (a caller bug: files are validated first).
fn graph(n: usize, edges: &[Edge]) -> lune_graphs::Graph {
    lune_graphs::Graph::new(
        n,
        edges
            .iter()
            .filter(|(a, b)| a != b)
            .map(|&(a, b)| (a as u32, b as u32)),
    )
    .unwrap_or_else(|e| panic!("metrics: {e}"))
}

/// Compares two edge sets (normalised first).
pub fn edge_score(output: &[Edge], truth: &[Edge]) -> EdgeScore {
    let (o, t) = (normalize(output), normalize(truth));
    let tp = o.iter().filter(|e| t.binary_search(e).is_ok()).count();
    let fp = o.len() - tp;
    let fneg = t.len() - tp;
    // An empty output is vacuously precise only against an empty truth: missing every true
    // edge is no success (`lune eval` once printed precision 1 for a failed reconstruction).
    let precision = if o.is_empty() {
        if t.is_empty() {
            1.0
        } else {
            0.0
        }
    } else {
        tp as f64 / o.len() as f64
    };
    let recall = if t.is_empty() {
        1.0
    } else {
        tp as f64 / t.len() as f64
    };
    let f1 = if precision + recall > 0.0 {
        2.0 * precision * recall / (precision + recall)
    } else {
        0.0
    };
    EdgeScore {
        exact: o == t,
        true_positives: tp,
        false_positives: fp,
        false_negatives: fneg,
        precision,
        recall,
        f1,
    }
}

/// Components, isolated points and degrees of the graph on `n` points.
pub fn graph_shape(n: usize, edges: &[Edge]) -> GraphShape {
    let g = graph(n, edges);
    let s = g.stats();
    GraphShape {
        components: s.components_with_edges(),
        isolated: s.isolated,
        max_degree: s.max_degree,
        degree_at_most_2: s.max_degree <= 2,
    }
}

/// Scores an output graph against the truth.
///
/// # Panics
/// Never for edge indices in range; an index out of range is a caller bug
/// and panics with the index (the CLI validates files first).
pub fn evaluate(
    out_points: &[Point],
    out_edges: &[Edge],
    truth_points: &[Point],
    truth_edges: &[Edge],
) -> Evaluation {
    let same = out_points.len() == truth_points.len()
        && out_points.iter().zip(truth_points).all(|(a, b)| a == b);
    Evaluation {
        edges: same.then(|| edge_score(out_edges, truth_edges)),
        output: graph_shape(out_points.len(), out_edges),
        truth: graph_shape(truth_points.len(), truth_edges),
        distances: distances(out_points, out_edges, truth_points, truth_edges),
    }
}

/// The polyline distances of the module docs (`None` if either side has no
/// edge, or the truth's bbox diagonal is 0).
pub fn distances(
    a_pts: &[Point],
    a_edges: &[Edge],
    b_pts: &[Point],
    b_edges: &[Edge],
) -> Option<Distances> {
    let a: Vec<(Point, Point)> = normalize(a_edges)
        .iter()
        .map(|&(i, j)| (a_pts[i], a_pts[j]))
        .collect();
    let b: Vec<(Point, Point)> = normalize(b_edges)
        .iter()
        .map(|&(i, j)| (b_pts[i], b_pts[j]))
        .collect();
    if a.is_empty() || b.is_empty() {
        return None;
    }
    let (lo, hi) = bbox(b.iter().flat_map(|s| [s.0, s.1]));
    let diag = (hi.x - lo.x).hypot(hi.y - lo.y);
    if diag.is_nan() || diag <= 0.0 {
        return None;
    }
    let h = diag / 2000.0;
    let ga = SegGrid::new(&a);
    let gb = SegGrid::new(&b);
    let ab = directed(&a, &gb, &b, h);
    let ba = directed(&b, &ga, &a, h);
    let len = ab.len + ba.len;
    Some(Distances {
        hausdorff: ab.max.max(ba.max) / diag,
        output_to_truth: ab.max / diag,
        truth_to_output: ba.max / diag,
        mean: if len > 0.0 {
            (ab.sum + ba.sum) / len / diag
        } else {
            0.0
        },
        rms: if len > 0.0 {
            ((ab.sum2 + ba.sum2) / len).sqrt() / diag
        } else {
            0.0
        },
    })
}

struct Directed {
    max: f64,
    sum: f64,
    sum2: f64,
    len: f64,
}

fn directed(from: &[(Point, Point)], grid: &SegGrid, to: &[(Point, Point)], h: f64) -> Directed {
    let mut d = Directed {
        max: 0.0,
        sum: 0.0,
        sum2: 0.0,
        len: 0.0,
    };
    for &(p, q) in from {
        let l = (q.x - p.x).hypot(q.y - p.y);
        // `l / h` may be huge (or infinite): the cap bounds the loop.
        let k = if l / h < MAX_PIECES as f64 {
            ((l / h).ceil() as usize).max(1)
        } else {
            MAX_PIECES
        };
        let w = l / k as f64;
        for i in 0..=k {
            let f = i as f64 / k as f64;
            let x = Point::new(p.x + f * (q.x - p.x), p.y + f * (q.y - p.y));
            let dist = grid.nearest(to, x);
            let wi = if i == 0 || i == k { w / 2.0 } else { w };
            d.max = d.max.max(dist);
            d.sum += wi * dist;
            d.sum2 += wi * dist * dist;
        }
        d.len += l;
    }
    d
}

/// Distance from `x` to the segment `pq` (an `f64` construction).
pub fn point_segment_distance(x: Point, p: Point, q: Point) -> f64 {
    let (dx, dy) = (q.x - p.x, q.y - p.y);
    let l2 = dx * dx + dy * dy;
    let t = if l2.is_finite() && l2 >= f64::MIN_POSITIVE {
        (((x.x - p.x) * dx + (x.y - p.y) * dy) / l2).clamp(0.0, 1.0)
    } else {
        // |pq|² overflows or underflows: the same parameter from the
        // direction divided by its largest component.
        let s = dx.abs().max(dy.abs());
        if s > 0.0 && s.is_finite() {
            let (ux, uy) = (dx / s, dy / s);
            let along = (x.x - p.x) / s * ux + (x.y - p.y) / s * uy;
            (along / (ux * ux + uy * uy)).clamp(0.0, 1.0)
        } else {
            0.0
        }
    };
    let (cx, cy) = (p.x + t * dx, p.y + t * dy);
    (x.x - cx).hypot(x.y - cy)
}

/// Segments bucketed by the grid cells their bounding boxes meet.
struct SegGrid {
    lo: Point,
    cell: f64,
    w: usize,
    h: usize,
    cells: Vec<Vec<u32>>,
}

impl SegGrid {
    fn new(segs: &[(Point, Point)]) -> SegGrid {
        let (lo, hi) = bbox(segs.iter().flat_map(|s| [s.0, s.1]));
        let n = segs.len().max(1) as f64;
        let (wd, ht) = (hi.x - lo.x, hi.y - lo.y);
        let side = 2.0 * n.sqrt();
        let mean = segs
            .iter()
            .map(|s| (s.1.x - s.0.x).hypot(s.1.y - s.0.y))
            .sum::<f64>()
            / n;
        let mut cell = mean.max(wd.max(ht) / side);
        if !(cell.is_finite() && cell > 0.0) {
            cell = 1.0;
        }
        let w = ((wd / cell) as usize)
            .saturating_add(1)
            .min(side as usize + 1);
        let h = ((ht / cell) as usize)
            .saturating_add(1)
            .min(side as usize + 1);
        let cell = cell.max(wd / w as f64).max(ht / h as f64);
        let mut g = SegGrid {
            lo,
            cell,
            w,
            h,
            cells: vec![Vec::new(); w * h],
        };
        for (k, s) in segs.iter().enumerate() {
            let a = g.coords(Point::new(s.0.x.min(s.1.x), s.0.y.min(s.1.y)));
            let b = g.coords(Point::new(s.0.x.max(s.1.x), s.0.y.max(s.1.y)));
            for y in a.1..=b.1 {
                for x in a.0..=b.0 {
                    g.cells[y * w + x].push(k as u32);
                }
            }
        }
        g
    }

    fn coords(&self, p: Point) -> (usize, usize) {
        let cx = (((p.x - self.lo.x) / self.cell).max(0.0) as usize).min(self.w - 1);
        let cy = (((p.y - self.lo.y) / self.cell).max(0.0) as usize).min(self.h - 1);
        (cx, cy)
    }

    fn nearest(&self, segs: &[(Point, Point)], p: Point) -> f64 {
        let (cx, cy) = self.coords(p);
        let mut best = f64::INFINITY;
        for r in 0..=self.w.max(self.h) {
            let x0 = cx.saturating_sub(r);
            let x1 = (cx + r).min(self.w - 1);
            let y0 = cy.saturating_sub(r);
            let y1 = (cy + r).min(self.h - 1);
            for y in y0..=y1 {
                let full_row = y + r == cy || y == cy + r;
                for x in (x0..=x1).filter(|&x| full_row || x + r == cx || x == cx + r) {
                    for &k in &self.cells[y * self.w + x] {
                        let (a, b) = segs[k as usize];
                        best = best.min(point_segment_distance(p, a, b));
                    }
                }
            }
            let bound = unvisited_bound(p, self.lo, self.cell, (self.w, self.h), (x0, x1, y0, y1));
            if best <= bound || bound == f64::INFINITY {
                break;
            }
        }
        best
    }
}

/// The true curve of a [`Sample`](crate::Sample) as points and edges
/// (each component's dense polyline, closed ones wrapped), for [`distances`].
pub fn curve_polyline(curve: &[(Vec<Point>, bool)]) -> (Vec<Point>, Vec<Edge>) {
    let mut pts = Vec::new();
    let mut edges = Vec::new();
    for (c, closed) in curve {
        let b = pts.len();
        pts.extend_from_slice(c);
        let e = pts.len();
        for i in b..e.saturating_sub(1) {
            edges.push((i, i + 1));
        }
        if *closed && e - b >= 3 {
            edges.push((b, e - 1));
        }
    }
    (pts, edges)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Vec<Point> {
        vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(0.0, 1.0),
        ]
    }

    #[test]
    fn exact_match_of_a_square() {
        let t = vec![(0, 1), (1, 2), (2, 3), (0, 3)];
        let o = vec![(3, 2), (1, 0), (2, 1), (3, 0), (0, 1)];
        let s = edge_score(&o, &t);
        assert!(s.exact);
        assert_eq!((s.precision, s.recall, s.f1), (1.0, 1.0, 1.0));
        let e = evaluate(&square(), &o, &square(), &t);
        assert_eq!(e.distances.unwrap().hausdorff, 0.0);
        assert_eq!(
            e.output,
            GraphShape {
                components: 1,
                isolated: 0,
                max_degree: 2,
                degree_at_most_2: true
            }
        );
    }

    #[test]
    fn one_chord_and_one_missing_edge() {
        let t = vec![(0, 1), (1, 2), (2, 3), (0, 3)];
        let o = vec![(0, 1), (1, 2), (2, 3), (0, 2)];
        let s = edge_score(&o, &t);
        assert!(!s.exact);
        assert_eq!(
            (s.true_positives, s.false_positives, s.false_negatives),
            (3, 1, 1)
        );
        assert_eq!(s.precision, 0.75);
        assert_eq!(s.recall, 0.75);
        assert_eq!(s.f1, 0.75);
        let g = graph_shape(4, &o);
        assert_eq!(g.max_degree, 3);
        assert!(!g.degree_at_most_2);
        // The diagonal's midpoint is 1/2 from the truth. On the missing edge
        // x = 0, the point (0, y) is min(y / sqrt 2, 1 - y) from the output,
        // largest (sqrt 2 - 1) at y = 2 - sqrt 2 (sampled: within h = diag/2000).
        let d = distances(&square(), &o, &square(), &t).unwrap();
        let diag = 2f64.sqrt();
        assert!((d.output_to_truth - 0.5 / diag).abs() < 1e-9);
        assert!((d.truth_to_output - (diag - 1.0) / diag).abs() < 1.0 / 2000.0);
        assert!(d.truth_to_output <= (diag - 1.0) / diag);
        assert_eq!(d.hausdorff, d.output_to_truth);
    }

    #[test]
    fn empty_output_and_components() {
        let t = vec![(0, 1), (1, 2), (2, 3), (0, 3)];
        let s = edge_score(&[], &t);
        assert_eq!((s.precision, s.recall, s.f1), (0.0, 0.0, 0.0));
        let s = edge_score(&[], &[]);
        assert_eq!(
            (s.precision, s.recall, s.f1, s.exact),
            (1.0, 1.0, 1.0, true)
        );
        assert!(distances(&square(), &[], &square(), &t).is_none());
        let g = graph_shape(6, &[(0, 1), (2, 3)]);
        assert_eq!((g.components, g.isolated), (2, 2));
    }

    #[test]
    fn parallel_offset_line_distances() {
        // Output: y = 0.1 over [0, 1]; truth: y = 0 over [0, 1].
        let a = vec![Point::new(0.0, 0.1), Point::new(1.0, 0.1)];
        let b = vec![Point::new(0.0, 0.0), Point::new(1.0, 0.0)];
        let d = distances(&a, &[(0, 1)], &b, &[(0, 1)]).unwrap();
        assert!((d.hausdorff - 0.1).abs() < 1e-12);
        assert!((d.mean - 0.1).abs() < 1e-12);
        assert!((d.rms - 0.1).abs() < 1e-12);
    }

    #[test]
    fn grid_nearest_agrees_with_a_scan() {
        let segs: Vec<(Point, Point)> = (0..200)
            .map(|k| {
                let t = k as f64 * 0.37;
                let p = Point::new(t.sin() * 3.0 + t * 0.1, (1.3 * t).cos() * 2.0);
                (
                    p,
                    Point::new(p.x + (t * 7.0).sin() * 0.4, p.y + (t * 5.0).cos() * 0.3),
                )
            })
            .collect();
        let g = SegGrid::new(&segs);
        for k in 0..300 {
            let t = k as f64 * 0.91;
            let x = Point::new((t * 1.7).sin() * 6.0, (t * 0.3).cos() * 5.0);
            let scan = segs
                .iter()
                .map(|s| point_segment_distance(x, s.0, s.1))
                .fold(f64::INFINITY, f64::min);
            assert_eq!(g.nearest(&segs, x), scan);
        }
    }

    #[test]
    fn a_far_output_edge_is_scored_in_bounded_time() {
        // issue 19, item 3: an output edge 1e300 long beside a unit truth
        // was cut into 1e303 pieces; now into at most MAX_PIECES.
        let truth = [Point::new(0.0, 0.0), Point::new(1.0, 0.0)];
        let out = [Point::new(0.0, 0.0), Point::new(1e300, 0.0)];
        let d = distances(&out, &[(0, 1)], &truth, &[(0, 1)]).expect("both have edges");
        assert!(d.hausdorff > 1e299 && d.hausdorff.is_finite(), "{d:?}");
        assert!(d.truth_to_output < 1e-12, "{d:?}"); // the truth lies on the output
        let inf = [Point::new(0.0, 0.0), Point::new(f64::MAX, f64::MAX)];
        let d = distances(&inf, &[(0, 1)], &truth, &[(0, 1)]).expect("both have edges");
        assert!(d.hausdorff > 1e300, "{d:?}");
    }
}
