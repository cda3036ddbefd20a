//! `lune demo`: the first thing to run. It samples a curve with its ground truth (and a noisy
//! copy by the thesis's noise model), runs every graph of lune and the thesis's CR and CRWN on
//! them, and writes the comparison pages and pictures into one folder, then prints a summary.
//!
//! Everything is deterministic from `--seed`. The folder holds:
//! - `index.html`: both comparisons (clean and noisy), with their tables, hierarchy
//!   certificates and the reconstruction scores, self-contained;
//! - `clean.svg`, `noisy.svg`: the two comparison pictures;
//! - `graphs/<kind>.svg`: each panel on its own;
//! - `clean.txt`, `noisy.txt`: the point sets (`x y` lines, lune's input format: feed them to
//!   any other command), `truth.txt`: the true edges of the clean sample (`i j` lines).

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use clap::Args;
use lune_delaunay::Algorithm;
use lune_predicates::Point;
use lune_workbench::metrics::{evaluate, Evaluation};
use lune_workbench::{Noise, NoiseKind, Sample, Shape};

use crate::compare::{compare, panel_svg, render_svg, Comparison};
use crate::error::CliError;
use crate::graph::Hull;
use crate::pipeline::{triangulate_loaded, Loaded};
use lune_methods::Spec;

/// The graphs of the clean panel.
pub const CLEAN_GRAPHS: &str =
    "delaunay,gabriel,rng,beta=1.7,nng,emst,urquhart,crust,nn-crust,conservative-crust,cr,curve";
/// The reconstructions of the clean panel scored against the truth (a subset of [`CLEAN_GRAPHS`]).
pub const CLEAN_SCORED: &[&str] = &["crust", "nn-crust", "conservative-crust", "cr", "curve"];
/// The reconstructions of the noisy panel scored against the truth (a subset of [`NOISY_GRAPHS`]).
pub const NOISY_SCORED: &[&str] = &["nn-crust", "cr", "crwn", "curve-noisy"];
/// The graphs of the noisy panel.
pub const NOISY_GRAPHS: &str = "delaunay,rng,nn-crust,cr,crwn,curve-noisy";

