//! Runs the experiment of `docs/reconstruction.md` and writes its files.
//!
//! ```text
//! cargo run --profile test -p lune-workbench --example experiment -- OUTDIR [SEEDS]
//! ```
//! Writes into `OUTDIR`:
//! - `synthetic.csv`, `synthetic.md`, `synthetic.svg`,
//!   `synthetic-topological.svg`: the sweep over the smooth catalog curves
//!   (eps-adaptive samples);
//! - `corners.csv`, `corners.md`, `corners.svg`, `corners-topological.svg`:
//!   the shapes with sharp corners (square, star, the open zigzag), sampled
//!   per piece (`Prepared::piecewise`, spacing = eps times the shortest side,
//!   corners always sampled);
//! - `noisy.csv`, `noisy.md`, `noisy.svg`, `noisy-topological.svg`: the
//!   smooth curves at eps 0.2 with normal noise (one point per sample,
//!   curve-data's model);
//! - `thesis-noise.csv`, `thesis-noise.md`: the same at eps 0.2 with the
//!   thesis's model (3 points per sample, uniform in the disk of radius
//!   `eps/2 * lfs`), scored topologically;
//! - `noisy-summary.md`: median Hausdorff/diagonal, median components and
//!   "worse than CRWN by more than 10%" counts for both noisy sweeps and
//!   curve-data's noisy files;
//! - `curve-data.csv`, `curve-data.md`, `curve-data.svg`,
//!   `curve-data-topological.svg`: every with-truth instance of
//!   `shared/curve-data`, when that directory exists.
//!
//! Each `X.svg` answers "how often is each method exact?" (exact match,
//! methods on the input points), `X-topological.svg` the same for the
//! methods scored topologically, as small multiples (`experiment::charts`).
//!
//! - `curve-synthetic.md`, `curve-curve-data.md`: the clean tables restricted
//!   to CR (finite), the crusts and lune's own methods.
//!
//! When `OUTDIR/../reconstruction.md` exists (OUTDIR = `docs/reconstruction`),
//! every block of it between `<!-- generated: NAME -->` and
//! `<!-- end generated -->` is replaced by the file `OUTDIR/NAME`, so the
//! tables in the document come from the same run.
//!
//! The CLI's `lune experiment` wraps the same library functions and writes
//! the same files (except the two `curve-*.md` extracts), byte for byte but
//! for the `time_s` column.
use std::fs;
use std::path::Path;

