//! The JSON API of `lune serve`: request types, their validation, and the
//! limits.
//!
//! Validation happens once, here, before any computation: a request that
//! passes gives finite points, known layer names, `beta >= 1`, a known hull
//! policy and a positive radius. Anything else is an [`ApiError`] with a 4xx
//! status and a message naming the field (and the index of a bad point).
//!
//! | Limit | Value | Status when exceeded |
//! |---|---|---|
//! | body size | [`MAX_BODY_BYTES`] (16 MiB) | 413 |
//! | points per request | [`MAX_POINTS`] (200 000) | 413 |
//! | layers per request | [`MAX_LAYERS`] | 400 |
//! | points of a preset | [`MAX_POINTS`] | 400 |

use std::fmt;

use lune_methods::Spec;
pub use lune_reconstruct::HullPolicy;
use serde_json::Value;

/// Largest accepted request body, in bytes (16 MiB: 10^5 points as JSON take
/// about 4 MB).
pub const MAX_BODY_BYTES: usize = 16 << 20;
/// Largest accepted point set (input points, duplicates included).
pub const MAX_POINTS: usize = 200_000;
/// Largest number of layers in one request.
pub const MAX_LAYERS: usize = 32;

/// A request the server refuses, or a computation that failed.
#[derive(Clone, Debug, PartialEq)]
pub struct ApiError {
    /// HTTP status (4xx: the request's fault; 500: ours).
    pub status: u16,
    /// What is wrong, for a person.
    pub message: String,
}

impl ApiError {
    /// An error with this status and message.
    pub fn new(status: u16, message: String) -> ApiError {
        ApiError { status, message }
    }

    /// 400 Bad Request.
    pub fn bad(message: impl Into<String>) -> ApiError {
        ApiError::new(400, message.into())
    }

    /// 413 Payload Too Large, for a body of `len` bytes.
    pub fn too_large(len: usize) -> ApiError {
        ApiError::new(
            413,
            format!("request body of {len} bytes exceeds the limit of {MAX_BODY_BYTES} bytes"),
        )
    }
}

impl fmt::Display for ApiError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {}", self.status, self.message)
    }
}

impl std::error::Error for ApiError {}

/// One layer of a compute request.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Layer {
    /// The Voronoi diagram: finite edges and unbounded rays.
    Voronoi,
    /// A method of the table (`lune_methods`), with its parameters.
    Method(Spec),
}

/// Parses a layer name: `voronoi`, or a name of the method table
/// (`lune_methods::methods`: `delaunay`, `rng`, `beta=B`, `cr`, `crwn`, ...).
pub fn parse_layer(name: &str) -> Result<Layer, ApiError> {
    if name == "voronoi" {
        return Ok(Layer::Voronoi);
    }
    let base = name.split_once('=').map_or(name, |(b, _)| b);
    if lune_methods::method(base).is_none() {
        return Err(ApiError::bad(format!(
            "unknown layer {name:?}; known: voronoi, {}",
            lune_methods::names()
        )));
    }
    name.parse::<Spec>()
        .map(Layer::Method)
        .map_err(|e| ApiError::bad(format!("layer {name:?}: {e}")))
}

/// `POST /api/compute`: the point set and what to compute on it.
///
/// ```json
/// {"points": [[0,0],[1,0],[0,1]], "layers": ["delaunay","voronoi","cr"],
///  "hull": "finite", "radius": null}
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ComputeRequest {
    /// The points, in the page's order (their indices name them in edges).
    pub points: Vec<[f64; 2]>,
    /// Instead of `points`: the `points_id` of an earlier answer, naming the
    /// point set the server still holds (409 when it does not any more).
    pub points_ref: Option<String>,
    /// The layers, each with the name the page asked for (the response's key).
    pub layers: Vec<(String, Layer)>,
    /// Hull-cell policy for `cr` and `crwn`.
    pub hull: HullPolicy,
    /// CRWN's prune-circle radius; `None` is the library's default (the `crwn`
    /// layer answers the radius it used).
    pub radius: Option<f64>,
    /// Make a noisy copy of the points (the CRWN panel) and compute
    /// `noisy_layers` on it.
    pub noise: Option<NoiseOptions>,
    /// The layers computed on the noisy copy.
    pub noisy_layers: Vec<(String, Layer)>,
    /// Also check the graph hierarchy (`lune_graphs::hierarchy`).
    pub hierarchy: bool,
    /// How the answer writes its big arrays.
    pub encoding: Encoding,
}

