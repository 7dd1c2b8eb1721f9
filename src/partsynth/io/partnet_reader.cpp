// Tested by tests/datasets/partnet_import_test.cpp (PartNet layouts built from the samples).
#include "partsynth/io/partnet_reader.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdint>
#include <map>
#include <optional>
#include <set>

#include "partsynth/core/bounded_json.h"
#include "partsynth/core/error.h"
#include "partsynth/core/mesh_check.h"
#include "partsynth/core/name_check.h"
#include "partsynth/io/collection_reader.h"
#include "partsynth/io/file_bytes.h"
#include "partsynth/io/label_csv.h"
#include "partsynth/io/obj_reader.h"
#include "partsynth/io/text_scan.h"

namespace partsynth {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string join_path(const std::vector<std::string>& path) {
  std::string s;
  for (const std::string& p : path) s += (s.empty() ? "" : "/") + p;
  return s;
}

/// Walk the hierarchy iteratively (the depth is bounded by parse_bounded_json already).
void collect_leaves(const json& root, const std::string& file, std::vector<PartNetLeaf>& leaves) {
  struct Item {
    const json* node;
    std::vector<std::string> path;
  };
  std::vector<Item> stack{{&root, {}}};
  std::map<std::string, std::string> owner;  // obj name -> leaf path
  while (!stack.empty()) {
    Item item = std::move(stack.back());
    stack.pop_back();
    const json& n = *item.node;
    const std::string here = join_path(item.path);
    const auto fail = [&](const std::string& problem) {
      throw InputError(file, "node " + (here.empty() ? std::string("(root)") : here), problem);
    };
    if (!n.is_object()) fail("a node must be an object {\"name\", \"objs\", \"children\"}");
    if (!n.contains("name") || !n["name"].is_string() || n["name"].get<std::string>().empty())
      fail("missing \"name\" (a non-empty string)");
    const std::string name = n["name"];
    item.path.push_back(name);
    const std::string path = join_path(item.path);
    const auto fail_here = [&](const std::string& problem) {
      throw InputError(file, "node " + path, problem);
    };
    check_name(name, file, "node " + here, "part name");
    int id = -1;
    if (n.contains("id")) {
      const json& v = n["id"];
      if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<uint64_t>() > INT32_MAX) ||
          (!v.is_number_unsigned() && (v.get<int64_t>() < 0 || v.get<int64_t>() > INT32_MAX)))
        fail_here("\"id\" must be an integer in [0, 2^31)");
      id = static_cast<int>(v.get<int64_t>());
    }
    const bool has_children = n.contains("children") && !n["children"].empty();
    if (n.contains("children") && !n["children"].is_array())
      fail_here("\"children\" must be an array of nodes");
    if (has_children) {
      // Push in reverse so leaves come out in the file's order.
      for (auto it = n["children"].rbegin(); it != n["children"].rend(); ++it)
        stack.push_back({&*it, item.path});
      continue;
    }
    PartNetLeaf leaf;
    leaf.path = item.path;
    leaf.id = id;
    if (n.contains("objs")) {
      if (!n["objs"].is_array()) fail_here("\"objs\" must be an array of mesh names");
      for (const json& o : n["objs"]) {
        if (!o.is_string() || o.get<std::string>().empty())
          fail_here("\"objs\" must hold non-empty mesh names");
        const std::string obj = o;
        if (obj.find_first_of("/\\") != std::string::npos || obj == "." || obj == "..")
          fail_here("obj name '" + printable_name(obj) + "' is not a plain file name");
        check_name(obj, file, "node " + path, "obj name");
        auto [at, inserted] = owner.emplace(obj, path);
        if (!inserted) fail_here("obj '" + obj + "' also belongs to the leaf " + at->second);
        leaf.objs.push_back(obj);
      }
    }
    if (leaf.objs.empty()) fail_here("a leaf part without meshes (\"objs\" is empty)");
    leaves.push_back(std::move(leaf));
  }
}

bool is_annotation(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "result_after_merging.json", ec) ||
         fs::is_regular_file(dir / "result.json", ec);
}

struct PartNetMeta {
  std::string anno_id, model_id, model_cat;
};

PartNetMeta read_meta(const fs::path& dir) {
  PartNetMeta m;
  m.anno_id = dir.filename().string();
  const fs::path file = dir / "meta.json";
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return m;
  const json j = parse_bounded_json(read_file_bytes(file), file.string());
  if (!j.is_object()) throw InputError(file.string(), "", "meta.json must be a JSON object");
  for (const auto& [key, out] : {std::pair<const char*, std::string*>{"anno_id", &m.anno_id},
                                 {"model_id", &m.model_id},
                                 {"model_cat", &m.model_cat}}) {
    if (!j.contains(key)) continue;
    const json& v = j[key];
    if (v.is_string())
      *out = v.get<std::string>();
    else if (v.is_number_unsigned())
      *out = std::to_string(v.get<uint64_t>());
    else if (v.is_number_integer())
      *out = std::to_string(v.get<int64_t>());
    else
      throw InputError(file.string(), key, "must be a string");
    check_name(*out, file.string(), key, key);
  }
  if (m.anno_id.empty()) throw InputError(file.string(), "anno_id", "is empty");
  return m;
}

