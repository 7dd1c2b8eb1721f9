#include "partsynth/io/collection_reader.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "partsynth/core/bounded_json.h"
#include "partsynth/core/error.h"
#include "partsynth/core/mesh_check.h"
#include "partsynth/core/name_check.h"
#include "partsynth/io/file_bytes.h"
#include "partsynth/io/label_csv.h"
#include "partsynth/io/mesh_file.h"
#include "partsynth/io/seg_file.h"

namespace partsynth {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool entry_less(const CollectionEntry& a, const CollectionEntry& b) {
  return shape_name_less(a.name, b.name);
}

void check_unique_names(const std::string& file, const std::vector<CollectionEntry>& entries,
                        bool manifest) {
  std::map<std::string, size_t> seen;
  for (size_t i = 0; i < entries.size(); ++i) {
    auto [it, inserted] = seen.emplace(entries[i].name, i);
    if (!inserted) {
      if (manifest)
        throw InputError(file, "shapes[" + std::to_string(i) + "]",
                         "duplicate shape name '" + entries[i].name + "' (also shapes[" +
                             std::to_string(it->second) + "])");
      throw InputError(file, "",
                       "two mesh files for shape '" + entries[i].name +
                           "': " + entries[it->second].mesh.filename().string() + " and " +
                           entries[i].mesh.filename().string() + " (shape names must be unique)");
    }
  }
}

CollectionSource scan_folder(const fs::path& dir) {
  CollectionSource src;
  src.family =
      dir.filename().empty() ? dir.parent_path().filename().string() : dir.filename().string();
  fs::path mesh_dir = dir, label_dir = dir;
  std::error_code ec;
  if (fs::is_directory(dir / "shapes", ec)) {
    mesh_dir = dir / "shapes";
    label_dir = dir / "gt";
  }
  fs::directory_iterator it(mesh_dir, ec), end;
  if (ec) throw InputError(mesh_dir.string(), "", "cannot open folder: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw InputError(mesh_dir.string(), "", "cannot list folder: " + ec.message());
    const fs::path p = it->path();
    if (p.filename().string().front() == '.' || !is_mesh_file(p)) continue;
    std::error_code ec2;
    if (!fs::is_regular_file(p, ec2)) continue;
    CollectionEntry e;
    e.mesh = p;
    e.name = p.stem().string();
    check_name(e.name, p.string(), "", "shape name (the file name)");
    for (const fs::path& cand : {label_dir / (e.name + ".seg"), mesh_dir / (e.name + ".seg")})
      if (fs::is_regular_file(cand, ec2)) {
        e.labels = cand;
        break;
      }
    src.entries.push_back(std::move(e));
  }
  if (src.entries.empty())
    throw InputError(mesh_dir.string(), "",
                     "no mesh files (.off, .obj, .ply, .stl, .glb, .gltf) found (for ShapeNetCore "
                     "or PartNet folders use --format shapenet or --format partnet)");
  std::sort(src.entries.begin(), src.entries.end(), entry_less);
  check_unique_names(mesh_dir.string(), src.entries, false);
  return src;
}

Color parse_color(const std::string& file, const std::string& el, const json& c) {
  if (!c.is_array() || c.size() != 3)
    throw InputError(file, el, "color must be an array [r, g, b] of numbers in [0, 1]");
  Color out{};
  for (size_t k = 0; k < 3; ++k) {
    if (!c[k].is_number() || c[k].get<double>() < 0 || c[k].get<double>() > 1)
      throw InputError(file, el, "color must be an array [r, g, b] of numbers in [0, 1]");
    out[k] = c[k].get<float>();
  }
  return out;
}

/// Per-face component ids from a .seg-style file (one integer >= 0 per face).
void read_component_file(Shape& shape, const fs::path& path) {
  const Eigen::VectorXi c = read_seg(path, shape.num_faces());
  for (Eigen::Index f = 0; f < c.size(); ++f)
    if (c[f] < 0)
      throw InputError(path.string(), "line " + std::to_string(f + 1),
                       "component " + std::to_string(c[f]) + " is negative");
  for (Eigen::Index f = 0; f < c.size(); ++f)
    if (c[f] >= c.size())
      throw InputError(path.string(), "line " + std::to_string(f + 1),
                       "component " + std::to_string(c[f]) + " is not below the face count " +
                           std::to_string(c.size()));
  shape.components = c;
}

CollectionSource read_manifest(const fs::path& manifest) {
  return parse_manifest(read_file_bytes(manifest), manifest);
}

}  // namespace

