// Tested by tests/cli/export_all_test.cpp (`export --format off` files read back equal).
#include "partsynth/io/write_off.h"

#include <array>
#include <string>
#include <vector>

#include "partsynth/io/atomic_write.h"
#include "partsynth/io/mesh_text.h"
#include "partsynth/io/shape_parts.h"
#include "partsynth/io/text_scan.h"

namespace partsynth {

void write_off(const std::filesystem::path& path, const Shape& shape, const LabelSet& labels) {
  check_writable(shape, labels);
  const Mesh& m = shape.mesh;
  const int nv = m.num_vertices(), nf = m.num_faces();
  std::vector<std::array<int, 3>> rgb(static_cast<size_t>(labels.size()) + 1);
  for (int l = -1; l < labels.size(); ++l)
    rgb[static_cast<size_t>(l + 1)] = color_bytes(label_color(labels, l));
  std::string out = "OFF\n" + std::to_string(nv) + " " + std::to_string(nf) + " 0\n";
  out.reserve(out.size() + static_cast<size_t>(nv) * 60 + static_cast<size_t>(nf) * 36);
  append_vertex_lines(out, m.V);
  for (int f = 0; f < nf; ++f) {
    append_triangle(out, m.F, f);
    for (int c : rgb[static_cast<size_t>(face_label(shape, f) + 1)]) {
      out += ' ';
      text::append_int(out, c);
    }
    out += '\n';
  }
  write_file_atomically(path, out);
}

}  // namespace partsynth
