//! The method table: every graph and reconstruction lune computes, in one list.
//!
//! Each row of [`METHODS`] is one method: its stable name (the contract's
//! `lune graph KIND`), a one-line summary, its parameters with their one
//! validation, what it returns, and its runner. The front ends (the CLI's
//! parsing and `--help`, `lune compare`, `lune demo`, `lune experiment`,
//! `lune serve`'s layers and `/api/info`, the page) read this table and name
//! no method themselves; adding a method is adding a row here (and its
//! algorithm in `lune-graphs` or `lune-reconstruct`).
//!
//! A [`Spec`] is a method with its parameters (`beta=1.5`, `cr` with
//! `--hull clip`); [`Spec::run`] computes it on a triangulation and returns
//! one [`Output`] type whatever the method: a [`Graph`], the new points
//! when the method makes them (`crwn`, `curve-noisy`), and the extras of CR
//! and CRWN beside them.
//!
//! # Example
//! ```
//! use lune_delaunay::{triangulate, Algorithm, Point};
//! let pts = [Point::new(0., 0.), Point::new(2., 0.), Point::new(1., 1.), Point::new(1., -3.)];
//! let t = triangulate(&pts, Algorithm::default())?;
//! let spec: lune_methods::Spec = "beta=2".parse()?;
//! let rng = lune_methods::Spec::named("rng")?.run(&t)?;
//! assert_eq!(spec.run(&t)?.graph, rng.graph);
//! assert!(lune_methods::methods().iter().any(|m| m.name == "curve-noisy"));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![deny(rustdoc::broken_intra_doc_links)]

use core::fmt;
use core::str::FromStr;

use lune_delaunay::Triangulation;
use lune_graphs::Graph;
use lune_predicates::domain::MAX_BETA;
use lune_predicates::Point;
pub use lune_reconstruct::crwn::RadiusRule;
use lune_reconstruct::{CrwnParams, DeletedEdge, Filtered, HullPolicy};

/// Where a method comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Family {
    /// A graph of `lune-graphs` over the input points (the crusts included).
    Graph,
    /// A curve reconstruction of `lune-reconstruct` (CR, CRWN, `curve`, `curve-noisy`).
    Reconstruction,
}

impl Family {
    /// `graph` or `reconstruction`.
    pub fn name(self) -> &'static str {
        match self {
            Family::Graph => "graph",
            Family::Reconstruction => "reconstruction",
        }
    }
}

/// A parameter a method takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Param {
    /// `B` in `beta=B`: a number in `[1, 2^64]` (the exact beta predicates'
    /// range, `lune_predicates::domain::MAX_BETA`), written in the method's
    /// name.
    Beta,
    /// `--hull finite|infinite|clip`: how CR counts hull sites' cells.
    Hull,
    /// `--radius R`: CRWN's prune-circle radius, a positive finite number
    /// (default: the thesis's `rho/2`). The front ends take it in the input's
    /// units and hand it to `Spec::with_radius` in the triangulation's.
    Radius,
}

impl Param {
    /// The option's name: `beta`, `hull`, `radius`.
    pub fn name(self) -> &'static str {
        match self {
            Param::Beta => "beta",
            Param::Hull => "hull",
            Param::Radius => "radius",
        }
    }

    /// One line of help.
    pub fn help(self) -> &'static str {
        match self {
            Param::Beta => "B >= 1 (at most 2^64), in the name: beta=B",
            Param::Hull => "finite | infinite | clip (default finite)",
            Param::Radius => {
                "prune-circle radius: R > 0 (input units), `select` (default: the self-consistent \
                 radius among rho/2 * sqrt(2)^j, j < 7) or `thesis` (rho/2)"
            }
        }
    }
}

/// One row of the method table.
#[derive(Clone, Copy)]
pub struct Method {
    /// The stable name (`lune graph NAME`, the page's layer, the JSON key).
    pub name: &'static str,
    /// The short label of tables and CSV columns.
    pub label: &'static str,
    /// Graph or reconstruction.
    pub family: Family,
    /// One line: the definition and its tie convention.
    pub summary: &'static str,
    /// The parameters it takes.
    pub params: &'static [Param],
    /// `true` if its graph is over new points (`crwn`, `curve-noisy`).
    pub new_points: bool,
    run: fn(&Triangulation, &Params) -> Result<Output, MethodError>,
}

