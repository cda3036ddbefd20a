//! HTTP-level tests of `lune serve`: the server runs on an ephemeral loopback
//! port in this process; requests are written by hand on a `TcpStream`, so
//! the tests see exactly the bytes a browser would.

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::time::{Duration, Instant};

use lune_cli::serve::{
    ServeOptions, Server, ServerHandle, Timeouts, MAX_BODY_BYTES, MAX_HEAD_BYTES, MAX_POINTS,
};
use serde_json::Value;

/// A server on 127.0.0.1:0 answering in a background thread.
struct Running {
    addr: SocketAddr,
    handle: ServerHandle,
    thread: Option<std::thread::JoinHandle<()>>,
}

impl Running {
    fn start() -> Running {
        Running::with(2, Timeouts::default())
    }

    fn with(threads: usize, timeouts: Timeouts) -> Running {
        let server = Server::bind(ServeOptions {
            port: 0,
            threads,
            verbose: false,
            timeouts,
        })
        .expect("bind an ephemeral loopback port");
        let addr = server.addr();
        let handle = server.handle();
        let thread = std::thread::spawn(move || server.run());
        Running {
            addr,
            handle,
            thread: Some(thread),
        }
    }
}

impl Drop for Running {
    fn drop(&mut self) {
        self.handle.shutdown();
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// The status, the headers (lower-case names) and the body of a response.
struct Reply {
    status: u16,
    headers: Vec<(String, String)>,
    body: Vec<u8>,
}

impl Reply {
    fn json(&self) -> Value {
        serde_json::from_slice(&self.body).unwrap_or_else(|e| {
            panic!(
                "response is not JSON ({e}): {}",
                String::from_utf8_lossy(&self.body)
            )
        })
    }

    fn header(&self, name: &str) -> Option<&str> {
        self.headers
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_str())
    }

    fn error(&self) -> String {
        self.json()["error"]
            .as_str()
            .unwrap_or_default()
            .to_string()
    }
}

/// Sends raw request bytes and reads the whole response (the request asks
/// for `Connection: close`).
fn raw(addr: SocketAddr, request: &[u8]) -> Reply {
    let mut s = TcpStream::connect(addr).expect("connect");
    s.set_read_timeout(Some(Duration::from_secs(60))).ok();
    s.write_all(request).expect("write request");
    let mut out = Vec::new();
    s.read_to_end(&mut out).expect("read response");
    let split = out
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .expect("a header block");
    let head = String::from_utf8_lossy(&out[..split]).to_string();
    let mut lines = head.split("\r\n");
    let status_line = lines.next().unwrap_or_default();
    let status: u16 = status_line
        .split(' ')
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| panic!("bad status line {status_line:?}"));
    let headers = lines
        .filter_map(|l| l.split_once(':'))
        .map(|(n, v)| (n.trim().to_ascii_lowercase(), v.trim().to_string()))
        .collect();
    let mut body = out[split + 4..].to_vec();
    if head
        .to_ascii_lowercase()
        .contains("transfer-encoding: chunked")
    {
        body = dechunk(&body);
    }
    Reply {
        status,
        headers,
        body,
    }
}

fn dechunk(mut data: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    loop {
        let Some(end) = data.windows(2).position(|w| w == b"\r\n") else {
            return out;
        };
        let len_text = String::from_utf8_lossy(&data[..end]).to_string();
        let len = usize::from_str_radix(len_text.split(';').next().unwrap_or("0").trim(), 16)
            .unwrap_or(0);
        if len == 0 {
            return out;
        }
        out.extend_from_slice(&data[end + 2..end + 2 + len]);
        data = &data[end + 2 + len + 2..];
    }
}

fn get(addr: SocketAddr, path: &str) -> Reply {
    let req = format!("GET {path} HTTP/1.1\r\nHost: {addr}\r\nConnection: close\r\n\r\n");
    raw(addr, req.as_bytes())
}

fn post(addr: SocketAddr, path: &str, body: &str) -> Reply {
    let mut req = format!(
        "POST {path} HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
        body.len()
    )
    .into_bytes();
    req.extend_from_slice(body.as_bytes());
    raw(addr, &req)
}

fn pairs(edges: &[(u32, u32)]) -> Vec<(usize, usize)> {
    edges
        .iter()
        .map(|&(i, j)| (i as usize, j as usize))
        .collect()
}

fn edges_of(v: &Value) -> Vec<(usize, usize)> {
    v.as_array()
        .expect("an edge array")
        .iter()
        .map(|e| {
            (
                e[0].as_u64().expect("index") as usize,
                e[1].as_u64().expect("index") as usize,
            )
        })
        .collect()
}

#[test]
fn binds_loopback_only() {
    let s = Running::start();
    assert!(s.addr.ip().is_loopback(), "bound to {}", s.addr);
    assert_ne!(s.addr.port(), 0);
}

#[test]
fn serves_the_page_and_its_assets() {
    let s = Running::start();
    let page = get(s.addr, "/");
    assert_eq!(page.status, 200);
    assert!(page
        .header("content-type")
        .unwrap_or("")
        .starts_with("text/html"));
    let html = String::from_utf8_lossy(&page.body);
    assert!(html.contains("<canvas id=\"canvas-main\""), "{html}");
    assert!(html.contains("src=\"/app.js\""));
    // Nothing is fetched from another host.
    assert!(!html.contains("http://") && !html.contains("https://"));
    let js = get(s.addr, "/app.js");
    assert_eq!(js.status, 200);
    assert!(js
        .header("content-type")
        .unwrap_or("")
        .starts_with("text/javascript"));
    let js_text = String::from_utf8_lossy(&js.body);
    assert!(js_text.contains("window.lune"));
    assert!(!js_text.contains("https://"));
    let css = get(s.addr, "/style.css");
    assert_eq!(css.status, 200);
    assert!(css
        .header("content-type")
        .unwrap_or("")
        .starts_with("text/css"));
}

