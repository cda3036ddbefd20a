//! Shewchuk's Triangle formats: `.node` read and written, `.ele` and `.poly` written.
//!
//! The files, as Triangle documents them (<https://www.cs.cmu.edu/~quake/triangle.node.html>,
//! `triangle.ele.html`, `triangle.poly.html`); blank lines and `#` comments may be anywhere:
//!
//! ```text
//! .node  <# of vertices> <dimension (2)> <# of attributes> <# of boundary markers (0 or 1)>
//!        <vertex #> <x> <y> [attributes] [boundary marker]           (one line per vertex)
//! .ele   <# of triangles> <nodes per triangle (3)> <# of attributes>
//!        <triangle #> <node> <node> <node>                            (counter-clockwise)
//! .poly  0 2 0 1              (0 vertices: they are in the .node file)
//!        <# of segments> <# of boundary markers (1)>
//!        <segment #> <endpoint> <endpoint> <boundary marker>
//!        <# of holes (0)>
//! ```
//!
//! Vertices (and triangles, segments) are numbered consecutively from 0 or 1: the reader takes
//! the first vertex's number as the start, as Triangle does. The writers number from **0**, so
//! Triangle's vertex `i` is lune's input index `i` (Triangle's `-z` convention; Triangle and
//! `showme` read either).
//!
//! # Reading `.node`
//! The header may stop after the number of vertices (the rest default to 2, 0, 0, as in
//! Triangle). Every vertex line has exactly `3 + attributes + markers` fields; `x` and `y` are
//! numbers of the contract's grammar (finite, decimal), attributes any decimal number, markers
//! integers. Bare `\r` line ends are read as in text files (a file without `\r\n` in which a
//! `\r` is not followed by `\n`: every `\r` and `\n` ends a line). Errors name the line.

use core::fmt::Write as _;

use lune_predicates::Point;

use super::FormatError;
use crate::points::parse_number;

fn node_err(line: usize, message: impl Into<String>) -> FormatError {
    FormatError::Node {
        line,
        message: message.into(),
    }
}

/// An [`InputError`](crate::points::InputError)'s message without its `line N: ` prefix.
fn bare(e: &crate::points::InputError) -> String {
    let s = e.to_string();
    match s.split_once(": ") {
        Some((head, rest)) if head.starts_with("line ") => rest.to_string(),
        _ => s,
    }
}

fn integer(token: &str, line: usize, what: &str) -> Result<i64, FormatError> {
    let digits = token.strip_prefix(['+', '-']).unwrap_or(token);
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return Err(node_err(
            line,
            format!("{what} `{token}` is not an integer"),
        ));
    }
    token
        .parse::<i64>()
        .map_err(|_| node_err(line, format!("{what} `{token}` is too large")))
}

fn count(token: &str, line: usize, what: &str) -> Result<usize, FormatError> {
    let v = integer(token, line, what)?;
    usize::try_from(v).map_err(|_| node_err(line, format!("{what} `{token}` is negative")))
}

