//! The steps every command shares: read and parse the points, bring them into the exact domain
//! of the predicates, triangulate, report duplicates, write the output.
//!
//! # The exact domain and the power-of-two rescaling
//! `lune_predicates::domain` states where each degree of predicate is proven exact, and
//! `lune-delaunay` accepts only points inside the degree-6 domain (every coordinate below `2^163`
//! in magnitude, no set bit below `2^-179`). The contract accepts every finite `f64` (`1e300`,
//! subnormals). When the points are outside, the CLI multiplies every coordinate by one power of
//! two `2^k` chosen so that they are inside: that product is exact (the results are normal
//! `f64`s), it keeps every equality (duplicates) and the sign of every predicate (all are
//! homogeneous polynomials), hence the same triangulation and the same graphs. The output echoes
//! the original points; constructed points (crwn) are scaled back. When no power of two fits,
//! the CLI says so (exit 2); it never rounds an input.

use std::io::{self, BufWriter, Write};
use std::time::{Duration, Instant};

use lune_delaunay::{triangulate, Algorithm, Triangulation, TriangulationError};
use lune_predicates::domain::{exponents, highest_exponent, lowest_exponent, MAX_DEGREE};
use lune_predicates::Point;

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

/// `2^k` for `-1022 <= k <= 1023`, exactly.
fn pow2(k: i32) -> f64 {
    debug_assert!(
        (-1022..=1023).contains(&k),
        "pow2 exponent {k} outside the normal range"
    );
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// A power of two `k` such that the points times `2^k` lie in the domain of the exact
/// predicates of degree `max(degree, MAX_DEGREE)` (`lune_predicates::domain`: every coordinate a
/// multiple of `2^lowest_exponent(d)`, every magnitude below `2^highest_exponent(d)`), which is
/// what `lune-delaunay` checks (degree 6, for the circumradius comparisons of the graphs).
///
/// `0` when the points are inside already; otherwise the `k` that brings the largest magnitude
/// just below `2^1`, or as near as the bounds allow (the middle of the domain, where
/// constructions from the points, such as circumcentres, have room on both sides).
///
/// # Errors
/// [`CliError::Points`] when no power of two fits (the coordinates span too many binary orders
/// of magnitude: more than 342 for degree 6).
pub fn domain_exponent(points: &[Point], degree: Option<u32>) -> Result<i32, CliError> {
    let d = degree.unwrap_or(MAX_DEGREE).max(MAX_DEGREE);
    // Over non-zero coordinates: the smallest lowest-bit exponent, the largest magnitude exponent.
    let (mut g_min, mut h_max) = (i32::MAX, i32::MIN);
    for p in points {
        for c in [p.x, p.y] {
            if c != 0.0 {
                let (g, h) = exponents(c);
                g_min = g_min.min(g);
                h_max = h_max.max(h);
            }
        }
    }
    if h_max == i32::MIN {
        return Ok(0); // all zero
    }
    let k_lo = lowest_exponent(d) - g_min;
    let k_hi = highest_exponent(d) - h_max;
    if k_lo > k_hi {
        return Err(CliError::Points {
            message: format!(
                "the coordinates span too many binary orders of magnitude for exact predicates: \
                 finest bit 2^{g_min}, magnitude below 2^{h_max}, a span of {} where degree-{d} \
                 predicates allow {} (no exact power-of-two rescaling fits)",
                h_max - g_min,
                highest_exponent(d) - lowest_exponent(d)
            ),
            line: None,
        });
    }
    let k = if (k_lo..=k_hi).contains(&0) {
        0
    } else {
        (1 - h_max).clamp(k_lo.max(-1022), k_hi.min(1023))
    };
    debug_assert!(
        (-1022..=1023).contains(&k),
        "rescaling exponent {k} out of range"
    );
    Ok(k)
}

/// Every point times `2^k` (exact when the results are normal, as [`domain_exponent`] ensures).
pub fn scale_points(points: &[Point], k: i32) -> Vec<Point> {
    let f = pow2(k);
    points
        .iter()
        .map(|p| Point::new(p.x * f, p.y * f))
        .collect()
}

/// A triangulation of the (possibly rescaled) input.
#[derive(Debug, Clone)]
pub struct Triangulated {
    /// The triangulation, built on the input points times `2^scale_exponent`.
    pub triangulation: Triangulation,
    /// The power of two applied to the input (`0` almost always).
    pub scale_exponent: i32,
    /// Wall time from parsed points to the finished triangulation (rescaling included).
    pub time: Duration,
}

impl Triangulated {
    /// A length of the input's units in the triangulation's units (exact: times `2^k`).
    pub fn to_internal(&self, v: f64) -> f64 {
        scale_by(v, self.scale_exponent)
    }

    /// A coordinate of the triangulation's units back in the input's units.
    pub fn to_input(&self, v: f64) -> f64 {
        scale_by(v, -self.scale_exponent)
    }
}

/// `v * 2^k` for any `k` (in two steps when `2^k` itself is not a normal `f64`).
fn scale_by(v: f64, k: i32) -> f64 {
    if k == 0 {
        v
    } else if (-1022..=1023).contains(&k) {
        v * pow2(k)
    } else {
        v * pow2(k / 2) * pow2(k - k / 2)
    }
}

/// Triangulates the loaded points with `algo`, rescaling into the exact domain when needed
/// (see [`domain_exponent`]; `degree` may only raise the triangulation's own degree 6).
///
/// # Errors
/// [`CliError::Points`] naming the input line of a point the triangulation rejects, or the
/// spread of magnitudes.
pub fn triangulate_loaded(
    loaded: &Loaded,
    algo: Algorithm,
    degree: Option<u32>,
) -> Result<Triangulated, CliError> {
    let start = Instant::now();
    let k = domain_exponent(&loaded.points, degree)?;
    let result = if k == 0 {
        triangulate(&loaded.points, algo)
    } else {
        triangulate(&scale_points(&loaded.points, k), algo)
    };
    let triangulation = result.map_err(|e| triangulation_error(e, &loaded.bytes))?;
    Ok(Triangulated {
        triangulation,
        scale_exponent: k,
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

#[cfg(test)]
mod tests {
    use super::*;
    use lune_predicates::domain::in_domain;

    fn check_rescaling(pts: &[Point]) -> Result<i32, CliError> {
        let k = domain_exponent(pts, None)?;
        let scaled = scale_points(pts, k);
        assert!(in_domain(&scaled, MAX_DEGREE), "{scaled:?} (k = {k})");
        for (p, q) in pts.iter().zip(&scaled) {
            assert_eq!(
                (scale_by(q.x, -k).to_bits(), scale_by(q.y, -k).to_bits()),
                (p.x.to_bits(), p.y.to_bits())
            );
        }
        Ok(k)
    }

    #[test]
    fn exponents_of_normals_and_subnormals() {
        assert_eq!(exponents(1.0), (0, 1));
        assert_eq!(exponents(0.75), (-2, 0));
        assert_eq!(exponents(-6.0), (1, 3));
        assert_eq!(exponents(f64::from_bits(1)), (-1074, -1073));
        assert_eq!(exponents(f64::MAX), (971, 1024));
        assert_eq!(pow2(-1022), f64::MIN_POSITIVE);
        assert_eq!(pow2(10), 1024.0);
    }

    #[test]
    fn inside_the_domain_needs_no_rescaling() {
        let pts = [
            Point::new(0.0, -0.0),
            Point::new(1e40, -1e-30),
            Point::new(3.5, 2.0),
        ];
        assert_eq!(domain_exponent(&pts, None).ok(), Some(0));
        assert_eq!(domain_exponent(&pts, Some(MAX_DEGREE)).ok(), Some(0));
        assert_eq!(domain_exponent(&[Point::new(0.0, 0.0)], None).ok(), Some(0));
    }

    #[test]
    fn huge_coordinates_rescaled_exactly() -> Result<(), CliError> {
        let pts = [
            Point::new(1e300, -1e300),
            Point::new(0.0, 3e299),
            Point::new(f64::MAX, 1e290),
        ];
        assert!(check_rescaling(&pts)? < 0);
        Ok(())
    }

    #[test]
    fn subnormal_coordinates_rescaled_exactly() -> Result<(), CliError> {
        let tiny = f64::from_bits(1);
        let pts = [
            Point::new(tiny, 0.0),
            Point::new(3.0 * tiny, 1e-310),
            Point::new(0.0, 7.0 * tiny),
        ];
        assert!(check_rescaling(&pts)? > 900);
        Ok(())
    }

    #[test]
    fn fine_bits_rescaled() -> Result<(), CliError> {
        // 1e-45 has its lowest set bit near 2^-201, below what degree-6 predicates allow.
        let pts = [Point::new(1e-45, 0.0), Point::new(0.0, 1.0)];
        assert!(check_rescaling(&pts)? > 0);
        Ok(())
    }

    #[test]
    fn data_far_from_one_is_brought_near_one() -> Result<(), CliError> {
        let pts = [
            Point::new(3.0 * 2f64.powi(-600), 2f64.powi(-600)),
            Point::new(0.0, 5.0 * 2f64.powi(-600)),
        ];
        let k = check_rescaling(&pts)?;
        let scaled = scale_points(&pts, k);
        let largest = scaled
            .iter()
            .map(|p| p.x.abs().max(p.y.abs()))
            .fold(0.0, f64::max);
        assert!((1.0..2.0).contains(&largest), "{scaled:?}");
        Ok(())
    }

    #[test]
    fn too_wide_a_spread_is_an_error() {
        let pts = [Point::new(1e-200, 0.0), Point::new(1e200, 0.0)];
        let e = domain_exponent(&pts, None).expect_err("spread of 2^1300");
        assert!(e.to_string().contains("binary orders of magnitude"), "{e}");
        assert_eq!(e.exit_status(), 2);
    }
}
