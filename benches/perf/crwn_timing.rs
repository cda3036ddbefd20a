//! One-shot wall times of CRWN (default radius rule, `RadiusRule::Select`:
//! up to seven walks and CRs) on the inputs of issue 19 item 5, where the
//! prune circles hold Θ(n) points.
//!
//! ```text
//! cargo run --release -p lune-benches --example crwn_timing -- CASE N
//! ```
//! `CASE`: `circle` (a clean circle, `N` uniform points), `blob` (a clean
//! blob, the same), `arc` (the adversarial family of step 4, [`arc_points`]:
//! `N` points on an arc just outside the first prune circle, fixed radius
//! 1; one walk, [`crwn_filter`], is timed), `cloud` (`N` uniform points in
//! the unit square, radius `√(250 / (π N))`: circles of about 250 points, many
//! with every longest pair invalid; one walk timed), `noisy` (the
//! thesis noise model: `N/3` samples of a blob, three disk-noise points each,
//! factor 0.1), `lattice` (`N` ignored: the 524,288 integer points of
//! `x² + y² = 5·13·17·…·157`, seventeen primes `≡ 1 mod 4`, all on one
//! circle). Prints the time of the triangulation alone and of `crwn`, the
//! radius chosen, the circles and the most points a circle held; beside the
//! wall times, the CPU time of `crwn` (user + system, from `/proc/self/stat`
//! on Linux; less disturbed than the wall time on a shared machine).
use std::time::Instant;

use lune_delaunay::{triangulate, Algorithm};
use lune_predicates::Point;
use lune_reconstruct::crwn::{crwn, crwn_filter, CrwnParams};
use lune_workbench::sample::{Noise, NoiseKind, Shape};

/// The 4·2^17 = 524,288 integer points of the circle `x² + y² = N`, `N` the
/// product of the first seventeen primes `≡ 1 mod 4` (`N ≈ 3.9·10^29`, so
/// `|x|, |y| < 2^50`: exact `f64`): every product of one Gaussian factor
/// `a ± bi` of each prime, times the four units.
pub fn lattice_circle_points() -> Vec<Point> {
    const PRIMES: [i128; 17] = [
        5, 13, 17, 29, 37, 41, 53, 61, 73, 89, 97, 101, 109, 113, 137, 149, 157,
    ];
    let factor = |p: i128| -> (i128, i128) {
        let mut a = 1;
        while a * a < p {
            let b2 = p - a * a;
            let b = (b2 as f64).sqrt().round() as i128;
            if b * b == b2 {
                return (a, b);
            }
            a += 1;
        }
        unreachable!("{p} is a sum of two squares")
    };
    let factors: Vec<(i128, i128)> = PRIMES.iter().map(|&p| factor(p)).collect();
    let mut out = Vec::with_capacity(4 << PRIMES.len());
    for mask in 0u32..(1 << PRIMES.len()) {
        let (mut x, mut y) = (1i128, 0i128);
        for (k, &(a, b)) in factors.iter().enumerate() {
            let b = if mask >> k & 1 == 1 { -b } else { b };
            (x, y) = (x * a - y * b, x * b + y * a);
        }
        for _ in 0..4 {
            out.push(Point::new(x as f64, y as f64));
            (x, y) = (-y, x);
        }
    }
    out
}

/// The adversarial family of CRWN's step 4: the origin (the first seed, alone
/// in its circle of radius 1) and `n` points evenly spread over the arc of
/// radius `1 + 10⁻⁴` about it from 30° to 150°. The second seed is the arc's
/// first point; its circle holds about half the arc, and every chord of more
/// than about 1.6° has its midpoint inside the first circle: all but Θ(k)
/// of the circle's Θ(k²) pairs are rejected before a valid one.
pub fn arc_points(n: usize) -> Vec<Point> {
    let mut pts = vec![Point::new(0.0, 0.0)];
    for i in 0..n {
        let a = (30.0 + 120.0 * i as f64 / n as f64).to_radians();
        pts.push(Point::new(1.0001 * a.cos(), 1.0001 * a.sin()));
    }
    pts
}

