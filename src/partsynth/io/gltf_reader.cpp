#include "partsynth/io/gltf_reader.h"

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "partsynth/core/bounded_json.h"
#include "partsynth/core/byte_order.h"
#include "partsynth/core/error.h"
#include "partsynth/core/log.h"
#include "partsynth/io/file_bytes.h"
#include "partsynth/io/shape_parts.h"
#include "partsynth/io/text_scan.h"

namespace partsynth {
namespace {

using nlohmann::json;

bool no_image_loader(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                     const unsigned char*, int, void*) {
  return true;  // images are not needed; do not decode them
}

/// tinygltf file-system callbacks that open nothing: external buffer and image URIs are refused
/// before tinygltf runs (refuse_external_uris), these make sure no other path reaches the disk.
bool no_file_exists(const std::string&, void*) { return false; }
std::string no_path_expansion(const std::string& path, void*) { return path; }
bool no_file_read(std::vector<unsigned char>*, std::string* err, const std::string&, void*) {
  if (err) *err = "external files are not read";
  return false;
}
bool no_file_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "files are not written";
  return false;
}

json parse_extras(const std::string& s) {
  json j;
  JsonProblem problem;
  if (s.empty() || !try_parse_bounded_json(s, j, problem)) return json();
  return j;
}

uint32_t get_u32_le(std::string_view d, size_t at) {
  return load_le<uint32_t>(reinterpret_cast<const unsigned char*>(d.data()) + at);
}

/// The glTF JSON of a .gltf text or of a GLB's first chunk (empty when the GLB is too short to
/// have one; tinygltf reports that).
std::string_view gltf_json_text(std::string_view data, bool binary) {
  if (!binary) return data;
  if (data.size() < 20) return {};
  const uint32_t len = get_u32_le(data, 12);
  return data.substr(20, std::min<size_t>(len, data.size() - 20));
}

/// Parse the document with the depth limit (tinygltf has none) and refuse every buffer or image
/// whose "uri" is not a data: URI. Messages name only the element, never a path or size.
void refuse_external_uris(const std::string& fname, std::string_view json_text) {
  json doc;
  JsonProblem problem;
  if (!try_parse_bounded_json(json_text, doc, problem))
    throw InputError(fname, "",
                     "invalid glTF: " +
                         (problem.line > 0 ? "JSON line " + std::to_string(problem.line) + ": "
                                           : std::string()) +
                         problem.message);
  if (!doc.is_object()) return;  // tinygltf reports the missing structure
  for (const char* kind : {"buffers", "images"}) {
    if (!doc.contains(kind) || !doc[kind].is_array()) continue;
    const json& list = doc[kind];
    for (size_t i = 0; i < list.size(); ++i) {
      if (!list[i].is_object() || !list[i].contains("uri")) continue;
      const json& uri = list[i]["uri"];
      if (uri.is_string() && uri.get_ref<const std::string&>().rfind("data:", 0) == 0) continue;
      throw InputError(fname,
                       std::string(kind[0] == 'b' ? "buffer " : "image ") + std::to_string(i),
                       "external URI refused (only data: URIs and the GLB's own binary chunk "
                       "are read)");
    }
  }
}

/// Fails when the node hierarchy has a cycle (iterative depth-first search over children).
void check_acyclic(const std::string& fname, const std::vector<tinygltf::Node>& nodes) {
  const int nn = static_cast<int>(nodes.size());
  std::vector<char> state(nodes.size(), 0);  // 0 new, 1 on the current path, 2 done
  std::vector<std::pair<int, size_t>> path;  // node, next child to visit
  for (int start = 0; start < nn; ++start) {
    if (state[static_cast<size_t>(start)]) continue;
    path.push_back({start, 0});
    state[static_cast<size_t>(start)] = 1;
    while (!path.empty()) {
      auto& [node, next] = path.back();
      const std::vector<int>& children = nodes[static_cast<size_t>(node)].children;
      if (next == children.size()) {
        state[static_cast<size_t>(node)] = 2;
        path.pop_back();
        continue;
      }
      const int c = children[next++];
      if (c < 0 || c >= nn) continue;  // reported when the traversal reaches it
      if (state[static_cast<size_t>(c)] == 1)
        throw InputError(fname, "node " + std::to_string(c), "the node hierarchy has a cycle");
      if (state[static_cast<size_t>(c)] == 0) {
        state[static_cast<size_t>(c)] = 1;
        path.push_back({c, 0});
      }
    }
  }
}

Eigen::Matrix4d local_matrix(const tinygltf::Node& n) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (n.matrix.size() == 16) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = n.matrix[static_cast<size_t>(c * 4 + r)];
    return m;
  }
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  if (n.translation.size() == 3)
    t.translate(Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4)
    t.rotate(Eigen::Quaterniond(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2])
                 .normalized());
  if (n.scale.size() == 3) t.scale(Eigen::Vector3d(n.scale[0], n.scale[1], n.scale[2]));
  return t.matrix();
}

