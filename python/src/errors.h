#pragma once
/// The Python exception types of the module and the translation of partsynth's C++ errors
/// (src/partsynth/core/error.h) into them, with the C++ messages unchanged.
#include <pybind11/pybind11.h>

namespace partsynth::python {

/// Define partsynth.Error (a RuntimeError), InputError (also a ValueError; attributes file,
/// element, problem), UsageError (also a ValueError), StoreError and Cancelled on `m`, and
/// register the translator of the C++ types.
void bind_errors(pybind11::module_& m);

}  // namespace partsynth::python