impl fmt::Debug for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Method").field("name", &self.name).finish()
    }
}

impl PartialEq for Method {
    fn eq(&self, other: &Method) -> bool {
        self.name == other.name
    }
}

impl Method {
    /// `true` if the method takes `p`.
    pub fn takes(&self, p: Param) -> bool {
        self.params.contains(&p)
    }

    /// The name as typed on the command line: `beta=B` for a method with a
    /// beta, else the name.
    pub fn syntax(&self) -> String {
        if self.takes(Param::Beta) {
            format!("{}=B", self.name)
        } else {
            self.name.to_string()
        }
    }
}

/// The parameters of a [`Spec`], validated.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Params {
    beta: Option<f64>,
    hull: HullPolicy,
    radius: Option<f64>,
    rule: RadiusRule,
}

/// CRWN's radius as a front end names it: `select`, `thesis`, or a positive number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RadiusChoice {
    /// A rule ([`RadiusRule`]).
    Rule(RadiusRule),
    /// A radius, in the front end's (input) units.
    Value(f64),
}

impl FromStr for RadiusChoice {
    type Err = MethodError;

    /// `select`, `thesis`, or a positive finite number.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "select" => Ok(RadiusChoice::Rule(RadiusRule::Select)),
            "thesis" => Ok(RadiusChoice::Rule(RadiusRule::Thesis)),
            _ => match s.parse::<f64>() {
                Ok(r) if r.is_finite() && r > 0.0 => Ok(RadiusChoice::Value(r)),
                _ => Err(MethodError::Usage(format!(
                    "`{s}` is not a radius: a positive finite number, `select` or `thesis`"
                ))),
            },
        }
    }
}

/// The one result type of every method.
#[derive(Clone, Debug, PartialEq)]
pub struct Output {
    /// The edges: over the input indices, or over [`Output::points`] when
    /// the method makes new points.
    pub graph: Graph,
    /// The new points (in the triangulation's coordinates), for `crwn` and
    /// `curve-noisy`; `None` when the graph is over the input.
    pub points: Option<Vec<Point>>,
    /// CR's deleted RNG edges with `|pq|`, `d_i`, `d_j` (`cr`, `crwn`).
    pub deleted: Vec<DeletedEdge>,
    /// CRWN's filter: the walk of prune circles, `rho`, the radius used.
    pub filtered: Option<Filtered>,
}

impl Output {
    fn graph(graph: Graph) -> Output {
        Output {
            graph,
            points: None,
            deleted: Vec::new(),
            filtered: None,
        }
    }
}

/// Why a method name, a parameter or a run was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum MethodError {
    /// Not a method name, or a parameter given to a method that does not
    /// take it, or a bad parameter value: a usage error.
    Usage(String),
    /// The method cannot be computed on these points (the message says why).
    Points(String),
}

