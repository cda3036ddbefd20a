//! `lune experiment`: the reconstruction experiment of `docs/reconstruction.md`
//! (`lune_workbench::experiment`), with a progress bar.
//!
//! Three parts, each scored by `lune_workbench::metrics` (success = exact match of the edge
//! set for algorithms on the input points; topological success for CRWN, see the library):
//! 1. the synthetic sweep: shapes × `--eps` × `--noise` × algorithms × `--seeds` seeds
//!    (adaptive samples with jitter 0.3; noise along the normal, one point per sample) →
//!    `synthetic.csv`, `synthetic.md`, `synthetic.svg` (success rate against eps);
//! 2. the noisy sweep: the same shapes at `--noisy-eps` with each `--noisy` level → `noisy.csv`,
//!    `noisy.md` (skipped with `--noisy none`);
//! 3. the shapes with corners (square, star, the open zigzag) at each `--corners` spacing
//!    (a fraction of the shortest side; piecewise samples, every corner sampled) → `corners.csv`,
//!    `corners.md` (skipped with `--corners none`);
//! 4. thesis-style noise: the smooth shapes at `--noisy-eps`, `--per-sample` points per sample
//!    uniform in the disk of radius `--thesis-noise` × lfs → `thesis-noise.csv`,
//!    `thesis-noise.md` (skipped with `--thesis-noise none`);
//! 5. every `.ply` file under `--data` (recursively, sorted by path; default
//!    `../shared/curve-data/with-truth` when that folder exists; `--data none` skips it) →
//!    `curve-data.csv`, `curve-data.md`, `curve-data.svg`;
//! 6. `noisy-summary.md`: median Hausdorff / diagonal, median components and the instances more
//!    than 10% worse than `crwn-finite`, for the noisy parts (`experiment::noisy_summary`).
//!
//! The tables are printed on stdout. Timings in the CSV (`time_s`) vary between runs; every other
//! column is deterministic.

use std::fs;
use std::path::{Path, PathBuf};

use clap::Args;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use lune_workbench::experiment::{
    csv, markdown_table, noisy_summary, parse_algo, run_files, run_synthetic, svg_chart, Config,
    Row,
};
use lune_workbench::{NoiseKind, Shape};

/// The reference algorithm of `noisy-summary.md`'s "worse" counts.
const REFERENCE: &str = "crwn-finite";

use crate::error::CliError;
use crate::pipeline::{warn, with_stdout};

/// The default `--data` folder, relative to the current directory.
pub const DEFAULT_DATA: &str = "../shared/curve-data/with-truth";

/// Extra help for `lune experiment --help`.
pub const AFTER_HELP: &str = "\
WHAT IT WRITES (into --out)
  synthetic.csv synthetic.md synthetic.svg   shapes x eps x noise x algorithms x seeds
  noisy.csv noisy.md                         shapes at --noisy-eps x --noisy levels
  corners.csv corners.md                     square, star, zigzag x --corners spacings
  thesis-noise.csv thesis-noise.md           shapes at --noisy-eps, --per-sample points in a disk
  curve-data.csv curve-data.md curve-data.svg  every .ply under --data
  noisy-summary.md                           medians and worse-than-crwn counts, noisy parts

ALGORITHMS (--algos; default: cr-finite cr-infinite cr-clip crwn-finite crust nn-crust
  cons-crust rng gabriel curve curve-noisy)
  any label of the method table (cr-clip, crwn-infinite, emst, ...) or graph kind (beta=1.5);
  an unknown name lists every known one

EXAMPLES
  lune experiment --out docs/reconstruction                 # the docs' tables and charts
  lune experiment --out tiny --seeds 1 --shapes circle --eps 0.2 --noisy none --corners none \
    --thesis-noise none --data none
  lune experiment --shapes blob,rose --algos cr-finite,crust --eps 0.1,0.3,0.5";

