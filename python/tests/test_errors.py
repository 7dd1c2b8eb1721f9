"""Every C++ error type arrives as its Python exception with the CLI's message."""
import numpy as np
import pytest

import partsynth
from conftest import cli, cli_error

V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], dtype=np.int32)


def test_hierarchy():
    for t in (partsynth.InputError, partsynth.UsageError, partsynth.StoreError, partsynth.Cancelled):
        assert issubclass(t, partsynth.Error)
    assert issubclass(partsynth.Error, RuntimeError)
    assert issubclass(partsynth.InputError, ValueError) and issubclass(partsynth.UsageError, ValueError)


def test_store_error_same_message_as_the_cli(tmp_path):
    f = tmp_path / "notes.psdb"
    f.write_text("not a database\n")
    with pytest.raises(partsynth.StoreError) as e:
        partsynth.open(f)
    assert str(e.value) == cli_error("info", f)
    assert str(e.value) == f"{f}: not a partsynth database"
    assert f.read_text() == "not a database\n", "a rejected file is never modified"


def test_usage_error_same_message_as_the_cli(tmp_path):
    db = partsynth.create(tmp_path / "c.psdb")
    db.add_shape("tet", V, F)
    with pytest.raises(partsynth.UsageError) as e:
        db.load_shape("chair")
    assert str(e.value) == cli_error("export", tmp_path / "c.psdb", "-s", "chair", "-o", tmp_path / "x.obj")


def test_input_error_same_message_as_the_cli(tmp_path):
    src = tmp_path / "bad"
    src.mkdir()
    (src / "a.off").write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n")
    with pytest.raises(partsynth.InputError) as e:
        partsynth.import_collection(src, tmp_path / "bad.psdb")
    assert str(e.value) == cli_error("import", src, "-o", tmp_path / "bad-cli.psdb")
    assert e.value.file == str(src / "a.off") and "out of range" in e.value.problem
    assert not (tmp_path / "bad.psdb").exists(), "nothing half-written"


def test_option_errors_are_usage_errors(tmp_path):
    db = partsynth.create(tmp_path / "c.psdb")
    db.add_shape("tet", V, F)
    with pytest.raises(partsynth.UsageError, match="--up must be one of x, y, z"):
        db.analyze(up="w")
    with pytest.raises(partsynth.UsageError, match="unknown feature 'curvature'"):
        db.features(weights={"curvature": 1})
    with pytest.raises(partsynth.UsageError, match="clusters: expected a count >= 1 or 'auto'"):
        db.coanalyze(clusters=0)
    with pytest.raises(partsynth.UsageError, match="not been analyzed|not analyzed|analyze"):
        db.session()


def test_cancelled_when_the_progress_callback_returns_false(tmp_path):
    cli("sample", "--family", "chairs", "--count", 40, "-o", tmp_path / "chairs")
    seen = []

    def stop(stage, done, total):
        seen.append(stage)
        return False if stage == "import" else None

    with pytest.raises(partsynth.Cancelled) as e:
        partsynth.import_collection(tmp_path / "chairs", tmp_path / "c.psdb", progress=stop)
    assert "stopped" in str(e.value)
    assert "import" in seen
    assert not (tmp_path / "c.psdb").exists(), "a stopped import leaves no database"


def test_a_raising_callback_stops_the_import_and_its_exception_propagates(tmp_path):
    cli("sample", "--family", "chairs", "--count", 40, "-o", tmp_path / "chairs")

    class Stop(Exception):
        pass

    def boom(stage, done, total):
        if stage == "import":
            raise Stop()

    with pytest.raises(Stop):
        partsynth.import_collection(tmp_path / "chairs", tmp_path / "c.psdb", progress=boom)
    assert not (tmp_path / "c.psdb").exists()