// Numeric names first (by value, compared as digit strings so any length works), then by name.
bool shape_name_less(const std::string& a, const std::string& b) {
  const bool na = all_digits(a), nb = all_digits(b);
  if (na != nb) return na;
  if (na) {
    auto strip = [](const std::string& s) {
      size_t i = s.find_first_not_of('0');
      return i == std::string::npos ? std::string("0") : s.substr(i);
    };
    const std::string sa = strip(a), sb = strip(b);
    if (sa.size() != sb.size()) return sa.size() < sb.size();
    if (sa != sb) return sa < sb;
  }
  return a < b;
}

CollectionSource open_collection_source(const fs::path& p) {
  std::error_code ec;
  if (fs::is_directory(p, ec)) {
    if (fs::is_regular_file(p / "manifest.json", ec)) return read_manifest(p / "manifest.json");
    return scan_folder(p);
  }
  if (!fs::exists(p, ec))
    throw InputError(p.string(), "", std::string("cannot open file: ") + std::strerror(ENOENT));
  return read_manifest(p);
}

CollectionSource parse_manifest(std::string_view text, const std::filesystem::path& manifest) {
  const std::string file = manifest.string();
  const json j = parse_bounded_json(text, file);
  if (!j.is_object()) throw InputError(file, "", "the manifest must be a JSON object");
  const fs::path base = manifest.parent_path();
  auto resolve = [&](const std::string& p) {
    return fs::path(p).is_absolute() ? fs::path(p) : base / p;
  };
  CollectionSource src;
  src.family = base.filename().string();
  if (j.contains("family")) {
    if (!j["family"].is_string()) throw InputError(file, "family", "must be a string");
    src.family = j["family"];
    check_name(src.family, file, "family", "family name");
  }
  if (j.contains("label_names_csv")) {
    if (!j["label_names_csv"].is_string())
      throw InputError(file, "label_names_csv", "must be a string");
    src.csv = resolve(j["label_names_csv"]);
  }
  if (j.contains("labels")) {
    const json& labels = j["labels"];
    if (!labels.is_array())
      throw InputError(file, "labels", "must be an array of {\"name\": ..., \"color\": [r, g, b]}");
    src.has_manifest_labels = true;
    for (size_t i = 0; i < labels.size(); ++i) {
      const std::string el = "labels[" + std::to_string(i) + "]";
      const json& l = labels[i];
      std::string name;
      std::optional<Color> color;
      if (l.is_string()) {
        name = l;
      } else if (l.is_object() && l.contains("name") && l["name"].is_string()) {
        name = l["name"];
        if (l.contains("color")) color = parse_color(file, el, l["color"]);
      } else {
        throw InputError(file, el,
                         "must be {\"name\": \"...\", \"color\": [r, g, b]} or a name string");
      }
      if (name.empty()) throw InputError(file, el, "empty label name");
      check_name(name, file, el, "label name");
      if (src.manifest_labels.find(name))
        throw InputError(file, el, "duplicate label name '" + name + "'");
      src.manifest_labels.add(name);
      if (color) src.manifest_labels.colors.back() = *color;
    }
  }
  if (!j.contains("shapes") || !j["shapes"].is_array() || j["shapes"].empty())
    throw InputError(file, "shapes", "the manifest needs a non-empty array \"shapes\"");
  const json& shapes = j["shapes"];
  for (size_t i = 0; i < shapes.size(); ++i) {
    const std::string el = "shapes[" + std::to_string(i) + "]";
    const json& s = shapes[i];
    if (!s.is_object())
      throw InputError(file, el, "must be an object {\"name\", \"mesh\", \"labels\"}");
    if (!s.contains("mesh") || !s["mesh"].is_string() || s["mesh"].get<std::string>().empty())
      throw InputError(file, el, "missing \"mesh\" (path of the mesh file)");
    CollectionEntry e;
    e.mesh = resolve(s["mesh"]);
    e.name = e.mesh.stem().string();
    if (s.contains("name")) {
      if (!s["name"].is_string() || s["name"].get<std::string>().empty())
        throw InputError(file, el, "\"name\" must be a non-empty string");
      e.name = s["name"];
    }
    check_name(e.name, file, el, "shape name");
    if (s.contains("labels")) {
      if (!s["labels"].is_string())
        throw InputError(file, el, "\"labels\" must be the path of a .seg file");
      e.labels = resolve(s["labels"]);
    }
    if (s.contains("components")) {
      if (!s["components"].is_string())
        throw InputError(file, el, "\"components\" must be the path of a per-face component file");
      e.components = resolve(s["components"]);
    }
    if (s.contains("component_names")) {
      const json& names = s["component_names"];
      if (!names.is_array())
        throw InputError(file, el, "\"component_names\" must be an array of strings");
      for (size_t k = 0; k < names.size(); ++k) {
        if (!names[k].is_string())
          throw InputError(file, el, "component_names[" + std::to_string(k) + "] must be a string");
        e.component_names.push_back(names[k]);
        check_name(e.component_names.back(), file, el, "component name");
      }
    }
    src.entries.push_back(std::move(e));
  }
  check_unique_names(file, src.entries, true);
  return src;
}

