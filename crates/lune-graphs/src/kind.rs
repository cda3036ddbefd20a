//! The graph kinds of the command-line contract, and one entry point.

use crate::{Graph, GraphError};
use core::fmt;
use core::str::FromStr;
use lune_delaunay::Triangulation;

/// A neighbourhood graph, by the name `lune graph KIND` uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum GraphKind {
    /// `delaunay`: the triangulation's edges.
    Delaunay,
    /// `gabriel`: closed diametral disk empty.
    Gabriel,
    /// `rng`: open lune empty.
    Rng,
    /// `beta=B`: lune-based beta-skeleton, `B >= 1`, open region.
    BetaLune(f64),
    /// `beta-circle=B`: circle-based beta-skeleton, `B >= 1`, open region.
    BetaCircle(f64),
    /// `nng`: nearest-neighbour graph, all ties.
    Nng,
    /// `emst`: a Euclidean minimum spanning tree.
    Emst,
    /// `urquhart`: Delaunay minus each triangle's strictly longest edge.
    Urquhart,
    /// `crust`: Amenta–Bern–Eppstein.
    Crust,
    /// `nn-crust`: Dey–Kumar.
    NnCrust,
    /// `conservative-crust`: Dey–Mehlhorn–Ramos (lune's reading).
    ConservativeCrust,
    /// `sig`: sphere-of-influence graph (Toussaint), closed disks.
    Sig,
}

impl GraphKind {
    /// Every kind without a parameter, in the contract's order.
    pub const SIMPLE: [GraphKind; 10] = [
        GraphKind::Delaunay,
        GraphKind::Gabriel,
        GraphKind::Rng,
        GraphKind::Nng,
        GraphKind::Emst,
        GraphKind::Urquhart,
        GraphKind::Crust,
        GraphKind::NnCrust,
        GraphKind::ConservativeCrust,
        GraphKind::Sig,
    ];
}

impl fmt::Display for GraphKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GraphKind::Delaunay => f.write_str("delaunay"),
            GraphKind::Gabriel => f.write_str("gabriel"),
            GraphKind::Rng => f.write_str("rng"),
            GraphKind::BetaLune(b) => write!(f, "beta={b}"),
            GraphKind::BetaCircle(b) => write!(f, "beta-circle={b}"),
            GraphKind::Nng => f.write_str("nng"),
            GraphKind::Emst => f.write_str("emst"),
            GraphKind::Urquhart => f.write_str("urquhart"),
            GraphKind::Crust => f.write_str("crust"),
            GraphKind::NnCrust => f.write_str("nn-crust"),
            GraphKind::ConservativeCrust => f.write_str("conservative-crust"),
            GraphKind::Sig => f.write_str("sig"),
        }
    }
}

fn parse_beta(s: &str) -> Result<f64, GraphError> {
    let b: f64 = s
        .trim()
        .parse()
        .map_err(|_| GraphError::UnknownKind(format!("beta={s}")))?;
    if (1.0..=lune_predicates::domain::MAX_BETA).contains(&b) {
        Ok(b)
    } else {
        Err(GraphError::InvalidBeta(b))
    }
}

impl FromStr for GraphKind {
    type Err = GraphError;

    /// Parse a contract name: `delaunay | gabriel | rng | beta=B |
    /// beta-circle=B | nng | emst | urquhart | crust | nn-crust |
    /// conservative-crust | sig`. `B` must be a number `>= 1` (NaN, infinity and
    /// values below 1 are [`GraphError::InvalidBeta`]; a non-number is
    /// [`GraphError::UnknownKind`]).
    fn from_str(s: &str) -> Result<Self, GraphError> {
        if let Some(b) = s.strip_prefix("beta-circle=") {
            return Ok(GraphKind::BetaCircle(parse_beta(b)?));
        }
        if let Some(b) = s.strip_prefix("beta=") {
            return Ok(GraphKind::BetaLune(parse_beta(b)?));
        }
        Ok(match s {
            "delaunay" => GraphKind::Delaunay,
            "gabriel" => GraphKind::Gabriel,
            "rng" => GraphKind::Rng,
            "nng" => GraphKind::Nng,
            "emst" => GraphKind::Emst,
            "urquhart" => GraphKind::Urquhart,
            "crust" => GraphKind::Crust,
            "nn-crust" => GraphKind::NnCrust,
            "conservative-crust" => GraphKind::ConservativeCrust,
            "sig" => GraphKind::Sig,
            _ => return Err(GraphError::UnknownKind(s.to_string())),
        })
    }
}

/// Build the graph `kind` from the triangulation `t`.
///
/// # Errors
/// [`GraphError::InvalidBeta`] for a bad beta; the crust's errors
/// ([`crate::crust`]).
///
/// # Example
/// ```
/// use lune_delaunay::{triangulate, Algorithm, Point};
/// use lune_graphs::{build, GraphKind};
/// let pts = [Point::new(0., 0.), Point::new(2., 0.), Point::new(1., 1.)];
/// let t = triangulate(&pts, Algorithm::default())?;
/// let g = build("beta=2".parse::<GraphKind>()?, &t)?;
/// assert_eq!(g, build(GraphKind::Rng, &t)?);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn build(kind: GraphKind, t: &Triangulation) -> Result<Graph, GraphError> {
    Ok(match kind {
        GraphKind::Delaunay => crate::delaunay(t),
        GraphKind::Gabriel => crate::gabriel(t),
        GraphKind::Rng => crate::rng(t),
        GraphKind::BetaLune(b) => crate::beta_skeleton(t, b)?,
        GraphKind::BetaCircle(b) => crate::beta_circle_skeleton(t, b)?,
        GraphKind::Nng => crate::nng(t),
        GraphKind::Emst => crate::emst(t),
        GraphKind::Urquhart => crate::urquhart(t),
        GraphKind::Crust => crate::crust(t)?,
        GraphKind::NnCrust => crate::nn_crust(t),
        GraphKind::ConservativeCrust => crate::conservative_crust(t),
        GraphKind::Sig => crate::sig(t),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_every_contract_name_and_round_trips() {
        for k in GraphKind::SIMPLE {
            assert_eq!(k.to_string().parse::<GraphKind>().unwrap(), k);
        }
        assert_eq!(
            "beta=1.7".parse::<GraphKind>().unwrap(),
            GraphKind::BetaLune(1.7)
        );
        assert_eq!(
            "beta-circle=1".parse::<GraphKind>().unwrap(),
            GraphKind::BetaCircle(1.0)
        );
        assert_eq!("beta=2".parse::<GraphKind>().unwrap().to_string(), "beta=2");
    }

    #[test]
    fn rejects_bad_beta_and_unknown_names() {
        for s in [
            "beta=0.99",
            "beta=NaN",
            "beta=nan",
            "beta=inf",
            "beta=-1",
            "beta-circle=0",
        ] {
            assert!(
                matches!(s.parse::<GraphKind>(), Err(GraphError::InvalidBeta(_))),
                "{s}"
            );
        }
        for s in ["beta=", "beta=x", "Gabriel", "cr", "", "rng "] {
            assert!(
                matches!(s.parse::<GraphKind>(), Err(GraphError::UnknownKind(_))),
                "{s}"
            );
        }
    }
}
