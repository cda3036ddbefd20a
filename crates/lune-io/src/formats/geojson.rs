//! GeoJSON (RFC 7946) points: a `MultiPoint` or `Point` geometry, a `Feature` holding one, or
//! a `FeatureCollection` of such features (points in document order; a feature whose geometry
//! is `null` adds none). A position is `[x, y]` or `[x, y, altitude, ...]`: the first two
//! numbers are the point, the rest is ignored. Other members (`properties`, `bbox`, `id`,
//! foreign members) are ignored; other geometry types are refused.
//!
//! Numbers are JSON numbers, rounded to the nearest `f64` (`serde_json` with
//! `float_roundtrip`); one that overflows `f64` is an error. Errors name the line `serde_json`
//! reports (the place of a syntax error or a wrong value), or, for a member that does not fit
//! its object's `type`, the document's first line.

use core::fmt;

use serde::de::{self, Deserialize, Deserializer, SeqAccess, Visitor};

use lune_predicates::Point;

use super::FormatError;

/// A position `[x, y, ...]`: the first two numbers.
struct Position(Point);

struct PositionVisitor;

impl<'de> Visitor<'de> for PositionVisitor {
    type Value = Position;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a position [x, y]")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Position, A::Error> {
        let short = || de::Error::custom("a position needs two numbers: GeoJSON's is [x, y]");
        let x: f64 = seq.next_element()?.ok_or_else(short)?;
        let y: f64 = seq.next_element()?.ok_or_else(short)?;
        // An altitude (and anything after it) is read and ignored.
        while seq.next_element::<f64>()?.is_some() {}
        Ok(Position(Point::new(x, y)))
    }
}

impl<'de> Deserialize<'de> for Position {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_seq(PositionVisitor)
    }
}

/// `coordinates`: one position (a `Point`) or an array of them (a `MultiPoint`), told apart
/// by the first element while streaming (so errors keep their place in the file).
enum Coordinates {
    One(Point),
    Many(Vec<Point>),
}

/// The first element of `coordinates`: a number (a `Point`'s x) or a position.
enum Element {
    Number(f64),
    Position(Point),
}

struct ElementVisitor;

impl<'de> Visitor<'de> for ElementVisitor {
    type Value = Element;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a number or a position [x, y]")
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Element, E> {
        Ok(Element::Number(v))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Element, E> {
        Ok(Element::Number(v as f64))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Element, E> {
        Ok(Element::Number(v as f64))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Element, A::Error> {
        PositionVisitor
            .visit_seq(seq)
            .map(|p| Element::Position(p.0))
    }
}

impl<'de> Deserialize<'de> for Element {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ElementVisitor)
    }
}

struct CoordinatesVisitor;

impl<'de> Visitor<'de> for CoordinatesVisitor {
    type Value = Coordinates;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a position [x, y] or an array of positions")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Coordinates, A::Error> {
        match seq.next_element::<Element>()? {
            None => Ok(Coordinates::Many(Vec::new())),
            Some(Element::Number(x)) => {
                let y: f64 = seq.next_element()?.ok_or_else(|| {
                    de::Error::custom("a position needs two numbers: GeoJSON's is [x, y]")
                })?;
                while seq.next_element::<f64>()?.is_some() {}
                Ok(Coordinates::One(Point::new(x, y)))
            }
            Some(Element::Position(p)) => {
                let mut v = vec![p];
                while let Some(Position(p)) = seq.next_element()? {
                    v.push(p);
                }
                Ok(Coordinates::Many(v))
            }
        }
    }
}

impl<'de> Deserialize<'de> for Coordinates {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_seq(CoordinatesVisitor)
    }
}

/// The object types lune reads.
#[derive(serde::Deserialize, Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    Point,
    MultiPoint,
    Feature,
    FeatureCollection,
}

/// A GeoJSON object: members of every kind, checked against `type` afterwards.
#[derive(serde::Deserialize)]
struct Object {
    #[serde(rename = "type")]
    kind: Kind,
    coordinates: Option<Coordinates>,
    geometry: Option<Box<Object>>,
    features: Option<Vec<Object>>,
}

/// Appends the points of a geometry (`Point` or `MultiPoint`).
fn geometry(o: Object, out: &mut Vec<Point>) -> Result<(), String> {
    match (o.kind, o.coordinates) {
        (Kind::Point, Some(Coordinates::One(p))) => out.push(p),
        (Kind::MultiPoint, Some(Coordinates::Many(v))) => out.extend(v),
        (Kind::Point, Some(Coordinates::Many(_))) => {
            return Err("a Point's coordinates are one position [x, y]".into())
        }
        (Kind::MultiPoint, Some(Coordinates::One(_))) => {
            return Err("a MultiPoint's coordinates are an array of positions [[x, y], ...]".into())
        }
        (k @ (Kind::Point | Kind::MultiPoint), None) => {
            return Err(format!("a {k:?} without `coordinates`"))
        }
        (k, _) => return Err(format!("a {k:?} where a Point or MultiPoint is expected")),
    }
    Ok(())
}

