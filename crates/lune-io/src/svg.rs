//! lune's one SVG writer: figures of points, edges, triangles, polygons (clipped Voronoi cells),
//! circles, in a viewBox fitted to the data with the y axis pointing up ([`Figure`]); and line
//! charts of rates, one plot or small multiples ([`line_chart`], [`small_multiples`]).
//!
//! Written by hand rather than with the `svg` crate: a figure is a few `<path>` elements (one per
//! layer, one subpath per edge or triangle), which keeps a drawing of 10^5 points to a few MB,
//! and the number format is ours (two decimals in a 1000-unit frame). The crate would add a node
//! tree per element and print full `f64` digits.
//!
//! # Layout of a figure
//! From top to bottom: a title band ([`TITLE_BAND`] units, the caption, never crossed by a
//! drawing), the plot area (the data box fitted to a frame whose long side is [`FRAME`] user
//! units, plus [`MARGIN`] on every side), and a band with the scale bar ([`SCALE_BAND`]): a bar
//! of a round length in data units (1, 2 or 5 times a power of ten, about a fifth of the plot's
//! width) with its length written beside it. A plot narrower than [`MIN_WIDTH`] is centred in
//! a frame that wide, so the caption fits.
//!
//! # Coordinates
//! `y` is flipped so that up is up. The mapping is a floating-point construction for drawing
//! only (rounded to 0.01 unit, i.e. 1e-5 of the frame): a picture never decides anything.
//! Sizes are in frame units, so they are fixed fractions of the picture whatever the data: a
//! point is a dot of 0.9% of the frame's long side, an edge 0.22%, the caption 3.4%. Only
//! for dense drawings (more than about 4000 points) the dots and lines shrink, down to half,
//! so that neighbouring dots stay apart ([`Figure::unit`]).
//!
//! # Example
//! ```
//! use lune_io::svg::{Figure, Style};
//! use lune_predicates::Point;
//! let pts = [Point::new(0., 0.), Point::new(1., 0.), Point::new(0., 1.)];
//! let mut fig = Figure::fit(&pts);
//! fig.triangles(&pts, &[[0, 1, 2]], &Style::TRIANGLES);
//! fig.edges(&pts, [(0, 1), (1, 2)], &Style::EDGES);
//! fig.edges(&pts, [(0, 2)], &Style::DELETED);
//! fig.points(&pts, &Style::POINTS);
//! fig.caption("a triangle: 2 edges, 1 deleted (dashed)");
//! let svg = fig.finish();
//! assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
//! assert!(svg.contains("class=\"scale-bar\"") && svg.contains("stroke-dasharray"));
//! ```

use std::fmt::Write as _;

use lune_predicates::Point;

/// The long side of the plot frame, in SVG user units.
pub const FRAME: f64 = 1000.0;
/// The margin around the plot frame, in SVG user units.
pub const MARGIN: f64 = 20.0;
/// The band above the plot area that holds the caption, in SVG user units.
pub const TITLE_BAND: f64 = 64.0;
/// The band below the plot area that holds the scale bar, in SVG user units.
pub const SCALE_BAND: f64 = 50.0;
/// The smallest width of the plot frame (a tall, narrow data box is centred in it).
pub const MIN_WIDTH: f64 = 600.0;
/// The caption's font size, in SVG user units.
pub const FONT: f64 = 34.0;

/// How a layer is drawn. Widths and dash lengths are multiples of the figure's
/// [`Figure::unit`].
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
    /// Dash length in units (the gap is 0.7 of it); 0 for a solid line.
    pub dash: f64,
    /// A class name for the layer's element (for CSS and tests).
    pub class: &'static str,
}

