//! The `lune` binary. Everything but the argument grammar lives in the `lune_cli` library.
#![forbid(unsafe_code)]

use clap::{Parser, Subcommand};

use lune_cli::error::CliError;
use lune_cli::pipeline::{warn, INPUT_HELP};
use lune_cli::{graph, triangulate};

const ABOUT: &str = "Exact Delaunay triangulations, neighbourhood graphs and curve reconstruction.";

const LONG_ABOUT: &str = "\
lune: exact Delaunay triangulations, neighbourhood graphs and curve reconstruction.

Every combinatorial decision is an exact predicate; degenerate input (duplicates, collinear and
cocircular points, grids) is normal input.";

const AFTER_LONG_HELP: &str = "\
INPUT FORMAT
  A file path, or - for standard input. UTF-8 text (a leading byte-order mark is skipped).
  One point per line: two finite decimal numbers `x y`, separated by whitespace and/or one
  comma (1 2 | 1,2 | 1, 2). Numbers: 1  -2.5  +1  .5  5.  1e-3  1E+300, rounded to the
  nearest f64. Line ends \\n or \\r\\n. Blank lines and lines starting with # are skipped;
  `1 2 # note` is a point with a comment. A point's index is its order among point lines,
  from 0. Rejected (exit 2, the 1-based line named): nan, inf, infinity, 1e999 (overflow),
  hexadecimal, 1,,2, a leading or trailing comma, one or three numbers, invalid UTF-8, a file
  with no points.
  Other formats, read by every command that reads points: PLY (ASCII, binary little-endian),
  CSV/TSV with a header row, more columns with --columns, bare \\r line ends, Triangle's
  .node, GeoJSON; chosen by content or --input-format (`lune triangulate --help`, docs/cli.md).

DUPLICATES AND DEGENERATE SETS
  Exact duplicates (-0 equals 0): the first occurrence stands for all, later copies appear in
  no edge or triangle, stderr says how many were dropped; `points` echoes every input point.
  One point: no edges. Two: one edge. All collinear: no triangles, the path in sorted order.

EXAMPLES
  printf '0 0\\n1 0\\n0 1\\n1 1\\n' | lune triangulate -
  lune triangulate --algo bw --format svg points.txt > dt.svg
  lune triangulate --format none --stats big.txt        # time the triangulation alone
  lune graph rng points.txt
  lune graph beta=1.5 --format edges points.txt
  lune graph gabriel --format svg points.txt > gabriel.svg

EXIT STATUS
  0  success (also when the reader of standard output stops early, as `| head` does)
  1  the output could not be written
  2  bad input (the message names the line) or a usage error (unknown command or graph kind,
     beta below 1, a missing file); nothing is written on standard output";

#[derive(Debug, Parser)]
#[command(
    name = "lune",
    version,
    about = ABOUT,
    long_about = LONG_ABOUT,
    after_long_help = AFTER_LONG_HELP,
    propagate_version = true
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Delaunay triangulation of a point file, as JSON, SVG, or nothing (--stats timings).
    #[command(after_long_help = format!("{}\n\n{}", triangulate::AFTER_HELP, INPUT_HELP))]
    Triangulate(triangulate::TriangulateArgs),
    /// A neighbourhood graph (delaunay, gabriel, rng, beta=B, nng, emst, crust, cr, ...) of a point file.
    #[command(after_long_help = graph::after_help())]
    Graph(graph::GraphArgs),
    /// Every graph of the same points side by side: one SVG or HTML page with a table (or JSON).
    #[command(after_long_help = format!("{}\n\n{}", lune_cli::compare::AFTER_HELP,
        INPUT_HELP.replace("--columns", "--input-columns")))]
    Compare(lune_cli::compare::CompareArgs),
    /// Start here: sample a curve (and a noisy copy), run every graph, CR and CRWN, write pages.
    #[command(after_long_help = lune_cli::demo::AFTER_HELP)]
    Demo(lune_cli::demo::DemoArgs),
    /// The interactive page on 127.0.0.1: the thesis applets (CR, CRWN) and every graph as a layer.
    #[command(after_long_help = lune_cli::serve::AFTER_HELP)]
    Serve(lune_cli::serve::ServeArgs),
    /// A sample of a catalog curve with its ground-truth edges, deterministic from --seed.
    #[command(after_long_help = lune_cli::sample::AFTER_HELP)]
    Sample(lune_cli::sample::SampleArgs),
    /// Score a reconstruction (graph JSON or edges) against the truth: exact match, F1, distances.
    #[command(after_long_help = format!("{}\n\n{}", lune_cli::eval::AFTER_HELP, INPUT_HELP))]
    Eval(lune_cli::eval::EvalArgs),
    /// The reconstruction experiment: every algorithm on synthetic sweeps and curve-data; CSV, tables, charts.
    #[command(after_long_help = lune_cli::experiment::AFTER_HELP)]
    Experiment(lune_cli::experiment::ExperimentArgs),
}

fn main() {
    let cli = Cli::parse();
    let result: Result<(), CliError> = match &cli.command {
        Command::Triangulate(args) => triangulate::run(args),
        Command::Graph(args) => graph::run(args),
        Command::Compare(args) => lune_cli::compare::run(args),
        Command::Demo(args) => lune_cli::demo::run(args),
        Command::Serve(args) => {
            lune_cli::serve::run(args.options()).map_err(|e| CliError::Usage(e.to_string()))
        }
        Command::Sample(args) => lune_cli::sample::run(args),
        Command::Eval(args) => lune_cli::eval::run(args),
        Command::Experiment(args) => lune_cli::experiment::run(args),
    };
    if let Err(e) = result {
        if !e.is_broken_pipe() {
            warn(&e.to_string());
        }
        std::process::exit(e.exit_status());
    }
}
