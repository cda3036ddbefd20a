//! `lune experiment`: the reconstruction experiment of `docs/reconstruction.md`
//! (`lune_workbench::experiment`), with a progress bar.
//!
//! Its parts, each scored by `lune_workbench::metrics` (success = exact match of the edge
//! set for algorithms on the input points; topological success for CRWN, see the library):
//! 1. the synthetic sweep: shapes × `--eps` × `--noise` × algorithms × `--seeds` seeds
//!    (adaptive samples with jitter 0.3; noise along the normal, one point per sample) →
//!    `synthetic.csv`, `synthetic.md`, `synthetic.svg` (exact-match rate against eps, one small
//!    plot per method on the input points) and `synthetic-topological.svg` (the same for the
//!    methods scored topologically; skipped with `--eps none`);
//! 2. the noisy sweep: the same shapes at `--noisy-eps` with each `--noisy` level → `noisy.csv`,
//!    `noisy.md`, `noisy.svg`, `noisy-topological.svg` (against the noise level; skipped with
//!    `--noisy none`);
//! 3. the shapes with corners (square, star, the open zigzag) at each `--corners` spacing
//!    (a fraction of the shortest side; piecewise samples, every corner sampled) → `corners.csv`,
//!    `corners.md`, `corners.svg`, `corners-topological.svg` (skipped with `--corners none`);
//! 4. thesis-style noise: the smooth shapes at `--noisy-eps`, `--per-sample` points per sample
//!    uniform in the disk of radius `--thesis-noise` × lfs → `thesis-noise.csv`,
//!    `thesis-noise.md` (skipped with `--thesis-noise none`);
//! 5. every `.ply` file under `--data` (recursively, sorted by path) → `curve-data.csv`,
//!    `curve-data.md`, `curve-data.svg`, `curve-data-topological.svg`. Without `--data`, the
//!    folder is `$LUNE_CURVE_DATA` if set, else the first that exists of
//!    `../shared/curve-data/with-truth` (from the current folder), the repository's
//!    `shared/curve-data/with-truth` (as found when lune was built, then beside the
//!    executable's `target/`); when none does, stderr says that the part is skipped and
//!    what was tried. `--data none` skips it (and says so);
//! 6. with `--heldout tuning|test`: the held-out families of issue 20 (`lune_workbench::heldout`)
//!    in that half, restricted to `--heldout-families` → `heldout-HALF.csv`, `heldout-HALF.md`
//!    (one table per family; `[ends right]` counts for open truths);
//! 7. `noisy-summary.md`: median Hausdorff / diagonal, median components and the instances more
//!    than 10% worse than `crwn-finite`, for the noisy parts (`experiment::noisy_summary`).
//!
//! The tables are printed on stdout, nothing else. On stderr: the progress of each part (a bar
//! on a terminal, else a plain line at every tenth; none with `--quiet`), which curve-data
//! folder is read or why that part is skipped, and the folder and files written. Timings in
//! the CSV (`time_s`) vary between runs; every other column is deterministic.

use std::fs;
use std::path::{Path, PathBuf};

use clap::Args;
use std::io::IsTerminal as _;
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use lune_workbench::experiment::{
    charts, csv, markdown_table, noisy_summary, parse_algo, run_files, run_synthetic, Algo, Config,
    External, Row,
};
use lune_workbench::heldout::{self, Half, FAMILIES};
use lune_workbench::{NoiseKind, Shape};

/// The reference algorithm of `noisy-summary.md`'s "worse" counts.
const REFERENCE: &str = "crwn-finite";

use crate::error::CliError;
use crate::pipeline::{warn, with_stdout};

/// The first default `--data` folder, relative to the current directory.
pub const DEFAULT_DATA: &str = "../shared/curve-data/with-truth";
/// The environment variable that names the curve-data folder when `--data` is not given.
pub const DATA_ENV: &str = "LUNE_CURVE_DATA";
/// The repository's curve-data folder as found when lune was built.
const BUILT_DATA: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../../shared/curve-data/with-truth"
);

