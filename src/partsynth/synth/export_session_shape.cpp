#include "partsynth/synth/export_session_shape.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "partsynth/core/bounded_json.h"
#include "partsynth/core/error.h"
#include "partsynth/io/atomic_write.h"
#include "partsynth/io/write_glb.h"
#include "partsynth/io/write_obj.h"
#include "partsynth/io/write_ply.h"

namespace partsynth {
namespace {

std::string shape_name(const CollectionContext& ctx, int s) {
  return s >= 0 && s < ctx.num_shapes() ? ctx.shapes[static_cast<size_t>(s)].name
                                        : std::string("unknown");
}

std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw InputError(p.string(), "", "cannot read the file just written");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

uint32_t get_u32(const std::string& s, size_t at) {
  uint32_t v;
  std::memcpy(&v, s.data() + at, 4);
  return v;
}

void put_u32(std::string& s, uint32_t v) { s.append(reinterpret_cast<const char*>(&v), 4); }

/// A temporary sibling of `path` for the unpatched writer output; removed by the destructor.
struct TempFile {
  std::filesystem::path path;
  explicit TempFile(const std::filesystem::path& target) {
    std::string name = ".";
    name += target.filename().string();
    name += ".unpatched-";
    name += std::to_string(::getpid());
    name += target.extension().string();
    path = target.parent_path() / name;
  }
  ~TempFile() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
};

struct Run {
  int component;
  int part;
  int first;
  int count;
  std::string shape;
};

std::vector<Run> all_runs(const SessionShape& s, const CollectionContext& ctx) {
  std::vector<Run> out;
  for (int p = -1; p < s.num_parts(); ++p) {
    const nlohmann::json runs = provenance_runs(s, ctx, p);
    for (const auto& r : runs)
      out.push_back({p < 0 ? s.num_parts() : p, r[1].get<int>(), r[2].get<int>(), r[3].get<int>(),
                     r[0].get<std::string>()});
  }
  return out;
}

}  // namespace

Shape session_shape_to_shape(const SessionShape& s, const CollectionContext& ctx) {
  const SessionGeometry& g = *s.geometry;
  Shape out;
  out.name = s.name;
  out.mesh = g.mesh;
  out.labels = g.labels;
  out.components.resize(g.mesh.num_faces());
  bool loose = false;
  for (int f = 0; f < g.mesh.num_faces(); ++f) {
    const int p = g.part_of_face[f];
    out.components[f] = p >= 0 ? p : s.num_parts();
    loose |= p < 0;
  }
  for (int p = 0; p < s.num_parts(); ++p) {
    const PartOrigin& o = s.part_origin[static_cast<size_t>(p)];
    std::string n = shape_name(ctx, o.shape) + ":part" + std::to_string(o.part);
    if (o.copy) n += ":copy";
    if (o.exchanged) n += ":exchanged";
    out.component_names.push_back(n);
  }
  if (loose) out.component_names.push_back("unassigned");
  return out;
}

nlohmann::json provenance_runs(const SessionShape& s, const CollectionContext& ctx, int part) {
  const SessionGeometry& g = *s.geometry;
  std::vector<int> faces;
  if (part >= 0) {
    faces = s.graph.parts.at(static_cast<size_t>(part)).faces;
  } else {
    for (int f = 0; f < g.mesh.num_faces(); ++f)
      if (g.part_of_face[f] < 0) faces.push_back(f);
  }
  nlohmann::json runs = nlohmann::json::array();
  int cur_shape = -2, cur_part = -2, first = 0, count = 0;
  auto flush = [&] {
    if (count > 0) runs.push_back({shape_name(ctx, cur_shape), cur_part, first, count});
  };
  for (int f : faces) {
    const FaceSource& src = g.provenance[static_cast<size_t>(f)];
    if (src.shape == cur_shape && src.part == cur_part && src.face == first + count) {
      ++count;
      continue;
    }
    flush();
    cur_shape = src.shape, cur_part = src.part, first = src.face, count = 1;
  }
  flush();
  return runs;
}

void export_session_shape(const std::filesystem::path& path, const SessionShape& s,
                          const CollectionContext& ctx) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext != ".obj" && ext != ".ply" && ext != ".glb")
    throw UsageError("cannot export to '" + path.string() +
                     "': use a .obj, .ply or .glb file name");
  const Shape shape = session_shape_to_shape(s, ctx);
  TempFile tmp(path);
  if (ext == ".glb") {
    std::set<std::string> sources;
    for (const FaceSource& f : s.geometry->provenance) sources.insert(shape_name(ctx, f.shape));
    GlbOptions o;
    o.scene_extras = {{"partsynth_provenance",
                       {{"sources", std::vector<std::string>(sources.begin(), sources.end())},
                        {"runs",
                         "node extras partsynth_provenance: [source shape, source part, "
                         "first source face, count] in the order of the node's triangles"}}}};
    write_glb(tmp.path, shape, ctx.labels, o);
    const std::string glb = read_bytes(tmp.path);
    if (glb.size() < 20 || get_u32(glb, 0) != 0x46546C67u || get_u32(glb, 16) != 0x4E4F534Au)
      throw InputError(tmp.path.string(), "", "unexpected GLB layout from the writer");
    const uint32_t json_len = get_u32(glb, 12);
    nlohmann::json doc =
        parse_bounded_json(std::string_view(glb).substr(20, json_len), tmp.path.string());
    for (auto& node : doc["nodes"]) {
      if (!node.contains("extras") || !node["extras"].contains("partsynth_component")) continue;
      const int c = node["extras"]["partsynth_component"].get<int>();
      node["extras"]["partsynth_provenance"] = provenance_runs(s, ctx, c < s.num_parts() ? c : -1);
    }
    std::string js = doc.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    while (js.size() % 4) js += ' ';
    const std::string bin = glb.substr(20 + json_len);  // BIN chunk header and data, unchanged
    std::string out;
    put_u32(out, 0x46546C67u);
    put_u32(out, 2u);
    put_u32(out, static_cast<uint32_t>(12 + 8 + js.size() + bin.size()));
    put_u32(out, static_cast<uint32_t>(js.size()));
    put_u32(out, 0x4E4F534Au);
    out += js;
    out += bin;
    write_file_atomically(path, out);
    return;
  }
  std::string lines;
  for (const Run& r : all_runs(s, ctx)) {
    lines += ext == ".obj" ? "# " : "comment ";
    lines += "partsynth-provenance ";
    for (int v : {r.component, r.part, r.first, r.count}) {
      lines += std::to_string(v);
      lines += ' ';
    }
    lines += r.shape;
    lines += '\n';
  }
  if (ext == ".obj") {
    write_obj(tmp.path, shape, ctx.labels, std::filesystem::path(path).replace_extension(".mtl"));
    write_file_atomically(path, lines + read_bytes(tmp.path));
    return;
  }
  write_ply(tmp.path, shape, ctx.labels);
  std::string ply = read_bytes(tmp.path);
  const size_t end = ply.find("end_header\n");
  if (end == std::string::npos)
    throw InputError(tmp.path.string(), "", "unexpected PLY header from the writer");
  ply.insert(end, lines);
  write_file_atomically(path, ply);
}

}  // namespace partsynth
