//! Exact neighbourhood graphs from the Delaunay triangulation.
//!
//! ```text
//!   Triangulation (lune-delaunay)
//!        │  engine (see its docs):
//!        │    scan      one pass over the quad-edge, apexes through lnext
//!        │    chunked   the pass in chunks, keys and flags, Kruskal, one sort
//!        │    rings     ccw rings + left faces (CSR) in a coherent vertex order
//!        │    search    complete search of the sites in an open disk
//!        │    length    float keys, certified comparison, exact length order
//!        ├── delaunay        every edge
//!        ├── gabriel         local test on the ≤ 2 apexes
//!        ├── rng             Gabriel + Urquhart candidates, 60° certificate,
//!        │                   complete disk search
//!        ├── beta_skeleton   lune- and circle-based, beta >= 1
//!        ├── nng             edge scan, all ties
//!        ├── emst            Kruskal on Urquhart candidates, exact length order
//!        ├── urquhart        strictly longest edge of each triangle removed
//!        ├── sig             sphere of influence: nearest neighbours, then a
//!        │                   complete search of the closed disk B(p, 2 r_p)
//!        ├── crust           second triangulation with the Voronoi vertices
//!        ├── nn_crust        NN + half-neighbour edges
//!        ├── conservative_crust   Gabriel minus edges whose disk holds a Voronoi vertex
//!        ├── proximity       NNG, EMST, RNG, Gabriel in one scan
//!        └── hierarchy       NNG ⊆ EMST ⊆ RNG ⊆ Gabriel ⊆ Delaunay, checked
//! ```
//!
//! The method table that names these graphs for the front ends is
//! `lune-methods`; this crate has no list of names.
//!
//! Every graph is a [`Graph`]: sorted `(i < j)` edges over INPUT indices;
//! duplicate points (IEEE-equal coordinates) are merged into their first
//! occurrence and appear in no edge. The conventions (open or closed
//! regions, ties) are those of `docs/cli-contract.md`; each function's doc
//! states its own. `docs/graphs.md` has the definitions, the proofs and the
//! references in one place.
//!
//! # Exactness
//! Every combinatorial decision is an exact predicate of `lune-predicates`.
//! The only inexact values are constructions: the Voronoi vertices used by
//! [`crust`] and [`conservative_crust`], and [`Graph::total_length`].
//!
//! # Completeness of the witness searches
//! The RNG, the beta-skeletons and the conservative crust must know whether
//! ANY point lies in a region near an edge `pq`. lune never looks only at the
//! Delaunay neighbours of `p` and `q` (that shortcut is wrong: it misses
//! witnesses two steps away). It searches the triangulation from `p` over the
//! sites inside an open disk `B(p, R)` that contains the region. That search
//! is complete by the greedy-routing lemma: a site `v ≠ p` has a Delaunay
//! neighbour strictly closer to `p` (the Voronoi cell of `v` is cut out by
//! its Delaunay neighbours' half-planes, and `p` is outside it), so the sites
//! in `B(p, R)` induce a connected subgraph containing `p`. The conservative
//! crust searches a disk around the edge's midpoint instead, by the same
//! lemma (its nearest sites are the edge's two ends), and the RNG the disk
//! through `p` and `q` that holds an uncertified half-lune and its apex (the
//! sites of any open disk that contains a site are connected).
//!
//! # Example
//! ```
//! use lune_delaunay::{triangulate, Algorithm, Point};
//! let pts = [Point::new(0., 0.), Point::new(2., 0.), Point::new(1., 1.), Point::new(1., -3.)];
//! let t = triangulate(&pts, Algorithm::default())?;
//! let rng = lune_graphs::rng(&t);
//! assert!(rng.is_subgraph_of(&lune_graphs::gabriel(&t)));
//! assert!(lune_graphs::hierarchy(&t)?.is_valid());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]
#![deny(rustdoc::broken_intra_doc_links)]

mod beta_skeleton;
mod conservative_crust;
mod crust;
mod delaunay;
mod emst;
mod engine;
mod gabriel;
mod graph;
mod hierarchy;
mod nn_crust;
mod nng;
mod proximity;
mod rng;
mod sig;
mod unionfind;
mod urquhart;

pub use beta_skeleton::{beta_circle_skeleton, beta_skeleton};
pub use conservative_crust::conservative_crust;
pub use crust::crust;
pub use delaunay::delaunay;
pub use emst::emst;
pub use gabriel::gabriel;
pub use graph::{Adjacency, EdgeError, Graph, GraphStats};
pub use hierarchy::{hierarchy, Certificate, Inclusion};
pub use nn_crust::nn_crust;
pub use nng::nng;
pub use proximity::{proximity_graphs, ProximityGraphs};
pub use rng::rng;
pub use sig::sig;
pub use unionfind::UnionFind;
pub use urquhart::urquhart;

use core::fmt;

/// Why a graph cannot be built.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum GraphError {
    /// A beta below 1, NaN, infinite or above `MAX_BETA = 2^64`.
    InvalidBeta(f64),
    /// The crust's second triangulation refused its points (more than
    /// [`lune_delaunay::MAX_POINTS`]).
    Triangulation(lune_delaunay::TriangulationError),
}

impl fmt::Display for GraphError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            GraphError::InvalidBeta(b) => write!(f, "beta must be a number in [1, 2^64], got {b}"),
            GraphError::Triangulation(e) => write!(f, "crust triangulation failed: {e}"),
        }
    }
}

impl std::error::Error for GraphError {}

impl From<lune_delaunay::TriangulationError> for GraphError {
    fn from(e: lune_delaunay::TriangulationError) -> Self {
        GraphError::Triangulation(e)
    }
}
