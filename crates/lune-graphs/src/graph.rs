//! The one graph type every algorithm returns, and what researchers read off it.

use lune_predicates::Point;

/// An undirected simple graph over the INPUT indices of a point set.
///
/// Edges are `(i, j)` pairs with `i < j`, sorted, without repeats. A
/// duplicate point (an input index that is not the first occurrence of its
/// coordinates) is in no edge, and is not a vertex: [`Graph::components`],
/// [`Graph::degree_histogram`] and [`Graph::num_vertices`] count distinct
/// points only.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Graph {
    /// `is_vertex[i]`: input index `i` is the first occurrence of its point.
    is_vertex: Vec<bool>,
    edges: Vec<(u32, u32)>,
}

/// Adjacency lists of a [`Graph`] in compressed form (built on demand).
#[derive(Clone, Debug)]
pub struct Adjacency {
    offsets: Vec<u32>,
    targets: Vec<u32>,
}

impl Adjacency {
    /// The neighbours of input index `v`, increasing.
    #[inline]
    pub fn neighbors(&self, v: usize) -> &[u32] {
        &self.targets[self.offsets[v] as usize..self.offsets[v + 1] as usize]
    }

    /// The degree of input index `v`.
    #[inline]
    pub fn degree(&self, v: usize) -> usize {
        (self.offsets[v + 1] - self.offsets[v]) as usize
    }
}

/// Why [`Graph::new`] or [`Graph::with_vertices`] refused an edge list.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EdgeError {
    /// An end is not below the number of points.
    OutOfRange {
        /// The edge as given.
        edge: (u32, u32),
        /// The number of points.
        num_points: usize,
    },
    /// Both ends are the same point.
    Loop {
        /// The index of the loop.
        vertex: u32,
    },
    /// An end is not a vertex (a duplicate point).
    NotAVertex {
        /// The edge as given.
        edge: (u32, u32),
    },
}

impl core::fmt::Display for EdgeError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match *self {
            EdgeError::OutOfRange { edge, num_points } => write!(
                f,
                "edge [{}, {}] names a point outside 0..{num_points}",
                edge.0, edge.1
            ),
            EdgeError::Loop { vertex } => write!(f, "edge [{vertex}, {vertex}] is a loop"),
            EdgeError::NotAVertex { edge } => write!(
                f,
                "edge [{}, {}] touches a duplicate point, which is not a vertex",
                edge.0, edge.1
            ),
        }
    }
}

impl std::error::Error for EdgeError {}

/// What researchers read off a graph's structure: [`Graph::stats`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GraphStats {
    /// Distinct points (the vertices).
    pub vertices: usize,
    /// Edges.
    pub edges: usize,
    /// Connected components over the vertices (an isolated vertex is one).
    pub components: usize,
    /// Vertices without an edge.
    pub isolated: usize,
    /// The largest degree (0 without edges).
    pub max_degree: usize,
}

impl GraphStats {
    /// Components that have at least one edge (`components - isolated`).
    pub fn components_with_edges(&self) -> usize {
        self.components - self.isolated
    }
}

impl Graph {
    /// A graph over `num_points` points, every one a vertex, from any list
    /// of edges: each pair is normalised to `i < j`, sorted and
    /// deduplicated. This is how a method outside this crate (CR, `curve`,
    /// a file of edges) builds its [`Graph`].
    ///
    /// # Errors
    /// [`EdgeError`] for an end out of range or a loop.
    ///
    /// # Example
    /// ```
    /// let g = lune_graphs::Graph::new(3, [(2, 0), (0, 1), (1, 0)])?;
    /// assert_eq!(g.edges(), &[(0, 1), (0, 2)]);
    /// assert!(lune_graphs::Graph::new(2, [(0, 2)]).is_err());
    /// # Ok::<(), lune_graphs::EdgeError>(())
    /// ```
    pub fn new(
        num_points: usize,
        edges: impl IntoIterator<Item = (u32, u32)>,
    ) -> Result<Graph, EdgeError> {
        Graph::with_vertices(vec![true; num_points], edges)
    }

    /// A graph over the points of triangulation `t` (its vertices: the first
    /// occurrence of each point), from any list of edges over input indices,
    /// normalised as in [`Graph::new`].
    ///
    /// # Errors
    /// [`EdgeError`] for an end out of range, a loop, or a duplicate point.
    pub fn on(
        t: &lune_delaunay::Triangulation,
        edges: impl IntoIterator<Item = (u32, u32)>,
    ) -> Result<Graph, EdgeError> {
        let mut is_vertex = vec![false; t.points().len()];
        for v in t.vertices() {
            is_vertex[v.index()] = true;
        }
        Graph::with_vertices(is_vertex, edges)
    }