/// Appends the points of a `Feature` (none when its geometry is `null`).
fn feature(o: Object, out: &mut Vec<Point>) -> Result<(), String> {
    match o.kind {
        Kind::Feature => match o.geometry {
            Some(g) => geometry(*g, out),
            None => Ok(()),
        },
        k => Err(format!("a {k:?} where a Feature is expected")),
    }
}

/// Appends the points of the document.
fn document(o: Object, out: &mut Vec<Point>) -> Result<(), String> {
    match o.kind {
        Kind::Point | Kind::MultiPoint => geometry(o, out),
        Kind::Feature => feature(o, out),
        Kind::FeatureCollection => {
            for f in o.features.ok_or("a FeatureCollection without `features`")? {
                feature(f, out)?;
            }
            Ok(())
        }
    }
}

/// Reads the points of a GeoJSON document (see the module docs).
pub(super) fn read(bytes: &[u8]) -> Result<Vec<Point>, FormatError> {
    let body = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let doc: Object = serde_json::from_slice(body).map_err(|e| FormatError::GeoJson {
        line: e.line().max(1),
        message: strip_position(&e.to_string()),
    })?;
    let mut out = Vec::new();
    document(doc, &mut out).map_err(|message| FormatError::GeoJson {
        // A misplaced member has no place of its own: name the document's first line.
        line: 1 + body
            .iter()
            .take_while(|b| b.is_ascii_whitespace())
            .filter(|&&b| b == b'\n')
            .count(),
        message,
    })?;
    Ok(out)
}

/// `serde_json`'s message without its ` at line L column C` (the line is reported apart).
fn strip_position(m: &str) -> String {
    match m.rfind(" at line ") {
        Some(k) => m[..k].to_string(),
        None => m.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn xy(v: &[Point]) -> Vec<(f64, f64)> {
        v.iter().map(|p| (p.x, p.y)).collect()
    }

    fn line_of(bytes: &[u8]) -> (usize, String) {
        match read(bytes) {
            Err(FormatError::GeoJson { line, message }) => (line, message),
            other => panic!("expected a GeoJSON error, got {other:?}"),
        }
    }

    #[test]
    fn multipoint_feature_and_collection() {
        let mp = br#"{"type": "MultiPoint", "coordinates": [[0, 0], [1.5, -2], [3, 4, 99]]}"#;
        assert_eq!(
            xy(&read(mp).unwrap()),
            [(0.0, 0.0), (1.5, -2.0), (3.0, 4.0)]
        );
        let f = br#"{"type": "Feature", "properties": {"name": "a"},
                     "geometry": {"type": "MultiPoint", "coordinates": [[0.1, 0.2]]}}"#;
        assert_eq!(xy(&read(f).unwrap()), [(0.1, 0.2)]);
        let fc = br#"{"type": "FeatureCollection", "features": [
            {"type": "Feature", "geometry": {"type": "Point", "coordinates": [1, 2]}},
            {"type": "Feature", "geometry": null},
            {"type": "Feature", "geometry": {"type": "MultiPoint", "coordinates": [[3, 4], [5, 6]]}}
        ]}"#;
        assert_eq!(xy(&read(fc).unwrap()), [(1.0, 2.0), (3.0, 4.0), (5.0, 6.0)]);
        // Exact decimal rounding and the sign of zero.
        let p =
            read(br#"{"type":"MultiPoint","coordinates":[[0.1,-0.0],[5e-324,1e300]]}"#).unwrap();
        assert_eq!(p[0].x.to_bits(), 0.1f64.to_bits());
        assert!(p[0].y.is_sign_negative());
        assert_eq!(p[1].x.to_bits(), 1);
        assert!(read(br#"{"type":"MultiPoint","coordinates":[]}"#)
            .unwrap()
            .is_empty());
    }

    #[test]
    fn bad_documents_name_the_line() {
        assert_eq!(
            line_of(b"{\"type\": \"MultiPoint\",\n \"coordinates\": [[0, 0],\n [1, ]]}").0,
            3
        );
        let (l, m) = line_of(b"{\"type\": \"Polygon\", \"coordinates\": []}");
        assert_eq!(l, 1);
        assert!(m.contains("Polygon"), "{m}");
        let (_, m) = line_of(b"{\"type\": \"MultiPoint\", \"coordinates\": [[1]]}");
        assert!(m.contains("[x, y]"), "{m}");
        assert!(
            line_of(b"{\"type\": \"MultiPoint\", \"coordinates\": [[1, 1e999]]}")
                .1
                .contains("range")
        );
        line_of(b"{\"type\": \"MultiPoint\", \"coordinates\": [[\"1\", 2]]}");
        line_of(b"{\"coordinates\": [[1, 2]]}");
        line_of(b"{\"type\": \"MultiPoint\"}");
        line_of(b"{} trailing");
        line_of(&[b'['; 10_000]);
        line_of(b"{\"type\": \"MultiPoint\", \"coordinates\": [[1, 2]]} {}");
    }
}
