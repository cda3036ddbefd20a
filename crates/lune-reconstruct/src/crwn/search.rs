//! Step 4 of CRWN by branch and bound over pairs of 2-d tree nodes: the
//! definition's pair and rejected count in O(k) memory, for the circles the
//! hull path leaves (a circle in a cloud; a dense arc just outside the
//! previous circle, where Θ(k²) pairs are rejected).
//!
//! # What is decided, and why it is the definition
//! The candidate order (exact length, longest first; then the smaller sorted
//! pair) is a strict total order on the pairs, and the definition's answer is
//! its first *valid* pair `v` (midpoint, rounded as [`midpoint`] rounds it,
//! outside the previous circle); `rejected` is the number of pairs before
//! `v`, valid or not (all of them are invalid, `v` being the first valid one).
//! Both are computed on the pairs of [`FarTree`] nodes `(u, v)` (every pair
//! of points lies in exactly one leaf pair of the recursion), skipping a node
//! pair only on a proof about *every* pair in it:
//! - **Every pair invalid.** The rounded midpoint `0.5 · fl(a.x + b.x)` is
//!   nondecreasing in `a.x` and `b.x` (IEEE rounding is monotone, and so is
//!   the halving), so every pair of `u × v` has its rounded midpoint in the
//!   box whose corners are the rounded midpoints of the boxes' corners. The
//!   invalid set (the previous disk, closed or open) is convex, so the box is
//!   inside it when its four corners are (four exact predicates).
//! - **Every pair exactly shorter than a pair `w`.** The `f64` key of every
//!   pair is at most [`FarTree::reach`] of the boxes; [`surely_shorter`]
//!   (reach, key of `w`) makes every pair with a key up to the reach exactly
//!   shorter than `w` (its error bound grows with the key).
//! - **Every pair exactly longer than `w`** (for the count): the key of a
//!   pair is at least `fl(gx² + gy²)`, `gx`, `gy` the rounded gaps between
//!   the boxes (monotone rounding again), and [`surely_shorter`]`(key of w,
//!   that bound)` makes each of them exactly longer.
//!
//! Pairs that are not skipped are compared by the exact candidate order
//! (after the `f64` filter [`surely_shorter`]) and tested by the exact
//! validity predicate, as the definition does. So the result equals
//! [`first_valid_pair`](super::first_valid_pair)'s, on every input.
//!
//! # Cost
//! Memory O(k) (the tree; the recursion is O(log k) deep). Time: the node
//! pairs visited. On the adversarial arc, the long chords are skipped whole
//! (their midpoints are deep inside the previous circle) and so are the
//! pairs longer than the answer in the count; what is visited is the node
//! pairs near the two boundaries (valid/invalid, and the answer's length),
//! O(k) leaf pairs per boundary on a curve, measured O(k log k) in total
//! (`crwn_timing arc`). No worst-case bound below O(k²) is claimed: the count
//! is, for `k/2` points on each side, an offline count of the point pairs
//! farther apart than a given distance (see the module docs of
//! [`crwn`](super)), for which no near-linear algorithm is known.

use core::cmp::Ordering;

use lune_predicates::Point;

use super::{candidate_order, key, midpoint, pairs_of, surely_shorter, FarTree, Work};

/// The first valid pair of `inside` in the candidate order and the number of
/// pairs before it (all of them, `None`, when no pair is valid): the answer of
/// [`first_valid_pair`](super::first_valid_pair). `invalid` must be the
/// indicator of a convex set (the previous prune disk), and a pair is valid
/// when its [`midpoint`] is not in it.
pub(super) fn first_valid_by_search(
    points: &[Point],
    inside: &[usize],
    invalid: &impl Fn(Point) -> bool,
    work: &mut Work,
) -> (Option<(usize, usize)>, usize) {
    let tree = FarTree::new(points, inside);
    let mut s = Search {
        tree: &tree,
        invalid,
        best: None,
        work,
    };
    s.find(0, 0);
    match s.best {
        None => (None, pairs_of(inside.len())),
        Some(best) => {
            let before = s.count(0, 0, best);
            (Some((best.1, best.2)), before)
        }
    }
}

struct Search<'t, 'p, 'w, F> {
    tree: &'t FarTree<'p>,
    invalid: &'t F,
    /// The first valid pair found so far, in the candidate order: `(key bits, a, b)`, `a < b`.
    best: Option<(u64, usize, usize)>,
    work: &'w mut Work,
}

/// The node pairs to recurse into from `(u, v)` (as [`FarTree::far`]
/// splits: within a node its children's three pairs; else the larger
/// non-leaf side), at most four; `n` of them are set.
fn children(tree: &FarTree<'_>, u: usize, v: usize) -> ([(usize, usize); 3], usize) {
    let (ulo, uhi, _, uc) = tree.nodes[u];
    let (vlo, vhi, _, vc) = tree.nodes[v];
    let (u_leaf, v_leaf) = (uc[0] == usize::MAX, vc[0] == usize::MAX);
    if u == v {
        ([(uc[0], uc[0]), (uc[0], uc[1]), (uc[1], uc[1])], 3)
    } else if v_leaf || (!u_leaf && uhi - ulo >= vhi - vlo) {
        ([(uc[0], v), (uc[1], v), (0, 0)], 2)
    } else {
        ([(u, vc[0]), (u, vc[1]), (0, 0)], 2)
    }
}

