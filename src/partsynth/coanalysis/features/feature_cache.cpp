#include "partsynth/coanalysis/features/feature_cache.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <exception>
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
  if (!r.ok || hr < 0 || hc < 0 || static_cast<size_t>(hr) * hc * 4 > bytes.size())
    return std::nullopt;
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

namespace {

/// Shapes per batch: computed together in parallel and stored in one transaction, so a killed
/// run keeps every finished batch and memory holds one batch's meshes and histograms.
constexpr size_t k_feature_batch = 64;

}  // namespace

std::vector<FaceFeatures> load_or_compute_features(Database& db, const FeatureOptions& options,
                                                   Progress* progress, FeatureCacheReport* report) {
  options.validate();
  const std::string settings = feature_settings_hash(options);
  const std::vector<std::string> names = options.enabled_names();
  const std::vector<Database::ShapeRow> rows = db.list_shapes();
  // Keyed by the geometry alone: relabeling a shape (coanalyze, label painting) keeps its
  // features valid.
  std::vector<std::string> geometry(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) geometry[i] = db.geometry_hash(rows[i].name);
  // Computed with every feature on when the options leave out only inexpensive ones
  // (feature_options_to_compute), so that a later color map or other weights read the entry.
  const FeatureOptions computed_options = feature_options_to_compute(options);
  const bool compute_every = computed_options.enabled_names() != names;
  const std::string computed_settings = feature_settings_hash(computed_options);
  // The preparation report of every shape: stored next to its features (stage "preparation",
  // keyed by the preparation settings and the geometry), recomputed — it is cheap — if absent.
  const std::string prep_settings = preparation_settings_hash(options);
  // The Shape Context centers: stored for this very collection (shape "", keyed by all names
  // and geometry hashes), else fitted on a sample of the histograms taken as they go by.
  const bool sc = options.enabled("sc");
  std::string collection_hash;
  std::optional<Eigen::MatrixXd> centers;
  long sc_rows = 0;
  if (sc) {
    Hasher h;
    h.str("sc-sample:stratified-random");  // how the k-means rows are drawn (ShapeContextSample)
    for (size_t i = 0; i < rows.size(); ++i) h.str(rows[i].name).str(geometry[i]);
    collection_hash = h.hex();
    if (const auto blob = db.get_result("features", "", settings, collection_hash))
      centers = decode_matrix(*blob);
    for (const auto& row : rows) sc_rows += row.num_faces;
  }
  ShapeContextSample sample(sc_rows, options.sc_sample_rows, options.seed);
  const auto use_histograms = [&](FaceFeatures& f) {
    if (!sc) return;
    if (centers) {
      apply_shape_context_centers(f, *centers);
    } else {
      sample.add(f.sc_histograms);
      f.sc_histograms.resize(0, 0);  // read again once the centers are known
    }
  };

  FeatureCacheReport rep;
  rep.shape_names.resize(rows.size());
  rep.preparation.resize(rows.size());
  std::vector<FaceFeatures> out(rows.size());
  for (size_t start = 0; start < rows.size(); start += k_feature_batch) {
    const size_t end = std::min(rows.size(), start + k_feature_batch);
    std::vector<size_t> todo;  // shapes needing preparation (with or without features)
    std::vector<char> is_missing(end - start, 0);
    for (size_t i = start; i < end; ++i) {
      rep.shape_names[i] = rows[i].name;
      if (auto f =
              read_cached_features(db, rows[i].name, geometry[i], rows[i].num_faces, options)) {
        out[i] = std::move(*f);
        ++rep.cached;
        if (const auto blob =
                db.get_result("preparation", rows[i].name, prep_settings, geometry[i]))
          if (const auto pr = decode_preparation_report(*blob)) {
            rep.preparation[i] = *pr;
            continue;
          }
      } else {
        is_missing[i - start] = 1;
        ++rep.computed;
      }
      todo.push_back(i);
    }
    if (!todo.empty()) {
      std::vector<Shape> shapes;
      shapes.reserve(todo.size());
      for (size_t i : todo) shapes.push_back(db.load_shape(rows[i].name));
      // A failure (a broken mesh, a cancelled job) is kept, not thrown through TBB: an exception
      // leaving the body cancels the task group, and with it, silently, the nested parallel
      // loops of the other shapes' computations, which then go on with half-filled arrays (a
      // crash in the AGD). The shapes after a failure are skipped; the finished ones are stored.
      std::vector<std::exception_ptr> failed(todo.size());
      std::vector<char> finished(todo.size(), 0);
      std::atomic<bool> stop{false};
      tbb::parallel_for(size_t(0), todo.size(), [&](size_t j) {
        if (stop.load(std::memory_order_relaxed)) return;
        const size_t i = todo[j];
        try {
          try {
            if (is_missing[i - start])
              out[i] =
                  compute_shape_features(shapes[j].mesh, computed_options, &rep.preparation[i]);
            else
              rep.preparation[i] = prepare_shape(shapes[j].mesh, options.preparation).report;
          } catch (const PreconditionError& e) {
            // The mesh came from the database: its problem is one of this shape's data.
            throw InputError(shapes[j].name, "mesh", e.what());
          }
          finished[j] = 1;
          if (progress && is_missing[i - start]) progress->tick();
        } catch (...) {
          failed[j] = std::current_exception();
          stop = true;
        }
      });
      std::vector<size_t> done;
      for (size_t j = 0; j < todo.size(); ++j)
        if (finished[j]) done.push_back(todo[j]);
      db.transaction([&] {
        for (size_t i : done) {
          if (is_missing[i - start])
            db.put_result("features", rows[i].name, computed_settings, geometry[i],
                          encode_face_features(out[i]));
          db.put_result("preparation", rows[i].name, prep_settings, geometry[i],
                        encode_preparation_report(rep.preparation[i]));
        }
      });
      for (const std::exception_ptr& e : failed)
        if (e) std::rethrow_exception(e);
      if (compute_every)
        for (size_t i : todo)
          if (is_missing[i - start]) out[i] = select_feature_columns(out[i], names);
    }
    for (size_t i = start; i < end; ++i) use_histograms(out[i]);
  }
  if (sc && !centers) {
    centers = fit_shape_context_centers(sample, options);
    rep.quantization_computed = true;
    db.put_result("features", "", settings, collection_hash, encode_matrix(*centers));
    // Every shape's histograms are stored now: read them back one batch at a time.
    for (size_t start = 0; start < rows.size(); start += k_feature_batch) {
      const size_t end = std::min(rows.size(), start + k_feature_batch);
      for (size_t i = start; i < end; ++i)
        if (auto f =
                read_cached_features(db, rows[i].name, geometry[i], rows[i].num_faces, options);
            f && f->sc_histograms.rows() == out[i].num_faces())
          out[i].sc_histograms = std::move(f->sc_histograms);
      tbb::parallel_for(start, end,
                        [&](size_t i) { apply_shape_context_centers(out[i], *centers); });
    }
  }
  if (report) *report = rep;
  return out;
}

}  // namespace partsynth