impl fmt::Display for MethodError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MethodError::Usage(m) | MethodError::Points(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for MethodError {}

fn points_error(name: &str, e: impl fmt::Display) -> MethodError {
    MethodError::Points(format!("{name}: {e}"))
}

fn run_cr(t: &Triangulation, p: &Params) -> Result<Output, MethodError> {
    let out = lune_reconstruct::cr(t, p.hull);
    Ok(Output {
        graph: out.graph,
        points: None,
        deleted: out.deleted,
        filtered: None,
    })
}

fn run_crwn(t: &Triangulation, p: &Params) -> Result<Output, MethodError> {
    let params = CrwnParams {
        hull: p.hull,
        radius: p.radius,
        rule: p.rule,
        ..CrwnParams::default()
    };
    let out = lune_reconstruct::crwn_on(t, &params).map_err(|e| points_error("crwn", e))?;
    Ok(Output {
        graph: out.cr.graph,
        points: Some(out.filtered.points.clone()),
        deleted: out.cr.deleted,
        filtered: Some(out.filtered),
    })
}

fn run_curve(t: &Triangulation, _: &Params) -> Result<Output, MethodError> {
    Ok(Output::graph(lune_reconstruct::curve(t)))
}

fn run_curve_closing(t: &Triangulation, _: &Params) -> Result<Output, MethodError> {
    Ok(Output::graph(lune_reconstruct::closing::curve_closing(t)))
}

fn run_curve_corners(t: &Triangulation, _: &Params) -> Result<Output, MethodError> {
    Ok(Output::graph(lune_reconstruct::corners::curve_corners(t)))
}

fn run_curve_junctions(t: &Triangulation, _: &Params) -> Result<Output, MethodError> {
    Ok(Output::graph(lune_reconstruct::closing::curve_junctions(t)))
}

fn run_curve_noisy(t: &Triangulation, _: &Params) -> Result<Output, MethodError> {
    let r = lune_reconstruct::curve_noisy_on(t).map_err(|e| points_error("curve-noisy", e))?;
    Ok(Output {
        graph: r.graph,
        points: Some(r.points),
        deleted: Vec::new(),
        filtered: None,
    })
}

fn beta(p: &Params) -> f64 {
    p.beta.expect("a beta method's spec carries its beta")
}

fn graph_error(e: lune_graphs::GraphError) -> MethodError {
    MethodError::Points(e.to_string())
}

/// The method table, in the order of the contract and of every front end.
pub static METHODS: &[Method] = &[
    Method {
        name: "delaunay",
        label: "delaunay",
        family: Family::Graph,
        summary: "the edges of the Delaunay triangulation",
        params: &[],
        new_points: false,
        run: |t, _| Ok(Output::graph(lune_graphs::delaunay(t))),
    },
    Method {
        name: "gabriel",
        label: "gabriel",
        family: Family::Graph,
        summary: "no other point in the CLOSED disk with diameter pq",
        params: &[],
        new_points: false,
        run: |t, _| Ok(Output::graph(lune_graphs::gabriel(t))),
    },
    Method {
        name: "rng",
        label: "rng",
        family: Family::Graph,
        summary: "relative neighbourhood graph: no r with max(|pr|, |qr|) < |pq| (open lune)",
        params: &[],
        new_points: false,
        run: |t, _| Ok(Output::graph(lune_graphs::rng(t))),
    },
    Method {
        name: "beta",
        label: "beta",
        family: Family::Graph,
        summary: "lune-based beta-skeleton, OPEN region (beta=2 is rng, beta=1 the open-disk Gabriel graph)",
        params: &[Param::Beta],
        new_points: false,
        run: |t, p| {
            lune_graphs::beta_skeleton(t, beta(p))
                .map(Output::graph)
                .map_err(graph_error)
        },
    },
    Method {
        name: "beta-circle",
        label: "beta-circle",
        family: Family::Graph,
        summary: "circle-based beta-skeleton: no r with angle prq > arcsin(1/B)",
        params: &[Param::Beta],
        new_points: false,
        run: |t, p| {
            lune_graphs::beta_circle_skeleton(t, beta(p))
                .map(Output::graph)
                .map_err(graph_error)
        },
    },
    Method {
        name: "nng",
        label: "nng",
        family: Family::Graph,
        summary: "nearest-neighbour graph, all ties kept",
        params: &[],
        new_points: false,
        run: |t, _| Ok(Output::graph(lune_graphs::nng(t))),
    },
    Method {
        name: "emst",
        label: "emst",
        family: Family::Graph,
        summary: "a Euclidean minimum spanning tree",
        params: &[],
        new_points: false,
        run: |t, _| Ok(Output::graph(lune_graphs::emst(t))),
    },
    Method {
        name: "urquhart",
        label: "urquhart",
        family: Family::Graph,
        summary: "Delaunay minus the strictly longest edge of each triangle",
        params: &[],
        new_points: false,
        run: |t, _| Ok(Output::graph(lune_graphs::urquhart(t))),
    },
    Method {
        name: "sig",
        label: "sig",
        family: Family::Graph,
        summary: "sphere-of-influence graph (Toussaint): |pq| <= r_p + r_q, r_p the distance from p \
                  to its nearest other point (closed: ties kept)",
        params: &[],
        new_points: false,
        run: |t, _| Ok(Output::graph(lune_graphs::sig(t))),
    },
    Method {
        name: "crust",
        label: "crust",
        family: Family::Graph,
        summary: "the crust (Amenta-Bern-Eppstein): Delaunay edges of the points with the Voronoi vertices",
        params: &[],
        new_points: false,
        run: |t, _| {
            lune_graphs::crust(t)
                .map(Output::graph)
                .map_err(graph_error)
        },
    },
    Method {
        name: "nn-crust",
        label: "nn-crust",
        family: Family::Graph,
        summary: "the NN-crust (Dey-Kumar): nearest-neighbour and half-neighbour edges",
        params: &[],
        new_points: false,
        run: |t, _| Ok(Output::graph(lune_graphs::nn_crust(t))),
    },
    Method {
        name: "conservative-crust",
        label: "cons-crust",
        family: Family::Graph,
        summary: "the conservative crust (Dey-Mehlhorn-Ramos): Gabriel edges whose disk holds no Voronoi vertex",
        params: &[],
        new_points: false,
        run: |t, _| Ok(Output::graph(lune_graphs::conservative_crust(t))),
    },
    Method {
        name: "cr",
        label: "cr",
        family: Family::Reconstruction,
        summary: "the thesis's CR: RNG edges, delete pq iff max(d_p, d_q) < |pq|",
        params: &[Param::Hull],
        new_points: false,
        run: run_cr,
    },
    Method {
        name: "crwn",
        label: "crwn",
        family: Family::Reconstruction,
        summary: "the thesis's CRWN: the prune-circle noise filter, then CR on its points (new points)",
        params: &[Param::Hull, Param::Radius],
        new_points: true,
        run: run_crwn,
    },
    Method {
        name: "curve",
        label: "curve",
        family: Family::Reconstruction,
        summary: "lune's reconstruction of a clean sample: conservative crust, degree cap, \
                  long-edge cut, end matching and corner pairs, isolated tips put back",
        params: &[],
        new_points: false,
        run: run_curve,
    },
    Method {
        name: "curve-closing",
        label: "curve-closing",
        family: Family::Reconstruction,
        summary: "curve, then ends closed by mutual half-neighbour RNG edges within the \
                  long-edge ratio (noise-aware: rejoins the true edge noise made curve drop)",
        params: &[],
        new_points: false,
        run: run_curve_closing,
    },
    Method {
        name: "curve-corners",
        label: "curve-corners",
        family: Family::Reconstruction,
        summary: "curve-closing, then the chords and rungs sharp corners leave rerouted \
                  (two ends and a chord: the chord out, two edges in), ends closed again",
        params: &[],
        new_points: false,
        run: run_curve_corners,
    },
    Method {
        name: "curve-junctions",
        label: "curve-junctions",
        family: Family::Reconstruction,
        summary: "curve-closing, then each end joined to the curve it points at by an RNG \
                  edge (T-junctions: vertices of degree 3 or 4 where the data says so)",
        params: &[],
        new_points: false,
        run: run_curve_junctions,
    },
    Method {
        name: "curve-noisy",
        label: "curve-noisy",
        family: Family::Reconstruction,
        summary: "lune's reconstruction of a noisy sample: denoise, curve, circle fits along \
                  each component, one four-point midpoint per edge (new points)",
        params: &[],
        new_points: true,
        run: run_curve_noisy,
    },
];

/// The method table ([`METHODS`]).
pub fn methods() -> &'static [Method] {
    METHODS
}