/// Arguments of `lune experiment`.
#[derive(Debug, Clone, Args)]
pub struct ExperimentArgs {
    /// The folder to write into (created if missing; files of the same names are replaced).
    #[arg(long, default_value = "lune-experiment")]
    pub out: PathBuf,
    /// Seeds per cell.
    #[arg(long, default_value_t = 5)]
    pub seeds: u64,
    /// Sampling eps values of the synthetic sweep (comma-separated).
    #[arg(long, default_value = "0.1,0.2,0.3,0.4,0.5,0.7")]
    pub eps: String,
    /// Noise levels of the synthetic sweep (multiples of the local feature size).
    #[arg(long, default_value = "0")]
    pub noise: String,
    /// Shapes (default: the smooth closed shapes, spiral and arc).
    #[arg(long)]
    pub shapes: Option<String>,
    /// Algorithms, comma-separated labels (default: the standard comparison, listed below).
    #[arg(long)]
    pub algos: Option<String>,
    /// Noise levels of the noisy sweep, or `none`.
    #[arg(long, default_value = "0.05,0.1,0.2")]
    pub noisy: String,
    /// Sampling eps of the noisy sweep.
    #[arg(long, default_value_t = 0.2)]
    pub noisy_eps: f64,
    /// Spacings of the corner sweep (fractions of the shortest side), or `none`.
    #[arg(long, default_value = "0.1,0.2,0.3,0.5")]
    pub corners: String,
    /// Disk radius (multiple of lfs) of the thesis-style noise sweep, or `none`.
    #[arg(long, default_value = "0.1")]
    pub thesis_noise: String,
    /// Points per sample of the thesis-style noise sweep.
    #[arg(long, default_value_t = 3)]
    pub per_sample: usize,
    /// Folder of PLY files with truth, or `none` (default ../shared/curve-data/with-truth if it exists).
    #[arg(long)]
    pub data: Option<String>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

fn usage(m: impl std::fmt::Display) -> CliError {
    CliError::Usage(format!("experiment: {m}"))
}

fn numbers(option: &str, list: &str, min: f64) -> Result<Vec<f64>, CliError> {
    let v: Vec<f64> = list
        .split(',')
        .map(|s| {
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite() && *x >= min)
                .ok_or_else(|| usage(format!("{option}: `{}` is not a number >= {min}", s.trim())))
        })
        .collect::<Result<_, _>>()?;
    Ok(v)
}

/// The synthetic [`Config`] of the arguments (validated).
///
/// # Errors
/// A usage error: an unknown shape or algorithm, a bad number.
pub fn config(args: &ExperimentArgs) -> Result<Config, CliError> {
    let mut c = Config::default();
    if args.seeds == 0 || args.seeds > 10_000 {
        return Err(usage("--seeds: need 1 to 10000"));
    }
    c.seeds = args.seeds;
    c.eps = numbers("--eps", &args.eps, 0.0)?;
    if c.eps.iter().any(|&e| e <= 0.0 || e >= 2.0) {
        return Err(usage("--eps: every value in (0, 2)"));
    }
    c.noise = numbers("--noise", &args.noise, 0.0)?;
    if let Some(s) = &args.shapes {
        c.shapes = s.split(',').map(|s| s.trim().to_string()).collect();
    }
    for s in &c.shapes {
        let shape = Shape::named(s).map_err(usage)?;
        if !shape.is_smooth() {
            return Err(usage(format!(
                "shape `{s}` has corners or crossings: the sweep needs eps-samples (smooth shapes; \
                 the shapes with corners have their own part, --corners)"
            )));
        }
    }
    if let Some(a) = &args.algos {
        c.algos = a
            .split(',')
            .map(|s| {
                parse_algo(s.trim()).ok_or_else(|| {
                    usage(format!(
                        "unknown algorithm `{}` (known: {})",
                        s.trim(),
                        algo_names().join(", ")
                    ))
                })
            })
            .collect::<Result<_, _>>()?;
    }
    Ok(c)
}