/// How an answer writes its big arrays (`"encoding"` of a compute request).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Encoding {
    /// JSON arrays: `"edges": [[i, j], ...]` (the default).
    #[default]
    Json,
    /// Each big array as one base64 string of little-endian numbers, flat:
    /// `edges` (every layer's, Voronoi's too) as `u32` pairs, Voronoi
    /// `vertices` as `f64` pairs and `rays` as `f64` triples (vertex, dx,
    /// dy), CR's `deleted` as `f64` quintuples (i, j, length, d_i, d_j;
    /// d = infinity is `+inf`). The page uses it: 10^5 points' Voronoi
    /// diagram is 7 MB instead of 18 MB, and decoding is a typed-array view.
    Base64,
}

/// Parses a JSON body into an object; a key repeated in any object of it is
/// refused (serde_json would keep the last one silently).
fn parse_object(body: &[u8]) -> Result<serde_json::Map<String, Value>, ApiError> {
    let text = std::str::from_utf8(body)
        .map_err(|e| ApiError::bad(format!("the body is not UTF-8: {e}")))?;
    let value = serde_json::from_str::<Strict>(text)
        .map_err(|e| ApiError::bad(format!("malformed JSON: {e}")))?
        .0;
    match value {
        Value::Object(map) => Ok(map),
        _ => Err(ApiError::bad("the body must be a JSON object")),
    }
}

/// A JSON value whose objects have no repeated key.
struct Strict(Value);

impl<'de> serde::Deserialize<'de> for Strict {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Strict, D::Error> {
        d.deserialize_any(StrictVisitor).map(Strict)
    }
}

struct StrictVisitor;

impl<'de> serde::de::Visitor<'de> for StrictVisitor {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E>(self, v: bool) -> Result<Value, E> {
        Ok(Value::Bool(v))
    }
    fn visit_i64<E>(self, v: i64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_u64<E>(self, v: u64) -> Result<Value, E> {
        Ok(Value::from(v))
    }
    fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<Value, E> {
        serde_json::Number::from_f64(v)
            .map(Value::Number)
            .ok_or_else(|| E::custom("a number is not finite"))
    }
    fn visit_str<E>(self, v: &str) -> Result<Value, E> {
        Ok(Value::String(v.to_string()))
    }
    fn visit_string<E>(self, v: String) -> Result<Value, E> {
        Ok(Value::String(v))
    }
    fn visit_unit<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut items = Vec::new();
        while let Some(Strict(v)) = seq.next_element()? {
            items.push(v);
        }
        Ok(Value::Array(items))
    }
    fn visit_map<A: serde::de::MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut out = serde_json::Map::new();
        while let Some(key) = map.next_key::<String>()? {
            let Strict(v) = map.next_value()?;
            if out.insert(key.clone(), v).is_some() {
                return Err(serde::de::Error::custom(format!("duplicate key {key:?}")));
            }
        }
        Ok(Value::Object(out))
    }
}

/// The compute body's fast path: `points` straight into a vector (10^5
/// points in a few ms), every other key a [`Strict`] value; a repeated key
/// is refused.
struct FastBody {
    points: Option<Vec<[f64; 2]>>,
    rest: serde_json::Map<String, Value>,
}

