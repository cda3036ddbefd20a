//! `lune compare FILE --graphs K1,K2,...`: every graph of the same points side by side.
//!
//! One triangulation of the input feeds every panel (each graph kind is computed exactly as
//! `lune graph KIND` computes it, through [`crate::graph::compute`]); the panels share one frame
//! (the bounding box of the input, and of the new points of `crwn`/`curve-noisy`), so the same
//! point is at the same place in every panel. Each panel has its label in a band above the plot
//! and a scale bar in input units below it; CR's deleted RNG edges are dashed red. Below the
//! panels, a table gives for each graph its edge count, total length, number of connected
//! components (isolated points count, duplicates do not) and how many of them are isolated
//! points, largest degree and build time; then the hierarchy certificate of
//! [`lune_graphs::hierarchy`]: which of NNG ⊆ EMST ⊆ RNG ⊆ Gabriel ⊆ Delaunay (and the
//! beta-skeleton, Urquhart and crust inclusions) hold on this input. An inclusion that only
//! ties break (NNG ⊆ EMST, where a point has two nearest neighbours) is a grey note, not a
//! failure; a failed theorem is red.
//!
//! Lengths are `f64` sums (a construction, for display); every edge decision is exact.

use std::fmt::Write as _;
use std::time::{Duration, Instant};

use clap::{Args, ValueEnum};
use lune_delaunay::Algorithm;
use lune_predicates::Point;
use serde_json::json;

use crate::error::CliError;
use crate::graph::{compute, parse_spec, Hull};
use crate::pipeline::{
    load, report_duplicates, triangulate_loaded, with_stdout, InputArgs, InputFormat, Triangulated,
};
use lune_io::formats::Columns;
use lune_io::points::Source;
use lune_io::svg::{Figure, Style};
use lune_methods::{Param, RadiusChoice, Spec};

/// The graphs `lune compare` draws when `--graphs` is not given.
pub const DEFAULT_GRAPHS: &str = "delaunay,gabriel,rng,beta=1.7,nng,emst,crust,nn-crust,cr";

