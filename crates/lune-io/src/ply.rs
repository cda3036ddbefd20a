//! ASCII PLY for 2-D curve samples: vertices `x y [z]`, and edges
//! `vertex1 vertex2` (the format of `shared/curve-data/with-truth`).
//!
//! Reading accepts any ASCII PLY whose `vertex` element has `x` and `y`
//! properties (other scalar properties, such as `z`, are read and ignored;
//! `z` is not checked to be 0), any other elements (faces, lists) which are
//! skipped, and an optional `edge` element with `vertex1` and `vertex2`.
//! Errors name the 1-based line. Binary PLY is refused.

use core::fmt;

use lune_predicates::Point;

/// An edge as two vertex indices.
pub type Edge = (usize, usize);

/// A PLY curve file: points and (possibly empty) edges.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct PlyCurve {
    /// The vertices (x, y).
    pub points: Vec<Point>,
    /// The edges as written (`vertex1`, `vertex2`), not reordered.
    pub edges: Vec<Edge>,
}

/// What went wrong reading a PLY file, with its 1-based line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PlyError {
    /// The 1-based line (0 when the file ends early).
    pub line: usize,
    /// What is wrong there.
    pub message: String,
}

impl fmt::Display for PlyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "PLY: {}", self.message)
        } else {
            write!(f, "PLY line {}: {}", self.line, self.message)
        }
    }
}

impl std::error::Error for PlyError {}

fn err(line: usize, message: impl Into<String>) -> PlyError {
    PlyError {
        line,
        message: message.into(),
    }
}

#[derive(Debug)]
enum Prop {
    Scalar(String),
    List,
}

#[derive(Debug)]
struct Element {
    name: String,
    count: usize,
    props: Vec<Prop>,
}

/// Reads an ASCII PLY text.
///
/// # Errors
/// A [`PlyError`] naming the line: a missing `ply` magic or `format ascii
/// 1.0`, a malformed header line, a vertex element without `x` or `y`, a
/// non-finite or unparsable number, a row with the wrong number of values,
/// an edge index out of range, too few rows, or text after the last row.
pub fn read(text: &str) -> Result<PlyCurve, PlyError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_end_matches('\r')));
    match lines.next() {
        Some((_, l)) if l.trim() == "ply" => {}
        Some((n, _)) => return Err(err(n, "expected `ply`")),
        None => return Err(err(0, "empty file")),
    }
    let mut elements: Vec<Element> = Vec::new();
    let mut format_ok = false;
    loop {
        let (n, l) = lines
            .next()
            .ok_or_else(|| err(0, "header has no `end_header`"))?;
        let w: Vec<&str> = l.split_whitespace().collect();
        match w.as_slice() {
            [] => {}
            ["comment", ..] | ["obj_info", ..] => {}
            ["format", "ascii", "1.0"] => format_ok = true,
            ["format", f, ..] => {
                return Err(err(n, format!("unsupported format `{f}` (ASCII only)")))
            }
            ["element", name, count] => {
                let count = count
                    .parse()
                    .map_err(|_| err(n, format!("bad element count `{count}`")))?;
                elements.push(Element {
                    name: name.to_string(),
                    count,
                    props: Vec::new(),
                });
            }
            ["property", "list", _, _, _] => elements
                .last_mut()
                .ok_or_else(|| err(n, "property before any element"))?
                .props
                .push(Prop::List),
            ["property", _ty, name] => elements
                .last_mut()
                .ok_or_else(|| err(n, "property before any element"))?
                .props
                .push(Prop::Scalar(name.to_string())),
            ["end_header"] => break,
            _ => return Err(err(n, format!("bad header line `{l}`"))),
        }
    }
    if !format_ok {
        return Err(err(2, "no `format ascii 1.0` line"));
    }
    let mut out = PlyCurve::default();
    let mut nvert = None;
    let mut pending_edges = Vec::new();
    for el in &elements {
        let find = |name: &str| {
            el.props
                .iter()
                .position(|p| matches!(p, Prop::Scalar(s) if s == name))
        };
        let (ix, iy, iv1, iv2) = (find("x"), find("y"), find("vertex1"), find("vertex2"));
        if el.name == "vertex" && (ix.is_none() || iy.is_none()) {
            return Err(err(0, "vertex element without `x` and `y` properties"));
        }
        if el.name == "edge" && (iv1.is_none() || iv2.is_none()) {
            return Err(err(
                0,
                "edge element without `vertex1` and `vertex2` properties",
            ));
        }
        for _ in 0..el.count {
            let (n, l) = loop {
                let (n, l) = lines
                    .next()
                    .ok_or_else(|| err(0, format!("file ends inside element `{}`", el.name)))?;
                if !l.trim().is_empty() {
                    break (n, l);
                }
            };
            let mut tok = l.split_whitespace();
            let mut vals: Vec<f64> = Vec::with_capacity(el.props.len());
            for p in &el.props {
                match p {
                    Prop::Scalar(_) => {
                        let t = tok.next().ok_or_else(|| err(n, "too few values"))?;
                        vals.push(parse_num(t).ok_or_else(|| err(n, format!("bad number `{t}`")))?);
                    }
                    Prop::List => {
                        let t = tok.next().ok_or_else(|| err(n, "too few values"))?;
                        let k: usize = t
                            .parse()
                            .map_err(|_| err(n, format!("bad list length `{t}`")))?;
                        for _ in 0..k {
                            tok.next()
                                .ok_or_else(|| err(n, "list shorter than its length"))?;
                        }
                        vals.push(f64::NAN);
                    }
                }
            }
            if tok.next().is_some() {
                return Err(err(n, "too many values"));
            }
            if el.name == "vertex" {
                let (x, y) = (vals[ix.unwrap_or(0)], vals[iy.unwrap_or(0)]);
                out.points.push(Point::new(x, y));
            } else if el.name == "edge" {
                let idx = |v: f64| -> Result<usize, PlyError> {
                    if v >= 0.0 && v.fract() == 0.0 && v < 4.0e9 {
                        Ok(v as usize)
                    } else {
                        Err(err(n, format!("bad vertex index `{v}`")))
                    }
                };
                pending_edges.push((
                    n,
                    idx(vals[iv1.unwrap_or(0)])?,
                    idx(vals[iv2.unwrap_or(0)])?,
                ));
            }
        }
        if el.name == "vertex" {
            nvert = Some(out.points.len());
        }
    }
    let nv = nvert.unwrap_or(0);
    for (n, a, b) in pending_edges {
        if a >= nv || b >= nv {
            return Err(err(
                n,
                format!("edge ({a}, {b}) refers to a vertex >= {nv}"),
            ));
        }
        out.edges.push((a, b));
    }
    for (n, l) in lines {
        if !l.trim().is_empty() {
            return Err(err(n, "text after the last element"));
        }
    }
    Ok(out)
}

