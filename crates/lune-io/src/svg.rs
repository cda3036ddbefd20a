//! lune's one SVG writer: figures of points, edges, triangles, polygons (clipped Voronoi cells),
//! circles, in a viewBox fitted to the data with the y axis pointing up ([`Figure`]); and line
//! charts of rates ([`line_chart`]).
//!
//! Written by hand rather than with the `svg` crate: a figure is a few `<path>` elements (one per
//! layer, one subpath per edge or triangle), which keeps a drawing of 10^5 points to a few MB,
//! and the number format is ours (two decimals in a 1000-unit frame). The crate would add a node
//! tree per element and print full `f64` digits.
//!
//! # Coordinates
//! The data box `[min_x, max_x] x [min_y, max_y]` maps onto a frame whose long side is
//! [`FRAME`] user units, plus a margin; `y` is flipped so that up is up. The mapping is a
//! floating-point construction for drawing only (rounded to 0.01 unit, i.e. 1e-5 of the frame):
//! a picture never decides anything. Line widths and dot sizes are in frame units, scaled by the
//! point density ([`Figure::unit`]), so a drawing of 10 points and one of 10^5 both read well.
//!
//! # Example
//! ```
//! use lune_io::svg::{Figure, Style};
//! use lune_predicates::Point;
//! let pts = [Point::new(0., 0.), Point::new(1., 0.), Point::new(0., 1.)];
//! let mut fig = Figure::fit(&pts);
//! fig.triangles(&pts, &[[0, 1, 2]], &Style::TRIANGLES);
//! fig.edges(&pts, [(0, 1), (1, 2), (0, 2)], &Style::EDGES);
//! fig.points(&pts, &Style::POINTS);
//! let svg = fig.finish();
//! assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
//! ```

use std::fmt::Write as _;

use lune_predicates::Point;

/// The long side of the drawing frame, in SVG user units.
pub const FRAME: f64 = 1000.0;
/// The margin around the frame, in SVG user units.
pub const MARGIN: f64 = 20.0;

/// How a layer is drawn. Widths are multiples of the figure's [`Figure::unit`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Style {
    /// Stroke colour (any SVG colour), or `"none"`.
    pub stroke: &'static str,
    /// Fill colour, or `"none"`.
    pub fill: &'static str,
    /// Stroke width (for [`Figure::points`]: dot diameter) in units.
    pub width: f64,
    /// Opacity of the whole layer, in `[0, 1]`.
    pub opacity: f64,
    /// A class name for the layer's element (for CSS and tests).
    pub class: &'static str,
}

impl Style {
    /// Graph or triangulation edges: dark blue lines.
    pub const EDGES: Style = Style {
        stroke: "#1f4e99",
        fill: "none",
        width: 1.0,
        opacity: 1.0,
        class: "edges",
    };
    /// Triangles: a light fill under thin grey outlines.
    pub const TRIANGLES: Style = Style {
        stroke: "#9aa5b1",
        fill: "#e8eef6",
        width: 0.5,
        opacity: 1.0,
        class: "triangles",
    };
    /// Input points: black dots.
    pub const POINTS: Style = Style {
        stroke: "#111111",
        fill: "none",
        width: 3.0,
        opacity: 1.0,
        class: "points",
    };
    /// Voronoi cells: thin orange outlines.
    pub const CELLS: Style = Style {
        stroke: "#d9822b",
        fill: "none",
        width: 0.7,
        opacity: 0.9,
        class: "cells",
    };
    /// Deleted or highlighted edges: red, dashed by its class in the viewer, plain here.
    pub const HIGHLIGHT: Style = Style {
        stroke: "#c0392b",
        fill: "none",
        width: 1.2,
        opacity: 0.9,
        class: "highlight",
    };
    /// Circles: thin green outlines.
    pub const CIRCLES: Style = Style {
        stroke: "#2e8b57",
        fill: "none",
        width: 0.7,
        opacity: 0.8,
        class: "circles",
    };

    /// The same style under another class name.
    pub const fn with_class(self, class: &'static str) -> Style {
        Style { class, ..self }
    }
}

/// An SVG figure being drawn: a fitted frame and the layers drawn so far, bottom first.
#[derive(Debug, Clone)]
pub struct Figure {
    min_x: f64,
    max_y: f64,
    scale: f64,
    width: f64,
    height: f64,
    unit: f64,
    body: String,
}