impl<'de> serde::Deserialize<'de> for FastBody {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<FastBody, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = FastBody;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a JSON object")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut map: A,
            ) -> Result<FastBody, A::Error> {
                let mut body = FastBody {
                    points: None,
                    rest: serde_json::Map::new(),
                };
                while let Some(key) = map.next_key::<String>()? {
                    let repeated = if key == "points" {
                        body.points.replace(map.next_value()?).is_some()
                    } else {
                        let Strict(v) = map.next_value()?;
                        body.rest.insert(key.clone(), v).is_some()
                    };
                    if repeated {
                        return Err(serde::de::Error::custom(format!("duplicate key {key:?}")));
                    }
                }
                Ok(body)
            }
        }
        d.deserialize_map(V)
    }
}

fn too_many_points(n: usize) -> ApiError {
    ApiError::new(
        413,
        format!("{n} points exceed the limit of {MAX_POINTS} points"),
    )
}

/// Reads `"points": [[x, y], ...]`: finite numbers, at most [`MAX_POINTS`].
pub fn parse_points(value: Option<&Value>) -> Result<Vec<[f64; 2]>, ApiError> {
    let Some(value) = value else {
        return Err(ApiError::bad("missing field \"points\""));
    };
    let Value::Array(items) = value else {
        return Err(ApiError::bad("\"points\" must be an array of [x, y] pairs"));
    };
    if items.len() > MAX_POINTS {
        return Err(too_many_points(items.len()));
    }
    let mut points = Vec::with_capacity(items.len());
    for (i, item) in items.iter().enumerate() {
        let pair = match item {
            Value::Array(xy) if xy.len() == 2 => xy,
            _ => {
                return Err(ApiError::bad(format!(
                    "point {i}: must be an array of two numbers [x, y]"
                )))
            }
        };
        let mut xy = [0.0; 2];
        for (k, v) in pair.iter().enumerate() {
            let c = v.as_f64().ok_or_else(|| {
                ApiError::bad(format!("point {i}: coordinate {k} is not a number"))
            })?;
            if !c.is_finite() {
                return Err(ApiError::bad(format!(
                    "point {i}: coordinate {k} is not finite"
                )));
            }
            xy[k] = c;
        }
        points.push(xy);
    }
    Ok(points)
}

fn positive_number(
    map: &serde_json::Map<String, Value>,
    key: &str,
) -> Result<Option<f64>, ApiError> {
    match map.get(key) {
        None | Some(Value::Null) => Ok(None),
        Some(v) => {
            let x = v
                .as_f64()
                .ok_or_else(|| ApiError::bad(format!("\"{key}\" must be a number")))?;
            if !x.is_finite() || x <= 0.0 {
                return Err(ApiError::bad(format!(
                    "\"{key}\" must be a positive finite number (got {x})"
                )));
            }
            Ok(Some(x))
        }
    }
}

fn unsigned(
    map: &serde_json::Map<String, Value>,
    key: &str,
    default: u64,
) -> Result<u64, ApiError> {
    match map.get(key) {
        None | Some(Value::Null) => Ok(default),
        Some(v) => v
            .as_u64()
            .ok_or_else(|| ApiError::bad(format!("\"{key}\" must be a non-negative integer"))),
    }
}

fn reject_unknown(map: &serde_json::Map<String, Value>, known: &[&str]) -> Result<(), ApiError> {
    match map.keys().find(|k| !known.contains(&k.as_str())) {
        Some(k) => Err(ApiError::bad(format!(
            "unknown field {k:?}; known: {}",
            known.join(", ")
        ))),
        None => Ok(()),
    }
}

/// Reads a list of layer names (duplicates dropped, order kept).
fn parse_layers(value: Option<&Value>, key: &str) -> Result<Vec<(String, Layer)>, ApiError> {
    let mut layers: Vec<(String, Layer)> = Vec::new();
    match value {
        None | Some(Value::Null) => {}
        Some(Value::Array(names)) => {
            if names.len() > MAX_LAYERS {
                return Err(ApiError::bad(format!(
                    "{} {key} exceed the limit of {MAX_LAYERS}",
                    names.len()
                )));
            }
            for name in names {
                let Value::String(name) = name else {
                    return Err(ApiError::bad(format!(
                        "\"{key}\" must be an array of strings"
                    )));
                };
                let layer = parse_layer(name)?;
                if !layers.iter().any(|(n, _)| n == name) {
                    layers.push((name.clone(), layer));
                }
            }
        }
        Some(_) => {
            return Err(ApiError::bad(format!(
                "\"{key}\" must be an array of strings"
            )))
        }
    }
    Ok(layers)
}

