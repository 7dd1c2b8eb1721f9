#include "partsynth/io/write_ply.h"

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "partsynth/core/byte_order.h"
#include "partsynth/io/atomic_write.h"
#include "partsynth/io/mesh_text.h"
#include "partsynth/io/shape_parts.h"
#include "partsynth/io/text_scan.h"

namespace partsynth {

void write_ply(const std::filesystem::path& path, const Shape& shape, const LabelSet& labels,
               bool ascii) {
  check_writable(shape, labels);
  const Mesh& m = shape.mesh;
  const int nv = m.num_vertices(), nf = m.num_faces();
  // Face colours: the label's colour, so that viewers (MeshLab, Blender) show the labels.
  std::vector<std::array<int, 3>> rgb(static_cast<size_t>(labels.size()) + 1);
  for (int l = -1; l < labels.size(); ++l)
    rgb[static_cast<size_t>(l + 1)] = color_bytes(label_color(labels, l));
  std::string out;
  out += "ply\n";
  out += ascii ? "format ascii 1.0\n" : "format binary_little_endian 1.0\n";
  out += "comment partsynth PLY 1 (labels and components: see partsynth docs/FORMATS.md)\n";
  out += "comment partsynth-shape " + single_line(shape.name) + "\n";
  for (int i = 0; i < labels.size(); ++i)
    out += "comment partsynth-label " + std::to_string(i) + " " +
           single_line(labels.names[static_cast<size_t>(i)]) + "\n";
  for (size_t c = 0; c < shape.component_names.size(); ++c)
    if (!shape.component_names[c].empty())
      out += "comment partsynth-component " + std::to_string(c) + " " +
             single_line(shape.component_names[c]) + "\n";
  out += "element vertex " + std::to_string(nv) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  out += "element face " + std::to_string(nf) + "\n";
  out += "property list uchar int vertex_indices\nproperty int label\nproperty int component\n";
  out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "end_header\n";
  if (ascii) {
    out.reserve(out.size() + static_cast<size_t>(nv) * 60 + static_cast<size_t>(nf) * 40);
    append_vertex_lines(out, m.V);
    for (int f = 0; f < nf; ++f) {
      append_triangle(out, m.F, f);
      out += ' ';
      text::append_int(out, face_label(shape, f));
      out += ' ';
      text::append_int(out, face_component(shape, f));
      for (int c : rgb[static_cast<size_t>(face_label(shape, f) + 1)]) {
        out += ' ';
        text::append_int(out, c);
      }
      out += '\n';
    }
  } else {
    out.reserve(out.size() + static_cast<size_t>(nv) * 24 + static_cast<size_t>(nf) * 24);
    for (int v = 0; v < nv; ++v)
      for (int k = 0; k < 3; ++k) put_le<double>(out, m.V(v, k));
    for (int f = 0; f < nf; ++f) {
      out += static_cast<char>(3);
      for (int k = 0; k < 3; ++k) put_le<int32_t>(out, m.F(f, k));
      put_le<int32_t>(out, face_label(shape, f));
      put_le<int32_t>(out, face_component(shape, f));
      for (int c : rgb[static_cast<size_t>(face_label(shape, f) + 1)])
        out += static_cast<char>(static_cast<unsigned char>(c));
    }
  }
  write_file_atomically(path, out);
}

}  // namespace partsynth
