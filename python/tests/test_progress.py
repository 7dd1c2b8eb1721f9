"""Progress callbacks and the GIL: long calls report their stages and let other threads run."""
import threading

import partsynth
from conftest import cli


def test_import_and_analyze_report_every_stage_to_its_total(tmp_path):
    cli("sample", "--family", "chairs", "--count", 30, "-o", tmp_path / "chairs")
    calls = []
    report = partsynth.import_collection(tmp_path / "chairs", tmp_path / "c.psdb",
                                         progress=lambda *a: calls.append(a))
    assert report["shapes"] == 30 and report["written"] == 30 and report["skipped"] == 0
    stages = [c[0] for c in calls]
    assert stages[0] == "read" and stages[-1] == "import"
    assert ("read", 30, 30) in calls and ("import", 30, 30) in calls
    for stage in ("read", "import"):
        done = [c[1] for c in calls if c[0] == stage]
        assert done == sorted(done), "counts only grow"
    db = partsynth.open(tmp_path / "c.psdb")
    calls.clear()
    r = db.analyze(progress=lambda *a: calls.append(a))
    assert r["computed"] == 30 and ("analyze", 30, 30) in calls


def test_other_python_threads_run_during_a_long_call(tmp_path):
    cli("sample", "--family", "chairs", "--count", 30, "-o", tmp_path / "chairs")
    partsynth.import_collection(tmp_path / "chairs", tmp_path / "c.psdb")
    db = partsynth.open(tmp_path / "c.psdb")
    ticks = []
    started = threading.Event()
    stop = threading.Event()

    def count():
        started.set()
        while not stop.is_set():
            ticks.append(1)
            stop.wait(0.001)

    t = threading.Thread(target=count)
    t.start()
    started.wait()
    during = []
    db.analyze(progress=lambda stage, done, total: during.append(len(ticks)))
    stop.set()
    t.join()
    # The counter thread advanced between the callback's calls: the GIL was released.
    assert len(during) >= 2 and during[-1] > during[0]


def test_reimport_skips_unchanged_shapes(tmp_path):
    cli("sample", "--family", "chairs", "--count", 20, "-o", tmp_path / "chairs")
    partsynth.import_collection(tmp_path / "chairs", tmp_path / "c.psdb")
    again = partsynth.import_collection(tmp_path / "chairs", tmp_path / "c.psdb")
    assert (again["written"], again["skipped"]) == (0, 20)