impl Style {
    /// Graph or triangulation edges: dark blue lines.
    pub const EDGES: Style = Style {
        stroke: "#1f4e99",
        fill: "none",
        width: 2.2,
        opacity: 1.0,
        dash: 0.0,
        class: "edges",
    };
    /// Triangles: a light fill under thin grey outlines.
    pub const TRIANGLES: Style = Style {
        stroke: "#9aa5b1",
        fill: "#e8eef6",
        width: 1.0,
        opacity: 1.0,
        dash: 0.0,
        class: "triangles",
    };
    /// Input points: black dots.
    pub const POINTS: Style = Style {
        stroke: "#111111",
        fill: "none",
        width: 9.0,
        opacity: 1.0,
        dash: 0.0,
        class: "points",
    };
    /// Voronoi cells: thin orange outlines.
    pub const CELLS: Style = Style {
        stroke: "#d9822b",
        fill: "none",
        width: 1.2,
        opacity: 0.9,
        dash: 0.0,
        class: "cells",
    };
    /// Highlighted edges: red lines.
    pub const HIGHLIGHT: Style = Style {
        stroke: "#c0392b",
        fill: "none",
        width: 2.0,
        opacity: 0.9,
        dash: 0.0,
        class: "highlight",
    };
    /// Edges a method deleted (CR's deleted RNG edges): dashed red lines, as on `lune serve`'s page.
    pub const DELETED: Style = Style {
        stroke: "#c0392b",
        fill: "none",
        width: 2.6,
        opacity: 1.0,
        dash: 9.0,
        class: "deleted",
    };
    /// Circles: thin green outlines.
    pub const CIRCLES: Style = Style {
        stroke: "#2e8b57",
        fill: "none",
        width: 1.2,
        opacity: 0.8,
        dash: 0.0,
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
    /// The data box's left and top sides (the frame's origin, before padding).
    lo_x: f64,
    hi_y: f64,
    /// Frame units per half data unit, as `scale · 2^exp` (`map` works with half-differences:
    /// no overflow; the power of two keeps the factor finite for subnormal and huge data).
    scale: f64,
    exp: i32,
    /// Padding (frame units) that centres a narrow or flat data box in the frame.
    pad_x: f64,
    pad_y: f64,
    width: f64,
    height: f64,
    unit: f64,
    title: Option<String>,
    body: String,
}

impl Figure {
    /// A figure whose frame fits the bounding box of `points` (every finite point, duplicates
    /// included), with the line unit chosen from their number.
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
    /// drawn) sets the line unit. A box narrower than [`MIN_WIDTH`] or flatter than a tenth of
    /// the frame is centred in a frame of that size.
    pub fn fit_box(lo: Point, hi: Point, n: usize) -> Figure {
        // Differences of huge coordinates may overflow, halves of subnormal ones underflow:
        // `half_diff` takes whichever form is exact, times `2^exp`.
        let (half_w, half_h) = (half_diff(hi.x, lo.x, 0), half_diff(hi.y, lo.y, 0));
        let side = half_w.max(half_h);
        // `scale` maps half-differences to frame units; a point or a box of no finite size
        // gets an arbitrary scale (2: one data unit is one frame unit).
        let tiny = side < 2f64.powi(-1000);
        let full = if tiny {
            (hi.x - lo.x).max(hi.y - lo.y)
        } else {
            side
        };
        let ok = full > 0.0 && full.is_finite();
        // `side · 2^exp` in [1, 2): `FRAME / side` itself overflows for a subnormal box.
        let exp = match (ok, tiny) {
            (false, _) => 0,
            (true, false) => -(side.log2().floor() as i32),
            // The full difference of tiny coordinates is exact; its half is `full · 2^-1`.
            (true, true) => -(full.log2().floor() as i32) + 1,
        };
        let scale = if ok {
            FRAME / half_diff(hi.x, lo.x, exp).max(half_diff(hi.y, lo.y, exp))
        } else {
            2.0
        };
        let (fw, fh) = if ok {
            (
                (half_diff(hi.x, lo.x, exp) * scale).max(0.0),
                (half_diff(hi.y, lo.y, exp) * scale).max(0.0),
            )
        } else {
            (0.0, 0.0)
        };
        let (width, height) = (fw.max(MIN_WIDTH), fh.max(FRAME / 10.0));
        Figure {
            lo_x: lo.x,
            hi_y: hi.y,
            scale,
            exp,
            pad_x: (width - fw) / 2.0,
            pad_y: (height - fh) / 2.0,
            width,
            height,
            unit: (FRAME / (n.max(1) as f64).sqrt() / 16.0).clamp(0.5, 1.0),
            title: None,
            body: String::new(),
        }
    }

    /// The size unit in SVG user units: 1, or less (down to 0.5) when more than about 4000
    /// points share the frame.
    pub fn unit(&self) -> f64 {
        self.unit
    }

    /// The frame position of a data point (x right, y down), an inexact construction.
    pub fn map(&self, p: Point) -> (f64, f64) {
        (
            MARGIN + self.pad_x + half_diff(p.x, self.lo_x, self.exp) * self.scale,
            TITLE_BAND + MARGIN + self.pad_y + half_diff(self.hi_y, p.y, self.exp) * self.scale,
        )
    }

    /// A half data length in frame units.
    fn to_frame(&self, half: f64) -> f64 {
        times_pow2(half, self.exp) * self.scale
    }

    /// A length in frame units as a data length.
    fn to_data(&self, frame: f64) -> f64 {
        2.0 * times_pow2(frame / self.scale, -self.exp)
    }

    /// The top and bottom of the plot area (margins included), in SVG user units: the caption
    /// lies above the top, the scale bar below the bottom.
    pub fn plot_area(&self) -> (f64, f64) {
        (TITLE_BAND, TITLE_BAND + self.height + 2.0 * MARGIN)
    }

