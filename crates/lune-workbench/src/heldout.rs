//! Held-out families (issue 20): shapes the methods were not tuned on, each split into a
//! **tuning half** and a **test half** by seed *and* by the family's shape parameters.
//!
//! | family | what | tuning half | test half | scored |
//! |---|---|---|---|---|
//! | `smooth` | random polar blobs (three random harmonics), one or two components, clean | seeds 0–3 | seeds 1000–1003 | exact, eps 0.1–0.5 |
//! | `arc` | circular arcs, random rotation, open | openings 30°, 90°, …, 330° | 60°, 120°, …, 300°, 345° | exact and ends, eps 0.1–0.4 |
//! | `spiral` | Archimedean spirals, open | turns 1.5, 2.5; growth 0.10, 0.15 | turns 2, 3; growth 0.08, 0.12 | exact and ends, eps 0.1–0.3 |
//! | `star` | regular stars with `k` tips of angle `a` and `k` reflex corners, piecewise | `k` 5, 7; `a` 20°, 40°, 60°, 80° | `k` 6, 8; `a` 30°, 50°, 70°, 90° | exact, spacing 0.1–0.3 of a side |
//! | `noisy` | random blobs (one or two components), eps 0.2 and 0.3, each sample moved along the normal by `U(−1,1)·D·lfs` | seeds 0–7 | seeds 1000–1007 | exact (new points: topological), D 0.05, 0.1, 0.2 |
//! | `multi` | random blobs, eps 0.2, `m` points per sample in the disk of radius `0.1·lfs` (the thesis's model) | `m` 2, 4 | `m` 3, 5 | topological |
//! | `density` | random blobs, one half of the curve sampled `r` times denser than the other | `r` 2, 4 | `r` 3, 6 | exact, eps 0.2–0.5 (the sparse half) |
//! | `crossing` | figure eights (Gerono, height `b`) and two crossing strokes (angle `c`), evenly spaced, no sample at the crossing | `b` 0.6, 1.0; `c` 45°, 90° | `b` 0.8, 1.2; `c` 60°, 75° | exact (the truth has crossing edges), spacing 0.1–0.3 |
//! | `t-junction` | a bar and a stem meeting it at angle `s` (the junction is a sample of degree 3) | `s` 90°, 60° | `s` 75°, 120° | exact (the truth has a degree-3 vertex), spacing 0.1–0.3 |
//!
//! Every family also varies by seed (rotation, harmonics, jitter, noise), and the tuning
//! seeds (0–7) and test seeds (1000–1007) never meet. A constant of a method is chosen on
//! the tuning half only; the test half is run to report it ([`run`] takes the half).
//!
//! Samples are `f64` constructions; nothing here decides topology.

use core::f64::consts::{PI, TAU};
use core::fmt::Write as _;

use lune_predicates::Point;
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

use crate::experiment::{run_instance_edges, Algo, Expect, Row};
use crate::metrics;
use crate::sample::{Curve, Edge, Noise, NoiseKind, Sample, SampleError, Shape};

/// Which half of the held-out families.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Half {
    /// Constants may be chosen by looking at these.
    Tuning,
    /// Run only to report; never tune on it.
    Test,
}

impl Half {
    /// `"tuning"` or `"test"`.
    pub fn name(self) -> &'static str {
        match self {
            Half::Tuning => "tuning",
            Half::Test => "test",
        }
    }

    fn seeds(self, n: u64) -> core::ops::Range<u64> {
        match self {
            Half::Tuning => 0..n,
            Half::Test => 1000..1000 + n,
        }
    }
}

/// The family names, in report order.
pub const FAMILIES: [&str; 9] = [
    "smooth",
    "arc",
    "spiral",
    "star",
    "noisy",
    "multi",
    "density",
    "crossing",
    "t-junction",
];

