#include "partsynth/coanalysis/segmentation/segmentation_store.h"

#include <optional>
#include <set>

#include <tbb/parallel_for.h>

#include "partsynth/coanalysis/segmentation/segmentation_registry.h"
#include "partsynth/core/content_hash.h"
#include "partsynth/core/error.h"
#include "partsynth/core/parse_number.h"
#include "partsynth/store/blob_codec.h"

namespace partsynth {
namespace {

constexpr int k_batch = 32;

/// The stored result's settings key: the method and count, and the algorithm's own settings
/// text when it has one (a new version of the algorithm makes old results stale).
std::string settings_hash(const SegmentationKey& key, const SegmentationAlgorithm& algorithm) {
  Hasher h;
  h.str("segmentation-v1").str(key.text());
  if (const std::string extra = algorithm.settings(); !extra.empty()) h.str(extra);
  return h.hex();
}

std::string encode(const std::vector<int>& seg) {
  Eigen::VectorXi v(static_cast<Eigen::Index>(seg.size()));
  for (size_t i = 0; i < seg.size(); ++i) v[static_cast<Eigen::Index>(i)] = seg[i];
  return encode_int32(v);
}

/// The input hash a stored segmentation of `row` is keyed by: the geometry hash when the method
/// reads only the mesh and the count is fixed (so relabeling keeps it), else the content hash
/// (labels-based methods, and `auto`, whose count comes from the labels).
std::string input_hash(const Database& db, const Database::ShapeRow& row,
                       const SegmentationKey& key, const SegmentationAlgorithm& algorithm) {
  if (algorithm.reads_geometry_only() && key.n_segments > 0) return db.geometry_hash(row.name);
  return row.content_hash;
}

}  // namespace

std::string SegmentationKey::text() const {
  return method + ":" + (n_segments <= 0 ? std::string("auto") : std::to_string(n_segments));
}

SegmentationKey SegmentationKey::parse(const std::string& text) {
  const size_t colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0)
    throw UsageError("segmentation key '" + text + "': expected METHOD:N");
  SegmentationKey k;
  k.method = text.substr(0, colon);
  const std::string n = text.substr(colon + 1);
  if (n == "auto") {
    k.n_segments = 0;
  } else {
    const std::optional<int> count = to_int<int>(n);
    if (!count || *count < 1)
      throw UsageError("segmentation key '" + text + "': N must be a positive integer or auto");
    k.n_segments = *count;
  }
  return k;
}

int segments_for_auto(const Shape& shape) {
  std::set<int> labels;
  for (Eigen::Index i = 0; i < shape.labels.size(); ++i)
    if (shape.labels[i] >= 0) labels.insert(shape.labels[i]);
  return labels.empty() ? 8 : static_cast<int>(labels.size());
}

std::vector<int> segment_shape_for_key(const Shape& shape, const SegmentationKey& key,
                                       const SegmentationAlgorithm& algorithm, std::string* note) {
  if (note) note->clear();
  int count = key.n_segments > 0 ? key.n_segments : segments_for_auto(shape);
  if (count > shape.num_faces()) {
    if (note)
      *note = shape.name + ": " + std::to_string(count) + " segments requested, the mesh has " +
              std::to_string(shape.num_faces()) + " faces; using " +
              std::to_string(shape.num_faces());
    count = shape.num_faces();
  }
  return algorithm.segment(shape, count);
}

bool has_segmentation(const Database& db, const Database::ShapeRow& row,
                      const SegmentationKey& key) {
  const auto algorithm = make_segmentation_algorithm(key.method);
  return db
      .get_result(k_segmentation_stage, row.name, settings_hash(key, *algorithm),
                  input_hash(db, row, key, *algorithm))
      .has_value();
}