#[test]
fn unknown_path_is_404_and_wrong_method_is_405() {
    let s = Running::start();
    let r = get(s.addr, "/etc/passwd");
    assert_eq!(r.status, 404);
    assert!(r.error().contains("no such page"));
    let r = get(s.addr, "/api/compute");
    assert_eq!(r.status, 405);
    assert!(r.error().contains("POST"));
    let r = post(s.addr, "/", "{}");
    assert_eq!(r.status, 405);
}

#[test]
fn foreign_host_header_is_refused() {
    let s = Running::start();
    let req = "GET / HTTP/1.1\r\nHost: evil.example:80\r\nConnection: close\r\n\r\n";
    let r = raw(s.addr, req.as_bytes());
    assert_eq!(r.status, 403);
    let req = format!(
        "GET / HTTP/1.1\r\nHost: localhost:{}\r\nConnection: close\r\n\r\n",
        s.addr.port()
    );
    assert_eq!(raw(s.addr, req.as_bytes()).status, 200);
}

#[test]
fn info_lists_limits_layers_presets() {
    let s = Running::start();
    let r = get(s.addr, "/api/info");
    assert_eq!(r.status, 200);
    let v = r.json();
    assert_eq!(v["limits"]["max_points"], MAX_POINTS);
    assert_eq!(v["limits"]["max_body_bytes"], MAX_BODY_BYTES);
    let presets = v["presets"].as_array().expect("presets");
    assert!(presets.iter().any(|p| p == "circle"));
}

#[test]
fn info_layers_are_the_method_table() {
    let s = Running::start();
    let v = get(s.addr, "/api/info").json();
    let names: Vec<&str> = v["layers"]
        .as_array()
        .expect("layers")
        .iter()
        .map(|l| l["name"].as_str().expect("name"))
        .collect();
    let mut want = vec!["voronoi"];
    want.extend(lune_methods::methods().iter().map(|m| m.name));
    assert_eq!(names, want);
    assert_eq!(
        v["layers"][1]["summary"],
        lune_methods::methods()[0].summary
    );
}

#[test]
fn rescaled_input_is_answered_in_its_own_units() {
    // Beyond the exact domain: the triangulation rescales by a power of two,
    // as the CLI's does; the answer is in the input's units.
    let s = Running::start();
    let pts = [
        [0.0, 0.0],
        [1e300, 0.0],
        [0.0, 1e300],
        [1e300, 1e300],
        [4e299, 3e299],
    ];
    let body = serde_json::json!({
        "points": pts,
        "layers": ["delaunay", "cr", "crwn", "voronoi", "curve-noisy"],
        "radius": 4e299,
    })
    .to_string();
    let r = post(s.addr, "/api/compute", &body);
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    let v = r.json();
    assert_eq!(v["errors"], serde_json::json!({}));
    let points: Vec<_> = pts
        .iter()
        .map(|&[x, y]| lune_delaunay::Point::new(x, y))
        .collect();
    let tri = lune_delaunay::triangulate(&points, lune_delaunay::Algorithm::DivideAndConquer)
        .expect("rescaled");
    assert!(!tri.scale().is_identity());
    let want: Vec<_> = tri
        .edges()
        .into_iter()
        .map(|(a, b)| (a.index(), b.index()))
        .collect();
    assert_eq!(edges_of(&v["layers"]["delaunay"]["edges"]), want);
    // The centre's Voronoi vertices lie inside the square, in input units.
    for p in v["layers"]["voronoi"]["vertices"]
        .as_array()
        .expect("vertices")
    {
        let (x, y) = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
        assert!(
            x.abs() < 1e301 && y.abs() < 1e301 && x.abs().max(y.abs()) > 1e298,
            "{p}"
        );
    }
    assert_eq!(v["layers"]["crwn"]["radius"].as_f64(), Some(4e299));
    for d in v["layers"]["cr"]["deleted"].as_array().expect("deleted") {
        assert!(d[2].as_f64().unwrap() > 1e299, "{d}");
    }
}

#[test]
fn delaunay_layer_equals_the_library_on_a_square_with_a_duplicate() {
    let s = Running::start();
    let body = r#"{"points": [[0,0],[1,0],[1,1],[0,1],[1,0]], "layers": ["delaunay"]}"#;
    let r = post(s.addr, "/api/compute", body);
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    let v = r.json();
    assert_eq!(v["n"], 5);
    assert_eq!(v["distinct"], 4);
    assert_eq!(v["duplicates"], 1);
    let got = edges_of(&v["layers"]["delaunay"]["edges"]);
    let pts: Vec<_> = [[0., 0.], [1., 0.], [1., 1.], [0., 1.], [1., 0.]]
        .iter()
        .map(|&[x, y]| lune_delaunay::Point::new(x, y))
        .collect();
    let tri = lune_delaunay::triangulate(&pts, lune_delaunay::Algorithm::DivideAndConquer)
        .expect("triangulate");
    let want: Vec<_> = tri
        .edges()
        .into_iter()
        .map(|(a, b)| (a.index(), b.index()))
        .collect();
    assert_eq!(got, want);
    assert_eq!(got.len(), 5, "a square has 4 sides and one diagonal");
    // The table row agrees with the edges.
    let row = &v["table"][0];
    assert_eq!(row["layer"], "delaunay");
    assert_eq!(row["edges"], 5);
    assert_eq!(row["components"], 1);
    assert_eq!(row["max_degree"], 3);
    let len = row["length"].as_f64().expect("length");
    assert!((len - (4.0 + 2f64.sqrt())).abs() < 1e-12, "{len}");
}

