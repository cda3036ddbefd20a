//! The engine under every graph: three ways of reading a triangulation, and
//! the searches and sorts the exact tests need. The graph modules (one per
//! graph) hold the definitions and the proofs; they reach the triangulation
//! only through one of these substrates.
//!
//! ```text
//!   Triangulation (lune-delaunay: quad-edge, input indices)
//!        │
//!        ├── scan      Scan: every Delaunay edge once, in quad order, with
//!        │             its two apexes (lnext); points by input index
//!        ├── chunked   the same pass in chunks of CHUNK edges (indices, then
//!        │             points, then tests); Gabriel edges with keys and
//!        │             RNG / URQ flags; Kruskal (+ NNG); one counting sort
//!        ├── rings     Rings: ccw neighbour rings + left faces (CSR), LOCAL
//!        │             vertex ids in a spatially coherent order
//!        ├── search    DiskSearch: every site inside an open disk, by a
//!        │             graph search from a site in it (complete)
//!        ├── length    squared-length keys, certified comparison, exact
//!        │             length order (radix + exact fix-up of near ties)
//!        ├── local     gabriel_edge: the one Gabriel test of a Delaunay edge
//!        │             on its two apexes
//!        └── par       scans in consecutive quad ranges, the output sort in
//!                      consecutive index ranges, on the triangulation's threads
//! ```
//!
//! # Which substrate for which graph
//! - [`scan::Scan`]: graphs decided per edge from the edge and its two apexes
//!   alone, built in one pass: Gabriel, NNG, Urquhart; and the Delaunay
//!   graph's edge list.
//! - [`chunked`]: the graphs that share the Gabriel edges and a length order:
//!   RNG, EMST, [`crate::proximity_graphs`].
//! - [`rings::Rings`]: graphs that walk round vertices or faces, or search
//!   beyond an edge's two triangles: the beta-skeletons, the conservative
//!   crust, the NN-crust, the hierarchy's certificates.
//! - [`search::DiskSearch`] (on the triangulation or on [`rings`]): the
//!   complete witness searches of the RNG, the beta-skeletons and the
//!   conservative crust.
//! - [`length`]: Kruskal's order, the RNG's and the searches' early exits.
//! - [`local::gabriel_edge`]: every graph that starts from the Gabriel edges,
//!   on whichever substrate it runs.
//!
//! # Invariants
//! - Every decision is an exact predicate of `lune-predicates`. A float key
//!   ([`length::key`]) decides only through [`length::certainly_shorter`],
//!   whose margin covers its rounding; otherwise the exact predicate is asked.
//! - [`scan`] and [`chunked`] report INPUT indices (the triangulation's
//!   vertex ids); [`rings::Rings`] works in LOCAL ids (`0..num_vertices`, the
//!   order in which vertices first appear in the quad-edge's edge array) and
//!   maps back to input indices in [`rings::Rings::graph`] (`global`).
//! - [`rings::Rings`]: slot `s` of vertex `a` is the directed edge
//!   `a → nbr[s]`; the slots of `a` run counter-clockwise, cyclically; the
//!   face left of slot `s` is `(a, nbr[s], nbr[next(a, s)])` or `NO_FACE`
//!   (the outer face). Duplicates have no ring; they are marked in `is_vertex`.
//! - The searches are complete by the greedy-routing lemma ([`search`]'s
//!   docs): the sites in an open disk that contains a site induce a connected
//!   subgraph of every Delaunay triangulation.
//!
//! # Costs
//! - [`scan::Scan`]: no allocation beyond the output; one pass over the
//!   quads, points read at input indices. The divide and conquer lays the
//!   quads out in spatially coherent order, so each point is fetched about once.
//! - Threads ([`par`]): the scans of [`scan`] (Gabriel, Urquhart, NNG, the
//!   Delaunay graph) and of [`chunked`] run in consecutive ranges of quads on
//!   [`Triangulation::threads`](lune_delaunay::Triangulation::threads)
//!   threads, the results chained in range order (the one-thread output);
//!   the output sort by the smaller end runs in consecutive ranges of input
//!   indices, chained likewise. Kruskal and the length order run on one
//!   thread. No output depends on the thread count.
//! - Vertex numbering: the scans read points at input indices, in quad
//!   order (which follows space). Renumbering the vertices in that order
//!   inside the engine (local ids, points copied, Kruskal on local ids with
//!   ties by input index) was built and measured (issue 18, cachegrind at
//!   10^6 uniform points): the local-id look-ups and the second point array
//!   cost more last-level misses than the coherent reads save (scan
//!   2.1 M → 4.3 M, Kruskal 1.5 M → 1.6 M), so it is not used; see
//!   `docs/performance.md`, "Graph engine: coherent ids".
//! - [`chunked`]: the same pass with the loads of a chunk issued together
//!   (independent loads in flight at once instead of one dependent miss after
//!   another); `O(E)` for the scan, the radix sorts and the counting sort,
//!   plus the exact fix-up of near-tied keys.
//! - [`rings::Rings`]: built once per graph in `O(n)` time, about
//!   `16 + 8 + 4·(2 + 2·deg)` bytes per vertex (points, ids, offsets, rings
//!   and faces); afterwards every ring walk reads consecutive memory.
//! - [`search::DiskSearch`]: linear in the sites inside the disk and their
//!   degrees; a handful for uniform points and an edge of typical length.

pub(crate) mod chunked;
pub(crate) mod length;
pub(crate) mod local;
pub(crate) mod par;
pub(crate) mod rings;
pub(crate) mod scan;
pub(crate) mod search;
