"""Shared fixtures: the `lune` CLI binary (to compare against) and point files."""

import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]


def _find_cli():
    env = os.environ.get("LUNE")
    if env:
        return str(Path(env).resolve())
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    for profile in ("release", "debug"):
        p = target / profile / "lune"
        if p.is_file():
            return str(p)
    if shutil.which("cargo") is None:
        pytest.fail("no lune binary: set LUNE or build it (cargo build -p lune-cli)")
    subprocess.run(
        ["cargo", "build", "-p", "lune-cli", "--bin", "lune", "--locked"],
        cwd=ROOT, check=True,
    )
    return str(target / "debug" / "lune")


@pytest.fixture(scope="session")
def cli():
    """Runs the lune binary: cli(args..., input=bytes) -> CompletedProcess."""
    binary = _find_cli()

    def run(*args, check=True):
        r = subprocess.run([binary, *map(str, args)], capture_output=True)
        if check and r.returncode != 0:
            raise AssertionError(f"lune {' '.join(map(str, args))}: {r.stderr.decode()}")
        return r

    return run


def write_points(path, pts):
    """Writes `x y` lines in the shortest repr (parses back to the same f64)."""
    pts = np.asarray(pts, dtype=np.float64)
    path.write_text("".join(f"{float(x)!r} {float(y)!r}\n" for x, y in pts))
    return path


def edge_lines(edges):
    """The bytes `lune graph KIND --format edges` writes for these edges."""
    return "".join(f"{i} {j}\n" for i, j in np.asarray(edges).reshape(-1, 2)).encode()


@pytest.fixture
def point_file(tmp_path):
    counter = iter(range(1_000_000))

    def make(pts):
        return write_points(tmp_path / f"points{next(counter)}.txt", pts)

    return make
