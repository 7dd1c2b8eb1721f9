"""partsynth: co-analysis, parameterization, exploration and synthesis of 3D shape collections.

The pipeline of the ``partsynth`` command line, from Python (docs/PYTHON.md)::

    import partsynth
    partsynth.import_collection("chairs", "chairs.psdb")
    db = partsynth.open("chairs.psdb")
    db.analyze()
    session = db.session()
    session.select_shape(first_with_labels=["back", "seat", "legs"])

Meshes, labels, features and scores are NumPy arrays. Errors are partsynth.InputError (bad
input data), UsageError (wrong use), StoreError (an unusable database), all partsynth.Error.
"""
from ._partsynth import (  # noqa: F401  (the module's whole API)
    Cancelled,
    Database,
    Error,
    InputError,
    Relation,
    Session,
    Shape,
    StoreError,
    UsageError,
    __version__,
    clustering_methods,
    create,
    feature_names,
    import_collection,
    open,
    sample,
    segmentation_methods,
    shape_analysis,
    shape_features,
    shape_segmentation,
    spatial_feature_names,
)

__all__ = [
    "Cancelled", "Database", "Error", "InputError", "Relation", "Session", "Shape", "StoreError",
    "UsageError", "__version__", "clustering_methods", "create", "feature_names",
    "import_collection", "open", "sample", "segmentation_methods", "shape_analysis",
    "shape_features", "shape_segmentation", "spatial_feature_names",
]