/// Extra help for `lune compare --help`.
pub const AFTER_HELP: &str = "\
OUTPUT
  svg   one picture: a panel per graph on shared axes (label above, scale bar below, CR's
        deleted edges dashed), the table and the hierarchy below
  html  a self-contained page: the same picture, an HTML table, the certificate
  json  the same numbers for scripts: {\"n\", \"graphs\": [{\"kind\", \"edges\", \"total_length\",
        \"components\", \"isolated\", \"deleted\", \"max_degree\", \"time_s\"}], \"hierarchy\":
        [{\"sub\", \"sup\", \"holds\", \"theorem\", \"explained_by_ties\", \"missing\"}]}

EXAMPLES
  lune compare points.txt > compare.svg
  lune compare --graphs rng,gabriel,beta=1.2,beta=3 --format html points.txt > betas.html
  lune compare --graphs cr,crust,nn-crust,conservative-crust --format json sample.txt";

/// Output format of `lune compare`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CompareFormat {
    /// One SVG picture.
    Svg,
    /// A self-contained HTML page.
    Html,
    /// The numbers as JSON.
    Json,
}

/// Arguments of `lune compare`.
#[derive(Debug, Clone, Args)]
pub struct CompareArgs {
    /// Comma-separated graph kinds (any `lune graph` KIND), one panel each.
    #[arg(long, value_delimiter = ',', default_value = DEFAULT_GRAPHS, value_parser = parse_spec)]
    pub graphs: Vec<Spec>,
    /// Output format on standard output.
    #[arg(long, value_enum, default_value_t = CompareFormat::Svg)]
    pub format: CompareFormat,
    /// For cr and crwn: how hull sites' unbounded Voronoi cells count.
    #[arg(long, value_enum, default_value_t = Hull::Finite)]
    pub hull: Hull,
    /// For crwn: the prune-circle radius: R > 0 (input units), `select` (default) or `thesis`
    /// (rho/2), as `lune graph crwn --radius`.
    #[arg(long, value_name = "R|select|thesis", value_parser = crate::graph::parse_radius)]
    pub radius: Option<RadiusChoice>,
    /// Panels per row.
    #[arg(long, default_value_t = 3, value_parser = clap::value_parser!(u16).range(1..=12))]
    pub columns: u16,
    /// A title for the picture (default: the file name).
    #[arg(long)]
    pub title: Option<String>,
    /// How to read FILE: auto (by content), text (x y, CSV, TSV), ply, node, geojson.
    #[arg(long, value_enum, value_name = "FORMAT", default_value_t = InputFormat::Auto)]
    pub input_format: InputFormat,
    /// The columns of x and y in a text table of more than two: 1-based numbers (1,2) or
    /// header names (x,y). (`--columns` is the panels per row here.)
    #[arg(long, value_name = "X,Y", value_parser = parse_columns)]
    pub input_columns: Option<Columns>,
    /// Point file (any input format, see below), or `-` for standard input.
    #[arg(value_name = "FILE")]
    pub file: String,
}

fn parse_columns(s: &str) -> Result<Columns, String> {
    s.parse()
}

/// One graph of a comparison.
#[derive(Debug, Clone)]
pub struct Panel {
    /// The method and its parameters.
    pub kind: Spec,
    /// New points (crwn, curve-noisy), in input units; `None`: the input points.
    pub points: Option<Vec<Point>>,
    /// Edges `(i, j)`, `i < j`, sorted.
    pub edges: Vec<(u32, u32)>,
    /// Wall time of building this graph from the shared triangulation.
    pub time: Duration,
    /// Sum of the edge lengths (an `f64` construction).
    pub total_length: f64,
    /// Connected components over the distinct points (isolated points count).
    pub components: usize,
    /// Distinct points without an edge (each one of the [`Panel::components`]).
    pub isolated: usize,
    /// The edges the method deleted (CR's deleted RNG edges, `cr` and `crwn`), drawn dashed.
    pub deleted: Vec<(u32, u32)>,
    /// Largest degree.
    pub max_degree: usize,
}

/// One inclusion of the certificate, as reported.
#[derive(Debug, Clone, PartialEq)]
pub struct InclusionRow {
    /// The smaller graph.
    pub sub: String,
    /// The larger graph.
    pub sup: String,
    /// Number of edges of `sub` missing from `sup` (0: the inclusion holds).
    pub missing: usize,
    /// The inclusion is a theorem (a failure would be a bug), not only tie-dependent.
    pub theorem: bool,
    /// Every missing edge is explained by ties (see `lune_graphs::Inclusion`).
    pub explained_by_ties: bool,
}

/// How an inclusion of the certificate reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// The inclusion holds.
    Holds,
    /// It does not hold here, and only ties break it (NNG ⊆ EMST): expected, a note.
    Tie,
    /// A theorem failed, or a failure ties do not explain: a bug.
    Bug,
}

impl InclusionRow {
    /// The verdict: holds, expected tie, or bug.
    pub fn verdict(&self) -> Verdict {
        if self.missing == 0 {
            Verdict::Holds
        } else if !self.theorem && self.explained_by_ties {
            Verdict::Tie
        } else {
            Verdict::Bug
        }
    }
}

/// Every panel of a comparison and the shared facts.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// The input points (duplicates included).
    pub points: Vec<Point>,
    /// Distinct points.
    pub distinct: usize,
    /// Wall time of the shared triangulation.
    pub triangulate_time: Duration,
    /// The panels, in the order asked for.
    pub panels: Vec<Panel>,
    /// The hierarchy certificate.
    pub hierarchy: Vec<InclusionRow>,
}

