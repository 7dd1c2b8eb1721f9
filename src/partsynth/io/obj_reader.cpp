#include "partsynth/io/obj_reader.h"

#include <tiny_obj_loader.h>

#include <cctype>
#include <climits>
#include <cmath>
#include <map>
#include <vector>

#include "partsynth/core/error.h"
#include "partsynth/io/face_components.h"
#include "partsynth/io/file_bytes.h"
#include "partsynth/io/shape_parts.h"
#include "partsynth/io/text_scan.h"

namespace partsynth {
namespace {

using text::quoted;

/// What the pre-scan learned about the file.
struct ObjScan {
  long long num_vertices = 0;
  long long num_triangles = 0;  ///< sum over polygons of (n - 2)
  // partsynth convention
  bool partsynth = false;
  std::vector<std::string> label_names, component_names;
  std::map<int, std::pair<int, int>> parts;  ///< part index -> (component, label)
  std::vector<int> face_order;               ///< "# partsynth-face-order" values, in order
  long face_order_line = 0;
  // `usemtl` names, and the material of every triangle in file order (-1 before any usemtl)
  std::vector<std::string> material_names;
  std::vector<int> triangle_material;
};

/// v[i] = s; indices beyond what the file could hold as comments (`limit`, its size) are ignored
/// so that a comment cannot make the reader allocate more than the file is long.
void set_indexed(std::vector<std::string>& v, long long i, std::string_view s, size_t limit) {
  if (i < 0 || i > 1'000'000 || static_cast<size_t>(i) >= limit) return;
  if (v.size() <= static_cast<size_t>(i)) v.resize(static_cast<size_t>(i) + 1);
  v[static_cast<size_t>(i)] = std::string(s);
}

/// Validate `v`/`f` lines (tinyobjloader accepts garbage silently) and collect the partsynth
/// header comments.
ObjScan prescan(const std::string& fname, std::string_view data) {
  ObjScan scan;
  text::LineReader lines(data);
  std::string_view line, tok;
  long long max_index = 0;
  long max_line = 0;
  int material = -1;
  std::map<std::string, int, std::less<>> material_index;
  auto fail = [&](const std::string& problem) {
    throw InputError(fname, "line " + std::to_string(lines.line_no()), problem);
  };
  while (lines.next(line)) {
    text::Tokens t(line);
    if (!t.next(tok)) continue;
    if (tok[0] == '#') {
      if (tok == "#" && t.next(tok) && tok.substr(0, 10) == "partsynth-") {
        std::string_view a, b, c;
        long long i = 0, j = 0, k = 0;
        if (tok == "partsynth-label" && t.next(a) && text::parse_int(a, i)) {
          set_indexed(scan.label_names, i, t.rest(), data.size());
        } else if (tok == "partsynth-component" && t.next(a) && text::parse_int(a, i)) {
          set_indexed(scan.component_names, i, t.rest(), data.size());
        } else if (tok == "partsynth-face-order") {
          if (!scan.face_order_line) scan.face_order_line = lines.line_no();
          while (t.next(a)) {
            int o;
            if (!text::parse_int(a, o) || o < 0)
              fail("bad '# partsynth-face-order' value " + quoted(a));
            scan.face_order.push_back(o);
          }
        } else if (tok == "partsynth-part") {
          if (!(t.next(a) && t.next(b) && t.next(c) && text::parse_int(a, i) &&
                text::parse_int(b, j) && text::parse_int(c, k)) ||
              i < 0 || i > INT_MAX || j < 0 || j > INT_MAX || k < -1 || k > INT_MAX)
            fail("bad '# partsynth-part <part> <component> <label>' comment");
          scan.parts[static_cast<int>(i)] = {static_cast<int>(j), static_cast<int>(k)};
          scan.partsynth = true;
        }
      }
      continue;
    }
    if (tok == "v") {
      int n = 0;
      while (t.next(tok)) {
        double x;
        if (!text::parse_double(tok, x))
          fail("vertex " + std::to_string(scan.num_vertices) + ": coordinate " + quoted(tok) +
               " is not a number");
        if (n < 3 && !std::isfinite(x))
          fail("vertex " + std::to_string(scan.num_vertices) + ": non-finite coordinate " +
               quoted(tok));
        ++n;
      }
      if (n < 3)
        fail("vertex " + std::to_string(scan.num_vertices) + ": expected 3 coordinates, got " +
             std::to_string(n));
      ++scan.num_vertices;
    } else if (tok == "f") {
      int n = 0;
      while (t.next(tok)) {
        std::string_view vref = tok.substr(0, tok.find('/'));
        long long idx;
        if (!text::parse_int(vref, idx))
          fail("face vertex " + quoted(tok) + " is not a vertex index");
        for (std::string_view rest = tok.substr(vref.size());
             !rest.empty();) {  // check "/vt/vn" parts
          rest.remove_prefix(1);
          std::string_view part = rest.substr(0, rest.find('/'));
          long long dummy;
          if (!part.empty() && !text::parse_int(part, dummy))
            fail("face vertex " + quoted(tok) + " is malformed");
          rest.remove_prefix(part.size());
        }
        if (idx == 0) fail("vertex index 0 is invalid (OBJ indices start at 1)");
        if (idx < 0) {
          if (scan.num_vertices + idx < 0)
            fail("relative vertex index " + std::to_string(idx) +
                 " points before the first vertex");
        } else if (idx > max_index) {
          max_index = idx;
          max_line = lines.line_no();
        }
        ++n;
      }
      if (n < 3) fail("face has " + std::to_string(n) + " vertices (need at least 3)");
      scan.num_triangles += n - 2;
      scan.triangle_material.insert(scan.triangle_material.end(), static_cast<size_t>(n - 2),
                                    material);
    } else if (tok == "usemtl") {
      const std::string_view name = t.rest();
      auto it = material_index.find(name);
      if (it == material_index.end()) {
        it = material_index.emplace(std::string(name), static_cast<int>(scan.material_names.size()))
                 .first;
        scan.material_names.emplace_back(name);
      }
      material = it->second;
    }
  }
  if (max_index > scan.num_vertices)
    throw InputError(fname, "line " + std::to_string(max_line),
                     "vertex index " + std::to_string(max_index) + " out of range (the file has " +
                         std::to_string(scan.num_vertices) + " vertices)");
  if (scan.num_vertices > INT_MAX || scan.num_triangles > INT_MAX)
    throw InputError(fname, "", "mesh too large");
  return scan;
}

/// Turn tinyobjloader's messages into an InputError; material-related warnings are dropped
/// (materials are not used).
void check_tinyobj_messages(const std::string& fname, const std::string& msg, bool is_error) {
  std::string kept;
  size_t start = 0;
  while (start < msg.size()) {
    size_t nl = msg.find('\n', start);
    std::string ln = msg.substr(start, nl == std::string::npos ? std::string::npos : nl - start);
    start = nl == std::string::npos ? msg.size() : nl + 1;
    std::string_view tr = text::trim(ln);
    if (tr.empty() || tr == ".") continue;
    std::string lower(tr);
    for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (!is_error &&
        (lower.find("material") != std::string::npos || lower.find("mtl") != std::string::npos))
      continue;
    if (!kept.empty()) kept += "; ";
    kept += std::string(tr);
  }
  if (kept.empty()) return;
  std::string element;
  size_t pos = kept.find("line ");
  if (pos != std::string::npos) {
    size_t e = pos + 5;
    while (e < kept.size() && kept[e] >= '0' && kept[e] <= '9') ++e;
    if (e > pos + 5) element = kept.substr(pos, e - pos);
  }
  throw InputError(fname, element,
                   std::string("tinyobjloader ") + (is_error ? "error: " : "warning: ") + kept);
}

}  // namespace

MeshFile read_obj(const std::filesystem::path& path) {
  return parse_obj(read_file_bytes(path), path);
}

MeshFile parse_obj(const std::string& data, const std::filesystem::path& path) {
  const std::string fname = path.string();
  const ObjScan scan = prescan(fname, data);

  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  bool ok = reader.ParseFromString(data, "", config);
  check_tinyobj_messages(fname, reader.Error(), true);
  if (!ok) throw InputError(fname, "", "tinyobjloader could not parse the file");
  check_tinyobj_messages(fname, reader.Warning(), false);

  long long triangles = 0;
  for (const tinyobj::shape_t& s : reader.GetShapes())
    triangles += static_cast<long long>(s.mesh.num_face_vertices.size());
  if (triangles != scan.num_triangles) {
    // tinyobjloader's ear clipping dropped polygons (degenerate or self-intersecting ones):
    // read again untriangulated and fan-triangulate every polygon instead.
    config.triangulate = false;
    reader = tinyobj::ObjReader();
    ok = reader.ParseFromString(data, "", config);
    check_tinyobj_messages(fname, reader.Error(), true);
    if (!ok) throw InputError(fname, "", "tinyobjloader could not parse the file");
    check_tinyobj_messages(fname, reader.Warning(), false);
  }

  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  const auto nv = static_cast<Eigen::Index>(attrib.vertices.size() / 3);
  if (nv != scan.num_vertices)
    throw InputError(fname, "",
                     "tinyobjloader read " + std::to_string(nv) + " vertices, the file has " +
                         std::to_string(scan.num_vertices));

  MeshFile out;
  Shape& shape = out.shape;
  shape.mesh.V.resize(nv, 3);
  for (Eigen::Index v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k)
      shape.mesh.V(v, k) = attrib.vertices[static_cast<size_t>(v * 3 + k)];

  std::vector<int> F, group_of_face;
  std::vector<std::string> group_names;  // distinct tinyobj shape names, in order
  std::map<std::string, int> group_index;
  F.reserve(static_cast<size_t>(scan.num_triangles) * 3);
  group_of_face.reserve(static_cast<size_t>(scan.num_triangles));
  for (const tinyobj::shape_t& s : reader.GetShapes()) {
    // tinyobjloader counts a polygon's vertices in an unsigned char.
    size_t corners = 0;
    for (unsigned char n : s.mesh.num_face_vertices) corners += n;
    if (corners != s.mesh.indices.size())
      throw InputError(fname, "", "a face has more than 255 vertices (not supported)");
    const std::string name(text::trim(s.name));
    auto [it, inserted] = group_index.emplace(name, static_cast<int>(group_names.size()));
    if (inserted) group_names.push_back(name);
    size_t corner = 0;
    for (unsigned char n : s.mesh.num_face_vertices) {
      for (size_t k = 1; k + 1 < n; ++k) {
        for (size_t c : {corner, corner + k, corner + k + 1}) {
          const int vi = s.mesh.indices[c].vertex_index;
          if (vi < 0 || vi >= nv)
            throw InputError(fname, "face " + std::to_string(F.size() / 3),
                             "vertex index " + std::to_string(vi + 1) +
                                 " out of range (the file has " + std::to_string(nv) +
                                 " vertices)");
          F.push_back(vi);
        }
        group_of_face.push_back(it->second);
      }
      corner += n;
    }
  }
  const auto nf = static_cast<Eigen::Index>(F.size() / 3);
  if (nf == 0) throw InputError(fname, "", "the mesh has no faces");
  shape.mesh.F =
      Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(F.data(), nf, 3);
  shape.labels = Eigen::VectorXi::Constant(nf, -1);
  shape.components.resize(nf);

  // 1. partsynth convention: group "part_<p>_..." + "# partsynth-part p component label".
  std::vector<int> group_part(group_names.size(), -1);
  std::vector<std::string> group_label_name(group_names.size());
  bool all_part_names = !group_names.empty();
  for (size_t g = 0; g < group_names.size(); ++g) {
    int p;
    std::string label_name;
    if (parse_part_name(group_names[g], p, label_name)) {
      group_part[g] = p;
      group_label_name[g] = label_name;
    } else {
      all_part_names = false;
    }
  }
  bool used_convention = false, restored_order = false;
  if (scan.partsynth && all_part_names) {
    bool complete = true;
    for (int p : group_part) complete = complete && scan.parts.count(p);
    if (complete) {
      for (Eigen::Index f = 0; f < nf; ++f) {
        const auto& [c, l] =
            scan.parts.at(group_part[static_cast<size_t>(group_of_face[static_cast<size_t>(f)])]);
        shape.components[f] = c;
        shape.labels[f] = l;
      }
      shape.component_names = scan.component_names;
      out.raw_label_names = scan.label_names;
      out.has_labels = true;
      used_convention = true;
      if (!scan.face_order.empty() && !restore_face_order(shape, scan.face_order))
        throw InputError(fname, "line " + std::to_string(scan.face_order_line),
                         "'# partsynth-face-order' is not a permutation of the " +
                             std::to_string(nf) + " faces");
      restored_order = !scan.face_order.empty();
    }
  }
  if (!used_convention && all_part_names) {
    // 2. groups named part_<k>_<label name> without the header table.
    std::map<std::string, int> raw;
    std::vector<int> group_label(group_names.size(), -1);
    for (size_t g = 0; g < group_names.size(); ++g) {
      if (group_label_name[g] == "unlabeled") continue;
      auto [it, inserted] =
          raw.emplace(group_label_name[g], static_cast<int>(out.raw_label_names.size()));
      if (inserted) out.raw_label_names.push_back(group_label_name[g]);
      group_label[g] = it->second;
    }
    for (Eigen::Index f = 0; f < nf; ++f) {
      const auto g = static_cast<size_t>(group_of_face[static_cast<size_t>(f)]);
      shape.components[f] = static_cast<int>(g);
      shape.labels[f] = group_label[g];
    }
    shape.component_names = group_names;
    out.has_labels = true;
    used_convention = true;
  }
  bool any_material = false;
  for (int m : scan.triangle_material) any_material = any_material || m >= 0;
  if (any_material) {
    if (static_cast<Eigen::Index>(scan.triangle_material.size()) != nf)
      throw InputError(fname, "",
                       "tinyobjloader read " + std::to_string(nf) + " triangles, the file has " +
                           std::to_string(scan.triangle_material.size()) +
                           " (cannot match 'usemtl' lines to faces)");
    out.face_materials = scan.triangle_material;
    out.material_names = scan.material_names;
    if (restored_order)  // the faces moved back to their original order: their materials too
      for (size_t i = 0; i < scan.face_order.size(); ++i)
        out.face_materials[static_cast<size_t>(scan.face_order[i])] = scan.triangle_material[i];
  }
  if (!used_convention) {
    bool any_named = false;
    for (const std::string& n : group_names) any_named = any_named || !n.empty();
    if (any_named) {
      for (Eigen::Index f = 0; f < nf; ++f)
        shape.components[f] = group_of_face[static_cast<size_t>(f)];
      shape.component_names = group_names;
    } else if (any_material) {
      // No groups: one component per material (faces before any usemtl: one more).
      const int unnamed = static_cast<int>(out.material_names.size());
      for (Eigen::Index f = 0; f < nf; ++f) {
        const int m = out.face_materials[static_cast<size_t>(f)];
        shape.components[f] = m >= 0 ? m : unnamed;
      }
      shape.component_names = out.material_names;
    } else {
      shape.components = face_components(shape.mesh.F, static_cast<int>(nv));
    }
  }
  finish_mesh_file(out, path);
  return out;
}

}  // namespace partsynth