class GltfBuilder {
 public:
  GltfBuilder(std::string fname, const tinygltf::Model& model, size_t file_bytes)
      : fname_(std::move(fname)),
        model_(model),
        budget_(std::min(k_gltf_max_instanced_elements,
                         std::max<size_t>(k_gltf_min_instanced_elements,
                                          k_gltf_instanced_elements_per_byte * file_bytes))) {}

  /// Count `n` more instanced vertices, indices, primitives or node visits against the budget.
  void spend(size_t n, const std::string& el) {
    if (n > budget_ - spent_)
      fail(el, "the node hierarchy instances more than " + std::to_string(budget_) +
                   " vertices, indices, primitives and nodes in total (the limit for a file of "
                   "this size)");
    spent_ += n;
  }

  [[noreturn]] void fail(const std::string& element, const std::string& problem) const {
    throw InputError(fname_, element, problem);
  }

  /// Pointer to element i of an accessor plus stride, after bounds checks.
  const unsigned char* accessor_data(int index, int want_type, size_t elem_size,
                                     size_t& stride) const {
    const std::string el = "accessor " + std::to_string(index);
    if (index < 0 || index >= static_cast<int>(model_.accessors.size())) fail(el, "does not exist");
    const tinygltf::Accessor& a = model_.accessors[static_cast<size_t>(index)];
    if (a.sparse.isSparse) fail(el, "sparse accessors are not supported");
    if (a.type != want_type) fail(el, "unexpected accessor type " + std::to_string(a.type));
    if (a.bufferView < 0 || a.bufferView >= static_cast<int>(model_.bufferViews.size()))
      fail(el, "has no valid bufferView");
    const tinygltf::BufferView& bv = model_.bufferViews[static_cast<size_t>(a.bufferView)];
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(model_.buffers.size()))
      fail(el, "has no valid buffer");
    const tinygltf::Buffer& buf = model_.buffers[static_cast<size_t>(bv.buffer)];
    stride = bv.byteStride ? bv.byteStride : elem_size;
    // Overflow-safe form of: view inside buffer, accessor's last element inside view.
    const size_t size = buf.data.size();
    if (bv.byteOffset > size || bv.byteLength > size - bv.byteOffset ||
        a.byteOffset > bv.byteLength)
      fail(el, "data extends past the end of its buffer");
    const size_t room = bv.byteLength - a.byteOffset;
    if (a.count > 0 && (elem_size > room || (a.count - 1) > (room - elem_size) / stride))
      fail(el, "data extends past the end of its buffer");
    return buf.data.data() + bv.byteOffset + a.byteOffset;
  }

  void add_primitive(const tinygltf::Primitive& prim, const std::string& el,
                     const Eigen::Matrix4d& world, int label, int component) {
    spend(1, el);
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      ++skipped_primitives_;
      return;
    }
    auto pit = prim.attributes.find("POSITION");
    if (pit == prim.attributes.end()) fail(el, "has no POSITION attribute");
    const int pa = pit->second;
    if (pa < 0 || pa >= static_cast<int>(model_.accessors.size()))
      fail(el, "POSITION accessor does not exist");
    const tinygltf::Accessor& pacc = model_.accessors[static_cast<size_t>(pa)];
    if (pacc.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
      fail("accessor " + std::to_string(pa),
           "POSITION must be FLOAT (quantized positions are not supported)");
    const size_t nvp = pacc.count;

    // Vertices: shared per (accessor, world transform).
    std::array<double, 17> key{};
    key[0] = pa;
    std::memcpy(key.data() + 1, world.data(), sizeof(double) * 16);
    int base;
    auto found = vertex_base_.find(key);
    if (found != vertex_base_.end()) {
      base = found->second;
    } else {
      size_t stride;
      const unsigned char* p = accessor_data(pa, TINYGLTF_TYPE_VEC3, 12, stride);
      spend(nvp, el);
      if (V_.size() / 3 + nvp > static_cast<size_t>(INT_MAX)) fail(el, "too many vertices");
      base = static_cast<int>(V_.size() / 3);
      const bool identity = world.isIdentity(0.0);
      for (size_t i = 0; i < nvp; ++i) {
        float xyz[3];
        std::memcpy(xyz, p + i * stride, 12);
        Eigen::Vector4d v(xyz[0], xyz[1], xyz[2], 1.0);
        if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
          fail("accessor " + std::to_string(pa),
               "vertex " + std::to_string(i) + " has a non-finite coordinate");
        if (!identity) v = world * v;
        V_.insert(V_.end(), {v[0], v[1], v[2]});
      }
      vertex_base_.emplace(key, base);
    }

    // Indices.
    std::vector<uint32_t> idx;
    if (prim.indices >= 0) {
      const std::string iel = "accessor " + std::to_string(prim.indices);
      if (prim.indices >= static_cast<int>(model_.accessors.size())) fail(iel, "does not exist");
      const tinygltf::Accessor& ia = model_.accessors[static_cast<size_t>(prim.indices)];
      size_t sz = 0;
      switch (ia.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
          sz = 1;
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
          sz = 2;
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
          sz = 4;
          break;
        default:
          fail(iel, "indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
      }
      size_t stride;
      const unsigned char* p = accessor_data(prim.indices, TINYGLTF_TYPE_SCALAR, sz, stride);
      spend(ia.count, el);
      idx.resize(ia.count);
      for (size_t i = 0; i < ia.count; ++i) {
        const unsigned char* q = p + i * stride;
        uint32_t v = 0;
        if (sz == 1)
          v = q[0];
        else if (sz == 2) {
          uint16_t s;
          std::memcpy(&s, q, 2);
          v = s;
        } else
          std::memcpy(&v, q, 4);
        if (v >= nvp)
          fail(iel, "index " + std::to_string(v) + " at position " + std::to_string(i) +
                        " out of range (the POSITION accessor has " + std::to_string(nvp) +
                        " vertices)");
        idx[i] = v;
      }
    } else {
      if (nvp > UINT32_MAX) fail(el, "too many vertices");
      spend(nvp, el);
      idx.resize(nvp);
      for (size_t i = 0; i < nvp; ++i) idx[i] = static_cast<uint32_t>(i);
    }
    if (F_.size() / 3 + idx.size() > static_cast<size_t>(INT_MAX)) fail(el, "too many triangles");

    const bool flip = world.topLeftCorner<3, 3>().determinant() < 0;
    auto tri = [&](uint32_t a, uint32_t b, uint32_t c) {
      if (flip) std::swap(b, c);
      F_.insert(F_.end(), {base + static_cast<int>(a), base + static_cast<int>(b),
                           base + static_cast<int>(c)});
      labels_.push_back(label);
      components_.push_back(component);
      node_of_face_.push_back(current_node_);
    };
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (idx.size() % 3 != 0)
        fail(el, "TRIANGLES primitive has " + std::to_string(idx.size()) +
                     " indices (not a multiple of 3)");
      for (size_t i = 0; i + 2 < idx.size(); i += 3) tri(idx[i], idx[i + 1], idx[i + 2]);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (size_t i = 0; i + 2 < idx.size(); ++i)
        if (i % 2 == 0)
          tri(idx[i], idx[i + 1], idx[i + 2]);
        else
          tri(idx[i + 1], idx[i], idx[i + 2]);
    } else {
      for (size_t i = 1; i + 1 < idx.size(); ++i) tri(idx[0], idx[i], idx[i + 1]);
    }
  }

  MeshFile build() {
    const json root_extras = parse_extras(model_.extras_json_string);
    const json* ps = (root_extras.is_object() && root_extras.contains("partsynth") &&
                      root_extras["partsynth"].is_object())
                         ? &root_extras["partsynth"]
                         : nullptr;
    MeshFile out;
    std::vector<std::string> component_names;
    if (ps && ps->contains("labels") && (*ps)["labels"].is_array()) {
      for (const json& l : (*ps)["labels"]) {
        if (l.is_object() && l.contains("name") && l["name"].is_string())
          out.raw_label_names.push_back(l["name"]);
        else if (l.is_string())
          out.raw_label_names.push_back(l.get<std::string>());
        else
          out.raw_label_names.emplace_back();
      }
    }
    if (ps && ps->contains("components") && (*ps)["components"].is_array())
      for (const json& c : (*ps)["components"])
        component_names.push_back(c.is_string() ? c.get<std::string>() : "");

    // Roots.
    std::vector<int> roots;
    const int nn = static_cast<int>(model_.nodes.size());
    if (!model_.scenes.empty()) {
      int s =
          model_.defaultScene >= 0 && model_.defaultScene < static_cast<int>(model_.scenes.size())
              ? model_.defaultScene
              : 0;
      roots = model_.scenes[static_cast<size_t>(s)].nodes;
    } else {
      std::vector<char> is_child(static_cast<size_t>(nn), 0);
      for (const tinygltf::Node& n : model_.nodes)
        for (int c : n.children)
          if (c >= 0 && c < nn) is_child[static_cast<size_t>(c)] = 1;
      for (int i = 0; i < nn; ++i)
        if (!is_child[static_cast<size_t>(i)]) roots.push_back(i);
    }

    // Depth-first traversal in document order. The hierarchy is a DAG (checked): a node reached
    // along several paths is instanced once per path, within the budget.
    check_acyclic(fname_, model_.nodes);
    struct Item {
      int node;
      Eigen::Matrix4d parent;
    };
    std::vector<Item> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it)
      stack.push_back({*it, Eigen::Matrix4d::Identity()});
    bool any_partsynth_label = false, all_partsynth_components = true, all_part_names = true;
    struct NodeInfo {
      std::string name;
      int raw_label;
      int component;
    };
    std::vector<NodeInfo> mesh_nodes;
    std::map<std::string, int> label_by_name;
    for (size_t i = 0; i < out.raw_label_names.size(); ++i)
      label_by_name.emplace(out.raw_label_names[i], static_cast<int>(i));
    std::map<int, std::string> names_by_component;  // sparse: ids come from the file
    while (!stack.empty()) {
      Item item = stack.back();
      stack.pop_back();
      const std::string el = "node " + std::to_string(item.node);
      if (item.node < 0 || item.node >= nn) fail(el, "does not exist");
      spend(1, el);
      const tinygltf::Node& node = model_.nodes[static_cast<size_t>(item.node)];
      const Eigen::Matrix4d world = item.parent * local_matrix(node);
      for (auto c = node.children.rbegin(); c != node.children.rend(); ++c)
        stack.push_back({*c, world});
      if (node.mesh < 0) continue;
      if (node.mesh >= static_cast<int>(model_.meshes.size()))
        fail(el, "mesh " + std::to_string(node.mesh) + " does not exist");
      const tinygltf::Mesh& mesh = model_.meshes[static_cast<size_t>(node.mesh)];
      const json ex = parse_extras(node.extras_json_string);
      int raw_label = -1;
      bool has_label = false;
      if (ex.is_object() && ex.contains("partsynth_label_index") &&
          ex["partsynth_label_index"].is_number_integer()) {
        raw_label = ex["partsynth_label_index"].get<int>();
        if (raw_label < -1)
          fail(el, "partsynth_label_index " + std::to_string(raw_label) + " is invalid");
        has_label = true;
      } else if (ex.is_object() && ex.contains("partsynth_label") &&
                 (ex["partsynth_label"].is_string() || ex["partsynth_label"].is_null())) {
        if (ex["partsynth_label"].is_string()) {
          const std::string ln = ex["partsynth_label"];
          auto [it, inserted] =
              label_by_name.emplace(ln, static_cast<int>(out.raw_label_names.size()));
          if (inserted) out.raw_label_names.push_back(ln);
          raw_label = it->second;
        }
        has_label = true;
      }
      any_partsynth_label = any_partsynth_label || has_label;
      int component;
      if (ex.is_object() && ex.contains("partsynth_component") &&
          ex["partsynth_component"].is_number_integer() &&
          ex["partsynth_component"].get<int>() >= 0) {
        component = ex["partsynth_component"].get<int>();
        if (ex.contains("partsynth_component_name") && ex["partsynth_component_name"].is_string())
          names_by_component[component] = ex["partsynth_component_name"];
      } else {
        all_partsynth_components = false;
        component = 0;  // replaced by the node index below
      }
      std::string name = !node.name.empty()   ? node.name
                         : !mesh.name.empty() ? mesh.name
                                              : "node " + std::to_string(item.node);
      int part_index;
      std::string part_label;
      if (!parse_part_name(name, part_index, part_label)) all_part_names = false;
      current_node_ = static_cast<int>(mesh_nodes.size());
      mesh_nodes.push_back({name, raw_label, component});
      for (size_t p = 0; p < mesh.primitives.size(); ++p)
        add_primitive(mesh.primitives[p],
                      "mesh " + std::to_string(node.mesh) + " primitive " + std::to_string(p),
                      world, raw_label, component);
    }
    if (skipped_primitives_ > 0)
      warn(fname_ + ": skipped " + std::to_string(skipped_primitives_) +
           " point/line primitive(s) (only triangles are read)");
    const auto nf = static_cast<Eigen::Index>(F_.size() / 3);
    if (nf == 0) fail("", "the file has no triangles");

    Shape& s = out.shape;
    s.mesh.V = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
        V_.data(), static_cast<Eigen::Index>(V_.size() / 3), 3);
    s.mesh.F =
        Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(F_.data(), nf, 3);
    s.labels = Eigen::Map<const Eigen::VectorXi>(labels_.data(), nf);
    s.components = Eigen::Map<const Eigen::VectorXi>(components_.data(), nf);
    out.has_labels = any_partsynth_label;
    if (all_partsynth_components) {
      if (!component_names.empty()) {
        s.component_names = component_names;
      } else if (!names_by_component.empty()) {
        // Ids at or above the face count are renumbered by finish_mesh_file: name them densely
        // here, in id order, so that the names follow.
        const int max_id = s.components.maxCoeff();
        if (max_id < nf) {
          s.component_names.assign(static_cast<size_t>(max_id) + 1, "");
          for (const auto& [id, name] : names_by_component)
            if (id <= max_id) s.component_names[static_cast<size_t>(id)] = name;
        } else {
          std::vector<int> ids(s.components.data(), s.components.data() + nf);
          std::sort(ids.begin(), ids.end());
          ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
          s.component_names.clear();
          for (int id : ids) {
            const auto it = names_by_component.find(id);
            s.component_names.push_back(it == names_by_component.end() ? "" : it->second);
          }
          for (Eigen::Index i = 0; i < nf; ++i)
            s.components[i] = static_cast<int>(
                std::lower_bound(ids.begin(), ids.end(), s.components[i]) - ids.begin());
        }
      }
    } else {
      // One component per mesh node that has triangles, in traversal order, named after the node.
      std::vector<int> id(mesh_nodes.size(), -1);
      s.component_names.clear();
      for (Eigen::Index i = 0; i < nf; ++i) {
        const auto n = static_cast<size_t>(node_of_face_[static_cast<size_t>(i)]);
        if (id[n] < 0) {
          id[n] = static_cast<int>(s.component_names.size());
          s.component_names.push_back(mesh_nodes[n].name);
        }
        s.components[i] = id[n];
      }
    }
    if (!any_partsynth_label && all_part_names && !mesh_nodes.empty()) {
      // Fallback: node names "part_<k>_<label name>" without extras.
      std::map<std::string, int> raw;
      out.raw_label_names.clear();
      std::vector<int> node_label;
      for (const NodeInfo& n : mesh_nodes) {
        int k;
        std::string ln;
        parse_part_name(n.name, k, ln);
        if (ln == "unlabeled") {
          node_label.push_back(-1);
          continue;
        }
        auto [it, inserted] = raw.emplace(ln, static_cast<int>(out.raw_label_names.size()));
        if (inserted) out.raw_label_names.push_back(ln);
        node_label.push_back(it->second);
      }
      for (Eigen::Index i = 0; i < nf; ++i)
        s.labels[i] = node_label[static_cast<size_t>(node_of_face_[static_cast<size_t>(i)])];
      out.has_labels = true;
    }
    if (ps && ps->contains("face_order_buffer_view") &&
        (*ps)["face_order_buffer_view"].is_number_integer())
      apply_recorded_face_order(out, (*ps)["face_order_buffer_view"].get<int>());
    return out;
  }

 private:
  /// Put faces back into the order write_glb recorded (order[i] = original index of face i).
  /// Throws InputError when the view does not hold a permutation of all faces.
  void apply_recorded_face_order(MeshFile& out, int view) const {
    Shape& s = out.shape;
    const auto nf = static_cast<size_t>(s.num_faces());
    auto bad_order = [&](const std::string& why) {
      fail("bufferView " + std::to_string(view), "bad partsynth face order: " + why);
    };
    if (view < 0 || view >= static_cast<int>(model_.bufferViews.size()))
      bad_order("no such buffer view");
    const tinygltf::BufferView& bv = model_.bufferViews[static_cast<size_t>(view)];
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(model_.buffers.size()))
      bad_order("no such buffer");
    const tinygltf::Buffer& buf = model_.buffers[static_cast<size_t>(bv.buffer)];
    if (bv.byteLength != nf * 4 || bv.byteOffset + bv.byteLength > buf.data.size())
      bad_order("its length does not match the " + std::to_string(nf) + " faces");
    std::vector<uint32_t> raw(nf);
    std::memcpy(raw.data(), buf.data.data() + bv.byteOffset, nf * 4);
    std::vector<int> order(nf);
    for (size_t i = 0; i < nf; ++i) order[i] = raw[i] > 0x7fffffffu ? -1 : static_cast<int>(raw[i]);
    if (!partsynth::restore_face_order(s, order)) bad_order("not a permutation of the faces");
  }

  std::string fname_;
  const tinygltf::Model& model_;
  std::vector<double> V_;
  std::vector<int> F_, labels_, components_, node_of_face_;
  int current_node_ = 0;  ///< index into the mesh nodes of the node being read
  std::map<std::array<double, 17>, int> vertex_base_;
  int skipped_primitives_ = 0;
  size_t budget_;     ///< instanced vertices + indices + primitives + node visits allowed
  size_t spent_ = 0;  ///< of budget_
};

}  // namespace

