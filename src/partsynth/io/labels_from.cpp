#include "partsynth/io/labels_from.h"

#include <cstdio>
#include <map>

#include "partsynth/core/error.h"

namespace partsynth {

LabelSource parse_label_source(std::string_view text) {
  if (text == "file") return LabelSource::file;
  if (text == "color" || text == "colour") return LabelSource::color;
  if (text == "material") return LabelSource::material;
  throw UsageError("--labels-from must be color or material, not '" + std::string(text) + "'");
}

std::string color_label_name(int rgb) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%06x", static_cast<unsigned>(rgb) & 0xFFFFFFu);
  return buf;
}

void take_labels_from(MeshFile& file, LabelSource source, const std::filesystem::path& path) {
  if (source == LabelSource::file) return;
  Shape& s = file.shape;
  const int nf = s.num_faces();
  s.labels = Eigen::VectorXi::Constant(nf, -1);
  file.raw_label_names.clear();
  if (source == LabelSource::color) {
    if (file.face_colors.empty())
      throw InputError(path.string(), "",
                       "--labels-from color: the file has no vertex or face colours");
    std::map<int, int> raw;
    for (int c : file.face_colors)
      if (c >= 0) raw.emplace(c, 0);
    int k = 0;
    for (auto& [color, index] : raw) {
      index = k++;
      file.raw_label_names.push_back(color_label_name(color));
    }
    for (int f = 0; f < nf; ++f) {
      const int c = file.face_colors[static_cast<size_t>(f)];
      if (c >= 0) s.labels[f] = raw.at(c);
    }
  } else {
    if (file.face_materials.empty())
      throw InputError(path.string(), "",
                       "--labels-from material: the file names no materials (usemtl)");
    file.raw_label_names = file.material_names;
    for (int f = 0; f < nf; ++f) s.labels[f] = file.face_materials[static_cast<size_t>(f)];
  }
  file.has_labels = true;
}

}  // namespace partsynth