/// Every name `--algos` accepts (besides `beta=B` forms): the method table's labels.
pub fn algo_names() -> Vec<String> {
    lune_workbench::experiment::algo_labels()
}

fn bar(quiet: bool, message: &'static str) -> ProgressBar {
    let target = if quiet {
        ProgressDrawTarget::hidden()
    } else {
        ProgressDrawTarget::stderr()
    };
    let pb = ProgressBar::with_draw_target(Some(0), target);
    if let Ok(style) =
        ProgressStyle::with_template("{msg:>10} [{bar:40}] {pos}/{len} {elapsed_precise} eta {eta}")
    {
        pb.set_style(style.progress_chars("=> "));
    }
    pb.set_message(message);
    pb
}

fn run_bar<T>(
    quiet: bool,
    message: &'static str,
    f: impl FnOnce(&mut dyn FnMut(usize, usize)) -> T,
) -> T {
    let pb = bar(quiet, message);
    let mut progress = |done: usize, total: usize| {
        pb.set_length(total as u64);
        pb.set_position(done as u64);
    };
    let r = f(&mut progress);
    pb.finish_and_clear();
    r
}

fn ply_files(dir: &Path, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
    for e in fs::read_dir(dir)? {
        let p = e?.path();
        if p.is_dir() {
            ply_files(&p, out)?;
        } else if p.extension().is_some_and(|x| x == "ply") {
            out.push(p);
        }
    }
    Ok(())
}

fn write(dir: &Path, name: &str, text: &str) -> Result<(), CliError> {
    let path = dir.join(name);
    fs::write(&path, text).map_err(|e| {
        CliError::Output(std::io::Error::new(
            e.kind(),
            format!("{}: {e}", path.display()),
        ))
    })
}

fn write_set(
    dir: &Path,
    stem: &str,
    rows: &[Row],
    chart: Option<&str>,
) -> Result<String, CliError> {
    write(dir, &format!("{stem}.csv"), &csv(rows))?;
    let table = markdown_table(rows);
    write(dir, &format!("{stem}.md"), &table)?;
    if let Some(title) = chart {
        write(dir, &format!("{stem}.svg"), &svg_chart(rows, title))?;
    }
    Ok(table)
}

