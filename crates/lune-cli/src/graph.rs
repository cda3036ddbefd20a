//! `lune graph KIND [--format json|edges|svg|none] [--stats] FILE`.
//!
//! Every kind is computed from the one Delaunay triangulation of the input (its vertex ids are
//! input indices, duplicates merged into their first occurrence), then written with edges
//! `i < j`, sorted, no repeats.

use std::fmt;
use std::str::FromStr;
use std::time::{Duration, Instant};

use clap::{Args, ValueEnum};
use lune_delaunay::Algorithm;
use lune_graphs::{GraphError, GraphKind};
use lune_predicates::domain::{MAX_BETA, MAX_DEGREE};
use lune_predicates::Point;
use lune_reconstruct::{cr, crwn_on, CrwnError, CrwnParams, HullPolicy};

use crate::error::CliError;
use crate::pipeline::{
    load, report_duplicates, stderr_line, triangulate_loaded, with_stdout, Triangulated,
};
use lune_io::json::{write_edges, write_graph_json, Stats};
use lune_io::points::Source;
use lune_io::svg::{Figure, Style};

/// Extra help for `lune graph --help`.
pub const AFTER_HELP: &str = "\
KINDS (conventions are exact, no tolerance)
  delaunay          the edges of the Delaunay triangulation
  gabriel           no other point in the CLOSED disk with diameter pq
  rng               relative neighbourhood graph: no r with max(|pr|, |qr|) < |pq| (open lune)
  beta=B            lune-based beta-skeleton, B >= 1, OPEN region (beta=2 is rng, beta=1 the
                    open-disk Gabriel graph)
  beta-circle=B     circle-based beta-skeleton, B >= 1: no r with angle prq > arcsin(1/B)
  nng               nearest-neighbour graph, all ties kept
  emst              a Euclidean minimum spanning tree
  urquhart          Delaunay minus the longest edge of each triangle
  crust, nn-crust, conservative-crust
                    curve reconstruction graphs (Amenta-Bern-Eppstein; Dey-Kumar; Dey-Mehlhorn-Ramos)
  cr                the thesis's CR: RNG edges, delete pq iff max(d_p, d_q) < |pq| (--hull)
  crwn              the thesis's CRWN (noise filter) then CR (--hull, --radius); new points
  curve             lune's reconstruction of a clean sample: conservative crust, degree cap,
                    long-edge cut, end matching and corner pairs, isolated tips put back
  curve-noisy       lune's reconstruction of a noisy sample: denoise (MLS projection and
                    thinning), curve, circle fits along each component, one four-point
                    midpoint per edge; new points (about twice as many as kept samples)
                    (the names stay stable if the methods behind them change; see
                    docs/reconstruction.md)

EXAMPLES
  lune graph gabriel points.txt
  lune graph beta=1.5 --format edges points.txt
  lune graph cr --hull clip --format svg sample.txt > cr.svg
  lune graph rng --format none --stats big.txt";

/// A graph kind of the contract, parsed from its command-line name.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// A graph of `lune-graphs`: delaunay, gabriel, rng, beta=B, beta-circle=B, nng, emst,
    /// urquhart, crust, nn-crust, conservative-crust.
    Graph(GraphKind),
    /// `cr`.
    Cr,
    /// `crwn`.
    Crwn,
    /// `curve`.
    Curve,
    /// `curve-noisy`.
    CurveNoisy,
}

/// The kind names without a parameter, for messages.
pub const KIND_NAMES: &str = "delaunay, gabriel, rng, beta=B, beta-circle=B, nng, emst, urquhart, \
     crust, nn-crust, conservative-crust, cr, crwn, curve, curve-noisy";

/// Why a kind name was refused (a usage error).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct KindError(String);

impl fmt::Display for KindError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for KindError {}

fn parse_beta(name: &str, value: &str) -> Result<f64, KindError> {
    let b: f64 = value.parse().map_err(|_| {
        KindError(format!(
            "{name}={value}: `{value}` is not a number (need B >= 1)"
        ))
    })?;
    if !b.is_finite() || b < 1.0 {
        return Err(KindError(format!(
            "{name}={value}: B must be a finite number >= 1"
        )));
    }
    if b > MAX_BETA {
        return Err(KindError(format!(
            "{name}={value}: B above 2^64 is not supported (the exact beta predicates need B <= 2^64)"
        )));
    }
    Ok(b)
}

