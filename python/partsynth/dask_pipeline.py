"""partsynth on Dask (docs/SCALE.md): ``partsynth-dask SCHEDULER coanalyze|analyze DB [options]``.

The per-shape stages run as Dask tasks on the workers — features and individual segmentation for
``coanalyze`` (thesis §4.2.1–4.2.2), the shape graph with its spatial features for ``analyze``
(§4.3.1–4.3.2). A task receives one shape's arrays (V, F, labels, components) and the options,
and returns arrays; it never sees the database. The client stores each batch of results as one
transaction in the database's per-shape caches (features by geometry hash, segmentations and
graphs by content hash), then runs the collection-wide steps itself — the Shape Context
quantization, segment clustering, refinement and the label write for ``coanalyze``, the relation
PCA for ``analyze`` — through the same library calls as the ``partsynth`` command line, which find
every per-shape result cached. A killed client or worker loses no stored batch; a rerun computes
only the shapes whose results are missing.
"""
import argparse
import json
import logging
import os
import pickle
import sys
import time

import partsynth

#: How many shapes' results are stored per transaction (--batch), as coanalyze/analyze do.
DEFAULT_BATCH = 32

#: Shapes whose arrays exceed this many bytes go straight to a worker (client.scatter) instead of
#: inside their task through the scheduler (--scatter-bytes; Dask warns above 1 MB in a task).
DEFAULT_SCATTER_BYTES = 1_000_000

#: Exit codes of the partsynth command line.
EXIT_ERROR, EXIT_USAGE, EXIT_INPUT, EXIT_STORE = 1, 2, 3, 4


# --- the tasks (run on the workers; importable, so spawned worker processes can load them) -------

def timed(work):
    """(work(), wall seconds, CPU seconds of this process) — the CPU share a task got tells how
    loaded its worker's machine is."""
    t0, c0 = time.perf_counter(), time.process_time()
    result = work()
    return result, time.perf_counter() - t0, time.process_time() - c0


def coanalysis_task(name, mesh, options, stages):
    """Features and/or segmentation of one shape, mesh = (V, F, labels, components), timed:
    ({stage: result} for the stages asked, wall, CPU)."""
    V, F, labels, components = mesh

    def work():
        out = {}
        if "features" in stages:
            out["features"] = partsynth.shape_features(name, V, F, options)
        if "segmentation" in stages:
            out["segmentation"] = partsynth.shape_segmentation(name, V, F, labels, components, options)
        return out
    return timed(work)


def analysis_task(name, mesh, options, stages):
    """The graph and spatial features of one shape, mesh = (V, F, labels, components), timed:
    ({"analysis": bytes}, wall, CPU)."""
    V, F, labels, components = mesh
    return timed(lambda: {"analysis": partsynth.shape_analysis(name, V, F, labels, components, options)})


def worker_version():
    """The partsynth version a worker imports (checked against the client's)."""
    return partsynth.__version__


# --- the client -----------------------------------------------------------------------------

class Log:
    """Progress lines on stderr ("partsynth-dask: ..."), silent with --quiet."""

    def __init__(self, quiet):
        self.quiet = quiet

    def __call__(self, text):
        if not self.quiet:
            print(f"partsynth-dask: {text}", file=sys.stderr, flush=True)


def local_workers(address):
    """N of "local:N" (a UsageError when N is not a count >= 1), or 0 for any other address."""
    if not address.startswith("local:"):
        return 0
    text = address[len("local:"):]
    if not text.isdigit() or int(text) < 1:
        raise partsynth.UsageError(f"SCHEDULER_ADDRESS '{address}': local:N needs a worker count >= 1")
    return int(text)


