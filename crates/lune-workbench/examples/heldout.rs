//! The held-out families of issue 20 (`lune_workbench::heldout`): every method of the
//! standard comparison, `curve-closing`, `curve-corners` and `curve-junctions` (or the methods given) on the tuning half or the test
//! half, one markdown table per family.
//!
//! ```text
//! cargo run --profile test -p lune-workbench --example heldout -- tune
//! cargo run --profile test -p lune-workbench --example heldout -- test
//! cargo run --profile test -p lune-workbench --example heldout -- tune star,arc crust,curve
//! cargo run --profile test -p lune-workbench --example heldout -- tune arc crust ext:nng=CMD
//! ```
//! Arguments: the half (`tune` or `test`), optionally a comma list of families (`all` for
//! every one) and a comma list of method labels; `ext:NAME=CMD` adds an external command
//! (timeout 60 s). The CSV of every run goes to `target/heldout-HALF.csv`.
use std::time::Duration;

use lune_workbench::experiment::{csv, parse_algo, standard_algos, Algo, External};
use lune_workbench::heldout::{report, run, Half};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let half = match args.first().map(String::as_str) {
        Some("tune") => Half::Tuning,
        Some("test") => Half::Test,
        _ => {
            eprintln!("usage: heldout tune|test [FAMILIES|all] [ALGOS]");
            std::process::exit(2);
        }
    };
    let families: Vec<&str> = match args.get(1).map(String::as_str) {
        None | Some("all") => Vec::new(),
        Some(f) => f.split(',').collect(),
    };
    let algos: Vec<Algo> = match args.get(2) {
        None => standard_algos()
            .into_iter()
            .chain(parse_algo("curve-closing"))
            .chain(parse_algo("curve-corners"))
            .chain(parse_algo("curve-junctions"))
            .collect(),
        Some(list) => list
            .split(',')
            .map(|l| {
                if let Some(spec) = l.strip_prefix("ext:") {
                    External::parse(spec, Duration::from_secs(60))
                        .map(Algo::External)
                        .unwrap_or_else(|e| panic!("{e}"))
                } else {
                    parse_algo(l).unwrap_or_else(|| panic!("unknown method {l}"))
                }
            })
            .collect(),
    };
    let rows = run(half, &families, &algos, &mut |d, n| {
        if d % 50 == 0 || d == n {
            eprintln!("{d}/{n}");
        }
    })
    .unwrap_or_else(|e| panic!("{e}"));
    let plain: Vec<_> = rows.iter().map(|r| r.row.clone()).collect();
    let _ = std::fs::create_dir_all("target");
    let _ = std::fs::write(format!("target/heldout-{}.csv", half.name()), csv(&plain));
    for r in plain.iter().filter(|r| r.failure.is_some()).take(5) {
        eprintln!(
            "failure: {} {} seed {}: {:?}",
            r.algo, r.source, r.seed, r.failure
        );
    }
    print!("{}", report(&rows));
}