impl FromStr for Kind {
    type Err = KindError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if let Some(v) = s.strip_prefix("beta-circle=") {
            return Ok(Kind::Graph(GraphKind::BetaCircle(parse_beta(
                "beta-circle",
                v,
            )?)));
        }
        if let Some(v) = s.strip_prefix("beta=") {
            return Ok(Kind::Graph(GraphKind::BetaLune(parse_beta("beta", v)?)));
        }
        if let Ok(kind) = s.parse::<GraphKind>() {
            return Ok(Kind::Graph(kind));
        }
        Ok(match s {
            "cr" => Kind::Cr,
            "crwn" => Kind::Crwn,
            "curve" => Kind::Curve,
            "curve-noisy" => Kind::CurveNoisy,
            "beta" | "beta-circle" => {
                return Err(KindError(format!(
                    "`{s}` needs a parameter: {s}=B with B >= 1"
                )))
            }
            _ => {
                return Err(KindError(format!(
                    "unknown graph kind `{s}`; kinds: {KIND_NAMES}"
                )))
            }
        })
    }
}

impl fmt::Display for Kind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Kind::Graph(kind) => kind.fmt(f),
            Kind::Cr => f.write_str("cr"),
            Kind::Crwn => f.write_str("crwn"),
            Kind::Curve => f.write_str("curve"),
            Kind::CurveNoisy => f.write_str("curve-noisy"),
        }
    }
}

/// Output format of `lune graph`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum GraphFormat {
    /// `{"points": [[x,y],...], "edges": [[i,j],...]}`.
    Json,
    /// One `i j` line per edge.
    Edges,
    /// An SVG picture: the points and the graph's edges.
    Svg,
    /// Nothing on standard output (for timing with --stats).
    None,
}

/// How CR treats the Voronoi cells of hull sites (unbounded cells).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, ValueEnum)]
pub enum Hull {
    /// Only the finite Voronoi vertices count (a site with none keeps its edges).
    #[default]
    Finite,
    /// Hull sites get d = infinity: their edges are never deleted.
    Infinite,
    /// Every cell is clipped to the bounding box enlarged by 10% of max(width, height).
    Clip,
}

/// Arguments of `lune graph`.
#[derive(Debug, Clone, Args)]
pub struct GraphArgs {
    /// Graph kind: delaunay | gabriel | rng | beta=B | beta-circle=B | nng | emst | urquhart |
    /// crust | nn-crust | conservative-crust | cr | crwn | curve | curve-noisy.
    #[arg(value_name = "KIND", value_parser = parse_kind)]
    pub kind: Kind,
    /// Output format on standard output.
    #[arg(long, value_enum, default_value_t = GraphFormat::Json)]
    pub format: GraphFormat,
    /// Print one JSON line of phase timings on stderr: n, parse_s, triangulate_s, graph_s, ...
    #[arg(long)]
    pub stats: bool,
    /// For cr and crwn: how hull sites' unbounded Voronoi cells count.
    #[arg(long, value_enum, default_value_t = Hull::Finite)]
    pub hull: Hull,
    /// For crwn: the prune-circle radius, overriding rho/2 (a positive number, input units).
    #[arg(long, value_name = "R", value_parser = parse_radius)]
    pub radius: Option<f64>,
    /// Point file (`x y` per line), or `-` for standard input.
    #[arg(value_name = "FILE")]
    pub file: String,
}

fn parse_kind(s: &str) -> Result<Kind, KindError> {
    s.parse()
}

fn parse_radius(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(r) if r.is_finite() && r > 0.0 => Ok(r),
        _ => Err(format!("`{s}` is not a positive finite number")),
    }
}

/// A computed graph: its edges over input indices, or new points and edges over them.
#[derive(Debug, Clone, PartialEq)]
pub struct GraphResult {
    /// `Some` when the graph is over new points (crwn, curve-noisy): in input units.
    pub points: Option<Vec<Point>>,
    /// Edges `[i, j]`, `i < j`, sorted, no repeats.
    pub edges: Vec<[u32; 2]>,
}