    /// A graph over `is_vertex.len()` points of which those with
    /// `is_vertex[i]` are vertices (the others are duplicates), from any
    /// list of edges, normalised as in [`Graph::new`].
    ///
    /// # Errors
    /// [`EdgeError`] for an end out of range, a loop, or an end that is not
    /// a vertex.
    pub fn with_vertices(
        is_vertex: Vec<bool>,
        edges: impl IntoIterator<Item = (u32, u32)>,
    ) -> Result<Graph, EdgeError> {
        let n = is_vertex.len();
        let edges: Vec<(u32, u32)> = edges.into_iter().collect();
        for &(i, j) in &edges {
            if i as usize >= n || j as usize >= n {
                return Err(EdgeError::OutOfRange {
                    edge: (i, j),
                    num_points: n,
                });
            }
            if i == j {
                return Err(EdgeError::Loop { vertex: i });
            }
            if !is_vertex[i as usize] || !is_vertex[j as usize] {
                return Err(EdgeError::NotAVertex { edge: (i, j) });
            }
        }
        Ok(Graph::from_edges(is_vertex, edges))
    }

    /// The subgraph of the edges for which `keep(k, edge)` holds, `k` being
    /// the edge's position in [`Graph::edges`]. O(E).
    pub fn filter(&self, mut keep: impl FnMut(usize, (u32, u32)) -> bool) -> Graph {
        let edges = self
            .edges
            .iter()
            .enumerate()
            .filter(|&(k, &e)| keep(k, e))
            .map(|(_, &e)| e)
            .collect();
        Graph {
            is_vertex: self.is_vertex.clone(),
            edges,
        }
    }

    /// A graph from any list of edges over `is_vertex.len()` input indices:
    /// each pair is normalised to `i < j`, sorted and deduplicated.
    ///
    /// # Panics
    /// Debug builds assert that no edge is a loop or touches a non-vertex.
    pub(crate) fn from_edges(is_vertex: Vec<bool>, edges: Vec<(u32, u32)>) -> Graph {
        let edges = sort_dedup(is_vertex.len(), edges);
        debug_assert!(
            edges
                .iter()
                .all(|&(i, j)| i < j && is_vertex[i as usize] && is_vertex[j as usize]),
            "graph invariant: edges join two distinct vertices (no loops, no duplicates)"
        );
        Graph { is_vertex, edges }
    }

    /// Number of input points (duplicates included): the index range.
    #[inline]
    pub fn num_points(&self) -> usize {
        self.is_vertex.len()
    }

    /// Number of distinct points (the vertices).
    pub fn num_vertices(&self) -> usize {
        self.is_vertex.iter().filter(|&&b| b).count()
    }

    /// A graph from edges already in the invariant's form: `(i < j)`,
    /// strictly increasing. Debug builds check it.
    pub(crate) fn from_sorted(is_vertex: Vec<bool>, edges: Vec<(u32, u32)>) -> Graph {
        debug_assert!(
            edges.windows(2).all(|w| w[0] < w[1])
                && edges
                    .iter()
                    .all(|&(i, j)| i < j && is_vertex[i as usize] && is_vertex[j as usize]),
            "graph invariant: sorted (i < j) edges between distinct vertices, no repeats"
        );
        Graph { is_vertex, edges }
    }

    /// `true` if input index `i` is a vertex (the first occurrence of its point).
    #[inline]
    pub fn is_vertex(&self, i: usize) -> bool {
        self.is_vertex[i]
    }

    /// The edges: `(i, j)` with `i < j`, sorted, no repeats.
    #[inline]
    pub fn edges(&self) -> &[(u32, u32)] {
        &self.edges
    }

    /// Number of edges.
    #[inline]
    pub fn len(&self) -> usize {
        self.edges.len()
    }