/// The row named `name`, if any.
pub fn method(name: &str) -> Option<&'static Method> {
    METHODS.iter().find(|m| m.name == name)
}

/// Every method name as typed (`beta=B` for those with a beta), comma-separated.
pub fn names() -> String {
    METHODS
        .iter()
        .map(Method::syntax)
        .collect::<Vec<_>>()
        .join(", ")
}

/// A method with its parameters: what `lune graph KIND --hull H --radius R`
/// names. Parsed from the name (`rng`, `beta=1.5`); options are added with
/// [`Spec::with_hull`] and [`Spec::with_radius`], each refused for a method
/// that does not take it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spec {
    method: &'static Method,
    params: Params,
}

fn parse_beta(name: &str, value: &str) -> Result<f64, MethodError> {
    let b: f64 = value.parse().map_err(|_| {
        MethodError::Usage(format!(
            "{name}={value}: `{value}` is not a number (need B >= 1)"
        ))
    })?;
    if !b.is_finite() || b < 1.0 {
        return Err(MethodError::Usage(format!(
            "{name}={value}: B must be a finite number >= 1"
        )));
    }
    if b > MAX_BETA {
        return Err(MethodError::Usage(format!(
            "{name}={value}: B above 2^64 is not supported (the exact beta predicates need B <= 2^64)"
        )));
    }
    Ok(b)
}