impl Figure {
    /// A figure whose frame fits the bounding box of `points` (every point, duplicates included),
    /// with the line unit chosen from their number.
    pub fn fit(points: &[Point]) -> Figure {
        let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
        let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
        for p in points.iter().filter(|p| p.is_finite()) {
            lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
            hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
        }
        if lo.x > hi.x {
            lo = Point::new(0.0, 0.0);
            hi = lo;
        }
        Figure::fit_box(lo, hi, points.len())
    }

    /// A figure whose frame fits the box with corners `lo` and `hi`; `n` (the number of points
    /// drawn) sets the line unit. A box of zero width or height is centred.
    pub fn fit_box(lo: Point, hi: Point, n: usize) -> Figure {
        // Differences of huge coordinates may overflow: work with half-differences.
        let half_w = hi.x / 2.0 - lo.x / 2.0;
        let half_h = hi.y / 2.0 - lo.y / 2.0;
        let side = half_w.max(half_h);
        // `scale` maps half-differences to frame units.
        let scale = if side > 0.0 && side.is_finite() {
            FRAME / side
        } else {
            2.0
        };
        let (fw, fh) = ((half_w * scale).max(0.0), (half_h * scale).max(0.0));
        // A degenerate box (one point, a horizontal or vertical line) gets a square frame with
        // the data centred in it.
        let (width, height) = if side > 0.0 { (fw, fh) } else { (0.0, 0.0) };
        let unit = (FRAME / (n.max(1) as f64).sqrt() / 20.0).clamp(0.15, 1.5);
        let mut fig = Figure {
            min_x: lo.x,
            max_y: hi.y,
            scale,
            width,
            height,
            unit,
            body: String::new(),
        };
        if width == 0.0 || height == 0.0 {
            // Centre along the empty direction.
            let (cw, ch) = (width.max(FRAME / 10.0), height.max(FRAME / 10.0));
            fig.min_x = lo.x - (cw - width) / scale;
            fig.max_y = hi.y + (ch - height) / scale;
            fig.width = cw;
            fig.height = ch;
        }
        fig
    }

    /// The line unit in SVG user units (about 1/20 of the mean point spacing, clamped to
    /// `[0.15, 1.5]`).
    pub fn unit(&self) -> f64 {
        self.unit
    }

    /// The frame position of a data point (x right, y down), an inexact construction.
    pub fn map(&self, p: Point) -> (f64, f64) {
        (
            MARGIN + (p.x / 2.0 - self.min_x / 2.0) * self.scale,
            MARGIN + (self.max_y / 2.0 - p.y / 2.0) * self.scale,
        )
    }

    fn open_path(&mut self, style: &Style, dots: bool) {
        let w = style.width * self.unit;
        let _ = write!(
            self.body,
            "<path class=\"{}\" stroke=\"{}\" fill=\"{}\" stroke-width=\"{:.3}\" opacity=\"{}\" \
             stroke-linejoin=\"round\" stroke-linecap=\"round\"{} d=\"",
            style.class,
            style.stroke,
            style.fill,
            w,
            style.opacity,
            if dots { "" } else { " fill-rule=\"evenodd\"" }
        );
    }

    fn close_path(&mut self) {
        self.body.push_str("\"/>\n");
    }

    fn move_to(&mut self, p: Point) {
        let (x, y) = self.map(p);
        let _ = write!(self.body, "M{x:.2} {y:.2}");
    }

    fn line_to(&mut self, p: Point) {
        let (x, y) = self.map(p);
        let _ = write!(self.body, "L{x:.2} {y:.2}");
    }

    /// Draws each point as a dot of diameter `style.width` units.
    pub fn points(&mut self, points: &[Point], style: &Style) {
        self.open_path(style, true);
        for &p in points.iter().filter(|p| p.is_finite()) {
            self.move_to(p);
            self.body.push_str("h0");
        }
        self.close_path();
    }

    /// Draws the segments `points[i] points[j]` for each `(i, j)`; out-of-range indices are skipped.
    pub fn edges<I>(&mut self, points: &[Point], edges: I, style: &Style)
    where
        I: IntoIterator<Item = (u32, u32)>,
    {
        self.open_path(style, false);
        for (i, j) in edges {
            if let (Some(&a), Some(&b)) = (points.get(i as usize), points.get(j as usize)) {
                self.move_to(a);
                self.line_to(b);
            }
        }
        self.close_path();
    }

