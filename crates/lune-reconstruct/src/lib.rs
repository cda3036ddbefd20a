//! Curve reconstruction for lune: the thesis's CR and CRWN, and lune's own
//! `curve` and `curve-noisy`. Samplers, noise models and metrics are in
//! `lune-workbench`; file formats in `lune-io`.
//!
//! See `docs/reconstruction.md` for the algorithms step by step, each choice
//! the thesis leaves open, and measured results.
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![deny(rustdoc::broken_intra_doc_links)]

pub mod closing;
pub mod corners;
pub mod cr;
pub mod crwn;
pub mod curve;
mod smooth;
mod tips;

pub use cr::{cr, cr_points, CrError, CrOutput, DeletedEdge, HullPolicy};
pub use crwn::{
    crwn, crwn_filter, crwn_on, CrwnError, CrwnOutput, CrwnParams, Filtered, PruneCircle,
};
pub use curve::{curve, curve_noisy, curve_noisy_on, curve_points, CurveError};

/// An undirected edge between two point indices, `i < j` (inside the algorithms).
pub(crate) type Edge = (usize, usize);

/// A reconstruction over new points (`curve-noisy`): the points and the
/// [`Graph`](lune_graphs::Graph) over their indices.
#[derive(Clone, Debug, PartialEq)]
pub struct Reconstruction {
    /// The new points.
    pub points: Vec<lune_predicates::Point>,
    /// The edges over `points`.
    pub graph: lune_graphs::Graph,
}

impl Default for Reconstruction {
    fn default() -> Self {
        Reconstruction {
            points: Vec::new(),
            graph: lune_graphs::Graph::new(0, []).expect("the empty graph"),
        }
    }
}
