#include "arrays.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "partsynth/core/error.h"
#include "partsynth/io/mesh_file.h"

namespace partsynth::python {
namespace {

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

/// `o` as an n×3 array (any memory order), else UsageError naming `what`.
py::array require_n_by_3(py::handle o, const std::string& what) {
  py::array a = py::array::ensure(o);
  if (!a) throw UsageError(what + " must be an array");
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw UsageError(what + " must be an n×3 array, got shape " + shape_text(a));
  return a;
}

/// Copy a 2-D array of T into the column-major Eigen matrix `out`, whatever its strides.
template <class T, class Out>
void copy_2d(const py::array_t<T, py::array::forcecast>& a, Out& out) {
  const auto r = a.template unchecked<2>();
  out.resize(r.shape(0), r.shape(1));
  for (py::ssize_t j = 0; j < r.shape(1); ++j)
    for (py::ssize_t i = 0; i < r.shape(0); ++i)
      out(i, j) = static_cast<typename Out::Scalar>(r(i, j));
}

}  // namespace

Eigen::VectorXi face_vector(py::handle o, Eigen::Index faces, const std::string& what) {
  py::array a = py::array::ensure(o);
  if (!a || a.ndim() != 1 || a.shape(0) != faces)
    throw UsageError(what + " must be a 1-D array of one integer per face (" +
                     std::to_string(faces) + "), got " +
                     (a ? "shape " + shape_text(a) : "no array"));
  if (!py::isinstance<py::array_t<std::int32_t>>(a) &&
      !py::isinstance<py::array_t<std::int64_t>>(a))
    if (a.dtype().kind() != 'i' && a.dtype().kind() != 'u')
      throw UsageError(what + " must hold integers, got dtype " + std::string(py::str(a.dtype())));
  const auto v = py::array_t<std::int64_t, py::array::forcecast>::ensure(a);
  const auto r = v.unchecked<1>();
  Eigen::VectorXi out(faces);
  for (Eigen::Index f = 0; f < faces; ++f) {
    const std::int64_t x = r(f);
    // Beyond int32 reads as the most negative label: the readers' checks then name the face.
    out[f] = x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max()
                 ? std::numeric_limits<int>::min()
                 : static_cast<int>(x);
  }
  return out;
}

namespace {

/// `o` as a 2-D array of numbers, else UsageError naming `what`.
py::array require_2d_numbers(py::handle o, const std::string& what) {
  py::array a = py::array::ensure(o);
  if (!a || a.ndim() != 2)
    throw UsageError(what + " must be a 2-D array, got " +
                     (a ? "shape " + shape_text(a) : "no array"));
  if (a.dtype().kind() != 'f' && a.dtype().kind() != 'i' && a.dtype().kind() != 'u')
    throw UsageError(what + " must hold numbers, got dtype " + std::string(py::str(a.dtype())));
  return a;
}

}  // namespace

Eigen::MatrixXd double_matrix(py::handle o, const std::string& what) {
  Eigen::MatrixXd out;
  copy_2d(py::array_t<double, py::array::forcecast>::ensure(require_2d_numbers(o, what)), out);
  return out;
}

Eigen::MatrixXf float_matrix(py::handle o, const std::string& what) {
  Eigen::MatrixXf out;
  copy_2d(py::array_t<float, py::array::forcecast>::ensure(require_2d_numbers(o, what)), out);
  return out;
}

py::array matrix_copy(const Eigen::MatrixXd& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  auto w = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) w(i, j) = m(i, j);
  return a;
}

