//! `lune compare FILE --graphs K1,K2,...`: every graph of the same points side by side.
//!
//! One triangulation of the input feeds every panel (each graph kind is computed exactly as
//! `lune graph KIND` computes it, through [`crate::graph::compute`]); the panels share one frame
//! (the bounding box of the input, and of the new points of `crwn`/`curve-noisy`), so the same
//! point is at the same place in every panel. Below the panels, a table gives for each graph its
//! edge count, total length, number of connected components (isolated points count, duplicates
//! do not), largest degree and build time; then the hierarchy certificate of
//! [`lune_graphs::hierarchy`]: which of NNG ⊆ EMST ⊆ RNG ⊆ Gabriel ⊆ Delaunay (and the
//! beta-skeleton, Urquhart and crust inclusions) hold on this input.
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
use lune_methods::{Param, Spec};

/// The graphs `lune compare` draws when `--graphs` is not given.
pub const DEFAULT_GRAPHS: &str = "delaunay,gabriel,rng,beta=1.7,nng,emst,crust,nn-crust,cr";

/// Extra help for `lune compare --help`.
pub const AFTER_HELP: &str = "\
OUTPUT
  svg   one picture: a panel per graph on shared axes, the table and the hierarchy below
  html  a self-contained page: the same picture, an HTML table, the certificate
  json  the same numbers for scripts: {\"n\", \"graphs\": [{\"kind\", \"edges\", \"total_length\",
        \"components\", \"max_degree\", \"time_s\"}], \"hierarchy\": [{\"sub\", \"sup\", \"holds\",
        \"theorem\", \"missing\"}]}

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
    /// For crwn: the prune-circle radius, overriding rho/2.
    #[arg(long, value_name = "R")]
    pub radius: Option<f64>,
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
    radius: Option<f64>,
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

/// The SVG of one panel in the shared frame, with its caption if `caption`.
pub fn panel_svg(c: &Comparison, panel: &Panel, caption: bool) -> String {
    let (lo, hi) = frame(c);
    let pts: &[Point] = panel.points.as_deref().unwrap_or(&c.points);
    let mut fig = Figure::fit_box(lo, hi, pts.len());
    if panel.points.is_some() {
        // The input, faintly, under the new points.
        fig.points(
            &c.points,
            &Style {
                stroke: "#b8b8b8",
                ..Style::POINTS.with_class("input")
            },
        );
    }
    fig.edges(pts, panel.edges.iter().copied(), &Style::EDGES);
    fig.points(pts, &Style::POINTS);
    if caption {
        fig.caption(&format!("{}: {} edges", panel.kind, panel.edges.len()));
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
fn table_rows(c: &Comparison) -> Vec<[String; 6]> {
    let mut rows = vec![[
        "graph".to_string(),
        "edges".into(),
        "total length".into(),
        "components".into(),
        "max degree".into(),
        "time (ms)".into(),
    ]];
    for p in &c.panels {
        rows.push([
            p.kind.to_string(),
            p.edges.len().to_string(),
            format!("{:.6}", p.total_length),
            p.components.to_string(),
            p.max_degree.to_string(),
            format!("{:.3}", p.time.as_secs_f64() * 1e3),
        ]);
    }
    rows
}

fn inclusion_text(i: &InclusionRow) -> String {
    let verdict = if i.missing == 0 {
        "holds".to_string()
    } else if i.theorem {
        format!("FAILS ({} edges missing: a bug, please report)", i.missing)
    } else {
        format!("fails by ties ({} edges)", i.missing)
    };
    format!("{} ⊆ {}: {}", i.sub, i.sup, verdict)
}

/// The whole comparison as one SVG picture.
pub fn render_svg(c: &Comparison, columns: usize, title: &str) -> String {
    const CELL_W: f64 = 420.0;
    const PAD: f64 = 10.0;
    let columns = columns.clamp(1, c.panels.len().max(1));
    let (lo, hi) = frame(c);
    let aspect = {
        let (w, h) = (hi.x - lo.x, hi.y - lo.y);
        if w > 0.0 && h > 0.0 && (h / w).is_finite() {
            (h / w).clamp(0.25, 4.0)
        } else {
            1.0
        }
    };
    let cell_h = CELL_W * aspect;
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
        out.push_str(&nest(&panel_svg(c, panel, false), x, y, CELL_W, cell_h));
        let _ = writeln!(
            out,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"14\" fill=\"#222\">{}: {} edges</text>",
            x + 6.0,
            y + 18.0,
            xml_escape(&panel.kind.to_string()),
            panel.edges.len()
        );
    }
    let mut y = top + panels_h + 24.0;
    let col_x = [0.0, 190.0, 270.0, 400.0, 500.0, 600.0];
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
        let colour = if i.missing == 0 { "#222" } else { "#c0392b" };
        let _ = writeln!(
            out,
            "<text x=\"{PAD}\" y=\"{y:.1}\" fill=\"{colour}\">{}</text>",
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
         .fail{{color:#c0392b}} svg{{max-width:100%;height:auto}}\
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
        let class = if i.missing == 0 {
            ""
        } else {
            " class=\"fail\""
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
            "max_degree": p.max_degree,
            "time_s": p.time.as_secs_f64(),
            "points": p.points.as_ref().map(Vec::len),
        })).collect::<Vec<_>>(),
        "hierarchy": c.hierarchy.iter().map(|i| json!({
            "sub": i.sub, "sup": i.sup, "holds": i.missing == 0,
            "theorem": i.theorem, "missing": i.missing,
        })).collect::<Vec<_>>(),
    })
}

/// Runs `lune compare`.
///
/// # Errors
/// Bad input or usage ([`CliError`], exit 2); a failed write.
pub fn run(args: &CompareArgs) -> Result<(), CliError> {
    if let Some(r) = args.radius {
        if !(r.is_finite() && r > 0.0) {
            return Err(CliError::Usage(format!(
                "--radius {r}: need a positive finite number"
            )));
        }
    }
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