    /// The size of the finished SVG document, in user units.
    pub fn size(&self) -> (f64, f64) {
        (
            self.width + 2.0 * MARGIN,
            TITLE_BAND + self.height + 2.0 * MARGIN + SCALE_BAND,
        )
    }

    fn open_path(&mut self, style: &Style, dots: bool) {
        let w = style.width * self.unit;
        let dash = if style.dash > 0.0 {
            let d = style.dash * self.unit;
            format!(" stroke-dasharray=\"{:.2} {:.2}\"", d, 0.7 * d)
        } else {
            String::new()
        };
        let _ = write!(
            self.body,
            "<path class=\"{}\" stroke=\"{}\" fill=\"{}\" stroke-width=\"{:.3}\" opacity=\"{}\" \
             stroke-linejoin=\"round\" stroke-linecap=\"round\"{}{} d=\"",
            style.class,
            style.stroke,
            style.fill,
            w,
            style.opacity,
            dash,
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
                self.to_frame(r / 2.0)
            );
        }
        self.body.push_str("</g>\n");
    }

    /// Sets the caption, written in the title band above the plot (XML-escaped; a second call
    /// replaces the first).
    pub fn caption(&mut self, text: &str) {
        self.title = Some(text.to_string());
    }

    /// The scale bar's length in data units: 1, 2 or 5 times a power of ten, the largest such
    /// length not above a fifth of the plot's width (`None` if the frame has no finite scale,
    /// or the length is too small for a power of ten: a subnormal box).
    pub fn scale_bar_length(&self) -> Option<f64> {
        let target = self.to_data(0.2 * self.width);
        if !(target > 0.0 && target.is_finite()) {
            return None;
        }
        let p = 10f64.powf(target.log10().floor());
        let len = [5.0, 2.0, 1.0]
            .into_iter()
            .map(|m| m * p)
            .find(|&l| l <= target * (1.0 + 1e-12))
            .unwrap_or(p);
        (len > 0.0 && len.is_finite()).then_some(len)
    }

    /// The finished SVG document.
    pub fn finish(self) -> String {
        let (w, h) = self.size();
        let mut out = String::with_capacity(self.body.len() + 1024);
        let _ = write!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {w:.2} {h:.2}\" \
             width=\"{w:.0}\" height=\"{h:.0}\" font-family=\"sans-serif\">\n\
             <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
        );
        out.push_str(&self.body);
        if let Some(t) = &self.title {
            let _ = writeln!(
                out,
                "<text class=\"title\" x=\"{MARGIN:.2}\" y=\"{:.2}\" font-size=\"{FONT}\" \
                 fill=\"#222\">{}</text>",
                TITLE_BAND - 0.35 * FONT - 4.0,
                escape(t)
            );
        }
        if let Some(len) = self.scale_bar_length() {
            let bar = self.to_frame(len / 2.0);
            let (x0, y) = (MARGIN, self.plot_area().1 + SCALE_BAND / 2.0);
            let tick = 7.0;
            let _ = writeln!(
                out,
                "<g class=\"scale-bar\" data-length=\"{len}\">\
                 <path stroke=\"#222\" stroke-width=\"2.5\" fill=\"none\" \
                 d=\"M{x0:.2} {:.2}V{:.2}H{:.2}V{:.2}\"/>\
                 <text x=\"{:.2}\" y=\"{:.2}\" font-size=\"{:.0}\" fill=\"#222\">{}</text></g>",
                y - tick,
                y + tick,
                x0 + bar,
                y - tick,
                x0 + bar + 10.0,
                y + 0.35 * FONT * 0.85,
                FONT * 0.85,
                number(len)
            );
        }
        out.push_str("</svg>\n");
        out
    }
}

/// A round length for the scale bar: plain decimals from 1e-4 to 1e6, else `2e-7`.
fn number(v: f64) -> String {
    if (1e-4..1e6).contains(&v) {
        let s = format!("{v:.6}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:e}")
    }
}

/// One line of a [`Chart`]: a name and its `(x, y)` points, `y` a rate in `[0, 1]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// The legend's name.
    pub name: String,
    /// Its colour and marker: [`series_look`]`(look)` (give a method the same `look` in every
    /// chart).
    pub look: usize,
    /// The points, in drawing order.
    pub points: Vec<(f64, f64)>,
}

/// A chart of rates: `x` on a linear axis with the given ticks, `y` in `[0, 1]` as a
/// percentage, one line per series, each with its own colour and marker.
#[derive(Debug, Clone, Copy)]
pub struct Chart<'a> {
    /// The title above the plot: the question the chart answers.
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
/// repeat with a dashed line.
pub const PALETTE: [&str; 12] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#7f7f7f",
    "#17becf", "#bcbd22", "#393b79", "#637939",
];