py::array vector_copy(const Eigen::VectorXd& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

namespace {

/// Copy a C-ordered n×3 array of T into the column-major `out` (already n×3) in one pass, and
/// return whether every value passes `ok`. One fused loop: a separate check pass would read the
/// input twice (docs/BENCHMARKS.md "Python arrays"). Inlined into the entry points below, which
/// are compiled twice, for AVX2 and for plain x86-64, and pick one at load time.
template <class T, class D, class Ok>
[[gnu::always_inline]] inline bool copy_rows(const T* p, std::ptrdiff_t n, D* out, Ok ok) {
  D* c1 = out + n;
  D* c2 = c1 + n;
  unsigned bad = 0;  // an integer, not a bool: the loop then vectorizes
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const T x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
    out[i] = static_cast<D>(x), c1[i] = static_cast<D>(y), c2[i] = static_cast<D>(z);
    bad |= static_cast<unsigned>(!ok(x)) | static_cast<unsigned>(!ok(y)) |
           static_cast<unsigned>(!ok(z));
  }
  return bad == 0;
}

/// Coordinates: finite and within ±k_max_abs_coordinate (false for NaN and the infinities).
[[gnu::target_clones("avx2", "default")]] bool copy_vertices(const double* p, std::ptrdiff_t n,
                                                             double* out) {
  return copy_rows(p, n, out, [](double x) { return std::fabs(x) <= k_max_abs_coordinate; });
}

/// Vertex indices in [0, nv), as one unsigned comparison (a negative index wraps to a huge value).
[[gnu::target_clones("avx2", "default")]] bool copy_faces32(const std::int32_t* p, std::ptrdiff_t n,
                                                            int* out, std::uint32_t nv) {
  return copy_rows(p, n, out, [nv](std::int32_t i) { return static_cast<std::uint32_t>(i) < nv; });
}
[[gnu::target_clones("avx2", "default")]] bool copy_faces64(const std::int64_t* p, std::ptrdiff_t n,
                                                            int* out, std::uint64_t nv) {
  return copy_rows(p, n, out, [nv](std::int64_t i) { return static_cast<std::uint64_t>(i) < nv; });
}

/// Labels >= -1 that fit an int: label + 1 in [0, 2^31] as an unsigned number.
template <class T>
[[gnu::always_inline]] inline bool copy_face_labels(const T* p, std::ptrdiff_t n, int* out) {
  using U = std::make_unsigned_t<T>;
  unsigned bad = 0;
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    out[i] = static_cast<int>(p[i]);
    bad |= static_cast<unsigned>(static_cast<U>(static_cast<U>(p[i]) + U{1}) > (U{1} << 31));
  }
  return bad == 0;
}
[[gnu::target_clones("avx2", "default")]] bool copy_labels32(const std::int32_t* p,
                                                             std::ptrdiff_t n, int* out) {
  return copy_face_labels(p, n, out);
}
[[gnu::target_clones("avx2", "default")]] bool copy_labels64(const std::int64_t* p,
                                                             std::ptrdiff_t n, int* out) {
  return copy_face_labels(p, n, out);
}

/// True when `a` is a C-ordered n×3 array of exactly T.
template <class T>
bool c_ordered(const py::array& a) {
  return py::isinstance<py::array_t<T>>(a) && a.strides(1) == sizeof(T) &&
         a.strides(0) == 3 * static_cast<py::ssize_t>(sizeof(T));
}

/// The shape's arrays copied and checked in one pass each: true when they pass every check of
/// finish_mesh_file (faces present, coordinates finite within ±k_max_abs_coordinate, indices in
/// range, labels >= -1), so that it need not run again; false sends the caller to the general
/// path, which leaves the message to finish_mesh_file. C-ordered float64 V, int32 / int64 F and
/// contiguous labels only (what NumPy makes by default).
bool fast_copy(const py::array& v, const py::array& f, py::handle labels, Shape& s) {
  const py::ssize_t nv = v.shape(0), nf = f.shape(0);
  if (nv == 0 || nf == 0 || !c_ordered<double>(v)) return false;
  s.mesh.V.resize(nv, 3);
  if (!copy_vertices(static_cast<const double*>(v.data()), nv, s.mesh.V.data())) return false;
  s.mesh.F.resize(nf, 3);
  if (c_ordered<std::int32_t>(f)) {
    if (!copy_faces32(static_cast<const std::int32_t*>(f.data()), nf, s.mesh.F.data(),
                      static_cast<std::uint32_t>(nv)))
      return false;
  } else if (c_ordered<std::int64_t>(f)) {
    if (!copy_faces64(static_cast<const std::int64_t*>(f.data()), nf, s.mesh.F.data(),
                      static_cast<std::uint64_t>(nv)))
      return false;
  } else {
    return false;
  }
  if (labels.is_none()) {
    s.labels = Eigen::VectorXi::Constant(nf, -1);
  } else {
    const py::array l = py::array::ensure(labels);
    if (!l || l.ndim() != 1 || l.shape(0) != nf) return false;
    s.labels.resize(nf);
    if (py::isinstance<py::array_t<std::int32_t>>(l) && l.strides(0) == sizeof(std::int32_t)) {
      if (!copy_labels32(static_cast<const std::int32_t*>(l.data()), nf, s.labels.data()))
        return false;
    } else if (py::isinstance<py::array_t<std::int64_t>>(l) &&
               l.strides(0) == sizeof(std::int64_t)) {
      if (!copy_labels64(static_cast<const std::int64_t*>(l.data()), nf, s.labels.data()))
        return false;
    } else {
      return false;
    }
  }
  s.components = Eigen::VectorXi::Zero(nf);
  return true;
}

}  // namespace