/// One held-out instance.
#[derive(Clone, Debug)]
pub struct Instance {
    /// Family (one of [`FAMILIES`]).
    pub family: &'static str,
    /// Family parameters, e.g. `k5 a20`.
    pub params: String,
    /// Seed.
    pub seed: u64,
    /// Sampling eps (or spacing fraction for piecewise and stroke samples).
    pub eps: f64,
    /// Noise level (0 for clean).
    pub noise: f64,
    /// Points per sample (1 but for `multi`).
    pub per_sample: usize,
    /// The sample with its truth.
    pub sample: Sample,
    /// The truth's shape when there are no truth edges (`multi`).
    pub expect: Option<Expect>,
}

fn rot(p: Point, a: f64) -> Point {
    let (s, c) = a.sin_cos();
    Point::new(c * p.x - s * p.y, s * p.x + c * p.y)
}

/// A random polar blob: `r = 1 + Σ a_k cos(kθ + φ_k)` with `k` 2, 3 and 4 or 5.
fn blob(rng: &mut Pcg64, c: Point, scale: f64) -> Curve {
    let h = |rng: &mut Pcg64, k: f64, amp: f64| {
        (
            k,
            scale * amp * rng.random::<f64>(),
            TAU * rng.random::<f64>(),
        )
    };
    let k3 = if rng.random::<f64>() < 0.5 { 4.0 } else { 5.0 };
    Curve::Polar {
        c,
        a0: scale,
        harmonics: vec![h(rng, 2.0, 0.2), h(rng, 3.0, 0.15), h(rng, k3, 0.06)],
    }
}

/// One or two random blobs (two with probability 1/2, the second beside the first).
fn blobs(seed: u64, allow_two: bool) -> Shape {
    let mut rng = Pcg64::seed_from_u64(0x6865_6c64 ^ seed);
    let mut components = vec![blob(&mut rng, Point::new(0.0, 0.0), 1.0)];
    if allow_two && rng.random::<f64>() < 0.5 {
        let s = 0.4 + 0.3 * rng.random::<f64>();
        let a = TAU * rng.random::<f64>();
        // Outer radius of the first ≤ 1.41, of the second ≤ 1.41 s: a gap of at least 0.25.
        let d = 1.41 + 1.41 * s + 0.25;
        components.push(blob(&mut rng, Point::new(d * a.cos(), d * a.sin()), s));
    }
    Shape {
        name: format!("blob{seed}"),
        components,
    }
}

/// A regular star with `k` tips of angle `a` (radians) at radius 1 and `k` reflex corners.
fn star(k: usize, a: f64, phase: f64) -> Curve {
    let half = PI / k as f64;
    let t = (a / 2.0).tan();
    // Tip (1, 0), inner vertex r·(cos half, sin half): tan(a/2) = r sin / (1 − r cos).
    let r = t / (half.sin() + t * half.cos());
    let v = (0..2 * k)
        .map(|i| {
            let th = phase + i as f64 * half;
            let rr = if i % 2 == 0 { 1.0 } else { r };
            Point::new(rr * th.cos(), rr * th.sin())
        })
        .collect();
    Curve::Polygon(v)
}