std::vector<CollectionEntry> list_collection(const std::filesystem::path& dir_or_manifest) {
  return open_collection_source(dir_or_manifest).entries;
}

Collection read_collection(const std::filesystem::path& dir_or_manifest,
                           const ImportOptions& options, Progress* progress) {
  return read_collection_source(open_collection_source(dir_or_manifest), options, progress);
}

namespace {

/// The shape of entry `e` with its raw labels mapped to names, the new names added to `labels`
/// (see the header's file comment).
Shape read_entry(const CollectionEntry& e, const CollectionSource& src,
                 const ImportOptions& options, const std::optional<LabelNameTable>& csv,
                 LabelSet& labels) {
  MeshFile mf = read_mesh_file(e.mesh);
  take_labels_from(mf, options.labels_from, e.mesh);
  Shape& shape = mf.shape;
  shape.name = e.name;
  const int nf = shape.num_faces();
  if (!e.components.empty()) read_component_file(shape, e.components);
  if (!e.component_names.empty()) shape.component_names = e.component_names;
  Eigen::VectorXi raw = shape.labels;
  const bool from_seg = !e.labels.empty() && options.labels_from == LabelSource::file;
  if (from_seg) raw = read_seg(e.labels, nf);
  const std::string label_file = from_seg ? e.labels.string() : e.mesh.string();

  std::map<int, int> count;
  for (int f = 0; f < nf; ++f)
    if (raw[f] >= 0) ++count[raw[f]];
  std::map<int, int> mapped;
  for (const auto& [r, n] : count) {
    std::string name;
    if (csv) {
      const std::string* found = csv->find(shape.name, r);
      if (!found)
        throw InputError(csv->file, "shape '" + shape.name + "' label " + std::to_string(r),
                         "no row for this label, which " + std::to_string(n) + " faces of " +
                             label_file + " use (every raw label of every shape needs a row)");
      name = *found;
    } else if (!from_seg && r < static_cast<int>(mf.raw_label_names.size()) &&
               !mf.raw_label_names[static_cast<size_t>(r)].empty()) {
      name = mf.raw_label_names[static_cast<size_t>(r)];
    } else if (src.has_manifest_labels) {
      if (r >= src.manifest_labels.size())
        throw InputError(label_file, "",
                         "raw label " + std::to_string(r) + " (" + std::to_string(n) +
                             " faces) but the manifest lists only " +
                             std::to_string(src.manifest_labels.size()) +
                             " labels (raw label k means labels[k], 0-based)");
      name = src.manifest_labels.names[static_cast<size_t>(r)];
    } else {
      name = std::to_string(r);
    }
    mapped[r] = labels.add(name);
  }
  shape.labels.resize(nf);
  for (int f = 0; f < nf; ++f) shape.labels[f] = raw[f] >= 0 ? mapped[raw[f]] : -1;

  warn_mesh_check(e.mesh.string(), check_mesh(shape.mesh));
  return std::move(shape);
}

}  // namespace

struct CollectionReader::State {
  CollectionSource source;
  ImportOptions options;
  std::optional<LabelNameTable> csv;
  LabelSet labels;
  size_t next = 0;
  Shape current;
};

CollectionReader::CollectionReader(CollectionSource source, ImportOptions options)
    : state_(std::make_unique<State>()) {
  State& st = *state_;
  st.source = std::move(source);
  st.options = std::move(options);
  const fs::path csv_path =
      st.options.label_names_csv.empty() ? st.source.csv : st.options.label_names_csv;
  if (!csv_path.empty()) st.csv = read_label_csv(csv_path);
  st.labels = st.source.manifest_labels;
}

CollectionReader::~CollectionReader() = default;

const Shape* CollectionReader::next() {
  State& st = *state_;
  if (st.next >= st.source.entries.size()) return nullptr;
  st.current = read_entry(st.source.entries[st.next], st.source, st.options, st.csv, st.labels);
  ++st.next;
  return &st.current;
}

const LabelSet& CollectionReader::labels() const { return state_->labels; }

const std::string& CollectionReader::family() const { return state_->source.family; }

size_t CollectionReader::size() const { return state_->source.entries.size(); }

Collection read_collection_source(const CollectionSource& src, const ImportOptions& options,
                                  Progress* progress) {
  std::optional<LabelNameTable> csv;
  const fs::path csv_path = options.label_names_csv.empty() ? src.csv : options.label_names_csv;
  if (!csv_path.empty()) csv = read_label_csv(csv_path);

  Collection c;
  c.family = src.family;
  c.labels = src.manifest_labels;
  for (const CollectionEntry& e : src.entries) {
    c.shapes.push_back(read_entry(e, src, options, csv, c.labels));
    if (progress) progress->tick();
  }
  return c;
}

}  // namespace partsynth