impl ComputeRequest {
    /// Parses and validates a `POST /api/compute` body.
    pub fn from_json(body: &[u8]) -> Result<ComputeRequest, ApiError> {
        // Fast path: the points straight into a vector; anything it refuses
        // goes the slow way, which names the fault.
        let (points, map, has_points) = match serde_json::from_slice::<FastBody>(body) {
            Ok(FastBody {
                points: Some(points),
                rest,
            }) => {
                if points.len() > MAX_POINTS {
                    return Err(too_many_points(points.len()));
                }
                (points, rest, true)
            }
            _ => {
                let map = parse_object(body)?;
                if map.contains_key("points_ref") && !map.contains_key("points") {
                    (Vec::new(), map, false)
                } else {
                    (parse_points(map.get("points"))?, map, true)
                }
            }
        };
        debug_assert!(
            points.iter().flatten().all(|c| c.is_finite()),
            "JSON numbers are finite"
        );
        reject_unknown(
            &map,
            &[
                "points",
                "layers",
                "hull",
                "radius",
                "noise",
                "noisy_layers",
                "hierarchy",
                "encoding",
                "points_ref",
            ],
        )?;
        let points_ref = match map.get("points_ref") {
            None | Some(Value::Null) => None,
            Some(Value::String(id)) if !has_points => Some(id.clone()),
            Some(Value::String(_)) => {
                return Err(ApiError::bad("send \"points\" or \"points_ref\", not both"))
            }
            Some(_) => return Err(ApiError::bad("\"points_ref\" must be a string")),
        };
        if points_ref.is_some() && map.get("noise").is_some_and(|v| !v.is_null()) {
            return Err(ApiError::bad(
                "\"noise\" needs the points themselves, not \"points_ref\"",
            ));
        }
        let layers = parse_layers(map.get("layers"), "layers")?;
        let noisy_layers = parse_layers(map.get("noisy_layers"), "noisy_layers")?;
        let noise = match map.get("noise") {
            None | Some(Value::Null) => None,
            Some(v) => Some(NoiseOptions::from_value(v, points.len())?),
        };
        if noise.is_none() && !noisy_layers.is_empty() {
            return Err(ApiError::bad("\"noisy_layers\" needs \"noise\""));
        }
        let hull = match map.get("hull") {
            None | Some(Value::Null) => HullPolicy::Finite,
            Some(Value::String(s)) => HullPolicy::parse(s).ok_or_else(|| {
                ApiError::bad(format!(
                    "unknown hull policy {s:?}; known: finite, infinite, clip"
                ))
            })?,
            Some(_) => return Err(ApiError::bad("\"hull\" must be a string")),
        };
        let radius = positive_number(&map, "radius")?;
        let hierarchy = match map.get("hierarchy") {
            None | Some(Value::Null) => false,
            Some(Value::Bool(b)) => *b,
            Some(_) => return Err(ApiError::bad("\"hierarchy\" must be true or false")),
        };
        let encoding = match map.get("encoding") {
            None | Some(Value::Null) => Encoding::Json,
            Some(Value::String(s)) if s == "json" => Encoding::Json,
            Some(Value::String(s)) if s == "base64" => Encoding::Base64,
            Some(v) => {
                return Err(ApiError::bad(format!(
                    "unknown encoding {v}; known: \"json\", \"base64\""
                )))
            }
        };
        Ok(ComputeRequest {
            points_ref,
            encoding,
            hierarchy,
            points,
            layers,
            hull,
            radius,
            noise,
            noisy_layers,
        })
    }
}