impl Spec {
    /// The method `name` with default parameters.
    ///
    /// # Errors
    /// [`MethodError::Usage`] for an unknown name or a method that needs a
    /// beta.
    pub fn named(name: &str) -> Result<Spec, MethodError> {
        name.parse()
    }

    /// The method of every row with default parameters, beta methods with
    /// `beta` (the table's order).
    pub fn every(beta: f64) -> Vec<Spec> {
        METHODS
            .iter()
            .map(|m| Spec {
                method: m,
                params: Params {
                    beta: m.takes(Param::Beta).then_some(beta),
                    ..Params::default()
                },
            })
            .collect()
    }

    /// The row.
    pub fn method(&self) -> &'static Method {
        self.method
    }

    /// The beta, for a beta method.
    pub fn beta(&self) -> Option<f64> {
        self.params.beta
    }

    /// The hull policy (the default for methods without one).
    pub fn hull(&self) -> HullPolicy {
        self.params.hull
    }

    /// The radius override, if any.
    pub fn radius(&self) -> Option<f64> {
        self.params.radius
    }

    /// The radius rule used without an override.
    pub fn radius_rule(&self) -> RadiusRule {
        self.params.rule
    }

    /// The same method with the radius rule `rule` (and no override).
    ///
    /// # Errors
    /// [`MethodError::Usage`] if the method takes no radius.
    pub fn with_radius_rule(mut self, rule: RadiusRule) -> Result<Spec, MethodError> {
        self.require(Param::Radius)?;
        self.params.radius = None;
        self.params.rule = rule;
        Ok(self)
    }

    /// The same method with hull policy `hull`.
    ///
    /// # Errors
    /// [`MethodError::Usage`] if the method takes no hull policy.
    pub fn with_hull(mut self, hull: HullPolicy) -> Result<Spec, MethodError> {
        self.require(Param::Hull)?;
        self.params.hull = hull;
        Ok(self)
    }

    /// The same method with prune radius `r` (in the units of the
    /// triangulation it will run on).
    ///
    /// # Errors
    /// [`MethodError::Usage`] if the method takes no radius, or `r` is not
    /// positive and finite.
    pub fn with_radius(mut self, r: f64) -> Result<Spec, MethodError> {
        self.require(Param::Radius)?;
        if !(r.is_finite() && r > 0.0) {
            return Err(MethodError::Usage(format!(
                "--radius: `{r}` is not a positive finite number"
            )));
        }
        self.params.radius = Some(r);
        Ok(self)
    }

    fn require(&self, p: Param) -> Result<(), MethodError> {
        if self.method.takes(p) {
            Ok(())
        } else {
            let takers: Vec<&str> = METHODS
                .iter()
                .filter(|m| m.takes(p))
                .map(|m| m.name)
                .collect();
            Err(MethodError::Usage(format!(
                "--{} does not apply to `{}` (only to {})",
                p.name(),
                self.method.name,
                takers.join(", ")
            )))
        }
    }

    /// The table label, with a non-default hull policy as a suffix for
    /// methods that take one (`cr-finite`, `crwn-clip`), as in the
    /// experiment's CSV.
    pub fn label(&self) -> String {
        if self.method.takes(Param::Hull) {
            let thesis = self.method.takes(Param::Radius)
                && self.params.radius.is_none()
                && self.params.rule == RadiusRule::Thesis;
            let rule = if thesis { "-thesis" } else { "" };
            format!("{}-{}{rule}", self.method.label, self.params.hull)
        } else if let Some(b) = self.params.beta {
            format!("{}={b}", self.method.label)
        } else {
            self.method.label.to_string()
        }
    }

    /// Computes the method on `t`.
    ///
    /// # Errors
    /// [`MethodError::Points`] when the method cannot be built on these
    /// points (the message names the method and the reason).
    pub fn run(&self, t: &Triangulation) -> Result<Output, MethodError> {
        (self.method.run)(t, &self.params)
    }
}

