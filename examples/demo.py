#!/usr/bin/python3
"""The partsynth demo (tools/demo.sh, `make demo`) in Python: sample chairs -> collection database
-> analyze -> relations -> an exploration session that synthesizes a chair -> NumPy.

    PYTHONPATH=build/python /usr/bin/python3 examples/demo.py [--count 400] [--out demo-out]

(after `make build`; an installed module needs no PYTHONPATH, see docs/PYTHON.md).
"""
import argparse
import pathlib
import sys

import numpy as np

import partsynth


def progress(stage, done, total):
    """The module's progress callback: a counter on a terminal, one line per stage otherwise."""
    if total <= 0:
        return
    if sys.stdout.isatty():
        print(f"\r  {stage:<8} {done}/{total}", end="\n" if done == total else "", flush=True)
    elif done == total:
        print(f"  {stage:<8} {done}/{total}")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--count", type=int, default=400, help="sample chairs (default 400)")
    p.add_argument("--out", default="demo-out", help="output folder (default demo-out)")
    args = p.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "chairs-py.psdb"
    path.unlink(missing_ok=True)

    print(f"== partsynth {partsynth.__version__}: {args.count} sample chairs -> {path}")
    partsynth.sample("chairs", path, count=args.count, seed=1, progress=progress)
    db = partsynth.open(path)
    faces = sum(row["num_faces"] for row in db.shapes())
    print(f"{len(db)} shapes, {faces} faces, labels {', '.join(db.labels)}")

    print("== analyze (part graphs, contacts, symmetries, spatial features, relation PCA)")
    report = db.analyze(progress=progress)
    print(f"{report['parts']} parts, {report['adjacency_edges']} adjacency edges, "
          f"relations {', '.join(report['relations'])}")
    for r in db.relations():
        kept = ", ".join(n for n, k in zip(partsynth.spatial_feature_names, r.kept) if k)
        print(f"  {r.name:<12} {len(r.features):5d} edges  {r.mode:<12} kept: {kept:<22} "
              f"variances {np.array2string(r.variance, precision=4)}")

    print("== synthesize a chair (the steps of docs/examples/chair.json)")
    s = db.session()
    shape = s.select_shape(first_with_labels=["back", "seat", "legs"], without_labels=["arm"])
    print(f"  start from {shape['shape']} ({shape['parts']} parts)")
    for edge, where in ((("legs", "seat"), [0.8]), (("back", "seat"), [0.75, 0.4])):
        s.select_edge(*edge)
        try:
            s.set_parameters(range_fraction=where)
        except partsynth.UsageError as e:  # a relation with fewer parameters on this collection
            print(f"  {e}")
            s.set_parameters(range_fraction=where[:1])
        fits = s.best_fit(all_relations=True, omega=5, k=5, exclude_self=True)
        print(f"  best fits for {edge[0]}-{edge[1]}: " +
              ", ".join(f"{f['name']} ({f['distance']:.3g})" for f in fits))
        x = s.exchange(best_fit=1)
        gap = max(q["center_gap"] for q in x["quality"])
        print(f"  {len(x['new_parts'])} part(s) from {x['donor']}, max contact gap {gap:.2g}")
    s.export(out / "synthesized-chair-py.glb")
    print(f"  wrote {out / 'synthesized-chair-py.glb'} (undo / redo: {s.history_size} states)")

    print("== the result as NumPy arrays")
    r = s.result()
    V, F, labels, prov = r["V"], r["F"], r["labels"], r["provenance"]
    corners = V[F]                                   # #F×3×3
    area = 0.5 * np.linalg.norm(np.cross(corners[:, 1] - corners[:, 0],
                                         corners[:, 2] - corners[:, 0]), axis=1)
    print(f"  {len(V)} vertices, {len(F)} faces, bounding box {np.ptp(V, axis=0).round(3)}")
    for i, name in enumerate(r["label_names"]):
        if (labels == i).any():
            print(f"  {name:<6} {area[labels == i].sum():8.4f} of area {area.sum():.4f}")
    sources = [r["source_shapes"][k] for k in np.unique(prov[:, 0])]
    print(f"  faces from {len(sources)} shapes: {', '.join(sources)}")
    # Hand the arrays to other code, e.g. trimesh.Trimesh(vertices=V, faces=F) or
    # open3d.geometry.TriangleMesh(Vector3dVector(V), Vector3iVector(F)).
    return 0


if __name__ == "__main__":
    sys.exit(main())