/// A finite decimal number; `nan`/`inf` are refused.
fn parse_num(t: &str) -> Option<f64> {
    let ok = t
        .bytes()
        .all(|b| b.is_ascii_digit() || matches!(b, b'+' | b'-' | b'.' | b'e' | b'E'));
    let v: f64 = if ok { t.parse().ok()? } else { return None };
    v.is_finite().then_some(v)
}

/// Writes points and edges as ASCII PLY in the curve-data layout
/// (`x y z` with `z = 0`, an empty face element, `vertex1 vertex2`).
/// Coordinates are written in Rust's shortest round-trip form, so
/// [`read`] gives back the same `f64`s.
pub fn write(points: &[Point], edges: &[Edge]) -> String {
    use fmt::Write as _;
    let mut s = String::new();
    let _ = write!(
        s,
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\n\
         element face 0\nproperty list uchar int vertex_indices\nelement edge {}\n\
         property int vertex1\nproperty int vertex2\nend_header\n",
        points.len(),
        edges.len()
    );
    for p in points {
        let _ = writeln!(s, "{:?} {:?} 0", p.x, p.y);
    }
    for (a, b) in edges {
        let _ = writeln!(s, "{a} {b}");
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    const SMALL: &str = "ply\nformat ascii 1.0\ncomment hi\nelement vertex 3\nproperty float x\n\
        property float y\nproperty float z\nelement face 0\nproperty list uchar int vertex_indices\n\
        element edge 3\nproperty int vertex1\nproperty int vertex2\nend_header\n\
        0 0 0\n1 0 0\n0.5 1e-3 0\n0 1\n1 2\n2 0\n";

    #[test]
    fn reads_the_curve_data_layout() {
        let c = read(SMALL).unwrap();
        assert_eq!(
            c.points,
            vec![
                Point::new(0.0, 0.0),
                Point::new(1.0, 0.0),
                Point::new(0.5, 1e-3)
            ]
        );
        assert_eq!(c.edges, vec![(0, 1), (1, 2), (2, 0)]);
    }

    #[test]
    fn round_trip_is_exact() {
        let pts = vec![
            Point::new(0.1, -2.5e-300),
            Point::new(1e300, 3.0),
            Point::new(-0.0, 1.0 / 3.0),
        ];
        let edges = vec![(0, 1), (1, 2)];
        let c = read(&write(&pts, &edges)).unwrap();
        assert_eq!(c.points, pts);
        assert_eq!(c.edges, edges);
        let c = read(&write(&[], &[])).unwrap();
        assert!(c.points.is_empty() && c.edges.is_empty());
    }

    #[test]
    fn errors_name_the_line() {
        let bad_num = SMALL.replace("1 0 0\n", "1 nan 0\n");
        assert_eq!(read(&bad_num).unwrap_err().line, 15);
        let short = SMALL.replace("1 0 0\n", "1 0\n");
        assert_eq!(read(&short).unwrap_err().line, 15);
        let out_of_range = SMALL.replace("1 2\n", "1 7\n");
        assert_eq!(read(&out_of_range).unwrap_err().line, 18);
        let extra = format!("{SMALL}9 9\n");
        assert_eq!(read(&extra).unwrap_err().line, 20);
        assert_eq!(read("plx\n").unwrap_err().line, 1);
        let binary = SMALL.replace("format ascii 1.0", "format binary_little_endian 1.0");
        assert_eq!(read(&binary).unwrap_err().line, 2);
        let truncated: String = SMALL.lines().take(15).map(|l| format!("{l}\n")).collect();
        assert_eq!(read(&truncated).unwrap_err().line, 0);
        assert!(read("").is_err());
    }

    #[test]
    fn reads_every_with_truth_file() {
        // The shared data set sits beside the repository (`<clone>/../shared`). Without it the
        // test has nothing to read: it passes locally, but fails under CI (`CI` set), where
        // the data must be present.
        let root = std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../../shared/curve-data/with-truth"
        ));
        let dirs = match std::fs::read_dir(root) {
            Ok(d) => d,
            Err(e) if std::env::var_os("CI").is_some() => {
                panic!("CI is set but {} cannot be read: {e}", root.display())
            }
            Err(_) => return,
        };
        let mut n = 0;
        for d in dirs.flatten() {
            for f in std::fs::read_dir(d.path()).unwrap().flatten() {
                let c = read(&std::fs::read_to_string(f.path()).unwrap()).unwrap();
                assert!(
                    c.points.len() >= 3 && 2 * c.edges.len() >= c.points.len(),
                    "{:?}",
                    f.path()
                );
                n += 1;
            }
        }
        assert!(n >= 28);
    }
}