def connect(address, log):
    """A distributed.Client for `address`: "local:N" starts a LocalCluster of N worker processes
    (one thread each) on this machine; a path to an existing file is a scheduler file (`dask
    scheduler --scheduler-file`); anything else is a scheduler address (tcp://host:8786)."""
    from distributed import Client, LocalCluster

    local = local_workers(address)
    if local:
        # Spawned workers import this package: make sure they find the same one.
        package_parent = os.path.dirname(os.path.dirname(os.path.abspath(partsynth.__file__)))
        paths = [package_parent] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
        os.environ["PYTHONPATH"] = os.pathsep.join(dict.fromkeys(paths))
        cluster = LocalCluster(n_workers=local, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
        log(f"started a local cluster of {local} worker processes")
        return Client(cluster), cluster
    try:
        if os.path.isfile(address):
            return Client(scheduler_file=address, timeout="30s"), None
        return Client(address, timeout="30s"), None
    except OSError as e:
        raise ConnectionError(f"cannot reach the Dask scheduler at {address}: {e}") from e


def check_workers(client, wait_seconds=60):
    """Wait up to `wait_seconds` for a first worker; every worker must import the same partsynth
    as the client (else a clear error). Workers joining later get tasks as they come."""
    try:
        client.wait_for_workers(1, timeout=wait_seconds)
    except TimeoutError:
        raise partsynth.UsageError(f"no Dask worker joined the scheduler within {wait_seconds} s") from None
    try:
        versions = client.run(worker_version)
    except Exception as e:  # the worker's ModuleNotFoundError arrives wrapped
        if "No module named" not in str(e):
            raise
        raise partsynth.UsageError(
            f"a Dask worker cannot import partsynth ({e}): install the module on the workers or "
            "set PYTHONPATH there (docs/SCALE.md)") from e
    for worker, version in versions.items():
        if version != partsynth.__version__:
            raise partsynth.UsageError(f"Dask worker {worker} runs partsynth {version}, the client "
                                       f"{partsynth.__version__}: use one version everywhere")
    return len(versions), sum(client.nthreads().values())


def run_shape_tasks(client, db, todo, task, options, batch, scatter_bytes, log, what, stats):
    """Run `task` for every (shape name, stages) of `todo` on the cluster, storing the results as
    they arrive: every `batch` shapes one transaction per stage. A shape's arrays travel inside
    its task, or, above `scatter_bytes`, straight to a worker (client.scatter). At most a few
    tasks per worker thread are in flight, so the client holds a bounded number of meshes and
    results. A task lost with its worker is rerun by Dask; one whose scattered arrays were lost
    is sent again (once). On a task's error the finished results are stored, the rest cancelled,
    and the error raised. Counts shapes, batches, bytes (pickled, as Dask sends them) and the
    tasks' wall and CPU seconds into `stats`."""
    from distributed import as_completed
    from distributed.scheduler import KilledWorker

    total = len(todo)
    window = max(8, 4 * sum(client.nthreads().values()))
    items = {}  # future key -> (shape name, stages)
    resent = set()  # shapes sent again after their scattered arrays were lost
    pending = {}  # stage -> {shape name: result}
    queue = iter(todo)
    running = as_completed()

    def submit(item):
        name, stages = item
        s = db.load_shape(name)
        mesh = (s.V, s.F, s.labels, s.components)
        stats["bytes_to_workers"] += len(pickle.dumps((name, mesh, options, stages), protocol=5))
        if sum(a.nbytes for a in mesh) > scatter_bytes:
            try:
                mesh = client.scatter([mesh], hash=False)[0]
                stats["scattered"] += 1
            except (OSError, TimeoutError) as e:  # its worker just died: send the arrays inline
                log(f"{what}: {name}: scatter failed ({type(e).__name__}); sending the arrays with the task")
        future = client.submit(task, name, mesh, options, stages, pure=False,
                               key=f"partsynth-{what}-{name}-{time.time_ns()}")
        items[future.key] = item
        running.add(future)

    def submit_next():
        item = next(queue, None)
        if item is not None:
            submit(item)

    def flush():
        stored = 0
        for stage, results in pending.items():
            stored = db.store_shape_results(stage, results, options)
        if pending:
            stats["batches"] += 1
            log(f"{what}: stored {stats['shapes']}/{total} shapes ({stored} in this batch)")
        pending.clear()

    def stop():
        flush()
        for other in list(running.futures):
            other.cancel()

    for _ in range(window):
        submit_next()
    in_batch = 0
    for future in running:
        item = items.pop(future.key)
        name = item[0]
        try:
            result = future.result()
        except (partsynth.Error, KilledWorker, KeyboardInterrupt, SystemExit):
            stop()
            raise
        except Exception as e:  # the arrays' worker died (lost or cancelled data): send again
            if name in resent:
                stop()
                raise
            resent.add(name)
            log(f"{what}: {name}: {type(e).__name__} {e}; sending it again")
            submit(item)
            continue
        stats["bytes_from_workers"] += len(pickle.dumps(result, protocol=5))
        result, wall, cpu = result
        stats["task_seconds"] += wall
        stats["task_cpu_seconds"] += cpu
        for stage, r in result.items():
            pending.setdefault(stage, {})[name] = r
        stats["shapes"] += 1
        in_batch += 1
        if in_batch == batch:
            flush()
            in_batch = 0
        submit_next()
    flush()


def plan_coanalyze(db, options):
    """The shapes whose features or segmentation for `options` are not stored: [(name, stages)]
    in import order, and the counts per stage."""
    need = {"features": set(db.shapes_to_compute("features", options)),
            "segmentation": set(db.shapes_to_compute("segmentation", options))}
    todo = [(n, [s for s in ("features", "segmentation") if n in need[s]]) for n in db.shape_names()]
    todo = [(n, stages) for n, stages in todo if stages]
    return todo, {"features_computed": len(need["features"]),
                  "segmentations_computed": len(need["segmentation"])}


def plan_analyze(db, options):
    """The shapes whose graph for `options` is not stored: [(name, ["analysis"])]."""
    todo = [(n, ["analysis"]) for n in db.shapes_to_compute("analysis", options)]
    return todo, {"graphs_computed": len(todo)}


def collection_steps(db, command, options, log):
    """The CLI's coanalyze / analyze on the client: every per-shape result is stored, so this runs
    the collection-wide steps (clustering, refinement, the labels in one transaction; or the
    relations) and returns the library's report."""
    if command == "analyze":
        log("analyze: relations (on the client)")
        return db.analyze(**options)
    steps = []

    def progress(step, done, total):
        if step not in steps:
            steps.append(step)
            log(f"coanalyze: {step} (on the client)")

    return db.coanalyze(**options, progress=progress)


def run(command, scheduler, db_path, options, batch, log, scatter_bytes=DEFAULT_SCATTER_BYTES):
    """The whole command: plan, the per-shape tasks on the cluster (connected only when a shape
    needs one), then the collection-wide steps. Returns (report, statistics)."""
    db = partsynth.open(db_path)
    plan = plan_coanalyze if command == "coanalyze" else plan_analyze
    todo, counts = plan(db, options)
    log(f"{command}: {len(todo)} of {len(db)} shapes need per-shape results; the others have "
        "them in the database")
    stats = {"shapes": 0, "batches": 0, "scattered": 0, "bytes_to_workers": 0,
             "bytes_from_workers": 0, "task_seconds": 0.0, "task_cpu_seconds": 0.0, "workers": 0,
             "threads": 0, "scheduler": scheduler}
    stats.update(counts, seconds_connect=0.0, seconds_shapes=0.0)
    if todo:
        t0 = time.perf_counter()
        client, cluster = connect(scheduler, log)
        try:
            stats["workers"], stats["threads"] = check_workers(client)
            t1 = time.perf_counter()
            stats["seconds_connect"] = t1 - t0
            task = coanalysis_task if command == "coanalyze" else analysis_task
            run_shape_tasks(client, db, todo, task, options, batch, scatter_bytes, log, command, stats)
            stats["seconds_shapes"] = time.perf_counter() - t1
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    t2 = time.perf_counter()
    report = collection_steps(db, command, options, log)
    stats["seconds_collection"] = time.perf_counter() - t2
    return report, stats


# --- the command line -----------------------------------------------------------------------

def parse_weights(text):
    """--weights "agd=1,sdf=0.5" -> {"agd": 1.0, "sdf": 0.5} (names are checked by the library)."""
    out = {}
    for item in filter(None, (s.strip() for s in text.split(","))):
        name, eq, value = item.partition("=")
        if not eq:
            raise partsynth.UsageError(f"--weights: expected NAME=WEIGHT, got '{item}'")
        try:
            out[name.strip()] = float(value)
        except ValueError:
            raise partsynth.UsageError(f"--weights: {name.strip()}: '{value}' is not a number") from None
    return out


def parse_clusters(text):
    if text == "auto":
        return "auto"
    if not text.isdigit() or int(text) < 1:
        raise partsynth.UsageError(f"--clusters: expected a count >= 1 or 'auto', got '{text}'")
    return int(text)


def argument_parser():
    p = argparse.ArgumentParser(
        prog="partsynth-dask",
        description="Run the per-shape stages of coanalyze / analyze on a Dask cluster; the "
                    "collection-wide steps and every database write stay on this client "
                    "(docs/SCALE.md). Options mean what they mean for `partsynth coanalyze` / "
                    "`partsynth analyze`, with the same defaults.")
    p.add_argument("scheduler", metavar="SCHEDULER_ADDRESS",
                   help="tcp://HOST:PORT of a `dask scheduler`, a scheduler file, or local:N to "
                        "start N worker processes on this machine")
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("db", metavar="DB", help="Collection database")
    common.add_argument("--up", help="Up axis of the shapes: x, y, z, -x, -y, -z (default y)")
    common.add_argument("--batch", type=int, default=DEFAULT_BATCH,
                        help=f"Shapes stored per transaction (default {DEFAULT_BATCH})")
    common.add_argument("--scatter-bytes", type=int, default=DEFAULT_SCATTER_BYTES,
                        help="Shapes with larger arrays go straight to a worker instead of through "
                             f"the scheduler (default {DEFAULT_SCATTER_BYTES})")
    common.add_argument("--json", action="store_true", help="Report as JSON")
    common.add_argument("-q", "--quiet", action="store_true", help="No progress lines on stderr")
    sub = p.add_subparsers(dest="command", required=True, metavar="coanalyze|analyze")
    c = sub.add_parser("coanalyze", parents=[common],
                       help="Co-analysis (thesis §4.2); features and segmentation on the workers")
    c.add_argument("--segment", help="Segmentation method (default auto): " +
                   ", ".join(partsynth.segmentation_methods))
    c.add_argument("--segments", type=int, help="Segments per shape")
    c.add_argument("--cluster", help="Clustering method: " + ", ".join(partsynth.clustering_methods))
    c.add_argument("--clusters", type=parse_clusters_arg, help="Number of labels, or 'auto' (eigengap)")
    c.add_argument("--refine", dest="refine", action="store_const", const=True,
                   help="Refine the labels (the default)")
    c.add_argument("--no-refine", dest="refine", action="store_const", const=False,
                   help="Keep the clustering's labels")
    c.add_argument("--smoothness", type=float, help="Refinement smoothness")
    c.add_argument("--iterations", type=int, help="Refinement rounds")
    c.add_argument("--weights", help="Feature weights NAME=W,... over the defaults (gc=0, cf=0)")
    c.add_argument("--keep-names", action="store_const", const=True,
                   help="Name labels after the stored labels they overlap most")
    a = sub.add_parser("analyze", parents=[common],
                       help="Parameterization (thesis §4.3); part graphs on the workers")
    a.add_argument("--gap", type=float, help="Adjacency gap as a fraction of the diagonal")
    a.add_argument("--min-variance", type=float, help="Features with a smaller variance are dropped")
    a.add_argument("--raw", action="store_const", const=True, help="PCA on the raw covariance")
    a.add_argument("--no-symmetry", dest="symmetry", action="store_const", const=False,
                   help="Skip symmetry detection")
    a.add_argument("-v", "--verbose", action="store_true", help="Print every note")
    return p


def parse_clusters_arg(text):
    try:
        return parse_clusters(text)
    except partsynth.UsageError as e:
        raise argparse.ArgumentTypeError(str(e)) from None


def options_from(args):
    """The library options from the parsed arguments: only those given, so every other keeps
    the C++ default (Database.coanalyze / Database.analyze keyword names)."""
    if args.command == "coanalyze":
        names = ["segment", "segments", "cluster", "clusters", "refine",
                 "smoothness", "iterations", "up", "keep_names"]
    else:
        names = ["up", "gap", "min_variance", "raw", "symmetry"]
    options = {n: getattr(args, n) for n in names if getattr(args, n) is not None}
    if args.command == "coanalyze" and args.weights is not None:
        options["weights"] = parse_weights(args.weights)
    return options


def print_report(args, report, stats):
    if args.json:
        print(json.dumps(dict(report, database=args.db, dask=stats), indent=2))
        return
    shapes, workers = stats["shapes"], stats["workers"]
    per_shape = (f"; per shape {stats['bytes_to_workers'] / shapes / 1e3:.1f} kB to the workers, "
                 f"{stats['bytes_from_workers'] / shapes / 1e3:.1f} kB back") if shapes else ""
    if args.command == "coanalyze":
        print(f"{args.db}: {report['shapes']} shapes co-analyzed into {report['num_labels']} labels "
              f"({', '.join(report['labels'])}); on {workers} Dask workers: features of "
              f"{stats['features_computed']}, segmentations of {stats['segmentations_computed']} "
              f"shapes in {stats['seconds_shapes']:.1f} s{per_shape}; collection steps "
              f"{stats['seconds_collection']:.1f} s")
        for s in report["label_statistics"]:
            print(f"  {s['name']:<16} in {100 * s['shape_share']:5.1f}% of the shapes ({s['shapes']}), "
                  f"{100 * s['area_share']:5.1f}% of the area")
        for w in report["warnings"]:
            print(f"warning: degenerate result: {w}", file=sys.stderr)
        print(f"note: labels changed: run `partsynth analyze {args.db}` again", file=sys.stderr)
    else:
        print(f"{args.db}: {report['computed'] + report['reused']} shapes analyzed ({stats['graphs_computed']} "
              f"graphs computed on {workers} Dask workers in {stats['seconds_shapes']:.1f} s{per_shape}): "
              f"{report['parts']} parts, {report['adjacency_edges']} adjacency edges, "
              f"{len(report['relations'])} relations")
        notes = report["notes"] if args.verbose else report["notes"][:8]
        for n in notes:
            print(f"note: {n}", file=sys.stderr)
        if len(notes) < len(report["notes"]):
            print(f"note: … {len(report['notes']) - len(notes)} more (use --verbose)", file=sys.stderr)


def main(argv=None):
    args = argument_parser().parse_args(argv)
    log = Log(args.quiet)
    try:
        if args.batch < 1:
            raise partsynth.UsageError("--batch must be >= 1")
        local_workers(args.scheduler)
        report, stats = run(args.command, args.scheduler, args.db, options_from(args), args.batch, log,
                            args.scatter_bytes)
        print_report(args, report, stats)
        return 0
    except partsynth.UsageError as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except partsynth.InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_INPUT
    except partsynth.StoreError as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_STORE
    except (partsynth.Error, ConnectionError) as e:
        print(f"error: {e}", file=sys.stderr)
        return EXIT_ERROR
    except Exception as e:  # a worker lost for good (KilledWorker), a scheduler gone, ...
        print(f"error: {type(e).__name__}: {e}", file=sys.stderr)
        return EXIT_ERROR