use lune_workbench::experiment::{
    charts, csv, markdown_table, noisy_summary, run_files, run_synthetic, Config, Row,
};
use lune_workbench::{NoiseKind, Shape};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let out = Path::new(args.get(1).map(String::as_str).unwrap_or("experiment-out"));
    let seeds: u64 = args.get(2).map(|s| s.parse()).transpose()?.unwrap_or(5);
    fs::create_dir_all(out)?;
    let mut progress = |d: usize, t: usize| eprint!("\r{d}/{t}   ");

    let config = Config {
        seeds,
        ..Config::default()
    };
    let rows = run_synthetic(&config, &mut progress)?;
    eprintln!();
    fs::write(out.join("synthetic.csv"), csv(&rows))?;
    fs::write(out.join("synthetic.md"), markdown_table(&rows))?;
    write_charts(out, "synthetic", &rows, "Synthetic smooth curves")?;
    fs::write(
        out.join("curve-synthetic.md"),
        markdown_table(&extract(&rows)),
    )?;

    let corners = Config {
        shapes: Shape::with_corners()
            .iter()
            .map(|s| s.to_string())
            .collect(),
        eps: vec![0.1, 0.2, 0.3, 0.5],
        seeds,
        ..Config::default()
    };
    let rows = run_synthetic(&corners, &mut progress)?;
    eprintln!();
    fs::write(out.join("corners.csv"), csv(&rows))?;
    fs::write(out.join("corners.md"), markdown_table(&rows))?;
    write_charts(out, "corners", &rows, "Shapes with corners")?;

    let reference = "crwn-finite";
    let mut summary = String::from(
        "Median Hausdorff distance / bbox diagonal (H), median output components (comp), and\n\
         instances more than 10% worse than crwn-finite (worse), per noise level.\n\n",
    );
    let noisy = Config {
        eps: vec![0.2],
        noise: vec![0.05, 0.1, 0.2],
        seeds,
        ..Config::default()
    };
    let rows = run_synthetic(&noisy, &mut progress)?;
    eprintln!();
    fs::write(out.join("noisy.csv"), csv(&rows))?;
    fs::write(out.join("noisy.md"), markdown_table(&rows))?;
    write_charts(out, "noisy", &rows, "Synthetic curves with normal noise")?;
    summary += "## Synthetic, normal noise, one point per sample (noisy.csv)\n\n";
    summary += &noisy_summary(&rows, reference);

    let thesis = Config {
        eps: vec![0.2],
        noise: vec![0.1],
        per_sample: 3,
        noise_kind: NoiseKind::Disk,
        seeds,
        ..Config::default()
    };
    let rows = run_synthetic(&thesis, &mut progress)?;
    eprintln!();
    fs::write(out.join("thesis-noise.csv"), csv(&rows))?;
    fs::write(out.join("thesis-noise.md"), markdown_table(&rows))?;
    summary += "\n## Synthetic, thesis noise: 3 points per sample in the disk of radius 0.1 lfs (thesis-noise.csv)\n\n";
    summary += &noisy_summary(&rows, reference);

    let root = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/curve-data/with-truth"
    ));
    if root.exists() {
        let mut files = Vec::new();
        for sub in ["clean", "noisy"] {
            let mut names: Vec<_> = fs::read_dir(root.join(sub))?
                .flatten()
                .map(|e| e.path())
                .collect();
            names.sort();
            for p in names {
                files.push((p.display().to_string(), fs::read(&p)?));
            }
        }
        let (rows, errors) = run_files(&files, &config.algos, &mut progress);
        eprintln!();
        for e in errors {
            eprintln!("{e}");
        }
        if rows.iter().any(|r| r.noise > 0.0) {
            summary += "\n## curve-data noisy files (distances to the noisy truth polygon)\n\n";
            summary += &noisy_summary(&rows, reference);
        }
        fs::write(out.join("curve-data.csv"), csv(&rows))?;
        fs::write(out.join("curve-data.md"), markdown_table(&rows))?;
        let clean: Vec<Row> = rows.iter().filter(|r| r.noise == 0.0).cloned().collect();
        fs::write(
            out.join("curve-curve-data.md"),
            markdown_table(&extract(&clean)),
        )?;
        write_charts(out, "curve-data", &rows, "curve-data (clean files)")?;
    }
    fs::write(out.join("noisy-summary.md"), summary)?;
    let doc = out.join("../reconstruction.md");
    if let Ok(text) = fs::read_to_string(&doc) {
        fs::write(&doc, splice(&text, out)?)?;
    }
    Ok(())
}

/// Writes `STEM.svg` and `STEM-topological.svg` (`experiment::charts`).
fn write_charts(out: &Path, stem: &str, rows: &[Row], what: &str) -> std::io::Result<()> {
    for c in charts(rows, what) {
        fs::write(out.join(format!("{stem}{}.svg", c.suffix)), c.svg)?;
    }
    Ok(())
}

/// The rows of CR (finite), the crusts and lune's own methods.
fn extract(rows: &[Row]) -> Vec<Row> {
    const KEEP: [&str; 6] = [
        "cr-finite",
        "crust",
        "nn-crust",
        "cons-crust",
        "curve",
        "curve-noisy",
    ];
    rows.iter()
        .filter(|r| KEEP.contains(&r.algo.as_str()))
        .cloned()
        .collect()
}

/// `text` with every `<!-- generated: NAME -->` ... `<!-- end generated -->`
/// block replaced by the file `dir/NAME`.
fn splice(text: &str, dir: &Path) -> Result<String, Box<dyn std::error::Error>> {
    const OPEN: &str = "<!-- generated: ";
    const CLOSE: &str = "<!-- end generated -->";
    let mut out = String::new();
    let mut rest = text;
    while let Some(k) = rest.find(OPEN) {
        let head_end = rest[k..].find("-->").ok_or("unclosed generated marker")? + k + 3;
        let name = rest[k + OPEN.len()..head_end - 3].trim();
        let end = rest[head_end..]
            .find(CLOSE)
            .ok_or_else(|| format!("no end marker after {name}"))?
            + head_end;
        out.push_str(&rest[..head_end]);
        out.push('\n');
        out.push_str(&fs::read_to_string(dir.join(name))?);
        rest = &rest[end..];
    }
    out.push_str(rest);
    Ok(out)
}
