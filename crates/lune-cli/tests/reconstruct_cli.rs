//! `lune sample`, `lune eval` and `lune experiment`, run as the binary: round trips through
//! `lune graph`, the PLY output, determinism, bad input (exit 2, nothing on stdout), and a tiny
//! experiment. Every test runs the binary a few times; the whole file takes a few seconds.

use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

use lune_io::ply;
use lune_workbench::metrics::normalize;
use serde_json::Value;

const LUNE: &str = env!("CARGO_BIN_EXE_lune");

fn lune(args: &[&str]) -> Output {
    Command::new(LUNE)
        .args(args)
        .stdin(Stdio::null())
        .output()
        .expect("run lune")
}

fn lune_in(dir: &PathBuf, args: &[&str]) -> Output {
    Command::new(LUNE)
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .output()
        .expect("run lune")
}

/// A fresh folder for one test.
fn dir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("lune-reconstruct-cli")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn ok(o: &Output) -> String {
    assert_eq!(
        o.status.code(),
        Some(0),
        "lune failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout.clone()).expect("UTF-8 stdout")
}

fn path(p: &std::path::Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// Writes `out`'s stdout to `file` and returns its path.
fn save(d: &std::path::Path, file: &str, out: &Output) -> PathBuf {
    let p = d.join(file);
    std::fs::write(&p, ok(out)).expect("write");
    p
}

fn eval_json(args: &[&str]) -> Value {
    let mut a = vec!["eval", "--format", "json"];
    a.extend_from_slice(args);
    serde_json::from_str(&ok(&lune(&a))).expect("eval JSON")
}

fn expect_usage_error(args: &[&str]) {
    let o = lune(args);
    assert_eq!(o.status.code(), Some(2), "{args:?} should exit 2");
    assert!(o.stdout.is_empty(), "{args:?} wrote to stdout");
    assert!(!o.stderr.is_empty(), "{args:?} gave no message");
}

#[test]
fn circle_at_eps_0_2_sample_graph_cr_eval_is_an_exact_match() {
    let d = dir("round-trip");
    let truth = d.join("truth.txt");
    let pts = save(
        &d,
        "circle.txt",
        &lune(&[
            "sample",
            "circle",
            "--eps",
            "0.2",
            "--seed",
            "3",
            "--truth",
            path(&truth),
        ]),
    );
    let cr = save(&d, "cr.json", &lune(&["graph", "cr", path(&pts)]));
    let ev = eval_json(&["--truth", path(&truth), "--points", path(&pts), path(&cr)]);
    assert_eq!(ev["edges"]["exact"], true, "{ev}");
    assert_eq!(ev["edges"]["f1"], 1.0);
    assert_eq!(ev["output"]["components"], 1);
    assert_eq!(ev["output"]["degree_at_most_2"], true);
    // The distances are f64 constructions (point-to-segment): zero up to rounding.
    let h = ev["distances_over_diagonal"]["hausdorff"].as_f64().unwrap();
    assert!((0.0..1e-12).contains(&h), "hausdorff {h}");

    // The same with `--format edges` output, and with a PLY truth.
    let edges = save(
        &d,
        "cr.txt",
        &lune(&["graph", "cr", "--format", "edges", path(&pts)]),
    );
    let ply_truth = save(
        &d,
        "circle.ply",
        &lune(&[
            "sample", "circle", "--eps", "0.2", "--seed", "3", "--format", "ply",
        ]),
    );
    let ev = eval_json(&["--truth", path(&ply_truth), path(&edges)]);
    assert_eq!(ev["edges"]["exact"], true, "{ev}");
}

#[test]
fn a_wrong_reconstruction_is_scored_as_such() {
    // The Delaunay graph of a circle sample holds every true edge plus chords: recall 1,
    // precision below 1, not exact, degrees above 2.
    let d = dir("wrong");
    let truth = d.join("truth.txt");
    let pts = save(
        &d,
        "c.txt",
        &lune(&["sample", "circle", "--n", "40", "--truth", path(&truth)]),
    );
    let dt = save(&d, "dt.json", &lune(&["graph", "delaunay", path(&pts)]));
    let ev = eval_json(&["--truth", path(&truth), "--points", path(&pts), path(&dt)]);
    assert_eq!(ev["edges"]["exact"], false);
    assert_eq!(ev["edges"]["recall"], 1.0);
    assert_eq!(ev["edges"]["false_negatives"], 0);
    let fp = ev["edges"]["false_positives"].as_u64().unwrap();
    assert_eq!(fp, 40 - 3, "a triangulated convex 40-gon has 37 chords");
    assert_eq!(ev["output"]["degree_at_most_2"], false);
}

#[test]
fn crwn_output_on_new_points_gets_distances_and_no_edge_score() {
    let d = dir("crwn");
    let ply_truth = save(
        &d,
        "b.ply",
        &lune(&["sample", "blob", "--eps", "0.2", "--format", "ply"]),
    );
    let noisy = save(
        &d,
        "noisy.txt",
        &lune(&[
            "sample",
            "blob",
            "--eps",
            "0.2",
            "--noise",
            "0.1",
            "--per-sample",
            "3",
            "--noise-kind",
            "disk",
        ]),
    );
    let crwn = save(&d, "crwn.json", &lune(&["graph", "crwn", path(&noisy)]));
    let ev = eval_json(&["--truth", path(&ply_truth), path(&crwn)]);
    assert_eq!(ev["same_points"], false);
    assert!(ev["edges"].is_null());
    let h = ev["distances_over_diagonal"]["hausdorff"].as_f64().unwrap();
    assert!(h > 0.0 && h < 0.2, "hausdorff {h}");
    let text = ok(&lune(&["eval", "--truth", path(&ply_truth), path(&crwn)]));
    assert!(text.contains("exact match       n/a"), "{text}");
    assert!(text.contains("hausdorff/diag"), "{text}");
}

#[test]
fn ply_output_parses_with_the_sample_points_and_the_curve_order() {
    let pts = ok(&lune(&["sample", "ellipse", "--eps", "0.3", "--seed", "5"]));
    let plytext = ok(&lune(&[
        "sample", "ellipse", "--eps", "0.3", "--seed", "5", "--format", "ply",
    ]));
    let c = ply::read(&plytext).expect("lune sample --format ply is valid PLY");
    let parsed: Vec<(f64, f64)> = pts
        .lines()
        .map(|l| {
            let mut w = l.split(' ').map(|t| t.parse::<f64>().unwrap());
            (w.next().unwrap(), w.next().unwrap())
        })
        .collect();
    assert_eq!(parsed.len(), c.points.len());
    for (a, b) in parsed.iter().zip(&c.points) {
        assert_eq!(
            (a.0.to_bits(), a.1.to_bits()),
            (b.x.to_bits(), b.y.to_bits())
        );
    }
    // A closed curve: n edges, every point of degree 2, one cycle.
    let n = c.points.len();
    assert!(n >= 10);
    let e = normalize(&c.edges);
    assert_eq!(e.len(), n);
    let mut deg = vec![0; n];
    for &(i, j) in &e {
        deg[i] += 1;
        deg[j] += 1;
    }
    assert!(deg.iter().all(|&k| k == 2));
}

#[test]
fn open_curve_truth_is_a_path_and_outliers_are_in_no_edge() {
    let d = dir("open");
    let truth = d.join("t.txt");
    let out = ok(&lune(&[
        "sample",
        "arc",
        "--n",
        "30",
        "--noise",
        "0.05",
        "--outliers",
        "4",
        "--truth",
        path(&truth),
    ]));
    assert_eq!(out.lines().count(), 34);
    let t = std::fs::read_to_string(&truth).unwrap();
    let edges: Vec<(usize, usize)> = t
        .lines()
        .map(|l| {
            let (a, b) = l.split_once(' ').unwrap();
            (a.parse().unwrap(), b.parse().unwrap())
        })
        .collect();
    assert_eq!(edges.len(), 29, "an open path of 30 points");
    assert!(edges.iter().all(|&(i, j)| i < j && j < 30));
}

#[test]
fn same_seed_gives_the_same_bytes_and_another_seed_does_not() {
    for args in [
        vec!["sample", "rose", "--eps", "0.25"],
        vec!["sample", "star", "--n", "100", "--jitter", "0.5"],
        vec![
            "sample",
            "blob",
            "--noise",
            "0.1",
            "--per-sample",
            "2",
            "--noise-kind",
            "disk",
            "--outliers",
            "3",
        ],
        vec!["sample", "two-circles", "--format", "ply"],
    ] {
        let mut a = args.clone();
        a.extend(["--seed", "11"]);
        let (x, y) = (ok(&lune(&a)), ok(&lune(&a)));
        assert_eq!(x, y, "{a:?}");
        let mut b = args.clone();
        b.extend(["--seed", "12"]);
        assert_ne!(x, ok(&lune(&b)), "{b:?}");
    }
}

#[test]
fn bad_sample_parameters_exit_2_with_empty_stdout() {
    expect_usage_error(&["sample", "hexagon"]);
    expect_usage_error(&["sample", "square", "--eps", "0.2"]);
    expect_usage_error(&["sample", "circle", "--eps", "0"]);
    expect_usage_error(&["sample", "circle", "--eps", "-1"]);
    expect_usage_error(&["sample", "circle", "--eps", "nan"]);
    expect_usage_error(&["sample", "circle", "--n", "0"]);
    expect_usage_error(&["sample", "circle", "--n", "10", "--eps", "0.2"]);
    expect_usage_error(&["sample", "circle", "--jitter", "1"]);
    expect_usage_error(&["sample", "circle", "--noise", "-0.1"]);
    expect_usage_error(&["sample", "circle", "--noise", "0.1", "--per-sample", "0"]);
    expect_usage_error(&["sample", "circle", "--per-sample", "3"]);
    expect_usage_error(&[
        "sample",
        "circle",
        "--noise-kind",
        "gauss",
        "--noise",
        "0.1",
    ]);
    expect_usage_error(&["sample", "circle", "--format", "ply", "--truth", "x.txt"]);
}

#[test]
fn bad_eval_files_exit_2_name_the_line_and_write_nothing() {
    let d = dir("bad-eval");
    let pts = save(&d, "c.txt", &lune(&["sample", "circle", "--n", "8"]));
    let good = d.join("t.txt");
    std::fs::write(&good, "0 1\n1 2\n").unwrap();
    let cases: [(&str, &str, &str); 5] = [
        ("e1.txt", "0 1\n1 2\n# ok\n\n2 x\n", "line 5"),
        ("e2.txt", "0 1\n1 2 3\n", "line 2"),
        ("e3.txt", "0 1\n8 2\n", "line 2"),
        ("e4.txt", "-1 2\n", "line 1"),
        (
            "e5.json",
            "{\"points\": [[0, 0]],\n \"edges\": [[0, 1]]}",
            "out of range",
        ),
    ];
    for (name, text, needle) in cases {
        let f = d.join(name);
        std::fs::write(&f, text).unwrap();
        // As the output ...
        let o = lune(&[
            "eval",
            "--truth",
            path(&good),
            "--points",
            path(&pts),
            path(&f),
        ]);
        assert_eq!(o.status.code(), Some(2), "{name}");
        assert!(o.stdout.is_empty());
        let msg = String::from_utf8_lossy(&o.stderr);
        assert!(msg.contains(needle) && msg.contains(name), "{name}: {msg}");
        // ... and as the truth (edge files only).
        if name.ends_with(".txt") {
            let o = lune(&[
                "eval",
                "--truth",
                path(&f),
                "--points",
                path(&pts),
                path(&good),
            ]);
            assert_eq!(o.status.code(), Some(2), "{name} as truth");
            assert!(o.stdout.is_empty());
        }
    }
    let broken = d.join("broken.json");
    std::fs::write(&broken, "{\"points\": [[0, 0]],\n \"edges\": [[0, 1]\n").unwrap();
    let o = lune(&[
        "eval",
        "--truth",
        path(&good),
        "--points",
        path(&pts),
        path(&broken),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("line"));
    let badply = d.join("bad.ply");
    // Binary little-endian PLY is read since issue 16; big-endian is refused at its format line.
    std::fs::write(&badply, "ply\nformat binary_big_endian 1.0\nend_header\n").unwrap();
    let o = lune(&["eval", "--truth", path(&badply), path(&good)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("line 2"));
    // An edge-file truth without --points, a missing file, bad points.
    expect_usage_error(&["eval", "--truth", path(&good), path(&good)]);
    expect_usage_error(&["eval", "--truth", path(&d.join("missing.txt")), path(&good)]);
    let nanpts = d.join("nan.txt");
    std::fs::write(&nanpts, "0 0\n1 nan\n").unwrap();
    let o = lune(&[
        "eval",
        "--truth",
        path(&good),
        "--points",
        path(&nanpts),
        path(&good),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty());
    assert!(String::from_utf8_lossy(&o.stderr).contains("line 2"));
}

/// Issue 17 item 2: `lune eval --truth T <(lune graph cr BAD)` scored the failed command's empty
/// output as precision 1 and exit 0.
#[test]
fn an_empty_or_failed_reconstruction_is_no_success() {
    let d = dir("empty-eval");
    let truth = save(
        &d,
        "truth.ply",
        &lune(&["sample", "circle", "--n", "12", "--format", "ply"]),
    );
    for (name, text) in [("empty.txt", ""), ("blank.txt", "\n# nothing\n  \n")] {
        let f = d.join(name);
        std::fs::write(&f, text).unwrap();
        let o = lune(&["eval", "--truth", path(&truth), path(&f)]);
        assert_eq!(o.status.code(), Some(2), "{name}");
        assert!(o.stdout.is_empty(), "{name}");
        let msg = String::from_utf8_lossy(&o.stderr);
        assert!(msg.contains("empty") && msg.contains(name), "{name}: {msg}");
    }
    // A graph command that fails writes nothing; eval on its output fails too.
    let bad = d.join("bad.txt");
    std::fs::write(&bad, "0 0\n1 x\n").unwrap();
    let failed = lune(&["graph", "cr", path(&bad)]);
    assert_eq!(failed.status.code(), Some(2));
    let out = d.join("failed.txt");
    std::fs::write(&out, &failed.stdout).unwrap();
    assert_eq!(
        lune(&["eval", "--truth", path(&truth), path(&out)])
            .status
            .code(),
        Some(2)
    );
    // A reconstruction with points and no edges is a reconstruction, scored precision 0.
    let none = d.join("none.json");
    let sampled = lune_io_points(&truth);
    std::fs::write(&none, format!("{{\"points\": {sampled}, \"edges\": []}}")).unwrap();
    let ev = eval_json(&["--truth", path(&truth), path(&none)]);
    assert_eq!(ev["edges"]["precision"], 0.0);
    assert_eq!(ev["edges"]["f1"], 0.0);
    assert_eq!(ev["edges"]["exact"], false);
    let text = ok(&lune(&["eval", "--truth", path(&truth), path(&none)]));
    assert!(
        text.contains("precision         0.000000 (the output has no edges)"),
        "{text}"
    );
}

/// The points of a PLY `lune sample` wrote, as a JSON array.
fn lune_io_points(ply: &std::path::Path) -> String {
    let text = std::fs::read_to_string(ply).unwrap();
    let c = lune_io::ply::read(&text).unwrap();
    let pts: Vec<[f64; 2]> = c.points.iter().map(|p| [p.x, p.y]).collect();
    serde_json::to_string(&pts).unwrap()
}

#[test]
fn tiny_experiment_writes_csv_table_and_chart() {
    let d = dir("experiment");
    let out = d.join("out");
    let o = lune_in(
        &d,
        &[
            "experiment",
            "--out",
            path(&out),
            "--seeds",
            "1",
            "--shapes",
            "circle",
            "--eps",
            "0.2,0.4",
            "--algos",
            "cr-finite,rng,crwn-finite",
            "--noisy",
            "none",
            "--corners",
            "none",
            "--thesis-noise",
            "none",
            "--data",
            "none",
        ],
    );
    let table = ok(&o);
    let csv = std::fs::read_to_string(out.join("synthetic.csv")).unwrap();
    let md = std::fs::read_to_string(out.join("synthetic.md")).unwrap();
    let svg = std::fs::read_to_string(out.join("synthetic.svg")).unwrap();
    assert_eq!(
        csv.lines().count(),
        1 + 2 * 3,
        "header and one row per algorithm and eps:\n{csv}"
    );
    assert!(csv
        .lines()
        .nth(1)
        .unwrap()
        .starts_with("circle,0.2,0,0,cr-finite,"));
    assert!(csv.contains(",cr-finite,") && csv.contains(",rng,") && csv.contains(",crwn-finite,"));
    assert!(table.contains(md.trim()), "stdout prints the table");
    assert!(svg.starts_with("<svg") || svg.starts_with("<?xml"));
    assert!(svg.contains("class=\"x-label\"") && svg.contains("class=\"y-label\""));
    // One question per chart: crwn-finite (new points) has its own, topological one.
    let topo = std::fs::read_to_string(out.join("synthetic-topological.svg")).unwrap();
    assert!(topo.contains(">crwn-finite<") && !svg.contains(">crwn-finite<"));
    assert!(!out.join("noisy.csv").exists() && !out.join("curve-data.csv").exists());
    // Issue 17 item 4: stdout holds the tables only; stderr (not a terminal here) has the
    // progress as plain lines, why the curve-data part is skipped, and what was written where.
    assert!(table.starts_with("## synthetic"), "{table}");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("experiment: synthetic 2/2 (100%)"), "{err}");
    assert!(
        err.contains("the curve-data part is skipped: --data none"),
        "{err}"
    );
    assert!(
        err.contains(&format!("wrote 5 files into {}/", out.display()))
            && err.contains("synthetic.csv synthetic.md synthetic.svg synthetic-topological.svg"),
        "{err}"
    );
    // --quiet: the notes stay, the progress goes.
    let o = lune_in(
        &d,
        &[
            "experiment",
            "--out",
            path(&out),
            "--seeds",
            "1",
            "--shapes",
            "circle",
            "--eps",
            "0.2",
            "--algos",
            "rng",
            "--noisy",
            "none",
            "--corners",
            "none",
            "--thesis-noise",
            "none",
            "--data",
            "none",
            "--quiet",
        ],
    );
    ok(&o);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        !err.contains("1/1") && err.contains("skipped") && err.contains("wrote"),
        "{err}"
    );
}

/// Issue 17 item 4: without --data, the curve-data part no longer depends on the current
/// folder: from a folder far from the repository it reads the repository's
/// shared/curve-data/with-truth (found at build time), or says on stderr that it skipped the
/// part and what it tried; LUNE_CURVE_DATA names another folder, and a wrong one is refused.
#[test]
fn experiment_finds_the_curve_data_from_any_folder_or_says_why_not() {
    let d = dir("experiment-anywhere");
    let out = d.join("out");
    let args = [
        "experiment",
        "--out",
        path(&out),
        "--seeds",
        "1",
        "--shapes",
        "circle",
        "--eps",
        "0.2",
        "--algos",
        "cr-finite",
        "--noisy",
        "none",
        "--corners",
        "none",
        "--thesis-noise",
        "none",
        "--quiet",
    ];
    let run = |env: Option<&str>| {
        let mut c = Command::new(LUNE);
        c.args(args).current_dir(&d).stdin(Stdio::null());
        match env {
            Some(v) => c.env("LUNE_CURVE_DATA", v),
            None => c.env_remove("LUNE_CURVE_DATA"),
        };
        c.output().expect("run lune")
    };
    let o = run(None);
    let table = ok(&o);
    let err = String::from_utf8_lossy(&o.stderr);
    let shared =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/curve-data/with-truth");
    if shared.is_dir() {
        assert!(out.join("curve-data.csv").exists(), "{err}");
        assert!(table.contains("## curve-data"));
        assert!(err.contains(".ply files under"), "{err}");
    } else {
        assert!(!out.join("curve-data.csv").exists());
        assert!(
            err.contains("the curve-data part is skipped: no curve-data folder found (tried"),
            "{err}"
        );
    }
    // LUNE_CURVE_DATA: a folder of one PLY file.
    let data = d.join("data");
    std::fs::create_dir_all(&data).unwrap();
    let ply = ok(&lune(&[
        "sample", "circle", "--eps", "0.2", "--format", "ply",
    ]));
    std::fs::write(data.join("circ_eps0.2.ply"), ply).unwrap();
    let _ = std::fs::remove_dir_all(&out);
    let o = run(Some(path(&data)));
    ok(&o);
    let csv = std::fs::read_to_string(out.join("curve-data.csv")).unwrap();
    assert_eq!(csv.lines().count(), 2, "{csv}");
    assert!(String::from_utf8_lossy(&o.stderr).contains("1 .ply files under"));
    // A variable naming no folder: exit 2, nothing written.
    let _ = std::fs::remove_dir_all(&out);
    let o = run(Some("/nonexistent/lune-curve-data"));
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty() && !out.exists());
    assert!(String::from_utf8_lossy(&o.stderr).contains("LUNE_CURVE_DATA"));
}

#[test]
fn experiment_reads_ply_files_under_data() {
    let d = dir("experiment-data");
    let data = d.join("data");
    std::fs::create_dir_all(data.join("clean")).unwrap();
    let ply = ok(&lune(&[
        "sample", "circle", "--eps", "0.2", "--format", "ply",
    ]));
    std::fs::write(data.join("clean").join("circ_eps0.2.ply"), &ply).unwrap();
    // Issue 19 item 6: a binary PLY aborted the experiment, an empty one gave rows with eps
    // NaN; a malformed ASCII one was skipped. Now the binary file is an instance, and the
    // empty and the malformed ones are skipped with a warning each.
    let c = lune_io::ply::read(&ply).unwrap();
    std::fs::write(
        data.join("clean").join("bin_eps0.2.ply"),
        lune_io::ply::write_binary(&c.points, &c.edges),
    )
    .unwrap();
    std::fs::write(
        data.join("clean").join("empty_eps0.1.ply"),
        "ply\nformat ascii 1.0\nelement vertex 0\nproperty double x\nproperty double y\nend_header\n",
    )
    .unwrap();
    std::fs::write(
        data.join("clean").join("bad_eps0.1.ply"),
        "ply\nformat ascii 1.0\nelement vertex 2\n",
    )
    .unwrap();
    let out = d.join("out");
    let o = lune_in(
        &d,
        &[
            "experiment",
            "--out",
            path(&out),
            "--seeds",
            "1",
            "--shapes",
            "circle",
            "--eps",
            "0.3",
            "--algos",
            "cr-finite",
            "--noisy",
            "0.1",
            "--data",
            path(&data),
            "--quiet",
        ],
    );
    ok(&o);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.contains("empty_eps0.1.ply: no points"), "{stderr}");
    assert!(stderr.contains("bad_eps0.1.ply"), "{stderr}");
    let csv = std::fs::read_to_string(out.join("curve-data.csv")).unwrap();
    assert!(
        !csv.contains("NaN") && !csv.contains("empty") && !csv.contains("bad_"),
        "{csv}"
    );
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), 2, "{csv}");
    assert!(
        rows[0].starts_with("bin_eps0.2,0.2,0,0,cr-finite,16,true,true"),
        "{csv}"
    );
    assert!(
        rows[1].starts_with("circ_eps0.2,0.2,0,0,cr-finite,16,true,true"),
        "{csv}"
    );
    // One eps level, one noise level: a table, and no chart (a chart needs an axis).
    assert!(out.join("curve-data.md").exists() && !out.join("curve-data.svg").exists());
    let noisy = std::fs::read_to_string(out.join("noisy.csv")).unwrap();
    assert!(noisy
        .lines()
        .nth(1)
        .unwrap()
        .starts_with("circle,0.2,0.1,0,cr-finite,"));
}