/// Reads a Triangle `.node` file (see the module docs).
///
/// # Errors
/// [`FormatError::Node`] naming the line: a bad header (dimension other than 2, markers other
/// than 0 or 1), a vertex line with the wrong number of fields, a vertex number out of
/// sequence, a bad coordinate, too many or too few vertex lines (line 0: the end of the file).
pub fn read_node(bytes: &[u8]) -> Result<Vec<Point>, FormatError> {
    let body = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let cr = super::text::bare_cr(body);
    let mut header: Option<(usize, usize, usize)> = None; // (vertices, attributes, markers)
    let mut first_number: Option<i64> = None;
    let mut points: Vec<Point> = Vec::new();
    for (i, raw) in body
        .split(|&b| b == b'\n' || (cr && b == b'\r'))
        .enumerate()
    {
        let n = i + 1;
        let raw = raw.strip_suffix(b"\r").unwrap_or(raw);
        let text = std::str::from_utf8(raw).map_err(|_| node_err(n, "invalid UTF-8"))?;
        let text = text.split('#').next().unwrap_or("");
        let fields: Vec<&str> = text.split_ascii_whitespace().collect();
        if fields.is_empty() {
            continue;
        }
        let Some((nv, attrs, markers)) = header else {
            if fields.len() > 4 {
                return Err(node_err(
                    n,
                    format!(
                        "the header has {} fields; Triangle's is `<# of vertices> 2 <# of \
                         attributes> <# of boundary markers>`",
                        fields.len()
                    ),
                ));
            }
            let nv = count(fields[0], n, "the number of vertices")?;
            if let Some(d) = fields.get(1) {
                if count(d, n, "the dimension")? != 2 {
                    return Err(node_err(n, format!("dimension {d}: lune reads 2-D points")));
                }
            }
            let attrs = match fields.get(2) {
                Some(a) => count(a, n, "the number of attributes")?,
                None => 0,
            };
            let markers = match fields.get(3) {
                Some(m) => count(m, n, "the number of boundary markers")?,
                None => 0,
            };
            if markers > 1 {
                return Err(node_err(
                    n,
                    format!("{markers} boundary markers per vertex (Triangle allows 0 or 1)"),
                ));
            }
            header = Some((nv, attrs, markers));
            // The header's claim bounds nothing: reserve only what the file can hold.
            points.reserve(nv.min(body.len() / 6));
            continue;
        };
        if points.len() == nv {
            return Err(node_err(
                n,
                format!("a vertex line after the {nv} the header announces"),
            ));
        }
        let want = 3usize.saturating_add(attrs).saturating_add(markers);
        if fields.len() != want {
            return Err(node_err(
                n,
                format!(
                    "{} fields, expected {want} (<vertex #> <x> <y>{}{})",
                    fields.len(),
                    if attrs > 0 {
                        format!(" and {attrs} attributes")
                    } else {
                        String::new()
                    },
                    if markers > 0 {
                        " <boundary marker>"
                    } else {
                        ""
                    }
                ),
            ));
        }
        let number = integer(fields[0], n, "the vertex number")?;
        let start = *first_number.get_or_insert(number);
        let expected = start.saturating_add(points.len() as i64);
        if points.is_empty() && !(number == 0 || number == 1) {
            return Err(node_err(
                n,
                format!("the first vertex is numbered {number}; Triangle numbers from 0 or 1"),
            ));
        }
        if number != expected {
            return Err(node_err(
                n,
                format!("vertex number {number}, expected {expected} (numbers are consecutive)"),
            ));
        }
        let x = parse_number(fields[1], n).map_err(|e| node_err(n, bare(&e)))?;
        let y = parse_number(fields[2], n).map_err(|e| node_err(n, bare(&e)))?;
        for a in &fields[3..3 + attrs] {
            if a.parse::<f64>().is_err() {
                return Err(node_err(n, format!("attribute `{a}` is not a number")));
            }
        }
        if markers == 1 {
            integer(fields[3 + attrs], n, "the boundary marker")?;
        }
        points.push(Point::new(x, y));
    }
    match header {
        None => Ok(points),
        Some((nv, _, _)) if points.len() < nv => Err(node_err(
            0,
            format!(
                "the file ends after {} of the {nv} vertices its header announces",
                points.len()
            ),
        )),
        Some(_) => Ok(points),
    }
}

/// Writes a `.node` file of `points`, numbered from 0, with one boundary marker per vertex
/// (`1` when `on_boundary[i]`, else `0`; missing entries are `0`), coordinates in the shortest
/// form that reads back to the same `f64`.
pub fn write_node(points: &[Point], on_boundary: &[bool]) -> String {
    let mut s = String::with_capacity(points.len() * 32 + 128);
    let _ = writeln!(
        s,
        "# written by lune; vertices numbered from 0 (lune's input indices)"
    );
    let _ = writeln!(s, "{} 2 0 1", points.len());
    for (i, p) in points.iter().enumerate() {
        let m = u8::from(on_boundary.get(i).copied().unwrap_or(false));
        let _ = writeln!(s, "{i} {:?} {:?} {m}", p.x, p.y);
    }
    s
}

/// Writes a `.ele` file: the counter-clockwise `triangles` over the `.node` file's vertex
/// numbers, numbered from 0.
pub fn write_ele(triangles: &[[u32; 3]]) -> String {
    let mut s = String::with_capacity(triangles.len() * 24 + 64);
    let _ = writeln!(
        s,
        "# written by lune; triangles counter-clockwise, numbered from 0"
    );
    let _ = writeln!(s, "{} 3 0", triangles.len());
    for (t, [a, b, c]) in triangles.iter().enumerate() {
        let _ = writeln!(s, "{t} {a} {b} {c}");
    }
    s
}

