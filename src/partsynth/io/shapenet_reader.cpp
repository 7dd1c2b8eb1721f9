// Tested by tests/datasets/shapenet_import_test.cpp (ShapeNetCore layouts built from the samples).
#include "partsynth/io/shapenet_reader.h"

#include <algorithm>
#include <map>

#include "partsynth/core/bounded_json.h"
#include "partsynth/core/error.h"
#include "partsynth/core/name_check.h"
#include "partsynth/io/file_bytes.h"
#include "partsynth/io/mesh_file.h"

namespace partsynth {
namespace {

namespace fs = std::filesystem;

constexpr int k_max_search_depth = 6;

/// The model folder of a ShapeNetCore mesh file, or empty when `file` is not one.
fs::path model_folder(const fs::path& file) {
  const std::string name = file.filename().string();
  if (name == "model_normalized.obj" && file.parent_path().filename() == "models")
    return file.parent_path().parent_path();
  if (name == "model.obj") return file.parent_path();
  return {};
}

}  // namespace

std::vector<ShapeNetModel> list_shapenet(const fs::path& dir,
                                         const std::set<std::string>& taxonomy) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir.string(), "",
                     "cannot open folder: " + (ec ? ec.message() : std::string("not a folder")));
  std::vector<ShapeNetModel> models;
  std::map<std::string, fs::path> seen;  // model folder -> mesh (v2 wins over v1)
  fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end;
  if (ec) throw InputError(dir.string(), "", "cannot open folder: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw InputError(dir.string(), "", "cannot list folder: " + ec.message());
    const fs::path p = it->path();
    if (p.filename().string().front() == '.') {
      if (it->is_directory(ec)) it.disable_recursion_pending();
      continue;
    }
    if (it->is_directory(ec)) {
      if (it.depth() >= k_max_search_depth) it.disable_recursion_pending();
      continue;
    }
    const fs::path folder = model_folder(p);
    if (folder.empty() || !it->is_regular_file(ec)) continue;
    auto [at, inserted] = seen.emplace(folder.string(), p);
    if (!inserted && p.filename() == "model_normalized.obj") at->second = p;
  }
  for (const auto& [folder_text, mesh] : seen) {
    const fs::path folder(folder_text);
    ShapeNetModel m;
    m.mesh = mesh;
    m.model = folder.filename().string();
    m.synset = folder.parent_path().filename().string();
    check_name(m.model, mesh.string(), "", "model id (the folder name)");
    check_name(m.synset, mesh.string(), "", "synset id (the folder name)");
    if (!taxonomy.empty() && !taxonomy.count(m.synset)) continue;
    models.push_back(std::move(m));
  }
  if (models.empty())
    throw InputError(dir.string(), "",
                     std::string("no ShapeNetCore models found") +
                         (taxonomy.empty() ? "" : " of the given taxonomy ids") +
                         " (expected <synset>/<model id>/models/model_normalized.obj or "
                         "<synset>/<model id>/model.obj)");
  for (const std::string& t : taxonomy)
    if (std::none_of(models.begin(), models.end(),
                     [&](const ShapeNetModel& m) { return m.synset == t; }))
      throw InputError(dir.string(), "taxonomy id " + t,
                       "no models of this synset under the folder");
  std::sort(models.begin(), models.end(), [](const ShapeNetModel& a, const ShapeNetModel& b) {
    return a.synset != b.synset ? a.synset < b.synset : a.model < b.model;
  });
  std::map<std::string, int> count;
  for (const ShapeNetModel& m : models) ++count[m.model];
  for (ShapeNetModel& m : models) m.name = count[m.model] > 1 ? m.synset + "_" + m.model : m.model;
  return models;
}

std::string shapenet_category_name(const fs::path& root, const std::string& synset) {
  const fs::path file = root / "taxonomy.json";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return "";
  const nlohmann::json j = parse_bounded_json(read_file_bytes(file), file.string());
  if (!j.is_array()) return "";
  for (const nlohmann::json& e : j) {
    if (!e.is_object() || !e.contains("synsetId") || !e["synsetId"].is_string() ||
        e["synsetId"].get<std::string>() != synset || !e.contains("name") || !e["name"].is_string())
      continue;
    std::string name = e["name"];
    name = name.substr(0, name.find(','));
    return name_problem(name).empty() ? name : "";
  }
  return "";
}

DatasetCollection read_shapenet(const fs::path& dir, const std::set<std::string>& taxonomy,
                                const ImportOptions& options, Progress* progress) {
  const std::vector<ShapeNetModel> models = list_shapenet(dir, taxonomy);
  CollectionSource src;
  std::set<std::string> synsets;
  for (const ShapeNetModel& m : models) {
    CollectionEntry e;
    e.mesh = m.mesh;
    e.name = m.name;
    src.entries.push_back(std::move(e));
    synsets.insert(m.synset);
  }
  const fs::path folder = dir.filename().empty() ? dir.parent_path() : dir;
  if (synsets.size() == 1) {
    src.family = shapenet_category_name(dir, *synsets.begin());
    if (src.family.empty()) src.family = *synsets.begin();
  } else {
    src.family = folder.filename().string();
  }
  DatasetCollection out;
  out.collection = read_collection_source(src, options, progress);
  for (const ShapeNetModel& m : models) {
    out.meta[shape_meta_key(m.name, "shapenet_synset")] = m.synset;
    if (m.name != m.model) out.meta[shape_meta_key(m.name, "shapenet_model_id")] = m.model;
  }
  out.report = {{"format", "shapenet"}, {"synsets", synsets}};
  return out;
}

}  // namespace partsynth