/// The marker shapes, by series: `k % 5`.
pub const MARKERS: [&str; 5] = ["circle", "square", "triangle", "diamond", "triangle-down"];

/// The colour and marker of series `k` (distinct pairs for 60 series; distinct colours for 12).
pub fn series_look(k: usize) -> (&'static str, &'static str) {
    (PALETTE[k % PALETTE.len()], MARKERS[k % MARKERS.len()])
}

/// A plot area of a chart: where it is and how values map into it.
struct Plot {
    x0: f64,
    y0: f64,
    w: f64,
    h: f64,
    xmin: f64,
    xspan: f64,
}

impl Plot {
    fn new(x0: f64, y0: f64, w: f64, h: f64, ticks: &[f64]) -> Plot {
        let xmin = ticks.first().copied().unwrap_or(0.0);
        let xmax = ticks.last().copied().unwrap_or(1.0);
        let xspan = if xmax > xmin { xmax - xmin } else { 1.0 };
        Plot {
            x0,
            y0,
            w,
            h,
            xmin,
            xspan,
        }
    }

    fn x(&self, v: f64) -> f64 {
        // Points at the ends keep half a marker inside the box.
        self.x0 + 8.0 + (v - self.xmin) / self.xspan * (self.w - 16.0)
    }

    fn y(&self, r: f64) -> f64 {
        self.y0 + 6.0 + (1.0 - r.clamp(0.0, 1.0)) * (self.h - 12.0)
    }

    /// The box, the horizontal grid at 0, 25, ..., 100% and the tick labels (y labels if
    /// `y_labels`, x labels if `x_labels`).
    fn axes(&self, s: &mut String, ticks: &[f64], y_labels: bool, x_labels: bool) {
        let _ = writeln!(
            s,
            "<rect class=\"plot\" x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" \
             fill=\"none\" stroke=\"#999\"/>",
            self.x0, self.y0, self.w, self.h
        );
        for k in 0..=4 {
            let r = f64::from(k) / 4.0;
            let y = self.y(r);
            let _ = write!(
                s,
                "<line x1=\"{:.1}\" x2=\"{:.1}\" y1=\"{y:.1}\" y2=\"{y:.1}\" stroke=\"#e4e4e4\"/>",
                self.x0,
                self.x0 + self.w
            );
            if y_labels && k % 2 == 0 {
                let _ = write!(
                    s,
                    "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{:.0}%</text>",
                    self.x0 - 5.0,
                    y + 4.0,
                    r * 100.0
                );
            }
        }
        for &v in ticks {
            let x = self.x(v);
            let _ = write!(
                s,
                "<line x1=\"{x:.1}\" x2=\"{x:.1}\" y1=\"{:.1}\" y2=\"{:.1}\" stroke=\"#999\"/>",
                self.y0 + self.h,
                self.y0 + self.h + 4.0
            );
            if x_labels {
                let _ = write!(
                    s,
                    "<text x=\"{x:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{v}</text>",
                    self.y0 + self.h + 17.0
                );
            }
        }
        s.push('\n');
    }

    /// Series `k`'s line, in its colour with its markers, or grey and thin as context.
    fn line(&self, s: &mut String, series: &Series, context: bool) {
        let pts: Vec<String> = series
            .points
            .iter()
            .map(|&(a, b)| format!("{:.1},{:.1}", self.x(a), self.y(b)))
            .collect();
        if context {
            let _ = writeln!(
                s,
                "<polyline class=\"context\" fill=\"none\" stroke=\"#cfcfcf\" stroke-width=\"1.2\" points=\"{}\"/>",
                pts.join(" ")
            );
            return;
        }
        let k = series.look;
        let (colour, _) = series_look(k);
        let dash = if k >= PALETTE.len() {
            " stroke-dasharray=\"6 3\""
        } else {
            ""
        };
        let _ = writeln!(
            s,
            "<polyline class=\"series\" data-series=\"{}\" fill=\"none\" stroke=\"{colour}\" \
             stroke-width=\"2.2\"{dash} points=\"{}\"/>",
            escape(&series.name),
            pts.join(" ")
        );
        for &(a, b) in &series.points {
            s.push_str(&marker(k, self.x(a), self.y(b)));
        }
    }
}

fn chart_head(w: f64, h: f64, title: &str) -> String {
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 {w} {h}\" width=\"{w}\" \
         height=\"{h}\" font-family=\"sans-serif\" font-size=\"12\">\n\
         <rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n\
         <text class=\"title\" x=\"12\" y=\"24\" font-size=\"15\" font-weight=\"bold\">{}</text>\n",
        escape(title)
    )
}

