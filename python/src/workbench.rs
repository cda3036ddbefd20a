//! `lune.sample`, `lune.shapes`, `lune.evaluate`: the samplers with ground
//! truth and the metrics of `lune-workbench`, with the validation of
//! `lune sample` and `lune eval`.

use lune_workbench::metrics::{evaluate as score, normalize, GraphShape};
use lune_workbench::{Noise, NoiseKind, SampleError, Shape};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::{error, input, pairs, points_array, vector};

/// The most points `lune.sample` draws (as `lune sample`).
const MAX_POINTS: usize = 10_000_000;

/// A sample of a catalogue curve with its ground truth (what `lune.sample`
/// returns).
///
/// Attributes:
///     shape: the catalogue name.
///     points: (n, 2) float64, the sample (float64 constructions of the
///         parametric curve, not exact; the truth is combinatorial).
///     edges: (m, 2) int64, the true edges i < j, sorted: consecutive
///         samples of each component, closed components wrapped. Empty for
///         a noisy sample with several points per sample (then the curve is
///         the truth).
///     lfs: (n,) float64, the estimated local feature size at the curve point
///         each sample came from (NaN for an outlier).
///     ranges: list of (start, stop): each component's points.
///     curve: list of (k, 2) float64 arrays, the true curve densely, one per
///         component; `closed` the matching list of bools.
#[pyclass(module = "lune", frozen)]
pub struct Sample {
    #[pyo3(get)]
    shape: String,
    #[pyo3(get)]
    points: Py<PyArray2<f64>>,
    #[pyo3(get)]
    edges: Py<PyArray2<i64>>,
    #[pyo3(get)]
    lfs: Py<PyArray1<f64>>,
    #[pyo3(get)]
    ranges: Vec<(usize, usize)>,
    #[pyo3(get)]
    curve: Py<PyList>,
    #[pyo3(get)]
    closed: Vec<bool>,
}

#[pymethods]
impl Sample {
    fn __len__(&self, py: Python<'_>) -> usize {
        rows(self.points.bind(py))
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "lune.Sample({:?}: {} points, {} truth edges)",
            self.shape,
            rows(self.points.bind(py)),
            rows(self.edges.bind(py))
        )
    }
}

fn rows<T: numpy::Element, D: numpy::ndarray::Dimension>(
    a: &Bound<'_, numpy::PyArray<T, D>>,
) -> usize {
    numpy::PyUntypedArrayMethods::shape(a)[0]
}

fn usage(e: impl std::fmt::Display) -> PyErr {
    error(format!("sample: {e}"))
}

fn count(name: &str, v: i64, lo: i64, hi: usize) -> PyResult<usize> {
    if v < lo || v as u64 > hi as u64 {
        return Err(usage(format!("{name} {v}: need {lo} to {hi}")));
    }
    Ok(v as usize)
}

/// The catalogue's shape names, smooth ones first (as `lune sample --help`).
#[pyfunction]
pub fn shapes() -> Vec<&'static str> {
    Shape::catalog().to_vec()
}

/// A sample of a catalogue curve with its ground truth, deterministic from
/// `seed` (the same points as `lune sample` with the same arguments).
///
/// Give at most one of `eps` (an eps-sample: every curve point within eps
/// times the local feature size of a sample; smooth shapes only), `n` (n
/// points evenly spaced in arc length) or `spacing` (a piecewise sample:
/// every corner sampled, straight pieces cut into equal steps of at most
/// `spacing`); with none, eps = 0.2.
///
/// Args:
///     shape: a name of `lune.shapes()`.
///     eps, n, spacing: the sampler (see above).
///     jitter: random shift along the curve, a fraction of the spacing in
///         [0, 1).
///     seed: the seed of every random choice (an integer >= 0).
///     noise: each sample p is replaced by `per_sample` points within
///         noise * f(p) of p (the thesis's model: noise = eps / 2).
///     per_sample: noise points per sample (1 keeps the truth edges).
///     noise_kind: "normal" (along the curve normal) or "disk".
///     outliers: points uniform in the bounding box enlarged by 10% per side,
///         numbered after the curve points.
///
/// Returns:
///     A `lune.Sample` (points, true edges, lfs, the dense curve).
///
/// Raises:
///     lune.Error (a ValueError): an unknown shape, eps on a shape with
///     corners, a parameter out of range.
#[pyfunction]
#[pyo3(signature = (shape, *, eps = None, n = None, spacing = None, jitter = 0.0, seed = 0,
    noise = None, per_sample = 1, noise_kind = "normal", outliers = 0))]
