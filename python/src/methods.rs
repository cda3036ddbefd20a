//! `lune.graph`, `lune.reconstruct`, `lune.methods`: thin over the method
//! table (`lune_methods::METHODS`, `Spec::run`). Names, parameters and their
//! validation are the table's; results come back in the input's units, as
//! the CLI writes them.

use std::time::Instant;

use lune_methods::{Family, MethodError, Param, Spec};
use lune_predicates::Point;
use lune_reconstruct::HullPolicy;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::{error, pairs, points_array, vector, Triangulation};

/// A graph or a reconstruction of a point set (what `lune.graph` and
/// `lune.reconstruct` return).
///
/// Attributes:
///     kind: the method as typed ("rng", "beta=1.5"), parsing back to it.
///     method: the row of the method table ("beta").
///     family: "graph" or "reconstruction".
///     points: (k, 2) float64: the input points, or for methods that make
///         new points (crwn, curve-noisy) the new points, in input units.
///     edges: (m, 2) int64 over `points`, i < j, sorted, no repeats (the
///         edges `lune graph KIND --format edges` writes, line for line).
///     new_points: True for crwn and curve-noisy.
///     stats: {"vertices", "edges", "components", "isolated",
///         "max_degree", "total_length"} (lengths in input units, inexact).
///     hull: the hull policy ("finite", "infinite", "clip") for cr and
///         crwn, else None.
///     deleted: (d, 2) int64, the RNG edges CR deleted (cr, crwn), else None.
///     deleted_length, deleted_d_i, deleted_d_j: (d,) float64 beside
///         `deleted`: |p_i p_j|, d_i, d_j (inf for a site whose edges are
///         never deleted); CR deletes an edge iff max(d_i, d_j) < |p_i p_j|,
///         decided exactly; these values are for display.
///     rho, radius: CRWN's rho and the prune radius used (input units), else
///         None.
///     timings: {"triangulate_s", "graph_s"} (triangulate_s is 0 when the
///         input was a `lune.Triangulation`, which is reused).
#[pyclass(module = "lune", frozen)]
pub struct Graph {
    #[pyo3(get)]
    kind: String,
    #[pyo3(get)]
    method: &'static str,
    #[pyo3(get)]
    family: &'static str,
    #[pyo3(get)]
    points: Py<PyArray2<f64>>,
    #[pyo3(get)]
    edges: Py<PyArray2<i64>>,
    #[pyo3(get)]
    new_points: bool,
    #[pyo3(get)]
    hull: Option<&'static str>,
    #[pyo3(get)]
    deleted: Option<Py<PyArray2<i64>>>,
    #[pyo3(get)]
    deleted_length: Option<Py<PyArray1<f64>>>,
    #[pyo3(get)]
    deleted_d_i: Option<Py<PyArray1<f64>>>,
    #[pyo3(get)]
    deleted_d_j: Option<Py<PyArray1<f64>>>,
    #[pyo3(get)]
    rho: Option<f64>,
    #[pyo3(get)]
    radius: Option<f64>,
    stats: lune_graphs::GraphStats,
    total_length: f64,
    triangulate_s: f64,
    graph_s: f64,
}

#[pymethods]
impl Graph {
    #[getter]
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        let s = &self.stats;
        d.set_item("vertices", s.vertices)?;
        d.set_item("edges", s.edges)?;
        d.set_item("components", s.components)?;
        d.set_item("isolated", s.isolated)?;
        d.set_item("max_degree", s.max_degree)?;
        d.set_item("total_length", self.total_length)?;
        Ok(d)
    }

    #[getter]
    fn timings<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("triangulate_s", self.triangulate_s)?;
        d.set_item("graph_s", self.graph_s)?;
        Ok(d)
    }

    fn __len__(&self) -> usize {
        self.stats.edges
    }

    fn __repr__(&self) -> String {
        format!(
            "lune.Graph({:?}: {} points, {} edges, {} components)",
            self.kind, self.stats.vertices, self.stats.edges, self.stats.components
        )
    }
}

fn method_error(e: MethodError) -> PyErr {
    error(e.to_string())
}

/// The names of the rows that take `p` (for messages).
fn takers(p: Param) -> String {
    lune_methods::methods()
        .iter()
        .filter(|m| m.takes(p))
        .map(|m| m.name)
        .collect::<Vec<_>>()
        .join(", ")
}

