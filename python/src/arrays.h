#pragma once
/// NumPy views of partsynth's Eigen data without copies, the conversion of (V, F, labels) arrays
/// into a Shape, and JSON ⇄ Python objects (step results, reports).
#include <memory>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "partsynth/core/shape.h"

namespace partsynth::python {

namespace py = pybind11;

/// A capsule keeping `owner` alive: the base object of views into it.
template <class T>
py::capsule keep_alive(std::shared_ptr<T> owner) {
  auto* heap = new std::shared_ptr<T>(std::move(owner));
  return py::capsule(heap, [](void* p) { delete static_cast<std::shared_ptr<T>*>(p); });
}

/// A read-only NumPy view of a column-major Eigen matrix (n×k, Fortran order; a vector when
/// `as_vector`), kept valid by `base`.
template <class Scalar, int R, int C>
py::array matrix_view(const Eigen::Matrix<Scalar, R, C>& m, py::handle base,
                      bool as_vector = false) {
  py::array a;
  if (as_vector)
    a = py::array_t<Scalar>({static_cast<py::ssize_t>(m.size())},
                            {static_cast<py::ssize_t>(sizeof(Scalar))}, m.data(), base);
  else
    a = py::array_t<Scalar>(
        {static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())},
        {static_cast<py::ssize_t>(sizeof(Scalar)),
         static_cast<py::ssize_t>(sizeof(Scalar) * m.rows())},
        m.data(), base);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// A copy of an Eigen matrix as a C-ordered NumPy array (for small results).
py::array matrix_copy(const Eigen::MatrixXd& m);
py::array vector_copy(const Eigen::VectorXd& v);

/// Build a shape called `name` from V (n×3 numbers), F (m×3 integers, int32 or int64) and
/// optional per-face labels (−1 = unlabeled) and components, then run the mesh readers' final
/// checks (finish_mesh_file: faces present, indices in range, coordinates finite and within
/// ±1e12, labels ≥ −1) so that a bad array is refused with the readers' message
/// ("NAME: vertex 3: non-finite coordinate (nan)"). One copy per array into the Eigen layout.
/// @throws UsageError for arrays of the wrong shape or type, InputError for bad values.
Shape shape_from_arrays(const std::string& name, py::handle V, py::handle F, py::handle labels,
                        py::handle components);

/// Per-face integers (labels, components, segment ids: int32 or int64) as an Eigen vector of
/// `faces` entries. @throws UsageError naming `what` for another shape or dtype.
Eigen::VectorXi face_vector(py::handle o, Eigen::Index faces, const std::string& what);

/// A 2-D array of numbers (any memory order) copied into a column-major Eigen matrix.
/// @throws UsageError naming `what` for another shape or dtype.
Eigen::MatrixXd double_matrix(py::handle o, const std::string& what);
Eigen::MatrixXf float_matrix(py::handle o, const std::string& what);

/// nlohmann::json → dict / list / str / int / float / bool / None.
py::object to_python(const nlohmann::json& j);
/// A Python object of those types → nlohmann::json. @throws UsageError for anything else.
nlohmann::json to_json(py::handle o);

}  // namespace partsynth::python
