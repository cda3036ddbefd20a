"""The package's results equal the CLI's on the same points, byte for byte
through the edge lists (and exactly, float for float, through the points)."""

import json

import numpy as np
import pytest

import lune
from conftest import edge_lines


def point_sets():
    rng = np.random.default_rng(7)
    uniform = rng.random((300, 2))
    # Snapped to a coarse grid: ties of every kind, and exact duplicates.
    grid = np.round(rng.random((200, 2)) * 12) / 4
    circle = lune.sample("ellipse", eps=0.25, seed=3).points
    noisy = lune.sample("blob", eps=0.2, noise=0.1, per_sample=3, noise_kind="disk", seed=1).points
    return {"uniform": uniform, "grid": grid, "ellipse": circle, "noisy": noisy}


SETS = point_sets()


def kinds():
    out = []
    for m in lune.methods():
        if "beta" in m["params"]:
            out += [f"{m['name']}=1.5", f"{m['name']}=2"]
        else:
            out.append(m["name"])
    return out


@pytest.mark.parametrize("name", sorted(SETS))
@pytest.mark.parametrize("kind", kinds())
def test_graph_edges_equal_the_cli_byte_for_byte(cli, point_file, name, kind):
    pts = SETS[name]
    f = point_file(pts)
    g = lune.graph(pts, kind)
    assert g.kind == kind
    out = cli("graph", kind, "--format", "edges", f).stdout
    assert edge_lines(g.edges) == out
    js = json.loads(cli("graph", kind, f).stdout)
    assert np.array_equal(np.array(js["points"], dtype=np.float64).reshape(-1, 2), g.points)
    assert np.array_equal(np.array(js["edges"], dtype=np.int64).reshape(-1, 2), g.edges)
    assert g.stats["edges"] == len(g.edges)


@pytest.mark.parametrize("hull", ["finite", "infinite", "clip"])
@pytest.mark.parametrize("kind", ["cr", "crwn"])
def test_hull_policies_equal_the_cli(cli, point_file, kind, hull):
    pts = SETS["noisy"] if kind == "crwn" else SETS["ellipse"]
    f = point_file(pts)
    g = lune.reconstruct(pts, kind, hull=hull)
    assert g.hull == hull
    assert edge_lines(g.edges) == cli("graph", kind, "--hull", hull, "--format", "edges", f).stdout
    # CR's rule, decided exactly, shows in the display values: max(d_i, d_j) < |pq|.
    assert len(g.deleted) == len(g.deleted_length) == len(g.deleted_d_i)
    assert np.all(np.maximum(g.deleted_d_i, g.deleted_d_j) <= g.deleted_length * (1 + 1e-12))


def test_crwn_radius_equals_the_cli_and_is_in_input_units(cli, point_file):
    pts = SETS["noisy"]
    f = point_file(pts)
    g = lune.reconstruct(pts, "crwn", radius=0.05)
    assert g.radius == 0.05
    js = json.loads(cli("graph", "crwn", "--radius", "0.05", f).stdout)
    assert np.array_equal(np.array(js["points"]), g.points)
    assert edge_lines(g.edges) == edge_lines(js["edges"])
    # Far from 1 (the triangulation rescales by a power of two): still input units.
    big = pts * 2.0**400
    gb = lune.reconstruct(big, "crwn", radius=0.05 * 2.0**400)
    assert np.array_equal(gb.points, g.points * 2.0**400)
    assert np.array_equal(gb.edges, g.edges)


@pytest.mark.parametrize("algo", ["dc", "bw"])
@pytest.mark.parametrize("name", sorted(SETS))
def test_triangulate_equals_the_cli(cli, point_file, name, algo):
    pts = SETS[name]
    t = lune.triangulate(pts, algo=algo)
    js = json.loads(cli("triangulate", "--algo", algo, point_file(pts)).stdout)
    assert np.array_equal(np.array(js["triangles"]).reshape(-1, 3), t.triangles)
    assert np.array_equal(np.array(js["edges"]).reshape(-1, 2), t.edges)
    assert np.array_equal(np.array(js["points"]), t.points)


def test_a_triangulation_is_reused_with_the_same_result():
    pts = SETS["grid"]
    t = lune.triangulate(pts)
    for kind in ["rng", "cr", "curve-noisy"]:
        a, b = lune.graph(t, kind), lune.graph(pts, kind)
        assert np.array_equal(a.edges, b.edges) and np.array_equal(a.points, b.points)
        assert a.timings["triangulate_s"] == 0.0


def test_sample_equals_the_cli(cli, tmp_path):
    truth = tmp_path / "truth.txt"
    out = cli("sample", "limacon", "--eps", "0.3", "--seed", "5", "--jitter", "0.2",
              "--truth", truth).stdout.decode()
    s = lune.sample("limacon", eps=0.3, seed=5, jitter=0.2)
    pts = np.array([[float(v) for v in line.split()] for line in out.splitlines()])
    assert np.array_equal(pts, s.points)
    assert truth.read_bytes() == edge_lines(s.edges)
    noisy = cli("sample", "star", "--n", "60", "--noise", "0.1", "--outliers", "5",
                "--seed", "2").stdout.decode()
    s = lune.sample("star", n=60, noise=0.1, outliers=5, seed=2)
    pts = np.array([[float(v) for v in line.split()] for line in noisy.splitlines()])
    assert np.array_equal(pts, s.points)


def test_evaluate_equals_the_cli(cli, point_file, tmp_path):
    s = lune.sample("blob", eps=0.3, seed=1)
    f = point_file(s.points)
    truth = tmp_path / "truth.txt"
    truth.write_bytes(edge_lines(s.edges))
    for kind in ["cr", "crwn", "rng"]:
        g = lune.graph(s.points, kind)
        out = tmp_path / f"{kind}.json"
        out.write_bytes(cli("graph", kind, f).stdout)
        want = json.loads(cli("eval", "--truth", truth, "--points", f, "--format", "json", out).stdout)
        got = lune.evaluate(g.points, g.edges, s.points, s.edges)
        assert got == want, kind


def test_methods_are_the_table_the_cli_lists(cli):
    help_text = cli("graph", "--help").stdout.decode()
    rows = lune.methods()
    assert len(rows) == len({r["name"] for r in rows}) >= 16
    for r in rows:
        assert f"  {r['syntax']}" in help_text
        assert r["family"] in ("graph", "reconstruction")
        assert r["new_points"] == (r["name"] in ("crwn", "curve-noisy"))
