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

impl Graph {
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
        let labels = self.component_labels();
        let mut seen = vec![false; self.num_points()];
        let mut count = 0;
        for l in labels.into_iter().flatten() {
            if !seen[l as usize] {
                seen[l as usize] = true;
                count += 1;
            }
        }
        count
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
    fn empty_graph() {
        let x = g(0, &[]);
        assert!(x.is_empty());
        assert_eq!(x.components(), 0);
        assert!(x.degree_histogram().is_empty());
        assert_eq!(x.max_degree(), 0);
    }
}