fn axis_labels(s: &mut String, c: &Chart<'_>, x_mid: f64, x_y: f64, y_mid: f64) {
    let _ = writeln!(
        s,
        "<text class=\"x-label\" x=\"{x_mid:.1}\" y=\"{x_y:.1}\" text-anchor=\"middle\">{}</text>\n\
         <text class=\"y-label\" transform=\"translate(16 {y_mid:.1}) rotate(-90)\" \
         text-anchor=\"middle\">{}</text>",
        escape(c.x_label),
        escape(c.y_label)
    );
}

/// The SVG of a [`Chart`] in one plot with a legend: for a few series that do not hide each
/// other (use [`small_multiples`] for many).
pub fn line_chart(c: &Chart<'_>) -> String {
    let n = c.series.len();
    let (w, ml, mr, mt, mb) = (720.0, 64.0, 190.0, 44.0, 50.0);
    let h = f64::max(420.0, mt + 20.0 * n as f64 + mb);
    let plot = Plot::new(ml, mt, w - ml - mr, h - mt - mb, c.x_ticks);
    let mut s = chart_head(w, h, c.title);
    plot.axes(&mut s, c.x_ticks, true, true);
    axis_labels(&mut s, c, ml + plot.w / 2.0, h - 10.0, mt + plot.h / 2.0);
    for (row, series) in c.series.iter().enumerate() {
        plot.line(&mut s, series, false);
        let k = series.look;
        let (colour, _) = series_look(k);
        let ly = mt + 8.0 + 20.0 * row as f64;
        let lx = w - mr + 12.0;
        let dash = if k >= PALETTE.len() {
            " stroke-dasharray=\"6 3\""
        } else {
            ""
        };
        let _ = writeln!(
            s,
            "<line x1=\"{lx}\" x2=\"{}\" y1=\"{ly}\" y2=\"{ly}\" stroke=\"{colour}\" stroke-width=\"2.2\"{dash}/>\
             {}<text x=\"{}\" y=\"{}\">{}</text>",
            lx + 26.0,
            marker(k, lx + 13.0, ly),
            lx + 32.0,
            ly + 4.0,
            escape(&series.name)
        );
    }
    s.push_str("</svg>\n");
    s
}

/// The SVG of a [`Chart`] as small multiples: one small plot per series on shared axes, titled
/// with the series' name in its colour and marker, its line drawn over the other series in
/// grey; so no line hides another. `columns` plots per row (at least 1).
pub fn small_multiples(c: &Chart<'_>, columns: usize) -> String {
    let n = c.series.len().max(1);
    let columns = columns.clamp(1, n);
    let rows = n.div_ceil(columns);
    let (pw, ph, gap_x, gap_y) = (210.0, 140.0, 26.0, 52.0);
    let (ml, mt, mb) = (70.0, 50.0, 64.0);
    let w = ml + columns as f64 * (pw + gap_x) + 10.0;
    let h = mt + rows as f64 * (ph + gap_y) - gap_y + mb;
    let mut s = chart_head(w, h, c.title);
    for (k, series) in c.series.iter().enumerate() {
        let (col, row) = (k % columns, k / columns);
        let x0 = ml + col as f64 * (pw + gap_x);
        let y0 = mt + 22.0 + row as f64 * (ph + gap_y);
        let plot = Plot::new(x0, y0, pw, ph - 22.0, c.x_ticks);
        let _ = writeln!(s, "<g class=\"panel\">");
        plot.axes(&mut s, c.x_ticks, col == 0, true);
        for (j, other) in c.series.iter().enumerate() {
            if j != k {
                plot.line(&mut s, other, true);
            }
        }
        plot.line(&mut s, series, false);
        let (colour, _) = series_look(series.look);
        let _ = writeln!(
            s,
            "{}<text class=\"panel-title\" x=\"{:.1}\" y=\"{:.1}\" fill=\"{colour}\" \
             font-weight=\"bold\">{}</text></g>",
            marker(series.look, x0 + 6.0, y0 - 9.0),
            x0 + 16.0,
            y0 - 5.0,
            escape(&series.name)
        );
    }
    axis_labels(
        &mut s,
        c,
        ml + (w - ml) / 2.0,
        h - 14.0,
        mt + (h - mt - mb) / 2.0,
    );
    s.push_str("</svg>\n");
    s
}

