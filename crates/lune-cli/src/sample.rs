//! `lune sample`: a sample of a catalog curve with its ground truth, deterministic from a seed.
//!
//! The points go to standard output as `x y` lines (lune's input format, each coordinate in the
//! shortest form that parses back to the same `f64`), the ground-truth edges (`i j` lines, `i < j`,
//! sorted) to `--truth FILE`; or both as one ASCII PLY (`--format ply`, the layout of
//! `shared/curve-data/with-truth`). The samplers are `lune_workbench::sample`:
//!
//! - `--eps E`: an eps-sample (every curve point within `E * f(p)` of a sample, `f` the local
//!   feature size estimated from the medial axis of a dense sampling); smooth shapes only.
//! - `--n N`: `N` points evenly spaced in arc length (any shape, corners included).
//! - `--spacing H`: a piecewise sample (`Prepared::piecewise`): every corner of a polygon or
//!   polyline is a sample, each straight piece gets `ceil(length / H)` equal steps (any shape;
//!   smooth components are spaced evenly at most `H` apart).
//! - `--noise F`: the noise model: each sample `p` is replaced by `--per-sample K` points within
//!   `F * f(p)` of `p`, along the normal (`--noise-kind normal`) or in the disk (`disk`). The
//!   thesis's model is `F = eps / 2`. With `K = 1` the truth edges are those of the clean sample;
//!   with `K > 1` there is no edge truth (the curve is the truth: `lune eval` then measures
//!   distances only) and the truth edge list is empty.
//! - `--outliers K`: `K` points uniform in the curve's bounding box enlarged by 10% per side,
//!   numbered after every curve point, in no truth edge.
//!
//! Coordinates are constructions (`f64` evaluation of the parametric curves), not exact; the
//! truth is combinatorial (the curve order of the samples).

use std::fmt::Write as _;
use std::fs;
use std::path::PathBuf;

use clap::{Args, ValueEnum};
use lune_workbench::{Noise, NoiseKind, Sample, SampleError, Shape};

use crate::error::CliError;
use crate::pipeline::{warn, with_stdout};
use lune_io::points::format_point;

/// Extra help for `lune sample --help`.
pub const AFTER_HELP: &str = "\
SHAPES
  circle ellipse limacon rose superellipse blob spiral arc two-circles annulus   (smooth)
  square star zigzag figure-eight   (corners or a crossing: --n or --spacing)

OUTPUT
  --format points (default): x y lines on stdout; --truth FILE gets the true edges (i j lines)
  --format ply: one ASCII PLY with the points and the true edges on stdout

EXAMPLES
  lune sample circle --eps 0.2 --truth truth.txt > circle.txt
  lune graph cr --format edges circle.txt > cr.txt
  lune eval --truth truth.txt --points circle.txt cr.txt
  lune sample blob --eps 0.3 --noise 0.15 --per-sample 3 --noise-kind disk --format ply > noisy.ply
  lune sample star --n 200 --seed 7
  lune sample square --spacing 0.1 --jitter 0.3 --truth truth.txt > square.txt";

/// Maximum number of points `--n` accepts (and `--per-sample` times it).
pub const MAX_POINTS: usize = 10_000_000;

/// Output format of `lune sample`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SampleFormat {
    /// `x y` lines (the truth edges go to `--truth`).
    Points,
    /// ASCII PLY with points and edges.
    Ply,
}

/// The `--noise-kind` values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum NoiseKindArg {
    /// Along the curve normal, `U(-1, 1) * F * f(p)`.
    Normal,
    /// Uniform in the disk of radius `F * f(p)`.
    Disk,
}

/// Arguments of `lune sample`.
#[derive(Debug, Clone, Args)]
pub struct SampleArgs {
    /// The curve (see SHAPES below).
    pub shape: String,
    /// Number of points, evenly spaced in arc length (any shape).
    #[arg(long, conflicts_with = "eps")]
    pub n: Option<usize>,
    /// A piecewise sample: every corner sampled, each straight piece cut into equal steps of at
    /// most this length (any shape).
    #[arg(long, conflicts_with_all = ["eps", "n"])]
    pub spacing: Option<f64>,
    /// An eps-sample: every curve point within eps times the local feature size of a sample
    /// (smooth shapes; default 0.2 when neither --n nor --eps is given).
    #[arg(long)]
    pub eps: Option<f64>,
    /// The seed of every random choice (same seed, same bytes).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Random shift of each sample along the curve, as a fraction of its spacing, in [0, 1).
    #[arg(long, default_value_t = 0.0)]
    pub jitter: f64,
    /// Noise: points within NOISE * f(p) of each sample p (the thesis: eps / 2).
    #[arg(long)]
    pub noise: Option<f64>,
    /// Noise points per sample (1 keeps the truth edges).
    #[arg(long, default_value_t = 1)]
    pub per_sample: usize,
    /// Direction of the noise displacement.
    #[arg(long, value_enum, default_value_t = NoiseKindArg::Normal)]
    pub noise_kind: NoiseKindArg,
    /// Outliers, uniform in the bounding box enlarged by 10% per side.
    #[arg(long, default_value_t = 0)]
    pub outliers: usize,
    /// Output format.
    #[arg(long, value_enum, default_value_t = SampleFormat::Points)]
    pub format: SampleFormat,
    /// Write the true edges (`i j` lines) to this file.
    #[arg(long)]
    pub truth: Option<PathBuf>,
}

