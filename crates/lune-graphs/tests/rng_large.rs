//! The RNG's fast path (triangle flags, 60° certificate, half-lune flood)
//! on inputs large enough for its rare cases: Delaunay edges whose lune holds
//! a site that is no Delaunay neighbour of either end (about 20 per 10⁴
//! uniform points), and half-lunes the certificate leaves uncovered.
//!
//! Two independent references, both exact:
//! - a bucket oracle: every site in the grid cells that meet a (generously
//!   enlarged) bounding box of the lune, tested with `lune_side`;
//! - the lune-based beta-skeleton at `β = 2`, which is the RNG by definition
//!   and runs the general disk search of `search.rs` (another code path).

use lune_delaunay::{triangulate, Algorithm, Point, Triangulation};
use lune_graphs as g;
use lune_predicates::{lune_side, DiskSide};

/// xorshift64*, deterministic.
struct Rng(u64);
impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The RNG by the bucket oracle: keep the Delaunay edge `ab` iff no site in
/// the cells meeting the lune's bounding box (enlarged by a quarter of `|ab|`
/// on each side, so float rounding of the box cannot cut the lune) is
/// strictly inside the open lune.
fn bucket_rng(t: &Triangulation) -> Vec<(u32, u32)> {
    let pts = t.points();
    let reps: Vec<usize> = t.vertices().map(|v| v.index()).collect();
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for &i in &reps {
        lo = [lo[0].min(pts[i].x), lo[1].min(pts[i].y)];
        hi = [hi[0].max(pts[i].x), hi[1].max(pts[i].y)];
    }
    let side = (reps.len() as f64).sqrt().ceil() as usize;
    let cell = |v: f64, d: usize| {
        let span = (hi[d] - lo[d]).max(f64::MIN_POSITIVE);
        (((v - lo[d]) / span * side as f64) as usize).min(side - 1)
    };
    let mut grid: Vec<Vec<usize>> = vec![Vec::new(); side * side];
    for &i in &reps {
        grid[cell(pts[i].y, 1) * side + cell(pts[i].x, 0)].push(i);
    }
    let mut out = Vec::new();
    for (a, b) in t.edges() {
        let (pa, pb) = (pts[a.index()], pts[b.index()]);
        let r = ((pb.x - pa.x).powi(2) + (pb.y - pa.y).powi(2)).sqrt() * 1.25;
        let (cx, cy) = ((pa.x + pb.x) / 2.0, (pa.y + pb.y) / 2.0);
        let (x0, x1) = (cell(cx - r, 0), cell(cx + r, 0));
        let (y0, y1) = (cell(cy - r, 1), cell(cy + r, 1));
        let blocked = (y0..=y1).any(|y| {
            (x0..=x1).any(|x| {
                grid[y * side + x]
                    .iter()
                    .any(|&w| lune_side(pa, pb, pts[w]) == DiskSide::Inside)
            })
        });
        if !blocked {
            out.push((a.index() as u32, b.index() as u32));
        }
    }
    out
}

fn check(name: &str, pts: &[Point]) {
    let t = triangulate(pts, Algorithm::DivideAndConquer).expect("triangulates");
    let rng = g::rng(&t);
    let want = bucket_rng(&t);
    let missing: Vec<_> = want
        .iter()
        .filter(|e| !rng.edges().contains(e))
        .take(5)
        .collect();
    let extra: Vec<_> = rng
        .edges()
        .iter()
        .filter(|e| !want.contains(e))
        .take(5)
        .collect();
    assert!(
        rng.edges() == want.as_slice(),
        "{name}: rng differs from the bucket oracle ({} vs {} edges); missing {missing:?}, extra {extra:?}",
        rng.edges().len(),
        want.len()
    );
    let beta2 = g::beta_skeleton(&t, 2.0).expect("beta 2");
    assert_eq!(
        rng, beta2,
        "{name}: rng differs from the beta-skeleton at 2"
    );
    assert_eq!(g::proximity_graphs(&t).rng, rng, "{name}: proximity_graphs");
}

#[test]
fn uniform_points_match_the_bucket_oracle() {
    for seed in 1..=3u64 {
        let mut r = Rng(0x9e37_79b9_7f4a_7c15 ^ seed);
        let pts: Vec<Point> = (0..20_000)
            .map(|_| Point::new(r.unit(), r.unit()))
            .collect();
        check(&format!("uniform seed {seed}"), &pts);
    }
}

#[test]
fn stretched_clustered_and_jittered_grid_points_match_the_bucket_oracle() {
    let mut r = Rng(7);
    // Anisotropic: long thin triangles, many uncovered half-lunes.
    let stretched: Vec<Point> = (0..15_000)
        .map(|_| Point::new(r.unit() * 100.0, r.unit()))
        .collect();
    check("stretched", &stretched);
    // Clusters of very different density.
    let mut clustered = Vec::new();
    for c in 0..30 {
        let (cx, cy, s) = (r.unit(), r.unit(), 10f64.powi(-(c % 4) - 1));
        for _ in 0..500 {
            clustered.push(Point::new(cx + s * r.unit(), cy + s * r.unit()));
        }
    }
    check("clustered", &clustered);
    // A grid with a few sites moved by tiny amounts: near-ties everywhere.
    let jittered: Vec<Point> = (0..120 * 120)
        .map(|i| {
            let j = if r.unit() < 0.1 {
                1e-9 * (r.unit() - 0.5)
            } else {
                0.0
            };
            Point::new((i % 120) as f64 + j, (i / 120) as f64)
        })
        .collect();
    check("jittered grid", &jittered);
}
