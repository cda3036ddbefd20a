//! The complete witness search shared by the RNG, the beta-skeletons and the
//! conservative crust: a graph search in the Delaunay triangulation from a
//! site `a` over the sites inside an open disk centred at `a` (for the
//! conservative crust: centred at the edge's midpoint, see its docs).
//!
//! # Why it is complete (greedy-routing lemma)
//! Let `x` be any point and `v` a site that is not a nearest site of `x`.
//! Then `v` has a Delaunay neighbour `w` with `|xw| < |xv|`.
//! *Proof.* `x` is not in the closed Voronoi cell of `v` (some site is
//! strictly nearer to `x`). The cell of `v` is the intersection of the
//! closed half-planes `{z : |zv| ≤ |zw|}` over the Delaunay neighbours `w` of
//! `v` (the neighbours in any Delaunay triangulation include every site whose
//! cell shares a Voronoi edge of positive length with `v`'s cell; extra
//! neighbours across zero-length Voronoi edges only add redundant
//! half-planes). So `x` violates one of them: `|xw| < |xv|`. ∎
//! (This is why greedy routing succeeds on Delaunay triangulations; Bose and
//! Morin, SIAM J. Comput. 33(4):937–951, 2004.)
//!
//! With `x = a` (a site, its own unique nearest site), every site `v ≠ a`
//! with `|av| < R` has a neighbour strictly nearer to `a`, hence also inside
//! the disk; repeating gives a path to `a` inside the disk. So the sites in
//! the open disk `B(a, R)` induce a CONNECTED subgraph of the triangulation
//! containing `a`, and a graph search from `a` that only enters sites with
//! `|av| < R` visits all of them. Any region contained in `B(a, R)` is thus
//! searched completely.
//!
//! # Cost
//! Linear in the number of sites inside the disk plus their degrees; for
//! uniform points and an edge of typical length, a handful of sites.

use crate::fused::{certainly_shorter, key};
use core::cmp::Ordering;
use lune_delaunay::{EdgeRef, Point, Triangulation};
use lune_predicates::compare_distance;

pub(crate) struct DiskSearch {
    mark: Vec<u32>,
    stamp: u32,
    stack: Vec<u32>,
    edges: Vec<EdgeRef>,
    /// The sites seen by the current [`DiskSearch::lune_has_site`], while
    /// there are few of them: an open-addressing set in L1 (entries
    /// `generation << 32 | site`, so no clearing between searches) instead of
    /// a random access into `mark`.
    seen: Box<[u64; SEEN_SLOTS]>,
    /// Generation of the current search in `seen` (never 0).
    generation: u64,
    /// Sites in `seen` for the current search.
    seen_len: usize,
    /// The current search outgrew `seen` and uses `mark` with `stamp`.
    big: bool,
}

/// Slots of the small set (a power of two); it holds up to half as many sites.
const SEEN_SLOTS: usize = 128;

impl DiskSearch {
    pub(crate) fn new(n: usize) -> Self {
        DiskSearch {
            mark: vec![0; n],
            stamp: 0,
            stack: Vec::new(),
            edges: Vec::new(),
            seen: Box::new([0; SEEN_SLOTS]),
            generation: 0,
            seen_len: 0,
            big: false,
        }
    }

    /// Mark `w` as seen by the current lune search; `false` if it already was.
    #[inline]
    fn first_visit(&mut self, w: u32) -> bool {
        if self.big {
            let m = &mut self.mark[w as usize];
            let fresh = *m != self.stamp;
            *m = self.stamp;
            return fresh;
        }
        let entry = self.generation << 32 | u64::from(w);
        // Fibonacci hashing of the site index, linear probing.
        let mut i = (w.wrapping_mul(0x9e37_79b9) >> 25) as usize;
        loop {
            let slot = &mut self.seen[i];
            if *slot == entry {
                return false;
            }
            if *slot >> 32 != self.generation {
                *slot = entry;
                break;
            }
            i = (i + 1) % SEEN_SLOTS;
        }
        self.seen_len += 1;
        if self.seen_len > SEEN_SLOTS / 2 {
            let stamp = self.next_stamp();
            for &x in self.seen.iter() {
                if x >> 32 == self.generation {
                    self.mark[(x & u64::from(u32::MAX)) as usize] = stamp;
                }
            }
            self.big = true;
        }
        true
    }

