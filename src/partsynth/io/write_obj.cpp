#include "partsynth/io/write_obj.h"

#include <algorithm>
#include <string>
#include <vector>

#include "partsynth/io/atomic_write.h"
#include "partsynth/io/shape_parts.h"
#include "partsynth/io/text_scan.h"

namespace partsynth {

namespace {

/// The .mtl text: one material per label used by `parts` (all labels of the set, and
/// "unlabeled" when a part needs it).
std::string mtl_text(const LabelSet& labels, const std::vector<ShapePart>& parts) {
  std::string out = "# partsynth MTL 1: one material per label (see partsynth docs/FORMATS.md)\n";
  bool unlabeled = false;
  for (const ShapePart& p : parts) unlabeled = unlabeled || p.label < 0;
  for (int l = unlabeled ? -1 : 0; l < labels.size(); ++l) {
    const Color c = label_color(labels, l);
    out += "\nnewmtl " + token_name(label_display_name(labels, l)) + "\nKd";
    for (float x : c) {
      out += ' ';
      text::append_double(out, static_cast<double>(x));
    }
    out += "\nKa 0 0 0\nKs 0 0 0\nd 1\nillum 1\n";
  }
  return out;
}

}  // namespace

void write_obj(const std::filesystem::path& path, const Shape& shape, const LabelSet& labels,
               const std::filesystem::path& mtl_path) {
  check_writable(shape, labels);
  const std::vector<ShapePart> parts = shape_parts(shape);
  std::filesystem::path mtl = mtl_path;
  if (mtl.empty()) {
    mtl = path;
    mtl.replace_extension(".mtl");
  }
  const Mesh& m = shape.mesh;
  std::string out;
  out.reserve(static_cast<size_t>(m.num_vertices()) * 60 + static_cast<size_t>(m.num_faces()) * 24 +
              1024);
  out += "# partsynth OBJ 1 (labels and components: see partsynth docs/FORMATS.md)\n";
  out += "# partsynth-shape " + single_line(shape.name) + "\n";
  for (int i = 0; i < labels.size(); ++i)
    out += "# partsynth-label " + std::to_string(i) + " " +
           single_line(labels.names[static_cast<size_t>(i)]) + "\n";
  for (size_t c = 0; c < shape.component_names.size(); ++c)
    if (!shape.component_names[c].empty())
      out += "# partsynth-component " + std::to_string(c) + " " +
             single_line(shape.component_names[c]) + "\n";
  for (size_t p = 0; p < parts.size(); ++p)
    out += "# partsynth-part " + std::to_string(p) + " " + std::to_string(parts[p].component) +
           " " + std::to_string(parts[p].label) + "\n";
  bool reordered = false;
  const std::vector<int> order = written_face_order(parts, reordered);
  if (reordered) {
    // Original index of every face in the order written, 32 per line.
    for (size_t i = 0; i < order.size(); i += 32) {
      out += "# partsynth-face-order";
      for (size_t k = i; k < std::min(order.size(), i + 32); ++k) {
        out += ' ';
        text::append_int(out, order[k]);
      }
      out += '\n';
    }
  }
  out += "mtllib " + mtl.filename().string() + "\n";
  for (int v = 0; v < m.num_vertices(); ++v) {
    out += "v ";
    text::append_double(out, m.V(v, 0));
    out += ' ';
    text::append_double(out, m.V(v, 1));
    out += ' ';
    text::append_double(out, m.V(v, 2));
    out += '\n';
  }
  for (size_t p = 0; p < parts.size(); ++p) {
    out += "g " + part_name(static_cast<int>(p), label_display_name(labels, parts[p].label)) + "\n";
    out += "usemtl " + token_name(label_display_name(labels, parts[p].label)) + "\n";
    for (int f : parts[p].faces) {
      out += "f ";
      text::append_int(out, m.F(f, 0) + 1);
      out += ' ';
      text::append_int(out, m.F(f, 1) + 1);
      out += ' ';
      text::append_int(out, m.F(f, 2) + 1);
      out += '\n';
    }
  }
  write_file_atomically(mtl, mtl_text(labels, parts));
  write_file_atomically(path, out);
}

}  // namespace partsynth
