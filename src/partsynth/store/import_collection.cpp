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
  ImportReport report;
  std::vector<int> map;
  bool identity = true;
  const size_t n = collection.shapes.size();
  size_t next = 0;
  Shape scratch;
  bool first = true;
  while (first || next < n) {
    db.transaction([&] {
      if (first) {
        LabelSet merged = db.labels();
        const int before = merged.size();
        map = merge_labels(merged, collection.labels);
        for (int i = 0; i < static_cast<int>(map.size()); ++i) identity = identity && map[i] == i;
        if (merged.size() != before) db.put_labels(merged);
        if (!collection.family.empty() && !db.meta("family"))
          db.set_meta("family", collection.family);
        for (const auto& [key, value] : meta) db.set_meta(key, value);
      }
      const size_t end = std::min(n, next + k_import_batch_size);
      for (size_t i = next; i < end; ++i) {
        if (db.put_shape(reindexed(collection.shapes[i], map, identity, scratch)))
          ++report.written;
        else
          ++report.skipped;
        if (progress) progress->tick();
      }
    });
    // Advance only after the batch committed.
    first = false;
    next = std::min(n, next + k_import_batch_size);
  }
  return report;
}

ImportReport import_collection_file(const std::filesystem::path& file, const Collection& collection,
                                    Progress* progress,
                                    const std::map<std::string, std::string>& meta) {
  namespace fs = std::filesystem;
  std::error_code ec;
  ImportReport report;
  if (fs::exists(file, ec)) {
    Database db = Database::open(file);
    db.transaction([&] { report = import_collection(db, collection, progress, meta); });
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
      db.transaction([&] { report = import_collection(db, collection, progress, meta); });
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