/// The label of a leaf from the mapping: the longest mapped path that is a prefix of the leaf's.
const std::string* mapped_label(const NameMapTable& map, const std::vector<std::string>& path) {
  for (size_t n = path.size(); n > 0; --n) {
    const std::vector<std::string> prefix(path.begin(), path.begin() + static_cast<long>(n));
    if (const std::string* l = map.find(join_path(prefix))) return l;
  }
  return nullptr;
}

}  // namespace

NameMapTable read_partnet_mapping(const fs::path& file) {
  const std::string data = read_file_bytes(file);
  const std::string fname = file.string();
  text::LineReader lines(data);
  std::string_view line;
  while (lines.next(line)) {
    std::string_view t = text::trim(line);
    if (lines.line_no() == 1 && t.substr(0, 3) == "\xEF\xBB\xBF") t = text::trim(t.substr(3));
    if (t.empty()) continue;
    std::string head(t.substr(0, 5));
    for (char& c : head) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (head == "path,") return parse_name_map_csv(data, fname, "path", "label");
    break;
  }
  // PartNet's level files: "<id> <path> [<kind>]" per line; the label is the path's last name.
  NameMapTable table;
  table.file = fname;
  text::LineReader level(data);
  while (level.next(line)) {
    if (text::trim(line).empty()) continue;
    const std::string element = "line " + std::to_string(level.line_no());
    text::Tokens t(line);
    std::string_view id, path, kind, extra;
    long long number;
    if (!t.next(id) || !t.next(path) || !text::parse_int(id, number) ||
        (t.next(kind) && t.next(extra)))
      throw InputError(fname, element,
                       "expected '<id> <path> [<kind>]' (a PartNet level file such as "
                       "Chair-level-1.txt) or a CSV with the header 'path,label'");
    const std::string p(path);
    check_name(p, fname, element, "hierarchy path");
    const std::string label = p.substr(p.rfind('/') + 1);
    if (label.empty()) throw InputError(fname, element, "the path ends with '/'");
    table.rows.emplace(p, std::make_pair(label, level.line_no()));
  }
  if (table.rows.empty()) throw InputError(fname, "", "no paths (empty mapping file)");
  return table;
}

std::vector<PartNetLeaf> parse_partnet_hierarchy(std::string_view json_text,
                                                 const std::string& file) {
  const json j = parse_bounded_json(json_text, file);
  const json* root = &j;
  if (j.is_array()) {
    if (j.empty()) throw InputError(file, "", "the hierarchy list is empty (expected [root node])");
    root = &j[0];
  }
  std::vector<PartNetLeaf> leaves;
  collect_leaves(*root, file, leaves);
  return leaves;
}

std::vector<fs::path> list_partnet(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir.string(), "",
                     "cannot open folder: " + (ec ? ec.message() : std::string("not a folder")));
  if (is_annotation(dir)) return {dir};
  std::vector<fs::path> out;
  fs::directory_iterator it(dir, ec), end;
  if (ec) throw InputError(dir.string(), "", "cannot open folder: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw InputError(dir.string(), "", "cannot list folder: " + ec.message());
    const fs::path p = it->path();
    if (p.filename().string().front() == '.') continue;
    std::error_code ec2;
    if (fs::is_directory(p, ec2) && is_annotation(p)) out.push_back(p);
  }
  if (out.empty())
    throw InputError(dir.string(), "",
                     "no PartNet annotations found (expected <anno_id>/result_after_merging.json "
                     "or <anno_id>/result.json with <anno_id>/objs/*.obj)");
  std::sort(out.begin(), out.end(), [](const fs::path& a, const fs::path& b) {
    return shape_name_less(a.filename().string(), b.filename().string());
  });
  return out;
}