/// Computes every graph of `kinds` on the triangulated input.
///
/// # Errors
/// The first graph that cannot be built ([`CliError`], as `lune graph` reports it).
pub fn compare(
    points: &[Point],
    tri: &Triangulated,
    kinds: &[Spec],
    hull: Hull,
    radius: Option<RadiusChoice>,
) -> Result<Comparison, CliError> {
    let t = &tri.triangulation;
    let mut panels = Vec::with_capacity(kinds.len());
    for &kind in kinds {
        // The options apply to the panels whose method takes them.
        let m = kind.method();
        let spec = crate::graph::with_options(
            kind,
            m.takes(Param::Hull).then_some(hull),
            radius.filter(|_| m.takes(Param::Radius)),
            tri,
        )?;
        let start = Instant::now();
        let result = compute(&spec, tri)?;
        let time = start.elapsed();
        let pts: &[Point] = result.points.as_deref().unwrap_or(points);
        let stats = result.graph.stats();
        panels.push(Panel {
            kind,
            total_length: result.graph.total_length(pts),
            components: stats.components,
            isolated: stats.isolated,
            deleted: result.deleted.iter().map(|d| d.edge).collect(),
            max_degree: stats.max_degree,
            edges: result.graph.edges().to_vec(),
            points: result.points,
            time,
        });
    }
    let certificate = lune_graphs::hierarchy(t).map_err(|e| CliError::Points {
        message: format!("hierarchy: {e}"),
        line: None,
    })?;
    let hierarchy = certificate
        .inclusions
        .iter()
        .map(|i| InclusionRow {
            sub: i.sub.clone(),
            sup: i.sup.clone(),
            missing: i.missing.len(),
            theorem: i.theorem,
            explained_by_ties: i.explained_by_ties,
        })
        .collect();
    Ok(Comparison {
        points: points.to_vec(),
        distinct: t.num_vertices(),
        triangulate_time: tri.time,
        panels,
        hierarchy,
    })
}

