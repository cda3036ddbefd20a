//! Output formats: the contract's JSON, the `edges` text format, and the `--stats` line.
//!
//! Each `f64` is printed in the shortest form that parses back to the same value (Rust's `{:?}`:
//! `-0.0`, `5e-324`, `1e300`, `0.1`, `1.0`), which is also valid JSON, so the `points` array
//! echoes the parsed input exactly. Writers take any [`Write`]; the commands pass
//! a `BufWriter` over standard output and call them only after the computation succeeded.

use std::io::{self, Write};

use lune_predicates::Point;

/// Writes `[[x,y],...]`, each number in Rust's shortest round-trip form (`{:?}` of `f64`:
/// `1.0`, `-0.0`, `5e-324`, `1e300`, `0.1`), which is valid JSON for every finite value.
fn write_points<W: Write + ?Sized>(w: &mut W, points: &[Point]) -> io::Result<()> {
    w.write_all(b"[")?;
    for (k, p) in points.iter().enumerate() {
        debug_assert!(p.is_finite(), "only finite points reach the output");
        if k > 0 {
            w.write_all(b",")?;
        }
        write!(w, "[{:?},{:?}]", p.x, p.y)?;
    }
    w.write_all(b"]")
}

/// Writes the decimal digits of `v` (without the formatting machinery: output of 10^6 points
/// holds about 10^7 indices).
fn write_u32<W: Write + ?Sized>(w: &mut W, mut v: u32) -> io::Result<()> {
    let mut buf = [0u8; 10];
    let mut i = buf.len();
    loop {
        i -= 1;
        buf[i] = b'0' + (v % 10) as u8;
        v /= 10;
        if v == 0 {
            break;
        }
    }
    w.write_all(&buf[i..])
}

/// Writes `[[a,b,...],...]`.
fn write_tuples<W: Write + ?Sized, const K: usize>(
    w: &mut W,
    tuples: &[[u32; K]],
) -> io::Result<()> {
    w.write_all(b"[")?;
    for (k, t) in tuples.iter().enumerate() {
        if k > 0 {
            w.write_all(b",")?;
        }
        w.write_all(b"[")?;
        for (m, &v) in t.iter().enumerate() {
            if m > 0 {
                w.write_all(b",")?;
            }
            write_u32(w, v)?;
        }
        w.write_all(b"]")?;
    }
    w.write_all(b"]")
}

/// Writes `{"points": [[x,y],...], "triangles": [[a,b,c],...], "edges": [[i,j],...]}` and a line end.
///
/// # Errors
/// The writer's error.
pub fn write_triangulation_json<W: Write + ?Sized>(
    w: &mut W,
    points: &[Point],
    triangles: &[[u32; 3]],
    edges: &[[u32; 2]],
) -> io::Result<()> {
    w.write_all(b"{\"points\":")?;
    write_points(w, points)?;
    w.write_all(b",\"triangles\":")?;
    write_tuples(w, triangles)?;
    w.write_all(b",\"edges\":")?;
    write_tuples(w, edges)?;
    w.write_all(b"}\n")
}

/// Writes `{"points": [[x,y],...], "edges": [[i,j],...]}` and a line end.
///
/// # Errors
/// The writer's error.
pub fn write_graph_json<W: Write + ?Sized>(
    w: &mut W,
    points: &[Point],
    edges: &[(u32, u32)],
) -> io::Result<()> {
    w.write_all(b"{\"points\":")?;
    write_points(w, points)?;
    w.write_all(b",\"edges\":[")?;
    for (k, &(i, j)) in edges.iter().enumerate() {
        if k > 0 {
            w.write_all(b",")?;
        }
        w.write_all(b"[")?;
        write_u32(w, i)?;
        w.write_all(b",")?;
        write_u32(w, j)?;
        w.write_all(b"]")?;
    }
    w.write_all(b"]")?;
    w.write_all(b"}\n")
}

/// Writes one `i j` line per edge.
///
/// # Errors
/// The writer's error.
pub fn write_edges<W: Write + ?Sized>(w: &mut W, edges: &[(u32, u32)]) -> io::Result<()> {
    for &(i, j) in edges {
        write_u32(w, i)?;
        w.write_all(b" ")?;
        write_u32(w, j)?;
        w.write_all(b"\n")?;
    }
    Ok(())
}

/// The `--stats` line: a JSON object of `n`, the phase times in seconds and any counts, in the
/// order given. Built by hand so the keys keep their order.
#[derive(Debug, Default, Clone)]
pub struct Stats {
    fields: Vec<(&'static str, StatValue)>,
}

#[derive(Debug, Clone)]
enum StatValue {
    Count(u64),
    Seconds(f64),
    Text(String),
}

impl Stats {
    /// An empty record.
    pub fn new() -> Self {
        Stats::default()
    }

