//! Points and edges from Python: numpy arrays of any numeric dtype and any
//! (n, 2) strided layout, lists and tuples of pairs, or anything
//! `numpy.asarray` reads. Every coordinate enters exactly or not at all
//! (`lune_predicates::Coordinate`): an integer beyond 2^53 that has no exact
//! `f64`, a `longdouble` or `Decimal` that is not exactly an `f64`, NaN and
//! infinities, booleans, strings and complex numbers are refused with a
//! [`crate::Error`] that names the row.

use lune_predicates::{Coordinate, Point};
use numpy::ndarray::ArrayView2;
use numpy::{PyArrayDescrMethods, PyReadonlyArray2, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::pyclass::CompareOp;
use pyo3::types::{PyBool, PyBytes, PyFloat, PyInt, PyList, PyString, PyTuple};

use crate::error;

/// The coordinate names of the two columns.
const AXIS: [&str; 2] = ["x", "y"];

/// `numpy`, imported once per call site.
pub(crate) fn numpy(py: Python<'_>) -> PyResult<Bound<'_, PyModule>> {
    py.import("numpy")
}

/// The points of `obj` (`what` names the argument in messages).
///
/// # Errors
/// [`crate::Error`] naming the row at fault, or the shape or dtype.
pub(crate) fn points(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<Point>> {
    let py = obj.py();
    let pts = if let Ok(arr) = obj.cast::<PyUntypedArray>() {
        from_array(arr, what)?
    } else if obj.is_instance_of::<PyList>() || obj.is_instance_of::<PyTuple>() {
        from_sequence(obj, what)?
    } else if obj.is_instance_of::<PyString>() || obj.is_instance_of::<PyBytes>() {
        return Err(error(format!(
            "{what}: a string, not an (n, 2) array of coordinates"
        )));
    } else {
        let arr = numpy(py)?
            .call_method1("asarray", (obj,))
            .map_err(|e| error(format!("{what}: cannot be read as an (n, 2) array: {e}")))?;
        let arr = arr.cast_into::<PyUntypedArray>()?;
        from_array(&arr, what)?
    };
    if pts.is_empty() {
        return Err(error(format!("{what}: no points (an empty array)")));
    }
    Ok(pts)
}

fn shape_error(what: &str, shape: &[usize]) -> PyErr {
    let dims: Vec<String> = shape.iter().map(usize::to_string).collect();
    let shown = if dims.len() == 1 {
        format!("({},)", dims[0])
    } else {
        format!("({})", dims.join(", "))
    };
    error(format!(
        "{what}: expected an (n, 2) array of (x, y) rows, got shape {shown}"
    ))
}

fn from_array(arr: &Bound<'_, PyUntypedArray>, what: &str) -> PyResult<Vec<Point>> {
    let py = arr.py();
    let shape = arr.shape().to_vec();
    if shape.len() == 1 && shape[0] == 0 {
        return Ok(Vec::new());
    }
    if shape.len() != 2 || shape[1] != 2 {
        return Err(shape_error(what, &shape));
    }
    let n = shape[0];
    if n == 0 {
        return Ok(Vec::new());
    }
    let np = numpy(py)?;
    // A misaligned buffer (a view at an odd byte offset) is copied aligned
    // first: the typed views below need aligned elements.
    let aligned;
    let arr = if arr.is_aligned() {
        arr
    } else {
        let kw = pyo3::types::PyDict::new(py);
        kw.set_item("requirements", "A")?;
        aligned = np
            .call_method("require", (arr,), Some(&kw))?
            .cast_into::<PyUntypedArray>()?;
        &aligned
    };
    let dtype = arr.dtype();
    let native = dtype.is_native_byteorder().unwrap_or(true);
    match (dtype.kind(), dtype.itemsize()) {
        (b'f', 8) if native => finite(view_f64(arr)?.as_array(), what),
        (b'f', 4) if native => {
            let a: PyReadonlyArray2<'_, f32> = arr.extract()?;
            finite_from(a.as_array(), f64::from, what)
        }
        (b'f', _) => {
            // float16 (exact), longdouble (exact only if it is an f64), or a
            // non-native byte order: numpy converts, then every row must
            // convert back to the same value.
            let conv = np.call_method1("asarray", (arr, np.getattr("float64")?))?;
            let conv = conv.cast_into::<PyUntypedArray>()?;
            let pts = finite(view_f64(&conv)?.as_array(), what)?;
            let back = conv.call_method1("astype", (&dtype,))?;
            let differ = back
                .rich_compare(arr, CompareOp::Ne)?
                .call_method1("any", (1,))?;
            let rows = np.call_method1("flatnonzero", (differ,))?;
            if rows.len()? > 0 {
                let row: usize = rows.get_item(0)?.extract()?;
                let v = arr.get_item(row)?;
                return Err(error(format!(
                    "{what} row {row}: {} has no exact float64 value (dtype {}); lune never rounds a \
                     coordinate silently: convert with numpy.asarray(points, dtype=numpy.float64)",
                    v.repr()?,
                    dtype.str()?
                )));
            }
            Ok(pts)
        }
        (b'i', _) => {
            let a = if dtype.itemsize() == 8 && native {
                arr.extract::<PyReadonlyArray2<'_, i64>>()?
            } else {
                np.call_method1("asarray", (arr, np.getattr("int64")?))?
                    .extract()?
            };
            exact_from(a.as_array(), what)
        }
        (b'u', _) => {
            let a = if dtype.itemsize() == 8 && native {
                arr.extract::<PyReadonlyArray2<'_, u64>>()?
            } else {
                np.call_method1("asarray", (arr, np.getattr("uint64")?))?
                    .extract()?
            };
            exact_from(a.as_array(), what)
        }
        (b'O', _) => {
            let mut out = Vec::with_capacity(n);
            for i in 0..n {
                let x = coordinate(&arr.get_item((i, 0))?, what, i, 0)?;
                let y = coordinate(&arr.get_item((i, 1))?, what, i, 1)?;
                out.push(Point::new(x, y));
            }
            Ok(out)
        }
        (kind, _) => {
            let name = match kind {
                b'b' => "booleans are not coordinates",
                b'U' | b'S' => "strings are not coordinates (parse them into numbers first)",
                b'c' => "complex numbers are not coordinates",
                _ => "this dtype holds no real numbers",
            };
            Err(error(format!(
                "{what} row 0: {} ({name}; dtype {})",
                arr.get_item(0)?.repr()?,
                dtype.str()?
            )))
        }
    }
}

fn view_f64<'py>(arr: &Bound<'py, PyUntypedArray>) -> PyResult<PyReadonlyArray2<'py, f64>> {
    arr.extract()
}

/// Rows of an f64 view as points; the first NaN or infinity is an error.
fn finite(v: ArrayView2<'_, f64>, what: &str) -> PyResult<Vec<Point>> {
    finite_from(v, |x| x, what)
}

fn finite_from<T: Copy>(
    v: ArrayView2<'_, T>,
    conv: impl Fn(T) -> f64,
    what: &str,
) -> PyResult<Vec<Point>> {
    let mut out = Vec::with_capacity(v.nrows());
    let mut push = |i: usize, x: T, y: T| -> PyResult<()> {
        let p = [conv(x), conv(y)];
        for (k, c) in p.iter().enumerate() {
            if !c.is_finite() {
                return Err(not_finite(what, i, k, *c));
            }
        }
        out.push(Point::new(p[0], p[1]));
        Ok(())
    };
    if let Some(flat) = v.as_slice() {
        for (i, r) in flat.chunks_exact(2).enumerate() {
            push(i, r[0], r[1])?;
        }
    } else {
        for (i, r) in v.outer_iter().enumerate() {
            push(i, r[0], r[1])?;
        }
    }
    Ok(out)
}

fn not_finite(what: &str, row: usize, axis: usize, v: f64) -> PyErr {
    error(format!(
        "{what} row {row}: {} = {v} is not finite",
        AXIS[axis]
    ))
}

/// Rows of an integer view: every value must have an exact f64.
fn exact_from<T: Coordinate + std::fmt::Display>(
    v: ArrayView2<'_, T>,
    what: &str,
) -> PyResult<Vec<Point>> {
    let mut out = Vec::with_capacity(v.nrows());
    for (i, r) in v.outer_iter().enumerate() {
        let mut c = [0.0; 2];
        for k in 0..2 {
            c[k] = r[k]
                .to_f64_exact()
                .ok_or_else(|| inexact_int(what, i, k, &r[k]))?;
        }
        out.push(Point::new(c[0], c[1]));
    }
    Ok(out)
}

fn inexact_int(what: &str, row: usize, axis: usize, v: &dyn std::fmt::Display) -> PyErr {
    error(format!(
        "{what} row {row}: {} = {v} has no exact float64 value (integers need at most 53 \
         significant bits); lune never rounds a coordinate silently",
        AXIS[axis]
    ))
}

/// A list or tuple of (x, y) rows.
fn from_sequence(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<Point>> {
    let n = obj.len()?;
    let mut out = Vec::with_capacity(n);
    for (i, row) in obj.try_iter()?.enumerate() {
        let row = row?;
        if row.is_instance_of::<PyString>() || row.is_instance_of::<PyBytes>() {
            return Err(error(format!(
                "{what} row {i}: {} is a string, not a pair (x, y) of numbers",
                row.repr()?
            )));
        }
        let len = row.len().map_err(|_| {
            let shown = row.repr().map(|r| r.to_string()).unwrap_or_default();
            error(format!("{what} row {i}: {shown} is not a pair (x, y)"))
        })?;
        if len != 2 {
            return Err(error(format!(
                "{what} row {i}: expected two coordinates (x, y), found {len}"
            )));
        }
        let x = coordinate(&row.get_item(0)?, what, i, 0)?;
        let y = coordinate(&row.get_item(1)?, what, i, 1)?;
        out.push(Point::new(x, y));
    }
    Ok(out)
}

/// One Python number as an exact, finite f64.
fn coordinate(v: &Bound<'_, PyAny>, what: &str, row: usize, axis: usize) -> PyResult<f64> {
    let name = AXIS[axis];
    let refuse = |why: &str| -> PyErr {
        let shown = v.repr().map(|r| r.to_string()).unwrap_or_default();
        error(format!("{what} row {row}: {name} = {shown} {why}"))
    };
    if v.is_instance_of::<PyBool>() {
        return Err(refuse("is a bool, not a number"));
    }
    if v.is_instance_of::<PyString>() || v.is_instance_of::<PyBytes>() {
        return Err(refuse("is a string, not a number"));
    }
    let f = if v.is_instance_of::<PyFloat>() {
        v.extract::<f64>()?
    } else if v.is_instance_of::<PyInt>() || v.hasattr("__index__")? {
        if let Ok(i) = v.extract::<i64>() {
            i.to_f64_exact()
                .ok_or_else(|| inexact_int(what, row, axis, &i))?
        } else if let Ok(u) = v.extract::<u64>() {
            u.to_f64_exact()
                .ok_or_else(|| inexact_int(what, row, axis, &u))?
        } else {
            return Err(refuse(
                "has no exact float64 value (an integer beyond 64 bits)",
            ));
        }
    } else {
        // numpy scalars, Fraction, Decimal, ...: through __float__, kept only
        // when Python's exact comparison says the float equals the value.
        let f = v.extract::<f64>().map_err(|_| refuse("is not a number"))?;
        if f.is_finite() && !v.eq(f)? {
            return Err(refuse(
                "has no exact float64 value; lune never rounds a coordinate silently",
            ));
        }
        f
    };
    if !f.is_finite() {
        return Err(refuse("is not finite"));
    }
    Ok(f)
}

/// An edge list over `n` points: an (m, 2) integer array or a list of pairs,
/// every index in `0..n`; `[]` is the empty list.
///
/// # Errors
/// [`crate::Error`] naming the row at fault.
pub(crate) fn edges(obj: &Bound<'_, PyAny>, n: usize, what: &str) -> PyResult<Vec<(usize, usize)>> {
    let py = obj.py();
    let np = numpy(py)?;
    let arr = np
        .call_method1("asarray", (obj,))
        .map_err(|e| error(format!("{what}: cannot be read as an (m, 2) array: {e}")))?;
    let arr = arr.cast_into::<PyUntypedArray>()?;
    let shape = arr.shape().to_vec();
    if shape.iter().product::<usize>() == 0 && (shape.len() == 1 || shape.len() == 2) {
        if shape.len() == 2 && shape[1] != 2 && shape[0] != 0 {
            return Err(shape_error(what, &shape));
        }
        return Ok(Vec::new());
    }
    if shape.len() != 2 || shape[1] != 2 {
        return Err(shape_error(what, &shape));
    }
    let kind = arr.dtype().kind();
    if kind != b'i' && kind != b'u' {
        return Err(error(format!(
            "{what} row 0: {} is not an index (need an integer array; dtype {})",
            arr.get_item(0)?.repr()?,
            arr.dtype().str()?
        )));
    }
    let a: PyReadonlyArray2<'_, i64> = if kind == b'u' {
        // Values above i64::MAX are out of range anyway.
        let ok = np
            .call_method1("all", (arr.rich_compare(i64::MAX as u64, CompareOp::Le)?,))?
            .is_truthy()?;
        if !ok {
            return Err(error(format!("{what}: an index beyond {n} points")));
        }
        np.call_method1("asarray", (&arr, np.getattr("int64")?))?
            .extract()?
    } else {
        np.call_method1("asarray", (&arr, np.getattr("int64")?))?
            .extract()?
    };
    let mut out = Vec::with_capacity(shape[0]);
    for (k, r) in a.as_array().outer_iter().enumerate() {
        let (i, j) = (r[0], r[1]);
        for v in [i, j] {
            if v < 0 || v as u64 >= n as u64 {
                return Err(error(format!(
                    "{what} row {k}: index {v} out of range ({n} points)"
                )));
            }
        }
        out.push((i as usize, j as usize));
    }
    Ok(out)
}
