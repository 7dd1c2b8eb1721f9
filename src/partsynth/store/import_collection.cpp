#include "partsynth/store/import_collection.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <unordered_set>
#include <vector>

#include "partsynth/core/error.h"
#include "partsynth/core/name_check.h"

namespace partsynth {
namespace {

/// Merge `incoming` into `stored` by name; returns incoming index -> merged index.
std::vector<int> merge_labels(LabelSet& stored, const LabelSet& incoming) {
  std::vector<int> map(incoming.names.size());
  for (int i = 0; i < incoming.size(); ++i) {
    if (auto j = stored.find(incoming.names[i])) {
      map[i] = *j;
      continue;
    }
    stored.names.push_back(incoming.names[i]);
    stored.colors.push_back(i < static_cast<int>(incoming.colors.size())
                                ? incoming.colors[i]
                                : palette_color(stored.size() - 1));
    map[i] = stored.size() - 1;
  }
  return map;
}

/// The shape with its labels mapped through `map` (identity maps reuse the shape as is).
const Shape& reindexed(const Shape& s, const std::vector<int>& map, bool identity, Shape& scratch) {
  const int n = static_cast<int>(map.size());
  for (int f = 0; f < s.labels.size(); ++f)
    if (s.labels[f] < -1 || s.labels[f] >= n)
      throw InputError(s.name, "face " + std::to_string(f),
                       "label " + std::to_string(s.labels[f]) +
                           " out of range (the collection has " + std::to_string(n) + " labels)");
  if (identity) return s;
  scratch = s;
  for (int f = 0; f < scratch.labels.size(); ++f)
    if (scratch.labels[f] >= 0) scratch.labels[f] = map[scratch.labels[f]];
  return scratch;
}

}  // namespace

ImportReport import_collection(Database& db, const Collection& collection, Progress* progress,
                               const std::map<std::string, std::string>& meta) {
  // Every name is checked before anything is written (the stream form checks them as it reads).
  {
    std::unordered_set<std::string> names;
    for (size_t i = 0; i < collection.shapes.size(); ++i) {
      const Shape& s = collection.shapes[i];
      check_name(s.name, s.source_path.empty() ? "import" : s.source_path,
                 "shape " + std::to_string(i), "shape name");
      if (!names.insert(s.name).second)
        throw UsageError("the collection has two shapes named " + s.name);
    }
    for (size_t i = 0; i < collection.labels.names.size(); ++i)
      check_name(collection.labels.names[i], "import", "label " + std::to_string(i), "label name");
    check_name(collection.family, "import", "family", "family name");
    for (const auto& [key, value] : meta) {
      check_name(key, "import", "meta " + key, "meta key");
      check_name(value, "import", "meta " + key, "meta value");
    }
  }
  CollectionStream stream(collection);
  return import_collection(db, stream, progress, meta);
}

ImportReport import_collection(Database& db, ShapeStream& shapes, Progress* progress,
                               const std::map<std::string, std::string>& meta) {
  check_name(shapes.family(), "import", "family", "family name");
  for (const auto& [key, value] : meta) {
    check_name(key, "import", "meta " + key, "meta key");
    check_name(value, "import", "meta " + key, "meta value");
  }
  ImportReport report;
  std::vector<int> map;
  bool identity = true;
  int merged_count = 0;  // labels of the stream merged into the database so far
  // Merge the stream's labels into the database's when they grew (inside a transaction).
  const auto merge = [&] {
    const LabelSet& incoming = shapes.labels();
    for (int i = merged_count; i < incoming.size(); ++i)
      check_name(incoming.names[i], "import", "label " + std::to_string(i), "label name");
    LabelSet merged = db.labels();
    const int before = merged.size();
    map = merge_labels(merged, incoming);
    identity = true;
    for (int i = 0; i < static_cast<int>(map.size()); ++i) identity = identity && map[i] == i;
    if (merged.size() != before) db.put_labels(merged);
    merged_count = incoming.size();
  };
  std::unordered_set<std::string> names;
  size_t index = 0;
  Shape scratch;
  bool first = true, done = false;
  while (!done) {
    db.transaction([&] {
      if (first) {
        merge();
        if (!shapes.family().empty() && !db.meta("family")) db.set_meta("family", shapes.family());
        for (const auto& [key, value] : meta) db.set_meta(key, value);
      }
      for (int k = 0; k < k_import_batch_size; ++k) {
        const Shape* s = shapes.next();
        if (!s) {
          done = true;
          break;
        }
        check_name(s->name, s->source_path.empty() ? "import" : s->source_path,
                   "shape " + std::to_string(index), "shape name");
        if (!names.insert(s->name).second)
          throw UsageError("the collection has two shapes named " + s->name);
        if (shapes.labels().size() != merged_count) merge();
        if (db.put_shape(reindexed(*s, map, identity, scratch)))
          ++report.written;
        else
          ++report.skipped;
        ++index;
        if (progress) progress->tick();
      }
    });
    first = false;
  }
  return report;
}

ImportReport import_collection_file(const std::filesystem::path& file, const Collection& collection,
                                    Progress* progress,
                                    const std::map<std::string, std::string>& meta) {
  CollectionStream stream(collection);
  return import_collection_file(file, stream, progress, meta);
}

ImportReport import_collection_file(const std::filesystem::path& file, ShapeStream& shapes,
                                    Progress* progress,
                                    const std::map<std::string, std::string>& meta) {
  namespace fs = std::filesystem;
  std::error_code ec;
  ImportReport report;
  if (fs::exists(file, ec)) {
    Database db = Database::open(file);
    db.transaction([&] { report = import_collection(db, shapes, progress, meta); });
    return report;
  }
  const fs::path parent = file.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw StoreError(file.string() + ": cannot create: folder " + parent.string() +
                     " does not exist");
  std::string temp_name = ".";  // (appended, not "." + ...: GCC 12 warns falsely, -Wrestrict)
  temp_name += file.filename().string();
  temp_name += ".importing-";
  temp_name += std::to_string(::getpid());
  const fs::path temp = parent / temp_name;
  const auto remove_temp = [&] {
    for (const char* suffix : {"", "-wal", "-shm", "-journal"})
      fs::remove(fs::path(temp.string() + suffix), ec);
  };
  remove_temp();  // left by an earlier process with the same id
  try {
    {
      Database db = Database::create_or_open(temp);
      db.transaction([&] { report = import_collection(db, shapes, progress, meta); });
    }  // closed: SQLite checkpoints the WAL into the file and removes it
    fs::rename(temp, file, ec);
    if (ec)
      throw StoreError(file.string() +
                       ": cannot create: renaming the imported database failed: " + ec.message());
  } catch (...) {
    remove_temp();
    throw;
  }
  return report;
}

}  // namespace partsynth