    /// Adds an integer field.
    pub fn count(&mut self, key: &'static str, v: usize) -> &mut Self {
        self.fields.push((key, StatValue::Count(v as u64)));
        self
    }

    /// Adds a wall-time field in seconds.
    pub fn seconds(&mut self, key: &'static str, d: std::time::Duration) -> &mut Self {
        self.fields.push((key, StatValue::Seconds(d.as_secs_f64())));
        self
    }

    /// Adds a string field.
    pub fn text(&mut self, key: &'static str, v: &str) -> &mut Self {
        self.fields.push((key, StatValue::Text(v.to_string())));
        self
    }

    /// The record as one line of JSON (no line end).
    pub fn to_json(&self) -> String {
        let mut out = String::from("{");
        for (k, (key, v)) in self.fields.iter().enumerate() {
            if k > 0 {
                out.push(',');
            }
            let value = match v {
                StatValue::Count(c) => serde_json::Value::from(*c),
                StatValue::Seconds(s) => serde_json::Value::from(*s),
                StatValue::Text(t) => serde_json::Value::from(t.as_str()),
            };
            out.push_str(&serde_json::Value::from(*key).to_string());
            out.push(':');
            out.push_str(&value.to_string());
        }
        out.push('}');
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangulation_json_shape_and_exact_numbers() -> Result<(), Box<dyn std::error::Error>> {
        let pts = [
            Point::new(-0.0, 5e-324),
            Point::new(1e300, 0.1),
            Point::new(1.0, -2.5),
        ];
        let mut buf = Vec::new();
        write_triangulation_json(&mut buf, &pts, &[[0, 1, 2]], &[[0, 1], [0, 2], [1, 2]])?;
        let text = String::from_utf8(buf)?;
        assert_eq!(
            text,
            "{\"points\":[[-0.0,5e-324],[1e300,0.1],[1.0,-2.5]],\"triangles\":[[0,1,2]],\
             \"edges\":[[0,1],[0,2],[1,2]]}\n"
        );
        let v: serde_json::Value = serde_json::from_str(&text)?;
        assert_eq!(v["points"][0][1].as_f64(), Some(5e-324));
        Ok(())
    }

    proptest::proptest! {
        #[test]
        fn json_numbers_parse_back_to_the_same_bits(
            bits in proptest::collection::vec(proptest::prelude::any::<u64>(), 2..20)
        ) {
            let pts: Vec<Point> = bits
                .chunks_exact(2)
                .map(|c| Point::new(f64::from_bits(c[0]), f64::from_bits(c[1])))
                .filter(|p| p.is_finite())
                .collect();
            let mut buf = Vec::new();
            write_graph_json(&mut buf, &pts, &[(0, 1)]).expect("write to a Vec");
            let v: serde_json::Value = serde_json::from_slice(&buf).expect("valid JSON");
            let back = v["points"].as_array().expect("points array");
            proptest::prop_assert_eq!(back.len(), pts.len());
            for (q, p) in back.iter().zip(&pts) {
                let (x, y) = (q[0].as_f64().expect("x"), q[1].as_f64().expect("y"));
                proptest::prop_assert_eq!((x.to_bits(), y.to_bits()), (p.x.to_bits(), p.y.to_bits()));
            }
        }
    }

    #[test]
    fn graph_json_has_no_triangles_key() -> Result<(), Box<dyn std::error::Error>> {
        let mut buf = Vec::new();
        write_graph_json(&mut buf, &[Point::new(0.0, 0.0)], &[])?;
        assert_eq!(
            String::from_utf8(buf)?,
            "{\"points\":[[0.0,0.0]],\"edges\":[]}\n"
        );
        Ok(())
    }

    #[test]
    fn integers_written_in_decimal() -> io::Result<()> {
        for v in [0u32, 7, 10, 99, 100, 12345, 4_000_000_000, u32::MAX] {
            let mut buf = Vec::new();
            write_u32(&mut buf, v)?;
            assert_eq!(buf, v.to_string().into_bytes());
        }
        Ok(())
    }

    #[test]
    fn edges_format_one_pair_per_line() -> io::Result<()> {
        let mut buf = Vec::new();
        write_edges(&mut buf, &[(0, 3), (2, 10)])?;
        assert_eq!(buf, b"0 3\n2 10\n");
        Ok(())
    }

    #[test]
    fn stats_keys_in_order() {
        let mut s = Stats::new();
        s.count("n", 3)
            .seconds("parse_s", std::time::Duration::from_millis(1500))
            .text("algo", "dc");
        assert_eq!(s.to_json(), "{\"n\":3,\"parse_s\":1.5,\"algo\":\"dc\"}");
    }
}