/// Extra help for `lune experiment --help`.
pub const AFTER_HELP: &str = "\
WHAT IT WRITES (into --out)
  synthetic.csv .md .svg -topological.svg   shapes x eps x noise x algorithms x seeds
  noisy.csv .md .svg -topological.svg       shapes at --noisy-eps x --noisy levels
  corners.csv .md .svg -topological.svg     square, star, zigzag x --corners spacings
  thesis-noise.csv .md                      shapes at --noisy-eps, --per-sample points in a disk
  curve-data.csv .md .svg -topological.svg  every .ply under --data
  noisy-summary.md                          medians and worse-than-crwn counts, noisy parts
  heldout-HALF.csv .md                      with --heldout tuning|test: the held-out families
  Tables: success rate, mean F1 (outputs on the input points only), median Hausdorff /
  diagonal. Charts: one small plot per method; X.svg exact match, X-topological.svg the
  methods scored topologically (new points, or no edge truth).

CURVE DATA (without --data)
  $LUNE_CURVE_DATA, else the first folder that exists of ../shared/curve-data/with-truth
  (from the current folder), the repository's shared/curve-data/with-truth; if none, stderr
  says the part is skipped and what was tried

ALGORITHMS (--algos; default: cr-finite cr-infinite cr-clip crwn-finite crust nn-crust
  cons-crust rng gabriel curve curve-noisy)
  any label of the method table (cr-clip, crwn-infinite, emst, ...) or graph kind (beta=1.5);
  an unknown name lists every known one

EXAMPLES
  lune experiment --out docs/reconstruction                 # the docs' tables and charts
  lune experiment --out tiny --seeds 1 --shapes circle --eps 0.2 --noisy none --corners none \
    --thesis-noise none --data none
  lune experiment --shapes blob,rose --algos cr-finite,crust --eps 0.1,0.3,0.5
  lune experiment --algos crust --external 'nng=lune graph nng - --format edges'

HELD-OUT FAMILIES (--heldout tuning|test, --heldout-families LIST; issue 20)
  smooth arc spiral star noisy multi density crossing t-junction, each split into a tuning
  half (seeds 0-7, its shape parameters) and a test half (seeds 1000-1007, other
  parameters): choose a method's constants on the tuning half, run the test half to report.
  Tables: successes per level; [ends right] for open truths. docs/reconstruction.md
  lune experiment --out held --heldout tuning --heldout-families arc,star \
    --algos crust,curve,curve-closing --noisy none --corners none --thesis-noise none --data none

EXTERNAL METHODS (--external NAME=COMMAND, run by sh -c, --external-timeout seconds)
  in: `x y` lines on stdin, and the same in the file $LUNE_POINTS
  out: `i j` lines (edges on the input points), or `points N`, N `x y` lines, then edges on
  them; a non-zero exit, a timeout or a bad line is a failed run (stderr says why)";

/// Arguments of `lune experiment`.
#[derive(Debug, Clone, Args)]
pub struct ExperimentArgs {
    /// The folder to write into (created if missing; files of the same names are replaced).
    #[arg(long, default_value = "lune-experiment")]
    pub out: PathBuf,
    /// Seeds per cell.
    #[arg(long, default_value_t = 5)]
    pub seeds: u64,
    /// Sampling eps values of the synthetic sweep (comma-separated), or `none`.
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
    /// Folder of PLY files with truth, or `none` (default: $LUNE_CURVE_DATA, else the
    /// repository's shared/curve-data/with-truth, see below).
    #[arg(long)]
    pub data: Option<String>,
    /// No progress on stderr (the notes on the curve-data folder and the files written stay).
    #[arg(long)]
    pub quiet: bool,
    /// An external command as one more method, `NAME=COMMAND` (repeatable): it gets the points
    /// as `x y` lines on stdin and in the file `$LUNE_POINTS`, and prints `i j` edge lines
    /// (or `points N`, N `x y` lines, then edges on them). See docs/reconstruction.md.
    #[arg(long, value_name = "NAME=COMMAND")]
    pub external: Vec<String>,
    /// Seconds one run of an `--external` command may take (then it is killed and the run
    /// counts as a failure).
    #[arg(long, default_value_t = 60.0)]
    pub external_timeout: f64,
    /// The held-out families (issue 20) of one half, `tuning` or `test`, or `none`: every
    /// method on the families the methods were not tuned on → `heldout-HALF.csv`, `.md`.
    #[arg(long, default_value = "none", value_name = "tuning|test|none")]
    pub heldout: String,
    /// The held-out families to run (comma-separated; default: all of them, listed below).
    #[arg(long, value_name = "FAMILIES")]
    pub heldout_families: Option<String>,
}