/// The marker of series `k` at `(x, y)`: a circle, square, triangle, diamond or downward
/// triangle ([`MARKERS`]) in the series' colour, with a white rim so that markers that fall
/// on one another stay apart.
fn marker(k: usize, x: f64, y: f64) -> String {
    let (colour, shape) = series_look(k);
    let paint =
        format!("fill=\"{colour}\" stroke=\"white\" stroke-width=\"0.8\" class=\"marker {shape}\"");
    match k % MARKERS.len() {
        0 => format!("<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"3.8\" {paint}/>\n"),
        1 => format!(
            "<rect x=\"{:.1}\" y=\"{:.1}\" width=\"7\" height=\"7\" {paint}/>\n",
            x - 3.5,
            y - 3.5
        ),
        2 => format!(
            "<path d=\"M{x:.1} {:.1}L{:.1} {:.1}L{:.1} {:.1}Z\" {paint}/>\n",
            y - 4.8,
            x + 4.5,
            y + 3.4,
            x - 4.5,
            y + 3.4
        ),
        3 => format!(
            "<path d=\"M{x:.1} {:.1}L{:.1} {y:.1}L{x:.1} {:.1}L{:.1} {y:.1}Z\" {paint}/>\n",
            y - 4.8,
            x + 4.8,
            y + 4.8,
            x - 4.8
        ),
        _ => format!(
            "<path d=\"M{x:.1} {:.1}L{:.1} {:.1}L{:.1} {:.1}Z\" {paint}/>\n",
            y + 4.8,
            x + 4.5,
            y - 3.4,
            x - 4.5,
            y - 3.4
        ),
    }
}

