//! The parallel divide and conquer, checked by every target that
//! triangulates (`triangulate`, `graphs`, `large`, `reconstruct`, `prepare`).
//!
//! The fuzz inputs are small (at most 4096 points), far below the 2^15
//! points from which the default build splits a range into windows of its
//! own, so on two threads at the default windows the arrays are the
//! one-thread ones by construction. [`same_on_two_threads`] therefore also
//! forces windows from [`GRAIN`] points up (`triangulate_with_grain`, the
//! hook `crates/lune-delaunay/tests/threads.rs` uses): parallel merges, the
//! face labelling, out-edge and relabelling passes in ranges, on two
//! threads, with alternating and with vertical cuts.
//!
//! # Property
//! * Two threads, default windows: every array equal to the one-thread
//!   triangulation's (`Triangulation: PartialEq` compares them all but the
//!   thread budget), and the budget is two.
//! * Windows from [`GRAIN`] points, alternating cuts and vertical cuts only:
//!   two threads give every array of one thread; `check()` passes; the
//!   representatives, edges, triangles and hull cycle are the default
//!   build's (the numbering of the edges depends on the windows, the
//!   triangulation does not).

use lune_delaunay::{
    triangulate_with_grain, triangulate_with_threads, Algorithm, Point, Threads, Triangulation,
};

/// Ranges of more than this many points run in windows of their own in the
/// forced-window runs (the smallest grain the hook accepts).
pub const GRAIN: usize = 16;

/// Two threads.
pub fn two() -> Threads {
    Threads::new(2).expect("two is not zero")
}

/// Representatives, sorted edges, sorted normalised triangles, the hull
/// cycle rotated to its smallest vertex: the triangulation, whatever its
/// edge numbering.
type Shape = (Vec<usize>, Vec<(usize, usize)>, Vec<[usize; 3]>, Vec<usize>);

fn shape(t: &Triangulation, n: usize) -> Shape {
    let rep = (0..n).map(|i| t.representative(i).index()).collect();
    let edges = t
        .edges()
        .into_iter()
        .map(|(a, b)| (a.index(), b.index()))
        .collect();
    let mut tris: Vec<[usize; 3]> = t
        .triangles()
        .into_iter()
        .map(|f| {
            let v = f.map(|x| x.index());
            let k = (0..3).min_by_key(|&i| v[i]).unwrap_or(0);
            [v[k], v[(k + 1) % 3], v[(k + 2) % 3]]
        })
        .collect();
    tris.sort_unstable();
    let mut hull: Vec<usize> = t.hull().into_iter().map(|v| v.index()).collect();
    if let Some(k) = (0..hull.len()).min_by_key(|&i| hull[i]) {
        hull.rotate_left(k);
    }
    (rep, edges, tris, hull)
}

/// Check the property of the module docs for `points`, whose one-thread
/// divide and conquer (`triangulate(points, DivideAndConquer)`) is `one`.
/// Returns the two-thread triangulation at the default windows (equal to
/// `one`, with a budget of two threads), for the caller to run the derived
/// graphs and reconstructions on.
pub fn same_on_two_threads(points: &[Point], one: &Triangulation) -> Result<Triangulation, String> {
    let t2 = triangulate_with_threads(points, Algorithm::DivideAndConquer, two())
        .map_err(|e| format!("two threads refused what one thread triangulated: {e}"))?;
    if t2 != *one {
        return Err("two threads, default windows: the arrays differ from one thread's".into());
    }
    if t2.threads() != two() {
        return Err(format!("two threads asked, {:?} kept", t2.threads()));
    }
    let want = shape(one, points.len());
    for vertical in [false, true] {
        let cuts = if vertical { "vertical" } else { "alternating" };
        let w1 = triangulate_with_grain(points, vertical, Threads::ONE, GRAIN)
            .map_err(|e| format!("windows of {GRAIN}, {cuts} cuts, one thread: {e}"))?;
        let w2 = triangulate_with_grain(points, vertical, two(), GRAIN)
            .map_err(|e| format!("windows of {GRAIN}, {cuts} cuts, two threads: {e}"))?;
        if w1 != w2 {
            return Err(format!(
                "windows of {GRAIN}, {cuts} cuts: two threads' arrays differ from one thread's"
            ));
        }
        w2.check()
            .map_err(|e| format!("windows of {GRAIN}, {cuts} cuts, two threads: {e}"))?;
        let got = shape(&w2, points.len());
        if got != want {
            return Err(format!(
                "windows of {GRAIN}, {cuts} cuts: another triangulation than the default build's\n \
                 got edges {:?} hull {:?}\n want edges {:?} hull {:?}",
                got.1, got.3, want.1, want.3
            ));
        }
    }
    Ok(t2)
}

#[cfg(test)]
mod tests {
    use super::*;
    use lune_delaunay::triangulate;

    /// A 20 × 20 grid in a scrambled order, with a repeated row: ties
    /// everywhere, duplicates, and far more than [`GRAIN`] points.
    fn grid() -> Vec<Point> {
        let mut v: Vec<Point> = (0..400u32)
            .map(|i| {
                let j = (i * 173) % 400;
                Point::new(f64::from(j % 20), f64::from(j / 20))
            })
            .collect();
        v.extend((0..20u32).map(|i| Point::new(f64::from(i), 7.0)));
        v
    }

    #[test]
    fn two_threads_and_small_windows_give_the_one_thread_triangulation() {
        let p = grid();
        let one = triangulate(&p, Algorithm::DivideAndConquer).expect("valid");
        let t2 = same_on_two_threads(&p, &one).expect("the property holds");
        assert!(t2 == one);
        assert_eq!(t2.threads(), two());
    }

    #[test]
    fn another_triangulation_is_refused() {
        let p = grid();
        let mut q = p.clone();
        q[0] = Point::new(0.5, 0.25);
        let other = triangulate(&q, Algorithm::DivideAndConquer).expect("valid");
        let err = same_on_two_threads(&p, &other).expect_err("not p's triangulation");
        assert!(err.contains("arrays differ"), "{err}");
    }
}
