//! `lune eval`: scores a reconstruction against a ground truth (`lune_workbench::metrics`).
//!
//! - TRUTH: a PLY (ASCII or binary little-endian) with points and edges (as `lune sample
//!   --format ply` and `shared/curve-data/with-truth` write them), or an `i j` edge file over
//!   the points of `--points FILE` (any input format of `lune_io::formats`, with
//!   `--input-format` and `--columns`).
//! - OUTPUT (a file or `-`): the JSON `lune graph KIND --format json` writes (`points` and
//!   `edges`; for crwn and curve-noisy the points are new), a PLY, or an `i j` edge file over the
//!   truth's points.
//!
//! What is printed (see `lune_workbench::metrics` for the definitions):
//! - when the output's points equal the truth's (same count, equal `f64`s), the edge scores:
//!   exact match of the edge sets, true/false positives, false negatives, precision, recall, F1
//!   (exact: comparisons of index pairs);
//! - for the output graph (and the truth's): components, isolated points, largest degree, and
//!   whether every degree is at most 2 (exact);
//! - the Hausdorff (and both directed), mean and RMS distances between the output polyline and
//!   the truth polyline, over the diagonal of the truth's bounding box (`f64` constructions on a
//!   sampling of the segments, not exact).
//!
//! `i j` edge files: one edge per line, two non-negative decimal integers separated by
//! whitespace; blank lines and `#` comments as in point files. Edges are normalised (`i < j`,
//! repeats and loops dropped). Every error names the file and its 1-based line, exit status 2.

use std::fmt::Write as _;
use std::path::PathBuf;

use clap::{Args, ValueEnum};
use lune_predicates::Point;
use lune_workbench::metrics::{evaluate, normalize, Evaluation, GraphShape};
use lune_workbench::Edge;

use crate::error::CliError;
use crate::pipeline::{with_stdout, InputArgs};
use lune_io::formats::{self, Format};
use lune_io::points::Source;

/// Extra help for `lune eval --help`.
pub const AFTER_HELP: &str = "\
INPUTS
  TRUTH   a PLY (ASCII or binary little-endian) with points and edges, or an `i j` edge
          file (then --points gives the points, in any input format below)
  OUTPUT  `lune graph KIND --format json` output, a PLY, or an `i j` edge file over the
          truth's points; - for standard input

EXAMPLES
  lune sample circle --eps 0.2 --format ply > circle.ply
  lune sample circle --eps 0.2 > circle.txt
  lune graph cr circle.txt | lune eval --truth circle.ply -
  lune graph crwn circle.txt > crwn.json && lune eval --truth circle.ply --format json crwn.json";

/// Output format of `lune eval`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EvalFormat {
    /// Aligned `name value` lines.
    Text,
    /// One JSON object.
    Json,
}

/// Arguments of `lune eval`.
#[derive(Debug, Clone, Args)]
pub struct EvalArgs {
    /// The ground truth: a PLY (points and edges) or an `i j` edge file.
    #[arg(long)]
    pub truth: PathBuf,
    /// The truth's points (any input format), when TRUTH is an edge file.
    #[arg(long)]
    pub points: Option<PathBuf>,
    /// How to read --points (formats, columns).
    #[command(flatten)]
    pub input: InputArgs,
    /// Output format.
    #[arg(long, value_enum, default_value_t = EvalFormat::Text)]
    pub format: EvalFormat,
    /// The reconstruction: graph JSON, a PLY, or an `i j` edge file (- for standard input).
    pub output: String,
}

/// A bad file: `FILE line L: message` (exit 2).
fn bad(file: &str, line: Option<usize>, message: impl Into<String>) -> CliError {
    let message = match line {
        Some(l) => format!("{file} line {l}: {}", message.into()),
        None => format!("{file}: {}", message.into()),
    };
    CliError::Points {
        message,
        line: None,
    }
}

fn text_of(file: &str, bytes: Vec<u8>) -> Result<String, CliError> {
    String::from_utf8(bytes).map_err(|e| {
        let upto = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = upto.iter().filter(|&&b| b == b'\n').count() + 1;
        bad(file, Some(line), "invalid UTF-8")
    })
}

fn is_ply(bytes: &[u8]) -> bool {
    formats::detect(bytes, None) == Format::Ply
}