    /// Start a new search in `seen`.
    #[inline]
    fn clear_seen(&mut self) {
        self.generation += 1;
        self.seen_len = 0;
        self.big = false;
    }

    fn next_stamp(&mut self) -> u32 {
        self.stamp = self.stamp.wrapping_add(1);
        if self.stamp == 0 {
            self.mark.iter_mut().for_each(|x| *x = 0);
            self.stamp = 1;
        }
        self.stamp
    }

    /// Is some site strictly inside the open lune of the Delaunay edge
    /// `e = a → b`? Complete: the search visits every site of the open disk
    /// `B(a, |ab|)`, which contains the lune (module docs), walking the
    /// quad-edge rings directly: a site `w` reached through `v → w` is
    /// expanded by turning `onext` round `w → v`, so no ring needs a
    /// per-vertex entry point.
    pub(crate) fn lune_has_site(&mut self, t: &Triangulation, e: EdgeRef) -> bool {
        let pts = t.points();
        let (a, b) = (t.org(e).index(), t.dest(e).index());
        let (pa, pb) = (pts[a], pts[b]);
        self.clear_seen();
        // `b` is on the circle: not in the open disk, never a witness (and
        // an exact tie would cost the slow path).
        self.first_visit(a as u32);
        self.first_visit(b as u32);
        // |xw| < |ab|: the float keys decide when certain
        // ([`certainly_shorter`]), else the exact predicate.
        let kab = key(pa, pb);
        let closer = |x: Point, w: Point, y: Point| {
            let k = key(x, w);
            if certainly_shorter(k, kab) {
                true
            } else if certainly_shorter(kab, k) {
                false
            } else {
                compare_distance(x, w, y) == Ordering::Less
            }
        };
        self.edges.clear();
        self.edges.push(e);
        while let Some(first) = self.edges.pop() {
            let mut f = first;
            loop {
                let w = t.dest(f).index();
                if self.first_visit(w as u32) {
                    let pw = pts[w];
                    if closer(pa, pw, pb) {
                        // In B(a, |ab|); a witness iff also |bw| < |ab|.
                        if closer(pb, pw, pa) {
                            return true;
                        }
                        self.edges.push(f.sym());
                    }
                }
                f = t.onext(f);
                if f == first {
                    break;
                }
            }
        }
        false
    }

    /// Visit every site `v ≠ a` with `within(v)` reachable from `a` through
    /// such sites; stop and return `true` as soon as `f(v)` returns `true`.
    /// Complete for an open disk `B(x, R)` when `within` admits (a superset
    /// of) it and `a` is a nearest site of `x` from which every nearest site
    /// of `x` is reached inside the disk: `x = a` (module docs), or the
    /// midpoint of a Gabriel edge from one of its ends (the conservative
    /// crust).
    pub(crate) fn any<I: IntoIterator<Item = u32>>(
        &mut self,
        neighbors: impl Fn(u32) -> I,
        a: u32,
        mut within: impl FnMut(u32) -> bool,
        mut f: impl FnMut(u32) -> bool,
    ) -> bool {
        let stamp = self.next_stamp();
        self.stack.clear();
        self.mark[a as usize] = stamp;
        self.stack.push(a);
        while let Some(v) = self.stack.pop() {
            for w in neighbors(v) {
                if self.mark[w as usize] == stamp {
                    continue;
                }
                self.mark[w as usize] = stamp;
                if !within(w) {
                    continue;
                }
                if f(w) {
                    return true;
                }
                self.stack.push(w);
            }
        }
        false
    }
}