/// A lower bound on the `f64` key of every pair between the boxes (exact:
/// rounding is monotone), `0` when they overlap on both axes.
fn gap_key(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    let gx = (b[0] - a[2]).max(a[0] - b[2]).max(0.0);
    let gy = (b[1] - a[3]).max(a[1] - b[3]).max(0.0);
    gx * gx + gy * gy
}

impl<F: Fn(Point) -> bool> Search<'_, '_, '_, F> {
    /// Is every pair of `u × v` invalid (its rounded midpoint's box inside
    /// the convex invalid set)?
    fn all_invalid(&self, a: &[f64; 4], b: &[f64; 4]) -> bool {
        let (x0, y0) = (0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]));
        let (x1, y1) = (0.5 * (a[2] + b[2]), 0.5 * (a[3] + b[3]));
        if ![x0, y0, x1, y1].iter().all(|c| c.is_finite()) {
            return false;
        }
        [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]
            .iter()
            .all(|&(x, y)| (self.invalid)(Point::new(x, y)))
    }

    /// Does the pair `(a, b)`, `a < b`, with key `k` come before `best` in the
    /// candidate order (`true` when there is no best)?
    fn before(&self, k: f64, pair: (usize, usize), best: Option<(u64, usize, usize)>) -> bool {
        let Some((kb, x, y)) = best else {
            return true;
        };
        let kb = f64::from_bits(kb);
        if surely_shorter(k, kb) {
            false
        } else if surely_shorter(kb, k) {
            true
        } else {
            candidate_order(self.tree.points, pair, (x, y)) == Ordering::Less
        }
    }

    /// Sets `best` to the first valid pair of `u × v` (within `u` when
    /// `u == v`) if it comes before `best`.
    fn find(&mut self, u: usize, v: usize) {
        let t = self.tree;
        let (ulo, uhi, ubox, uc) = t.nodes[u];
        let (vlo, vhi, vbox, vc) = t.nodes[v];
        self.work.search_nodes += 1;
        if let Some((kb, _, _)) = self.best {
            if surely_shorter(FarTree::reach(&ubox, &vbox), f64::from_bits(kb)) {
                return;
            }
        }
        if u != v && self.all_invalid(&ubox, &vbox) {
            return;
        }
        if uc[0] == usize::MAX && vc[0] == usize::MAX {
            for (i, &a) in t.idx[ulo..uhi].iter().enumerate() {
                let from = if u == v { ulo + i + 1 } else { vlo };
                for &b in &t.idx[from..vhi] {
                    self.work.search_pairs += 1;
                    let (pa, pb) = (t.points[a], t.points[b]);
                    let k = key(pa, pb);
                    let pair = (a.min(b), a.max(b));
                    if self.before(k, pair, self.best) && !(self.invalid)(midpoint(pa, pb)) {
                        self.best = Some((k.to_bits(), pair.0, pair.1));
                    }
                }
            }
            return;
        }
        // Longer node pairs first: a long valid pair found early prunes the rest.
        let (mut kids, n) = children(t, u, v);
        let reach = |&(p, q): &(usize, usize)| FarTree::reach(&t.nodes[p].2, &t.nodes[q].2);
        kids[..n].sort_by(|x, y| reach(y).total_cmp(&reach(x)));
        for &(p, q) in &kids[..n] {
            self.find(p, q);
        }
    }

    /// The number of pairs of `u × v` (within `u` when `u == v`) before
    /// `best` in the candidate order.
    fn count(&mut self, u: usize, v: usize, best: (u64, usize, usize)) -> usize {
        let t = self.tree;
        let (ulo, uhi, ubox, uc) = t.nodes[u];
        let (vlo, vhi, vbox, vc) = t.nodes[v];
        self.work.search_nodes += 1;
        let kb = f64::from_bits(best.0);
        if surely_shorter(FarTree::reach(&ubox, &vbox), kb) {
            return 0;
        }
        if u != v && surely_shorter(kb, gap_key(&ubox, &vbox)) {
            return (uhi - ulo) * (vhi - vlo);
        }
        if uc[0] == usize::MAX && vc[0] == usize::MAX {
            let mut n = 0;
            for (i, &a) in t.idx[ulo..uhi].iter().enumerate() {
                let from = if u == v { ulo + i + 1 } else { vlo };
                for &b in &t.idx[from..vhi] {
                    self.work.search_pairs += 1;
                    let k = key(t.points[a], t.points[b]);
                    n += usize::from(self.before(k, (a.min(b), a.max(b)), Some(best)));
                }
            }
            return n;
        }
        let (kids, n) = children(t, u, v);
        kids[..n].iter().map(|&(p, q)| self.count(p, q, best)).sum()
    }
}