/// The spec of `kind` with `beta` (either in the name or as the argument).
fn spec_of(kind: &str, beta: Option<f64>) -> PyResult<Spec> {
    let Some(b) = beta else {
        return kind.parse().map_err(method_error);
    };
    if kind.contains('=') {
        return Err(error(format!(
            "`{kind}` with beta={b}: give beta in the name or as the argument, not both"
        )));
    }
    // An unknown name gets the table's message.
    let method = match lune_methods::method(kind) {
        Some(m) => m,
        None => {
            return Err(match kind.parse::<Spec>() {
                Err(e) => method_error(e),
                Ok(_) => error(format!("unknown graph kind `{kind}`")),
            })
        }
    };
    if !method.takes(Param::Beta) {
        return Err(error(format!(
            "beta does not apply to `{kind}` (only to {})",
            takers(Param::Beta)
        )));
    }
    // f64's Display is the shortest form that parses back to the same value.
    format!("{kind}={b}").parse().map_err(method_error)
}

#[allow(clippy::too_many_arguments)]
fn run(
    py: Python<'_>,
    points: &Bound<'_, PyAny>,
    kind: &str,
    beta: Option<f64>,
    hull: Option<&str>,
    radius: Option<f64>,
    family: Option<Family>,
) -> PyResult<Graph> {
    let mut spec = spec_of(kind, beta)?;
    let m = spec.method();
    if let Some(f) = family {
        if m.family != f {
            let names: Vec<&str> = lune_methods::methods()
                .iter()
                .filter(|r| r.family == f)
                .map(|r| r.name)
                .collect();
            return Err(error(format!(
                "`{}` is a {}, not a {} (use lune.graph); {}s: {}",
                m.name,
                m.family.name(),
                f.name(),
                f.name(),
                names.join(", ")
            )));
        }
    }
    if let Some(h) = hull {
        let policy = HullPolicy::parse(h)
            .ok_or_else(|| error(format!("hull `{h}`: need finite, infinite or clip")))?;
        spec = spec.with_hull(policy).map_err(method_error)?;
    }
    if let Some(r) = radius {
        // The table's check (a method that takes a radius, r > 0 finite)
        // before the triangulation; the radius itself is set in the
        // triangulation's units below.
        spec.with_radius(r).map_err(method_error)?;
    }
    let tri = Triangulation::of(py, points, "points")?;
    let tri = tri.get();
    let reused = points.cast::<Triangulation>().is_ok();
    let t = tri.inner.clone();
    let scale = t.scale();
    if let Some(r) = radius {
        spec = spec
            .with_radius(scale.to_internal(r))
            .map_err(method_error)?;
    }
    let (out, graph_s) = py.detach(|| {
        let start = Instant::now();
        let out = spec.run(&t);
        (out, start.elapsed().as_secs_f64())
    });
    let out = out.map_err(method_error)?;
    let new_points: Option<Vec<Point>> = out
        .points
        .as_ref()
        .map(|p| p.iter().map(|&q| scale.point_to_input(q)).collect());
    let pts: &[Point] = new_points.as_deref().unwrap_or(&tri.input);
    let takes_hull = m.takes(Param::Hull);
    let d = &out.deleted;
    let col =
        |f: fn(&lune_reconstruct::DeletedEdge) -> f64| -> PyResult<Option<Py<PyArray1<f64>>>> {
            if !takes_hull {
                return Ok(None);
            }
            Ok(Some(
                vector(py, d.iter().map(|e| scale.to_input(f(e))).collect())?.unbind(),
            ))
        };
    Ok(Graph {
        kind: spec.to_string(),
        method: m.name,
        family: m.family.name(),
        points: points_array(py, pts.iter().copied())?.unbind(),
        edges: pairs(py, out.graph.edges().iter().copied())?.unbind(),
        new_points: m.new_points,
        hull: takes_hull.then(|| spec.hull().name()),
        deleted: if takes_hull {
            Some(pairs(py, d.iter().map(|e| e.edge))?.unbind())
        } else {
            None
        },
        deleted_length: col(|e| e.length)?,
        deleted_d_i: col(|e| e.d_i)?,
        deleted_d_j: col(|e| e.d_j)?,
        rho: out
            .filtered
            .as_ref()
            .and_then(|f| f.rho)
            .map(|r| scale.to_input(r)),
        radius: out
            .filtered
            .as_ref()
            .and_then(|f| f.radius)
            .map(|r| scale.to_input(r)),
        stats: out.graph.stats(),
        total_length: out.graph.total_length(pts),
        triangulate_s: if reused { 0.0 } else { tri.triangulate_s },
        graph_s,
    })
}