#[test]
fn bad_experiment_options_exit_2_before_writing() {
    let d = dir("experiment-bad");
    let out = d.join("never");
    for bad in [
        vec!["--shapes", "hexagon"],
        vec!["--shapes", "square"],
        vec!["--algos", "cr-finite,magic"],
        vec!["--eps", "0.2,x"],
        vec!["--eps", "0"],
        vec!["--noise", "-1"],
        vec!["--seeds", "0"],
        vec!["--data", "/nonexistent/lune"],
    ] {
        let mut a = vec!["experiment", "--out", path(&out), "--quiet"];
        a.extend(bad.iter().copied());
        expect_usage_error(&a);
        assert!(!out.exists(), "{bad:?} created the output folder");
    }
}

/// Issue 17 item 6: `lune graph cr --format svg` draws the RNG edges CR deleted, dashed, with
/// the caption in a band above the drawing and a scale bar below it.
#[test]
fn graph_cr_svg_draws_the_deleted_edges_dashed() {
    let d = dir("cr-svg");
    let pts = save(
        &d,
        "spiral.txt",
        &lune(&["sample", "spiral", "--eps", "0.5"]),
    );
    let count = |kind: &str| {
        ok(&lune(&["graph", kind, "--format", "edges", path(&pts)]))
            .lines()
            .count()
    };
    let (rng, cr) = (count("rng"), count("cr"));
    assert!(
        rng > cr,
        "CR deletes RNG edges on this spiral ({rng} vs {cr})"
    );
    let svg = ok(&lune(&["graph", "cr", "--format", "svg", path(&pts)]));
    let layer = |class: &str| {
        let at = svg
            .find(&format!("<path class=\"{class}\""))
            .unwrap_or_else(|| panic!("no {class} layer"));
        svg[at..at + svg[at..].find("/>").expect("end")].to_string()
    };
    let deleted = layer("deleted");
    assert!(deleted.contains("stroke-dasharray"), "{deleted}");
    assert_eq!(deleted.matches('M').count(), rng - cr);
    assert_eq!(layer("edges").matches('M').count(), cr);
    assert!(!layer("edges").contains("stroke-dasharray"));
    assert!(svg.contains(&format!("{} deleted (dashed red)", rng - cr)));
    assert!(svg.contains("<g class=\"scale-bar\""));
    // Other kinds have nothing deleted, and no such layer.
    let rng_svg = ok(&lune(&["graph", "rng", "--format", "svg", path(&pts)]));
    assert!(!rng_svg.contains("class=\"deleted\"") && rng_svg.contains("class=\"scale-bar\""));
}

