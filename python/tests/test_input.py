"""Input: every numeric dtype and layout gives the same result; bad input is
a lune.Error (a ValueError) naming the row, never a crash; the interpreter is
released during computation."""

import sys
import threading
import time
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest

import lune

BASE = np.array([[0, 0], [4, 0], [0, 3], [4, 3], [2, 1], [1, 2], [3, 2]], dtype=np.float64)


def same(pts):
    t = lune.triangulate(pts)
    ref = lune.triangulate(BASE)
    assert np.array_equal(t.triangles, ref.triangles)
    assert np.array_equal(t.points, BASE)


@pytest.mark.parametrize("dtype", [np.float64, np.float32, np.float16, np.int8, np.int16,
                                   np.int32, np.int64, np.uint8, np.uint16, np.uint32,
                                   np.uint64, np.longdouble, ">f8", ">i4", "<f4", object])
def test_every_numeric_dtype(dtype):
    same(BASE.astype(dtype))


def test_any_strided_layout_and_sequences():
    same(np.asfortranarray(BASE))
    same(np.ascontiguousarray(BASE.T).T)
    wide = np.zeros((7, 5))
    wide[:, 1], wide[:, 3] = BASE[:, 0], BASE[:, 1]
    same(wide[:, 1::2])
    rev = BASE[::-1].copy()
    same(rev[::-1])
    big = np.repeat(BASE, 3, axis=0)
    same(big[::3])
    same(BASE.tolist())
    same([tuple(r) for r in BASE.tolist()])
    same(tuple(map(tuple, BASE.astype(int).tolist())))
    same([[Fraction(int(x)), np.int64(y)] for x, y in BASE])
    same(memoryview(BASE))
    raw = np.zeros(BASE.nbytes + 1, dtype=np.uint8)
    misaligned = np.frombuffer(raw.data, dtype=np.uint8, offset=1, count=BASE.nbytes).view(np.float64)
    misaligned = misaligned.reshape(-1, 2)
    assert not misaligned.flags.aligned
    raw[1:] = BASE.view(np.uint8).ravel()
    same(misaligned)
    ro = BASE.copy()
    ro.setflags(write=False)
    same(ro)


BAD = [
    ([[0, 0], [1, float("nan")], [2, 2]], "row 1: y = nan is not finite"),
    (np.array([[0, 0], [1, 1], [np.inf, 2]]), "row 2: x = inf is not finite"),
    (np.array([[0, 0], [-np.inf, 1]], dtype=np.float32), "row 1: x = -inf"),
    (np.zeros((4, 3)), "got shape (4, 3)"),
    (np.zeros(5), "got shape (5,)"),
    (np.zeros((2, 2, 2)), "got shape (2, 2, 2)"),
    ([], "no points"),
    (np.zeros((0, 2)), "no points"),
    ([[0, 0], [1, 2, 3]], "row 1: expected two coordinates (x, y), found 3"),
    ([[0, 0], [1]], "row 1: expected two coordinates (x, y), found 1"),
    ([[0, 0], 5], "row 1: 5 is not a pair"),
    ([[0, 0], "ab"], "row 1: 'ab' is a string"),
    ([[0, 0], ["1", 2]], "row 1: x = '1' is a string"),
    ([[0, 0], [None, 2]], "row 1: x = None is not a number"),
    (np.array([[0, 0], [None, 2]], dtype=object), "row 1: x = None is not a number"),
    (np.array([[0, 0], [1, "a"]], dtype=object), "row 1: y = 'a' is a string"),
    (np.array([["a", "b"]]), "row 0"),
    (np.array([[True, False]]), "booleans are not coordinates"),
    ([[True, 1]], "row 0: x = True is a bool"),
    (np.array([[1 + 2j, 0]]), "complex numbers"),
    (np.array([[0, 0], [2**53 + 1, 0]], dtype=np.int64), "row 1: x = 9007199254740993 has no exact float64"),
    ([[0, 0], [0, 2**70]], "row 1: y = 1180591620717411303424 has no exact float64"),
    ([[0, 0], [Decimal("0.1"), 0]], "row 1: x = Decimal('0.1') has no exact float64"),
    ([[0, 0], [Fraction(1, 3), 0]], "row 1: x = Fraction(1, 3) has no exact float64"),
    ("0 0\n1 1", "a string"),
    ({"x": 1}, "points"),
]


def test_every_finite_span_is_triangulated():
    # Issue 19 item 1: the predicates are exact on all of float64, so no finite set is
    # refused (this span was, before).
    t = lune.triangulate([[0, 0], [1e-300, 0], [1e300, 1]])
    assert t.triangles.shape == (1, 3)
    assert lune.graph([[0, 0], [1e-300, 0], [1e300, 1], [5e-324, 1e308]], "rng").edges.shape[0] >= 3