    /// `true` if there are no edges.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.edges.is_empty()
    }

    /// `true` if `{i, j}` is an edge. O(log E).
    pub fn contains(&self, i: u32, j: u32) -> bool {
        let e = if i < j { (i, j) } else { (j, i) };
        self.edges.binary_search(&e).is_ok()
    }

    /// The sum of the Euclidean edge lengths, in `f64`.
    ///
    /// *Inexact*: each length is a rounded square root and the sum is
    /// rounded (a statistic, never used for a decision). `points` are the
    /// input points the graph was built on.
    pub fn total_length(&self, points: &[Point]) -> f64 {
        self.edges
            .iter()
            .map(|&(i, j)| {
                let (a, b) = (points[i as usize], points[j as usize]);
                (b.x - a.x).hypot(b.y - a.y)
            })
            .sum()
    }

    /// Vertices, edges, components, isolated vertices and the largest
    /// degree, in O((n + E) α(n)). ([`Graph::total_length`] needs the points.)
    pub fn stats(&self) -> GraphStats {
        let degrees = self.degrees();
        let isolated = (0..self.num_points())
            .filter(|&i| self.is_vertex[i] && degrees[i] == 0)
            .count();
        GraphStats {
            vertices: self.num_vertices(),
            edges: self.len(),
            components: self.components(),
            isolated,
            max_degree: degrees.into_iter().max().unwrap_or(0) as usize,
        }
    }

    /// The degree of every input index (0 for duplicates).
    pub fn degrees(&self) -> Vec<u32> {
        let mut d = vec![0u32; self.num_points()];
        for &(i, j) in &self.edges {
            d[i as usize] += 1;
            d[j as usize] += 1;
        }
        d
    }

    /// The largest degree (0 for a graph without edges).
    pub fn max_degree(&self) -> usize {
        self.degrees().into_iter().max().unwrap_or(0) as usize
    }

    /// `h[k]` = number of distinct points of degree `k`, for `k` up to the
    /// maximum degree (empty if there is no point).
    pub fn degree_histogram(&self) -> Vec<usize> {
        let d = self.degrees();
        let mut h = vec![0usize; self.max_degree() + 1];
        for (i, &k) in d.iter().enumerate() {
            if self.is_vertex[i] {
                h[k as usize] += 1;
            }
        }
        if self.num_vertices() == 0 {
            h.clear();
        }
        h
    }

    /// Number of connected components over the distinct points (an isolated
    /// point is a component). Union–find, O((n + E) α(n)).
    pub fn components(&self) -> usize {
        let mut uf = crate::unionfind::UnionFind::new(self.num_points());
        let joins = self.edges.iter().filter(|&&(i, j)| uf.union(i, j)).count();
        self.num_vertices() - joins
    }

    /// Per input index: the component label (the smallest input index in
    /// its component), `None` for duplicates.
    pub fn component_labels(&self) -> Vec<Option<u32>> {
        let n = self.num_points();
        let mut uf = crate::unionfind::UnionFind::new(n);
        for &(i, j) in &self.edges {
            uf.union(i, j);
        }
        let mut min_of_root = vec![u32::MAX; n];
        for i in 0..n as u32 {
            if self.is_vertex[i as usize] {
                let r = uf.find(i) as usize;
                min_of_root[r] = min_of_root[r].min(i);
            }
        }
        (0..n as u32)
            .map(|i| self.is_vertex[i as usize].then(|| min_of_root[uf.find(i) as usize]))
            .collect()
    }

    /// `true` if every edge of `self` is an edge of `other`. O(E + E').
    pub fn is_subgraph_of(&self, other: &Graph) -> bool {
        self.edges_not_in(other).is_empty()
    }

    /// The edges of `self` that are not edges of `other`, sorted. O(E + E').
    pub fn edges_not_in(&self, other: &Graph) -> Vec<(u32, u32)> {
        let mut out = Vec::new();
        let mut k = 0;
        for &e in &self.edges {
            while k < other.edges.len() && other.edges[k] < e {
                k += 1;
            }
            if k >= other.edges.len() || other.edges[k] != e {
                out.push(e);
            }
        }
        out
    }

    /// Adjacency lists (neighbours increasing), built in O(n + E).
    pub fn adjacency(&self) -> Adjacency {
        let n = self.num_points();
        let mut offsets = vec![0u32; n + 1];
        for &(i, j) in &self.edges {
            offsets[i as usize + 1] += 1;
            offsets[j as usize + 1] += 1;
        }
        for v in 0..n {
            offsets[v + 1] += offsets[v];
        }
        // Edges are sorted by (i, j): for a vertex v, first every lower
        // neighbour (edges (i, v), i increasing), then every higher one
        // (edges (v, j), j increasing).
        let mut lists: Vec<u32> = vec![0; 2 * self.edges.len()];
        let mut pos = offsets.clone();
        for &(i, j) in &self.edges {
            // lower neighbour i of j, in increasing i order
            lists[pos[j as usize] as usize] = i;
            pos[j as usize] += 1;
        }
        for &(i, j) in &self.edges {
            lists[pos[i as usize] as usize] = j;
            pos[i as usize] += 1;
        }
        Adjacency {
            offsets,
            targets: lists,
        }
    }
}