DatasetCollection read_partnet(const fs::path& dir, const PartNetOptions& options,
                               Progress* progress) {
  if (options.level < 0) throw UsageError("--level must be >= 0");
  const std::vector<fs::path> annos = list_partnet(dir);
  std::optional<NameMapTable> mapping;
  if (!options.mapping.empty()) mapping = read_partnet_mapping(options.mapping);

  DatasetCollection out;
  Collection& c = out.collection;
  std::set<std::string> categories, names;
  const auto lower = [](std::string t) {
    for (char& ch : t) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return t;
  };
  for (const fs::path& anno : annos) {
    const PartNetMeta meta = read_meta(anno);
    if (!options.category.empty() && lower(meta.model_cat) != lower(options.category)) {
      if (progress) progress->tick();
      continue;
    }
    fs::path hierarchy = anno / "result_after_merging.json";
    std::error_code ec;
    if (!fs::is_regular_file(hierarchy, ec)) hierarchy = anno / "result.json";
    const std::string hfile = hierarchy.string();
    const std::vector<PartNetLeaf> leaves =
        parse_partnet_hierarchy(read_file_bytes(hierarchy), hfile);
    size_t depth = 0;
    for (const PartNetLeaf& l : leaves) depth = std::max(depth, l.path.size() - 1);
    if (!mapping && static_cast<size_t>(options.level) > depth)
      throw InputError(hfile, "--level " + std::to_string(options.level),
                       "no part at depth " + std::to_string(options.level) + ": the hierarchy is " +
                           std::to_string(depth) + (depth == 1 ? " level" : " levels") +
                           " deep (0 = the object)");

    Shape shape;
    shape.name = meta.anno_id;
    shape.source_path = anno.string();
    if (!names.insert(shape.name).second)
      throw InputError(anno.string(), "", "two annotations named '" + shape.name + "'");
    std::vector<double> V;
    std::vector<int> F, labels, components;
    for (size_t k = 0; k < leaves.size(); ++k) {
      const PartNetLeaf& leaf = leaves[k];
      std::string label_name;
      if (mapping) {
        if (const std::string* l = mapped_label(*mapping, leaf.path)) label_name = *l;
      } else {
        label_name = leaf.path[std::min(leaf.path.size() - 1, static_cast<size_t>(options.level))];
      }
      const int label = label_name.empty() ? -1 : c.labels.add(label_name);
      std::string component = join_path(leaf.path);
      if (leaf.id >= 0) {
        component += '#';
        component += std::to_string(leaf.id);
      }
      shape.component_names.push_back(std::move(component));
      for (const std::string& obj : leaf.objs) {
        const fs::path mesh_path = anno / "objs" / (obj + ".obj");
        MeshFile mf;
        try {
          mf = read_obj(mesh_path);
        } catch (const InputError& e) {
          if (!fs::exists(mesh_path, ec))
            throw InputError(hfile, "node " + join_path(leaf.path),
                             "objs/" + obj + ".obj (named in \"objs\") does not exist");
          throw;
        }
        const Mesh& m = mf.shape.mesh;
        const int base = static_cast<int>(V.size() / 3);
        for (int v = 0; v < m.num_vertices(); ++v)
          for (int d = 0; d < 3; ++d) V.push_back(m.V(v, d));
        for (int f = 0; f < m.num_faces(); ++f) {
          for (int d = 0; d < 3; ++d) F.push_back(base + m.F(f, d));
          labels.push_back(label);
          components.push_back(static_cast<int>(k));
        }
        if (V.size() / 3 > static_cast<size_t>(INT32_MAX) / 2)
          throw InputError(anno.string(), "", "mesh too large");
      }
    }
    const auto nv = static_cast<Eigen::Index>(V.size() / 3),
               nf = static_cast<Eigen::Index>(F.size() / 3);
    shape.mesh.V = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
        V.data(), nv, 3);
    shape.mesh.F =
        Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(F.data(), nf, 3);
    shape.labels = Eigen::Map<const Eigen::VectorXi>(labels.data(), nf);
    shape.components = Eigen::Map<const Eigen::VectorXi>(components.data(), nf);
    warn_mesh_check(anno.string(), check_mesh(shape.mesh));
    if (!meta.model_id.empty())
      out.meta[shape_meta_key(shape.name, "shapenet_model_id")] = meta.model_id;
    if (!meta.model_cat.empty()) {
      out.meta[shape_meta_key(shape.name, "partnet_category")] = meta.model_cat;
      categories.insert(meta.model_cat);
    }
    c.shapes.push_back(std::move(shape));
    if (progress) progress->tick();
  }
  if (c.shapes.empty())
    throw InputError(
        dir.string(), "",
        "no PartNet annotation of category '" + options.category + "' (meta.json \"model_cat\")");
  const fs::path folder = dir.filename().empty() ? dir.parent_path() : dir;
  c.family = categories.size() == 1 ? *categories.begin() : folder.filename().string();
  out.report = {{"format", "partnet"},
                {"level", mapping ? json(nullptr) : json(options.level)},
                {"mapping", mapping ? json(options.mapping.string()) : json(nullptr)}};
  return out;
}

}  // namespace partsynth