/// `--heldout` and `--heldout-families`, validated: the half and the families (empty = all).
fn heldout_part(args: &ExperimentArgs) -> Result<Option<(Half, Vec<&'static str>)>, CliError> {
    let half = match args.heldout.as_str() {
        "none" => {
            if args.heldout_families.is_some() {
                return Err(usage("--heldout-families needs --heldout tuning|test"));
            }
            return Ok(None);
        }
        "tuning" | "tune" => Half::Tuning,
        "test" => Half::Test,
        other => {
            return Err(usage(format!(
                "--heldout: `{other}` is not one of tuning, test, none"
            )))
        }
    };
    let mut families = Vec::new();
    if let Some(list) = &args.heldout_families {
        for f in list.split(',').map(str::trim) {
            let name = FAMILIES.iter().find(|&&k| k == f).ok_or_else(|| {
                usage(format!(
                    "--heldout-families: unknown family `{f}` (known: {})",
                    FAMILIES.join(", ")
                ))
            })?;
            families.push(*name);
        }
    }
    Ok(Some((half, families)))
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
    c.eps = if args.eps == "none" {
        Vec::new()
    } else {
        numbers("--eps", &args.eps, 0.0)?
    };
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
    if !(args.external_timeout > 0.0 && args.external_timeout <= 86_400.0) {
        return Err(usage("--external-timeout: need seconds in (0, 86400]"));
    }
    let timeout = std::time::Duration::from_secs_f64(args.external_timeout);
    for e in &args.external {
        let x = External::parse(e, timeout).map_err(|m| usage(format!("--external {m}")))?;
        if c.algos.iter().any(|a| a.label() == x.name) {
            return Err(usage(format!(
                "--external {e}: the name `{}` is taken by another method",
                x.name
            )));
        }
        c.algos.push(Algo::External(x));
    }
    Ok(c)
}

/// Every name `--algos` accepts (besides `beta=B` forms): the method table's labels.
pub fn algo_names() -> Vec<String> {
    lune_workbench::experiment::algo_labels()
}

/// How a part's progress is shown on stderr.
enum Progress {
    /// `--quiet`.
    Hidden,
    /// A terminal: an indicatif bar, cleared at the end.
    Bar(ProgressBar),
    /// Not a terminal (a log, CI): a plain line at every tenth of the part.
    Lines {
        part: &'static str,
        start: Instant,
        shown: usize,
    },
}

impl Progress {
    fn new(quiet: bool, part: &'static str) -> Progress {
        if quiet {
            return Progress::Hidden;
        }
        if !std::io::stderr().is_terminal() {
            return Progress::Lines {
                part,
                start: Instant::now(),
                shown: 0,
            };
        }
        let pb = ProgressBar::with_draw_target(Some(0), ProgressDrawTarget::stderr());
        if let Ok(style) = ProgressStyle::with_template(
            "{msg:>10} [{bar:40}] {pos}/{len} {elapsed_precise} eta {eta}",
        ) {
            pb.set_style(style.progress_chars("=> "));
        }
        pb.set_message(part);
        Progress::Bar(pb)
    }