    /// Draws segments given by their end points.
    pub fn segments<I>(&mut self, segments: I, style: &Style)
    where
        I: IntoIterator<Item = (Point, Point)>,
    {
        self.open_path(style, false);
        for (a, b) in segments {
            self.move_to(a);
            self.line_to(b);
        }
        self.close_path();
    }

    /// Draws the triangles `[a, b, c]` (indices into `points`), filled and outlined.
    pub fn triangles(&mut self, points: &[Point], triangles: &[[u32; 3]], style: &Style) {
        self.open_path(style, false);
        for t in triangles {
            let v: Option<Vec<Point>> =
                t.iter().map(|&i| points.get(i as usize).copied()).collect();
            if let Some(v) = v {
                self.ring(&v);
            }
        }
        self.close_path();
    }

    /// Draws closed polygons (e.g. Voronoi cells already clipped to a box), one ring each.
    pub fn polygons<R: AsRef<[Point]>>(&mut self, rings: &[R], style: &Style) {
        self.open_path(style, false);
        for r in rings {
            self.ring(r.as_ref());
        }
        self.close_path();
    }

    fn ring(&mut self, ring: &[Point]) {
        if let Some((&first, rest)) = ring.split_first() {
            self.move_to(first);
            for &p in rest {
                self.line_to(p);
            }
            self.body.push('Z');
        }
    }

    /// Draws circles of the given centres and radii (in data units).
    pub fn circles<I>(&mut self, circles: I, style: &Style)
    where
        I: IntoIterator<Item = (Point, f64)>,
    {
        let _ = write!(
            self.body,
            "<g class=\"{}\" stroke=\"{}\" fill=\"{}\" stroke-width=\"{:.3}\" opacity=\"{}\">",
            style.class,
            style.stroke,
            style.fill,
            style.width * self.unit,
            style.opacity
        );
        for (c, r) in circles {
            let (x, y) = self.map(c);
            let _ = write!(
                self.body,
                "<circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"{:.2}\"/>",
                r / 2.0 * self.scale
            );
        }
        self.body.push_str("</g>\n");
    }

    /// Writes a caption in the top-left corner (XML-escaped).
    pub fn caption(&mut self, text: &str) {
        let _ = writeln!(
            self.body,
            "<text x=\"{:.2}\" y=\"{:.2}\" font-family=\"sans-serif\" font-size=\"14\" \
             fill=\"#333\">{}</text>",
            MARGIN / 2.0,
            MARGIN * 0.75,
            escape(text)
        );
    }

    /// The finished SVG document.
    pub fn finish(self) -> String {
        let (w, h) = (self.width + 2.0 * MARGIN, self.height + 2.0 * MARGIN);
        let mut out = String::with_capacity(self.body.len() + 256);
        let _ = write!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {w:.2} {h:.2}\" \
             width=\"{w:.0}\" height=\"{h:.0}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
        );
        out.push_str(&self.body);
        out.push_str("</svg>\n");
        out
    }
}

/// XML-escapes text content.
/// One line of a [`Chart`]: a name and its `(x, y)` points, `y` a rate in `[0, 1]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// The legend's name.
    pub name: String,
    /// The points, in drawing order.
    pub points: Vec<(f64, f64)>,
}

/// A line chart of rates: `x` on a linear axis with the given ticks, `y` in `[0, 1]` as a
/// percentage, one coloured line with markers per series and a legend.
#[derive(Debug, Clone, Copy)]
pub struct Chart<'a> {
    /// The title above the plot.
    pub title: &'a str,
    /// The x axis' label.
    pub x_label: &'a str,
    /// The y axis' label.
    pub y_label: &'a str,
    /// Where the x ticks go (and the axis' range).
    pub x_ticks: &'a [f64],
    /// The lines.
    pub series: &'a [Series],
}

/// Twelve distinguishable colours (Tableau 10 and two more); beyond twelve series the colours
/// repeat with the next marker shape and a dashed line.
const PALETTE: [&str; 12] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#7f7f7f",
    "#17becf", "#bcbd22", "#393b79", "#637939",
];