/// Sorts and deduplicates `[i, j]` pairs with `i < j`.
pub fn normalize_edges(mut edges: Vec<[u32; 2]>) -> Vec<[u32; 2]> {
    for e in &mut edges {
        if e[0] > e[1] {
            e.swap(0, 1);
        }
    }
    edges.sort_unstable();
    edges.dedup();
    edges
}

/// The `lune-graphs` kind for a kind it computes, `None` for the reconstruction kinds.
pub fn graph_kind(kind: Kind) -> Option<GraphKind> {
    match kind {
        Kind::Graph(k) => Some(k),
        Kind::Cr | Kind::Crwn | Kind::Curve | Kind::CurveNoisy => None,
    }
}

fn hull_policy(h: Hull) -> HullPolicy {
    match h {
        Hull::Finite => HullPolicy::Finite,
        Hull::Infinite => HullPolicy::Infinite,
        Hull::Clip => HullPolicy::Clip,
    }
}

fn usize_pairs(edges: &[(usize, usize)]) -> Vec<[u32; 2]> {
    edges.iter().map(|&(i, j)| [i as u32, j as u32]).collect()
}

/// Computes graph `kind` of the triangulated input.
///
/// # Errors
/// [`CliError::Usage`] for a kind this build does not provide or a parameter the library
/// refuses; [`CliError::Points`] when the library cannot build the graph on these points.
pub fn compute(kind: Kind, tri: &Triangulated, args: &GraphArgs) -> Result<GraphResult, CliError> {
    let t = &tri.triangulation;
    let edges = match kind {
        Kind::Cr => usize_pairs(&cr(t, hull_policy(args.hull)).edges),
        // lune's own method (docs/reconstruction.md, "lune's own method"); `--hull` unused.
        Kind::Curve => usize_pairs(&lune_reconstruct::curve::curve(t)),
        Kind::CurveNoisy => {
            let (p, e) =
                lune_reconstruct::curve::curve_noisy_on(t).map_err(|e| CliError::Points {
                    message: format!("{kind}: {e}"),
                    line: None,
                })?;
            let points = p
                .iter()
                .map(|p| Point::new(tri.to_input(p.x), tri.to_input(p.y)))
                .collect();
            return Ok(GraphResult {
                points: Some(points),
                edges: normalize_edges(usize_pairs(&e)),
            });
        }
        Kind::Crwn => {
            let params = CrwnParams {
                hull: hull_policy(args.hull),
                radius: args.radius.map(|r| tri.to_internal(r)),
                ..CrwnParams::default()
            };
            let out = crwn_on(t, &params).map_err(|e| match e {
                CrwnError::BadRadius(_) => CliError::Usage(e.to_string()),
                e => CliError::Points {
                    message: format!("{kind}: {e}"),
                    line: None,
                },
            })?;
            let points = out
                .filtered
                .points
                .iter()
                .map(|p| Point::new(tri.to_input(p.x), tri.to_input(p.y)))
                .collect();
            return Ok(GraphResult {
                points: Some(points),
                edges: normalize_edges(usize_pairs(&out.cr.edges)),
            });
        }
        other => {
            let gk = graph_kind(other)
                .ok_or_else(|| CliError::Usage(format!("graph kind `{other}`")))?;
            let g = lune_graphs::build(gk, t).map_err(|e| match e {
                GraphError::UnknownKind(_) | GraphError::InvalidBeta(_) => {
                    CliError::Usage(e.to_string())
                }
                e => CliError::Points {
                    message: e.to_string(),
                    line: None,
                },
            })?;
            g.edges().iter().map(|&(i, j)| [i, j]).collect()
        }
    };
    Ok(GraphResult {
        points: None,
        edges: normalize_edges(edges),
    })
}

