//! `lune.read`: a point file in any of the formats every `lune` command reads
//! (`lune_io::formats`: `x y` text, CSV/TSV with a header, chosen columns, bare-`\r` line
//! ends, PLY ASCII and binary little-endian, Triangle's `.node`, GeoJSON MultiPoint).

use std::path::PathBuf;

use lune_io::formats::{read as read_format, Columns, Format, Options};
use pyo3::prelude::*;
use pyo3::types::PyBytes;

use crate::{error, pairs, points_array};

/// read(source, format=None, columns=None)
/// --
///
/// Reads a point file the way every `lune` command does.
///
/// Args:
///     source: a path (str or os.PathLike), or the file's content as bytes.
///     format: None to detect it from the content (a first line `ply` is PLY, a
///         first character `{` GeoJSON, anything else text; `.node` only by the
///         path's extension), or one of "text" ("csv", "tsv", "xy"), "ply",
///         "node", "geojson".
///     columns: for a text table of more than two columns, the columns of x and
///         y: "1,2" (1-based) or header names "x,y".
///
/// Returns:
///     (points, edges): points an (n, 2) float64 array in file order; edges an
///     (m, 2) int64 array of the file's ground-truth edges (a PLY `edge`
///     element), or None when the file has none.
///
/// Raises:
///     lune.Error: an unreadable file, or a bad one (the message names the line
///         or byte offset, as the CLI's exit-2 message does).
#[pyfunction]
#[pyo3(signature = (source, format=None, columns=None))]
pub fn read<'py>(
    py: Python<'py>,
    source: &Bound<'py, PyAny>,
    format: Option<&str>,
    columns: Option<&str>,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    let (bytes, name) = if let Ok(b) = source.cast::<PyBytes>() {
        (b.as_bytes().to_vec(), None)
    } else {
        let path: PathBuf = source
            .extract()
            .map_err(|_| error("read: source must be a path (str or os.PathLike) or bytes"))?;
        let bytes =
            std::fs::read(&path).map_err(|e| error(format!("read: {}: {e}", path.display())))?;
        (bytes, Some(path.to_string_lossy().into_owned()))
    };
    let format = match format {
        None | Some("auto") => None,
        Some(f) => Some(
            f.parse::<Format>()
                .map_err(|e| error(format!("read: {e}")))?,
        ),
    };
    let columns = columns
        .map(|c| c.parse::<Columns>())
        .transpose()
        .map_err(|e| error(format!("read: columns {e}")))?;
    let options = Options {
        format,
        columns,
        name: name.clone(),
        allow_empty: false,
    };
    let input = py.detach(|| read_format(&bytes, &options)).map_err(|e| {
        let file = name.as_deref().unwrap_or("bytes");
        error(format!("read: {file}: {e}"))
    })?;
    let points = points_array(py, input.points.iter().copied())?.into_any();
    let edges = match input.truth_edges {
        Some(e) => pairs(py, e.iter().map(|&(a, b)| (a as u32, b as u32)))?.into_any(),
        None => py.None().into_bound(py),
    };
    Ok((points, edges))
}