/// Normalise to `i < j`, sort and deduplicate, by a counting sort on `i`
/// (O(n + E); each bucket holds a handful of entries and is sorted in place).
fn sort_dedup(n: usize, edges: Vec<(u32, u32)>) -> Vec<(u32, u32)> {
    let mut start = vec![0u32; n + 1];
    for &(a, b) in &edges {
        start[a.min(b) as usize + 1] += 1;
    }
    for v in 0..n {
        start[v + 1] += start[v];
    }
    let mut fill = start.clone();
    let mut js = vec![0u32; edges.len()];
    for &(a, b) in &edges {
        let i = a.min(b) as usize;
        js[fill[i] as usize] = a.max(b);
        fill[i] += 1;
    }
    drop(edges);
    let mut out = Vec::with_capacity(js.len());
    for i in 0..n {
        let bucket = &mut js[start[i] as usize..start[i + 1] as usize];
        bucket.sort_unstable();
        let mut last = None;
        for &j in bucket.iter() {
            if last != Some(j) {
                out.push((i as u32, j));
                last = Some(j);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn g(n: usize, e: &[(u32, u32)]) -> Graph {
        Graph::from_edges(vec![true; n], e.to_vec())
    }

    #[test]
    fn normalises_sorts_and_dedups() {
        let x = g(4, &[(3, 1), (0, 2), (1, 3), (2, 0)]);
        assert_eq!(x.edges(), &[(0, 2), (1, 3)]);
        assert_eq!(x.len(), 2);
        assert!(x.contains(3, 1));
        assert!(!x.contains(0, 1));
    }

    #[test]
    fn stats_of_a_path_and_an_isolated_point() {
        let x = g(4, &[(0, 1), (1, 2)]);
        assert_eq!(x.degrees(), vec![1, 2, 1, 0]);
        assert_eq!(x.max_degree(), 2);
        assert_eq!(x.degree_histogram(), vec![1, 2, 1]);
        assert_eq!(x.components(), 2);
        assert_eq!(
            x.component_labels(),
            vec![Some(0), Some(0), Some(0), Some(3)]
        );
        let pts = [
            Point::new(0., 0.),
            Point::new(3., 4.),
            Point::new(3., 5.),
            Point::new(9., 9.),
        ];
        assert_eq!(x.total_length(&pts), 6.0);
    }

    #[test]
    fn duplicates_are_not_vertices() {
        let x = Graph::from_edges(vec![true, true, false], vec![(0, 1)]);
        assert_eq!(x.num_vertices(), 2);
        assert_eq!(x.components(), 1);
        assert_eq!(x.degree_histogram(), vec![0, 2]);
        assert_eq!(x.component_labels()[2], None);
    }

    #[test]
    fn subgraph_and_difference() {
        let a = g(4, &[(0, 1), (2, 3)]);
        let b = g(4, &[(0, 1), (1, 2), (2, 3)]);
        assert!(a.is_subgraph_of(&b));
        assert!(!b.is_subgraph_of(&a));
        assert_eq!(b.edges_not_in(&a), vec![(1, 2)]);
    }

    #[test]
    fn adjacency_lists_are_increasing() {
        let x = g(5, &[(0, 4), (1, 4), (2, 4), (3, 4), (0, 1)]);
        let adj = x.adjacency();
        assert_eq!(adj.neighbors(4), &[0, 1, 2, 3]);
        assert_eq!(adj.neighbors(0), &[1, 4]);
        assert_eq!(adj.neighbors(1), &[0, 4]);
        assert_eq!(adj.degree(2), 1);
    }

    #[test]
    fn new_validates_and_normalises() {
        assert_eq!(
            Graph::new(3, [(2, 1), (1, 2), (0, 2)]).unwrap().edges(),
            &[(0, 2), (1, 2)]
        );
        assert_eq!(
            Graph::new(2, [(0, 2)]),
            Err(EdgeError::OutOfRange {
                edge: (0, 2),
                num_points: 2
            })
        );
        assert_eq!(Graph::new(2, [(1, 1)]), Err(EdgeError::Loop { vertex: 1 }));
        assert_eq!(
            Graph::with_vertices(vec![true, false], [(0, 1)]),
            Err(EdgeError::NotAVertex { edge: (0, 1) })
        );
    }

    #[test]
    fn stats_count_isolated_vertices_and_components() {
        let x = Graph::with_vertices(vec![true, true, true, false, true], [(0, 1)]).unwrap();
        let s = x.stats();
        assert_eq!(
            s,
            GraphStats {
                vertices: 4,
                edges: 1,
                components: 3,
                isolated: 2,
                max_degree: 1,
            }
        );
        assert_eq!(s.components_with_edges(), 1);
    }

    #[test]
    fn empty_graph() {
        let x = g(0, &[]);
        assert!(x.is_empty());
        assert_eq!(x.components(), 0);
        assert!(x.degree_histogram().is_empty());
        assert_eq!(x.max_degree(), 0);
    }
}
