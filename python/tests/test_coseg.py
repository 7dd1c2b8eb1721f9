"""The COSEG chairs (real data, ../shared/datasets): the module's import, co-analysis, evaluation
and relations equal what the CLI gives on the same input."""
import json
import shutil

import numpy as np
import pytest

import partsynth
from conftest import cli, cli_json, coseg_chairs


@pytest.fixture(scope="module")
def chairs(tmp_path_factory):
    src = coseg_chairs()
    d = tmp_path_factory.mktemp("coseg")
    py = d / "py.psdb"
    report = partsynth.import_collection(src, py, label_names=src / "labels.csv")
    cli("import", src, "-o", d / "cli.psdb", "--label-names", src / "labels.csv")
    return src, d, py, report


def test_import_labels_equal_the_cli(chairs):
    src, d, py, report = chairs
    a, b = partsynth.open(py), partsynth.open(d / "cli.psdb")
    assert report["shapes"] == 23 and report["faces"] == 191144
    assert a.labels == b.labels and sorted(a.labels) == ["back", "legs", "seat"]
    assert a.shape_names() == b.shape_names()
    for name in a.shape_names():
        sa, sb = a.load_shape(name), b.load_shape(name)
        assert np.array_equal(sa.labels, sb.labels), name
        assert np.array_equal(sa.V, sb.V) and np.array_equal(sa.F, sb.F), name
    info = cli_json("info", py)
    assert info["shapes"] == 23


def test_coanalysis_labels_and_evaluation_equal_the_cli(chairs, tmp_path):
    src, d, _, _ = chairs
    py, other = tmp_path / "py.psdb", tmp_path / "cli.psdb"
    partsynth.import_collection(src, py, no_labels=True)
    shutil.copy(py, other)
    stages = []
    r = partsynth.open(py).coanalyze(progress=lambda s, n, t: stages.append(s))
    c = cli_json("coanalyze", other)
    assert r["labels"] == c["labels"] and r["num_labels"] == 3
    assert r["label_statistics"] == c["label_statistics"]
    assert [s for s in dict.fromkeys(stages)] == ["features", "segment", "cluster", "refine", "write"]
    a, b = partsynth.open(py), partsynth.open(other)
    for name in a.shape_names():
        assert np.array_equal(a.load_shape(name).labels, b.load_shape(name).labels), name
    ev = a.evaluate(src / "gt", label_names=src / "labels.csv")
    ce = cli_json("eval", other, "--gt", src / "gt", "--label-names", src / "labels.csv")
    assert ev["overall"] == ce["overall"] and ev["matching"] == ce["matching"]
    assert ev["shapes"] == {s["shape"]: s["accuracy"] for s in ce["shapes"]}
    assert ev["overall"] >= 0.95  # the defaults (refinement on): 0.959, docs/BENCHMARKS.md


def test_relations_equal_the_cli(chairs):
    _, d, py, _ = chairs
    db = partsynth.open(py)
    r = db.analyze()
    assert r["computed"] == 23
    cli("analyze", d / "cli.psdb")
    cli_rel = cli_json("relations", d / "cli.psdb", "--edges")["relations"]
    rel = db.relations()
    assert [x.name for x in rel] == [x["name"] for x in cli_rel]
    for x, c in zip(rel, cli_rel):
        assert x.to_dict() == c
        # The arrays hold the same numbers as the CLI's JSON.
        assert np.array_equal(x.variance, c["variance"]) and x.kept.tolist() == c["kept"]
        assert np.array_equal(x.covariance, c["covariance"])
        assert np.array_equal(x.features, [e["x"] for e in c["edges"]])
        assert np.array_equal(x.scores.reshape(len(c["edges"]), -1), [e["y"] for e in c["edges"]])
        assert x.edge_shapes.tolist() == [e["shape"] for e in c["edges"]]
        assert x.mode == c["mode"] and x.num_params == c["num_params"]
        assert np.array_equal(x.pc_variances, c["pc_variances"])
    assert len(rel) >= 2


def test_features_are_views_per_shape(chairs):
    _, _, py, _ = chairs
    db = partsynth.open(py)
    f = db.features(weights={"sdf": 0, "sc": 0, "agd": 0})  # the inexpensive ones
    assert list(f) == db.shape_names()
    first = f[db.shape_names()[0]]
    assert set(first) == {"gc", "cf", "normal", "base"}
    n = db.shapes()[0]["num_faces"]
    for v in first.values():
        assert v.shape == (n,) and v.dtype == np.float64 and np.isfinite(v).all()
        assert not v.flags.writeable and not v.flags.owndata  # a view into the C++ result