/// A stroke figure sampled evenly: each stroke is a dense polyline; every stroke gets
/// `ceil(L / spacing)` equal steps in arc length (its end points exactly, interior samples
/// jittered by up to `jitter/2` of a step), and end points that coincide exactly are merged
/// (a junction). Closed strokes wrap.
fn strokes(strokes: &[(Vec<Point>, bool)], spacing: f64, jitter: f64, seed: u64) -> Sample {
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut points: Vec<Point> = Vec::new();
    let mut edges = Vec::new();
    let mut ranges = Vec::new();
    let index_of = |points: &mut Vec<Point>, p: Point| -> usize {
        if let Some(i) = points.iter().position(|q| q.x == p.x && q.y == p.y) {
            i
        } else {
            points.push(p);
            points.len() - 1
        }
    };
    for (dense, closed) in strokes {
        let mut s = vec![0.0];
        let m = dense.len();
        let segs = if *closed { m } else { m - 1 };
        for i in 0..segs {
            let (a, b) = (dense[i], dense[(i + 1) % m]);
            s.push(s[i] + (b.x - a.x).hypot(b.y - a.y));
        }
        let len = s[segs];
        let steps = ((len / spacing).ceil() as usize).max(if *closed { 3 } else { 1 });
        let h = len / steps as f64;
        let at = |u: f64| -> Point {
            let i = s.partition_point(|&x| x <= u).clamp(1, segs) - 1;
            let f = ((u - s[i]) / (s[i + 1] - s[i])).clamp(0.0, 1.0);
            let (a, b) = (dense[i], dense[(i + 1) % m]);
            Point::new(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y))
        };
        let start = points.len();
        let count = if *closed { steps } else { steps + 1 };
        let mut ids = Vec::with_capacity(count);
        for j in 0..count {
            let end = !*closed && (j == 0 || j == steps);
            let p = if end {
                if j == 0 {
                    dense[0]
                } else {
                    dense[m - 1]
                }
            } else {
                let u = (j as f64 + jitter * (rng.random::<f64>() - 0.5)) * h;
                at(u)
            };
            ids.push(if end {
                index_of(&mut points, p)
            } else {
                points.push(p);
                points.len() - 1
            });
        }
        for w in ids.windows(2) {
            edges.push((w[0].min(w[1]), w[0].max(w[1])));
        }
        if *closed {
            let (a, b) = (ids[0], ids[count - 1]);
            edges.push((a.min(b), a.max(b)));
        }
        ranges.push(start..points.len());
    }
    edges.sort_unstable();
    edges.dedup();
    let lfs = vec![f64::NAN; points.len()];
    Sample {
        points,
        edges,
        ranges,
        lfs,
        curve: strokes.to_vec(),
    }
}

/// A dense straight stroke from `a` to `b`, both exactly.
fn segment(a: Point, b: Point) -> Vec<Point> {
    let mut v: Vec<Point> = (0..400)
        .map(|k| {
            let f = k as f64 / 400.0;
            Point::new(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y))
        })
        .collect();
    v.push(b);
    v
}

/// Keeps every point of the first half (by index) of each component and every `r`-th point
/// of the second half: the first half is `r` times denser. Truth: consecutive kept points.
fn thin(s: &Sample, r: usize) -> Sample {
    let mut points = Vec::new();
    let mut edges = Vec::new();
    let mut ranges = Vec::new();
    let mut lfs = Vec::new();
    for range in &s.ranges {
        let n = range.len();
        let b = points.len();
        for (j, i) in range.clone().enumerate() {
            if j < n / 2 || (j - n / 2) % r == 0 {
                points.push(s.points[i]);
                lfs.push(s.lfs[i]);
            }
        }
        let e = points.len();
        for i in b..e - 1 {
            edges.push((i, i + 1));
        }
        edges.push((b, e - 1));
        ranges.push(b..e);
    }
    edges.sort_unstable();
    Sample {
        points,
        edges,
        ranges,
        lfs,
        curve: s.curve.clone(),
    }
}