    fn update(&mut self, done: usize, total: usize) {
        match self {
            Progress::Hidden => {}
            Progress::Bar(pb) => {
                pb.set_length(total as u64);
                pb.set_position(done as u64);
            }
            Progress::Lines { part, start, shown } => {
                let tenth = (done * 10).checked_div(total).unwrap_or(10);
                if tenth > *shown || done == total {
                    if *shown == 10 {
                        return;
                    }
                    *shown = tenth.min(10);
                    warn(&format!(
                        "experiment: {part} {done}/{total} ({}%), {:.1} s",
                        (done * 100).checked_div(total).unwrap_or(100),
                        start.elapsed().as_secs_f64()
                    ));
                }
            }
        }
    }

    fn finish(self) {
        if let Progress::Bar(pb) = self {
            pb.finish_and_clear();
        }
    }
}

fn run_bar<T>(
    quiet: bool,
    message: &'static str,
    f: impl FnOnce(&mut dyn FnMut(usize, usize)) -> T,
) -> T {
    let mut progress = Progress::new(quiet, message);
    let r = f(&mut |done: usize, total: usize| progress.update(done, total));
    progress.finish();
    r
}

/// Where the curve-data part reads from: a folder, or why it is skipped.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum DataSource {
    /// Read every `.ply` under this folder.
    Folder(PathBuf),
    /// Skipped; the reason, for stderr.
    Skipped(String),
}

/// The default curve-data folders, in the order they are tried: relative to the current
/// folder, the repository's as found at build time, and beside the executable's `target/`.
pub fn default_data_candidates() -> Vec<PathBuf> {
    let mut v = vec![PathBuf::from(DEFAULT_DATA), PathBuf::from(BUILT_DATA)];
    // target/{debug,release}/lune → the repository → its sibling shared/.
    if let Some(repo) = std::env::current_exe()
        .ok()
        .and_then(|e| e.parent()?.parent()?.parent().map(Path::to_path_buf))
    {
        v.push(repo.join("../shared/curve-data/with-truth"));
    }
    v
}

