"""partsynth-dask (docs/SCALE.md): the per-shape stages on a Dask LocalCluster of 2 worker
processes give a database equal to the single-process CLI's (labels of every face, label names,
relations); a killed client loses no stored batch and a rerun computes only the missing shapes;
a killed worker loses nothing."""
import json
import os
import shutil
import signal
import subprocess

import numpy as np
import psutil
import pytest

import partsynth
from conftest import cli

distributed = pytest.importorskip("distributed", reason="python3-distributed is not installed "
                                  "(tools/install-deps.sh all)")

COUNT = 12
COANALYZE = ["--clusters", "4"]


def dask_cli():
    exe = os.environ.get("PARTSYNTH_DASK")
    if not exe or not os.access(exe, os.X_OK):
        pytest.fail(f"partsynth-dask {exe} is missing: build the Python module (PARTSYNTH_DASK names it)")
    return exe


def run_dask(*args, check=True):
    p = subprocess.run([dask_cli(), *map(str, args)], capture_output=True, text=True, timeout=300)
    if check:
        assert p.returncode == 0, f"partsynth-dask {' '.join(map(str, args))} failed ({p.returncode}):\n{p.stderr}"
    return p


def run_dask_json(*args):
    return json.loads(run_dask(*args, "--json").stdout)


@pytest.fixture(scope="module")
def collection(tmp_path_factory):
    """The imported sample chairs, and a copy co-analyzed and analyzed by the CLI."""
    d = tmp_path_factory.mktemp("dask")
    cli("sample", "--family", "chairs", "--count", COUNT, "--seed", 3, "-o", d / "chairs")
    cli("import", d / "chairs", "-o", d / "base.psdb")
    shutil.copy(d / "base.psdb", d / "cli.psdb")
    cli("coanalyze", d / "cli.psdb", *COANALYZE)
    cli("analyze", d / "cli.psdb")
    return d


@pytest.fixture(scope="module")
def cluster():
    """A LocalCluster of 2 worker processes (one thread each) and a client to it."""
    c = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                 dashboard_address=None)
    client = distributed.Client(c)
    yield c, client
    client.close()
    c.close()


def fresh(collection, name):
    shutil.copy(collection / "base.psdb", collection / name)
    return collection / name


def assert_labels_equal(a_path, b_path):
    a, b = partsynth.open(a_path), partsynth.open(b_path)
    assert a.labels == b.labels
    assert a.shape_names() == b.shape_names()
    for name in a.shape_names():
        assert np.array_equal(a.load_shape(name).labels, b.load_shape(name).labels), name


def assert_relations_equal(a_path, b_path):
    ra, rb = partsynth.open(a_path).relations(), partsynth.open(b_path).relations()
    assert [r.name for r in ra] == [r.name for r in rb] and ra
    for x, y in zip(ra, rb):
        assert x.to_dict() == y.to_dict(), x.name


def test_the_database_equals_the_single_process_run(collection, cluster):
    db = fresh(collection, "dask.psdb")
    address = cluster[0].scheduler_address
    r = run_dask_json(address, "coanalyze", db, *COANALYZE)
    # Every per-shape result came from the workers; the client computed none of them.
    assert r["dask"]["workers"] == 2 and r["dask"]["shapes"] == COUNT
    assert r["dask"]["features_computed"] == COUNT and r["dask"]["segmentations_computed"] == COUNT
    assert r["features_computed"] == 0 and r["features_cached"] == COUNT
    assert r["dask"]["bytes_to_workers"] > 0 and r["dask"]["bytes_from_workers"] > 0
    assert_labels_equal(db, collection / "cli.psdb")
    a = run_dask_json(address, "analyze", db)
    assert a["dask"]["graphs_computed"] == COUNT and a["computed"] == 0 and a["reused"] == COUNT
    assert_relations_equal(db, collection / "cli.psdb")
    # A rerun finds everything stored.
    again = run_dask_json(address, "analyze", db)
    assert again["dask"]["graphs_computed"] == 0 and again["dask"]["shapes"] == 0