/// XML-escapes text content.
pub fn escape(s: &str) -> String {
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

/// `(a - b) / 2 · 2^k`: from the full difference when it cannot overflow (so subnormal
/// differences keep their bits), else from the halves.
fn half_diff(a: f64, b: f64, k: i32) -> f64 {
    let limit = 2f64.powi(1022);
    if a.abs() < limit && b.abs() < limit {
        times_pow2(a - b, k - 1)
    } else {
        times_pow2(a / 2.0 - b / 2.0, k)
    }
}

/// `x · 2^k`, exact unless the result leaves the normal range (display coordinates only).
fn times_pow2(mut x: f64, mut k: i32) -> f64 {
    while k > 1000 {
        x *= 2f64.powi(1000);
        k -= 1000;
    }
    while k < -1000 {
        x *= 2f64.powi(-1000);
        k += 1000;
    }
    x * 2f64.powi(k)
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

    /// The value of attribute `name` in the element that starts at `svg[at..]`.
    fn attr(svg: &str, at: usize, name: &str) -> Option<String> {
        let end = at + svg[at..].find('>')?;
        let el = &svg[at..end];
        let k = el.find(&format!(" {name}=\""))? + name.len() + 3;
        Some(el[k..k + el[k..].find('"')?].to_string())
    }

    /// Every `(x, y)` of the `M`/`L` commands of the path elements of class `class`.
    fn path_points(svg: &str, class: &str) -> Vec<(f64, f64)> {
        let mut v = Vec::new();
        for (at, _) in svg.match_indices(&format!("<path class=\"{class}\"")) {
            let d = attr(svg, at, "d").expect("d");
            for cmd in d.split(['M', 'L']).filter(|c| !c.is_empty()) {
                let cmd = cmd.trim_end_matches("h0").trim_end_matches('Z');
                let mut it = cmd.split(' ').map(|t| t.parse::<f64>().expect("number"));
                v.push((it.next().expect("x"), it.next().expect("y")));
            }
        }
        v
    }

    #[test]
    fn frame_fits_the_data_with_y_up() {
        let pts = [Point::new(10.0, 20.0), Point::new(30.0, 30.0)];
        let fig = Figure::fit(&pts);
        // Long side 20 data units -> 1000 frame units, below the title band.
        let top = TITLE_BAND + MARGIN;
        assert_eq!(fig.map(pts[0]), (MARGIN, top + 500.0));
        assert_eq!(fig.map(pts[1]), (MARGIN + 1000.0, top));
        assert_eq!(
            viewbox(&fig.finish()),
            vec![0.0, 0.0, 1040.0, TITLE_BAND + 540.0 + SCALE_BAND]
        );
    }

    #[test]
    fn single_point_is_centred() {
        let fig = Figure::fit(&[Point::new(5.0, -7.0)]);
        let (x, y) = fig.map(Point::new(5.0, -7.0));
        let (top, bottom) = fig.plot_area();
        let vb = viewbox(&fig.clone().finish());
        assert_eq!(x * 2.0, vb[2]);
        assert_eq!(y * 2.0, top + bottom);
    }

    #[test]
    fn horizontal_line_gets_height_and_a_narrow_box_the_minimum_width() {
        let fig = Figure::fit(&[Point::new(0.0, 1.0), Point::new(4.0, 1.0)]);
        let (top, bottom) = fig.plot_area();
        assert!(bottom - top > 2.0 * MARGIN);
        let (_, y) = fig.map(Point::new(2.0, 1.0));
        assert!((y * 2.0 - (top + bottom)).abs() < 0.01, "centred: {y}");
        // A vertical segment: centred in a frame MIN_WIDTH wide (room for the caption).
        let fig = Figure::fit(&[Point::new(3.0, 0.0), Point::new(3.0, 10.0)]);
        let (w, _) = fig.size();
        assert_eq!(w, MIN_WIDTH + 2.0 * MARGIN);
        assert_eq!(fig.map(Point::new(3.0, 0.0)).0, w / 2.0);
    }

    #[test]
    fn huge_coordinates_do_not_overflow() {
        for pts in [
            [
                Point::new(-f64::MAX, -f64::MAX),
                Point::new(f64::MAX, f64::MAX),
            ],
            // Tall and narrow: centred by padding, never by moving the data box's corner.
            [
                Point::new(-f64::MAX, -f64::MAX),
                Point::new(-f64::MAX, f64::MAX),
            ],
        ] {
            let fig = Figure::fit(&pts);
            let (x, y) = fig.map(pts[1]);
            assert!(x.is_finite() && y.is_finite());
            let svg = fig.finish();
            assert!(!svg.contains("NaN") && !svg.contains("inf"), "{svg}");
        }
    }

    /// Issue 19 item 6: subnormal input drew `viewBox="0 0 inf inf"` (the frame's factor
    /// `FRAME / side` overflowed). Every finite box, subnormal to huge, maps into the frame,
    /// with a scale bar.
    #[test]
    fn subnormal_and_tiny_boxes_draw_finite_figures() {
        let tiny = f64::from_bits(1); // 2^-1074
        for side in [
            tiny,
            2.0 * tiny,
            1e-320,
            1e-310,
            1e-300,
            1e-100,
            1.0,
            1e100,
            1e300,
        ] {
            let pts = [
                Point::new(0.0, 0.0),
                Point::new(side, side),
                Point::new(side, 0.0),
            ];
            let mut fig = Figure::fit(&pts);
            for p in pts {
                let (x, y) = fig.map(p);
                assert!(x.is_finite() && y.is_finite(), "{side:e}");
            }
            let far = fig.map(pts[1]).0 - fig.map(pts[0]).0;
            assert!(
                far > FRAME / 2.0,
                "{side:e}: the box spans the frame ({far})"
            );
            fig.edges(&pts, [(0u32, 1u32), (1, 2)], &Style::EDGES);
            // A round length (1, 2 or 5 times a power of ten) exists down to about 1e-307;
            // below, the bar is left out rather than drawn with a wrong length.
            if side >= 1e-300 {
                assert!(fig.scale_bar_length().is_some(), "{side:e}");
            }
            let svg = fig.finish();
            assert!(
                !svg.contains("NaN") && !svg.contains("inf"),
                "{side:e}: {svg}"
            );
        }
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

    /// Issue 17 item 6: the caption sits in a band above the plot that no edge or point
    /// crosses, points are dots of a size fixed in the frame, and every figure has a scale bar.
    #[test]
    fn the_caption_has_its_own_band_and_every_figure_a_scale_bar() {
        // Points on the top edge of the data box, where the caption used to be drawn.
        let pts: Vec<Point> = (0..50)
            .map(|k| Point::new(f64::from(k) * 0.02, if k % 2 == 0 { 1.0 } else { 0.0 }))
            .collect();
        let edges: Vec<(u32, u32)> = (0..49).map(|k| (k, k + 1)).collect();
        let mut fig = Figure::fit(&pts);
        fig.edges(&pts, edges.iter().copied(), &Style::EDGES);
        fig.points(&pts, &Style::POINTS);
        fig.caption("a long caption of a graph: 50 points, 49 edges");
        let (top, bottom) = fig.plot_area();
        let dot = Style::POINTS.width * fig.unit();
        assert!(
            dot >= 0.006 * FRAME,
            "dots of {dot} units are too small to see"
        );
        let svg = fig.finish();
        let t = svg.find("<text class=\"title\"").expect("caption");
        let baseline: f64 = attr(&svg, t, "y").expect("y").parse().expect("number");
        let size: f64 = attr(&svg, t, "font-size")
            .expect("size")
            .parse()
            .expect("number");
        // Descenders reach about 0.25 em below the baseline, capitals 0.75 em above it.
        assert!(baseline - 0.75 * size > 0.0 && baseline + 0.25 * size < top);
        for class in ["edges", "points"] {
            for (_, y) in path_points(&svg, class) {
                assert!(
                    y - dot / 2.0 > top && y + dot / 2.0 < bottom,
                    "{class} at {y}"
                );
            }
        }
        let b = svg.find("<g class=\"scale-bar\"").expect("a scale bar");
        let len: f64 = attr(&svg, b, "data-length")
            .expect("length")
            .parse()
            .expect("number");
        // The data box is 0.98 wide: a bar of 0.1 or 0.2 (at most a fifth, a round number).
        assert_eq!(len, 0.1);
        assert!(svg[b..].contains(">0.1</text>"));
        let bar = &svg[b..b + svg[b..].find("</g>").expect("end")];
        let d = attr(bar, bar.find("<path").expect("path"), "d").expect("d");
        let y_bar: f64 = d
            .split(['M', 'V', 'H', ' '])
            .nth(2)
            .expect("y")
            .parse()
            .expect("y");
        assert!(
            y_bar > bottom,
            "the bar lies below the plot, not over the data"
        );
    }

    #[test]
    fn scale_bars_are_round_lengths() {
        for (side, want) in [
            (1.0, 0.2),
            (3.0, 0.5),
            (7.0, 1.0),
            (1e-9, 2e-10),
            (4e6, 5e5),
        ] {
            let fig = Figure::fit(&[Point::new(0.0, 0.0), Point::new(side, side)]);
            let len = fig.scale_bar_length().expect("a bar");
            assert!((len / want - 1.0).abs() < 1e-9, "side {side}: {len}");
        }
        assert_eq!(number(2e-10), "2e-10");
        assert_eq!(number(0.05), "0.05");
        assert_eq!(number(500000.0), "500000");
    }

    #[test]
    fn deleted_edges_are_dashed() {
        let pts = [Point::new(0., 0.), Point::new(1., 0.), Point::new(0., 1.)];
        let mut fig = Figure::fit(&pts);
        fig.edges(&pts, [(0, 1)], &Style::EDGES);
        fig.edges(&pts, [(1, 2)], &Style::DELETED);
        let svg = fig.finish();
        let e = svg.find("<path class=\"edges\"").expect("edges");
        let d = svg.find("<path class=\"deleted\"").expect("deleted");
        assert_eq!(attr(&svg, e, "stroke-dasharray"), None);
        assert!(attr(&svg, d, "stroke-dasharray").is_some());
    }

    fn rates(n: usize) -> Vec<Series> {
        (0..n)
            .map(|k| Series {
                name: format!("m<{k}>"),
                look: k,
                points: vec![(0.1, 1.0), (0.2, 0.5)],
            })
            .collect()
    }

    #[test]
    fn a_chart_gives_each_series_its_colour_marker_and_legend() {
        let series = rates(13);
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
        // The thirteenth series repeats the first colour, dashed (line and legend).
        assert_eq!(svg.matches("stroke-dasharray").count(), 2);
        assert!(svg.contains("a &amp; b") && svg.contains("m&lt;12&gt;"));
        assert!(svg.contains("class=\"x-label\"") && svg.contains("class=\"y-label\""));
    }

    /// Issue 17 item 4: eleven series in distinct colours and markers, one small plot each
    /// (the others grey behind it), labelled axes.
    #[test]
    fn small_multiples_give_every_series_its_own_plot_colour_and_marker() {
        let series = rates(11);
        let svg = small_multiples(
            &Chart {
                title: "How often is each method exact?",
                x_label: "eps",
                y_label: "exact match",
                x_ticks: &[0.1, 0.2],
                series: &series,
            },
            4,
        );
        assert_eq!(svg.matches("<g class=\"panel\">").count(), 11);
        let mut looks = Vec::new();
        for (at, _) in svg.match_indices("<polyline class=\"series\"") {
            let colour = attr(&svg, at, "stroke").expect("stroke");
            // The series' first marker follows its line.
            let m = at + svg[at..].find("class=\"marker ").expect("marker") + 14;
            let shape = svg[m..m + svg[m..].find('"').expect("end")].to_string();
            looks.push((colour, shape));
        }
        assert_eq!(looks.len(), 11);
        let mut colours: Vec<&String> = looks.iter().map(|l| &l.0).collect();
        colours.sort();
        colours.dedup();
        assert_eq!(colours.len(), 11, "distinct colours: {looks:?}");
        for k in 1..looks.len() {
            assert_ne!(looks[k].1, looks[k - 1].1, "neighbours share a marker");
        }
        // Each panel draws the 10 others as grey context.
        assert_eq!(svg.matches("class=\"context\"").count(), 11 * 10);
        assert!(svg.contains("class=\"x-label\"") && svg.contains(">exact match</text>"));
        assert!(svg.contains(">m&lt;10&gt;</text>"));
    }
}