/// Writes a `.poly` file whose vertices are in the `.node` file (a first line `0 2 0 1`), with
/// the `segments` (boundary marker 1) and no holes.
pub fn write_poly(segments: &[(u32, u32)]) -> String {
    let mut s = String::with_capacity(segments.len() * 20 + 96);
    let _ = writeln!(
        s,
        "# written by lune; vertices in the .node file, segments numbered from 0"
    );
    let _ = writeln!(s, "0 2 0 1");
    let _ = writeln!(s, "{} 1", segments.len());
    for (k, (a, b)) in segments.iter().enumerate() {
        let _ = writeln!(s, "{k} {a} {b} 1");
    }
    let _ = writeln!(s, "0");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err_line(bytes: &[u8]) -> usize {
        match read_node(bytes) {
            Err(FormatError::Node { line, .. }) => line,
            other => panic!("expected a node error, got {other:?}"),
        }
    }

    #[test]
    fn reads_triangle_documented_layouts() {
        // Numbered from 1, attributes and markers, comments and blank lines.
        let f = b"# square\n4 2 1 1\n1 0 0 3.5 1\n\n2 1 0 -2 1 # c\n3 1 1 0 0\n4 0 1 1e3 1\n";
        let p = read_node(f).unwrap();
        assert_eq!(p.len(), 4);
        assert_eq!((p[2].x, p[2].y), (1.0, 1.0));
        // Numbered from 0, a header of one field, CRLF.
        let p = read_node(b"2\r\n0 0.5 -1\r\n1 1e-3 2\r\n").unwrap();
        assert_eq!((p[1].x, p[1].y), (1e-3, 2.0));
        // Bare CR line ends.
        assert_eq!(read_node(b"2 2 0 0\r0 0 0\r1 1 1\r").unwrap().len(), 2);
        // What lune writes reads back bit for bit.
        let pts = vec![Point::new(0.1, -0.0), Point::new(5e-324, 1e300)];
        let back = read_node(write_node(&pts, &[true]).as_bytes()).unwrap();
        let bits = |v: &[Point]| {
            v.iter()
                .map(|p| (p.x.to_bits(), p.y.to_bits()))
                .collect::<Vec<_>>()
        };
        assert_eq!(bits(&back), bits(&pts));
        assert_eq!(read_node(b"# nothing\n").unwrap(), vec![]);
        assert_eq!(read_node(b"0 2 0 0\n").unwrap(), vec![]);
    }

    #[test]
    fn bad_node_files_name_the_line() {
        assert_eq!(err_line(b"2 3 0 0\n0 0 0\n1 1 1\n"), 1); // 3-D
        assert_eq!(err_line(b"2 2 0 2\n"), 1); // two markers
        assert_eq!(err_line(b"x 2 0 0\n"), 1);
        assert_eq!(err_line(b"2 2 0 0 9\n"), 1);
        assert_eq!(err_line(b"2 2 0 0\n0 0 0\n2 1 1\n"), 3); // out of sequence
        assert_eq!(err_line(b"2 2 0 0\n5 0 0\n6 1 1\n"), 2); // starts at 5
        assert_eq!(err_line(b"2 2 0 0\n0 0 0\n1 1\n"), 3); // too few fields
        assert_eq!(err_line(b"2 2 1 0\n0 0 0 7\n1 1 1\n"), 3); // attribute missing
        assert_eq!(err_line(b"2 2 0 0\n0 0 nan\n1 1 1\n"), 2);
        assert_eq!(err_line(b"2 2 0 0\n0 0 1e999\n1 1 1\n"), 2);
        assert_eq!(err_line(b"1 2 0 0\n0 0 0\n1 1 1\n"), 3); // one line too many
        assert_eq!(err_line(b"3 2 0 0\n0 0 0\n1 1 1\n"), 0); // too few lines
        assert_eq!(err_line(b"2 2 0 1\n0 0 0 x\n1 1 1 1\n"), 2); // bad marker
        assert_eq!(err_line(b"1 2 0 0\n0 0 \xff\n"), 2);
        let e = read_node(b"2 2 0 0\n0 0 x\n1 1 1\n")
            .unwrap_err()
            .to_string();
        assert_eq!(e, "node line 2: `x` is not a decimal number");
    }

    #[test]
    fn ele_and_poly_follow_triangles_layout() {
        let ele = write_ele(&[[0, 1, 2], [2, 1, 3]]);
        let rows: Vec<&str> = ele.lines().filter(|l| !l.starts_with('#')).collect();
        assert_eq!(rows, ["2 3 0", "0 0 1 2", "1 2 1 3"]);
        let poly = write_poly(&[(0, 1), (1, 3)]);
        let rows: Vec<&str> = poly.lines().filter(|l| !l.starts_with('#')).collect();
        assert_eq!(rows, ["0 2 0 1", "2 1", "0 0 1 1", "1 1 3 1", "0"]);
    }
}
