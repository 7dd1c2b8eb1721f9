#!/usr/bin/python3
"""A 100k-face shape from NumPy into the module and back, against a plain memory copy of its arrays.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/arrays_bench.py [--faces 100000] [--runs 41]

Measures, as medians over --runs repetitions (docs/BENCHMARKS.md "Python arrays"):
  copy        numpy copies of V (#V×3 float64), F (#F×3 int32) and labels (#F int32): the
              plain memory copy of the shape's arrays
  round trip  partsynth.Shape(V, F, labels) (one copy into the C++ layout and the mesh readers'
              checks) and back to NumPy (shape.V, shape.F, shape.labels: views, no copy)
  database    Database.load_shape of the same shape (SQLite read, decode, hash check) and its views
and prints round trip / copy, which the module's design keeps at most 2.
"""
import argparse
import statistics
import sys
import tempfile
import time

import numpy as np

import partsynth


def grid_mesh(faces):
    """A height field of about `faces` triangles: (n+1)² vertices, 2n² faces."""
    n = int(round((faces / 2) ** 0.5))
    x, z = np.meshgrid(np.linspace(0, 1, n + 1), np.linspace(0, 1, n + 1), indexing="ij")
    V = np.stack([x.ravel(), (0.1 * np.sin(6 * x) * np.cos(5 * z)).ravel(), z.ravel()], axis=1)
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    a = (i * (n + 1) + j).ravel()
    b, c, d = a + n + 1, a + 1, a + n + 2
    F = np.concatenate([np.stack([a, c, b], 1), np.stack([c, d, b], 1)]).astype(np.int32)
    labels = (F[:, 0] % 3).astype(np.int32)
    return np.ascontiguousarray(V), F, labels


def median_ms(fn, runs):
    fn()
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return 1e3 * statistics.median(times), 1e3 * min(times), 1e3 * max(times)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--faces", type=int, default=100000)
    p.add_argument("--runs", type=int, default=41)
    args = p.parse_args()
    V, F, labels = grid_mesh(args.faces)
    print(f"{len(V)} vertices, {len(F)} faces; {(V.nbytes + F.nbytes + labels.nbytes) / 1e6:.2f} MB")

    def copy():
        return V.copy(), F.copy(), labels.copy()

    def round_trip():
        s = partsynth.Shape(V, F, labels, name="grid")
        return s.V, s.F, s.labels

    with tempfile.TemporaryDirectory() as tmp:
        db = partsynth.create(f"{tmp}/b.psdb")
        db.set_labels(["a", "b", "c"])
        db.add_shape("grid", V, F, labels)

        def database():
            s = db.load_shape("grid")
            return s.V, s.F, s.labels

        out = round_trip()
        assert np.array_equal(out[0], V) and np.array_equal(out[1], F) and np.array_equal(out[2], labels)
        rows = [("copy", median_ms(copy, args.runs)), ("round trip", median_ms(round_trip, args.runs)),
                ("database", median_ms(database, args.runs))]
    for name, (med, lo, hi) in rows:
        print(f"{name:<11} median {med:7.3f} ms  (min {lo:.3f}, max {hi:.3f})")
    ratio = rows[1][1][0] / rows[0][1][0]
    print(f"round trip / copy = {ratio:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
