#include "partsynth/io/write_glb.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "partsynth/core/byte_order.h"
#include "partsynth/io/atomic_write.h"
#include "partsynth/io/shape_parts.h"

namespace partsynth {
namespace {

constexpr int k_float = 5126;
constexpr int k_uint = 5125;
constexpr int k_array_buffer = 34962;
constexpr int k_element_array_buffer = 34963;

void pad4(std::string& s, char fill) {
  while (s.size() % 4) s += fill;
}

nlohmann::json color_json(const Color& c) {
  return nlohmann::json::array({c[0], c[1], c[2], 1.0f});
}

}  // namespace

void write_glb(const std::filesystem::path& path, const Shape& shape, const LabelSet& labels,
               const GlbOptions& options) {
  using nlohmann::json;
  check_writable(shape, labels);
  const std::vector<ShapePart> parts = shape_parts(shape);
  const Mesh& m = shape.mesh;
  const int nv = m.num_vertices();

  std::string bin;
  json buffer_views = json::array(), accessors = json::array();

  // Positions (shared by every part).
  std::vector<float> pos(static_cast<size_t>(nv) * 3);
  std::vector<float> lo(3, std::numeric_limits<float>::max()),
      hi(3, std::numeric_limits<float>::lowest());
  for (int v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) {
      const float x = static_cast<float>(m.V(v, k));
      pos[static_cast<size_t>(v) * 3 + static_cast<size_t>(k)] = x;
      lo[static_cast<size_t>(k)] = std::min(lo[static_cast<size_t>(k)], x);
      hi[static_cast<size_t>(k)] = std::max(hi[static_cast<size_t>(k)], x);
    }
  for (float x : pos) put_le<float>(bin, x);
  buffer_views.push_back(
      {{"buffer", 0}, {"byteOffset", 0}, {"byteLength", bin.size()}, {"target", k_array_buffer}});
  accessors.push_back({{"bufferView", 0},
                       {"componentType", k_float},
                       {"count", nv},
                       {"type", "VEC3"},
                       {"min", lo},
                       {"max", hi}});
  const int position_accessor = 0;
  int normal_accessor = -1;

  if (options.normals) {
    Eigen::MatrixXd N = Eigen::MatrixXd::Zero(nv, 3);
    for (int f = 0; f < m.num_faces(); ++f) {
      const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
      const Eigen::Vector3d n = (b - a).cross(c - a);  // length = 2 * area: area weighting
      for (int k = 0; k < 3; ++k) N.row(m.F(f, k)) += n.transpose();
    }
    const size_t offset = bin.size();
    for (int v = 0; v < nv; ++v) {
      Eigen::Vector3d n = N.row(v).transpose();
      const double len = n.norm();
      n = (len > 0 && std::isfinite(len)) ? Eigen::Vector3d(n / len) : Eigen::Vector3d(0, 0, 1);
      for (int k = 0; k < 3; ++k) put_le<float>(bin, static_cast<float>(n[k]));
    }
    buffer_views.push_back({{"buffer", 0},
                            {"byteOffset", offset},
                            {"byteLength", bin.size() - offset},
                            {"target", k_array_buffer}});
    normal_accessor = static_cast<int>(accessors.size());
    accessors.push_back({{"bufferView", static_cast<int>(buffer_views.size()) - 1},
                         {"componentType", k_float},
                         {"count", nv},
                         {"type", "VEC3"}});
  }

  // Indices: one buffer view, one accessor per part.
  const size_t index_offset = bin.size();
  const int index_view = static_cast<int>(buffer_views.size());
  std::vector<int> index_accessor(parts.size());
  for (size_t p = 0; p < parts.size(); ++p) {
    const size_t start = bin.size() - index_offset;
    uint32_t imin = std::numeric_limits<uint32_t>::max(), imax = 0;
    for (int f : parts[p].faces)
      for (int k = 0; k < 3; ++k) {
        const auto i = static_cast<uint32_t>(m.F(f, k));
        imin = std::min(imin, i);
        imax = std::max(imax, i);
        put_le<uint32_t>(bin, i);
      }
    index_accessor[p] = static_cast<int>(accessors.size());
    accessors.push_back({{"bufferView", index_view},
                         {"byteOffset", start},
                         {"componentType", k_uint},
                         {"count", parts[p].faces.size() * 3},
                         {"type", "SCALAR"},
                         {"min", {imin}},
                         {"max", {imax}}});
  }
  buffer_views.push_back({{"buffer", 0},
                          {"byteOffset", index_offset},
                          {"byteLength", bin.size() - index_offset},
                          {"target", k_element_array_buffer}});

  // When parts interleave in the face order, record the original index of every written
  // triangle so read_gltf can restore the order exactly.
  int face_order_view = -1;
  bool reordered = false;
  const std::vector<int> order = written_face_order(parts, reordered);
  if (reordered) {
    const size_t offset = bin.size();
    for (int f : order) put_le<uint32_t>(bin, static_cast<uint32_t>(f));
    face_order_view = static_cast<int>(buffer_views.size());
    buffer_views.push_back({{"buffer", 0},
                            {"byteOffset", offset},
                            {"byteLength", bin.size() - offset},
                            {"name", "partsynth_face_order"}});
  }

  // Materials: one per label, then "unlabeled" if any part needs it.
  json materials = json::array();
  for (int i = 0; i < labels.size(); ++i) {
    const Color c = label_color(labels, i);
    materials.push_back(
        {{"name", labels.names[static_cast<size_t>(i)]},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", color_json(c)}, {"metallicFactor", 0.0}, {"roughnessFactor", 0.8}}},
         {"doubleSided", true}});
  }
  int unlabeled_material = -1;
  for (const ShapePart& p : parts)
    if (p.label < 0 && unlabeled_material < 0) {
      unlabeled_material = static_cast<int>(materials.size());
      materials.push_back({{"name", "unlabeled"},
                           {"pbrMetallicRoughness",
                            {{"baseColorFactor", color_json(palette_color(-1))},
                             {"metallicFactor", 0.0},
                             {"roughnessFactor", 0.8}}},
                           {"doubleSided", true}});
    }

  // Meshes and nodes: node 0 is the shape, nodes 1..P the parts.
  json meshes = json::array(), nodes = json::array(), children = json::array();
  nodes.push_back({{"name", shape.name.empty() ? std::string("shape") : shape.name}});
  for (size_t p = 0; p < parts.size(); ++p) {
    const ShapePart& part = parts[p];
    const std::string name = part_name(static_cast<int>(p), label_display_name(labels, part.label));
    json attributes = {{"POSITION", position_accessor}};
    if (normal_accessor >= 0) attributes["NORMAL"] = normal_accessor;
    json prim = {{"attributes", attributes},
                 {"indices", index_accessor[p]},
                 {"mode", 4},
                 {"material", part.label >= 0 ? part.label : unlabeled_material}};
    meshes.push_back({{"name", name}, {"primitives", json::array({prim})}});
    json extras = {
        {"partsynth_part", p},
        {"partsynth_label",
         part.label >= 0 ? json(labels.names[static_cast<size_t>(part.label)]) : json(nullptr)},
        {"partsynth_label_index", part.label},
        {"partsynth_component", part.component}};
    if (part.component < static_cast<int>(shape.component_names.size()) &&
        !shape.component_names[static_cast<size_t>(part.component)].empty())
      extras["partsynth_component_name"] =
          shape.component_names[static_cast<size_t>(part.component)];
    nodes.push_back({{"name", name}, {"mesh", static_cast<int>(p)}, {"extras", extras}});
    children.push_back(static_cast<int>(p) + 1);
  }
  nodes[0]["children"] = children;

  json label_list = json::array();
  for (int i = 0; i < labels.size(); ++i) {
    const Color c = label_color(labels, i);
    label_list.push_back(
        {{"name", labels.names[static_cast<size_t>(i)]}, {"color", {c[0], c[1], c[2]}}});
  }
  json scene = {{"name", shape.name}, {"nodes", {0}}};
  if (!options.scene_extras.is_null()) scene["extras"] = options.scene_extras;

  pad4(bin, '\0');
  json partsynth = {{"format", 1},
                    {"shape", shape.name},
                    {"labels", label_list},
                    {"components", shape.component_names}};
  if (face_order_view >= 0) partsynth["face_order_buffer_view"] = face_order_view;
  json gltf = {
      {"asset", {{"version", "2.0"}, {"generator", "partsynth"}}},
      {"extras", {{"partsynth", partsynth}}},
      {"scene", 0},
      {"scenes", json::array({scene})},
      {"nodes", nodes},
      {"meshes", meshes},
      {"materials", materials},
      {"accessors", accessors},
      {"bufferViews", buffer_views},
      {"buffers", json::array({{{"byteLength", bin.size()}}})},
  };
  std::string js = gltf.dump(-1, ' ', false, json::error_handler_t::replace);
  pad4(js, ' ');

  std::string out;
  const auto total = static_cast<uint32_t>(12 + 8 + js.size() + 8 + bin.size());
  out.reserve(total);
  put_le<uint32_t>(out, 0x46546C67u);  // "glTF"
  put_le<uint32_t>(out, 2u);
  put_le<uint32_t>(out, total);
  put_le<uint32_t>(out, static_cast<uint32_t>(js.size()));
  put_le<uint32_t>(out, 0x4E4F534Au);  // "JSON"
  out += js;
  put_le<uint32_t>(out, static_cast<uint32_t>(bin.size()));
  put_le<uint32_t>(out, 0x004E4942u);  // "BIN\0"
  out += bin;
  write_file_atomically(path, out);
}

}  // namespace partsynth