#[allow(clippy::too_many_arguments)]
pub fn sample(
    py: Python<'_>,
    shape: &str,
    eps: Option<f64>,
    n: Option<i64>,
    spacing: Option<f64>,
    jitter: f64,
    seed: i128,
    noise: Option<f64>,
    per_sample: i64,
    noise_kind: &str,
    outliers: i64,
) -> PyResult<Sample> {
    let shape_v = Shape::named(shape).map_err(usage)?;
    let given = [eps.is_some(), n.is_some(), spacing.is_some()];
    if given.iter().filter(|&&g| g).count() > 1 {
        return Err(usage("give at most one of eps, n, spacing"));
    }
    let n = n.map(|v| count("n", v, 1, MAX_POINTS)).transpose()?;
    if let Some(e) = eps {
        if !(e > 0.0 && e.is_finite()) {
            return Err(usage(format!("eps {e}: need a positive number")));
        }
    }
    let seed = u64::try_from(seed)
        .map_err(|_| usage(format!("seed {seed}: need an integer from 0 to 2^64 - 1")))?;
    if noise.is_none() && per_sample != 1 {
        return Err(usage("per_sample needs noise"));
    }
    let per_sample = count("per_sample", per_sample, 1, 1000)?;
    let outliers = count("outliers", outliers, 0, MAX_POINTS)?;
    let kind = match noise_kind {
        "normal" => NoiseKind::Normal,
        "disk" => NoiseKind::Disk,
        k => return Err(usage(format!("noise_kind `{k}`: need normal or disk"))),
    };
    let drawn = py.detach(|| -> Result<lune_workbench::Sample, String> {
        let prepared = shape_v.prepare();
        let clean = match (n, eps, spacing) {
            (_, _, Some(h)) => prepared.piecewise(h, jitter, seed),
            (Some(n), _, None) => prepared.uniform(n, jitter, seed),
            (None, e, None) => prepared.adaptive(e.unwrap_or(0.2), jitter, seed),
        }
        .map_err(|e| match e {
            SampleError::NotSmooth(_) => format!("{e} (n=N or spacing=H)"),
            e => e.to_string(),
        })?;
        if clean.points.len() > MAX_POINTS {
            return Err(format!("more than {MAX_POINTS} points"));
        }
        if noise.is_none() && outliers == 0 {
            return Ok(clean);
        }
        if clean.points.len().saturating_mul(per_sample) > MAX_POINTS {
            return Err(format!("more than {MAX_POINTS} noise points"));
        }
        let model = Noise {
            factor: noise.unwrap_or(0.0),
            per_sample,
            kind,
            outliers,
        };
        prepared
            .noisy(&clean, &model, seed)
            .map_err(|e| e.to_string())
    });
    let s = drawn.map_err(usage)?;
    let curve = PyList::empty(py);
    for (c, _) in &s.curve {
        curve.append(points_array(py, c.iter().copied())?)?;
    }
    Ok(Sample {
        shape: shape.to_string(),
        points: points_array(py, s.points.iter().copied())?.unbind(),
        edges: pairs(py, s.edges.iter().map(|&(i, j)| (i as u32, j as u32)))?.unbind(),
        lfs: vector(py, s.lfs.clone())?.unbind(),
        ranges: s.ranges.iter().map(|r| (r.start, r.end)).collect(),
        curve: curve.unbind(),
        closed: s.curve.iter().map(|(_, c)| *c).collect(),
    })
}

fn shape_dict<'py>(py: Python<'py>, g: &GraphShape) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("components", g.components)?;
    d.set_item("isolated", g.isolated)?;
    d.set_item("max_degree", g.max_degree)?;
    d.set_item("degree_at_most_2", g.degree_at_most_2)?;
    Ok(d)
}

/// Scores a reconstruction against a ground truth (as `lune eval`).
///
/// The edge scores are exact (set comparisons of index pairs) and defined
/// only when the output's points equal the truth's (same count, equal
/// floats: e.g. cr or curve on the sample's points; not crwn or curve-noisy,
/// whose points are new). The distances between the output polyline and the
/// truth polyline, over the diagonal of the truth's bounding box, are
/// float64 constructions on a fine sampling of the segments.
///
/// Args:
///     points, edges: the output (e.g. `g.points, g.edges` of a `lune.Graph`).
///     truth_points, truth_edges: the truth (e.g. `s.points, s.edges` of a
///         `lune.Sample`; for a sample without edge truth, its curve as a
///         polyline).
///
/// Returns:
///     A dict: "same_points", "edges" (None, or "exact", "true_positives",
///     "false_positives", "false_negatives", "precision", "recall", "f1"),
///     "output" and "truth" (components, isolated, max_degree,
///     degree_at_most_2), "distances_over_diagonal" (None when a side has
///     no edge, else "hausdorff", "output_to_truth", "truth_to_output",
///     "mean", "rms").
///
/// Raises:
///     lune.Error (a ValueError): bad points, or an edge index out of range
///     (the row is named).
#[pyfunction]
pub fn evaluate<'py>(
    py: Python<'py>,
    points: &Bound<'py, PyAny>,
    edges: &Bound<'py, PyAny>,
    truth_points: &Bound<'py, PyAny>,
    truth_edges: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyDict>> {
    let op = input::points(points, "points")?;
    let oe = normalize(&input::edges(edges, op.len(), "edges")?);
    let tp = input::points(truth_points, "truth_points")?;
    let te = normalize(&input::edges(truth_edges, tp.len(), "truth_edges")?);
    let ev = py.detach(|| score(&op, &oe, &tp, &te));
    let d = PyDict::new(py);
    d.set_item("output_points", op.len())?;
    d.set_item("truth_points", tp.len())?;
    d.set_item("same_points", ev.edges.is_some())?;
    match ev.edges {
        Some(e) => {
            let s = PyDict::new(py);
            s.set_item("exact", e.exact)?;
            s.set_item("true_positives", e.true_positives)?;
            s.set_item("false_positives", e.false_positives)?;
            s.set_item("false_negatives", e.false_negatives)?;
            s.set_item("precision", e.precision)?;
            s.set_item("recall", e.recall)?;
            s.set_item("f1", e.f1)?;
            d.set_item("edges", s)?;
        }
        None => d.set_item("edges", py.None())?,
    }
    d.set_item("output", shape_dict(py, &ev.output)?)?;
    d.set_item("truth", shape_dict(py, &ev.truth)?)?;
    match ev.distances {
        Some(x) => {
            let s = PyDict::new(py);
            s.set_item("hausdorff", x.hausdorff)?;
            s.set_item("output_to_truth", x.output_to_truth)?;
            s.set_item("truth_to_output", x.truth_to_output)?;
            s.set_item("mean", x.mean)?;
            s.set_item("rms", x.rms)?;
            d.set_item("distances_over_diagonal", s)?;
        }
        None => d.set_item("distances_over_diagonal", py.None())?,
    }
    Ok(d)
}