MeshFile read_gltf(const std::filesystem::path& path) {
  return parse_gltf(read_file_bytes(path), path);
}

MeshFile parse_gltf(std::string_view data, const std::filesystem::path& path) {
  const std::string fname = path.string();
  if (data.size() > UINT32_MAX) throw InputError(fname, "", "glTF files are limited to 4 GiB");
  const bool binary = data.size() >= 4 && std::memcmp(data.data(), "glTF", 4) == 0;
  refuse_external_uris(fname, gltf_json_text(data, binary));
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(no_image_loader, nullptr);
  loader.SetStoreOriginalJSONForExtrasAndExtensions(true);
  loader.SetFsCallbacks(tinygltf::FsCallbacks{no_file_exists, no_path_expansion, no_file_read,
                                              no_file_write, nullptr});
  tinygltf::Model model;
  std::string err, warning;
  bool ok;
  if (binary)
    ok = loader.LoadBinaryFromMemory(&model, &err, &warning,
                                     reinterpret_cast<const unsigned char*>(data.data()),
                                     static_cast<unsigned int>(data.size()), "");
  else
    ok = loader.LoadASCIIFromString(&model, &err, &warning, data.data(),
                                    static_cast<unsigned int>(data.size()), "");
  if (!ok || !err.empty())
    throw InputError(
        fname, "",
        "invalid glTF: " +
            std::string(text::trim(err.empty() ? std::string("could not be parsed") : err)));
  if (!warning.empty()) warn(fname + ": " + std::string(text::trim(warning)));
  for (const std::string& ext : model.extensionsRequired)
    if (ext == "KHR_draco_mesh_compression" || ext == "EXT_meshopt_compression" ||
        ext == "KHR_mesh_quantization")
      throw InputError(fname, "", "requires unsupported extension " + ext);
  MeshFile out = GltfBuilder(fname, model, data.size()).build();
  finish_mesh_file(out, path);
  return out;
}

}  // namespace partsynth
