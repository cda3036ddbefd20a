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

use crate::compare::{compare, panel_svg, render_svg, Comparison, Verdict};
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
    /// annulus, square, star, zigzag, figure-eight.
    #[arg(long, default_value = "blob")]
    pub shape: String,
    /// Sampling density: an eps-sample (every curve point within eps times the local feature
    /// size of a sample; smaller is denser). Shapes with corners (square, star, zigzag) are
    /// sampled piecewise instead: every corner, and steps of at most eps x the shortest side;
    /// figure-eight evenly at eps x the median local feature size. The header says which.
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

/// How the clean sample was drawn, for the header.
#[derive(Debug, Clone, PartialEq)]
pub enum Sampling {
    /// A smooth shape: an eps-sample (`Prepared::adaptive`).
    Eps(f64),
    /// A shape with corners: `Prepared::piecewise` at `spacing` = eps × the shortest side,
    /// every corner a sample (no eps-sample exists: the local feature size vanishes at a corner).
    Piecewise {
        /// The `--eps` value.
        eps: f64,
        /// The arc-length spacing, data units.
        spacing: f64,
    },
    /// A smooth shape with a crossing (figure-eight): evenly spaced in arc length at `spacing` =
    /// eps × the median local feature size (the crossing has none).
    Uniform {
        /// The `--eps` value.
        eps: f64,
        /// The arc-length spacing, data units.
        spacing: f64,
    },
}

impl Sampling {
    /// The header's words: how the `n` samples were drawn.
    pub fn describe(&self, n: usize) -> String {
        match *self {
            Sampling::Eps(eps) => format!("{n} samples, an eps-sample with eps = {eps}"),
            Sampling::Piecewise { eps, spacing } => format!(
                "{n} samples, piecewise uniform: spacing {spacing:.3} = {eps} x the shortest side, \
                 every corner a sample (corners have no eps-sample)"
            ),
            Sampling::Uniform { eps, spacing } => format!(
                "{n} samples, uniform in arc length: spacing {spacing:.3} = {eps} x the median \
                 local feature size (the crossing has no eps-sample)"
            ),
        }
    }
}

/// The median of the local feature size along every component (100 points each).
fn median_lfs(p: &lune_workbench::sample::Prepared) -> f64 {
    let mut v: Vec<f64> = (0..p.shape().components.len())
        .flat_map(|c| (0..100).map(move |k| (c, (f64::from(k) + 0.5) / 100.0)))
        .map(|(c, t)| p.lfs(c, t))
        .filter(|f| f.is_finite() && *f > 0.0)
        .collect();
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or_else(|| p.length())
}

