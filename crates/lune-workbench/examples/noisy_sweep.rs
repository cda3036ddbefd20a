//! The noisy parts of the experiment only, for `crwn-finite` and
//! `curve-noisy`, on any range of seeds (the experiment runs seeds
//! `0..SEEDS`; this checks a rule on seeds it was not chosen on), plus
//! curve-data's noisy files and the demo's default noisy sample. Prints, per
//! noise level, the median Hausdorff distance / bbox diagonal of both, how
//! many instances `curve-noisy` is more than 10% worse than CRWN on, and
//! which.
//!
//! ```text
//! cargo run --profile test -p lune-workbench --example noisy_sweep -- FROM TO
//! ```
//! (seeds `FROM..TO`; default `0 5`).
use std::path::Path;

use lune_delaunay::Point;
use lune_workbench::experiment::{median, parse_algo, run_files, run_instance, Expect};
use lune_workbench::metrics::{curve_polyline, distances, graph_shape};
use lune_workbench::{Noise, NoiseKind, Shape};

/// `(name, seed, H curve-noisy, H crwn, components)` per instance.
type Scores = Vec<(String, u64, f64, f64, usize)>;

fn report(label: &str, s: &Scores) {
    if std::env::var("NS_VERBOSE").is_ok() {
        let mut names: Vec<&String> = s.iter().map(|r| &r.0).collect();
        names.dedup();
        for n in names {
            let v: Vec<String> = s
                .iter()
                .filter(|r| &r.0 == n)
                .map(|r| format!("{:.4}/{:.4}", r.2, r.3))
                .collect();
            println!("  {n:<13} {}", v.join(" "));
        }
    }
    let worse: Vec<_> = s.iter().filter(|r| r.2 > 1.1 * r.3).collect();
    println!(
        "{label}: median H curve-noisy {:.4} (crwn {:.4}), median comp {}, worse {}/{}: {}",
        median(s.iter().map(|r| r.2).collect()),
        median(s.iter().map(|r| r.3).collect()),
        median(s.iter().map(|r| r.4 as f64).collect()),
        worse.len(),
        s.len(),
        worse
            .iter()
            .map(|r| format!("{} s{} {:.4}/{:.4}", r.0, r.1, r.2, r.3))
            .collect::<Vec<_>>()
            .join(", ")
    );
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<u64> = std::env::args()
        .skip(1)
        .map(|s| s.parse())
        .collect::<Result<_, _>>()?;
    let (from, to) = (
        args.first().copied().unwrap_or(0),
        args.get(1).copied().unwrap_or(5),
    );
    let algos = [
        parse_algo("crwn-finite").unwrap(),
        parse_algo("curve-noisy").unwrap(),
    ];
    let shapes: Vec<String> = Shape::smooth_closed()
        .iter()
        .map(|s| s.to_string())
        .chain(["spiral".into(), "arc".into()])
        .collect();
    let levels: [(f64, usize, NoiseKind); 4] = [
        (0.05, 1, NoiseKind::Normal),
        (0.1, 1, NoiseKind::Normal),
        (0.2, 1, NoiseKind::Normal),
        (0.1, 3, NoiseKind::Disk),
    ];
    for (d, per, kind) in levels {
        let mut scores: Scores = Vec::new();
        for name in &shapes {
            let shape = Shape::named(name)?;
            let prep = shape.prepare();
            let (cp, ce) = curve_polyline(&prep.uniform(3, 0.0, 0)?.curve);
            let expect = (per > 1).then(|| Expect {
                components: shape.components.len(),
                closed: shape.components.iter().all(|c| c.is_closed()),
            });
            for seed in from..to {
                let clean = prep.adaptive(0.2, 0.3, seed)?;
                let noise = Noise {
                    factor: d,
                    per_sample: per,
                    kind,
                    outliers: 0,
                };
                let s = prep.noisy(&clean, &noise, seed)?;
                let rows = run_instance(
                    name,
                    0.2,
                    d,
                    seed,
                    &s.points,
                    &s.edges,
                    Some((&cp, &ce)),
                    expect,
                    &algos,
                );
                let h = |a: &str| {
                    rows.iter()
                        .find(|r| r.algo == a)
                        .and_then(|r| r.eval.distances)
                        .map_or(f64::INFINITY, |x| x.hausdorff)
                };
                let comp = rows
                    .iter()
                    .find(|r| r.algo == "curve-noisy")
                    .map_or(0, |r| r.eval.output.components);
                scores.push((name.clone(), seed, h("curve-noisy"), h("crwn-finite"), comp));
            }
        }
        report(&format!("D {d} x{per} {kind:?}"), &scores);
    }
    // curve-data's noisy files.
    let root = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/curve-data/with-truth/noisy"
    ));
    if root.exists() {
        let mut names: Vec<_> = std::fs::read_dir(root)?
            .flatten()
            .map(|e| e.path())
            .collect();
        names.sort();
        let files: Vec<(String, Vec<u8>)> = names
            .iter()
            .map(|p| Ok((p.display().to_string(), std::fs::read(p)?)))
            .collect::<Result<_, std::io::Error>>()?;
        let (rows, _) = run_files(&files, &algos, &mut |_, _| {});
        let mut line = String::from("curve-data noisy:");
        for r in rows.iter().filter(|r| r.algo == "curve-noisy") {
            let c = rows
                .iter()
                .find(|x| x.algo == "crwn-finite" && x.source == r.source)
                .and_then(|x| x.eval.distances)
                .map_or(f64::INFINITY, |x| x.hausdorff);
            let h = r.eval.distances.map_or(f64::INFINITY, |x| x.hausdorff);
            line += &format!(
                " {} {:.4}/{:.4}{}",
                r.source.replace("_eps0.3_noise", "@"),
                h,
                c,
                if h > 1.1 * c { "!" } else { "" }
            );
        }
        println!("{line}");
    }
    // The demo's default noisy sample (`lune demo`: blob, eps 0.2, seed 1,
    // thesis noise 0.5 * eps with 3 points per sample, noise seed 2).
    let prep = Shape::named("blob")?.prepare();
    let clean = prep.adaptive(0.2, 0.0, 1)?;
    let noisy = prep.noisy(
        &clean,
        &Noise {
            factor: 0.1,
            per_sample: 3,
            kind: NoiseKind::Disk,
            outliers: 0,
        },
        2,
    )?;
    let (cp, ce) = curve_polyline(&noisy.curve);
    let r = lune_reconstruct::curve_noisy(&noisy.points)?;
    let (q, e) = (r.points, lune_workbench::metrics::pairs(&r.graph));
    let crwn = lune_reconstruct::crwn(&noisy.points, &Default::default())?;
    let hq = distances(&q, &e, &cp, &ce).map_or(f64::INFINITY, |d| d.hausdorff);
    let hc = distances(
        &crwn.filtered.points,
        &lune_workbench::metrics::pairs(&crwn.cr.graph),
        &cp,
        &ce,
    )
    .map_or(f64::INFINITY, |d| d.hausdorff);
    let _: &[Point] = &q;
    println!(
        "demo default: curve-noisy H {hq:.4}, {} components; crwn H {hc:.4}",
        graph_shape(q.len(), &e).components
    );
    Ok(())
}
