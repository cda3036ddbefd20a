"""lune.read: the formats every `lune` command reads, with the CLI's errors (issue 16 item 2:
"... the Python package")."""

import numpy as np
import pytest

import lune


def test_every_format_gives_the_same_points(tmp_path):
    pts = [(0.0, 0.0), (1.5, 0.0), (0.25, 2.0), (-1.0, 0.5)]
    plain = "".join(f"{x} {y}\n" for x, y in pts)
    csv = "x,y\n" + "".join(f"{x},{y}\n" for x, y in pts)
    three = "".join(f"{x}\t{y}\t7\r" for x, y in pts)
    node = f"{len(pts)} 2 0 0\n" + "".join(f"{k} {x} {y}\n" for k, (x, y) in enumerate(pts))
    geo = '{"type": "MultiPoint", "coordinates": [%s]}' % ", ".join(f"[{x}, {y}]" for x, y in pts)
    want = np.array(pts)
    for name, text, kw in [
        ("p.txt", plain, {}),
        ("p.csv", csv, {}),
        ("p.tsv", three, {"columns": "1,2"}),
        ("p.node", node, {}),
        ("p.geojson", geo, {}),
    ]:
        f = tmp_path / name
        f.write_text(text)
        got, edges = lune.read(f, **kw)
        assert edges is None, name
        np.testing.assert_array_equal(got, want, err_msg=name)
        got, _ = lune.read(text.encode(), format="node" if name.endswith(".node") else None, **kw)
        np.testing.assert_array_equal(got, want, err_msg=name)


def test_a_sampled_ply_gives_its_truth_edges(cli, tmp_path):
    ply = cli("sample", "circle", "--n", "12", "--format", "ply").stdout
    pts, edges = lune.read(ply)
    assert pts.shape == (12, 2)
    assert edges.shape == (12, 2)
    assert lune.reconstruct(pts, "curve").edges.tolist() == sorted(
        sorted(e) for e in edges.tolist())


@pytest.mark.parametrize("source, kw, needle", [
    (b"0 0\n1 x\n", {}, "line 2"),
    (b"0 0 1\n1 0 1\n", {}, "--columns"),
    (b"", {}, "no points"),
    (b"ply\nformat binary_big_endian 1.0\nend_header\n", {}, "line 2"),
    (b"0 0\n", {"format": "pdf"}, "unknown input format"),
    (b"0 0\n", {"columns": "0,1"}, "columns"),
])
def test_bad_files_raise_with_the_line(source, kw, needle):
    with pytest.raises(lune.Error, match=needle):
        lune.read(source, **kw)


def test_a_missing_file_and_a_bad_source_raise():
    with pytest.raises(lune.Error, match="no-such-file"):
        lune.read("no-such-file.txt")
    with pytest.raises(lune.Error, match="path"):
        lune.read(42)
