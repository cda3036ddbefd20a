"""On general-position input, lune's Delaunay triangulation is scipy's
(the triangulation is unique there): the same edge set and triangle set."""

import numpy as np
import pytest

import lune

spatial = pytest.importorskip("scipy.spatial")


def edge_set_of_simplices(simplices):
    e = np.concatenate([simplices[:, [0, 1]], simplices[:, [1, 2]], simplices[:, [2, 0]]])
    return {tuple(sorted(map(int, r))) for r in e}


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("n", [10, 1000, 20000])
def test_same_edges_and_triangles_as_scipy(seed, n):
    pts = np.random.default_rng(seed).random((n, 2))
    t = lune.triangulate(pts)
    d = spatial.Delaunay(pts)
    assert {tuple(map(int, e)) for e in t.edges} == edge_set_of_simplices(d.simplices)
    assert {tuple(sorted(map(int, s))) for s in t.triangles} == \
        {tuple(sorted(map(int, s))) for s in d.simplices}
    assert set(map(int, t.hull)) == set(map(int, d.convex_hull.ravel()))


def test_voronoi_vertices_are_scipys_circumcentres():
    pts = np.random.default_rng(5).random((500, 2))
    v = lune.voronoi(pts)
    sv = spatial.Voronoi(pts)
    ours = np.round(v.vertices, 9)
    theirs = np.round(sv.vertices, 9)
    assert {tuple(r) for r in ours} == {tuple(r) for r in theirs}
    # Every bounded cell of scipy is a ring of ours with the same corners.
    tri = v.triangulation
    for i in range(0, 500, 25):
        region = sv.regions[sv.point_region[i]]
        ring = v.cell(i)
        if -1 in region:
            assert (ring < 0).sum() == 2
            continue
        assert {tuple(np.round(sv.vertices[k], 9)) for k in region} == \
            {tuple(np.round(v.vertices[k], 9)) for k in ring}
    assert len(tri) == 500