/// The bounding box of the input and of every panel's new points.
fn frame(c: &Comparison) -> (Point, Point) {
    let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
    let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    let extra = c.panels.iter().filter_map(|p| p.points.as_deref());
    for p in c.points.iter().chain(extra.flatten()) {
        lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    if lo.x > hi.x {
        (Point::new(0.0, 0.0), Point::new(0.0, 0.0))
    } else {
        (lo, hi)
    }
}

/// The figure of a panel: the shared frame (the input's box and every panel's new points).
fn panel_figure(c: &Comparison, n: usize) -> Figure {
    let (lo, hi) = frame(c);
    Figure::fit_box(lo, hi, n)
}

/// The caption of a panel: its kind, edges, and deleted edges when there are some.
fn panel_caption(panel: &Panel) -> String {
    let mut s = format!("{}: {} edges", panel.kind, panel.edges.len());
    if !panel.deleted.is_empty() {
        let _ = write!(s, ", {} deleted (dashed)", panel.deleted.len());
    }
    s
}

/// The SVG of one panel in the shared frame, with its caption (in the title band above the
/// plot) if `caption`, and a scale bar in input units. CR's deleted edges are dashed red.
pub fn panel_svg(c: &Comparison, panel: &Panel, caption: bool) -> String {
    let pts: &[Point] = panel.points.as_deref().unwrap_or(&c.points);
    let mut fig = panel_figure(c, pts.len());
    if panel.points.is_some() {
        // The input, faintly, under the new points.
        fig.points(
            &c.points,
            &Style {
                stroke: "#c4c4c4",
                ..Style::POINTS.with_class("input")
            },
        );
    }
    if !panel.deleted.is_empty() {
        fig.edges(pts, panel.deleted.iter().copied(), &Style::DELETED);
    }
    fig.edges(pts, panel.edges.iter().copied(), &Style::EDGES);
    fig.points(pts, &Style::POINTS);
    if caption {
        fig.caption(&panel_caption(panel));
    }
    fig.finish()
}

/// Re-opens a finished figure as a nested `<svg>` at `(x, y)` of size `w × h`.
fn nest(svg: &str, x: f64, y: f64, w: f64, h: f64) -> String {
    let open_end = svg.find('>').map_or(0, |i| i + 1);
    let head = &svg[..open_end];
    let view_box = head
        .split("viewBox=\"")
        .nth(1)
        .and_then(|s| s.split('"').next())
        .unwrap_or("0 0 1 1");
    format!(
        "<svg x=\"{x:.1}\" y=\"{y:.1}\" width=\"{w:.1}\" height=\"{h:.1}\" viewBox=\"{view_box}\">{}",
        &svg[open_end..]
    )
}

fn xml_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The table rows as text cells: header first.
fn table_rows(c: &Comparison) -> Vec<[String; 7]> {
    let mut rows = vec![[
        "graph".to_string(),
        "edges".into(),
        "total length".into(),
        "components".into(),
        "of them isolated".into(),
        "max degree".into(),
        "time (ms)".into(),
    ]];
    for p in &c.panels {
        rows.push([
            p.kind.to_string(),
            p.edges.len().to_string(),
            format!("{:.6}", p.total_length),
            p.components.to_string(),
            p.isolated.to_string(),
            p.max_degree.to_string(),
            format!("{:.3}", p.time.as_secs_f64() * 1e3),
        ]);
    }
    rows
}

fn inclusion_text(i: &InclusionRow) -> String {
    match i.verdict() {
        Verdict::Holds => format!("{} ⊆ {}: holds", i.sub, i.sup),
        Verdict::Tie => format!(
            "note: {} ⊆ {} does not hold here, by ties ({} edges between points with two \
             nearest neighbours; expected, not a theorem under ties)",
            i.sub, i.sup, i.missing
        ),
        Verdict::Bug => format!(
            "{} ⊆ {}: FAILS ({} edges missing: a bug, please report)",
            i.sub, i.sup, i.missing
        ),
    }
}

/// The fill colour and font style of an inclusion's line: dark, a grey italic note, or red.
fn verdict_look(v: Verdict) -> (&'static str, &'static str) {
    match v {
        Verdict::Holds => ("#222", "normal"),
        Verdict::Tie => ("#666", "italic"),
        Verdict::Bug => ("#c0392b", "normal"),
    }
}

/// The whole comparison as one SVG picture.
pub fn render_svg(c: &Comparison, columns: usize, title: &str) -> String {
    const CELL_W: f64 = 420.0;
    const PAD: f64 = 10.0;
    let columns = columns.clamp(1, c.panels.len().max(1));
    // Every panel has the shared frame's size (title band and scale bar included).
    let (fw, fh) = panel_figure(c, c.points.len()).size();
    let cell_h = CELL_W * (fh / fw).clamp(0.25, 4.0);
    let rows = c.panels.len().div_ceil(columns);
    let width = PAD + columns as f64 * (CELL_W + PAD);
    let top = 40.0;
    let panels_h = rows as f64 * (cell_h + PAD);
    let table = table_rows(c);
    let line_h = 18.0;
    let table_h = (table.len() + 2 + c.hierarchy.len()) as f64 * line_h + 40.0;
    let height = top + panels_h + table_h;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {width:.0} {height:.0}\" \
         width=\"{width:.0}\" height=\"{height:.0}\" font-family=\"sans-serif\">\n\
         <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
         <text x=\"{PAD}\" y=\"26\" font-size=\"18\" fill=\"#222\">{}</text>",
        xml_escape(title)
    );
    for (k, panel) in c.panels.iter().enumerate() {
        let (col, row) = (k % columns, k / columns);
        let x = PAD + col as f64 * (CELL_W + PAD);
        let y = top + row as f64 * (cell_h + PAD);
        let _ = writeln!(
            out,
            "<rect x=\"{x:.1}\" y=\"{y:.1}\" width=\"{CELL_W}\" height=\"{cell_h:.1}\" \
             fill=\"none\" stroke=\"#ddd\"/>"
        );
        out.push_str(&nest(&panel_svg(c, panel, true), x, y, CELL_W, cell_h));
    }
    let mut y = top + panels_h + 24.0;
    let col_x = [0.0, 190.0, 270.0, 400.0, 500.0, 640.0, 740.0];
    let _ = writeln!(
        out,
        "<g font-family=\"monospace\" font-size=\"13\" fill=\"#222\">"
    );
    for (r, row) in table.iter().enumerate() {
        for (cell, dx) in row.iter().zip(col_x) {
            let weight = if r == 0 { " font-weight=\"bold\"" } else { "" };
            let _ = write!(
                out,
                "<text x=\"{:.1}\" y=\"{y:.1}\"{weight}>{}</text>",
                PAD + dx,
                xml_escape(cell)
            );
        }
        out.push('\n');
        y += line_h;
    }
    y += line_h / 2.0;
    let _ = writeln!(
        out,
        "<text x=\"{PAD}\" y=\"{y:.1}\" font-weight=\"bold\">hierarchy certificate \
         ({} points, {} distinct; triangulation {:.3} ms)</text>",
        c.points.len(),
        c.distinct,
        c.triangulate_time.as_secs_f64() * 1e3
    );
    for i in &c.hierarchy {
        y += line_h;
        let verdict = i.verdict();
        let (colour, style) = verdict_look(verdict);
        let _ = writeln!(
            out,
            "<text class=\"{verdict:?}\" x=\"{PAD}\" y=\"{y:.1}\" fill=\"{colour}\" \
             font-style=\"{style}\">{}</text>",
            xml_escape(&inclusion_text(i))
        );
    }
    out.push_str("</g>\n</svg>\n");
    out
}