fn usage(e: impl std::fmt::Display) -> CliError {
    CliError::Usage(format!("sample: {e}"))
}

/// Draws the sample `args` describes.
///
/// # Errors
/// A usage error: an unknown shape, `--eps` on a shape with corners, a parameter out of range.
pub fn draw(args: &SampleArgs) -> Result<Sample, CliError> {
    let shape = Shape::named(&args.shape).map_err(usage)?;
    if let Some(n) = args.n {
        if n == 0 || n > MAX_POINTS {
            return Err(usage(format!("--n {n}: need 1 to {MAX_POINTS}")));
        }
    }
    if let Some(e) = args.eps {
        if !(e > 0.0 && e.is_finite()) {
            return Err(usage(format!("--eps {e}: need a positive number")));
        }
    }
    if args.noise.is_none() && args.per_sample != 1 {
        return Err(usage("--per-sample needs --noise"));
    }
    if args.per_sample == 0 || args.per_sample > 1000 {
        return Err(usage("--per-sample: need 1 to 1000"));
    }
    if args.outliers > MAX_POINTS {
        return Err(usage(format!("--outliers: at most {MAX_POINTS}")));
    }
    let prepared = shape.prepare();
    let clean = match (args.n, args.eps, args.spacing) {
        (_, _, Some(h)) => prepared.piecewise(h, args.jitter, args.seed),
        (Some(n), _, _) => prepared.uniform(n, args.jitter, args.seed),
        (None, e, None) => prepared.adaptive(e.unwrap_or(0.2), args.jitter, args.seed),
    }
    .map_err(|e| match e {
        SampleError::NotSmooth(_) => usage(format!("{e} (--n N or --spacing H)")),
        e => usage(e),
    })?;
    if clean.points.len() > MAX_POINTS {
        return Err(usage(format!("more than {MAX_POINTS} points")));
    }
    if args.noise.is_none() && args.outliers == 0 {
        return Ok(clean);
    }
    if clean.points.len().saturating_mul(args.per_sample) > MAX_POINTS {
        return Err(usage(format!("more than {MAX_POINTS} noise points")));
    }
    let noise = Noise {
        factor: args.noise.unwrap_or(0.0),
        per_sample: args.per_sample,
        kind: match args.noise_kind {
            NoiseKindArg::Normal => NoiseKind::Normal,
            NoiseKindArg::Disk => NoiseKind::Disk,
        },
        outliers: args.outliers,
    };
    prepared.noisy(&clean, &noise, args.seed).map_err(usage)
}

/// The `i j` lines of an edge list.
pub fn edge_lines(edges: &[(usize, usize)]) -> String {
    let mut s = String::with_capacity(edges.len() * 12);
    for (i, j) in edges {
        let _ = writeln!(s, "{i} {j}");
    }
    s
}

/// Runs `lune sample`.
///
/// # Errors
/// A usage error for bad parameters; [`CliError::Output`] if stdout or `--truth` cannot be written.
pub fn run(args: &SampleArgs) -> Result<(), CliError> {
    let s = draw(args)?;
    if s.edges.is_empty() && s.points.len() > 1 {
        warn("this sample has no edge truth (several noise points per sample): the truth is the curve");
    }
    match args.format {
        SampleFormat::Points => {
            if let Some(path) = &args.truth {
                fs::write(path, edge_lines(&s.edges)).map_err(|e| {
                    CliError::Output(std::io::Error::new(
                        e.kind(),
                        format!("{}: {e}", path.display()),
                    ))
                })?;
            }
            with_stdout(|w| {
                for &p in &s.points {
                    w.write_all(format_point(p).as_bytes())?;
                    w.write_all(b"\n")?;
                }
                Ok(())
            })
        }
        SampleFormat::Ply => {
            if args.truth.is_some() {
                return Err(usage(
                    "--truth is for --format points (the PLY holds the edges)",
                ));
            }
            let text = lune_io::ply::write(&s.points, &s.edges);
            with_stdout(|w| w.write_all(text.as_bytes()))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(shape: &str, spacing: f64) -> SampleArgs {
        SampleArgs {
            shape: shape.into(),
            n: None,
            eps: None,
            spacing: Some(spacing),
            seed: 3,
            jitter: 0.3,
            noise: None,
            per_sample: 1,
            noise_kind: NoiseKindArg::Normal,
            outliers: 0,
            format: SampleFormat::Points,
            truth: None,
        }
    }

    #[test]
    fn spacing_samples_every_corner_of_the_square() {
        let s = draw(&args("square", 0.5)).unwrap();
        for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            assert!(s.points.contains(&lune_predicates::Point::new(x, y)));
        }
        assert_eq!(s.points.len(), 16);
        assert_eq!(s.edges.len(), 16);
    }

    #[test]
    fn bad_or_huge_spacing_is_a_usage_error() {
        for h in [0.0, -1.0, f64::NAN, 1e-9] {
            assert!(
                matches!(draw(&args("square", h)), Err(CliError::Usage(_))),
                "{h}"
            );
        }
    }
}
