//! Issue 16, item 2: every command that reads points reads every format of `lune_io::formats`
//! (PLY ASCII and binary, CSV/TSV with a header, chosen columns, bare `\r`, Triangle's `.node`,
//! GeoJSON), bad files exit 2 naming the line (or byte offset) with nothing on stdout, and
//! `lune triangulate --format triangle` writes Triangle's files, which read back.

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use lune_predicates::Point;
use serde_json::Value;

const LUNE: &str = env!("CARGO_BIN_EXE_lune");

fn lune(args: &[&str], stdin: &[u8]) -> Output {
    let mut child = Command::new(LUNE)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn lune");
    let mut input = child.stdin.take().expect("stdin");
    let data = stdin.to_vec();
    let writer = std::thread::spawn(move || {
        let _ = input.write_all(&data);
    });
    let out = child.wait_with_output().expect("wait for lune");
    writer.join().expect("stdin writer");
    out
}

fn dir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("lune-formats-tests")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn save(d: &Path, name: &str, bytes: &[u8]) -> String {
    let p = d.join(name);
    std::fs::write(&p, bytes).expect("write");
    p.to_str().expect("path").to_string()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn ok(o: &Output) -> Vec<u8> {
    assert_eq!(o.status.code(), Some(0), "lune failed: {}", stderr(o));
    o.stdout.clone()
}

fn json(o: &Output) -> Value {
    serde_json::from_slice(&ok(o)).expect("JSON")
}

fn fails(o: &Output, needle: &str) {
    assert_eq!(
        o.status.code(),
        Some(2),
        "exit status; stderr {}",
        stderr(o)
    );
    assert!(o.stdout.is_empty(), "stdout not empty");
    assert!(
        stderr(o).contains(needle),
        "stderr {:?} lacks {needle:?}",
        stderr(o)
    );
    assert!(!stderr(o).contains("panicked"), "{}", stderr(o));
}

/// Removes every `*_s` (seconds) member, recursively.
fn strip_times(v: &mut Value) {
    match v {
        Value::Object(m) => {
            m.retain(|k, _| !k.ends_with("_s"));
            m.values_mut().for_each(strip_times);
        }
        Value::Array(a) => a.iter_mut().for_each(strip_times),
        _ => {}
    }
}

const SQUARE: &[[f64; 2]] = &[
    [0.0, 0.0],
    [2.0, 0.0],
    [2.0, 2.0],
    [0.0, 2.0],
    [1.0, 0.5],
    [0.3, 1.7],
];

fn square_points() -> Vec<Point> {
    SQUARE.iter().map(|&[x, y]| Point::new(x, y)).collect()
}

fn plain_text() -> String {
    SQUARE
        .iter()
        .map(|p| format!("{:?} {:?}\n", p[0], p[1]))
        .collect()
}

/// `lune triangulate` of the square set in the plain format: the reference output.
fn reference() -> Vec<u8> {
    ok(&lune(&["triangulate", "-"], plain_text().as_bytes()))
}

#[test]
fn the_ply_lune_sample_writes_feeds_graph_compare_triangulate_and_eval() {
    let d = dir("sample-ply");
    let ply = ok(&lune(
        &[
            "sample", "circle", "--eps", "0.2", "--seed", "4", "--format", "ply",
        ],
        b"",
    ));
    let ply_path = save(&d, "circle.ply", &ply);
    let txt = ok(&lune(
        &["sample", "circle", "--eps", "0.2", "--seed", "4"],
        b"",
    ));
    let txt_path = save(&d, "circle.txt", &txt);
    // The issue's failing commands, on the very file `lune sample` writes.
    let from_ply = ok(&lune(&["graph", "cr", &ply_path], b""));
    assert_eq!(from_ply, ok(&lune(&["graph", "cr", &txt_path], b"")));
    let cr = save(&d, "cr.json", &from_ply);
    let ev = json(&lune(
        &["eval", "--truth", &ply_path, "--format", "json", &cr],
        b"",
    ));
    assert_eq!(ev["edges"]["exact"], Value::Bool(true));
    // compare's JSON, times aside, is the same from either file.
    let untimed = |o: &Output| {
        let mut v = json(o);
        strip_times(&mut v);
        v
    };
    assert_eq!(
        untimed(&lune(&["compare", "--format", "json", &ply_path], b"")),
        untimed(&lune(&["compare", "--format", "json", &txt_path], b""))
    );
    // From standard input too (detected by content).
    assert_eq!(ok(&lune(&["graph", "cr", "-"], &ply)), from_ply);
    // A binary little-endian PLY of the same points and edges: the same scores.
    let c = lune_io::ply::read(std::str::from_utf8(&ply).unwrap()).unwrap();
    let bin = save(
        &d,
        "circle-bin.ply",
        &lune_io::ply::write_binary(&c.points, &c.edges),
    );
    assert_eq!(ok(&lune(&["graph", "cr", &bin], b"")), from_ply);
    let ev2 = json(&lune(
        &["eval", "--truth", &bin, "--format", "json", &cr],
        b"",
    ));
    assert_eq!(ev2, ev);
    // eval's --points in another format: a CSV with a header.
    let csv: String = std::iter::once("x,y\n".to_string())
        .chain(c.points.iter().map(|p| format!("{:?},{:?}\n", p.x, p.y)))
        .collect();
    let csv_path = save(&d, "circle.csv", csv.as_bytes());
    let truth_edges: String = c.edges.iter().map(|(a, b)| format!("{a} {b}\n")).collect();
    let te = save(&d, "truth.txt", truth_edges.as_bytes());
    let ev3 = json(&lune(
        &[
            "eval", "--truth", &te, "--points", &csv_path, "--format", "json", &cr,
        ],
        b"",
    ));
    assert_eq!(ev3["edges"]["exact"], Value::Bool(true));
}

#[test]
fn every_format_gives_the_plain_files_triangulation() {
    let d = dir("every-format");
    let want = reference();
    let pts = square_points();
    let csv: String = std::iter::once("\"X\",\"Y\"\r\n".to_string())
        .chain(SQUARE.iter().map(|p| format!("{:?},{:?}\r\n", p[0], p[1])))
        .collect();
    let tsv3: String = std::iter::once("id\tx\ty\n".to_string())
        .chain(
            SQUARE
                .iter()
                .enumerate()
                .map(|(i, p)| format!("{i}\t{:?}\t{:?}\n", p[0], p[1])),
        )
        .collect();
    let cr3: String = SQUARE
        .iter()
        .map(|p| format!("{:?}\t{:?}\t1\r", p[0], p[1]))
        .collect();
    let node = lune_io::formats::triangle::write_node(&pts, &[]);
    let geo = format!(
        "{{\"type\": \"Feature\", \"properties\": {{}},\n \"geometry\": {{\"type\": \"MultiPoint\", \"coordinates\": [{}]}}}}",
        SQUARE.iter().map(|p| format!("[{:?}, {:?}, 0]", p[0], p[1])).collect::<Vec<_>>().join(", ")
    );
    let bin = lune_io::ply::write_binary(&pts, &[]);
    let cases: Vec<(&str, Vec<u8>, Vec<&str>)> = vec![
        ("a.csv", csv.into_bytes(), vec![]),
        ("b.tsv", tsv3.clone().into_bytes(), vec!["--columns", "x,y"]),
        ("b2.tsv", tsv3.into_bytes(), vec!["--columns", "2,3"]),
        ("c.txt", cr3.into_bytes(), vec!["--columns", "1,2"]),
        ("d.node", node.clone().into_bytes(), vec![]),
        ("e.geojson", geo.into_bytes(), vec![]),
        ("f.ply", bin, vec![]),
    ];
    for (name, bytes, extra) in &cases {
        let path = save(&d, name, bytes);
        let mut args = vec!["triangulate"];
        args.extend(extra.iter().copied());
        args.push(&path);
        assert_eq!(ok(&lune(&args, b"")), want, "{name}");
    }
    // A .node on standard input needs --input-format node; a forced format wins over content.
    assert_eq!(
        ok(&lune(
            &["triangulate", "--input-format", "node", "-"],
            node.as_bytes()
        )),
        want
    );
    fails(&lune(&["triangulate", "-"], node.as_bytes()), "--columns");
    fails(
        &lune(
            &["triangulate", "--input-format", "ply", "-"],
            plain_text().as_bytes(),
        ),
        "PLY line 1",
    );
    // graph reads them the same way.
    let g = ok(&lune(&["graph", "rng", "-"], plain_text().as_bytes()));
    let node_path = d.join("d.node");
    assert_eq!(
        ok(&lune(&["graph", "rng", node_path.to_str().unwrap()], b"")),
        g
    );
}

#[test]
fn more_columns_are_refused_with_a_message_naming_the_option() {
    let crawl = b"51.8\t267.0525397\t1\r51\t283.6979167\t1\r56\t290.1805556\t1\r64.7\t260.8\t1\r";
    for cmd in [vec!["triangulate", "-"], vec!["graph", "cr", "-"]] {
        fails(&lune(&cmd, crawl), "--columns");
        fails(&lune(&cmd, crawl), "line 1");
    }
    // compare's --columns lays out panels; its input option is --input-columns, and says so.
    fails(&lune(&["compare", "-"], crawl), "--input-columns");
    ok(&lune(
        &["compare", "--input-columns", "1,2", "--format", "json", "-"],
        crawl,
    ));
    ok(&lune(&["graph", "cr", "--columns", "1,2", "-"], crawl));
    ok(&lune(
        &["graph", "cr", "--input-columns", "1,2", "-"],
        crawl,
    ));
    // Bad --columns values are usage errors.
    fails(
        &lune(&["graph", "cr", "--columns", "0,1", "-"], crawl),
        "from 1",
    );
    fails(
        &lune(&["graph", "cr", "--columns", "1", "-"], crawl),
        "two columns",
    );
    fails(
        &lune(&["graph", "cr", "--columns", "x,y", "-"], crawl),
        "no header",
    );
    fails(
        &lune(&["graph", "cr", "--columns", "1,5", "-"], crawl),
        "column 5",
    );
    // The contract's own cases keep their message.
    fails(
        &lune(&["triangulate", "-"], b"0 0\n1 2 3\n"),
        "line 2: expected two numbers `x y`, found 3",
    );
}

#[test]
fn bad_files_of_every_format_exit_2_naming_the_place() {
    let d = dir("bad");
    let bin = lune_io::ply::write_binary(&square_points(), &[(0, 1)]);
    let cut = save(&d, "cut.ply", &bin[..bin.len() - 3]);
    let cases: Vec<(String, Vec<&str>, &str)> = vec![
        (cut, vec![], "byte "),
        (save(&d, "be.ply", b"ply\nformat binary_big_endian 1.0\nelement vertex 0\nend_header\n"), vec![], "line 2"),
        (save(&d, "a.ply", b"ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nend_header\n0 0\n1 nan\n"), vec![], "line 8"),
        (save(&d, "h.csv", b"x,y\n0,0\nab,cd\n"), vec![], "line 3"),
        (save(&d, "r.tsv", b"a\tb\tc\n1\t2\t3\n4\t5\n"), vec!["--columns", "a,b"], "line 3"),
        (save(&d, "n.node", b"3 2 0 0\n1 0 0\n2 1 0\n4 0 1\n"), vec![], "node line 4"),
        (save(&d, "short.node", b"3 2 0 0\n1 0 0\n"), vec![], "ends after 1 of the 3"),
        (save(&d, "g.json", b"{\"type\": \"MultiPoint\",\n \"coordinates\": [[0, 0],\n [1, 1e999]]}"), vec![], "GeoJSON line 3"),
        (save(&d, "p.json", b"{\"type\": \"Polygon\", \"coordinates\": []}"), vec![], "Polygon"),
        (save(&d, "e.csv", b"x,y\n"), vec![], "no points"),
        (save(&d, "cr.txt", b"0 0\r1 1\r2 x\r"), vec![], "line 3"),
    ];
    for (path, extra, needle) in &cases {
        for cmd in ["triangulate", "graph"] {
            let mut args = vec![cmd];
            if cmd == "graph" {
                args.push("rng");
            }
            args.extend(extra.iter().copied());
            args.push(path);
            fails(&lune(&args, b""), needle);
        }
    }
}

#[test]
fn triangle_output_reads_back() {
    let d = dir("triangle");
    let prefix = d.join("mesh");
    let prefix = prefix.to_str().unwrap();
    // Duplicates and a collinear hull point: the .node keeps every input point.
    let text = "0 0\n2 0\n2 2\n0 2\n1 0.5\n1 0\n0.3 1.7\n2 2\n";
    let o = lune(
        &["triangulate", "--format", "triangle", "-o", prefix, "-"],
        text.as_bytes(),
    );
    assert!(ok(&o).is_empty(), "nothing on stdout");
    let tri = json(&lune(&["triangulate", "-"], text.as_bytes()));
    // The .node reads back (by extension) to the same triangulation, points bit for bit.
    let node_path = format!("{prefix}.node");
    assert_eq!(json(&lune(&["triangulate", &node_path], b"")), tri);
    // .ele: a header `T 3 0`, rows `t a b c` numbered from 0: the JSON triangles.
    let ele = std::fs::read_to_string(format!("{prefix}.ele")).unwrap();
    let rows: Vec<Vec<u64>> = ele
        .lines()
        .map(|l| l.split('#').next().unwrap())
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split_whitespace().map(|t| t.parse().unwrap()).collect())
        .collect();
    let triangles = tri["triangles"].as_array().unwrap();
    assert_eq!(rows[0], vec![triangles.len() as u64, 3, 0]);
    for (k, (row, t)) in rows[1..].iter().zip(triangles).enumerate() {
        let t: Vec<u64> = t
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_u64().unwrap())
            .collect();
        assert_eq!(row[0], k as u64);
        assert_eq!(&row[1..], &t[..]);
    }
    assert_eq!(rows.len(), triangles.len() + 1);
    // .poly: no vertices (they are in the .node), the hull segments, no holes.
    let poly = std::fs::read_to_string(format!("{prefix}.poly")).unwrap();
    let rows: Vec<&str> = poly.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(rows[0], "0 2 0 1");
    assert_eq!(rows[1], "5 1");
    let segs: Vec<(u64, u64)> = rows[2..7]
        .iter()
        .map(|r| {
            let f: Vec<u64> = r.split_whitespace().map(|t| t.parse().unwrap()).collect();
            (f[1], f[2])
        })
        .collect();
    // The hull of the square with 1 0 (index 5) on its bottom side.
    assert_eq!(segs, vec![(0, 3), (0, 5), (1, 2), (1, 5), (2, 3)]);
    assert_eq!(rows[7], "0");
    // Boundary markers: 1 on the hull vertices, 0 inside and on the duplicate copy.
    let node = std::fs::read_to_string(&node_path).unwrap();
    let markers: Vec<&str> = node
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .map(|l| l.split_whitespace().last().unwrap())
        .collect();
    assert_eq!(markers, ["1", "1", "1", "1", "0", "1", "0", "0"]);
    // Collinear input: no triangles, the path as segments.
    let p2 = format!("{prefix}-line");
    ok(&lune(
        &["triangulate", "--format", "triangle", "-o", &p2, "-"],
        b"0 0\n2 0\n1 0\n",
    ));
    let poly = std::fs::read_to_string(format!("{p2}.poly")).unwrap();
    assert!(poly.contains("\n2 1\n0 0 2 1\n1 1 2 1\n"), "{poly}");
    assert!(std::fs::read_to_string(format!("{p2}.ele"))
        .unwrap()
        .contains("\n0 3 0\n"));
}

