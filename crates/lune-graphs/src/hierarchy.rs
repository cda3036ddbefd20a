//! The hierarchy certificate: NNG ⊆ EMST ⊆ RNG ⊆ Gabriel ⊆ Delaunay, and the
//! other inclusions, checked on one triangulation.

use crate::engine::rings::Rings;
use crate::nng::nearest;
use crate::{Graph, GraphError};
use lune_delaunay::Triangulation;

/// One inclusion `sub ⊆ sup`, checked.
#[derive(Clone, Debug, PartialEq)]
pub struct Inclusion {
    /// Name of the smaller graph (a contract kind name).
    pub sub: String,
    /// Name of the larger graph.
    pub sup: String,
    /// The edges of `sub` missing from `sup` (empty iff the inclusion holds).
    pub missing: Vec<(u32, u32)>,
    /// `true` if the inclusion is a theorem for every input (so a non-empty
    /// `missing` is a bug); `false` if ties may break it (NNG ⊆ EMST).
    pub theorem: bool,
    /// `true` if every missing edge is explained by ties (for NNG ⊆ EMST:
    /// neither end point is the UNIQUE nearest neighbour of the other).
    /// Always `true` when the inclusion holds.
    pub explained_by_ties: bool,
}

impl Inclusion {
    /// `sub ⊆ sup` holds on this input.
    pub fn holds(&self) -> bool {
        self.missing.is_empty()
    }
}

/// Every checked inclusion on one triangulation.
#[derive(Clone, Debug, PartialEq)]
pub struct Certificate {
    /// The inclusions, smallest graphs first.
    pub inclusions: Vec<Inclusion>,
}

impl Certificate {
    /// `true` if every inclusion holds, or fails only where ties allow it.
    /// `false` means a bug (a theorem failed).
    pub fn is_valid(&self) -> bool {
        self.inclusions
            .iter()
            .all(|i| i.holds() || (!i.theorem && i.explained_by_ties))
    }
}

/// Check the neighbourhood-graph hierarchy on `t`.
///
/// # The inclusions, and when they hold
/// - `nng ⊆ emst`: an NNG edge `pq` where `q` is the UNIQUE nearest
///   neighbour of `p` (or `p` of `q`) is the unique lightest edge leaving
///   `{p}`, so it is in EVERY MST; hence the inclusion holds when every point
///   has a unique nearest neighbour. Otherwise an NNG edge may be left out
///   (a square: NNG = 4 sides, an EMST has 3; or `(-5,0), (-3,-4), (-1,-2)`,
///   where `(-5,0)` has two nearest neighbours). Reported with
///   `theorem = false`, and `explained_by_ties` checks that every missing
///   edge is of that kind.
/// - `nng ⊆ rng`: always, all ties kept (a witness `r` for `pn` would be
///   strictly closer to `p` than `n`).
/// - `emst ⊆ rng`: always, for ANY MST (an edge `pq` with `r` in its open lune
///   can be replaced by `pr` or `qr`, strictly shorter, across the cut).
/// - `rng ⊆ gabriel ⊆ delaunay`: always (a point in the closed diametral disk
///   is in the open lune; a Gabriel edge has an empty circle with nothing on it).
/// - `rng ⊆ urquhart ⊆ delaunay`: always with lune's tie rule (only a strictly
///   longest edge is removed).
/// - `beta=3 ⊆ rng = beta=2 ⊆ beta=1.5 ⊆ gabriel ⊆ beta=1`: the lune-based
///   region grows with beta (monotone), and the open-disk Gabriel graph
///   contains the closed-disk one.
/// - `beta-circle=1.5 ⊆ beta=1.5`: the circle-based region contains the
///   lune-based one for the same beta.
/// - `nn-crust ⊆ delaunay`, `conservative-crust ⊆ gabriel`.
///
/// # Errors
/// Never for valid triangulations (the beta values are fixed and valid);
/// the `Result` mirrors [`crate::beta_skeleton`].
///
/// # Complexity
/// The cost of building every graph above, O(n log n).
pub fn hierarchy(t: &Triangulation) -> Result<Certificate, GraphError> {
    let crate::ProximityGraphs {
        nng,
        emst,
        rng,
        gabriel: gab,
    } = crate::proximity_graphs(t);
    let del = crate::delaunay(t);
    let urq = crate::urquhart(t);
    let b1 = crate::beta_skeleton(t, 1.0)?;
    let b15 = crate::beta_skeleton(t, 1.5)?;
    let b3 = crate::beta_skeleton(t, 3.0)?;
    let c15 = crate::beta_circle_skeleton(t, 1.5)?;
    let nnc = crate::nn_crust(t);
    let cc = crate::conservative_crust(t);

    // The unique nearest neighbour of each point, if it has exactly one.
    let m = Rings::new(t);
    let mut unique = vec![None; t.points().len()];
    let mut buf = Vec::new();
    for p in 0..m.n() as u32 {
        nearest(&m, p, &mut buf);
        if buf.len() == 1 {
            unique[m.global[p as usize] as usize] = Some(m.global[buf[0] as usize]);
        }
    }

    let inc = |sub: &str, a: &Graph, sup: &str, b: &Graph, theorem: bool| {
        let missing = a.edges_not_in(b);
        let explained_by_ties = missing
            .iter()
            .all(|&(i, j)| unique[i as usize] != Some(j) && unique[j as usize] != Some(i));
        Inclusion {
            sub: sub.into(),
            sup: sup.into(),
            missing,
            theorem,
            explained_by_ties,
        }
    };
    Ok(Certificate {
        inclusions: vec![
            inc("nng", &nng, "emst", &emst, false),
            inc("nng", &nng, "rng", &rng, true),
            inc("emst", &emst, "rng", &rng, true),
            inc("rng", &rng, "gabriel", &gab, true),
            inc("gabriel", &gab, "delaunay", &del, true),
            inc("rng", &rng, "urquhart", &urq, true),
            inc("urquhart", &urq, "delaunay", &del, true),
            inc("beta=3", &b3, "rng", &rng, true),
            inc("rng", &rng, "beta=1.5", &b15, true),
            inc("beta=1.5", &b15, "gabriel", &gab, true),
            inc("gabriel", &gab, "beta=1", &b1, true),
            inc("beta-circle=1.5", &c15, "beta=1.5", &b15, true),
            inc("nn-crust", &nnc, "delaunay", &del, true),
            inc("conservative-crust", &cc, "gabriel", &gab, true),
        ],
    })
}