/// The curve-data source: `--data` if given, else `$LUNE_CURVE_DATA` (`env`), else the first
/// of `candidates` that is a folder.
///
/// # Errors
/// A usage error when `--data` or the variable names something that is not a folder.
pub fn data_source(
    arg: Option<&str>,
    env: Option<&str>,
    candidates: &[PathBuf],
) -> Result<DataSource, CliError> {
    // `what` is the option as typed: `--data DIR` or `LUNE_CURVE_DATA=DIR`.
    let given = |d: &str, what: String| -> Result<DataSource, CliError> {
        if d == "none" {
            return Ok(DataSource::Skipped(what));
        }
        let p = PathBuf::from(d);
        if p.is_dir() {
            Ok(DataSource::Folder(p))
        } else {
            Err(usage(format!("{what}: not a folder")))
        }
    };
    if let Some(d) = arg {
        return given(d, format!("--data {d}"));
    }
    if let Some(d) = env.filter(|d| !d.is_empty()) {
        return given(d, format!("{DATA_ENV}={d}"));
    }
    match candidates.iter().find(|p| p.is_dir()) {
        // The shortest spelling of the folder for the messages (`a/b/../c` → `a/c`).
        Some(p) => Ok(DataSource::Folder(
            fs::canonicalize(p).unwrap_or_else(|_| p.clone()),
        )),
        None => Ok(DataSource::Skipped(format!(
            "no curve-data folder found (tried {}); give --data DIR or set {DATA_ENV}",
            candidates
                .iter()
                .map(|p| p.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ))),
    }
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
    written: &mut Vec<String>,
) -> Result<String, CliError> {
    let mut put = |name: String, text: &str| -> Result<(), CliError> {
        write(dir, &name, text)?;
        written.push(name);
        Ok(())
    };
    put(format!("{stem}.csv"), &csv(rows))?;
    warn_failures(stem, rows);
    let table = markdown_table(rows);
    put(format!("{stem}.md"), &table)?;
    if let Some(what) = chart {
        for c in charts(rows, what) {
            put(format!("{stem}{}.svg", c.suffix), &c.svg)?;
        }
    }
    Ok(table)
}

/// Says on stderr, per method, how many runs of a part failed and why the first did (an
/// external command's exit status, timeout or bad output; a method's error).
fn warn_failures(part: &str, rows: &[Row]) {
    let mut seen: Vec<&str> = Vec::new();
    for r in rows {
        if r.failure.is_some() && !seen.contains(&r.algo.as_str()) {
            seen.push(&r.algo);
        }
    }
    for a in seen {
        let of: Vec<&Row> = rows.iter().filter(|r| r.algo == a).collect();
        let failed: Vec<&&Row> = of.iter().filter(|r| r.failure.is_some()).collect();
        let first = failed[0];
        warn(&format!(
            "experiment: {part}: {a} failed on {} of {} runs (first: {} eps {} noise {} seed {}: {})",
            failed.len(),
            of.len(),
            first.source,
            first.eps,
            first.noise,
            first.seed,
            first.failure.as_deref().unwrap_or("")
        ));
    }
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
    let held_part = heldout_part(args)?;
    let env = std::env::var(DATA_ENV).ok();
    let data = match data_source(
        args.data.as_deref(),
        env.as_deref(),
        &default_data_candidates(),
    )? {
        DataSource::Folder(p) => Some(p),
        DataSource::Skipped(why) => {
            warn(&format!(
                "experiment: the curve-data part is skipped: {why}"
            ));
            None
        }
    };
    let mut files = Vec::new();
    if let Some(d) = &data {
        let mut paths = Vec::new();
        ply_files(d, &mut paths).map_err(|e| usage(format!("--data {}: {e}", d.display())))?;
        paths.sort();
        if paths.is_empty() {
            warn(&format!(
                "experiment: the curve-data part is skipped: no .ply file under {}",
                d.display()
            ));
        } else {
            warn(&format!(
                "experiment: curve-data: {} .ply files under {}",
                paths.len(),
                d.display()
            ));
        }
        for p in paths {
            // Bytes, not text: a binary PLY is read like an ASCII one (and a bad file of
            // either kind is skipped with a warning, below).
            let bytes =
                fs::read(&p).map_err(|e| usage(format!("cannot read {}: {e}", p.display())))?;
            files.push((p.display().to_string(), bytes));
        }
    }
    fs::create_dir_all(&args.out).map_err(|e| {
        CliError::Output(std::io::Error::new(
            e.kind(),
            format!("{}: {e}", args.out.display()),
        ))
    })?;

    let mut report = String::new();
    let mut written = Vec::new();
    let mut summary = String::from(
        "Median Hausdorff distance / bbox diagonal (H), median output components (comp), and\n\
         instances more than 10% worse than crwn-finite (worse), per noise level.\n\n",
    );
    if !config.eps.is_empty() {
        let rows =
            run_bar(args.quiet, "synthetic", |p| run_synthetic(&config, p)).map_err(usage)?;
        let table = write_set(
            &args.out,
            "synthetic",
            &rows,
            Some("Synthetic smooth curves"),
            &mut written,
        )?;
        report += &format!("## synthetic ({} runs)\n\n{table}\n", rows.len());
    }

    if !noisy_levels.is_empty() {
        let noisy = Config {
            eps: vec![args.noisy_eps],
            noise: noisy_levels,
            ..config.clone()
        };
        let rows = run_bar(args.quiet, "noisy", |p| run_synthetic(&noisy, p)).map_err(usage)?;
        let table = write_set(
            &args.out,
            "noisy",
            &rows,
            Some("Synthetic curves with normal noise"),
            &mut written,
        )?;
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
        let table = write_set(
            &args.out,
            "corners",
            &rows,
            Some("Shapes with corners"),
            &mut written,
        )?;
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
        let table = write_set(&args.out, "thesis-noise", &rows, None, &mut written)?;
        report += &format!("## thesis-noise ({} runs)\n\n{table}\n", rows.len());
        summary += &format!(
            "\n## Synthetic, thesis noise: {} points per sample in the disk of radius {d} lfs (thesis-noise.csv)\n\n",
            args.per_sample
        );
        summary += &noisy_summary(&rows, REFERENCE);
    }

    if let Some((half, families)) = held_part {
        let all = run_bar(args.quiet, "held-out samples", |p| {
            heldout::instances(half, &families, p)
        })
        .map_err(usage)?;
        let held = run_bar(args.quiet, "held-out", |p| {
            heldout::run_instances(half, &all, &config.algos, p)
        });
        let rows: Vec<Row> = held.iter().map(|r| r.row.clone()).collect();
        let stem = format!("heldout-{}", half.name());
        write(&args.out, &format!("{stem}.csv"), &csv(&rows))?;
        written.push(format!("{stem}.csv"));
        warn_failures(&stem, &rows);
        let table = heldout::report(&held);
        write(&args.out, &format!("{stem}.md"), &table)?;
        written.push(format!("{stem}.md"));
        report += &format!("## {stem} ({} runs)\n\n{table}\n", rows.len());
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
            Some("curve-data (clean files)"),
            &mut written,
        )?;
        report += &format!("## curve-data ({} runs)\n\n{table}\n", rows.len());
        if rows.iter().any(|r| r.noise > 0.0) {
            summary += "\n## curve-data noisy files (distances to the noisy truth polygon)\n\n";
            summary += &noisy_summary(&rows, REFERENCE);
        }
    }
    write(&args.out, "noisy-summary.md", &summary)?;
    written.push("noisy-summary.md".into());
    with_stdout(|w| w.write_all(report.as_bytes()))?;
    warn(&format!(
        "experiment: wrote {} files into {}/: {}",
        written.len(),
        args.out.display(),
        written.join(" ")
    ));
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue 17 item 4: when no default folder exists, the part is skipped with a reason that
    /// lists what was tried; `none` skips on purpose; a wrong folder is a usage error.
    #[test]
    fn the_curve_data_source_is_explained() {
        let missing = [
            PathBuf::from("/nonexistent/lune/a"),
            PathBuf::from("/nonexistent/lune/b"),
        ];
        match data_source(None, None, &missing).expect("no error") {
            DataSource::Skipped(why) => {
                assert!(
                    why.contains("/nonexistent/lune/a, /nonexistent/lune/b"),
                    "{why}"
                );
                assert!(
                    why.contains("--data DIR") && why.contains(DATA_ENV),
                    "{why}"
                );
            }
            other => panic!("{other:?}"),
        }
        let here = std::env::temp_dir();
        let found = data_source(None, None, &[missing[0].clone(), here.clone()]).expect("ok");
        assert_eq!(
            found,
            DataSource::Folder(fs::canonicalize(&here).expect("temp dir"))
        );
        // --data wins over the variable, the variable over the defaults; an empty one is unset.
        assert_eq!(
            data_source(Some("none"), Some("/nonexistent"), &missing).expect("ok"),
            DataSource::Skipped("--data none".into())
        );
        assert_eq!(
            data_source(None, Some("none"), &missing).expect("ok"),
            DataSource::Skipped(format!("{DATA_ENV}=none"))
        );
        assert!(matches!(
            data_source(None, Some(""), &missing),
            Ok(DataSource::Skipped(_))
        ));
        assert!(matches!(
            data_source(None, Some("/nonexistent/lune"), std::slice::from_ref(&here)),
            Err(CliError::Usage(_))
        ));
        assert!(matches!(
            data_source(Some("/nonexistent/lune"), None, &[here]),
            Err(CliError::Usage(_))
        ));
    }
}
