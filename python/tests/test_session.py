"""Exploration sessions: the same steps through the module's methods, through its run_script and
through `partsynth synth --script` give the same shape; undo / redo; export; result arrays."""
import json

import numpy as np
import pytest

import partsynth
from conftest import SOURCE_DIR, cli

SCRIPT = SOURCE_DIR / "docs" / "examples" / "chair.json"


def replay_with_methods(session):
    """docs/examples/chair.json, one method call per step."""
    session.select_shape(first_with_labels=["back", "seat", "legs"], without_labels=["arm"])
    session.select_edge("legs", "seat")
    session.set_parameters(range_fraction=[0.8])
    fits = session.best_fit(all_relations=True, omega=5, k=5, exclude_self=True)
    session.exchange(best_fit=1)
    session.select_edge("back", "seat")
    session.set_parameters(range_fraction=[0.75, 0.4])
    session.best_fit(all_relations=True, omega=5, k=5, exclude_self=True)
    session.exchange(best_fit=1)
    return fits


def test_methods_and_run_script_equal_synth_script(sample_chairs, tmp_path):
    # The same file name in three folders: an OBJ names its .mtl (mtllib shape.mtl).
    for d in ("cli", "methods", "script"):
        (tmp_path / d).mkdir()
    out = tmp_path / "cli" / "shape.obj"
    cli_steps = json.loads(cli("synth", sample_chairs, "--script", SCRIPT, "-o", out, "--json").stdout)["steps"]
    db = partsynth.open(sample_chairs)
    s = db.session()
    fits = replay_with_methods(s)
    assert len(fits) == 5 and fits[0]["rank"] == 1
    s.export(tmp_path / "methods" / "shape.obj")
    assert (tmp_path / "methods" / "shape.obj").read_bytes() == out.read_bytes()
    assert (tmp_path / "methods" / "shape.mtl").read_bytes() == out.with_suffix(".mtl").read_bytes()
    t = db.session()
    reports = t.run_script(SCRIPT)
    assert reports == cli_steps
    t.export(tmp_path / "script" / "shape.obj")
    assert (tmp_path / "script" / "shape.obj").read_bytes() == out.read_bytes()


def test_undo_redo_and_result_arrays(sample_chairs, tmp_path):
    s = partsynth.open(sample_chairs).session()
    assert not s.has_shape
    replay_with_methods(s)
    after = s.result()
    assert s.can_undo and not s.can_redo
    s.undo()
    before = s.result()
    assert s.can_redo
    assert not (before["F"].shape == after["F"].shape and np.array_equal(before["V"], after["V"]))
    s.redo()
    again = s.result()
    assert np.array_equal(again["V"], after["V"]) and np.array_equal(again["F"], after["F"])
    assert np.array_equal(again["labels"], after["labels"])
    # Arrays: #F rows everywhere, provenance into the collection's shapes and parts.
    n = after["F"].shape[0]
    assert after["V"].shape[1] == 3 and after["F"].dtype == np.int32
    assert after["labels"].shape == (n,) and after["part"].shape == (n,)
    assert after["provenance"].shape == (n, 3)
    assert after["F"].max() < after["V"].shape[0]
    sources = set(after["provenance"][:, 0].tolist())
    assert len(sources) >= 2, "an exchange brings in faces of another shape"
    assert all(0 <= i < len(after["source_shapes"]) for i in sources)
    assert not after["V"].flags.writeable
    # The state lists the parts with their labels.
    state = s.state()
    assert len(state["parts"]) == len(after["part_labels"])
    # Export formats.
    for ext in ("obj", "ply", "glb"):
        s.export(tmp_path / f"chair.{ext}")
        assert (tmp_path / f"chair.{ext}").stat().st_size > 1000


def test_step_errors_are_usage_errors_and_change_nothing(sample_chairs):
    s = partsynth.open(sample_chairs).session()
    with pytest.raises(partsynth.UsageError, match=r"^session: step 0 \(select_shape\): "):
        s.select_shape("no-such-chair")
    s.select_shape(first_with_labels=["back", "seat", "legs"])
    size = s.history_size
    with pytest.raises(partsynth.UsageError, match=r"step \d+ \(select_edge\)"):
        s.select_edge("back", "legs")  # not adjacent on a chair
    assert s.history_size == size
    with pytest.raises(partsynth.InputError, match="set_parameters"):
        s.set_parameters(values="high")  # rejected by the script validator
    with pytest.raises(partsynth.UsageError):
        s.exchange(best_fit=1)  # no best_fit step yet