/// Parses an `i j` edge file; every index must be below `n`.
///
/// # Errors
/// A bad line (not two non-negative integers, or an index out of range), with its 1-based line.
pub fn parse_edges(file: &str, text: &str, n: usize) -> Result<Vec<Edge>, CliError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut edges = Vec::new();
    for (k, raw) in text.split('\n').enumerate() {
        let line = k + 1;
        let content = raw.strip_suffix('\r').unwrap_or(raw);
        let content = content.split('#').next().unwrap_or("");
        let words: Vec<&str> = content.split_whitespace().collect();
        if words.is_empty() {
            continue;
        }
        let index = |w: &str| -> Result<usize, CliError> {
            if !w.bytes().all(|b| b.is_ascii_digit()) {
                return Err(bad(file, Some(line), format!("`{w}` is not an index")));
            }
            let i: usize = w
                .parse()
                .map_err(|_| bad(file, Some(line), format!("`{w}` is not an index")))?;
            if i >= n {
                return Err(bad(
                    file,
                    Some(line),
                    format!("index {i} out of range ({n} points)"),
                ));
            }
            Ok(i)
        };
        match words.as_slice() {
            [a, b] => edges.push((index(a)?, index(b)?)),
            _ => {
                return Err(bad(
                    file,
                    Some(line),
                    format!("expected two indices `i j`, found {} fields", words.len()),
                ))
            }
        }
    }
    Ok(normalize(&edges))
}

#[derive(serde::Deserialize)]
struct GraphJson {
    points: Vec<[f64; 2]>,
    edges: Vec<[usize; 2]>,
}

/// Parses the JSON of `lune graph --format json` (other keys are ignored).
///
/// # Errors
/// Malformed JSON (with its line), a non-finite coordinate, an edge index out of range.
pub fn parse_graph_json(file: &str, text: &str) -> Result<(Vec<Point>, Vec<Edge>), CliError> {
    let g: GraphJson =
        serde_json::from_str(text).map_err(|e| bad(file, Some(e.line()), e.to_string()))?;
    let points: Vec<Point> = g.points.iter().map(|&[x, y]| Point::new(x, y)).collect();
    if let Some(k) = points
        .iter()
        .position(|p| !(p.x.is_finite() && p.y.is_finite()))
    {
        return Err(bad(file, None, format!("point {k} is not finite")));
    }
    let n = points.len();
    if let Some(&[i, j]) = g.edges.iter().find(|&&[i, j]| i >= n || j >= n) {
        return Err(bad(
            file,
            None,
            format!("edge [{i},{j}] out of range ({n} points)"),
        ));
    }
    let edges: Vec<Edge> = g.edges.iter().map(|&[i, j]| (i, j)).collect();
    Ok((points, normalize(&edges)))
}

fn read_ply(file: &str, bytes: &[u8]) -> Result<(Vec<Point>, Vec<Edge>), CliError> {
    let c = lune_io::ply::read_bytes(bytes).map_err(|e| {
        let message = format!("PLY: {}", e.message);
        match e.offset {
            Some(b) => bad(file, None, format!("byte {b}: {message}")),
            None => bad(file, (e.line > 0).then_some(e.line), message),
        }
    })?;
    let edges = normalize(&c.edges);
    Ok((c.points, edges))
}

fn read_source(arg: &str) -> Result<(String, Vec<u8>), CliError> {
    let source = Source::from_arg(arg);
    let name = if arg == "-" {
        "standard input".to_string()
    } else {
        arg.to_string()
    };
    Ok((name, source.read()?))
}

/// Reads the truth (points and edges) of `args`.
///
/// # Errors
/// Unreadable or malformed files (with the line), an edge file without `--points`.
pub fn read_truth(args: &EvalArgs) -> Result<(Vec<Point>, Vec<Edge>), CliError> {
    let (name, bytes) = read_source(&args.truth.to_string_lossy())?;
    if is_ply(&bytes) {
        if args.points.is_some() {
            return Err(CliError::Usage(
                "eval: --points is for an edge-file truth (the PLY holds its points)".into(),
            ));
        }
        return read_ply(&name, &bytes);
    }
    let text = text_of(&name, bytes)?;
    let Some(points_path) = &args.points else {
        return Err(CliError::Usage(format!(
            "eval: {name} is an edge file: give its points with --points FILE"
        )));
    };
    let pname = points_path.to_string_lossy().to_string();
    let source = Source::File(points_path.clone());
    let bytes = source.read()?;
    let points = formats::read(&bytes, &args.input.options(&source))
        // The message names the line (or byte offset) itself.
        .map_err(|e| bad(&pname, None, e.to_string()))?
        .points;
    let edges = parse_edges(&name, &text, points.len())?;
    Ok((points, edges))
}