#[test]
fn zero_one_two_points_and_collinear_sets_are_answered() {
    let s = Running::start();
    for (body, edges) in [
        (r#"{"points": [], "layers": ["delaunay"]}"#, 0),
        (r#"{"points": [[3,4]], "layers": ["delaunay"]}"#, 0),
        (r#"{"points": [[3,4],[5,6]], "layers": ["delaunay"]}"#, 1),
        (
            r#"{"points": [[0,0],[2,0],[1,0],[3,0]], "layers": ["delaunay"]}"#,
            3,
        ),
    ] {
        let r = post(s.addr, "/api/compute", body);
        assert_eq!(
            r.status,
            200,
            "{body}: {}",
            String::from_utf8_lossy(&r.body)
        );
        let got = edges_of(&r.json()["layers"]["delaunay"]["edges"]);
        assert_eq!(got.len(), edges, "{body}");
    }
    // Collinear: the path in sorted order.
    let r = post(
        s.addr,
        "/api/compute",
        r#"{"points": [[0,0],[2,0],[1,0],[3,0]], "layers": ["delaunay"]}"#,
    );
    assert_eq!(
        edges_of(&r.json()["layers"]["delaunay"]["edges"]),
        vec![(0, 2), (1, 2), (1, 3)]
    );
}

#[test]
fn bad_requests_get_4xx_with_a_message_and_the_server_keeps_running() {
    let s = Running::start();
    let cases: &[(&str, u16, &str)] = &[
        ("{\"points\": [[0,0],", 400, "malformed JSON"),
        ("not json", 400, "malformed JSON"),
        (r#"{"points": [[NaN, 0]]}"#, 400, "malformed JSON"),
        (r#"{"points": [[Infinity, 0]]}"#, 400, "malformed JSON"),
        (r#"{"points": [[1e999, 0]]}"#, 400, "malformed JSON"),
        (r#"{"points": [[0, "1"]]}"#, 400, "point 0"),
        (r#"{"points": [[0, 1, 2]]}"#, 400, "point 0"),
        (
            r#"{"points": [], "layers": ["bogus"]}"#,
            400,
            "unknown layer",
        ),
        (r#"{"points": [], "layers": ["beta=0.5"]}"#, 400, ">= 1"),
        (
            r#"{"points": [], "layers": ["beta-circle=nan"]}"#,
            400,
            "finite",
        ),
        (r#"{"points": [], "hull": "round"}"#, 400, "hull"),
        (r#"{"points": [], "radius": -1}"#, 400, "radius"),
    ];
    for (body, status, needle) in cases {
        let r = post(s.addr, "/api/compute", body);
        assert_eq!(
            r.status,
            *status,
            "{body}: {}",
            String::from_utf8_lossy(&r.body)
        );
        assert!(r.error().contains(needle), "{body}: {:?}", r.error());
    }
    let ok = post(
        s.addr,
        "/api/compute",
        r#"{"points": [[0,0],[1,0],[0,1]], "layers": ["delaunay"]}"#,
    );
    assert_eq!(ok.status, 200);
    // Issue 19 item 1: coordinates spanning 2^-997 to 2^997 used to be
    // refused (400, "cannot be triangulated"); every finite input is exact now.
    let wide = post(
        s.addr,
        "/api/compute",
        r#"{"points": [[1e300, 0], [0, 1e-300], [1, 1]], "layers": ["delaunay"]}"#,
    );
    assert_eq!(wide.status, 200, "{}", String::from_utf8_lossy(&wide.body));
}

#[test]
fn too_many_points_is_413() {
    let s = Running::start();
    let mut body = String::from(r#"{"points": ["#);
    for i in 0..=MAX_POINTS {
        if i > 0 {
            body.push(',');
        }
        body.push_str("[0,0]");
    }
    body.push_str("]}");
    assert!(body.len() < MAX_BODY_BYTES);
    let r = post(s.addr, "/api/compute", &body);
    assert_eq!(r.status, 413);
    assert!(r.error().contains("limit"), "{}", r.error());
}

#[test]
fn too_large_a_body_is_413() {
    let s = Running::start();
    let body = " ".repeat(MAX_BODY_BYTES + 1);
    let r = post(s.addr, "/api/compute", &body);
    assert_eq!(r.status, 413);
    assert!(r.error().contains("exceeds"), "{}", r.error());
    // Chunked, without a length: the limit is enforced while reading.
    let mut req = format!(
        "POST /api/compute HTTP/1.1\r\nHost: {}\r\nTransfer-Encoding: chunked\r\nConnection: close\r\n\r\n",
        s.addr
    )
    .into_bytes();
    let chunk = vec![b' '; 1 << 20];
    for _ in 0..17 {
        req.extend_from_slice(format!("{:x}\r\n", chunk.len()).as_bytes());
        req.extend_from_slice(&chunk);
        req.extend_from_slice(b"\r\n");
    }
    req.extend_from_slice(b"0\r\n\r\n");
    let r = raw(s.addr, &req);
    assert_eq!(r.status, 413);
    assert_eq!(get(s.addr, "/api/info").status, 200, "still running");
}

#[test]
fn import_uses_the_cli_parser() {
    let s = Running::start();
    let r = post(s.addr, "/api/import", "# a comment\n1 2\n3,4\n-0 .5\n");
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    let v = r.json();
    assert_eq!(
        v["points"],
        serde_json::json!([[1.0, 2.0], [3.0, 4.0], [-0.0, 0.5]])
    );
    let r = post(s.addr, "/api/import", "1 2\n3 nan\n");
    assert_eq!(r.status, 400);
    assert!(r.error().contains('2'), "names the line: {}", r.error());
    let r = post(s.addr, "/api/import", "");
    assert_eq!(r.status, 200);
    assert_eq!(r.json()["points"], serde_json::json!([]));
}

#[test]
fn preset_samples_a_catalog_curve() {
    let s = Running::start();
    let r = post(
        s.addr,
        "/api/preset",
        r#"{"curve": "circle", "n": 40, "seed": 3}"#,
    );
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    let v = r.json();
    let pts = v["points"].as_array().expect("points");
    assert_eq!(pts.len(), 40);
    for p in pts {
        let (x, y) = (p[0].as_f64().unwrap_or(9.), p[1].as_f64().unwrap_or(9.));
        assert!(
            ((x * x + y * y).sqrt() - 1.0).abs() < 1e-9,
            "on the unit circle"
        );
    }
    assert_eq!(
        edges_of(&v["truth"]).len(),
        40,
        "a closed curve's truth wraps"
    );
    let r = post(s.addr, "/api/preset", r#"{"curve": "nonsense", "n": 40}"#);
    assert_eq!(r.status, 400);
    assert!(r.error().contains("unknown preset"));
}

#[test]
fn parallel_requests_are_all_answered() {
    let s = Running::start();
    let addr = s.addr;
    let workers: Vec<_> = (0..8)
        .map(|k| {
            std::thread::spawn(move || {
                let body = format!(
                    r#"{{"points": [[0,0],[{k},1],[2,{k}],[5,5]], "layers": ["delaunay"]}}"#
                );
                post(addr, "/api/compute", &body).status
            })
        })
        .collect();
    for w in workers {
        assert_eq!(w.join().expect("worker"), 200);
    }
}

/// Points on a coarse grid (ties everywhere) plus a few off-grid points,
/// from a seed; duplicates included on purpose.
fn grid_points(seed: u64, n: usize) -> Vec<[f64; 2]> {
    let mut s = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        s
    };
    (0..n)
        .map(|k| {
            if k % 7 == 6 {
                [
                    (next() % 1000) as f64 / 100.0,
                    (next() % 1000) as f64 / 100.0,
                ]
            } else {
                [(next() % 6) as f64, (next() % 6) as f64]
            }
        })
        .collect()
}

fn compute(addr: SocketAddr, points: &[[f64; 2]], layers: &[&str]) -> Value {
    let body = serde_json::json!({ "points": points, "layers": layers }).to_string();
    let r = post(addr, "/api/compute", &body);
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    r.json()
}

fn oracle_edges(e: Vec<(u32, u32)>) -> Vec<(usize, usize)> {
    e.into_iter()
        .map(|(i, j)| (i as usize, j as usize))
        .collect()
}

#[test]
fn graph_layers_match_the_exact_oracles_on_grid_points_with_ties() {
    let s = Running::start();
    for seed in 1..=12u64 {
        let pts = grid_points(seed, 5 + (seed as usize * 3) % 20);
        let v = compute(
            s.addr,
            &pts,
            &["gabriel", "rng", "nng", "beta=1.5", "beta-circle=1.2"],
        );
        let got = |k: &str| edges_of(&v["layers"][k]["edges"]);
        assert_eq!(
            got("gabriel"),
            oracle_edges(lune_oracle::graphs::gabriel(&pts)),
            "seed {seed}"
        );
        assert_eq!(
            got("rng"),
            oracle_edges(lune_oracle::graphs::rng(&pts)),
            "seed {seed}"
        );
        assert_eq!(
            got("nng"),
            oracle_edges(lune_oracle::graphs::nng(&pts)),
            "seed {seed}"
        );
        assert_eq!(
            got("beta=1.5"),
            oracle_edges(lune_oracle::graphs::beta_lune(&pts, 1.5)),
            "seed {seed}"
        );
        assert_eq!(
            got("beta-circle=1.2"),
            oracle_edges(lune_oracle::graphs::beta_circle(&pts, 1.2)),
            "seed {seed}"
        );
    }
}

#[test]
fn every_layer_equals_its_library_call() {
    let s = Running::start();
    let kinds = [
        "delaunay",
        "gabriel",
        "rng",
        "beta=1.7",
        "beta-circle=1.7",
        "nng",
        "emst",
        "urquhart",
        "crust",
        "nn-crust",
        "conservative-crust",
    ];
    for seed in [3u64, 8, 21] {
        let pts = grid_points(seed, 40);
        let mut layers: Vec<&str> = kinds.to_vec();
        layers.extend(["cr", "voronoi"]);
        let v = compute(s.addr, &pts, &layers);
        assert_eq!(v["errors"], serde_json::json!({}), "seed {seed}");
        let points: Vec<_> = pts
            .iter()
            .map(|&[x, y]| lune_delaunay::Point::new(x, y))
            .collect();
        let tri = lune_delaunay::triangulate(&points, lune_delaunay::Algorithm::default())
            .expect("triangulate");
        for kind in kinds {
            let spec: lune_methods::Spec = kind.parse().expect("kind");
            let g = spec.run(&tri).expect("graph").graph;
            let want: Vec<_> = g
                .edges()
                .iter()
                .map(|&(i, j)| (i as usize, j as usize))
                .collect();
            assert_eq!(
                edges_of(&v["layers"][kind]["edges"]),
                want,
                "{kind}, seed {seed}"
            );
            let row = v["table"]
                .as_array()
                .and_then(|t| t.iter().find(|r| r["layer"] == kind))
                .expect("a table row");
            assert_eq!(row["edges"], want.len());
            assert_eq!(row["components"], g.components(), "{kind}");
            assert_eq!(row["max_degree"], g.max_degree(), "{kind}");
        }
        let cr = lune_reconstruct::cr(&tri, lune_reconstruct::HullPolicy::Finite);
        assert_eq!(
            edges_of(&v["layers"]["cr"]["edges"]),
            pairs(cr.graph.edges()),
            "cr, seed {seed}"
        );
        let deleted: Vec<_> = v["layers"]["cr"]["deleted"]
            .as_array()
            .expect("deleted")
            .iter()
            .map(|d| {
                (
                    d[0].as_u64().unwrap_or(0) as usize,
                    d[1].as_u64().unwrap_or(0) as usize,
                )
            })
            .collect();
        let want: Vec<_> = cr
            .deleted
            .iter()
            .map(|d| (d.edge.0 as usize, d.edge.1 as usize))
            .collect();
        assert_eq!(deleted, want, "cr deleted, seed {seed}");
        // Voronoi: one vertex per triangle; each interior Delaunay edge a
        // segment, each hull edge a ray.
        let vor = &v["layers"]["voronoi"];
        assert_eq!(
            vor["vertices"].as_array().map(Vec::len),
            Some(tri.num_triangles())
        );
        let (segments, rays) = (
            vor["edges"].as_array().map_or(0, Vec::len),
            vor["rays"].as_array().map_or(0, Vec::len),
        );
        assert_eq!(segments + rays, tri.num_edges(), "seed {seed}");
        assert_eq!(rays, tri.hull().len(), "seed {seed}");
    }
}

#[test]
fn cr_hull_policies_are_passed_through() {
    let s = Running::start();
    let pts = grid_points(5, 30);
    let points: Vec<_> = pts
        .iter()
        .map(|&[x, y]| lune_delaunay::Point::new(x, y))
        .collect();
    let tri = lune_delaunay::triangulate(&points, lune_delaunay::Algorithm::default())
        .expect("triangulate");
    for hull in ["finite", "infinite", "clip"] {
        let body = serde_json::json!({ "points": pts, "layers": ["cr"], "hull": hull }).to_string();
        let r = post(s.addr, "/api/compute", &body);
        assert_eq!(r.status, 200);
        let v = r.json();
        let policy = lune_reconstruct::HullPolicy::parse(hull).expect("policy");
        let want = pairs(lune_reconstruct::cr(&tri, policy).graph.edges());
        assert_eq!(edges_of(&v["layers"]["cr"]["edges"]), want, "{hull}");
        assert_eq!(v["layers"]["cr"]["hull"], hull);
    }
}

#[test]
fn noisy_copy_follows_the_thesis_model() {
    let s = Running::start();
    // A regular 16-gon of radius 10: every site's nearest Voronoi vertex is
    // the centre or a circumcentre of a hull triangle; f(p) <= 10.
    let pts: Vec<[f64; 2]> = (0..16)
        .map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 16.0;
            [10.0 * a.cos(), 10.0 * a.sin()]
        })
        .collect();
    let body = serde_json::json!({
        "points": pts, "layers": ["cr"],
        "noise": {"eps": 0.2, "copies": 4, "seed": 9}, "noisy_layers": ["delaunay"]
    })
    .to_string();
    let a = post(s.addr, "/api/compute", &body).json();
    let b = post(s.addr, "/api/compute", &body).json();
    assert_eq!(
        a["noisy"]["points"], b["noisy"]["points"],
        "deterministic in the seed"
    );
    let noisy = a["noisy"]["points"].as_array().expect("noisy points");
    assert_eq!(noisy.len(), 64);
    for (k, q) in noisy.iter().enumerate() {
        let p = pts[k / 4];
        let (x, y) = (
            q[0].as_f64().unwrap_or(f64::NAN),
            q[1].as_f64().unwrap_or(f64::NAN),
        );
        // Within eps/2 * f(p) <= 0.1 * 10 of its reference point.
        assert!((x - p[0]).hypot(y - p[1]) <= 1.0 + 1e-12, "copy {k}");
    }
    assert_eq!(a["noisy"]["n"], 64);
    assert!(a["noisy"]["layers"]["delaunay"]["edges"].is_array());
}

#[test]
fn hierarchy_certificate_on_a_square_lists_the_nng_emst_tie() {
    let s = Running::start();
    let body = r#"{"points": [[0,0],[1,0],[1,1],[0,1]], "hierarchy": true}"#;
    let v = post(s.addr, "/api/compute", body).json();
    let h = &v["hierarchy"];
    assert_eq!(h["valid"], true);
    let rows = h["inclusions"].as_array().expect("inclusions");
    let nng_emst = rows
        .iter()
        .find(|r| r["sub"] == "nng" && r["sup"] == "emst")
        .expect("nng ⊆ emst is checked");
    // The square's NNG has 4 sides, an EMST 3: the tie breaks the inclusion.
    assert_eq!(nng_emst["holds"], false);
    assert_eq!(nng_emst["missing"], 1);
    assert_eq!(nng_emst["theorem"], false);
    assert_eq!(nng_emst["explained_by_ties"], true);
    assert!(rows
        .iter()
        .filter(|r| r["theorem"] == true)
        .all(|r| r["holds"] == true));
    let r = post(s.addr, "/api/compute", r#"{"points": [], "hierarchy": 1}"#);
    assert_eq!(r.status, 400);
}

#[test]
fn preset_eps_sample_is_denser_for_smaller_eps() {
    let s = Running::start();
    let count = |eps: f64| {
        let body = format!(r#"{{"curve": "ellipse", "eps": {eps}, "seed": 2}}"#);
        let r = post(s.addr, "/api/preset", &body);
        assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
        r.json()["points"].as_array().map_or(0, Vec::len)
    };
    let (coarse, fine) = (count(0.4), count(0.1));
    assert!(coarse >= 3 && fine > 2 * coarse, "{coarse} vs {fine}");
    // A shape with corners has no eps-sample.
    let r = post(s.addr, "/api/preset", r#"{"curve": "square", "eps": 0.2}"#);
    assert_eq!(r.status, 400);
    let r = post(s.addr, "/api/preset", r#"{"curve": "circle", "eps": 3}"#);
    assert_eq!(r.status, 400);
}

// ---- issue 19 item 4: the server cannot be frozen ---------------------------

/// Opens a connection and sends `bytes`, then leaves it open (a client that
/// stalls).
fn stall(addr: SocketAddr, bytes: &[u8]) -> TcpStream {
    let mut s = TcpStream::connect(addr).expect("connect");
    s.write_all(bytes).expect("write");
    s
}

/// Reads what the server answers on a stalled connection.
fn answer_of(mut s: TcpStream) -> String {
    s.set_read_timeout(Some(Duration::from_secs(30))).ok();
    let mut out = Vec::new();
    let _ = s.read_to_end(&mut out);
    String::from_utf8_lossy(&out).into_owned()
}

/// The fastest of three `GET /api/info`, in seconds (one slow answer on a
/// loaded machine is noise; a blocked server fails all three).
fn fastest_info(addr: SocketAddr) -> f64 {
    (0..3)
        .map(|_| {
            let t = Instant::now();
            assert_eq!(get(addr, "/api/info").status, 200);
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn stalled_bodies_hold_no_worker_and_are_answered_408() {
    // Issue 19 item 4: two POSTs with Content-Length >= 1025 and a partial
    // body held both workers; GET /api/info waited 60 s and more.
    let timeouts = Timeouts {
        read: Duration::from_secs(2),
        write: Duration::from_secs(5),
    };
    let s = Running::with(2, timeouts);
    let head = format!(
        "POST /api/compute HTTP/1.1\r\nHost: {}\r\nContent-Length: 2000\r\n\r\n{{\"points\": [",
        s.addr
    );
    // More stalled clients than workers.
    let stalled: Vec<_> = (0..3).map(|_| stall(s.addr, head.as_bytes())).collect();
    std::thread::sleep(Duration::from_millis(100));
    let t = fastest_info(s.addr);
    assert!(t < 0.1, "GET /api/info took {t:.3} s while 3 clients stall");
    let ok = post(
        s.addr,
        "/api/compute",
        r#"{"points": [[0,0],[1,0],[0,1]], "layers": ["delaunay"]}"#,
    );
    assert_eq!(
        ok.status, 200,
        "a compute is answered while 3 clients stall"
    );
    for c in stalled {
        let a = answer_of(c);
        assert!(a.starts_with("HTTP/1.1 408"), "{a}");
    }
}

#[test]
fn a_huge_header_line_is_refused_431_before_it_ends() {
    // Issue 19 item 4: four unfinished 64 MiB header lines took the RSS from
    // 88 MB to 406 MB. Now at most MAX_HEAD_BYTES of a head is kept.
    let s = Running::start();
    let clients: Vec<_> = (0..4)
        .map(|_| {
            let addr = s.addr;
            std::thread::spawn(move || {
                let mut c = TcpStream::connect(addr).expect("connect");
                let head = format!("GET / HTTP/1.1\r\nHost: {addr}\r\nX-Big: ");
                c.write_all(head.as_bytes()).expect("write");
                // 1 MiB of one header line, never ended; the server answers
                // while it is still being sent (writes may then fail).
                let piece = vec![b'a'; 64 << 10];
                for _ in 0..16 {
                    if c.write_all(&piece).is_err() {
                        break;
                    }
                }
                answer_of(c)
            })
        })
        .collect();
    for c in clients {
        let a = c.join().expect("client");
        assert!(a.starts_with("HTTP/1.1 431"), "{a:.200}");
        assert!(a.contains(&MAX_HEAD_BYTES.to_string()), "{a:.300}");
    }
    assert_eq!(get(s.addr, "/api/info").status, 200, "still running");
}

#[test]
fn conflicting_content_length_headers_are_refused() {
    let s = Running::start();
    let body = r#"{"points": []}"#;
    let req = |lengths: &str| {
        format!(
            "POST /api/compute HTTP/1.1\r\nHost: {}\r\n{lengths}Connection: close\r\n\r\n{body}",
            s.addr
        )
    };
    let n = body.len();
    let r = raw(
        s.addr,
        req(&format!(
            "Content-Length: {n}\r\nContent-Length: {}\r\n",
            n + 1
        ))
        .as_bytes(),
    );
    assert_eq!(r.status, 400);
    assert!(
        r.error().contains("conflicting Content-Length"),
        "{}",
        r.error()
    );
    let r = raw(
        s.addr,
        req(&format!("Content-Length: {n}, {}\r\n", n - 1)).as_bytes(),
    );
    assert_eq!(r.status, 400);
    let r = raw(
        s.addr,
        req(&format!(
            "Content-Length: {n}\r\nTransfer-Encoding: chunked\r\n"
        ))
        .as_bytes(),
    );
    assert_eq!(r.status, 400, "Content-Length with Transfer-Encoding");
    let r = raw(s.addr, req("Content-Length: -1\r\n").as_bytes());
    assert_eq!(r.status, 400);
    // The same length twice is one length.
    let r = raw(
        s.addr,
        req(&format!("Content-Length: {n}\r\nContent-Length: {n}\r\n")).as_bytes(),
    );
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
}

#[test]
fn every_host_header_is_checked() {
    // Issue 19 item 4: only the first Host header was checked (loopback
    // first, a foreign host second got 200).
    let s = Running::start();
    let two = |a: &str, b: &str| {
        format!("GET / HTTP/1.1\r\nHost: {a}\r\nHost: {b}\r\nConnection: close\r\n\r\n")
    };
    let me = s.addr.to_string();
    assert_eq!(raw(s.addr, two(&me, "evil.example").as_bytes()).status, 403);
    assert_eq!(raw(s.addr, two("evil.example", &me).as_bytes()).status, 403);
    let r = raw(s.addr, two(&me, &me).as_bytes());
    assert_eq!(r.status, 400, "two Host headers");
    let none = "GET / HTTP/1.1\r\nConnection: close\r\n\r\n";
    assert_eq!(
        raw(s.addr, none.as_bytes()).status,
        400,
        "HTTP/1.1 without Host"
    );
    let old = "GET / HTTP/1.0\r\n\r\n";
    assert_eq!(
        raw(s.addr, old.as_bytes()).status,
        200,
        "HTTP/1.0 may omit Host"
    );
}

#[test]
fn a_duplicated_key_is_refused() {
    // Issue 19 item 4: a duplicated "points" key was accepted (the last won).
    let s = Running::start();
    for body in [
        r#"{"points": [[0,0]], "points": [[1,1],[2,2],[3,3]]}"#,
        r#"{"points": [[0,0]], "layers": ["rng"], "layers": ["delaunay"]}"#,
        r#"{"points": [[0, "a"]], "points": []}"#,
        r#"{"points": [[0,0]], "noise": {"eps": 0.1, "eps": 0.2}}"#,
    ] {
        let r = post(s.addr, "/api/compute", body);
        assert_eq!(r.status, 400, "{body}");
        assert!(r.error().contains("duplicate key"), "{body}: {}", r.error());
    }
    let r = post(
        s.addr,
        "/api/preset",
        r#"{"curve": "circle", "curve": "blob", "n": 10}"#,
    );
    assert_eq!(r.status, 400);
    assert!(r.error().contains("duplicate key"), "{}", r.error());
}

#[test]
fn a_preset_over_the_limit_is_refused_before_it_is_built() {
    // Issue 19 item 4: eps 1e-7 built up to 20M points for 8.8 s before the
    // 400. The sampler now stops at MAX_POINTS (a bound on the work, here
    // checked loosely: the old path took seconds even optimised).
    let s = Running::start();
    let t = Instant::now();
    let r = post(
        s.addr,
        "/api/preset",
        r#"{"curve": "ellipse", "n": 10, "eps": 1e-7}"#,
    );
    let secs = t.elapsed().as_secs_f64();
    assert_eq!(r.status, 400);
    assert!(r.error().contains("limit of 200000"), "{}", r.error());
    assert!(secs < 2.0, "refused after {secs:.2} s");
    let r = post(s.addr, "/api/preset", r#"{"curve": "ellipse", "eps": 0.1}"#);
    assert_eq!(r.status, 200, "{}", r.error());
}

#[test]
fn heavy_computations_do_not_keep_a_get_waiting() {
    // Issue 19 item 4: two heavy requests made a GET wait 7.6 s.
    let s = Running::start();
    let pts: Vec<[f64; 2]> = grid_points(7, 60_000)
        .into_iter()
        .enumerate()
        .map(|(i, [x, y])| [x + (i % 977) as f64 * 1e-3, y])
        .collect();
    let body = serde_json::json!({
        "points": pts,
        "layers": ["delaunay", "voronoi", "gabriel", "rng", "emst", "cr", "urquhart", "crust"],
    })
    .to_string();
    let heavy: Vec<_> = (0..2)
        .map(|_| {
            let (addr, body) = (s.addr, body.clone());
            std::thread::spawn(move || post(addr, "/api/compute", &body).status)
        })
        .collect();
    std::thread::sleep(Duration::from_millis(300));
    let t = fastest_info(s.addr);
    let busy = heavy.iter().any(|h| !h.is_finished());
    for h in heavy {
        assert_eq!(h.join().expect("heavy"), 200);
    }
    assert!(
        busy,
        "the heavy requests ended before the GETs: make them heavier"
    );
    assert!(
        t < 0.1,
        "GET /api/info took {t:.3} s beside two heavy requests"
    );
}

#[test]
fn expect_100_continue_is_honoured() {
    let s = Running::start();
    let body = r#"{"points": [[0,0],[1,0],[0,1]], "layers": ["rng"]}"#;
    let mut c = TcpStream::connect(s.addr).expect("connect");
    c.set_read_timeout(Some(Duration::from_secs(10))).ok();
    let head = format!(
        "POST /api/compute HTTP/1.1\r\nHost: {}\r\nContent-Length: {}\r\nExpect: 100-continue\r\n\r\n",
        s.addr,
        body.len()
    );
    c.write_all(head.as_bytes()).expect("write");
    let mut interim = [0u8; 25];
    c.read_exact(&mut interim).expect("100 Continue");
    assert_eq!(&interim, b"HTTP/1.1 100 Continue\r\n\r\n");
    c.write_all(body.as_bytes()).expect("write body");
    let a = answer_of(c);
    assert!(a.starts_with("HTTP/1.1 200"), "{a}");
}

#[test]
fn the_favicon_is_served() {
    let s = Running::start();
    for path in ["/favicon.ico", "/favicon.svg"] {
        let r = get(s.addr, path);
        assert_eq!(r.status, 200, "{path}");
        assert_eq!(r.header("content-type"), Some("image/svg+xml"));
        assert!(String::from_utf8_lossy(&r.body).starts_with("<svg"));
    }
}

/// Decodes standard base64.
fn unbase64(text: &str) -> Vec<u8> {
    let val = |c: u8| match c {
        b'A'..=b'Z' => c - b'A',
        b'a'..=b'z' => c - b'a' + 26,
        b'0'..=b'9' => c - b'0' + 52,
        b'+' => 62,
        b'/' => 63,
        _ => panic!("not base64: {c}"),
    };
    let mut out = Vec::new();
    for quad in text.as_bytes().chunks(4) {
        let n = quad.iter().take_while(|&&c| c != b'=').count();
        let mut acc = 0u32;
        for (k, &c) in quad.iter().enumerate() {
            acc |= u32::from(if k < n { val(c) } else { 0 }) << (18 - 6 * k);
        }
        out.extend_from_slice(&acc.to_be_bytes()[1..n]);
    }
    out
}

fn u32s(text: &str) -> Vec<u32> {
    unbase64(text)
        .chunks(4)
        .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
        .collect()
}

fn f64s(text: &str) -> Vec<f64> {
    unbase64(text)
        .chunks(8)
        .map(|b| f64::from_le_bytes(b.try_into().expect("8 bytes")))
        .collect()
}

#[test]
fn base64_answers_carry_the_same_numbers_as_json() {
    let s = Running::start();
    let pts = grid_points(3, 300);
    let layers = ["delaunay", "voronoi", "rng", "cr", "crwn"];
    let mut body = serde_json::json!({"points": pts, "layers": layers, "radius": 0.7});
    let json = post(s.addr, "/api/compute", &body.to_string()).json();
    body["encoding"] = "base64".into();
    let b64 = post(s.addr, "/api/compute", &body.to_string()).json();
    let flat_u32 = |v: &Value| -> Vec<u32> {
        v.as_array()
            .expect("array")
            .iter()
            .flat_map(|e| e.as_array().expect("pair").clone())
            .map(|x| x.as_u64().expect("index") as u32)
            .collect()
    };
    let flat_f64 = |v: &Value| -> Vec<f64> {
        v.as_array()
            .expect("array")
            .iter()
            .flat_map(|e| e.as_array().expect("tuple").clone())
            .map(|x| x.as_f64().unwrap_or(f64::INFINITY))
            .collect()
    };
    for l in layers {
        let (a, b) = (&json["layers"][l], &b64["layers"][l]);
        assert_eq!(
            flat_u32(&a["edges"]),
            u32s(b["edges"].as_str().expect("base64")),
            "{l}"
        );
    }
    let (a, b) = (&json["layers"]["voronoi"], &b64["layers"]["voronoi"]);
    assert_eq!(
        flat_f64(&a["vertices"]),
        f64s(b["vertices"].as_str().expect("b64"))
    );
    assert_eq!(flat_f64(&a["rays"]), f64s(b["rays"].as_str().expect("b64")));
    let (a, b) = (&json["layers"]["cr"], &b64["layers"]["cr"]);
    assert_eq!(
        flat_f64(&a["deleted"]),
        f64s(b["deleted"].as_str().expect("b64"))
    );
    assert_eq!(
        json["layers"]["crwn"]["radius"], 0.7,
        "the radius used is answered"
    );
    let r = post(
        s.addr,
        "/api/compute",
        r#"{"points": [], "encoding": "hex"}"#,
    );
    assert_eq!(r.status, 400);
}

#[test]
fn a_points_ref_names_a_kept_point_set() {
    let s = Running::start();
    let pts = grid_points(11, 200);
    let first = post(
        s.addr,
        "/api/compute",
        &serde_json::json!({"points": pts, "layers": ["rng"]}).to_string(),
    )
    .json();
    let id = first["points_id"].as_str().expect("points_id").to_string();
    let again = post(
        s.addr,
        "/api/compute",
        &serde_json::json!({"points_ref": id, "layers": ["rng", "delaunay"]}).to_string(),
    );
    assert_eq!(again.status, 200, "{}", again.error());
    let again = again.json();
    assert_eq!(again["layers"]["rng"], first["layers"]["rng"]);
    assert_eq!(again["n"], pts.len());
    assert_eq!(again["triangulation_cached"], true);
    let want = compute(s.addr, &pts, &["delaunay"]);
    assert_eq!(again["layers"]["delaunay"], want["layers"]["delaunay"]);
    let gone = post(s.addr, "/api/compute", r#"{"points_ref": "p999999999"}"#);
    assert_eq!(gone.status, 409);
    assert!(gone.error().contains("send \"points\""), "{}", gone.error());
    for bad in [
        r#"{"points": [], "points_ref": "p1"}"#,
        r#"{"points_ref": 3}"#,
        r#"{"points_ref": "p1", "noise": {"eps": 0.1}}"#,
    ] {
        assert_eq!(post(s.addr, "/api/compute", bad).status, 400, "{bad}");
    }
}

/// Issue 17 item 1: the page's thesis preset (a 120-point blob, three noisy copies per point
/// within eps/2 f(p), eps 0.2) with no radius typed. With the thesis's rho/2 CRWN kept 321
/// one-point circles and max degree 4; the default radius filters it into a curve: one
/// component, every vertex of degree 2 but at most a couple.
#[test]
fn the_thesis_preset_is_filtered_into_a_curve_without_a_radius() {
    let s = Running::start();
    let preset = post(
        s.addr,
        "/api/preset",
        r#"{"curve": "blob", "n": 120, "seed": 1}"#,
    )
    .json();
    let points = preset["points"].clone();
    assert_eq!(points.as_array().map(Vec::len), Some(120));
    let body = serde_json::json!({
        "points": points, "layers": ["cr"],
        "noise": {"eps": 0.2, "copies": 3, "seed": 1}, "noisy_layers": ["crwn"]
    })
    .to_string();
    let r = post(s.addr, "/api/compute", &body);
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    let v = r.json();
    let crwn = &v["noisy"]["layers"]["crwn"];
    let edges = edges_of(&crwn["edges"]);
    let n = edges.iter().map(|&(a, b)| a.max(b) + 1).max().unwrap_or(0);
    let mut degree = vec![0usize; n];
    for &(a, b) in &edges {
        degree[a] += 1;
        degree[b] += 1;
    }
    let off = degree.iter().filter(|&&d| d != 2).count();
    assert!(
        off <= 2,
        "{off} vertices of degree other than 2: {degree:?}"
    );
    assert!(degree.iter().all(|&d| d <= 3));
    assert!(
        edges.len() < 200,
        "the filter keeps {} edges of 360 points",
        edges.len()
    );
    assert!(crwn["radius"].as_f64().is_some_and(|r| r > 0.0), "{crwn}");
}