/// Every instance of one family in one half.
///
/// # Errors
/// A sampler error (none is expected for these parameters).
pub fn family(name: &str, half: Half) -> Result<Vec<Instance>, SampleError> {
    let mut out = Vec::new();
    let test = half == Half::Test;
    let mut push = |family: &'static str,
                    params: String,
                    seed: u64,
                    eps: f64,
                    noise: f64,
                    per_sample: usize,
                    sample: Sample,
                    expect: Option<Expect>| {
        out.push(Instance {
            family,
            params,
            seed,
            eps,
            noise,
            per_sample,
            sample,
            expect,
        })
    };
    match name {
        "smooth" => {
            for seed in half.seeds(4) {
                let prep = blobs(seed, true).prepare();
                for eps in [0.1, 0.2, 0.3, 0.4, 0.5] {
                    let s = prep.adaptive(eps, 0.3, seed)?;
                    push(
                        "smooth",
                        format!("c{}", prep.shape().components.len()),
                        seed,
                        eps,
                        0.0,
                        1,
                        s,
                        None,
                    );
                }
            }
        }
        "arc" => {
            let openings: &[f64] = if test {
                &[60.0, 120.0, 180.0, 240.0, 300.0, 345.0]
            } else {
                &[30.0, 90.0, 150.0, 210.0, 270.0, 330.0]
            };
            for &deg in openings {
                for seed in half.seeds(2) {
                    let from = TAU * Pcg64::seed_from_u64(seed).random::<f64>();
                    let shape = Shape {
                        name: format!("arc{deg}"),
                        components: vec![Curve::Arc {
                            c: Point::new(0.0, 0.0),
                            r: 1.0,
                            from,
                            to: from + deg.to_radians(),
                        }],
                    };
                    let prep = shape.prepare();
                    for eps in [0.1, 0.2, 0.3, 0.4] {
                        let s = prep.adaptive(eps, 0.3, seed)?;
                        push("arc", format!("{deg}°"), seed, eps, 0.0, 1, s, None);
                    }
                }
            }
        }
        "spiral" => {
            let (turns, ks): (&[f64], &[f64]) = if test {
                (&[2.0, 3.0], &[0.08, 0.12])
            } else {
                (&[1.5, 2.5], &[0.10, 0.15])
            };
            for &t in turns {
                for &k in ks {
                    let prep = Shape {
                        name: "spiral".into(),
                        components: vec![Curve::Spiral {
                            r0: 0.3,
                            k,
                            turns: t,
                        }],
                    }
                    .prepare();
                    for seed in half.seeds(2) {
                        for eps in [0.1, 0.2, 0.3] {
                            let s = prep.adaptive(eps, 0.3, seed)?;
                            push("spiral", format!("t{t} k{k}"), seed, eps, 0.0, 1, s, None);
                        }
                    }
                }
            }
        }
        "star" => {
            let (ks, angles): (&[usize], &[f64]) = if test {
                (&[6, 8], &[30.0, 50.0, 70.0, 90.0])
            } else {
                (&[5, 7], &[20.0, 40.0, 60.0, 80.0])
            };
            for &k in ks {
                for &a in angles {
                    for seed in half.seeds(2) {
                        let phase = TAU * Pcg64::seed_from_u64(seed).random::<f64>();
                        let prep = Shape {
                            name: "star".into(),
                            components: vec![star(k, a.to_radians(), phase)],
                        }
                        .prepare();
                        for eps in [0.1, 0.2, 0.3] {
                            let s = prep.piecewise(eps * prep.shortest_piece(), 0.3, seed)?;
                            push("star", format!("k{k} a{a}"), seed, eps, 0.0, 1, s, None);
                        }
                    }
                }
            }
        }
        "noisy" => {
            for seed in half.seeds(8) {
                let prep = blobs(seed, true).prepare();
                let components = prep.shape().components.len();
                for eps in [0.2, 0.3] {
                    let clean = prep.adaptive(eps, 0.3, seed)?;
                    for d in [0.05, 0.1, 0.2] {
                        let noise = Noise {
                            factor: d,
                            per_sample: 1,
                            kind: NoiseKind::Normal,
                            outliers: 0,
                        };
                        let s = prep.noisy(&clean, &noise, seed)?;
                        push("noisy", format!("c{components}"), seed, eps, d, 1, s, None);
                    }
                }
            }
        }
        "multi" => {
            let ms: &[usize] = if test { &[3, 5] } else { &[2, 4] };
            for seed in half.seeds(4) {
                let prep = blobs(seed, false).prepare();
                let clean = prep.adaptive(0.2, 0.3, seed)?;
                for &m in ms {
                    let noise = Noise {
                        factor: 0.1,
                        per_sample: m,
                        kind: NoiseKind::Disk,
                        outliers: 0,
                    };
                    let s = prep.noisy(&clean, &noise, seed)?;
                    let expect = Expect {
                        components: 1,
                        closed: true,
                    };
                    push("multi", format!("m{m}"), seed, 0.2, 0.1, m, s, Some(expect));
                }
            }
        }
        "density" => {
            let rs: &[usize] = if test { &[3, 6] } else { &[2, 4] };
            for seed in half.seeds(4) {
                let prep = blobs(seed, false).prepare();
                for &r in rs {
                    for eps in [0.2, 0.3, 0.5] {
                        let dense = prep.adaptive(eps / r as f64, 0.3, seed)?;
                        push(
                            "density",
                            format!("r{r}"),
                            seed,
                            eps,
                            0.0,
                            1,
                            thin(&dense, r),
                            None,
                        );
                    }
                }
            }
        }
        "crossing" => {
            let (bs, cs): (&[f64], &[f64]) = if test {
                (&[0.8, 1.2], &[60.0, 75.0])
            } else {
                (&[0.6, 1.0], &[45.0, 90.0])
            };
            for seed in half.seeds(2) {
                let phase = TAU * Pcg64::seed_from_u64(seed).random::<f64>();
                for &b in bs {
                    // Gerono's lemniscate (sin t, b sin t cos t): the lobes are b/2 high.
                    let eight: Vec<Point> = (0..2000)
                        .map(|k| {
                            let t = TAU * k as f64 / 2000.0;
                            rot(Point::new(t.sin(), b * t.sin() * t.cos()), phase)
                        })
                        .collect();
                    for eps in [0.1, 0.2, 0.3] {
                        let s = strokes(&[(eight.clone(), true)], eps * b, 0.3, seed);
                        push(
                            "crossing",
                            format!("eight b{b}"),
                            seed,
                            eps,
                            0.0,
                            1,
                            s,
                            None,
                        );
                    }
                }
                for &c in cs {
                    let d = rot(Point::new(1.0, 0.0), phase);
                    let e = rot(Point::new(1.0, 0.0), phase + c.to_radians());
                    let s1 = segment(Point::new(-d.x, -d.y), d);
                    let s2 = segment(Point::new(-e.x, -e.y), e);
                    for eps in [0.1, 0.2, 0.3] {
                        let s =
                            strokes(&[(s1.clone(), false), (s2.clone(), false)], eps, 0.3, seed);
                        push("crossing", format!("x c{c}"), seed, eps, 0.0, 1, s, None);
                    }
                }
            }
        }
        "t-junction" => {
            let ss: &[f64] = if test { &[75.0, 120.0] } else { &[90.0, 60.0] };
            for seed in half.seeds(2) {
                let mut rng = Pcg64::seed_from_u64(seed);
                let phase = TAU * rng.random::<f64>();
                let x0 = rng.random::<f64>() - 0.5;
                for &sdeg in ss {
                    let j = rot(Point::new(x0, 0.0), phase);
                    let l = rot(Point::new(-1.0, 0.0), phase);
                    let r = rot(Point::new(1.0, 0.0), phase);
                    let sa = sdeg.to_radians();
                    let top = rot(Point::new(x0 + sa.cos(), sa.sin()), phase);
                    let figure = [
                        (segment(l, j), false),
                        (segment(j, r), false),
                        (segment(j, top), false),
                    ];
                    for eps in [0.1, 0.2, 0.3] {
                        let s = strokes(&figure, eps, 0.3, seed);
                        push("t-junction", format!("s{sdeg}"), seed, eps, 0.0, 1, s, None);
                    }
                }
            }
        }
        _ => return Err(SampleError::UnknownShape(name.to_string())),
    }
    Ok(out)
}

