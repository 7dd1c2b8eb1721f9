#include "errors.h"

#include "partsynth/core/error.h"

namespace py = pybind11;

namespace partsynth::python {
namespace {

/// The exception types, created once by bind_errors (module lifetime).
struct ErrorTypes {
  PyObject* error = nullptr;
  PyObject* input = nullptr;
  PyObject* usage = nullptr;
  PyObject* store = nullptr;
  PyObject* cancelled = nullptr;
};
ErrorTypes g_types;

/// A new exception type partsynth.NAME with `bases` (a tuple) and a docstring.
PyObject* new_type(py::module_& m, const char* name, py::tuple bases, const char* doc) {
  const std::string qualified = std::string("partsynth.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));
  return type;
}

/// Raise `type` with `message`; for InputError also set file, element and problem.
void raise(PyObject* type, const char* message, const InputError* input = nullptr) {
  py::object instance =
      py::reinterpret_steal<py::object>(PyObject_CallFunction(type, "s", message));
  if (!instance) return;  // the call raised: that error stands
  if (input) {
    instance.attr("file") = input->file();
    instance.attr("element") = input->element();
    instance.attr("problem") = input->problem();
  }
  PyErr_SetObject(type, instance.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  g_types.error = new_type(m, "Error", py::make_tuple(py::handle(PyExc_RuntimeError)),
                           "Base of every partsynth error (C++ partsynth::Error).");
  const py::handle base(g_types.error);
  g_types.input = new_type(
      m, "InputError", py::make_tuple(base, py::handle(PyExc_ValueError)),
      "Bad input data (C++ InputError): str(e) reads 'FILE: ELEMENT: PROBLEM'; the parts are "
      "the attributes file, element ('' when none) and problem.");
  g_types.usage = new_type(m, "UsageError", py::make_tuple(base, py::handle(PyExc_ValueError)),
                           "Wrong use of a function: unknown option value, unknown shape, "
                           "parts that are not adjacent, … (C++ UsageError).");
  g_types.store = new_type(m, "StoreError", py::make_tuple(base),
                           "A collection database that cannot be used: not a partsynth "
                           "database, another schema version, corrupt (C++ StoreError).");
  g_types.cancelled = new_type(m, "Cancelled", py::make_tuple(base),
                               "Work stopped on request (C++ Cancelled): the progress callback "
                               "raised or Ctrl-C was pressed.");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise(g_types.input, e.what(), &e);
    } catch (const UsageError& e) {
      raise(g_types.usage, e.what());
    } catch (const StoreError& e) {
      raise(g_types.store, e.what());
    } catch (const Cancelled& e) {
      raise(g_types.cancelled, e.what());
    } catch (const Error& e) {
      raise(g_types.error, e.what());
    }
  });
}

}  // namespace partsynth::python
