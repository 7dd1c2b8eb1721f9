"""Shapes as NumPy arrays: round trips through the module and the database, zero-copy views,
and bad arrays refused with the mesh readers' messages."""
import numpy as np
import pytest

import partsynth

# A unit tetrahedron: 4 vertices, 4 faces, counter-clockwise seen from outside.
V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], dtype=np.int32)
LABELS = np.array([0, 0, 1, 1], dtype=np.int32)


def test_shape_round_trip_exact_and_views_without_copy():
    s = partsynth.Shape(V, F, LABELS, name="tet")
    assert (s.name, s.num_vertices, s.num_faces) == ("tet", 4, 4)
    assert np.array_equal(s.V, V) and s.V.dtype == np.float64
    assert np.array_equal(s.F, F) and s.F.dtype == np.int32
    assert np.array_equal(s.labels, LABELS)
    assert np.array_equal(s.components, np.zeros(4, np.int32))
    # Views into the C++ shape: two reads share memory, and they cannot be written.
    assert np.shares_memory(s.V, s.V)
    assert not s.V.flags.writeable and not s.F.flags.writeable
    with pytest.raises(ValueError):
        s.V[0, 0] = 5


def test_int64_faces_and_any_memory_order_give_the_same_shape():
    a = partsynth.Shape(V, F, LABELS)
    b = partsynth.Shape(np.asfortranarray(V), F.astype(np.int64), LABELS.astype(np.int64))
    c = partsynth.Shape(V[:, ::-1][:, ::-1], np.ascontiguousarray(F), list(LABELS))
    for other in (b, c):
        assert np.array_equal(a.V, other.V) and np.array_equal(a.F, other.F)
        assert np.array_equal(a.labels, other.labels)


def test_database_round_trip(tmp_path):
    db = partsynth.create(tmp_path / "c.psdb")
    db.set_labels(["seat", "legs"])
    assert db.add_shape("tet", V, F, LABELS)
    assert not db.add_shape("tet", V, F, LABELS), "an identical shape is not written again"
    assert db.shape_names() == ["tet"] and "tet" in db and len(db) == 1
    row = db.shapes()[0]
    assert (row["name"], row["num_vertices"], row["num_faces"]) == ("tet", 4, 4)
    s = partsynth.open(tmp_path / "c.psdb").load_shape("tet")
    assert np.array_equal(s.V, V) and np.array_equal(s.F, F) and np.array_equal(s.labels, LABELS)
    db.remove_shape("tet")
    assert db.shape_names() == []


def test_label_names_merge_by_name(tmp_path):
    db = partsynth.create(tmp_path / "c.psdb")
    db.set_labels(["seat", "legs"])
    # Raw label 0 = "back" (new, appended as label 2), 1 = "seat" (label 0).
    db.add_shape("tet", V, F, np.array([0, 0, 1, -1]), label_names=["back", "seat"])
    assert db.labels == ["seat", "legs", "back"]
    assert db.load_shape("tet").labels.tolist() == [2, 2, 0, -1]
    assert db.label_colors.shape == (3, 3)


def test_nan_coordinate_refused_with_the_readers_message():
    bad = V.copy()
    bad[1, 2] = np.nan
    with pytest.raises(partsynth.InputError) as e:
        partsynth.Shape(bad, F, name="tet")
    assert str(e.value) == "tet: vertex 1: non-finite coordinate (nan)"
    assert (e.value.file, e.value.element, e.value.problem) == ("tet", "vertex 1", "non-finite coordinate (nan)")


@pytest.mark.parametrize("dtype", [np.int32, np.int64])
def test_out_of_range_index_refused_with_the_readers_message(dtype):
    bad = F.astype(dtype)
    bad[2, 1] = 7
    with pytest.raises(partsynth.InputError) as e:
        partsynth.Shape(V, bad, name="tet")
    assert str(e.value) == "tet: face 2: vertex index 7 out of range [0, 4)"


def test_index_beyond_int32_is_not_wrapped():
    bad = F.astype(np.int64)
    bad[0, 0] = 2**32  # would wrap to 0 in a plain int32 cast
    with pytest.raises(partsynth.InputError, match=r"face 0: vertex index 4294967296 out of range"):
        partsynth.Shape(V, bad)


def test_wrong_array_shapes_are_usage_errors():
    with pytest.raises(partsynth.UsageError, match=r"V must be an n×3 array, got shape \(4, 2\)"):
        partsynth.Shape(V[:, :2], F)
    with pytest.raises(partsynth.UsageError, match="F must hold integers"):
        partsynth.Shape(V, F.astype(np.float64))
    with pytest.raises(partsynth.UsageError, match=r"labels must be a 1-D array of one integer per face \(4\)"):
        partsynth.Shape(V, F, np.zeros(3, np.int32))


def test_label_out_of_the_databases_range_is_refused(tmp_path):
    db = partsynth.create(tmp_path / "c.psdb")
    db.set_labels(["seat"])
    with pytest.raises(partsynth.InputError, match="out of range"):
        db.add_shape("tet", V, F, np.array([0, 0, 3, 0]))
    assert db.shape_names() == [], "nothing half-written"


@pytest.mark.parametrize("dtype", [np.int32, np.int64])
def test_bad_label_and_huge_coordinate_refused_with_the_readers_messages(dtype):
    with pytest.raises(partsynth.InputError) as e:
        partsynth.Shape(V, F, np.array([0, 0, -2, 0], dtype=dtype), name="tet")
    assert str(e.value) == "tet: face 2: label -2 is invalid (labels are >= 0, or -1 for unlabeled)"
    far = V.copy()
    far[3, 0] = -1e13
    with pytest.raises(partsynth.InputError, match=r"^tet: vertex 3: coordinate -1e\+?13 is outside the accepted range"):
        partsynth.Shape(far, F.astype(dtype), name="tet")
    inf = V.copy()
    inf[0, 1] = np.inf
    with pytest.raises(partsynth.InputError, match=r"^tet: vertex 0: non-finite coordinate \(inf\)$"):
        partsynth.Shape(inf, F.astype(dtype), name="tet")