/// The whole comparison as a self-contained HTML page (no external resources).
pub fn render_html(c: &Comparison, columns: usize, title: &str) -> String {
    let mut out = String::new();
    let _ = write!(
        out,
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\
         <title>{t}</title><style>\
         body{{font-family:sans-serif;margin:1.5em;color:#222}}\
         table{{border-collapse:collapse;margin:1em 0}}\
         td,th{{border:1px solid #ccc;padding:.25em .6em;text-align:right}}\
         td:first-child,th:first-child{{text-align:left}}\
         .fail{{color:#c0392b}} .note{{color:#666;font-style:italic}} svg{{max-width:100%;height:auto}}\
         </style></head><body>\n<h1>{t}</h1>\n",
        t = xml_escape(title)
    );
    out.push_str(&render_svg(c, columns, title));
    out.push_str("<table>\n");
    for (r, row) in table_rows(c).iter().enumerate() {
        let tag = if r == 0 { "th" } else { "td" };
        out.push_str("<tr>");
        for cell in row {
            let _ = write!(out, "<{tag}>{}</{tag}>", xml_escape(cell));
        }
        out.push_str("</tr>\n");
    }
    out.push_str("</table>\n<h2>Hierarchy certificate</h2>\n<ul>\n");
    for i in &c.hierarchy {
        let class = match i.verdict() {
            Verdict::Holds => "",
            Verdict::Tie => " class=\"note\"",
            Verdict::Bug => " class=\"fail\"",
        };
        let _ = writeln!(out, "<li{class}>{}</li>", xml_escape(&inclusion_text(i)));
    }
    let _ = writeln!(
        out,
        "</ul>\n<p>{} points ({} distinct). Every edge decision is an exact predicate; lengths \
         are floating-point sums. Made by <code>lune compare</code>.</p>\n</body></html>",
        c.points.len(),
        c.distinct
    );
    out
}

/// The comparison's numbers as JSON.
pub fn render_json(c: &Comparison) -> serde_json::Value {
    json!({
        "n": c.points.len(),
        "distinct": c.distinct,
        "triangulate_s": c.triangulate_time.as_secs_f64(),
        "graphs": c.panels.iter().map(|p| json!({
            "kind": p.kind.to_string(),
            "edges": p.edges.len(),
            "total_length": p.total_length,
            "components": p.components,
            "isolated": p.isolated,
            "deleted": p.deleted.len(),
            "max_degree": p.max_degree,
            "time_s": p.time.as_secs_f64(),
            "points": p.points.as_ref().map(Vec::len),
        })).collect::<Vec<_>>(),
        "hierarchy": c.hierarchy.iter().map(|i| json!({
            "sub": i.sub, "sup": i.sup, "holds": i.missing == 0,
            "theorem": i.theorem, "missing": i.missing,
            "explained_by_ties": i.explained_by_ties,
        })).collect::<Vec<_>>(),
    })
}

/// Runs `lune compare`.
///
/// # Errors
/// Bad input or usage ([`CliError`], exit 2); a failed write.
pub fn run(args: &CompareArgs) -> Result<(), CliError> {
    let input = InputArgs {
        input_format: args.input_format,
        columns: args.input_columns.clone(),
    };
    let loaded = load(&Source::from_arg(&args.file), &input).map_err(|e| match e {
        // Here the option is --input-columns (--columns lays out the panels).
        CliError::Format(e) if e.to_string().contains("--columns") => CliError::Usage(format!(
            "bad input: {}",
            e.to_string().replace("--columns", "--input-columns")
        )),
        e => e,
    })?;
    let tri = triangulate_loaded(&loaded, Algorithm::DivideAndConquer)?;
    report_duplicates(&tri.triangulation);
    let c = compare(&loaded.points, &tri, &args.graphs, args.hull, args.radius)?;
    let title = args.title.clone().unwrap_or_else(|| {
        format!(
            "lune compare {} ({} points)",
            args.file,
            loaded.points.len()
        )
    });
    let text = match args.format {
        CompareFormat::Svg => render_svg(&c, args.columns as usize, &title),
        CompareFormat::Html => render_html(&c, args.columns as usize, &title),
        CompareFormat::Json => format!("{}\n", render_json(&c)),
    };
    with_stdout(|w| w.write_all(text.as_bytes()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pipeline::Loaded;

    fn square_with_centre() -> Loaded {
        let points = vec![
            Point::new(0.0, 0.0),
            Point::new(2.0, 0.0),
            Point::new(2.0, 2.0),
            Point::new(0.0, 2.0),
            Point::new(1.0, 1.0),
            Point::new(1.0, 1.0),
        ];
        Loaded {
            points,
            bytes: Vec::new(),
            parse_time: Duration::ZERO,
            format: None,
            truth_edges: None,
        }
    }

    fn comparison(kinds: &str) -> Comparison {
        let loaded = square_with_centre();
        let tri = triangulate_loaded(&loaded, Algorithm::DivideAndConquer).expect("triangulates");
        let kinds: Vec<Spec> = kinds.split(',').map(|k| k.parse().expect("kind")).collect();
        compare(&loaded.points, &tri, &kinds, Hull::Finite, None).expect("compares")
    }

    /// The square with its centre: the Delaunay graph is the 4 sides and the 4 spokes; the
    /// Gabriel graph and the RNG keep only the spokes (each side's closed diametral disk and
    /// open lune hold the centre); the duplicate centre is in no edge and no component.
    #[test]
    fn square_with_centre_numbers() {
        let c = comparison("delaunay,gabriel,rng,nng");
        let by = |k: &str| {
            c.panels
                .iter()
                .find(|p| p.kind.to_string() == k)
                .expect("panel")
        };
        assert_eq!(by("delaunay").edges.len(), 8);
        assert_eq!(by("gabriel").edges.len(), 4);
        assert_eq!(by("rng").edges.len(), 4);
        assert_eq!(by("rng").max_degree, 4);
        assert_eq!(by("rng").components, 1);
        assert!((by("rng").total_length - 4.0 * 2f64.sqrt()).abs() < 1e-12);
        assert_eq!(c.distinct, 5);
        assert!(c.hierarchy.iter().all(|i| i.missing == 0 || !i.theorem));
    }

    fn comparison_of(points: Vec<Point>, kinds: &str) -> Comparison {
        let loaded = Loaded {
            points,
            bytes: Vec::new(),
            parse_time: Duration::ZERO,
            format: None,
            truth_edges: None,
        };
        let tri = triangulate_loaded(&loaded, Algorithm::DivideAndConquer).expect("triangulates");
        let kinds: Vec<Spec> = kinds.split(',').map(|k| k.parse().expect("kind")).collect();
        compare(&loaded.points, &tri, &kinds, Hull::Finite, None).expect("compares")
    }

    /// Issue 17 item 6: NNG ⊆ EMST broken by ties (a square: every point has two nearest
    /// neighbours, NNG = 4 sides, an EMST has 3) is an expected note, not a red failure.
    #[test]
    fn an_inclusion_broken_by_ties_is_a_note_not_an_alarm() {
        let square = vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(0.0, 1.0),
        ];
        let c = comparison_of(square, "nng,emst");
        let tie = c
            .hierarchy
            .iter()
            .find(|i| i.sub == "nng" && i.sup == "emst")
            .expect("nng ⊆ emst is checked");
        assert_eq!((tie.missing, tie.verdict()), (1, Verdict::Tie));
        let svg = render_svg(&c, 2, "square");
        let cert = &svg[svg.find("hierarchy certificate").expect("certificate")..];
        assert!(
            !cert.contains("#c0392b"),
            "no red in the certificate: {cert}"
        );
        let at = cert.find("class=\"Tie\"").expect("the tie's line");
        let line = &cert[at..at + cert[at..].find("</text>").expect("end")];
        assert!(
            line.contains("fill=\"#666\"") && line.contains("italic"),
            "{line}"
        );
        assert!(
            line.contains("note: nng ⊆ emst does not hold here, by ties"),
            "{line}"
        );
        assert!(!line.contains("fails"));
        let html = render_html(&c, 2, "square");
        assert!(html.contains("<li class=\"note\">note: nng ⊆ emst"));
    }

    /// Issue 17 item 6: every panel's label is in the band above its plot (no edge crosses
    /// it), CR's deleted edges are dashed, every panel has a scale bar.
    #[test]
    fn panels_have_labels_above_the_plot_dashed_deleted_edges_and_a_scale_bar() {
        // A thin ellipse: CR deletes RNG edges across it.
        let pts: Vec<Point> = (0..30)
            .map(|k| {
                let t = f64::from(k) / 30.0 * std::f64::consts::TAU;
                Point::new(4.0 * t.cos(), 0.6 * t.sin())
            })
            .chain([Point::new(0.0, 0.05), Point::new(0.9, -0.05)])
            .collect();
        let c = comparison_of(pts, "rng,cr");
        let cr = &c.panels[1];
        assert!(!cr.deleted.is_empty(), "CR deletes something here");
        assert_eq!(cr.deleted.len() + cr.edges.len(), c.panels[0].edges.len());
        let svg = panel_svg(&c, cr, true);
        let at = svg
            .find("<path class=\"deleted\"")
            .expect("a deleted layer");
        let layer = &svg[at..at + svg[at..].find("/>").expect("end")];
        assert!(layer.contains("stroke-dasharray"));
        assert_eq!(layer.matches('M').count(), cr.deleted.len());
        // The label's baseline and descenders are above the highest point drawn.
        let t = svg.find("<text class=\"title\"").expect("label");
        let num = |s: &str, key: &str| -> f64 {
            let k = s.find(key).expect(key) + key.len();
            s[k..k + s[k..].find('"').expect("end")]
                .parse()
                .expect("number")
        };
        let (baseline, size) = (num(&svg[t..], "y=\""), num(&svg[t..], "font-size=\""));
        let top = svg
            .split(['M', 'L'])
            .skip(1)
            .filter_map(|c| {
                c.split(['"', 'h', 'Z'])
                    .next()?
                    .split(' ')
                    .nth(1)?
                    .parse::<f64>()
                    .ok()
            })
            .fold(f64::INFINITY, f64::min);
        assert!(
            baseline + 0.25 * size < top - 5.0,
            "label at {baseline}, plot from {top}"
        );
        assert!(panel_caption(cr).contains("deleted (dashed)"));
        assert!(svg.contains("<g class=\"scale-bar\""));
        // In the comparison, each panel carries its label and bar, nested.
        let all = render_svg(&c, 2, "t");
        assert_eq!(all.matches("<text class=\"title\"").count(), 2);
        assert_eq!(all.matches("<g class=\"scale-bar\"").count(), 2);
    }

    #[test]
    fn outputs_have_every_panel_and_the_certificate() {
        let c = comparison("delaunay,rng,crwn,cr");
        let svg = render_svg(&c, 2, "a <title>");
        assert_eq!(svg.matches("<svg").count(), 1 + 4, "outer + one per panel");
        assert!(svg.contains("a &lt;title&gt;"));
        assert!(svg.contains("rng ⊆ gabriel: holds"));
        let html = render_html(&c, 3, "t");
        assert!(html.starts_with("<!DOCTYPE html>") && html.contains("<table>"));
        assert!(
            !html.contains("http://")
                || html.matches("http://").count()
                    == html.matches("xmlns=\"http://www.w3.org/2000/svg\"").count(),
            "self-contained: the only URLs are SVG namespaces"
        );
        let json = render_json(&c);
        assert_eq!(json["graphs"].as_array().map(Vec::len), Some(4));
        assert_eq!(json["graphs"][1]["kind"], "rng");
        assert_eq!(json["graphs"][1]["edges"], 4);
        assert!(json["hierarchy"].as_array().is_some_and(|h| !h.is_empty()));
    }
}