/// The SVG picture of a graph.
pub fn graph_svg(kind: Kind, points: &[Point], edges: &[[u32; 2]]) -> String {
    let mut fig = Figure::fit(points);
    fig.edges(
        points,
        edges.iter().map(|&[i, j]| (i as usize, j as usize)),
        &Style::EDGES,
    );
    fig.points(points, &Style::POINTS);
    fig.caption(&format!(
        "{kind}: {} points, {} edges",
        points.len(),
        edges.len()
    ));
    fig.finish()
}

/// Runs `lune graph`.
///
/// # Errors
/// Bad input or usage ([`CliError`], exit 2); a failed write (exit 1, or quiet on a closed pipe).
pub fn run(args: &GraphArgs) -> Result<(), CliError> {
    let loaded = load(&Source::from_arg(&args.file))?;
    let tri = triangulate_loaded(&loaded, Algorithm::DivideAndConquer, Some(MAX_DEGREE))?;
    report_duplicates(&tri.triangulation);
    let graph_start = Instant::now();
    let result = compute(args.kind, &tri, args)?;
    let graph_time: Duration = graph_start.elapsed();
    let points: &[Point] = result.points.as_deref().unwrap_or(&loaded.points);
    let out_start = Instant::now();
    match args.format {
        GraphFormat::Json => with_stdout(|w| write_graph_json(w, points, &result.edges))?,
        GraphFormat::Edges => with_stdout(|w| write_edges(w, &result.edges))?,
        GraphFormat::Svg => {
            let svg = graph_svg(args.kind, points, &result.edges);
            with_stdout(|w| w.write_all(svg.as_bytes()))?
        }
        GraphFormat::None => {}
    }
    if args.stats {
        let mut s = Stats::new();
        s.count("n", loaded.points.len())
            .seconds("parse_s", loaded.parse_time)
            .seconds("triangulate_s", tri.time)
            .seconds("graph_s", graph_time)
            .seconds("output_s", out_start.elapsed())
            .count("vertices", tri.triangulation.num_vertices())
            .count("duplicates", tri.triangulation.duplicate_count())
            .count("edges", result.edges.len())
            .text("kind", &args.kind.to_string());
        stderr_line(&s.to_json());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kind_names_parse() {
        assert_eq!("delaunay".parse(), Ok(Kind::Graph(GraphKind::Delaunay)));
        assert_eq!("nn-crust".parse(), Ok(Kind::Graph(GraphKind::NnCrust)));
        assert_eq!("curve-noisy".parse(), Ok(Kind::CurveNoisy));
        assert_eq!("beta=1".parse(), Ok(Kind::Graph(GraphKind::BetaLune(1.0))));
        assert_eq!(
            "beta=2.5".parse(),
            Ok(Kind::Graph(GraphKind::BetaLune(2.5)))
        );
        assert_eq!(
            "beta-circle=1.2".parse(),
            Ok(Kind::Graph(GraphKind::BetaCircle(1.2)))
        );
        for k in [
            "delaunay",
            "gabriel",
            "rng",
            "beta=1.5",
            "beta-circle=3",
            "nng",
            "emst",
            "cr",
            "crwn",
        ] {
            let parsed: Kind = k.parse().expect(k);
            assert_eq!(parsed.to_string(), k);
        }
    }

    #[test]
    fn bad_kinds_are_usage_errors() {
        for k in [
            "",
            "Delaunay",
            "beta",
            "beta=",
            "beta=0.99",
            "beta=-1",
            "beta=nan",
            "beta=inf",
            "beta=x",
            "beta-circle=0.5",
            "beta-circle",
            "voronoi",
            "rng ",
            "beta=1e999",
        ] {
            assert!(k.parse::<Kind>().is_err(), "{k:?} should be refused");
        }
        let e = "beta=0.5".parse::<Kind>().expect_err("below 1");
        assert!(e.to_string().contains(">= 1"), "{e}");
        let e = "foo".parse::<Kind>().expect_err("unknown");
        assert!(e.to_string().contains("unknown graph kind `foo`"), "{e}");
    }

    #[test]
    fn normalize_sorts_orients_and_dedups() {
        assert_eq!(
            normalize_edges(vec![[3, 1], [0, 2], [1, 3], [0, 1]]),
            vec![[0, 1], [0, 2], [1, 3]]
        );
    }
}