/// `POST /api/preset`: a sample from lune's samplers.
///
/// ```json
/// {"curve": "circle", "n": 100, "seed": 1}
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct PresetRequest {
    /// The sampler's curve name (see `GET /api/info`).
    pub curve: String,
    /// Number of samples, 1..=[`MAX_POINTS`].
    pub n: usize,
    /// Seed of the deterministic sampler.
    pub seed: u64,
    /// Sample adaptively as an eps-sample instead of `n` points evenly spaced
    /// (smooth shapes only; `0 < eps <= 1`).
    pub eps: Option<f64>,
}

impl PresetRequest {
    /// Parses and validates a `POST /api/preset` body.
    pub fn from_json(body: &[u8]) -> Result<PresetRequest, ApiError> {
        let map = parse_object(body)?;
        reject_unknown(&map, &["curve", "n", "seed", "eps"])?;
        let curve = match map.get("curve") {
            Some(Value::String(s)) => s.clone(),
            _ => return Err(ApiError::bad("\"curve\" must be a string")),
        };
        let n = unsigned(&map, "n", 100)?;
        if n == 0 || n > MAX_POINTS as u64 {
            return Err(ApiError::bad(format!(
                "\"n\" must be between 1 and {MAX_POINTS} (got {n})"
            )));
        }
        let seed = unsigned(&map, "seed", 1)?;
        let eps = positive_number(&map, "eps")?;
        if let Some(e) = eps {
            if e > 1.0 {
                return Err(ApiError::bad(format!(
                    "\"eps\" must be at most 1 (got {e})"
                )));
            }
        }
        Ok(PresetRequest {
            curve,
            n: n as usize,
            seed,
            eps,
        })
    }
}

/// The noise of the CRWN panel: from the reference sample (the request's
/// points), `copies` noise points per reference point by the thesis's noise
/// model (within `eps / 2 * f(p)` of `p`, `f(p)` the distance from `p` to the
/// nearest vertex of its Voronoi cell).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NoiseOptions {
    /// The sampling parameter eps of the model, in (0, 1].
    pub eps: f64,
    /// Noise points per reference point (1..=16).
    pub copies: usize,
    /// Seed of the deterministic noise.
    pub seed: u64,
}