impl FromStr for Spec {
    type Err = MethodError;

    /// Parses a method name as typed: `rng`, `beta=1.5`, `beta-circle=2`.
    fn from_str(s: &str) -> Result<Spec, MethodError> {
        let (name, value) = match s.split_once('=') {
            Some((n, v)) => (n, Some(v)),
            None => (s, None),
        };
        let unknown =
            || MethodError::Usage(format!("unknown graph kind `{s}`; kinds: {}", names()));
        let method = method(name).ok_or_else(unknown)?;
        let beta = match (method.takes(Param::Beta), value) {
            (true, Some(v)) => Some(parse_beta(name, v)?),
            (true, None) => {
                return Err(MethodError::Usage(format!(
                    "`{s}` needs a parameter: {s}=B with B >= 1"
                )))
            }
            (false, Some(_)) => return Err(unknown()),
            (false, None) => None,
        };
        Ok(Spec {
            method,
            params: Params {
                beta,
                ..Params::default()
            },
        })
    }
}

impl fmt::Display for Spec {
    /// The name as typed: `rng`, `beta=1.5` (parses back to the same spec).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.params.beta {
            Some(b) => write!(f, "{}={b}", self.method.name),
            None => f.write_str(self.method.name),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use lune_delaunay::{triangulate, Algorithm};

    #[test]
    fn names_are_unique_and_round_trip() {
        for (k, m) in METHODS.iter().enumerate() {
            assert!(
                METHODS[..k]
                    .iter()
                    .all(|o| o.name != m.name && o.label != m.label),
                "{} twice",
                m.name
            );
            let typed = if m.takes(Param::Beta) {
                format!("{}=1.5", m.name)
            } else {
                m.name.to_string()
            };
            let spec: Spec = typed.parse().unwrap();
            assert_eq!(spec.to_string(), typed);
            assert_eq!(spec.method(), m);
        }
    }

    #[test]
    fn bad_names_and_parameters_are_usage_errors() {
        for s in [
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
            "rng=2",
        ] {
            assert!(
                matches!(s.parse::<Spec>(), Err(MethodError::Usage(_))),
                "{s:?} should be refused"
            );
        }
        let e = "beta=0.5".parse::<Spec>().unwrap_err();
        assert!(e.to_string().contains(">= 1"), "{e}");
        let e = "foo".parse::<Spec>().unwrap_err();
        assert!(e.to_string().contains("unknown graph kind `foo`"), "{e}");
        let rng = Spec::named("rng").unwrap();
        assert!(rng.with_hull(HullPolicy::Clip).is_err());
        assert!(rng.with_radius(1.0).is_err());
        let crwn = Spec::named("crwn").unwrap();
        assert!(crwn.with_radius(0.0).is_err());
        assert!(crwn.with_radius(f64::INFINITY).is_err());
        assert_eq!(crwn.with_radius(0.5).unwrap().radius(), Some(0.5));
    }

    #[test]
    fn labels_keep_the_experiment_names() {
        let cr = Spec::named("cr").unwrap();
        assert_eq!(cr.label(), "cr-finite");
        assert_eq!(cr.with_hull(HullPolicy::Clip).unwrap().label(), "cr-clip");
        assert_eq!(
            Spec::named("conservative-crust").unwrap().label(),
            "cons-crust"
        );
    }

    #[test]
    fn every_method_runs_on_a_small_sample() {
        let pts: Vec<Point> = (0..40)
            .map(|k| {
                let a = k as f64 * core::f64::consts::TAU / 40.0;
                Point::new(2.0 * a.cos(), a.sin())
            })
            .collect();
        let t = triangulate(&pts, Algorithm::default()).unwrap();
        for spec in Spec::every(1.5) {
            let out = spec.run(&t).unwrap();
            assert_eq!(out.points.is_some(), spec.method().new_points, "{spec}");
            let n = out.points.as_ref().map_or(pts.len(), Vec::len);
            assert_eq!(out.graph.num_points(), n, "{spec}");
            assert!(!out.graph.is_empty(), "{spec}");
        }
    }
}
