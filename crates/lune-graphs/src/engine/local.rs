//! The local test on a Delaunay edge's apexes shared by every substrate: the
//! Gabriel test, which the Gabriel graph, the chunked scan (RNG, EMST, the
//! proximity graphs) and the graphs on [`super::rings`] (the beta-skeletons'
//! filter, the conservative crust) all start from.

use lune_predicates::{diametral_side, DiskSide, Point};

/// The Gabriel test of a DELAUNAY edge `ab`, given the apexes of its (at most
/// two) triangles (none on a side of the outer face; read lazily, so a
/// rejected first apex spares the second one's load): every apex strictly
/// outside the closed diametral disk of `ab`. By the lemma of [`crate::gabriel()`] this
/// is the whole Gabriel test of a Delaunay edge, used by every graph that
/// starts from the Gabriel edges (Gabriel, RNG, EMST, beta = 1 and the
/// beta-skeletons' filter, the conservative crust). Exact ([`diametral_side`]).
#[inline]
pub(crate) fn gabriel_edge(pa: Point, pb: Point, apexes: impl IntoIterator<Item = Point>) -> bool {
    apexes
        .into_iter()
        .all(|c| diametral_side(pa, pb, c) == DiskSide::Outside)
}