/// A neighbourhood graph or a reconstruction of `points`: any method of the
/// table (`lune.methods()`), as `lune graph KIND` computes it.
///
/// Every graph is computed exactly from the one Delaunay triangulation of
/// the points, with the interpreter released. Pass a `lune.Triangulation`
/// instead of points to reuse it.
///
/// Args:
///     points: an (n, 2) array-like (see `lune.triangulate`), or a
///         `lune.Triangulation`.
///     kind: a name of the method table, `lune.methods()`: e.g. "rng",
///         "gabriel", "beta=1.5" (or "beta" with beta=1.5), "cr".
///     beta: B >= 1 for "beta" and "beta-circle".
///     hull: "finite" (default), "infinite" or "clip", for cr and crwn.
///     radius: CRWN's prune-circle radius (> 0, input units; default rho/2).
///
/// Returns:
///     A `lune.Graph`: `edges` (m, 2) over `points`, `stats`, and CR's
///     deleted edges or CRWN's new points where the method has them.
///
/// Raises:
///     lune.Error (a ValueError): bad points (the row is named), an unknown
///     kind, a parameter the method does not take or out of range.
#[pyfunction]
#[pyo3(signature = (points, kind, *, beta = None, hull = None, radius = None))]
pub fn graph(
    py: Python<'_>,
    points: &Bound<'_, PyAny>,
    kind: &str,
    beta: Option<f64>,
    hull: Option<&str>,
    radius: Option<f64>,
) -> PyResult<Graph> {
    run(py, points, kind, beta, hull, radius, None)
}

/// A curve reconstruction of `points`: a method of the table's
/// "reconstruction" family.
///
/// "cr": the thesis's CR (RNG edges, delete pq iff max(d_p, d_q) < |pq|),
/// with `hull`; "crwn": the thesis's noise filter then CR (new points, with
/// `radius`); "curve": lune's reconstruction of a clean sample;
/// "curve-noisy": the same for a noisy sample (new points).
///
/// Args:
///     points: an (n, 2) array-like, or a `lune.Triangulation`.
///     method: "curve" (default), "cr", "crwn" or "curve-noisy".
///     hull: "finite" (default), "infinite" or "clip", for cr and crwn.
///     radius: CRWN's prune-circle radius (> 0, input units).
///
/// Returns:
///     A `lune.Graph` (for cr and crwn with `deleted`, `deleted_d_i`, ...).
///
/// Raises:
///     lune.Error (a ValueError): bad points, a method that is not a
///     reconstruction, a parameter the method does not take.
#[pyfunction]
#[pyo3(signature = (points, method = "curve", *, hull = None, radius = None))]
pub fn reconstruct(
    py: Python<'_>,
    points: &Bound<'_, PyAny>,
    method: &str,
    hull: Option<&str>,
    radius: Option<f64>,
) -> PyResult<Graph> {
    run(
        py,
        points,
        method,
        None,
        hull,
        radius,
        Some(Family::Reconstruction),
    )
}

/// The method table: one dict per method, in the table's order.
///
/// Returns:
///     A list of dicts with "name" (the name `lune.graph` takes), "syntax"
///     (as typed: "beta=B"), "label", "family" ("graph" or
///     "reconstruction"), "summary" (the definition and its tie
///     convention), "params" (a dict: parameter name -> help line) and
///     "new_points" (True if its graph is over new points).
#[pyfunction]
pub fn methods(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let rows = PyList::empty(py);
    for m in lune_methods::methods() {
        let d = PyDict::new(py);
        d.set_item("name", m.name)?;
        d.set_item("syntax", m.syntax())?;
        d.set_item("label", m.label)?;
        d.set_item("family", m.family.name())?;
        d.set_item("summary", m.summary)?;
        let params = PyDict::new(py);
        for p in m.params {
            params.set_item(p.name(), p.help())?;
        }
        d.set_item("params", params)?;
        d.set_item("new_points", m.new_points)?;
        rows.append(d)?;
    }
    Ok(rows)
}