/// Runs `lune experiment`.
///
/// # Errors
/// A usage error for bad options (before anything runs); [`CliError::Output`] if a file or stdout
/// cannot be written.
pub fn run(args: &ExperimentArgs) -> Result<(), CliError> {
    let config = config(args)?;
    let noisy_levels = if args.noisy == "none" {
        Vec::new()
    } else {
        numbers("--noisy", &args.noisy, 0.0)?
    };
    if !(args.noisy_eps > 0.0 && args.noisy_eps < 2.0) {
        return Err(usage("--noisy-eps: need a value in (0, 2)"));
    }
    let corner_levels = if args.corners == "none" {
        Vec::new()
    } else {
        numbers("--corners", &args.corners, 0.0)?
    };
    if corner_levels.iter().any(|&e| e <= 0.0 || e >= 2.0) {
        return Err(usage("--corners: every value in (0, 2)"));
    }
    let thesis_level = if args.thesis_noise == "none" {
        None
    } else {
        let v = numbers("--thesis-noise", &args.thesis_noise, 0.0)?;
        match v[..] {
            [d] if d > 0.0 => Some(d),
            _ => return Err(usage("--thesis-noise: one value > 0, or none")),
        }
    };
    if !(1..=100).contains(&args.per_sample) {
        return Err(usage("--per-sample: need 1 to 100"));
    }
    let data: Option<PathBuf> = match args.data.as_deref() {
        Some("none") => None,
        Some(d) => {
            let p = PathBuf::from(d);
            if !p.is_dir() {
                return Err(usage(format!("--data {d}: not a folder")));
            }
            Some(p)
        }
        None => Some(PathBuf::from(DEFAULT_DATA)).filter(|p| p.is_dir()),
    };
    let mut files = Vec::new();
    if let Some(d) = &data {
        let mut paths = Vec::new();
        ply_files(d, &mut paths).map_err(|e| usage(format!("--data {}: {e}", d.display())))?;
        paths.sort();
        for p in paths {
            let text = fs::read_to_string(&p)
                .map_err(|e| usage(format!("cannot read {}: {e}", p.display())))?;
            files.push((p.display().to_string(), text));
        }
    }
    fs::create_dir_all(&args.out).map_err(|e| {
        CliError::Output(std::io::Error::new(
            e.kind(),
            format!("{}: {e}", args.out.display()),
        ))
    })?;

    let mut report = String::new();
    let mut summary = String::from(
        "Median Hausdorff distance / bbox diagonal (H), median output components (comp), and\n\
         instances more than 10% worse than crwn-finite (worse), per noise level.\n\n",
    );
    let rows = run_bar(args.quiet, "synthetic", |p| run_synthetic(&config, p)).map_err(usage)?;
    let table = write_set(
        &args.out,
        "synthetic",
        &rows,
        Some("Exact reconstructions, synthetic smooth curves"),
    )?;
    report += &format!("## synthetic ({} runs)\n\n{table}\n", rows.len());

    if !noisy_levels.is_empty() {
        let noisy = Config {
            eps: vec![args.noisy_eps],
            noise: noisy_levels,
            ..config.clone()
        };
        let rows = run_bar(args.quiet, "noisy", |p| run_synthetic(&noisy, p)).map_err(usage)?;
        let table = write_set(&args.out, "noisy", &rows, None)?;
        report += &format!("## noisy ({} runs)\n\n{table}\n", rows.len());
        summary += "## Synthetic, normal noise, one point per sample (noisy.csv)\n\n";
        summary += &noisy_summary(&rows, REFERENCE);
    }

    if !corner_levels.is_empty() {
        let corners = Config {
            shapes: Shape::with_corners()
                .iter()
                .map(|s| s.to_string())
                .collect(),
            eps: corner_levels,
            noise: vec![0.0],
            ..config.clone()
        };
        let rows = run_bar(args.quiet, "corners", |p| run_synthetic(&corners, p)).map_err(usage)?;
        let table = write_set(&args.out, "corners", &rows, None)?;
        report += &format!("## corners ({} runs)\n\n{table}\n", rows.len());
    }

    if let Some(d) = thesis_level {
        let thesis = Config {
            eps: vec![args.noisy_eps],
            noise: vec![d],
            per_sample: args.per_sample,
            noise_kind: NoiseKind::Disk,
            ..config.clone()
        };
        let rows = run_bar(args.quiet, "thesis", |p| run_synthetic(&thesis, p)).map_err(usage)?;
        let table = write_set(&args.out, "thesis-noise", &rows, None)?;
        report += &format!("## thesis-noise ({} runs)\n\n{table}\n", rows.len());
        summary += &format!(
            "\n## Synthetic, thesis noise: {} points per sample in the disk of radius {d} lfs (thesis-noise.csv)\n\n",
            args.per_sample
        );
        summary += &noisy_summary(&rows, REFERENCE);
    }

    if !files.is_empty() {
        let (rows, errors) = run_bar(args.quiet, "curve-data", |p| {
            run_files(&files, &config.algos, p)
        });
        for e in errors {
            warn(&e);
        }
        let table = write_set(
            &args.out,
            "curve-data",
            &rows,
            Some("Exact reconstructions, curve-data (clean)"),
        )?;
        report += &format!("## curve-data ({} runs)\n\n{table}\n", rows.len());
        if rows.iter().any(|r| r.noise > 0.0) {
            summary += "\n## curve-data noisy files (distances to the noisy truth polygon)\n\n";
            summary += &noisy_summary(&rows, REFERENCE);
        }
    }
    write(&args.out, "noisy-summary.md", &summary)?;
    with_stdout(|w| w.write_all(report.as_bytes()))
}
