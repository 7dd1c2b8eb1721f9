#!/usr/bin/python3
"""partsynth-dask on 1 and on 2 local worker processes: the speed-up of the per-shape stages.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/dask_bench.py [--count 60] [--runs 3]
        [--workers 1,2] [--dask build/python/partsynth-dask] [--cli build/apps/partsynth/partsynth]

Samples --count chairs (seed 1), imports them, then per run and worker count (alternating, so a
change of the machine's load hits both alike) co-analyzes and analyzes a fresh copy with
`partsynth-dask local:N coanalyze DB --clusters 4` and `... analyze DB` — the real command, one
thread per worker process. Prints per worker count the medians of (docs/BENCHMARKS.md
"Dask", docs/SCALE.md):
  shapes      the per-shape phase on the cluster (features + segmentation, then graphs): from
              the first task submitted to the last batch stored, cluster start excluded
  start       LocalCluster start and the workers' version check
  collection  the collection-wide steps on the client (clustering, refinement, label write;
              relations)
  total       the two commands' wall time
the bytes per shape sent to and received from the workers (pickled, as Dask sends them), and the
speed-up of `shapes` from the first worker count to each other, and the tasks' CPU time per shape
with the share of a core they got while running (below 100 %: the machine is busy with other
work, and the speed-up is bounded by what it leaves). With --cli also the single-process
`partsynth coanalyze` + `analyze` (TBB on every core) for reference.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import tempfile
import time

import partsynth


def timed(cmd):
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)} failed ({p.returncode}):\n{p.stderr}")
    return time.perf_counter() - t0, p.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--count", type=int, default=60)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--workers", default="1,2")
    ap.add_argument("--dask", default="build/python/partsynth-dask")
    ap.add_argument("--cli", default=None, help="the partsynth binary, for the single-process reference")
    args = ap.parse_args()
    counts = [int(w) for w in args.workers.split(",")]
    with tempfile.TemporaryDirectory() as d:
        base = os.path.join(d, "base.psdb")
        partsynth.sample("chairs", base, count=args.count, seed=1)
        faces = sum(r["num_faces"] for r in partsynth.open(base).shapes())
        rows = {w: {"shapes": [], "start": [], "collection": [], "total": [], "cpu": [], "share": []}
                for w in counts}
        rows_cli = []
        traffic = {}
        for run in range(args.runs):
            for w in counts:
                db = os.path.join(d, f"w{w}-{run}.psdb")
                shutil.copy(base, db)
                total, shapes, start, collection, wall, cpu = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
                for command, extra in (("coanalyze", ["--clusters", "4"]), ("analyze", [])):
                    t, out = timed([args.dask, f"local:{w}", command, db, *extra, "--json", "--quiet"])
                    s = json.loads(out)["dask"]
                    total += t
                    shapes += s["seconds_shapes"]
                    start += s["seconds_connect"]
                    collection += s["seconds_collection"]
                    wall += s["task_seconds"]
                    cpu += s["task_cpu_seconds"]
                    traffic[command] = (s["bytes_to_workers"] / s["shapes"], s["bytes_from_workers"] / s["shapes"])
                for key, value in (("shapes", shapes), ("start", start), ("collection", collection),
                                   ("total", total), ("cpu", 1e3 * cpu / args.count),
                                   ("share", cpu / wall)):
                    rows[w][key].append(value)
            if args.cli:
                db = os.path.join(d, f"cli-{run}.psdb")
                shutil.copy(base, db)
                t1, _ = timed([args.cli, "--quiet", "coanalyze", db, "--clusters", "4"])
                t2, _ = timed([args.cli, "--quiet", "analyze", db])
                rows_cli.append(t1 + t2)
    print(f"{args.count} sample chairs ({faces} faces), {args.runs} runs, load average "
          f"{os.getloadavg()[0]:.1f}, medians:")
    first = statistics.median(rows[counts[0]]["shapes"])
    for w in counts:
        m = {k: statistics.median(v) for k, v in rows[w].items()}
        print(f"  {w} worker(s): shapes {m['shapes']:6.1f} s  start {m['start']:4.1f} s  collection "
              f"{m['collection']:4.1f} s  total {m['total']:6.1f} s  speed-up {first / m['shapes']:.2f}x"
              f"  task CPU {m['cpu']:.0f} ms/shape, {100 * m['share']:.0f}% of a core while running")
    if rows_cli:
        print(f"  single-process CLI coanalyze + analyze: {statistics.median(rows_cli):6.1f} s")
    for command, (sent, received) in traffic.items():
        print(f"  {command}: per shape {sent / 1e3:.1f} kB to the workers, {received / 1e3:.1f} kB back")


if __name__ == "__main__":
    main()