impl NoiseOptions {
    fn from_value(value: &Value, reference: usize) -> Result<NoiseOptions, ApiError> {
        let Value::Object(map) = value else {
            return Err(ApiError::bad(
                "\"noise\" must be an object {eps, copies, seed}",
            ));
        };
        reject_unknown(map, &["eps", "copies", "seed"])?;
        let eps = positive_number(map, "eps")?.unwrap_or(0.2);
        if eps > 1.0 {
            return Err(ApiError::bad(format!(
                "noise: \"eps\" must be at most 1 (got {eps})"
            )));
        }
        let copies = unsigned(map, "copies", 3)?;
        if !(1..=16).contains(&copies) {
            return Err(ApiError::bad(format!(
                "noise: \"copies\" must be between 1 and 16 (got {copies})"
            )));
        }
        if reference as u64 * copies > MAX_POINTS as u64 {
            return Err(ApiError::new(
                413,
                format!("{reference} x {copies} noise points exceed the limit of {MAX_POINTS}"),
            ));
        }
        let seed = unsigned(map, "seed", 1)?;
        Ok(NoiseOptions {
            eps,
            copies: copies as usize,
            seed,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compute_request_minimal() -> Result<(), ApiError> {
        let r = ComputeRequest::from_json(br#"{"points": [[0,0],[1,2.5]]}"#)?;
        assert_eq!(r.points, vec![[0.0, 0.0], [1.0, 2.5]]);
        assert!(r.layers.is_empty());
        assert_eq!(r.hull, HullPolicy::Finite);
        assert_eq!(r.radius, None);
        Ok(())
    }

    #[test]
    fn layers_parse_and_deduplicate() -> Result<(), ApiError> {
        let r = ComputeRequest::from_json(
            br#"{"points": [], "layers": ["rng","beta=1.7","rng","beta-circle=1","voronoi","cr","crwn"], "hull": "clip", "radius": 0.5}"#,
        )?;
        let names: Vec<_> = r.layers.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            ["rng", "beta=1.7", "beta-circle=1", "voronoi", "cr", "crwn"]
        );
        assert_eq!(r.layers[1].1, Layer::Method("beta=1.7".parse().unwrap()));
        assert_eq!(r.hull, HullPolicy::Clip);
        assert_eq!(r.radius, Some(0.5));
        Ok(())
    }

    #[test]
    fn beta_below_one_nan_and_text_are_refused() {
        for name in [
            "beta=0.99",
            "beta=nan",
            "beta=inf",
            "beta=x",
            "beta-circle=-1",
            "beta=",
        ] {
            let e = parse_layer(name).expect_err(name);
            assert_eq!(e.status, 400, "{name}");
        }
    }

    #[test]
    fn unknown_layer_and_hull_are_refused() {
        let e = ComputeRequest::from_json(br#"{"points": [], "layers": ["delaunay2"]}"#)
            .expect_err("unknown layer");
        assert!(e.message.contains("unknown layer"), "{}", e.message);
        let e = ComputeRequest::from_json(br#"{"points": [], "hull": "round"}"#)
            .expect_err("unknown hull");
        assert!(e.message.contains("hull"), "{}", e.message);
    }

    #[test]
    fn bad_points_name_their_index() {
        for (body, needle) in [
            (r#"{"points": [[0,0],[1]]}"#, "point 1"),
            (r#"{"points": [[0,0],[1,"a"]]}"#, "point 1: coordinate 1"),
            (r#"{"points": [[0,0],[1e999,0]]}"#, "malformed JSON"),
            (r#"{"points": [[NaN,0]]}"#, "malformed JSON"),
            (r#"{"points": {"x": 1}}"#, "array"),
            (r#"{}"#, "missing field"),
            (r#"[1,2]"#, "object"),
            (r#"{"points": [], "extra": 1}"#, "unknown field"),
        ] {
            let e = ComputeRequest::from_json(body.as_bytes()).expect_err(body);
            assert_eq!(e.status, 400, "{body}");
            assert!(e.message.contains(needle), "{body}: {}", e.message);
        }
    }

    #[test]
    fn radius_must_be_positive() {
        for r in ["0", "-1", "\"a\""] {
            let body = format!(r#"{{"points": [], "radius": {r}}}"#);
            assert!(ComputeRequest::from_json(body.as_bytes()).is_err(), "{r}");
        }
    }

    #[test]
    fn too_many_points_is_413() {
        let mut body = String::from(r#"{"points": ["#);
        for i in 0..=MAX_POINTS {
            if i > 0 {
                body.push(',');
            }
            body.push_str("[0,0]");
        }
        body.push_str("]}");
        let e = ComputeRequest::from_json(body.as_bytes()).expect_err("too many");
        assert_eq!(e.status, 413);
    }

    #[test]
    fn preset_and_noise_validate() {
        assert!(PresetRequest::from_json(br#"{"curve": "circle", "n": 0}"#).is_err());
        assert!(PresetRequest::from_json(br#"{"curve": "circle", "n": -3}"#).is_err());
        assert!(PresetRequest::from_json(br#"{"n": 3}"#).is_err());
        for bad in [
            r#"{"points": [], "noise": {"eps": 2}}"#,
            r#"{"points": [], "noise": {"copies": 0}}"#,
            r#"{"points": [], "noise": {"sigma": 1}}"#,
            r#"{"points": [], "noise": 3}"#,
            r#"{"points": [], "noisy_layers": ["crwn"]}"#,
        ] {
            assert!(ComputeRequest::from_json(bad.as_bytes()).is_err(), "{bad}");
        }
        let ok = ComputeRequest::from_json(
            br#"{"points": [[1,1]], "noise": {"eps": 0.1, "seed": 7}, "noisy_layers": ["crwn"]}"#,
        );
        assert_eq!(
            ok.map(|r| (r.noise, r.noisy_layers.len())),
            Ok((
                Some(NoiseOptions {
                    eps: 0.1,
                    copies: 3,
                    seed: 7
                }),
                1
            ))
        );
    }
}