Shape shape_from_arrays(const std::string& name, py::handle V, py::handle F, py::handle labels,
                        py::handle components) {
  MeshFile file;
  Shape& s = file.shape;
  const py::array v = require_n_by_3(V, "V");
  const py::array f = require_n_by_3(F, "F");
  if (f.dtype().kind() != 'i' && f.dtype().kind() != 'u')
    throw UsageError("F must hold integers (int32 or int64), got dtype " +
                     std::string(py::str(f.dtype())));
  if (v.dtype().kind() != 'f' && v.dtype().kind() != 'i' && v.dtype().kind() != 'u')
    throw UsageError("V must hold numbers, got dtype " + std::string(py::str(v.dtype())));
  if (components.is_none() && fast_copy(v, f, labels, s)) {
    s.name = name;
    return std::move(s);
  }
  // The general path: any dtype, then the readers' final checks and their messages.
  s = Shape();
  copy_2d(py::array_t<double, py::array::forcecast>::ensure(v), s.mesh.V);
  if (py::isinstance<py::array_t<std::int32_t>>(f)) {
    copy_2d(py::array_t<std::int32_t, py::array::forcecast>::ensure(f), s.mesh.F);
  } else {
    const auto f64 = py::array_t<std::int64_t, py::array::forcecast>::ensure(f);
    const auto r = f64.unchecked<2>();
    s.mesh.F.resize(r.shape(0), 3);
    for (py::ssize_t i = 0; i < r.shape(0); ++i)
      for (py::ssize_t k = 0; k < 3; ++k) {
        const std::int64_t x = r(i, k);
        if (x < 0 || x >= static_cast<std::int64_t>(s.mesh.V.rows()))
          throw InputError(name, "face " + std::to_string(i),
                           "vertex index " + std::to_string(x) + " out of range [0, " +
                               std::to_string(s.mesh.V.rows()) + ")");
        s.mesh.F(i, k) = static_cast<int>(x);
      }
  }
  if (!labels.is_none()) s.labels = face_vector(labels, s.mesh.F.rows(), "labels");
  if (!components.is_none()) s.components = face_vector(components, s.mesh.F.rows(), "components");
  finish_mesh_file(file, name);
  s.name = name;
  s.source_path.clear();
  return std::move(s);
}

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (auto it = j.begin(); it != j.end(); ++it) d[py::str(it.key())] = to_python(it.value());
      return d;
    }
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& x : j) l.append(to_python(x));
      return l;
    }
    case nlohmann::json::value_t::string:
      return py::str(j.get_ref<const std::string&>());
    case nlohmann::json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(j.get<double>());
    default:
      return py::none();
  }
}

nlohmann::json to_json(py::handle o) {
  if (o.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(o)) return o.cast<bool>();
  if (py::isinstance<py::int_>(o)) return o.cast<std::int64_t>();
  if (py::isinstance<py::float_>(o)) return o.cast<double>();
  if (py::isinstance<py::str>(o)) return o.cast<std::string>();
  if (py::isinstance<py::dict>(o)) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : o.cast<py::dict>()) {
      if (!py::isinstance<py::str>(kv.first)) throw UsageError("step keys must be strings");
      j[kv.first.cast<std::string>()] = to_json(kv.second);
    }
    return j;
  }
  if (py::isinstance<py::array>(o)) return to_json(o.attr("tolist")());
  if (py::isinstance<py::list>(o) || py::isinstance<py::tuple>(o)) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& x : o) j.push_back(to_json(x));
    return j;
  }
  // NumPy scalars (np.float64, np.int32) and other numbers.
  if (py::hasattr(o, "item")) return to_json(o.attr("item")());
  throw UsageError("cannot pass a " + std::string(py::str(o.get_type().attr("__name__"))) +
                   " as a step value (use numbers, strings, lists and dicts)");
}

}  // namespace partsynth::python
