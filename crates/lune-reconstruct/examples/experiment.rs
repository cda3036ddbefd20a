//! Runs the experiment of `docs/reconstruction.md` and writes its files.
//!
//! ```text
//! cargo run --profile test -p lune-reconstruct --example experiment -- OUTDIR [SEEDS]
//! ```
//! Writes into `OUTDIR`:
//! - `synthetic.csv`, `synthetic.md`, `synthetic.svg`: the sweep over the
//!   smooth catalog curves (eps-adaptive samples);
//! - `corners.csv`, `corners.md`: the shapes with sharp corners (square,
//!   star, the open zigzag), sampled per piece (`Prepared::piecewise`,
//!   spacing = eps times the shortest side, corners always sampled);
//! - `noisy.csv`, `noisy.md`: the smooth curves at eps 0.2 with normal noise
//!   (one point per sample, curve-data's model);
//! - `thesis-noise.csv`, `thesis-noise.md`: the same at eps 0.2 with the
//!   thesis's model (3 points per sample, uniform in the disk of radius
//!   `eps/2 * lfs`), scored topologically;
//! - `noisy-summary.md`: median Hausdorff/diagonal, median components and
//!   "worse than CRWN by more than 10%" counts for both noisy sweeps and
//!   curve-data's noisy files;
//! - `curve-data.csv`, `curve-data.md`, `curve-data.svg`: every with-truth
//!   instance of `shared/curve-data`, when that directory exists.
//!
//! The CLI's `lune experiment` wraps the same library functions for the
//! synthetic, noisy and curve-data parts.
use std::fs;
use std::path::Path;

use lune_reconstruct::experiment::{
    csv, markdown_table, noisy_summary, run_files, run_synthetic, svg_chart, Config,
};
use lune_reconstruct::{NoiseKind, Shape};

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
    fs::write(
        out.join("synthetic.svg"),
        svg_chart(&rows, "Exact reconstructions, synthetic smooth curves"),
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
                files.push((p.display().to_string(), fs::read_to_string(&p)?));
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
        fs::write(
            out.join("curve-data.svg"),
            svg_chart(&rows, "Exact reconstructions, curve-data (clean)"),
        )?;
    }
    fs::write(out.join("noisy-summary.md"), summary)?;
    Ok(())
}
