//! The steps every command shares: read and parse the points, triangulate, report duplicates,
//! write the output.
//!
//! # The exact domain
//! The triangulation brings the points into the exact domain of the predicates itself, by an
//! exact power-of-two rescaling (`lune_delaunay::InputScale`, the one preparation path of every
//! front end): the CLI echoes the input points, and turns constructed points (crwn,
//! curve-noisy) and lengths (`--radius`) between the input's units and the triangulation's with
//! [`Triangulated::to_input`] and [`Triangulated::to_internal`].

use std::io::{self, BufWriter, Write};
use std::time::{Duration, Instant};

use lune_delaunay::{triangulate, Algorithm, Point, Triangulation, TriangulationError};

use crate::error::CliError;
use lune_io::points::{line_of_point, parse_points, Source};

/// Parsed input points with the bytes they came from (kept to name lines in later errors).
#[derive(Debug, Clone)]
pub struct Loaded {
    /// Every input point, in input order.
    pub points: Vec<Point>,
    /// The raw input.
    pub bytes: Vec<u8>,
    /// Wall time of reading and parsing.
    pub parse_time: Duration,
}

/// Reads and parses the points of `source`; no points is an error.
///
/// # Errors
/// [`CliError::Read`] if the source cannot be read, [`CliError::Input`] for bad input.
pub fn load(source: &Source) -> Result<Loaded, CliError> {
    let start = Instant::now();
    let bytes = source.read()?;
    let points = parse_points(&bytes)?;
    Ok(Loaded {
        points,
        bytes,
        parse_time: start.elapsed(),
    })
}

/// A triangulation of the input, with its wall time.
#[derive(Debug, Clone)]
pub struct Triangulated {
    /// The triangulation (in its own units: the input times `2^k`, see [`Triangulated::to_input`]).
    pub triangulation: Triangulation,
    /// Wall time from parsed points to the finished triangulation (rescaling included).
    pub time: Duration,
}

impl Triangulated {
    /// A length of the input's units in the triangulation's units (exact: times `2^k`).
    pub fn to_internal(&self, v: f64) -> f64 {
        self.triangulation.scale().to_internal(v)
    }

    /// A coordinate of the triangulation's units back in the input's units.
    pub fn to_input(&self, v: f64) -> f64 {
        self.triangulation.scale().to_input(v)
    }
}

/// Triangulates the loaded points with `algo`.
///
/// # Errors
/// [`CliError::Points`] naming the input line of a point the triangulation rejects, or the
/// spread of magnitudes.
pub fn triangulate_loaded(loaded: &Loaded, algo: Algorithm) -> Result<Triangulated, CliError> {
    let start = Instant::now();
    let triangulation =
        triangulate(&loaded.points, algo).map_err(|e| triangulation_error(e, &loaded.bytes))?;
    Ok(Triangulated {
        triangulation,
        time: start.elapsed(),
    })
}

/// A triangulation error as a CLI error naming the input line of the point at fault.
pub fn triangulation_error(e: TriangulationError, bytes: &[u8]) -> CliError {
    let line = match e {
        TriangulationError::NonFinite { index } | TriangulationError::OutOfDomain { index } => {
            line_of_point(bytes, index)
        }
        _ => None,
    };
    CliError::Points {
        message: e.to_string(),
        line,
    }
}

/// Tells on stderr how many duplicate copies were dropped, if any.
pub fn report_duplicates(t: &Triangulation) {
    let d = t.duplicate_count();
    if d > 0 {
        let copies = if d == 1 { "copy" } else { "copies" };
        warn(&format!(
            "{d} duplicate point {copies} dropped (the first occurrence stands for all; \
             indices keep the input numbering)"
        ));
    }
}

/// Writes `lune: message` on stderr, ignoring a failure to do so (a closed stderr must not panic).
pub fn warn(message: &str) {
    let _ = writeln!(io::stderr().lock(), "lune: {message}");
}

/// Writes one line on stderr (the `--stats` record), ignoring failures.
pub fn stderr_line(line: &str) {
    let _ = writeln!(io::stderr().lock(), "{line}");
}

/// Runs `f` on a buffered standard output and flushes it.
///
/// # Errors
/// The write error ([`CliError::Output`]; a closed pipe makes the process exit quietly).
pub fn with_stdout<F>(f: F) -> Result<(), CliError>
where
    F: FnOnce(&mut dyn Write) -> io::Result<()>,
{
    let stdout = io::stdout();
    let mut w = BufWriter::with_capacity(1 << 16, stdout.lock());
    f(&mut w)?;
    w.flush()?;
    Ok(())
}
