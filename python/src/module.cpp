// partsynth._partsynth: the Python module over the partsynth library (docs/PYTHON.md). The
// package partsynth (python/partsynth/__init__.py) re-exports it.
#include <pybind11/pybind11.h>

#include "database_handle.h"
#include "errors.h"
#include "partsynth/core/progress.h"

PYBIND11_MODULE(_partsynth, m) {
  m.doc() =
      "partsynth: co-analysis, parameterization, exploration and synthesis of 3D shape "
      "collections (see docs/PYTHON.md).";
  m.attr("__version__") = PARTSYNTH_VERSION;
  // Progress goes to the callbacks, never as bars on the terminal of a Python program.
  partsynth::set_progress_enabled(false);
  partsynth::python::bind_errors(m);
  partsynth::python::bind_collection(m);
  partsynth::python::bind_coanalysis(m);
  partsynth::python::bind_analysis(m);
  partsynth::python::bind_session(m);
  partsynth::python::bind_shape_tasks(m);
}
