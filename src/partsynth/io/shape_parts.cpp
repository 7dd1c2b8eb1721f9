#include "partsynth/io/shape_parts.h"

#include <cmath>
#include <map>
#include <utility>

#include "partsynth/core/error.h"
#include "partsynth/core/mesh_shape.h"
#include "partsynth/io/text_scan.h"

namespace partsynth {

void check_writable(const Shape& shape, const LabelSet& labels) {
  auto fail = [&](const std::string& problem) {
    throw UsageError("cannot write shape '" + shape.name + "': " + problem);
  };
  const Mesh& m = shape.mesh;
  const int nf = m.num_faces(), nv = m.num_vertices();
  if (const MeshShapeProblem p = mesh_shape_problem(m.V, m.F)) fail(p.text());
  if (nf == 0) fail("it has no faces");
  if (!m.V.array().isFinite().all()) {
    for (int v = 0; v < nv; ++v)
      if (!m.V.row(v).array().isFinite().all())
        fail("vertex " + std::to_string(v) + " has a non-finite coordinate");
  }
  if (shape.labels.size() != 0 && shape.labels.size() != nf)
    fail(std::to_string(shape.labels.size()) + " labels for " + std::to_string(nf) + " faces");
  if (shape.components.size() != 0 && shape.components.size() != nf)
    fail(std::to_string(shape.components.size()) + " component ids for " + std::to_string(nf) +
         " faces");
  for (int f = 0; f < shape.labels.size(); ++f)
    if (shape.labels[f] < -1 || shape.labels[f] >= labels.size())
      fail("face " + std::to_string(f) + " has label " + std::to_string(shape.labels[f]) +
           " but the label set has " + std::to_string(labels.size()) + " labels");
  for (int f = 0; f < shape.components.size(); ++f)
    if (shape.components[f] < 0)
      fail("face " + std::to_string(f) + " has negative component " +
           std::to_string(shape.components[f]));
}

int face_label(const Shape& shape, int f) { return shape.labels.size() ? shape.labels[f] : -1; }
int face_component(const Shape& shape, int f) {
  return shape.components.size() ? shape.components[f] : 0;
}

std::vector<ShapePart> shape_parts(const Shape& shape) {
  std::vector<ShapePart> parts;
  std::map<std::pair<int, int>, int> index;
  int last_key_c = -1, last_key_l = -2, last = -1;
  for (int f = 0; f < shape.num_faces(); ++f) {
    const int c = face_component(shape, f), l = face_label(shape, f);
    if (c != last_key_c || l != last_key_l) {
      auto [it, inserted] = index.emplace(std::make_pair(c, l), static_cast<int>(parts.size()));
      if (inserted) parts.push_back(ShapePart{c, l, {}});
      last = it->second;
      last_key_c = c;
      last_key_l = l;
    }
    parts[static_cast<size_t>(last)].faces.push_back(f);
  }
  return parts;
}

std::vector<int> written_face_order(const std::vector<ShapePart>& parts, bool& reordered) {
  std::vector<int> order;
  reordered = false;
  for (const ShapePart& p : parts)
    for (int f : p.faces) {
      reordered = reordered || f != static_cast<int>(order.size());
      order.push_back(f);
    }
  return order;
}

bool restore_face_order(Shape& shape, const std::vector<int>& order) {
  const int nf = shape.num_faces();
  if (static_cast<int>(order.size()) != nf) return false;
  std::vector<char> seen(static_cast<size_t>(nf), 0);
  for (int o : order) {
    if (o < 0 || o >= nf || seen[static_cast<size_t>(o)]) return false;
    seen[static_cast<size_t>(o)] = 1;
  }
  const bool has_labels = shape.labels.size() == nf, has_components = shape.components.size() == nf;
  Eigen::MatrixXi F(nf, 3);
  Eigen::VectorXi L(has_labels ? nf : 0), C(has_components ? nf : 0);
  for (int i = 0; i < nf; ++i) {
    const int o = order[static_cast<size_t>(i)];
    F.row(o) = shape.mesh.F.row(i);
    if (has_labels) L[o] = shape.labels[i];
    if (has_components) C[o] = shape.components[i];
  }
  shape.mesh.F = std::move(F);
  if (has_labels) shape.labels = std::move(L);
  if (has_components) shape.components = std::move(C);
  return true;
}

std::string label_display_name(const LabelSet& labels, int label) {
  if (label < 0 || label >= labels.size()) return "unlabeled";
  return labels.names[static_cast<size_t>(label)];
}

Color label_color(const LabelSet& labels, int label) {
  if (label < 0) return palette_color(-1);
  return label < static_cast<int>(labels.colors.size()) ? labels.colors[static_cast<size_t>(label)]
                                                        : palette_color(label);
}

std::array<int, 3> color_bytes(const Color& c) {
  std::array<int, 3> out{};
  for (size_t k = 0; k < 3; ++k) {
    const double v = std::round(static_cast<double>(c[k]) * 255.0);
    out[k] = v < 0 ? 0 : v > 255 ? 255 : static_cast<int>(v);
  }
  return out;
}

std::string token_name(std::string_view name) {
  std::string s;
  for (char c : name) s += (text::is_blank(c) || c == '\n') ? '_' : c;
  return s;
}

std::string part_name(int index, std::string_view label_name) {
  std::string s = "part_" + std::to_string(index) + "_" + token_name(label_name);
  if (label_name.empty()) s += "_";
  return s;
}

bool parse_part_name(std::string_view name, int& index, std::string& label_name) {
  if (name.substr(0, 5) != "part_") return false;
  size_t i = 5, j = i;
  while (j < name.size() && name[j] >= '0' && name[j] <= '9') ++j;
  if (j == i || j >= name.size() || name[j] != '_' || j + 1 >= name.size()) return false;
  if (!text::parse_int(name.substr(i, j - i), index)) return false;
  label_name = std::string(name.substr(j + 1));
  return true;
}

std::string single_line(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c == '\n' || c == '\r') c = ' ';
  return out;
}

}  // namespace partsynth
