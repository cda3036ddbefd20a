//! `lune.voronoi`: the Voronoi dual read from the triangulation's quad-edge
//! (`lune_delaunay::Voronoi`), as arrays in the input's units.

use std::collections::HashMap;

use lune_delaunay::{BBox, Point, VertexId, VoronoiEdge, VoronoiVertex};
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;

use crate::{error, pairs, points_array, vector, Triangulation};

/// The Voronoi diagram of a point set (what `lune.voronoi` returns).
///
/// The combinatorics (which vertices bound which cell, in which order) are
/// exact: they are the triangulation's. The vertices (circumcentres), ray
/// directions and clipped polygons are inexact constructions in float64.
///
/// Attributes:
///     vertices: (t, 2) float64, the circumcentre of each triangle, indexed
///         like `triangulation.triangles`.
///     segments: (s, 2) int64, pairs of vertex indices: the Voronoi edges
///         dual to interior Delaunay edges; `segment_sites` (s, 2) the two
///         sites each separates.
///     ray_vertex: (r,) int64, the vertex each unbounded edge starts from
///         (dual to a hull edge), `ray_direction` (r, 2) its outward
///         direction (not normalised), `ray_sites` (r, 2) its two sites.
///     line_point, line_direction, line_sites: the whole bisector lines
///         when there is no triangle (every point on one line), else empty.
///     cell_offsets: (n + 1,) int64 and cell_ring (K,) int64: the cell of
///         input point i is cell_ring[cell_offsets[i]:cell_offsets[i + 1]],
///         counter-clockwise; an entry v >= 0 is a vertex, v < 0 the point at
///         infinity of ray -1 - v (of line -1 - v when there is no vertex).
///         A later copy of a duplicate has an empty cell (its first
///         occurrence holds it), and so has a lone point.
///     triangulation: the `lune.Triangulation` it is the dual of.
#[pyclass(module = "lune", frozen)]
pub struct Voronoi {
    #[pyo3(get)]
    vertices: Py<PyArray2<f64>>,
    #[pyo3(get)]
    segments: Py<PyArray2<i64>>,
    #[pyo3(get)]
    segment_sites: Py<PyArray2<i64>>,
    #[pyo3(get)]
    ray_vertex: Py<PyArray1<i64>>,
    #[pyo3(get)]
    ray_direction: Py<PyArray2<f64>>,
    #[pyo3(get)]
    ray_sites: Py<PyArray2<i64>>,
    #[pyo3(get)]
    line_point: Py<PyArray2<f64>>,
    #[pyo3(get)]
    line_direction: Py<PyArray2<f64>>,
    #[pyo3(get)]
    line_sites: Py<PyArray2<i64>>,
    #[pyo3(get)]
    cell_offsets: Py<PyArray1<i64>>,
    #[pyo3(get)]
    cell_ring: Py<PyArray1<i64>>,
    #[pyo3(get)]
    triangulation: Py<Triangulation>,
}

fn key(a: VertexId, b: VertexId) -> (u32, u32) {
    let (a, b) = (a.index() as u32, b.index() as u32);
    (a.min(b), a.max(b))
}

/// Everything of the diagram, computed without the interpreter.
struct Parts {
    vertices: Vec<Point>,
    segments: Vec<(u32, u32)>,
    segment_sites: Vec<(u32, u32)>,
    ray_vertex: Vec<i64>,
    ray_direction: Vec<Point>,
    ray_sites: Vec<(u32, u32)>,
    line_point: Vec<Point>,
    line_direction: Vec<Point>,
    line_sites: Vec<(u32, u32)>,
    cell_offsets: Vec<i64>,
    cell_ring: Vec<i64>,
}

fn parts(t: &lune_delaunay::Triangulation, n: usize) -> Parts {
    let scale = t.scale();
    let vor = t.voronoi();
    let dir = |[dx, dy]: [f64; 2]| Point::new(scale.to_input(dx), scale.to_input(dy));
    let mut p = Parts {
        vertices: vor
            .vertices()
            .iter()
            .map(|&q| scale.point_to_input(q))
            .collect(),
        segments: Vec::new(),
        segment_sites: Vec::new(),
        ray_vertex: Vec::new(),
        ray_direction: Vec::new(),
        ray_sites: Vec::new(),
        line_point: Vec::new(),
        line_direction: Vec::new(),
        line_sites: Vec::new(),
        cell_offsets: Vec::with_capacity(n + 1),
        cell_ring: Vec::new(),
    };
    let mut unbounded: HashMap<(u32, u32), usize> = HashMap::new();
    for (e, edge) in vor.edges() {
        let sites = key(t.org(e), t.dest(e));
        match edge {
            VoronoiEdge::Segment { left, right } => {
                p.segments.push((left.index() as u32, right.index() as u32));
                p.segment_sites.push(sites);
            }
            VoronoiEdge::Ray { from, direction } => {
                unbounded.insert(sites, p.ray_vertex.len());
                p.ray_vertex.push(from.index() as i64);
                p.ray_direction.push(dir(direction));
                p.ray_sites.push(sites);
            }
            VoronoiEdge::Line { through, direction } => {
                unbounded.insert(sites, p.line_point.len());
                p.line_point.push(scale.point_to_input(through));
                p.line_direction.push(dir(direction));
                p.line_sites.push(sites);
            }
        }
    }
    p.cell_offsets.push(0);
    for i in 0..n {
        let v = VertexId::from_index(i);
        if t.representative(i) == v {
            for c in vor.cell(v).ring {
                match c {
                    VoronoiVertex::Inner(f) => p.cell_ring.push(f.index() as i64),
                    VoronoiVertex::Outer { site, neighbor, .. } => {
                        if let Some(&k) = unbounded.get(&key(site, neighbor)) {
                            p.cell_ring.push(-1 - k as i64);
                        }
                    }
                }
            }
        }
        p.cell_offsets.push(p.cell_ring.len() as i64);
    }
    p
}