/// The vertices of degree 1 of a graph on `n` points, sorted.
fn ends(n: usize, edges: &[Edge]) -> Vec<usize> {
    let mut d = vec![0usize; n];
    for &(a, b) in edges {
        d[a] += 1;
        d[b] += 1;
    }
    (0..n).filter(|&i| d[i] == 1).collect()
}

/// Whether an output on the input points has its ends right: its degree-1 vertices are
/// exactly the truth's (`None` when the output has new points).
pub fn ends_right(n: usize, output: &[Edge], truth: &[Edge]) -> bool {
    ends(n, output) == ends(n, truth)
}

/// A scored held-out run: the experiment's row, its half and family, and for open truths
/// whether the ends are right (`None` for closed truths or outputs on new points).
#[derive(Clone, Debug)]
pub struct HeldRow {
    /// The experiment's row (`source` = `family params`).
    pub row: Row,
    /// The family.
    pub family: &'static str,
    /// The half.
    pub half: Half,
    /// Ends right (open truths, outputs on the input points).
    pub ends: Option<bool>,
}

/// Runs every algorithm on every instance of the named families (all of [`FAMILIES`] when
/// empty) in one half; `progress(done, total)` after each instance.
///
/// # Errors
/// An unknown family.
pub fn run(
    half: Half,
    families: &[&str],
    algos: &[Algo],
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Vec<HeldRow>, SampleError> {
    let all = instances(half, families, &mut |_, _| {})?;
    Ok(run_instances(half, &all, algos, progress))
}

/// Every instance of the named families (all of [`FAMILIES`] when empty) in one half;
/// `progress(done, total)` after each family (making the samples of a family estimates its
/// local feature size, which takes a while).
///
/// # Errors
/// An unknown family.
pub fn instances(
    half: Half,
    families: &[&str],
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Vec<Instance>, SampleError> {
    let names: Vec<&str> = if families.is_empty() {
        FAMILIES.to_vec()
    } else {
        families.to_vec()
    };
    let mut all = Vec::new();
    for (k, f) in names.iter().enumerate() {
        all.extend(family(f, half)?);
        progress(k + 1, names.len());
    }
    Ok(all)
}

/// Runs every algorithm on each of `all` (instances of `half`); `progress(done, total)` after
/// each instance.
pub fn run_instances(
    half: Half,
    all: &[Instance],
    algos: &[Algo],
    progress: &mut dyn FnMut(usize, usize),
) -> Vec<HeldRow> {
    let mut out = Vec::new();
    for (k, inst) in all.iter().enumerate() {
        let s = &inst.sample;
        let (cp, ce) = metrics::curve_polyline(&s.curve);
        let open = s.curve.iter().any(|(_, closed)| !closed);
        let rows = run_instance_edges(
            &format!("{} {}", inst.family, inst.params),
            inst.eps,
            inst.noise,
            inst.seed,
            &s.points,
            &s.edges,
            Some((&cp, &ce)),
            inst.expect,
            algos,
        );
        for (mut row, ends) in rows {
            row.per_sample = inst.per_sample;
            let ends = match ends {
                Some(e) if open && inst.expect.is_none() => {
                    Some(ends_right(s.points.len(), &e, &s.edges))
                }
                _ => None,
            };
            out.push(HeldRow {
                row,
                family: inst.family,
                half,
                ends,
            });
        }
        progress(k + 1, all.len());
    }
    out
}

/// A markdown table per family: one line per level (eps, or noise for `noisy`), one column
/// per algorithm, successes/instances; where the truth has ends (open curves and strokes) a
/// second count `ends right` follows in brackets, for the outputs on the input points.
pub fn report(rows: &[HeldRow]) -> String {
    let mut algos: Vec<String> = Vec::new();
    for r in rows {
        if !algos.contains(&r.row.algo) {
            algos.push(r.row.algo.clone());
        }
    }
    let mut s = String::new();
    for fam in FAMILIES {
        let of: Vec<&HeldRow> = rows.iter().filter(|r| r.family == fam).collect();
        if of.is_empty() {
            continue;
        }
        let by_noise = fam == "noisy";
        let mut levels: Vec<f64> = of
            .iter()
            .map(|r| if by_noise { r.row.noise } else { r.row.eps })
            .collect();
        levels.sort_by(f64::total_cmp);
        levels.dedup();
        let half = of[0].half.name();
        let scored = if fam == "multi" {
            "topological success"
        } else if of.iter().any(|r| r.ends.is_some()) {
            "exact match (topological for methods making new points) [ends right: the degree-1 vertices are the truth's]"
        } else {
            "exact match (topological for methods making new points)"
        };
        let _ = writeln!(s, "**{fam}** ({half} half; {scored})\n");
        let _ = write!(s, "| {} | n |", if by_noise { "D" } else { "eps" });
        for a in &algos {
            let _ = write!(s, " {a} |");
        }
        s.push_str("\n|---|---|");
        for _ in &algos {
            s.push_str("---|");
        }
        s.push('\n');
        for &lv in &levels {
            let at: Vec<&&HeldRow> = of
                .iter()
                .filter(|r| (if by_noise { r.row.noise } else { r.row.eps }) == lv)
                .collect();
            let n = at.iter().filter(|r| r.row.algo == algos[0]).count();
            let _ = write!(s, "| {lv} | {n} |");
            for a in &algos {
                let mine: Vec<&&&HeldRow> = at.iter().filter(|r| &r.row.algo == a).collect();
                let ok = mine.iter().filter(|r| r.row.success).count();
                let e: Vec<bool> = mine.iter().filter_map(|r| r.ends).collect();
                if e.is_empty() {
                    let _ = write!(s, " {ok} |");
                } else {
                    let _ = write!(s, " {ok} [{}] |", e.iter().filter(|&&b| b).count());
                }
            }
            s.push('\n');
        }
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn halves_differ_in_seeds_and_parameters() {
        for fam in FAMILIES {
            let a = family(fam, Half::Tuning).unwrap();
            let b = family(fam, Half::Test).unwrap();
            assert!(!a.is_empty() && !b.is_empty(), "{fam}");
            assert!(a.iter().all(|i| i.seed < 1000) && b.iter().all(|i| i.seed >= 1000));
            if !matches!(fam, "smooth" | "noisy") {
                // Parameters split too.
                assert!(
                    a.iter().all(|i| b.iter().all(|j| i.params != j.params)),
                    "{fam}"
                );
            }
            for i in a.iter().chain(&b) {
                let s = &i.sample;
                assert!(s.points.iter().all(|p| p.x.is_finite() && p.y.is_finite()));
                assert!(s.edges.iter().all(|&(u, v)| u < v && v < s.points.len()));
                if i.expect.is_none() {
                    assert!(!s.edges.is_empty(), "{fam} {}", i.params);
                }
            }
        }
    }

    #[test]
    fn star_tip_angle_is_the_asked_one() {
        for (k, a) in [(5usize, 20.0f64), (8, 90.0)] {
            let Curve::Polygon(v) = star(k, a.to_radians(), 0.3) else {
                unreachable!()
            };
            let (p, q, r) = (v[2 * k - 1], v[0], v[1]);
            let u = (p.x - q.x, p.y - q.y);
            let w = (r.x - q.x, r.y - q.y);
            let ang = (u.0 * w.1 - u.1 * w.0).abs().atan2(u.0 * w.0 + u.1 * w.1);
            assert!((ang.to_degrees() - a).abs() < 1e-9, "{}", ang.to_degrees());
            // The inner corner is reflex: it lies inside the hull of the tips.
            let rin = v[1].x.hypot(v[1].y);
            assert!(rin < (PI / k as f64).cos());
        }
    }

    #[test]
    fn t_junction_truth_has_one_vertex_of_degree_3_and_crossings_have_none() {
        let t = family("t-junction", Half::Tuning).unwrap();
        for i in &t {
            let mut d = vec![0; i.sample.points.len()];
            for &(a, b) in &i.sample.edges {
                d[a] += 1;
                d[b] += 1;
            }
            assert_eq!(d.iter().filter(|&&x| x == 3).count(), 1);
            assert_eq!(d.iter().filter(|&&x| x == 1).count(), 3);
        }
        for i in family("crossing", Half::Tuning).unwrap() {
            let s = &i.sample;
            assert!(metrics::graph_shape(s.points.len(), &s.edges).degree_at_most_2);
        }
    }

    #[test]
    fn density_is_thinned_by_the_ratio() {
        let d = family("density", Half::Tuning).unwrap();
        let i = d.iter().find(|i| i.params == "r4").unwrap();
        let s = &i.sample;
        let n = s.points.len();
        assert_eq!(s.edges.len(), n, "one closed curve");
        let len = |k: usize| {
            let (a, b) = (s.points[k], s.points[(k + 1) % n]);
            (b.x - a.x).hypot(b.y - a.y)
        };
        let first: f64 = (0..n / 4).map(len).sum::<f64>() / (n / 4) as f64;
        let last: f64 = (n - n / 8..n - 1).map(len).sum::<f64>() / (n / 8 - 1) as f64;
        assert!(last > 2.5 * first, "{first} {last}");
    }

    #[test]
    fn a_small_run_reports_both_kinds_of_counts() {
        let algos = vec![
            crate::experiment::parse_algo("crust").unwrap(),
            crate::experiment::parse_algo("curve").unwrap(),
        ];
        let rows = run(Half::Tuning, &["arc", "t-junction"], &algos, &mut |_, _| {}).unwrap();
        assert!(rows
            .iter()
            .filter(|r| r.family == "arc")
            .all(|r| r.ends.is_some()));
        let md = report(&rows);
        assert!(md.contains("**arc** (tuning half") && md.contains("**t-junction**"));
        assert!(md.contains(" ["), "{md}");
        // A dense arc: curve gets its ends right (it keeps open curves open).
        assert!(rows
            .iter()
            .any(|r| r.family == "arc" && r.row.algo == "curve" && r.ends == Some(true)));
    }

    /// Issue 20 (tuning half): `curve-closing` rejoins the loops noise made `curve` open, and is
    /// at least as often exact as the crust at every noise level.
    #[test]
    fn curve_closing_is_at_least_the_crust_on_the_tuning_noisy_family() {
        let algos: Vec<Algo> = ["crust", "curve", "curve-closing"]
            .iter()
            .map(|l| crate::experiment::parse_algo(l).unwrap())
            .collect();
        let rows = run(Half::Tuning, &["noisy"], &algos, &mut |_, _| {}).unwrap();
        for d in [0.05, 0.1, 0.2] {
            let ok = |a: &str| {
                rows.iter()
                    .filter(|r| r.row.noise == d && r.row.algo == a && r.row.success)
                    .count()
            };
            assert!(ok("curve-closing") >= ok("crust"), "D {d}");
            assert!(ok("curve-closing") >= ok("curve"), "D {d}");
        }
        let at = |a: &str| {
            rows.iter()
                .filter(|r| r.row.noise == 0.2 && r.row.algo == a && r.row.success)
                .count()
        };
        assert!(
            at("curve-closing") > at("curve"),
            "D 0.2: it closes what curve leaves open"
        );
    }

    /// Issue 20 (tuning half): `curve-corners` is exact on more stars than `curve-closing` at
    /// every spacing, and keeps every clean smooth blob.
    #[test]
    fn curve_corners_gains_on_the_tuning_stars_and_keeps_the_smooth_blobs() {
        let algos: Vec<Algo> = ["curve-closing", "curve-corners"]
            .iter()
            .map(|l| crate::experiment::parse_algo(l).unwrap())
            .collect();
        let rows = run(Half::Tuning, &["star", "smooth"], &algos, &mut |_, _| {}).unwrap();
        let ok = |fam: &str, a: &str, eps: f64| {
            rows.iter()
                .filter(|r| r.family == fam && r.row.algo == a && r.row.eps == eps && r.row.success)
                .count()
        };
        for eps in [0.1, 0.2, 0.3] {
            assert!(
                ok("star", "curve-corners", eps) > ok("star", "curve-closing", eps),
                "eps {eps}"
            );
        }
        for eps in [0.1, 0.2, 0.3, 0.4, 0.5] {
            assert_eq!(ok("smooth", "curve-corners", eps), 4, "eps {eps}");
        }
    }
}