/// CPU time (user + system) of this process in seconds, from
/// `/proc/self/stat` (clock ticks, assumed 100 a second); `NaN` elsewhere.
fn cpu_seconds() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else {
        return f64::NAN;
    };
    // Fields after the command name (which ends at the last ')'): state is
    // field 3, utime and stime are fields 14 and 15.
    let rest = stat.rsplit_once(')').map_or("", |(_, r)| r);
    let f: Vec<&str> = rest.split_whitespace().collect();
    let tick = |k: usize| f.get(k).and_then(|s| s.parse::<f64>().ok());
    match (tick(11), tick(12)) {
        (Some(u), Some(s)) => (u + s) / 100.0,
        _ => f64::NAN,
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let case = args.next().unwrap_or_else(|| "circle".into());
    let n: usize = args
        .next()
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(100_000);
    let pts: Vec<Point> = match case.as_str() {
        "circle" => Shape::named("circle")?.prepare().uniform(n, 0.0, 1)?.points,
        "blob" => Shape::named("blob")?.prepare().uniform(n, 0.0, 1)?.points,
        "noisy" => {
            let prep = Shape::named("blob")?.prepare();
            let r = prep.uniform(n.div_ceil(3), 0.0, 1)?;
            let noise = Noise {
                factor: 0.1,
                per_sample: 3,
                kind: NoiseKind::Disk,
                outliers: 0,
            };
            prep.noisy(&r, &noise, 1)?.points
        }
        "lattice" => lattice_circle_points(),
        "arc" | "cloud" => {
            let (pts, radius) = if case == "arc" {
                (arc_points(n), 1.0)
            } else {
                use rand::{RngExt, SeedableRng};
                let mut rng = rand_pcg::Pcg64::seed_from_u64(19);
                let pts = (0..n)
                    .map(|_| Point::new(rng.random_range(0.0..1.0), rng.random_range(0.0..1.0)))
                    .collect();
                (pts, (250.0 / (core::f64::consts::PI * n as f64)).sqrt())
            };
            let params = CrwnParams {
                radius: Some(radius),
                ..CrwnParams::default()
            };
            let (t0, c0) = (Instant::now(), cpu_seconds());
            let f = crwn_filter(&pts, &params)?;
            let (wt, wc) = (t0.elapsed().as_secs_f64(), cpu_seconds() - c0);
            let most = f.circles.iter().map(|c| c.inside.len()).max();
            let rejected: usize = f.circles.iter().map(|c| c.rejected).sum();
            println!(
                "{case} n={}: crwn filter (radius {radius}) {wt:.3}s (cpu {wc:.2}s); {} circles, \
                 most points in a circle {most:?}, pairs rejected {rejected}, {} filtered points",
                pts.len(),
                f.circles.len(),
                f.points.len()
            );
            return Ok(());
        }
        other => return Err(format!("unknown case {other}").into()),
    };
    let t0 = Instant::now();
    let t = triangulate(&pts, Algorithm::DivideAndConquer)?;
    let dt = t0.elapsed().as_secs_f64();
    drop(t);
    let (t0, c0) = (Instant::now(), cpu_seconds());
    let w = crwn(&pts, &CrwnParams::default())?;
    let (wt, wc) = (t0.elapsed().as_secs_f64(), cpu_seconds() - c0);
    let most = w.filtered.circles.iter().map(|c| c.inside.len()).max();
    let rejected: usize = w.filtered.circles.iter().map(|c| c.rejected).sum();
    println!(
        "{case} n={}: delaunay {dt:.3}s, crwn {wt:.3}s (cpu {wc:.2}s) (ratio {:.1}); radius {:?}, {} circles, \
         most points in a circle {most:?}, pairs rejected {rejected}, {} filtered points, {} CR edges",
        pts.len(),
        wt / dt,
        w.filtered.radius,
        w.filtered.circles.len(),
        w.filtered.points.len(),
        w.cr.graph.edges().len()
    );
    // One walk at the chosen radius (with its triangulation), for the
    // share of the walk in the total.
    let t0 = Instant::now();
    let one = crwn_filter(
        &pts,
        &CrwnParams {
            radius: w.filtered.radius,
            ..CrwnParams::default()
        },
    )?;
    println!(
        "  one filter at that radius: {:.3}s ({} circles)",
        t0.elapsed().as_secs_f64(),
        one.circles.len()
    );
    Ok(())
}
