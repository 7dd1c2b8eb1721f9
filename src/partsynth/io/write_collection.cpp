#include "partsynth/io/write_collection.h"

#include <unistd.h>

#include <map>
#include <set>

#include "partsynth/core/error.h"
#include "partsynth/io/atomic_write.h"
#include "partsynth/io/seg_file.h"
#include "partsynth/io/shape_parts.h"
#include "partsynth/io/text_scan.h"
#include "partsynth/io/write_obj.h"
#include "partsynth/io/write_off.h"
#include "partsynth/io/write_ply.h"

namespace partsynth {
namespace {

namespace fs = std::filesystem;

bool safe_file_stem(const std::string& name) {
  return !name.empty() && name.size() <= 200 && name.front() != '.' &&
         name.find_first_of("/\\") == std::string::npos;
}

/// A file stem per shape: its name when safe and unused, else shape_<index> (made unique).
std::vector<std::string> file_stems(const Collection& c) {
  std::vector<std::string> stems(c.shapes.size());
  std::set<std::string> used;
  for (const Shape& s : c.shapes)
    if (safe_file_stem(s.name)) used.insert(s.name);
  for (size_t i = 0; i < c.shapes.size(); ++i) {
    const std::string& name = c.shapes[i].name;
    if (safe_file_stem(name)) {
      stems[i] = name;
      continue;
    }
    std::string stem = "shape_" + std::to_string(i);
    while (used.count(stem)) stem += "_";
    used.insert(stem);
    stems[i] = stem;
  }
  return stems;
}

void write_mesh(const fs::path& path, const Shape& shape, const LabelSet& labels,
                const CollectionWriteOptions& o) {
  switch (o.format) {
    case MeshFormat::off:
      return write_off(path, shape, labels);
    case MeshFormat::obj:
      return write_obj(path, shape, labels);
    case MeshFormat::ply:
      return write_ply(path, shape, labels);
    case MeshFormat::glb: {
      GlbOptions g;
      if (o.glb_scene_extras) g.scene_extras = o.glb_scene_extras(shape);
      return write_glb(path, shape, labels, g);
    }
  }
}

}  // namespace

MeshFormat parse_mesh_format(std::string_view text) {
  if (text == "off") return MeshFormat::off;
  if (text == "obj") return MeshFormat::obj;
  if (text == "ply") return MeshFormat::ply;
  if (text == "glb") return MeshFormat::glb;
  throw UsageError("--format must be off, obj, ply or glb, not '" + std::string(text) + "'");
}

std::string mesh_extension(MeshFormat format) {
  switch (format) {
    case MeshFormat::off:
      return ".off";
    case MeshFormat::obj:
      return ".obj";
    case MeshFormat::ply:
      return ".ply";
    case MeshFormat::glb:
      return ".glb";
  }
  return "";
}

std::string csv_field(std::string_view text) {
  const bool quote =
      text.find_first_of(",\"") != std::string_view::npos ||
      (!text.empty() && (text::is_blank(text.front()) || text::is_blank(text.back())));
  if (!quote) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

void write_collection(const fs::path& dir, const Collection& c, const CollectionWriteOptions& o,
                      Progress* progress) {
  using nlohmann::json;
  std::error_code ec;
  const fs::path target = dir.filename().empty() ? dir.parent_path() : dir;
  if (fs::exists(target, ec) && !o.force)
    throw UsageError(target.string() + ": exists (use --force to replace it)");
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(parent, ec))
    throw UsageError(target.string() + ": parent folder " + parent.string() + " does not exist");
  for (const Shape& s : c.shapes) check_writable(s, c.labels);

  std::string tmp_name = ".";  // (appended, not "." + ...: GCC 12 warns falsely, -Wrestrict)
  tmp_name += target.filename().string();
  tmp_name += ".writing-";
  tmp_name += std::to_string(::getpid());
  const fs::path tmp = parent / tmp_name;
  fs::remove_all(tmp, ec);
  const std::string ext = mesh_extension(o.format);
  try {
    fs::create_directories(tmp / "shapes");
    fs::create_directories(tmp / "gt");
    if (o.format == MeshFormat::off) fs::create_directories(tmp / "components");
    json manifest = {{"family", c.family}, {"generator", o.generator}};
    manifest["labels"] = json::array();
    for (int i = 0; i < c.labels.size(); ++i) {
      const Color col = label_color(c.labels, i);
      manifest["labels"].push_back(
          {{"name", c.labels.names[static_cast<size_t>(i)]}, {"color", {col[0], col[1], col[2]}}});
    }
    manifest["label_names_csv"] = "labels.csv";
    manifest["shapes"] = json::array();
    std::string csv = "shape,label,name\n";
    const std::vector<std::string> stems = file_stems(c);
    for (size_t i = 0; i < c.shapes.size(); ++i) {
      const Shape& s = c.shapes[i];
      const std::string& stem = stems[i];
      const Eigen::VectorXi labels =
          s.labels.size() ? s.labels : Eigen::VectorXi::Constant(s.num_faces(), -1);
      write_mesh(tmp / "shapes" / (stem + ext), s, c.labels, o);
      write_seg(tmp / "gt" / (stem + ".seg"), labels);
      json entry = {
          {"name", s.name}, {"mesh", "shapes/" + stem + ext}, {"labels", "gt/" + stem + ".seg"}};
      if (o.format == MeshFormat::off) {
        write_seg(tmp / "components" / (stem + ".seg"),
                  s.components.size() ? s.components : Eigen::VectorXi::Zero(s.num_faces()));
        entry["components"] = "components/" + stem + ".seg";
        if (!s.component_names.empty()) entry["component_names"] = s.component_names;
      }
      manifest["shapes"].push_back(entry);
      std::set<int> used;
      for (Eigen::Index f = 0; f < labels.size(); ++f)
        if (labels[f] >= 0) used.insert(labels[f]);
      for (int l : used)
        csv += csv_field(s.name) + "," + std::to_string(l) + "," +
               csv_field(c.labels.names[static_cast<size_t>(l)]) + "\n";
      if (progress) progress->tick();
    }
    write_file_atomically(tmp / "labels.csv", csv);
    write_file_atomically(tmp / "manifest.json", manifest.dump(1) + "\n");
    if (fs::exists(target, ec)) fs::remove_all(target);
    fs::rename(tmp, target);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(tmp, ec);
    throw InputError(target.string(), "",
                     std::string("cannot write folder: ") + e.code().message());
  } catch (...) {
    fs::remove_all(tmp, ec);
    throw;
  }
}

}  // namespace partsynth