/// Extra help for `lune demo --help`.
pub const AFTER_HELP: &str = "\
WHAT IT WRITES (into --out, default ./lune-demo)
  index.html            both comparisons, tables, hierarchy certificates, scores
  clean.svg, noisy.svg  the comparison pictures
  graphs/KIND.svg       every panel on its own
  clean.txt, noisy.txt  the samples (x y lines: lune's input format)
  truth.txt             the true edges of the clean sample (i j lines)

EXAMPLES
  lune demo
  lune demo --shape rose --eps 0.25 --seed 7 --out rose-demo
  lune demo --shape two-circles --noise 0.3
  lune graph cr lune-demo/clean.txt --format svg > cr.svg";

/// Arguments of `lune demo`.
#[derive(Debug, Clone, Args)]
pub struct DemoArgs {
    /// The folder to write into (created if missing; files of the same names are replaced).
    #[arg(long, default_value = "lune-demo")]
    pub out: PathBuf,
    /// The curve: circle, ellipse, limacon, rose, superellipse, blob, spiral, arc, two-circles,
    /// annulus, square, star, figure-eight.
    #[arg(long, default_value = "blob")]
    pub shape: String,
    /// Sampling density: an eps-sample (every curve point within eps times the local feature
    /// size of a sample; smaller is denser). Shapes with corners are sampled uniformly instead.
    #[arg(long, default_value_t = 0.2)]
    pub eps: f64,
    /// Noise of the noisy copy, as the thesis's model: points within NOISE * eps * f(p) of
    /// each sample p (the thesis uses 1/2).
    #[arg(long, default_value_t = 0.5)]
    pub noise: f64,
    /// Noise points per sample in the noisy copy.
    #[arg(long, default_value_t = 3)]
    pub per_sample: usize,
    /// The seed of every random choice.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

fn sample_error(e: impl std::fmt::Display) -> CliError {
    CliError::Usage(format!("demo: {e}"))
}

fn kinds(list: &str) -> Vec<Spec> {
    list.split(',')
        .map(|k| k.parse().expect("the demo's graph lists are valid kinds"))
        .collect()
}

fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    fs::write(path, text).map_err(CliError::Output)
}

fn points_text(points: &[Point]) -> String {
    let mut s = String::with_capacity(points.len() * 40);
    for p in points {
        // Display prints the shortest digits that parse back to the same f64.
        let _ = writeln!(s, "{} {}", p.x, p.y);
    }
    s
}

/// The samples of the demo: a clean eps-sample (uniform for shapes with corners) and its
/// noisy copy.
///
/// # Errors
/// An unknown shape or a parameter the samplers refuse (usage error).
pub fn samples(args: &DemoArgs) -> Result<(Shape, Sample, Sample), CliError> {
    let shape = Shape::named(&args.shape).map_err(sample_error)?;
    let prepared = shape.prepare();
    let clean = if shape.is_smooth() {
        prepared.adaptive(args.eps, 0.0, args.seed)
    } else {
        let n = (prepared.length() / (args.eps * prepared.min_lfs().max(1e-3))).ceil() as usize;
        prepared.uniform(n.clamp(20, 2000), 0.0, args.seed)
    }
    .map_err(sample_error)?;
    let noise = Noise {
        factor: args.noise * args.eps,
        per_sample: args.per_sample,
        kind: NoiseKind::Disk,
        outliers: 0,
    };
    let noisy = prepared
        .noisy(&clean, &noise, args.seed.wrapping_add(1))
        .map_err(sample_error)?;
    Ok((shape, clean, noisy))
}

fn comparison_of(points: &[Point], graphs: &str) -> Result<Comparison, CliError> {
    let loaded = Loaded {
        points: points.to_vec(),
        bytes: Vec::new(),
        parse_time: Default::default(),
        format: None,
        truth_edges: None,
    };
    let tri = triangulate_loaded(&loaded, Algorithm::DivideAndConquer)?;
    compare(points, &tri, &kinds(graphs), Hull::Finite, None)
}

fn edges_usize(e: &[(u32, u32)]) -> Vec<(usize, usize)> {
    e.iter().map(|&(i, j)| (i as usize, j as usize)).collect()
}

/// Scores of each reconstruction panel against the truth: `(kind, evaluation)`.
fn scores(c: &Comparison, truth: &Sample, kinds: &[&str]) -> Vec<(String, Evaluation)> {
    let (curve_pts, curve_edges) = lune_workbench::metrics::curve_polyline(&truth.curve);
    c.panels
        .iter()
        .filter(|p| kinds.contains(&p.kind.to_string().as_str()))
        .map(|p| {
            let pts = p.points.as_deref().unwrap_or(&c.points);
            let ev = if p.points.is_none() && !truth.edges.is_empty() {
                evaluate(pts, &edges_usize(&p.edges), &truth.points, &truth.edges)
            } else {
                evaluate(pts, &edges_usize(&p.edges), &curve_pts, &curve_edges)
            };
            (p.kind.to_string(), ev)
        })
        .collect()
}

fn score_line(kind: &str, ev: &Evaluation) -> String {
    let mut s = format!("{kind:<20}");
    if let Some(e) = ev.edges {
        let _ = write!(
            s,
            " exact match: {:<3}  precision {:.3}  recall {:.3}",
            if e.exact { "yes" } else { "no" },
            e.precision,
            e.recall
        );
    }
    if let Some(d) = ev.distances {
        let _ = write!(s, "  Hausdorff/diagonal {:.4}", d.hausdorff);
    }
    let _ = write!(
        s,
        "  components {}  max degree {}",
        ev.output.components, ev.output.max_degree
    );
    s
}

/// Runs `lune demo`.
///
/// # Errors
/// A usage error for bad parameters; an error if the folder cannot be written.
pub fn run(args: &DemoArgs) -> Result<(), CliError> {
    if !(args.eps > 0.0 && args.eps < 2.0) {
        return Err(CliError::Usage(format!(
            "--eps {}: need 0 < eps < 2",
            args.eps
        )));
    }
    if !(args.noise >= 0.0 && args.noise.is_finite()) {
        return Err(CliError::Usage(format!(
            "--noise {}: need a number >= 0",
            args.noise
        )));
    }
    if args.per_sample == 0 || args.per_sample > 100 {
        return Err(CliError::Usage("--per-sample: need 1 to 100".into()));
    }
    let (shape, clean, noisy) = samples(args)?;
    let clean_cmp = comparison_of(&clean.points, CLEAN_GRAPHS)?;
    let noisy_cmp = comparison_of(&noisy.points, NOISY_GRAPHS)?;
    let clean_scores = scores(&clean_cmp, &clean, CLEAN_SCORED);
    let noisy_scores = scores(&noisy_cmp, &noisy, NOISY_SCORED);

    // Build everything in memory first: nothing is half-written on an error above.
    let clean_title = format!(
        "{}: {} samples (eps = {}), seed {}",
        shape.name,
        clean.points.len(),
        args.eps,
        args.seed
    );
    let noisy_title = format!(
        "{} with noise ({} points, {} per sample within {}·eps·f(p))",
        shape.name,
        noisy.points.len(),
        args.per_sample,
        args.noise
    );
    let clean_svg = render_svg(&clean_cmp, 4, &clean_title);
    let noisy_svg = render_svg(&noisy_cmp, 3, &noisy_title);
    let mut truth_txt = String::new();
    for &(i, j) in &clean.edges {
        let _ = writeln!(truth_txt, "{i} {j}");
    }
    let mut html = String::new();
    let _ = write!(
        html,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>lune demo</title>\
         <style>body{{font-family:sans-serif;margin:1.5em;color:#222;max-width:1800px}}\
         svg{{max-width:100%;height:auto}} pre{{background:#f6f6f6;padding:.6em}}</style></head>\
         <body>\n<h1>lune demo</h1>\n<p>Every graph of lune on one sample of the curve \
         <b>{}</b>, then on a noisy copy. Every edge decision is an exact predicate. The files: \
         <code>clean.txt</code>, <code>noisy.txt</code>, <code>truth.txt</code>, \
         <code>graphs/*.svg</code>.</p>\n<h2>Clean sample</h2>\n",
        shape.name
    );
    html.push_str(&clean_svg);
    html.push_str("<h3>Reconstruction against the truth</h3>\n<pre>");
    for (k, ev) in &clean_scores {
        let _ = writeln!(html, "{}", score_line(k, ev));
    }
    html.push_str("</pre>\n<h2>Noisy sample</h2>\n");
    html.push_str(&noisy_svg);
    html.push_str("<h3>Reconstruction against the true curve</h3>\n<pre>");
    for (k, ev) in &noisy_scores {
        let _ = writeln!(html, "{}", score_line(k, ev));
    }
    html.push_str("</pre>\n<p>Made by <code>lune demo</code>; run <code>lune serve</code> for the interactive page.</p>\n</body></html>\n");

    let out = &args.out;
    let graphs_dir = out.join("graphs");
    fs::create_dir_all(&graphs_dir).map_err(CliError::Output)?;
    write_file(&out.join("clean.txt"), &points_text(&clean.points))?;
    write_file(&out.join("noisy.txt"), &points_text(&noisy.points))?;
    write_file(&out.join("truth.txt"), &truth_txt)?;
    write_file(&out.join("clean.svg"), &clean_svg)?;
    write_file(&out.join("noisy.svg"), &noisy_svg)?;
    for (c, tag) in [(&clean_cmp, "clean"), (&noisy_cmp, "noisy")] {
        for p in &c.panels {
            let name = format!("{tag}-{}.svg", p.kind).replace('=', "");
            write_file(&graphs_dir.join(name), &panel_svg(c, p, true))?;
        }
    }
    write_file(&out.join("index.html"), &html)?;

    println!("lune demo: {clean_title}");
    println!(
        "  {:<20} {:>6} {:>12} {:>6} {:>5} {:>9}",
        "graph", "edges", "length", "comps", "maxd", "ms"
    );
    for (c, label) in [(&clean_cmp, "clean"), (&noisy_cmp, "noisy")] {
        println!("  -- {label} ({} points)", c.points.len());
        for p in &c.panels {
            println!(
                "  {:<20} {:>6} {:>12.4} {:>6} {:>5} {:>9.3}",
                p.kind.to_string(),
                p.edges.len(),
                p.total_length,
                p.components,
                p.max_degree,
                p.time.as_secs_f64() * 1e3
            );
        }
        let broken: Vec<_> = c
            .hierarchy
            .iter()
            .filter(|i| i.missing > 0 && i.theorem)
            .collect();
        println!(
            "  hierarchy: {} inclusions checked, {}",
            c.hierarchy.len(),
            if broken.is_empty() {
                "all theorems hold".to_string()
            } else {
                format!("{} FAIL", broken.len())
            }
        );
    }
    println!("  reconstruction, clean sample against its true edges:");
    for (k, ev) in &clean_scores {
        println!("    {}", score_line(k, ev));
    }
    println!("  reconstruction, noisy sample against the true curve:");
    for (k, ev) in &noisy_scores {
        println!("    {}", score_line(k, ev));
    }
    println!("wrote {}/index.html (open it in a browser), clean.svg, noisy.svg, graphs/, clean.txt, noisy.txt, truth.txt", out.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(out: PathBuf) -> DemoArgs {
        DemoArgs {
            out,
            shape: "blob".into(),
            eps: 0.2,
            noise: 0.5,
            per_sample: 3,
            seed: 1,
        }
    }

    #[test]
    fn demo_lists_parse() {
        assert_eq!(kinds(CLEAN_GRAPHS).len(), 12);
        assert_eq!(kinds(NOISY_GRAPHS).len(), 6);
    }

    #[test]
    fn demo_writes_every_file() {
        let dir = std::env::temp_dir().join(format!("lune-demo-test-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        run(&args(dir.clone())).expect("demo runs");
        for f in [
            "index.html",
            "clean.svg",
            "noisy.svg",
            "clean.txt",
            "noisy.txt",
            "truth.txt",
        ] {
            let text = fs::read_to_string(dir.join(f)).expect(f);
            assert!(!text.is_empty(), "{f} is empty");
        }
        let clean = fs::read_to_string(dir.join("clean.txt")).expect("clean");
        let n = clean.lines().count();
        let truth = fs::read_to_string(dir.join("truth.txt")).expect("truth");
        // A closed curve: as many true edges as samples.
        assert_eq!(truth.lines().count(), n);
        assert_eq!(
            fs::read_dir(dir.join("graphs")).expect("graphs").count(),
            12 + 6
        );
        let _ = fs::remove_dir_all(&dir);
    }

    #[test]
    fn bad_parameters_are_usage_errors() {
        let mut a = args(std::env::temp_dir().join("lune-demo-never-written"));
        a.shape = "dodecahedron".into();
        assert!(matches!(run(&a), Err(CliError::Usage(_))));
        let mut a = args(std::env::temp_dir().join("lune-demo-never-written"));
        a.eps = -1.0;
        assert!(matches!(run(&a), Err(CliError::Usage(_))));
        assert!(!std::env::temp_dir()
            .join("lune-demo-never-written")
            .exists());
    }
}