/// The SVG of a [`Chart`].
pub fn line_chart(c: &Chart<'_>) -> String {
    let n = c.series.len();
    let (w, ml, mr, mt, mb) = (720.0, 60.0, 190.0, 40.0, 50.0);
    let h = f64::max(420.0, mt + 18.0 * n as f64 + mb);
    let (xmin, xmax) = (
        c.x_ticks.first().copied().unwrap_or(0.0),
        c.x_ticks.last().copied().unwrap_or(1.0),
    );
    let span = if xmax > xmin { xmax - xmin } else { 1.0 };
    let x = |v: f64| ml + (v - xmin) / span * (w - ml - mr);
    let y = |r: f64| mt + (1.0 - r) * (h - mt - mb);
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" \
         font-family=\"sans-serif\" font-size=\"12\">\n\
         <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
         <text x=\"{ml}\" y=\"22\" font-size=\"14\">{}</text>\n",
        escape(c.title)
    );
    for k in 0..=4 {
        let r = f64::from(k) / 4.0;
        let _ = writeln!(
            s,
            "<line x1=\"{ml}\" x2=\"{}\" y1=\"{y0}\" y2=\"{y0}\" stroke=\"#ddd\"/>\
             <text x=\"{}\" y=\"{}\" text-anchor=\"end\">{:.0}%</text>",
            w - mr,
            ml - 6.0,
            y(r) + 4.0,
            r * 100.0,
            y0 = y(r)
        );
    }
    for &v in c.x_ticks {
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{v}</text>",
            x(v),
            h - mb + 18.0
        );
    }
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n\
         <text transform=\"translate(16 {}) rotate(-90)\" text-anchor=\"middle\">{}</text>",
        (ml + w - mr) / 2.0,
        h - 10.0,
        escape(c.x_label),
        (mt + h - mb) / 2.0,
        escape(c.y_label)
    );
    for (k, series) in c.series.iter().enumerate() {
        let colour = PALETTE[k % PALETTE.len()];
        let dash = if k >= PALETTE.len() {
            " stroke-dasharray=\"6 3\""
        } else {
            ""
        };
        let pts: Vec<String> = series
            .points
            .iter()
            .map(|&(a, b)| format!("{:.1},{:.1}", x(a), y(b)))
            .collect();
        let _ = writeln!(
            s,
            "<polyline fill=\"none\" stroke=\"{colour}\" stroke-width=\"2\"{dash} points=\"{}\"/>",
            pts.join(" ")
        );
        for &(a, b) in &series.points {
            s.push_str(&marker(k, x(a), y(b), colour));
        }
        let ly = mt + 18.0 * k as f64;
        let _ = writeln!(
            s,
            "<line x1=\"{}\" x2=\"{}\" y1=\"{ly}\" y2=\"{ly}\" stroke=\"{colour}\" stroke-width=\"2\"{dash}/>\
             {}<text x=\"{}\" y=\"{}\">{}</text>",
            w - mr + 10.0,
            w - mr + 34.0,
            marker(k, w - mr + 22.0, ly, colour),
            w - mr + 40.0,
            ly + 4.0,
            escape(&series.name)
        );
    }
    s.push_str("</svg>\n");
    s
}

/// The marker of series `k` at `(x, y)`: a circle, square, triangle or diamond, by `k`.
fn marker(k: usize, x: f64, y: f64, colour: &str) -> String {
    match k % 4 {
        0 => format!("<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"3.5\" fill=\"{colour}\"/>\n"),
        1 => format!(
            "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"7\" height=\"7\" fill=\"{colour}\"/>\n",
            x - 3.5,
            y - 3.5
        ),
        2 => format!(
            "<path d=\"M{x:.1} {:.1}L{:.1} {:.1}L{:.1} {:.1}Z\" fill=\"{colour}\"/>\n",
            y - 4.5,
            x + 4.0,
            y + 3.0,
            x - 4.0,
            y + 3.0
        ),
        _ => format!(
            "<path d=\"M{x:.1} {:.1}L{:.1} {y:.1}L{x:.1} {:.1}L{:.1} {y:.1}Z\" fill=\"{colour}\"/>\n",
            y - 4.5,
            x + 4.5,
            y + 4.5,
            x - 4.5
        ),
    }
}

fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '&' => out.push_str("&amp;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn viewbox(svg: &str) -> Vec<f64> {
        let start = svg.find("viewBox=\"").expect("viewBox") + 9;
        let end = start + svg[start..].find('"').expect("end");
        svg[start..end]
            .split(' ')
            .map(|t| t.parse().expect("number"))
            .collect()
    }

    #[test]
    fn frame_fits_the_data_with_y_up() {
        let pts = [Point::new(10.0, 20.0), Point::new(30.0, 30.0)];
        let fig = Figure::fit(&pts);
        // Long side 20 data units -> 1000 frame units.
        assert_eq!(fig.map(pts[0]), (MARGIN, MARGIN + 500.0));
        assert_eq!(fig.map(pts[1]), (MARGIN + 1000.0, MARGIN));
        assert_eq!(viewbox(&fig.finish()), vec![0.0, 0.0, 1040.0, 540.0]);
    }

    #[test]
    fn single_point_is_centred_in_a_square() {
        let fig = Figure::fit(&[Point::new(5.0, -7.0)]);
        let (x, y) = fig.map(Point::new(5.0, -7.0));
        let vb = viewbox(&fig.clone().finish());
        assert_eq!((x * 2.0, y * 2.0), (vb[2], vb[3]));
    }

    #[test]
    fn horizontal_line_gets_height() {
        let fig = Figure::fit(&[Point::new(0.0, 1.0), Point::new(4.0, 1.0)]);
        let vb = viewbox(&fig.clone().finish());
        assert!(vb[3] > 2.0 * MARGIN, "{vb:?}");
        let (_, y) = fig.map(Point::new(2.0, 1.0));
        assert!((y * 2.0 - vb[3]).abs() < 0.01, "centred: {y} in {vb:?}");
    }

    #[test]
    fn huge_coordinates_do_not_overflow() {
        let pts = [
            Point::new(-f64::MAX, -f64::MAX),
            Point::new(f64::MAX, f64::MAX),
        ];
        let fig = Figure::fit(&pts);
        let (x, y) = fig.map(pts[1]);
        assert!(x.is_finite() && y.is_finite());
        assert!(!fig.finish().contains("NaN"));
    }

    #[test]
    fn layers_have_one_subpath_per_item() {
        let pts = [
            Point::new(0., 0.),
            Point::new(1., 0.),
            Point::new(0., 1.),
            Point::new(1., 1.),
        ];
        let mut fig = Figure::fit(&pts);
        fig.triangles(&pts, &[[0, 1, 2], [1, 3, 2]], &Style::TRIANGLES);
        fig.edges(&pts, [(0, 1), (1, 2), (99, 0)], &Style::EDGES);
        fig.points(&pts, &Style::POINTS);
        fig.polygons(&[vec![pts[0], pts[1], pts[3]]], &Style::CELLS);
        fig.circles([(pts[0], 0.5)], &Style::CIRCLES);
        fig.caption("a < b & c");
        let svg = fig.finish();
        let layer = |class: &str| {
            let s = svg.find(&format!("class=\"{class}\"")).expect(class);
            svg[s..s + svg[s..].find("/>").expect("end")].to_string()
        };
        assert_eq!(layer("triangles").matches('Z').count(), 2);
        assert_eq!(
            layer("edges").matches('M').count(),
            2,
            "out-of-range edge skipped"
        );
        assert_eq!(layer("points").matches("h0").count(), 4);
        assert_eq!(layer("cells").matches('Z').count(), 1);
        assert!(svg.contains("r=\"500.00\""));
        assert!(svg.contains("a &lt; b &amp; c"));
    }

    #[test]
    fn a_chart_gives_each_series_its_colour_marker_and_legend() {
        let series: Vec<Series> = (0..13)
            .map(|k| Series {
                name: format!("m<{k}>"),
                points: vec![(0.1, 1.0), (0.2, 0.5)],
            })
            .collect();
        let svg = line_chart(&Chart {
            title: "a & b",
            x_label: "eps",
            y_label: "exact",
            x_ticks: &[0.1, 0.2],
            series: &series,
        });
        assert_eq!(svg.matches("<polyline").count(), 13);
        for c in PALETTE {
            assert!(svg.contains(&format!("stroke=\"{c}\"")), "{c}");
        }
        // The thirteenth series repeats the first colour, dashed.
        assert_eq!(svg.matches("stroke-dasharray").count(), 2);
        assert!(svg.contains("a &amp; b") && svg.contains("m&lt;12&gt;"));
        assert!(svg.contains("<rect x=") && svg.contains("<circle cx="));
    }
}