#[pymethods]
impl Voronoi {
    /// The cell ring of input point `i` (a view of `cell_ring`; see the
    /// class docs for the encoding).
    fn cell<'py>(&self, py: Python<'py>, i: i64) -> PyResult<Bound<'py, PyAny>> {
        let off = self.cell_offsets.bind(py);
        let n = off.len() as i64 - 1;
        if i < 0 || i >= n {
            return Err(error(format!("cell {i}: out of range ({n} points)")));
        }
        let ro = off.readonly();
        let o = ro.as_array();
        let (a, b) = (o[i as usize], o[i as usize + 1]);
        self.cell_ring
            .bind(py)
            .as_any()
            .get_item(pyo3::types::PySlice::new(py, a as isize, b as isize, 1))
    }

    /// The cell of input point `i` clipped to a box, as a counter-clockwise
    /// (k, 2) float64 polygon (an inexact construction; empty for a later copy
    /// of a duplicate or a cell that misses the box).
    ///
    /// Args:
    ///     i: the input index.
    ///     box: (xmin, ymin, xmax, ymax) in input units; default the
    ///         bounding box of the points enlarged on each side by 10% of
    ///         max(width, height) (the box of `--hull clip`).
    #[pyo3(signature = (i, r#box = None))]
    fn clip<'py>(
        &self,
        py: Python<'py>,
        i: i64,
        r#box: Option<(f64, f64, f64, f64)>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let tri = self.triangulation.get();
        let t = &tri.inner;
        let n = tri.input.len() as i64;
        if i < 0 || i >= n {
            return Err(error(format!("clip {i}: out of range ({n} points)")));
        }
        let scale = t.scale();
        let bbox = match r#box {
            Some((x0, y0, x1, y1)) => {
                if !(x0.is_finite() && y0.is_finite() && x1.is_finite() && y1.is_finite())
                    || x0 > x1
                    || y0 > y1
                {
                    return Err(error(format!(
                        "box ({x0}, {y0}, {x1}, {y1}): need finite xmin <= xmax, ymin <= ymax"
                    )));
                }
                BBox {
                    min: scale.point_to_internal(Point::new(x0, y0)),
                    max: scale.point_to_internal(Point::new(x1, y1)),
                }
            }
            None => match BBox::of_points(t.points()) {
                Some(b) => b.expanded(0.1),
                None => return points_array(py, []),
            },
        };
        let v = VertexId::from_index(i as usize);
        if t.representative(i as usize) != v {
            return points_array(py, []);
        }
        let poly = t.voronoi().clip(v, bbox);
        points_array(py, poly.into_iter().map(|q| scale.point_to_input(q)))
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "lune.Voronoi({} vertices, {} segments, {} rays)",
            self.vertices.bind(py).shape()[0],
            self.segments.bind(py).shape()[0],
            self.ray_vertex.bind(py).shape()[0]
        )
    }
}

/// The Voronoi diagram of `points` (the dual of lune's Delaunay
/// triangulation), computed with the interpreter released.
///
/// Args:
///     points: an (n, 2) array-like (see `lune.triangulate`), or a
///         `lune.Triangulation` to reuse.
///
/// Returns:
///     A `lune.Voronoi`: vertices, segments, rays (and lines when every
///     point is on one line), and each site's cell ring.
///
/// Raises:
///     lune.Error (a ValueError): bad points (the row is named).
#[pyfunction]
pub fn voronoi(py: Python<'_>, points: &Bound<'_, PyAny>) -> PyResult<Voronoi> {
    let tri = Triangulation::of(py, points, "points")?;
    let (t, n) = {
        let g = tri.get();
        (g.inner.clone(), g.input.len())
    };
    let p = py.detach(|| parts(&t, n));
    Ok(Voronoi {
        vertices: points_array(py, p.vertices)?.unbind(),
        segments: pairs(py, p.segments)?.unbind(),
        segment_sites: pairs(py, p.segment_sites)?.unbind(),
        ray_vertex: vector(py, p.ray_vertex)?.unbind(),
        ray_direction: points_array(py, p.ray_direction)?.unbind(),
        ray_sites: pairs(py, p.ray_sites)?.unbind(),
        line_point: points_array(py, p.line_point)?.unbind(),
        line_direction: points_array(py, p.line_direction)?.unbind(),
        line_sites: pairs(py, p.line_sites)?.unbind(),
        cell_offsets: vector(py, p.cell_offsets)?.unbind(),
        cell_ring: vector(py, p.cell_ring)?.unbind(),
        triangulation: tri,
    })
}
