"""Exactness on degenerate input, checked with exact integer arithmetic in
Python: cocircular, collinear and duplicate sets, grids, and the graphs'
definitions by brute force."""

from itertools import combinations

import numpy as np
import pytest

import lune


def orient(a, b, c):
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def in_circle(a, b, c, d):
    """> 0 iff d is strictly inside the circle through the ccw triangle abc (exact for ints)."""
    rows = [(p[0] - d[0], p[1] - d[1]) for p in (a, b, c)]
    m = [(x, y, x * x + y * y) for x, y in rows]
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


def check_delaunay(pts, t):
    """Every triangle ccw and non-degenerate, no point strictly inside any
    circumcircle, triangles tile the hull (area), Euler's count."""
    P = [tuple(int(v) for v in p) for p in pts]
    distinct = sorted(set(P))
    area2 = 0
    for a, b, c in t.triangles:
        assert orient(P[a], P[b], P[c]) > 0
        area2 += orient(P[a], P[b], P[c])
        for d in distinct:
            assert in_circle(P[a], P[b], P[c], d) <= 0
    hull = [P[v] for v in t.hull]
    hull_area2 = sum(orient(hull[0], hull[k], hull[k + 1]) for k in range(1, len(hull) - 1))
    assert area2 == hull_area2
    assert len(t.triangles) == 2 * len(distinct) - 2 - len(t.hull)


def test_cocircular_integer_points():
    # The 12 integer points of x^2 + y^2 = 25: all cocircular.
    pts = [(x, y) for x in range(-5, 6) for y in range(-5, 6) if x * x + y * y == 25]
    assert len(pts) == 12
    for algo in ("dc", "bw"):
        t = lune.triangulate(np.array(pts), algo=algo)
        assert len(t.triangles) == 10 and len(t.edges) == 21 and len(t.hull) == 12
        check_delaunay(pts, t)
    assert sorted(map(tuple, np.sort(lune.triangulate(pts, "dc").triangles, 1))) == \
        sorted(map(tuple, np.sort(lune.triangulate(pts, "bw").triangles, 1)))


@pytest.mark.parametrize("n", [2, 3, 7])
def test_square_grids(n):
    pts = [(x, y) for x in range(n) for y in range(n)]
    t = lune.triangulate(pts)
    check_delaunay(pts, t)
    assert len(t.triangles) == 2 * (n - 1) ** 2


def test_collinear_points_have_no_triangles_and_the_sorted_path():
    rng = np.random.default_rng(0)
    xs = rng.permutation(20)
    pts = np.stack([xs, 2 * xs + 1], axis=1)
    t = lune.triangulate(pts)
    assert t.triangles.shape == (0, 3)
    order = np.argsort(xs)
    path = sorted(tuple(sorted((int(a), int(b)))) for a, b in zip(order[:-1], order[1:]))
    assert [tuple(e) for e in t.edges.tolist()] == path
    assert np.array_equal(t.hull, order)
    v = lune.voronoi(t)
    assert len(v.vertices) == 0 and len(v.line_point) == 19 and len(v.segments) == 0


def test_duplicates_are_merged_into_their_first_occurrence():
    pts = np.array([[0, 0], [1, 0], [0, 1], [1, 0], [1, 1], [0.0, -0.0], [1, 1]])
    t = lune.triangulate(pts)
    assert t.duplicates == 3 and t.num_vertices == 4 and len(t) == 7
    assert list(t.representative) == [0, 1, 2, 1, 4, 0, 4]
    used = set(t.edges.ravel()) | set(t.triangles.ravel())
    assert used == {0, 1, 2, 4}
    assert np.array_equal(t.points, pts)  # every input point echoed, copies included
    g = lune.graph(pts, "rng")
    assert set(g.edges.ravel()) <= {0, 1, 2, 4}
    v = lune.voronoi(t)
    assert [len(v.cell(i)) for i in (3, 5, 6)] == [0, 0, 0]


def test_one_and_two_points():
    t = lune.triangulate([[1, 2]])
    assert t.edges.shape == (0, 2) and t.triangles.shape == (0, 3)
    t = lune.triangulate([[1, 2], [1, 2], [3, 4]])
    assert t.edges.tolist() == [[0, 2]]


@pytest.mark.parametrize("k", [-1060, -600, 0, 600, 1000])
def test_power_of_two_scalings_give_the_same_triangulation(k):
    rng = np.random.default_rng(3)
    base = np.round(rng.random((80, 2)) * 8)  # ties
    t0 = lune.triangulate(base)
    scaled = base * 2.0**k
    t = lune.triangulate(scaled)
    assert np.array_equal(t.triangles, t0.triangles)
    assert np.array_equal(t.points, scaled)
    for kind in ("gabriel", "rng", "cr"):
        assert np.array_equal(lune.graph(scaled, kind).edges, lune.graph(base, kind).edges)


def d2(p, q):
    return (p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2


def brute_rng(P):
    out = []
    for i, j in combinations(range(len(P)), 2):
        if all(max(d2(P[i], P[r]), d2(P[j], P[r])) >= d2(P[i], P[j])
               for r in range(len(P)) if r not in (i, j)):
            out.append((i, j))
    return out


def brute_gabriel(P):
    out = []
    for i, j in combinations(range(len(P)), 2):
        if all(d2(P[i], P[j]) < d2(P[i], P[r]) + d2(P[j], P[r])
               for r in range(len(P)) if r not in (i, j)):
            out.append((i, j))
    return out


@pytest.mark.parametrize("seed", range(6))
def test_rng_and_gabriel_match_their_definitions_under_ties(seed):
    rng = np.random.default_rng(seed)
    pts = np.unique(rng.integers(0, 6, size=(30, 2)), axis=0)  # distinct, many ties
    P = [tuple(int(v) for v in p) for p in pts]
    assert lune.graph(pts, "rng").edges.tolist() == [list(e) for e in brute_rng(P)]
    assert lune.graph(pts, "gabriel").edges.tolist() == [list(e) for e in brute_gabriel(P)]
    check_delaunay(P, lune.triangulate(pts))


TINY = {
    "one": [[1.0, 2.0]],
    "one twice": [[1.0, 2.0], [1.0, 2.0]],
    "two": [[0, 0], [3, 1]],
    "three collinear": [[0, 0], [1, 1], [2, 2]],
    "collinear with copies": [[0, 0], [2, 2], [1, 1], [2, 2], [0, 0]],
    "triangle": [[0, 0], [1, 0], [0, 1]],
}


@pytest.mark.parametrize("name", sorted(TINY))
def test_every_method_on_tiny_sets_answers_or_refuses_cleanly(cli, point_file, name):
    pts = TINY[name]
    f = point_file(pts)
    for m in lune.methods():
        kind = f"{m['name']}=1.5" if "beta" in m["params"] else m["name"]
        r = cli("graph", kind, "--format", "edges", f, check=False)
        try:
            g = lune.graph(pts, kind)
        except lune.Error as e:
            assert r.returncode == 2, (kind, str(e))
            continue
        assert r.returncode == 0, kind
        assert r.stdout == "".join(f"{i} {j}\n" for i, j in g.edges.tolist()).encode(), kind
    v = lune.voronoi(pts)
    assert len(v.cell_offsets) == len(pts) + 1
    for i in range(len(pts)):
        v.clip(i)
        v.cell(i)