def test_a_killed_client_loses_no_stored_batch_and_a_rerun_resumes(collection, cluster):
    db = fresh(collection, "killed.psdb")
    # The client starts its own local cluster and stores every 2 shapes; it is killed (SIGKILL,
    # no clean-up) as soon as it reports its first stored batch.
    p = subprocess.Popen([dask_cli(), "local:2", "coanalyze", str(db), *COANALYZE, "--batch", "2"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    seen, workers = [], []
    for line in p.stderr:
        seen.append(line)
        if ": stored " in line:
            workers = psutil.Process(p.pid).children(recursive=True)
            p.send_signal(signal.SIGKILL)
            break
    p.wait(timeout=60)
    assert p.returncode == -signal.SIGKILL, "".join(seen)
    # Its worker processes notice and end: nothing is left running.
    assert workers
    _, alive = psutil.wait_procs(workers, timeout=60)
    assert not alive, alive
    options = {"clusters": 4}
    left = partsynth.open(db).shapes_to_compute("features", options)
    stored = COUNT - len(left)
    assert 2 <= stored < COUNT, f"{stored} shapes stored before the kill"
    assert partsynth.open(db).shapes_to_compute("segmentation", options) == left
    assert partsynth.open(db).labels == partsynth.open(collection / "base.psdb").labels, \
        "the labels are written only at the end"
    r = run_dask_json(cluster[0].scheduler_address, "coanalyze", db, *COANALYZE)
    assert r["dask"]["shapes"] == len(left), "the rerun computed only the missing shapes"
    assert r["dask"]["features_computed"] == len(left) and r["features_computed"] == 0
    assert_labels_equal(db, collection / "cli.psdb")


def test_a_killed_worker_loses_nothing(collection, cluster):
    db = fresh(collection, "worker.psdb")
    c, client = cluster
    pids = client.run(os.getpid)
    # Every shape's arrays are scattered to a worker first: the killed worker loses some of them
    # too, and those shapes are sent again.
    p = subprocess.Popen([dask_cli(), c.scheduler_address, "coanalyze", str(db), *COANALYZE,
                          "--batch", "2", "--scatter-bytes", "0", "--json"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    seen = []
    for line in p.stderr:
        seen.append(line)
        if ": stored " in line:
            os.kill(next(iter(pids.values())), signal.SIGKILL)  # one worker dies mid-run
            break
    out, err = p.communicate(timeout=240)
    assert p.returncode == 0, "".join(seen) + err
    r = json.loads(out)["dask"]
    assert r["shapes"] == COUNT and r["scattered"] > 0, r  # a scatter to the dead worker
    # may fail before the scheduler knows: that shape's arrays go with its task
    client.wait_for_workers(2, timeout=60)  # the nanny restarted it
    assert set(client.run(os.getpid).values()) != set(pids.values())
    assert_labels_equal(db, collection / "cli.psdb")


def test_options_and_errors_are_the_clis(collection, tmp_path):
    p = run_dask("local:1", "coanalyze", tmp_path / "missing.psdb", check=False)
    assert p.returncode == 4 and "error: " in p.stderr and "missing.psdb" in p.stderr
    p = run_dask("local:1", "coanalyze", collection / "base.psdb", "--clusters", "0", check=False)
    assert p.returncode == 2 and "--clusters: expected a count >= 1 or 'auto'" in p.stderr
    p = run_dask("local:0", "analyze", collection / "base.psdb", check=False)
    assert p.returncode == 2 and "local:N needs a worker count >= 1" in p.stderr
    p = run_dask("local:1", "coanalyze", collection / "base.psdb", "--weights", "nope=1", check=False)
    assert p.returncode == 2 and "unknown feature 'nope'" in p.stderr


def test_per_shape_functions_take_and_return_arrays(collection):
    db = partsynth.open(collection / "base.psdb")
    name = db.shape_names()[0]
    s = db.load_shape(name)
    f = partsynth.shape_features(name, s.V, s.F, {"clusters": 4})
    # The co-analysis default leaves out gc and cf: computed with every feature on (the cache's
    # full entry), the Shape Context raw (quantized over the collection on the client).
    assert f["names"] == partsynth.feature_names
    assert f["values"].shape == (s.num_faces, 7) and f["sc_histograms"].shape[0] == s.num_faces
    assert np.all(f["values"][:, f["names"].index("sc")] == -1)
    seg = partsynth.shape_segmentation(name, s.V, s.F, s.labels, s.components, {})
    assert seg["segments"].shape == (s.num_faces,) and seg["segments"].min() == 0
    blob = partsynth.shape_analysis(name, s.V, s.F, s.labels, s.components, {})
    assert json.loads(blob)["graph"]["parts"]
    with pytest.raises(partsynth.InputError, match=f"{name}: segmentation: 3 segment ids for"):
        db.store_shape_results("segmentation", {name: np.zeros(3, np.int32)}, {})
    with pytest.raises(partsynth.UsageError, match="unknown option 'cluster_count'"):
        db.shapes_to_compute("features", {"cluster_count": 4})


def test_a_failing_task_keeps_the_finished_results_and_names_the_shape(collection, cluster):
    from types import SimpleNamespace

    from partsynth import dask_pipeline

    real = partsynth.open(collection / "base.psdb")
    names = real.shape_names()[:4]
    bad = names[3]

    class Db:  # the database, but one shape's vertices are NaN (no stored shape can be)
        stored = []

        def load_shape(self, name):
            s = real.load_shape(name)
            if name != bad:
                return s
            return SimpleNamespace(V=np.full(s.V.shape, np.nan), F=s.F, labels=s.labels,
                                   components=s.components)

        def store_shape_results(self, stage, results, options):
            self.stored += list(results)
            return len(results)

    stats = dict.fromkeys(["shapes", "batches", "scattered", "bytes_to_workers",
                           "bytes_from_workers", "task_seconds", "task_cpu_seconds"], 0)
    db = Db()
    with pytest.raises(partsynth.InputError, match=f"^{bad}: vertex 0: non-finite coordinate"):
        dask_pipeline.run_shape_tasks(cluster[1], db, [(n, ["segmentation"]) for n in names],
                                      dask_pipeline.coanalysis_task, {}, 1, 10**9, lambda text: None,
                                      "coanalyze", stats)
    assert set(db.stored) <= set(names[:3]) and stats["shapes"] == len(db.stored)
