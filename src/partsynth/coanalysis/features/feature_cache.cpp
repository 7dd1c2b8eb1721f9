#include "partsynth/coanalysis/features/feature_cache.h"

#include <cstdint>
#include <cstring>
#include <vector>

#include <tbb/parallel_for.h>

#include "partsynth/coanalysis/features/compute_features.h"
#include "partsynth/coanalysis/features/feature_cache_entry.h"
#include "partsynth/coanalysis/preparation/prepare_shape.h"
#include "partsynth/core/content_hash.h"
#include "partsynth/core/error.h"
#include "partsynth/store/database.h"

namespace partsynth {
namespace {

constexpr char k_magic[8] = {'P', 'S', 'F', 'E', 'A', 'T', '1', '\n'};
constexpr char k_matrix_magic[8] = {'P', 'S', 'M', 'A', 'T', '1', '\n', '\0'};

void put_i32(std::string& s, int32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }

struct Reader {
  std::string_view b;
  size_t at = 0;
  bool ok = true;
  bool take(void* out, size_t n) {
    if (!ok || b.size() - at < n) return ok = false;
    std::memcpy(out, b.data() + at, n);
    at += n;
    return true;
  }
  int32_t i32() {
    int32_t v = 0;
    take(&v, 4);
    return v;
  }
};

}  // namespace

std::string encode_face_features(const FaceFeatures& f) {
  std::string s(k_magic, 8);
  put_i32(s, static_cast<int32_t>(f.names.size()));
  for (size_t i = 0; i < f.names.size(); ++i) {
    put_i32(s, static_cast<int32_t>(f.names[i].size()));
    s += f.names[i];
    put_i32(s, i < f.categories.size() ? f.categories[i] : 0);
  }
  put_i32(s, static_cast<int32_t>(f.values.rows()));
  // Row-major values.
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> V = f.values;
  s.append(reinterpret_cast<const char*>(V.data()), sizeof(double) * static_cast<size_t>(V.size()));
  put_i32(s, static_cast<int32_t>(f.sc_histograms.rows()));
  put_i32(s, static_cast<int32_t>(f.sc_histograms.cols()));
  const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> H = f.sc_histograms;
  s.append(reinterpret_cast<const char*>(H.data()), sizeof(float) * static_cast<size_t>(H.size()));
  return s;
}

std::optional<FaceFeatures> decode_face_features(std::string_view bytes) {
  Reader r{bytes};
  char magic[8];
  if (!r.take(magic, 8) || std::memcmp(magic, k_magic, 8) != 0) return std::nullopt;
  FaceFeatures f;
  const int32_t ncol = r.i32();
  if (!r.ok || ncol < 0 || ncol > 64) return std::nullopt;
  for (int32_t i = 0; i < ncol; ++i) {
    const int32_t len = r.i32();
    if (!r.ok || len < 0 || len > 256) return std::nullopt;
    std::string name(static_cast<size_t>(len), '\0');
    if (!r.take(name.data(), name.size())) return std::nullopt;
    f.names.push_back(name);
    f.categories.push_back(r.i32());
  }
  const int32_t rows = r.i32();
  if (!r.ok || rows < 0 || static_cast<size_t>(rows) * ncol * 8 > bytes.size()) return std::nullopt;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> V(rows, ncol);
  if (!r.take(V.data(), sizeof(double) * static_cast<size_t>(V.size()))) return std::nullopt;
  f.values = V;
  const int32_t hr = r.i32(), hc = r.i32();
  if (!r.ok || hr < 0 || hc < 0 || static_cast<size_t>(hr) * hc * 4 > bytes.size()) return std::nullopt;
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> H(hr, hc);
  if (!r.take(H.data(), sizeof(float) * static_cast<size_t>(H.size()))) return std::nullopt;
  f.sc_histograms = H;
  if (r.at != bytes.size() || !f.values.array().isFinite().all()) return std::nullopt;
  return f;
}

std::string encode_matrix(const Eigen::MatrixXd& M) {
  std::string s(k_matrix_magic, 8);
  put_i32(s, static_cast<int32_t>(M.rows()));
  put_i32(s, static_cast<int32_t>(M.cols()));
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> R = M;
  s.append(reinterpret_cast<const char*>(R.data()), sizeof(double) * static_cast<size_t>(R.size()));
  return s;
}

std::optional<Eigen::MatrixXd> decode_matrix(std::string_view bytes) {
  Reader r{bytes};
  char magic[8];
  if (!r.take(magic, 8) || std::memcmp(magic, k_matrix_magic, 8) != 0) return std::nullopt;
  const int32_t rows = r.i32(), cols = r.i32();
  if (!r.ok || rows < 0 || cols < 0 || static_cast<size_t>(rows) * cols * 8 + 16 != bytes.size())
    return std::nullopt;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> R(rows, cols);
  if (!r.take(R.data(), sizeof(double) * static_cast<size_t>(R.size()))) return std::nullopt;
  return Eigen::MatrixXd(R);
}

std::vector<FaceFeatures> load_or_compute_features(Database& db, const FeatureOptions& options,
                                                   Progress* progress, FeatureCacheReport* report) {
  options.validate();
  // Computed with every feature on when the options leave out only inexpensive ones
  // (feature_options_to_compute), so that a later color map or other weights read the entry.
  const FeatureOptions computed_options = feature_options_to_compute(options);
  const bool compute_every = computed_options.enabled_names() != options.enabled_names();
  const std::vector<Database::ShapeRow> rows = db.list_shapes();
  const std::vector<std::string> names = options.enabled_names();
  // Keyed by the geometry alone: relabeling a shape (coanalyze, label painting) keeps its
  // features valid.
  std::vector<std::string> geometry(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) geometry[i] = db.geometry_hash(rows[i].name);
  std::vector<FaceFeatures> out(rows.size());
  std::vector<size_t> missing;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (auto f = read_cached_features(db, rows[i].name, geometry[i], rows[i].num_faces, options)) {
      out[i] = std::move(*f);
      continue;
    }
    missing.push_back(i);
  }
  FeatureCacheReport rep;
  rep.cached = static_cast<int>(rows.size() - missing.size());
  rep.computed = static_cast<int>(missing.size());
  // The preparation report of every shape: stored next to its features (stage "preparation",
  // keyed by the preparation settings and the geometry), recomputed — it is cheap — if absent.
  const std::string prep_settings = preparation_settings_hash(options);
  rep.shape_names.resize(rows.size());
  rep.preparation.resize(rows.size());
  std::vector<size_t> todo = missing;  // shapes needing preparation (with or without features)
  {
    std::vector<char> is_missing(rows.size(), 0);
    for (size_t i : missing) is_missing[i] = 1;
    for (size_t i = 0; i < rows.size(); ++i) {
      rep.shape_names[i] = rows[i].name;
      if (is_missing[i]) continue;
      if (const auto blob = db.get_result("preparation", rows[i].name, prep_settings, geometry[i]))
        if (const auto pr = decode_preparation_report(*blob)) {
          rep.preparation[i] = *pr;
          continue;
        }
      todo.push_back(i);
    }
  }
  if (!todo.empty()) {
    std::vector<char> is_missing(rows.size(), 0);
    for (size_t i : missing) is_missing[i] = 1;
    std::vector<Shape> shapes;
    shapes.reserve(todo.size());
    for (size_t i : todo) shapes.push_back(db.load_shape(rows[i].name));
    tbb::parallel_for(size_t(0), todo.size(), [&](size_t j) {
      const size_t i = todo[j];
      try {
        if (is_missing[i])
          out[i] = compute_shape_features(shapes[j].mesh, computed_options, &rep.preparation[i]);
        else
          rep.preparation[i] = prepare_shape(shapes[j].mesh, options.preparation).report;
      } catch (const UsageError& e) {
        throw InputError(shapes[j].name, "mesh", e.what());
      }
      if (progress && is_missing[i]) progress->tick();
    });
    db.transaction([&] {
      for (size_t i : todo) {
        if (is_missing[i])
          db.put_result("features", rows[i].name, feature_settings_hash(computed_options),
                        geometry[i], encode_face_features(out[i]));
        db.put_result("preparation", rows[i].name, prep_settings, geometry[i],
                      encode_preparation_report(rep.preparation[i]));
      }
    });
    if (compute_every)
      for (size_t i : missing) out[i] = select_feature_columns(out[i], names);
  }
  if (options.enabled("sc")) {
    Hasher h;
    for (size_t i = 0; i < rows.size(); ++i) h.str(rows[i].name).str(geometry[i]);
    const std::string collection_hash = h.hex();
    const std::string settings = feature_settings_hash(options);
    std::optional<Eigen::MatrixXd> centers;
    if (const auto blob = db.get_result("features", "", settings, collection_hash))
      centers = decode_matrix(*blob);
    if (!centers) {
      centers = fit_shape_context_centers(out, options);
      rep.quantization_computed = true;
      db.put_result("features", "", settings, collection_hash, encode_matrix(*centers));
    }
    apply_shape_context_centers(out, *centers);
  }
  if (report) *report = rep;
  return out;
}

}  // namespace partsynth