/// The samples of the demo: a clean sample (an eps-sample of a smooth shape, a piecewise
/// sample of a shape with corners, see [`Sampling`]) and its noisy copy.
///
/// # Errors
/// An unknown shape or a parameter the samplers refuse (usage error).
pub fn samples(args: &DemoArgs) -> Result<(Shape, Sampling, Sample, Sample), CliError> {
    let shape = Shape::named(&args.shape).map_err(sample_error)?;
    let prepared = shape.prepare();
    let (sampling, clean) = if shape.is_smooth() {
        (
            Sampling::Eps(args.eps),
            prepared.adaptive(args.eps, 0.0, args.seed),
        )
    } else if Shape::with_corners().contains(&shape.name.as_str()) {
        let spacing = args.eps * prepared.shortest_piece();
        (
            Sampling::Piecewise {
                eps: args.eps,
                spacing,
            },
            prepared.piecewise(spacing, 0.0, args.seed),
        )
    } else {
        let spacing = args.eps * median_lfs(&prepared);
        let n = (prepared.length() / spacing).ceil();
        (
            Sampling::Uniform {
                eps: args.eps,
                spacing,
            },
            prepared.uniform(n.clamp(8.0, 5000.0) as usize, 0.0, args.seed),
        )
    };
    let clean = clean.map_err(sample_error)?;
    let noise = Noise {
        factor: args.noise * args.eps,
        per_sample: args.per_sample,
        kind: NoiseKind::Disk,
        outliers: 0,
    };
    let noisy = prepared
        .noisy(&clean, &noise, args.seed.wrapping_add(1))
        .map_err(sample_error)?;
    Ok((shape, sampling, clean, noisy))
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

/// One scored reconstruction: its panel's kind, the evaluation against the truth, and the
/// panel's own component counts (the table's numbers: one source for both).
#[derive(Debug, Clone)]
pub struct Score {
    /// The panel's kind.
    pub kind: String,
    /// Edge scores and distances against the truth.
    pub eval: Evaluation,
    /// Connected components of the panel (isolated points count), as in the table.
    pub components: usize,
    /// How many of them are isolated points.
    pub isolated: usize,
    /// The panel's largest degree.
    pub max_degree: usize,
}

/// Scores of each reconstruction panel against the truth.
fn scores(c: &Comparison, truth: &Sample, kinds: &[&str]) -> Vec<Score> {
    let (curve_pts, curve_edges) = lune_workbench::metrics::curve_polyline(&truth.curve);
    c.panels
        .iter()
        .filter(|p| kinds.contains(&p.kind.to_string().as_str()))
        .map(|p| {
            let pts = p.points.as_deref().unwrap_or(&c.points);
            let eval = if p.points.is_none() && !truth.edges.is_empty() {
                evaluate(pts, &edges_usize(&p.edges), &truth.points, &truth.edges)
            } else {
                evaluate(pts, &edges_usize(&p.edges), &curve_pts, &curve_edges)
            };
            Score {
                kind: p.kind.to_string(),
                eval,
                components: p.components,
                isolated: p.isolated,
                max_degree: p.max_degree,
            }
        })
        .collect()
}

fn score_line(sc: &Score) -> String {
    let mut s = format!("{:<20}", sc.kind);
    if let Some(e) = sc.eval.edges {
        let _ = write!(
            s,
            " exact match: {:<3}  precision {:.3}  recall {:.3}",
            if e.exact { "yes" } else { "no" },
            e.precision,
            e.recall
        );
    }
    if let Some(d) = sc.eval.distances {
        let _ = write!(s, "  Hausdorff/diagonal {:.4}", d.hausdorff);
    }
    let _ = write!(
        s,
        "  components {} ({} isolated points)  max degree {}",
        sc.components, sc.isolated, sc.max_degree
    );
    s
}

/// The summary `lune demo` prints: the header, the table of every panel, the hierarchy
/// verdicts and the scores.
fn summary(
    header: &str,
    comparisons: [(&Comparison, &str); 2],
    clean_scores: &[Score],
    noisy_scores: &[Score],
) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "lune demo: {header}");
    let _ = writeln!(
        out,
        "  {:<20} {:>6} {:>12} {:>6} {:>5} {:>5} {:>9}",
        "graph", "edges", "length", "comps", "isol", "maxd", "ms"
    );
    for (c, label) in comparisons {
        let _ = writeln!(out, "  -- {label} ({} points)", c.points.len());
        for p in &c.panels {
            let _ = writeln!(
                out,
                "  {:<20} {:>6} {:>12.4} {:>6} {:>5} {:>5} {:>9.3}",
                p.kind.to_string(),
                p.edges.len(),
                p.total_length,
                p.components,
                p.isolated,
                p.max_degree,
                p.time.as_secs_f64() * 1e3
            );
        }
        let bugs = c
            .hierarchy
            .iter()
            .filter(|i| i.verdict() == Verdict::Bug)
            .count();
        let ties: Vec<String> = c
            .hierarchy
            .iter()
            .filter(|i| i.verdict() == Verdict::Tie)
            .map(|i| format!("{} ⊆ {} ({} tied edges)", i.sub, i.sup, i.missing))
            .collect();
        let _ = writeln!(
            out,
            "  hierarchy: {} inclusions checked, {}",
            c.hierarchy.len(),
            if bugs == 0 {
                "all theorems hold".to_string()
            } else {
                format!("{bugs} FAIL (a bug, please report)")
            }
        );
        if !ties.is_empty() {
            let _ = writeln!(
                out,
                "  note: not a theorem under ties, and broken by ties here (expected): {}",
                ties.join(", ")
            );
        }
    }
    out.push_str("  reconstruction, clean sample against its true edges:\n");
    for sc in clean_scores {
        let _ = writeln!(out, "    {}", score_line(sc));
    }
    out.push_str("  reconstruction, noisy sample against the true curve:\n");
    for sc in noisy_scores {
        let _ = writeln!(out, "    {}", score_line(sc));
    }
    out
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
    let (shape, sampling, clean, noisy) = samples(args)?;
    let clean_cmp = comparison_of(&clean.points, CLEAN_GRAPHS)?;
    let noisy_cmp = comparison_of(&noisy.points, NOISY_GRAPHS)?;
    let clean_scores = scores(&clean_cmp, &clean, CLEAN_SCORED);
    let noisy_scores = scores(&noisy_cmp, &noisy, NOISY_SCORED);

    // Build everything in memory first: nothing is half-written on an error above.
    let clean_title = format!(
        "{}: {}, seed {}",
        shape.name,
        sampling.describe(clean.points.len()),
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
    for sc in &clean_scores {
        let _ = writeln!(html, "{}", lune_io::svg::escape(&score_line(sc)));
    }
    html.push_str("</pre>\n<h2>Noisy sample</h2>\n");
    html.push_str(&noisy_svg);
    html.push_str("<h3>Reconstruction against the true curve</h3>\n<pre>");
    for sc in &noisy_scores {
        let _ = writeln!(html, "{}", lune_io::svg::escape(&score_line(sc)));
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

    print!(
        "{}",
        summary(
            &clean_title,
            [(&clean_cmp, "clean"), (&noisy_cmp, "noisy")],
            &clean_scores,
            &noisy_scores
        )
    );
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

    /// Issue 17 item 6: `--shape square` drew 2000 points under "eps = 0.2"; it now takes the
    /// piecewise sample the experiment's corner part takes, and says so.
    #[test]
    fn corner_shapes_get_a_readable_piecewise_sample_and_an_honest_header() {
        let mut a = args(PathBuf::from("unused"));
        a.shape = "square".into();
        let (_, sampling, clean, _) = samples(&a).expect("samples");
        // Side 2, spacing 0.2 x 2: five steps per side, the four corners among them.
        assert_eq!(clean.points.len(), 20);
        for c in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            assert!(clean.points.contains(&Point::new(c.0, c.1)), "corner {c:?}");
        }
        let header = sampling.describe(clean.points.len());
        assert!(
            header.contains("piecewise") && !header.contains("eps-sample with"),
            "{header}"
        );
        a.shape = "figure-eight".into();
        let (_, sampling, clean, _) = samples(&a).expect("samples");
        assert!(
            (50..500).contains(&clean.points.len()),
            "{}",
            clean.points.len()
        );
        assert!(sampling
            .describe(clean.points.len())
            .contains("uniform in arc length"));
        a.shape = "blob".into();
        let (_, sampling, _, _) = samples(&a).expect("samples");
        assert_eq!(sampling, Sampling::Eps(0.2));
    }

    /// Issue 17 item 6: the noisy square's CR had 214 components in the table and 185 in the
    /// scoring block (isolated points counted in one, not the other). Both now read the panel.
    #[test]
    fn the_table_and_the_scoring_block_count_components_alike() {
        let mut a = args(PathBuf::from("unused"));
        // The default square: its conservative crust leaves 3 corners isolated.
        a.shape = "square".into();
        let (_, _, clean, noisy) = samples(&a).expect("samples");
        let clean_cmp = comparison_of(&clean.points, CLEAN_GRAPHS).expect("clean");
        let noisy_cmp = comparison_of(&noisy.points, NOISY_GRAPHS).expect("noisy");
        let cs = scores(&clean_cmp, &clean, CLEAN_SCORED);
        let ns = scores(&noisy_cmp, &noisy, NOISY_SCORED);
        let text = summary(
            "t",
            [(&clean_cmp, "clean"), (&noisy_cmp, "noisy")],
            &cs,
            &ns,
        );
        let (tables, scored) = text
            .split_once("  reconstruction, clean")
            .expect("two blocks");
        let (clean_table, noisy_table) = tables.split_once("  -- noisy").expect("two tables");
        let (clean_scores, noisy_scores) = scored
            .split_once("  reconstruction, noisy")
            .expect("two score blocks");
        let mut isolated_seen = false;
        for (table, block) in [(clean_table, clean_scores), (noisy_table, noisy_scores)] {
            for line in block.lines().filter(|l| l.contains("components ")) {
                let kind = line.split_whitespace().next().expect("kind");
                let after = &line[line.find("components ").expect("components") + 11..];
                let mut it = after
                    .split(|c: char| !c.is_ascii_digit())
                    .filter(|t| !t.is_empty());
                let (comps, isol): (usize, usize) = (
                    it.next().expect("n").parse().expect("n"),
                    it.next().expect("isolated").parse().expect("isolated"),
                );
                let row: Vec<&str> = table
                    .lines()
                    .find(|l| l.split_whitespace().next() == Some(kind))
                    .expect("the kind's table row")
                    .split_whitespace()
                    .collect();
                assert_eq!(
                    (row[3].parse::<usize>().ok(), row[4].parse::<usize>().ok()),
                    (Some(comps), Some(isol)),
                    "{kind}: table {row:?}, scores {line}"
                );
                isolated_seen |= isol > 0;
            }
        }
        assert!(
            isolated_seen,
            "the case where the two counts used to differ:\n{text}"
        );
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
