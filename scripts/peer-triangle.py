#!/usr/bin/env python3
"""Time Shewchuk's Triangle (divide and conquer, exact predicates) on peerbench's data.

../shared/peerbench cannot build Triangle here; PyPI's `triangle` package bundles its C
source (Triangle 1.6 behind a thin wrapper), so this script times it on the SAME binary
data files (little-endian f64 pairs) that peerbench generated, to be read beside a
peerbench run:

    pip install triangle numpy
    python3 scripts/peer-triangle.py --runs 3 $PEERBENCH_DIR/data/*.bin

Prints one line per file: name, points, median wall seconds of `triangle.triangulate`
(switch `Q`: quiet, default algorithm = D&C with alternating cuts, exact arithmetic),
median CPU seconds, triangles. The timed call includes the wrapper's copy of the input
and of the output triangles into numpy arrays (a few ms at 10^6 points), so the figure
slightly overstates Triangle's own time.
"""
import argparse
import os
import statistics
import sys
import time


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("files", nargs="+", help="peerbench .bin data files")
    ap.add_argument("--runs", type=int, default=3, help="runs per file (median reported)")
    ap.add_argument("--switches", default="Q", help="Triangle switches (default Q)")
    args = ap.parse_args()
    try:
        import numpy as np
        import triangle
    except ImportError as e:
        sys.exit(f"peer-triangle: {e}; run: pip install triangle numpy")
    print("dataset\tpoints\twall_s\tcpu_s\ttriangles")
    for path in args.files:
        pts = np.fromfile(path, dtype="<f8").reshape(-1, 2)
        walls, cpus, ntri = [], [], 0
        for _ in range(args.runs):
            t0, c0 = time.perf_counter(), time.process_time()
            out = triangle.triangulate({"vertices": pts}, args.switches)
            walls.append(time.perf_counter() - t0)
            cpus.append(time.process_time() - c0)
            ntri = len(out["triangles"])
            del out
        name = os.path.splitext(os.path.basename(path))[0]
        print(f"{name}\t{len(pts)}\t{statistics.median(walls):.4f}\t"
              f"{statistics.median(cpus):.4f}\t{ntri}", flush=True)


if __name__ == "__main__":
    main()