@pytest.mark.parametrize("pts,message", BAD, ids=[m for _, m in BAD])
def test_bad_points_raise_a_value_error_naming_the_row(pts, message):
    for f in (lune.triangulate, lambda p: lune.graph(p, "rng"), lune.voronoi,
              lambda p: lune.reconstruct(p, "cr")):
        with pytest.raises(lune.Error) as e:
            f(pts)
        assert isinstance(e.value, ValueError)
        assert message in str(e.value), str(e.value)


def test_a_longdouble_that_is_not_a_float64_is_refused():
    if np.finfo(np.longdouble).nmant <= 52:
        pytest.skip("longdouble is float64 here")
    pts = np.array([[0, 0], [1, 1], [1, 0]], dtype=np.longdouble)
    pts[2, 0] = np.longdouble(1) + np.finfo(np.longdouble).eps
    with pytest.raises(lune.Error, match="row 2"):
        lune.triangulate(pts)


PTS = np.random.default_rng(0).random((50, 2))

BAD_CALLS = [
    (lambda: lune.graph(PTS, "voronoi"), "unknown graph kind `voronoi`"),
    (lambda: lune.graph(PTS, "beta"), "needs a parameter"),
    (lambda: lune.graph(PTS, "beta", beta=0.5), ">= 1"),
    (lambda: lune.graph(PTS, "beta=0.5"), ">= 1"),
    (lambda: lune.graph(PTS, "beta", beta=float("nan")), "finite"),
    (lambda: lune.graph(PTS, "beta=2", beta=2), "not both"),
    (lambda: lune.graph(PTS, "rng", beta=2), "beta does not apply to `rng`"),
    (lambda: lune.graph(PTS, "rng", hull="clip"), "--hull does not apply to `rng`"),
    (lambda: lune.graph(PTS, "cr", hull="open"), "hull `open`"),
    (lambda: lune.graph(PTS, "cr", radius=1.0), "--radius does not apply to `cr`"),
    (lambda: lune.graph(PTS, "crwn", radius=-1.0), "positive"),
    (lambda: lune.reconstruct(PTS, "rng"), "`rng` is a graph, not a reconstruction"),
    (lambda: lune.triangulate(PTS, algo="qhull"), "algo `qhull`"),
    (lambda: lune.sample("heart"), "unknown shape `heart`"),
    (lambda: lune.sample("square", eps=0.2), "sharp corners"),
    (lambda: lune.sample("circle", eps=-1), "eps"),
    (lambda: lune.sample("circle", n=0), "n 0"),
    (lambda: lune.sample("circle", n=10, eps=0.2), "at most one"),
    (lambda: lune.sample("circle", seed=-1), "seed"),
    (lambda: lune.sample("circle", per_sample=3), "per_sample needs noise"),
    (lambda: lune.sample("circle", noise=0.1, noise_kind="gauss"), "noise_kind"),
    (lambda: lune.evaluate(PTS, [[0, 50]], PTS, []), "edges row 0: index 50 out of range"),
    (lambda: lune.evaluate(PTS, [[0, 1]], PTS, [[0, -1]]), "truth_edges row 0: index -1"),
    (lambda: lune.evaluate(PTS, [[0.5, 1]], PTS, []), "not an index"),
    (lambda: lune.evaluate(PTS, [[0, 1, 2]], PTS, []), "got shape (1, 3)"),
    (lambda: lune.voronoi(PTS).cell(50), "out of range"),
    (lambda: lune.voronoi(PTS).clip(0, (1, 1, 0, 0)), "box"),
]


@pytest.mark.parametrize("call,message", BAD_CALLS, ids=[m for _, m in BAD_CALLS])
def test_bad_parameters_raise_a_value_error(call, message):
    with pytest.raises(lune.Error) as e:
        call()
    assert isinstance(e.value, ValueError)
    assert message in str(e.value), str(e.value)


def test_results_are_read_only():
    t = lune.triangulate(PTS)
    with pytest.raises(ValueError):
        t.edges[0, 0] = 7
    assert t.edges is t.edges  # cached, computed once


def test_the_interpreter_is_released_during_computation():
    """A second Python thread runs while lune triangulates: with a switch
    interval of 100 s it could run only if lune let go of the interpreter."""
    pts = np.random.default_rng(1).random((200_000, 2))
    ticks = [0]
    stop = threading.Event()

    def tick():
        while not stop.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    old = sys.getswitchinterval()
    th = threading.Thread(target=tick)
    th.start()
    try:
        time.sleep(0.05)  # blocking: the ticker runs
        sys.setswitchinterval(100.0)
        before = ticks[0]
        lune.triangulate(pts)
        during = ticks[0] - before
    finally:
        sys.setswitchinterval(old)
        stop.set()
        th.join()
    assert during > 0


def test_docstrings_show_in_help():
    for f in (lune.triangulate, lune.graph, lune.reconstruct, lune.voronoi, lune.sample,
              lune.evaluate, lune.methods):
        assert "Returns" in f.__doc__, f
    for c in (lune.Triangulation, lune.Graph, lune.Voronoi, lune.Sample):
        assert "Attributes" in c.__doc__
    assert issubclass(lune.Error, ValueError)
    assert "lune.Graph(" in repr(lune.graph(PTS, "rng"))