void store_segmentation(Database& db, const Database::ShapeRow& row, const SegmentationKey& key,
                        const std::vector<int>& segments) {
  const auto algorithm = make_segmentation_algorithm(key.method);
  if (segments.size() != static_cast<size_t>(row.num_faces))
    throw InputError(row.name, "segmentation",
                     std::to_string(segments.size()) + " segment ids for " +
                         std::to_string(row.num_faces) + " faces");
  for (size_t f = 0; f < segments.size(); ++f)
    if (segments[f] < 0)
      throw InputError(
          row.name, "segmentation",
          "face " + std::to_string(f) + ": segment id " + std::to_string(segments[f]) + " < 0");
  db.put_result(k_segmentation_stage, row.name, settings_hash(key, *algorithm),
                input_hash(db, row, key, *algorithm), encode(segments));
}

SegmentDatabaseReport segment_database(Database& db, const SegmentationKey& key,
                                       Progress* progress) {
  const auto algorithm = make_segmentation_algorithm(key.method);  // validates the name
  SegmentDatabaseReport report;
  const auto rows = db.list_shapes();
  const std::string shash = settings_hash(key, *algorithm);
  const int n = static_cast<int>(rows.size());
  for (int start = 0; start < n; start += k_batch) {
    const int end = std::min(n, start + k_batch);
    std::vector<int> todo;
    std::vector<Shape> shapes(end - start);
    std::vector<std::string> inputs(end - start);
    for (int i = start; i < end; ++i) {
      inputs[i - start] = input_hash(db, rows[i], key, *algorithm);
      if (db.get_result(k_segmentation_stage, rows[i].name, shash, inputs[i - start])) {
        ++report.reused;
        if (progress) progress->tick();
        continue;
      }
      shapes[i - start] = db.load_shape(rows[i].name);
      todo.push_back(i);
    }
    std::vector<std::vector<int>> result(todo.size());
    std::vector<std::string> notes(todo.size());
    tbb::parallel_for(size_t(0), todo.size(), [&](size_t t) {
      result[t] = segment_shape_for_key(shapes[todo[t] - start], key, *algorithm, &notes[t]);
      if (progress) progress->tick();
    });
    for (const auto& note : notes)
      if (!note.empty()) report.notes.push_back(note);
    if (!todo.empty()) {
      db.transaction([&] {
        for (size_t t = 0; t < todo.size(); ++t)
          db.put_result(k_segmentation_stage, rows[todo[t]].name, shash, inputs[todo[t] - start],
                        encode(result[t]));
      });
      report.computed += static_cast<int>(todo.size());
    }
  }
  db.set_meta(k_segmentation_meta, key.text());
  return report;
}

std::optional<std::vector<int>> load_segmentation(const Database& db, const Database::ShapeRow& row,
                                                  const SegmentationKey& key) {
  const auto algorithm = make_segmentation_algorithm(key.method);
  const auto blob = db.get_result(k_segmentation_stage, row.name, settings_hash(key, *algorithm),
                                  input_hash(db, row, key, *algorithm));
  if (!blob) return std::nullopt;
  if (blob->size() != static_cast<size_t>(row.num_faces) * 4)
    throw StoreError(db.path().string() + ": shape " + row.name + ": stored segmentation has " +
                     std::to_string(blob->size() / 4) + " entries, the shape has " +
                     std::to_string(row.num_faces) + " faces");
  const Eigen::VectorXi v = decode_int32_vector(*blob, row.num_faces);
  return std::vector<int>(v.data(), v.data() + v.size());
}

std::optional<SegmentationKey> current_segmentation(const Database& db) {
  const auto text = db.meta(k_segmentation_meta);
  if (!text) return std::nullopt;
  return SegmentationKey::parse(*text);
}

std::vector<std::vector<int>> load_segmentations(const Database& db,
                                                 const std::optional<SegmentationKey>& key) {
  const auto k = key ? key : current_segmentation(db);
  if (!k) throw UsageError(db.path().string() + ": not segmented yet (run `partsynth segment`)");
  std::vector<std::vector<int>> out;
  for (const auto& row : db.list_shapes()) {
    auto seg = load_segmentation(db, row, *k);
    if (!seg)
      throw UsageError(db.path().string() + ": the " + k->text() + " segmentation of shape " +
                       row.name + " is missing or out of date (run `partsynth segment`)");
    out.push_back(std::move(*seg));
  }
  return out;
}

}  // namespace partsynth