#[test]
fn triangle_output_needs_a_prefix_and_writes_nothing_on_bad_input() {
    let d = dir("triangle-bad");
    let prefix = d.join("m");
    let prefix = prefix.to_str().unwrap();
    fails(
        &lune(
            &["triangulate", "--format", "triangle", "-"],
            b"0 0\n1 0\n0 1\n",
        ),
        "-o PREFIX",
    );
    fails(
        &lune(&["triangulate", "-o", prefix, "-"], b"0 0\n1 0\n0 1\n"),
        "--format triangle",
    );
    fails(
        &lune(
            &["triangulate", "--format", "triangle", "-o", prefix, "-"],
            b"0 0\n1 x\n",
        ),
        "line 2",
    );
    let left: Vec<_> = std::fs::read_dir(&d).unwrap().collect();
    assert!(left.is_empty(), "files written: {left:?}");
    // An unwritable prefix: exit 1, no part files left.
    let o = lune(
        &[
            "triangulate",
            "--format",
            "triangle",
            "-o",
            "/nonexistent/lune/m",
            "-",
        ],
        b"0 0\n1 0\n0 1\n",
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
}

#[test]
fn help_teaches_the_formats() {
    for cmd in ["triangulate", "graph", "compare", "eval"] {
        let h = String::from_utf8(ok(&lune(&[cmd, "--help"], b""))).unwrap();
        for needle in [
            "--input-format",
            "INPUT FORMATS",
            "ply",
            "geojson",
            ".node",
            "header",
        ] {
            assert!(h.contains(needle), "{cmd} --help lacks {needle:?}");
        }
    }
    let h = String::from_utf8(ok(&lune(&["triangulate", "--help"], b""))).unwrap();
    assert!(
        h.contains("--format triangle") || h.contains("triangle"),
        "{h}"
    );
    assert!(h.contains("PREFIX.node"));
}

// ---------------------------------------------------------------- serve's import

fn post(addr: SocketAddr, body: &[u8]) -> (u16, Value) {
    let mut s = TcpStream::connect(addr).expect("connect");
    let head = format!(
        "POST /api/import HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\nContent-Length: {}\r\n\r\n",
        body.len()
    );
    s.write_all(head.as_bytes()).unwrap();
    s.write_all(body).unwrap();
    let mut out = Vec::new();
    s.read_to_end(&mut out).unwrap();
    let split = out.windows(4).position(|w| w == b"\r\n\r\n").unwrap();
    let status: u16 = String::from_utf8_lossy(&out[..split])
        .split(' ')
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    let head = String::from_utf8_lossy(&out[..split]).to_ascii_lowercase();
    assert!(!head.contains("chunked"), "a plain body");
    (
        status,
        serde_json::from_slice(&out[split + 4..]).expect("JSON"),
    )
}

#[test]
fn the_page_imports_every_detected_format() {
    use lune_cli::serve::{ServeOptions, Server};
    let server = Server::bind(ServeOptions {
        port: 0,
        threads: 1,
        verbose: false,
        ..ServeOptions::default()
    })
    .unwrap();
    let addr = server.addr();
    let handle = server.handle();
    let thread = std::thread::spawn(move || server.run());
    let want = serde_json::json!([[0.0, 0.0], [1.0, 0.5]]);
    let pts = [Point::new(0.0, 0.0), Point::new(1.0, 0.5)];
    for body in [
        b"0 0\n1 0.5\n".to_vec(),
        b"x,y\n0,0\n1,0.5\n".to_vec(),
        b"0 0\r1 0.5\r".to_vec(),
        lune_io::ply::write(&pts, &[(0, 1)]).into_bytes(),
        lune_io::ply::write_binary(&pts, &[]),
        b"{\"type\":\"MultiPoint\",\"coordinates\":[[0,0],[1,0.5]]}".to_vec(),
    ] {
        let (status, v) = post(addr, &body);
        assert_eq!(status, 200, "{v}");
        assert_eq!(v["points"], want);
    }
    let (status, v) = post(addr, b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 q\n");
    assert_eq!(status, 400);
    assert!(v["error"].as_str().unwrap().contains("PLY line 7"), "{v}");
    let (status, v) = post(addr, b"");
    assert_eq!((status, v["points"].clone()), (200, serde_json::json!([])));
    handle.shutdown();
    let _ = thread.join();
}
