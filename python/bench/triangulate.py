#!/usr/bin/env python3
"""The Python package's speed (a benchmark, not a test; not run in CI).

At N uniform random points (default 10^6, numpy's PCG64 seeded 16), measured
side by side in rounds, each round timing in turn:

  lune.triangulate   the Python call, wall clock: reading the (N, 2) float64
                     array, the triangulation, the result object;
  rust in-call       the Rust triangulation alone inside that same call
                     (`Triangulation.timings["triangulate_s"]`: the time of
                     `lune_delaunay::triangulate`, as the CLI's triangulate_s);
  + triangles        `.triangles` after the call (the (t, 3) array, which
                     scipy computes eagerly), wall clock;
  lune CLI           `lune triangulate --format none --stats FILE`'s
                     triangulate_s: lune's in-process Rust time in its own
                     binary (parsing excluded), if --lune is given;
  scipy              `scipy.spatial.Delaunay(points)`, wall clock.

Prints the minimum and median of each over the rounds and the ratios.

    python python/bench/triangulate.py [--n 1000000] [--rounds 5] [--lune target/release/lune]
"""

import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

import numpy as np

import lune


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--seed", type=int, default=16)
    ap.add_argument("--lune", help="the lune binary (release build) for the CLI's triangulate_s")
    ap.add_argument("--no-scipy", action="store_true")
    args = ap.parse_args()

    pts = np.random.default_rng(args.seed).random((args.n, 2))
    times = {k: [] for k in ("lune.triangulate", "rust in-call", "+ triangles", "lune CLI", "scipy")}
    path = None
    if args.lune:
        fd, path = tempfile.mkstemp(suffix=".txt")
        with os.fdopen(fd, "w") as f:
            f.write("".join(f"{x!r} {y!r}\n" for x, y in pts.tolist()))
    if not args.no_scipy:
        from scipy.spatial import Delaunay
    checked = False
    try:
        for _ in range(args.rounds):
            t0 = time.perf_counter()
            t = lune.triangulate(pts)
            t1 = time.perf_counter()
            tri = t.triangles
            t2 = time.perf_counter()
            times["lune.triangulate"].append(t1 - t0)
            times["rust in-call"].append(t.timings["triangulate_s"])
            times["+ triangles"].append(t2 - t0)
            if path:
                r = subprocess.run([args.lune, "triangulate", "--format", "none", "--stats", path],
                                   capture_output=True, check=True)
                times["lune CLI"].append(json.loads(r.stderr.decode().strip().splitlines()[-1])["triangulate_s"])
            if not args.no_scipy:
                s0 = time.perf_counter()
                d = Delaunay(pts)
                times["scipy"].append(time.perf_counter() - s0)
                if not checked:
                    same = np.array_equal(np.unique(np.sort(tri, axis=1), axis=0),
                                          np.unique(np.sort(d.simplices, axis=1), axis=0))
                    print(f"same triangles as scipy: {same}")
                    checked = True
                del d
            del t, tri
    finally:
        if path:
            os.unlink(path)

    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"n = {args.n}, {args.rounds} rounds, {os.cpu_count()} cores, load average {load:.1f}")
    print(f"{'':18} {'min s':>8} {'median s':>9}")
    mins = {}
    for k, v in times.items():
        if v:
            mins[k] = min(v)
            print(f"{k:18} {min(v):8.3f} {statistics.median(v):9.3f}")

    def ratio(a, b, what):
        if a in mins and b in mins:
            print(f"{what:52} {mins[a] / mins[b]:6.2f}x")

    ratio("lune.triangulate", "rust in-call", "lune.triangulate / Rust in the same call")
    ratio("lune.triangulate", "lune CLI", "lune.triangulate / the CLI's triangulate_s")
    ratio("scipy", "lune.triangulate", "scipy.spatial.Delaunay / lune.triangulate")
    ratio("scipy", "+ triangles", "scipy.spatial.Delaunay / (lune.triangulate + .triangles)")


if __name__ == "__main__":
    main()