/// Reads the reconstruction; an edge file is over `truth_points`.
///
/// # Errors
/// Unreadable or malformed input, with the line.
pub fn read_output(arg: &str, truth_points: &[Point]) -> Result<(Vec<Point>, Vec<Edge>), CliError> {
    let (name, bytes) = read_source(arg)?;
    if is_ply(&bytes) {
        return read_ply(&name, &bytes);
    }
    let text = text_of(&name, bytes)?;
    let body = text.trim_start_matches('\u{feff}').trim_start();
    if is_blank(body) {
        // A failed `lune graph ... > out` leaves an empty file: that is no reconstruction.
        return Err(bad(
            &name,
            None,
            "empty: there is no reconstruction to score (did the command that wrote it fail?)",
        ));
    }
    if body.starts_with('{') {
        parse_graph_json(&name, body)
    } else {
        let edges = parse_edges(&name, &text, truth_points.len())?;
        Ok((truth_points.to_vec(), edges))
    }
}

/// True for text with nothing but blank lines and `#` comments.
fn is_blank(text: &str) -> bool {
    text.lines()
        .all(|l| l.split('#').next().unwrap_or("").trim().is_empty())
}

fn shape_json(g: &GraphShape) -> serde_json::Value {
    serde_json::json!({
        "components": g.components,
        "isolated": g.isolated,
        "max_degree": g.max_degree,
        "degree_at_most_2": g.degree_at_most_2,
    })
}

/// The evaluation as one JSON object (`edges` and `distances` are `null` when undefined).
pub fn to_json(ev: &Evaluation, n_out: usize, n_truth: usize) -> String {
    let edges = ev.edges.map(|e| {
        serde_json::json!({
            "exact": e.exact,
            "true_positives": e.true_positives,
            "false_positives": e.false_positives,
            "false_negatives": e.false_negatives,
            "precision": e.precision,
            "recall": e.recall,
            "f1": e.f1,
        })
    });
    let distances = ev.distances.map(|d| {
        serde_json::json!({
            "hausdorff": d.hausdorff,
            "output_to_truth": d.output_to_truth,
            "truth_to_output": d.truth_to_output,
            "mean": d.mean,
            "rms": d.rms,
        })
    });
    serde_json::json!({
        "output_points": n_out,
        "truth_points": n_truth,
        "same_points": ev.edges.is_some(),
        "edges": edges,
        "output": shape_json(&ev.output),
        "truth": shape_json(&ev.truth),
        "distances_over_diagonal": distances,
    })
    .to_string()
}

/// The evaluation as aligned text lines.
pub fn to_text(ev: &Evaluation, n_out: usize, n_truth: usize) -> String {
    let mut s = String::new();
    let yes = |b: bool| if b { "yes" } else { "no" };
    let _ = writeln!(s, "points            {n_out} (truth {n_truth})");
    match ev.edges {
        Some(e) => {
            let _ = writeln!(s, "exact match       {}", yes(e.exact));
            let _ = writeln!(
                s,
                "true positives    {} (false positives {}, false negatives {})",
                e.true_positives, e.false_positives, e.false_negatives
            );
            let none = if e.true_positives + e.false_positives == 0 {
                " (the output has no edges)"
            } else {
                ""
            };
            let _ = writeln!(s, "precision         {:.6}{none}", e.precision);
            let _ = writeln!(s, "recall            {:.6}", e.recall);
            let _ = writeln!(s, "f1                {:.6}", e.f1);
        }
        None => {
            let _ = writeln!(
                s,
                "exact match       n/a (the output's points are not the truth's)"
            );
        }
    }
    let _ = writeln!(
        s,
        "components        {} (truth {})",
        ev.output.components, ev.truth.components
    );
    let _ = writeln!(s, "isolated points   {}", ev.output.isolated);
    let _ = writeln!(
        s,
        "degree <= 2       {} (max degree {})",
        yes(ev.output.degree_at_most_2),
        ev.output.max_degree
    );
    match ev.distances {
        Some(d) => {
            let _ = writeln!(
                s,
                "hausdorff/diag    {:.6} (output->truth {:.6}, truth->output {:.6})",
                d.hausdorff, d.output_to_truth, d.truth_to_output
            );
            let _ = writeln!(s, "mean/diag         {:.6}", d.mean);
            let _ = writeln!(s, "rms/diag          {:.6}", d.rms);
        }
        None => {
            let _ = writeln!(s, "distances         n/a (a graph without edges)");
        }
    }
    s
}

/// Runs `lune eval`.
///
/// # Errors
/// Bad or unreadable files (exit 2, with the line); [`CliError::Output`] if stdout fails.
pub fn run(args: &EvalArgs) -> Result<(), CliError> {
    let (tp, te) = read_truth(args)?;
    let (op, oe) = read_output(&args.output, &tp)?;
    let ev = evaluate(&op, &oe, &tp, &te);
    let out = match args.format {
        EvalFormat::Text => to_text(&ev, op.len(), tp.len()),
        EvalFormat::Json => to_json(&ev, op.len(), tp.len()) + "\n",
    };
    with_stdout(|w| w.write_all(out.as_bytes()))
}