/// Issue 19 item 2 and issue 17 item 3: constructions out of range made methods refuse valid
/// input. The crust on near-collinear points (slivers with circumcentres beyond 2^150) and on
/// a zigzag's straight legs, `curve-noisy` on points a few 1e-21 off a line, and the whole
/// `lune demo --shape zigzag`: each now succeeds.
#[test]
fn reconstructions_never_refuse_valid_input_for_a_construction_out_of_range() {
    let d = dir("construction-range");
    let mut near = String::new();
    for i in 0..40 {
        let x = 0.1 * f64::from(i);
        near.push_str(&format!("{x:?} {:?}\n", x / 3.0));
    }
    near.push_str("1 5\n");
    let files = [
        ("near-collinear.txt", near),
        (
            "tiny-y.txt",
            "0 0\n1 7e-21\n2 3e-21\n3 1e-20\n4 6e-21\n".to_string(),
        ),
        (
            "zigzag.txt",
            ok(&lune(&["sample", "zigzag", "--spacing", "0.05"])),
        ),
    ];
    for (name, text) in &files {
        let f = d.join(name);
        std::fs::write(&f, text).unwrap();
        for kind in [
            "crust",
            "nn-crust",
            "conservative-crust",
            "cr",
            "crwn",
            "curve",
            "curve-noisy",
        ] {
            let o = lune(&["graph", kind, path(&f), "--format", "none"]);
            assert_eq!(
                o.status.code(),
                Some(0),
                "{kind} on {name}: {}",
                String::from_utf8_lossy(&o.stderr)
            );
        }
    }
    let o = lune_in(&d, &["demo", "--shape", "zigzag"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let help = ok(&lune(&["demo", "--help"]));
    assert!(
        help.contains("zigzag"),
        "demo --help names every accepted shape"
    );
}

/// Issue 20 deliver 3: `--external NAME=COMMAND` runs a command as a method (points in on
/// stdin, `i j` out); its failures (exit status, timeout, bad output) are failed rows with
/// the reason on stderr, and the run goes on (exit 0).
#[test]
fn experiment_runs_external_commands_and_reports_their_failures() {
    let d = dir("experiment-external");
    let out = d.join("out");
    let nng = format!("nng-ext={LUNE} graph nng - --format edges");
    let o = lune_in(
        &d,
        &[
            "experiment",
            "--out",
            path(&out),
            "--seeds",
            "1",
            "--shapes",
            "circle",
            "--eps",
            "0.2",
            "--algos",
            "nng",
            "--noisy",
            "none",
            "--corners",
            "none",
            "--thesis-noise",
            "none",
            "--data",
            "none",
            "--quiet",
            "--external",
            &nng,
            "--external",
            "cycle=awk '{n++} END {for (i = 0; i < n; i++) print i, (i + 1) % n}' \"$LUNE_POINTS\"",
            "--external",
            "broken=echo bad >&2; exit 3",
            "--external",
            "slow=sleep 30",
            "--external",
            "garbage=echo hello",
            "--external-timeout",
            "0.5",
        ],
    );
    ok(&o);
    let csv = std::fs::read_to_string(out.join("synthetic.csv")).unwrap();
    let row = |name: &str| {
        csv.lines()
            .find(|l| l.split(',').nth(4) == Some(name))
            .unwrap_or_else(|| panic!("{name}: {csv}"))
            .to_string()
    };
    // The external nng is lune's nng, edge for edge: the same scores.
    let fields = |l: &str| l.split(',').skip(6).take(9).collect::<Vec<_>>().join(",");
    assert_eq!(fields(&row("nng")), fields(&row("nng-ext")));
    // The samples of a circle are in curve order: the awk cycle is the truth.
    assert!(row("cycle").contains(",true,true,"), "{}", row("cycle"));
    for name in ["broken", "slow", "garbage"] {
        assert!(row(name).contains(",false,false,"), "{}", row(name));
    }
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("broken failed on 1 of 1 runs") && err.contains("exit status 3: bad"),
        "{err}"
    );
    assert!(
        err.contains("slow failed on 1 of 1 runs") && err.contains("timed out"),
        "{err}"
    );
    assert!(
        err.contains("garbage failed") && err.contains("expected `i j`"),
        "{err}"
    );
    // Bad specifications are usage errors, before anything runs.
    for bad in ["noequals", "crust=echo", "a,b=echo"] {
        let o = lune_in(
            &d,
            &[
                "experiment",
                "--out",
                path(&out),
                "--data",
                "none",
                "--external",
                bad,
            ],
        );
        assert_eq!(o.status.code(), Some(2), "{bad}");
        assert!(o.stdout.is_empty());
    }
}

/// Issue 20 deliver 2: `--heldout tuning|test` runs the held-out families of one half
/// (`--heldout-families` picks some), writes `heldout-HALF.csv` and `.md`, prints the tables;
/// `--eps none` skips the synthetic sweep; bad values are usage errors.
#[test]
fn experiment_runs_the_heldout_families_of_one_half() {
    let d = dir("experiment-heldout");
    let out = d.join("out");
    let run = |half: &str| {
        let o = lune_in(
            &d,
            &[
                "experiment",
                "--out",
                path(&out),
                "--eps",
                "none",
                "--heldout",
                half,
                "--heldout-families",
                "t-junction",
                "--algos",
                "crust,curve",
                "--noisy",
                "none",
                "--corners",
                "none",
                "--thesis-noise",
                "none",
                "--data",
                "none",
                "--quiet",
            ],
        );
        ok(&o)
    };
    for (half, seeds) in [("tuning", 0..1000u64), ("test", 1000..2000)] {
        let table = run(half);
        let csv = std::fs::read_to_string(out.join(format!("heldout-{half}.csv"))).unwrap();
        let md = std::fs::read_to_string(out.join(format!("heldout-{half}.md"))).unwrap();
        let rows: Vec<&str> = csv.lines().skip(1).collect();
        // 2 seeds x 2 stem angles x 3 spacings, two methods.
        assert_eq!(rows.len(), 24, "{csv}");
        for r in &rows {
            let f: Vec<&str> = r.split(',').collect();
            assert!(f[0].starts_with("t-junction "), "{r}");
            assert!(seeds.contains(&f[3].parse::<u64>().unwrap()), "{r}");
            assert!(f[4] == "crust" || f[4] == "curve", "{r}");
        }
        assert!(md.contains(&format!("**t-junction** ({half} half")), "{md}");
        assert!(table.contains(md.trim()), "stdout prints the table");
        assert!(
            !out.join("synthetic.csv").exists(),
            "--eps none skips the sweep"
        );
    }
    for bad in [
        &["experiment", "--heldout", "train"][..],
        &["experiment", "--heldout-families", "arc"],
        &[
            "experiment",
            "--heldout",
            "test",
            "--heldout-families",
            "arc,nope",
        ],
    ] {
        expect_usage_error(bad);
    }
}
