"""The type stubs (python/lune.pyi) name exactly what the module has, and
every attribute of each result class."""

import ast
from pathlib import Path

import numpy as np

import lune

STUB = Path(__file__).resolve().parents[1] / "lune.pyi"


def stub_tree():
    return ast.parse(STUB.read_text())


def test_the_stub_lists_every_public_name():
    tree = stub_tree()
    public = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    assert public == {k for k in lune.__all__ if k != "__version__"}
    all_ = next(n for n in tree.body if isinstance(n, ast.Assign)
                and getattr(n.targets[0], "id", "") == "__all__")
    assert sorted(ast.literal_eval(all_.value)) == sorted(lune.__all__)


def test_every_stub_attribute_exists_on_the_result():
    pts = np.random.default_rng(0).random((40, 2))
    t = lune.triangulate(pts)
    objects = {
        "Triangulation": t,
        "Voronoi": lune.voronoi(t),
        "Graph": lune.graph(t, "cr"),
        "Sample": lune.sample("circle", n=20),
    }
    for node in stub_tree().body:
        if isinstance(node, ast.ClassDef) and node.name in objects:
            obj = objects[node.name]
            names = {f.name for f in node.body if isinstance(f, ast.FunctionDef)}
            for name in names - {"__len__"}:
                assert hasattr(obj, name), (node.name, name)
            runtime = {n for n in dir(obj) if not n.startswith("_")}
            assert runtime <= names, (node.name, runtime - names)
