#pragma once
// Building dataset layouts (PartNet, ShapeNetCore, ShapeNet-Part) in code from the built-in
// families, as the real datasets lay them out (docs/DATASETS.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../io/io_test_util.h"
#include "partsynth/core/collection.h"
#include "partsynth/sample/generate.h"
#include "test_data.h"

namespace partsynth::testing {

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::filesystem::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

/// A few small chairs of the built-in family.
inline Collection small_chairs(int count = 3) {
  sample::SampleOptions o;
  o.count = count;
  o.resolution = 8;
  return sample::generate_collection(sample::Family::chairs, o);
}

/// The faces of component `c` of `s` as a plain OBJ ("v" and "f" lines, its own vertices).
inline std::string component_obj(const Shape& s, int c) {
  std::vector<int> index(static_cast<size_t>(s.mesh.num_vertices()), -1);
  std::string v, f;
  int n = 0;
  for (int face = 0; face < s.num_faces(); ++face) {
    if (s.components[face] != c) continue;
    f += "f";
    for (int k = 0; k < 3; ++k) {
      int& i = index[static_cast<size_t>(s.mesh.F(face, k))];
      if (i < 0) {
        i = ++n;
        const auto p = s.mesh.V.row(s.mesh.F(face, k));
        v += "v " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) +
             "\n";
      }
      f += " " + std::to_string(i);
    }
    f += "\n";
  }
  return v + f;
}

/// `s` as a ShapeNet-style OBJ: "g <component name>" groups, "usemtl mat_<label name>" runs,
/// full-precision coordinates, no partsynth comments.
inline std::string shapenet_obj(const Shape& s, const LabelSet& labels) {
  std::string out = "mtllib model_normalized.mtl\n";
  char buf[96];
  for (int v = 0; v < s.mesh.num_vertices(); ++v) {
    std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", s.mesh.V(v, 0), s.mesh.V(v, 1),
                  s.mesh.V(v, 2));
    out += buf;
  }
  int group = -1, material = -2;
  for (int f = 0; f < s.num_faces(); ++f) {
    if (s.components[f] != group) {
      group = s.components[f];
      out += "g " + s.component_names[static_cast<size_t>(group)] + "\n";
      material = -2;
    }
    if (s.labels[f] != material) {
      material = s.labels[f];
      out += "usemtl mat_" + labels.names[static_cast<size_t>(material)] + "\n";
    }
    out += "f " + std::to_string(s.mesh.F(f, 0) + 1) + " " + std::to_string(s.mesh.F(f, 1) + 1) +
           " " + std::to_string(s.mesh.F(f, 2) + 1) + "\n";
  }
  return out;
}

/// The leaf name PartNet would give a built-in component: its name without a "_<digits>" suffix
/// ("leg_2" -> "leg").
inline std::string leaf_name(const std::string& component) {
  const size_t u = component.rfind('_');
  if (u != std::string::npos && u + 1 < component.size() &&
      component.find_first_not_of("0123456789", u + 1) == std::string::npos)
    return component.substr(0, u);
  return component;
}

/// Write `c` as a PartNet folder: <dir>/<anno>/objs/p<k>.obj (one per component),
/// result_after_merging.json with root "chair" -> "chair_<label>" -> one leaf per component,
/// meta.json. Anno ids are 100 + shape index, model ids "m<index>".
inline void write_partnet(const std::filesystem::path& dir, const Collection& c) {
  using nlohmann::json;
  for (size_t i = 0; i < c.shapes.size(); ++i) {
    const Shape& s = c.shapes[i];
    const std::filesystem::path anno = dir / std::to_string(100 + i);
    json root = {{"name", "chair"}, {"text", "Chair"}, {"id", 0}, {"children", json::array()}};
    int id = 1;
    for (int l = 0; l < c.labels.size(); ++l) {
      json node = {{"name", "chair_" + c.labels.names[static_cast<size_t>(l)]},
                   {"text", c.labels.names[static_cast<size_t>(l)]},
                   {"id", id++},
                   {"children", json::array()},
                   {"objs", json::array()}};
      for (int comp = 0; comp <= s.components.maxCoeff(); ++comp) {
        int label = -2;
        for (int f = 0; f < s.num_faces(); ++f)
          if (s.components[f] == comp) label = s.labels[f];
        if (label != l) continue;
        const std::string obj = "p" + std::to_string(comp);
        write_text(anno / "objs" / (obj + ".obj"), component_obj(s, comp));
        node["children"].push_back(
            {{"name", leaf_name(s.component_names[static_cast<size_t>(comp)])},
             {"text", s.component_names[static_cast<size_t>(comp)]},
             {"id", id++},
             {"objs", {obj}}});
        node["objs"].push_back(obj);
      }
      if (!node["children"].empty()) root["children"].push_back(node);
    }
    write_text(anno / "result_after_merging.json", json::array({root}).dump());
    write_text(anno / "meta.json", json{{"model_cat", "Chair"},
                                        {"model_id", "m" + std::to_string(i)},
                                        {"anno_id", std::to_string(100 + i)}}
                                       .dump());
  }
}

/// The ShapeNetCore model id of shape i in these tests.
inline std::string model_id(size_t i) { return "1a" + std::to_string(1000 + i) + "f"; }

/// Write `c` as a ShapeNetCore v2 tree <dir>/<synset>/<model>/models/model_normalized.obj (or
/// v1 <dir>/<synset>/<model>/model.obj), with taxonomy.json naming the synset.
inline void write_shapenet(const std::filesystem::path& dir, const Collection& c,
                           const std::string& synset, bool v1 = false) {
  for (size_t i = 0; i < c.shapes.size(); ++i) {
    const std::filesystem::path model = dir / synset / model_id(i);
    write_text(v1 ? model / "model.obj" : model / "models" / "model_normalized.obj",
               shapenet_obj(c.shapes[i], c.labels));
  }
  write_text(dir / "taxonomy.json",
             R"([{"synsetId": "03001627", "name": "chair", "children": [], "numInstances": 3},
                 {"synsetId": "04379243", "name": "table,tabular array", "children": []}])");
}

/// Barycentric coordinates of the four samples point_label_transfer takes per face.
inline const std::vector<std::array<double, 3>>& transfer_samples() {
  static const std::vector<std::array<double, 3>> s = {{1.0 / 3, 1.0 / 3, 1.0 / 3},
                                                       {2.0 / 3, 1.0 / 6, 1.0 / 6},
                                                       {1.0 / 6, 2.0 / 3, 1.0 / 6},
                                                       {1.0 / 6, 1.0 / 6, 2.0 / 3}};
  return s;
}

/// ShapeNet-Part points of `s`: the four transfer samples of every face, labeled with the face's
/// label + 1 (the dataset's labels start at 1). Lines "x y z" and "label", or, for the text
/// layout, "x y z nx ny nz label".
inline void shapenet_part_points(const Shape& s, std::string& pts, std::string& seg,
                                 std::string& txt) {
  char buf[160];
  for (int f = 0; f < s.num_faces(); ++f)
    for (const auto& b : transfer_samples()) {
      Eigen::RowVector3d p = Eigen::RowVector3d::Zero();
      for (int k = 0; k < 3; ++k) p += b[static_cast<size_t>(k)] * s.mesh.V.row(s.mesh.F(f, k));
      std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g", p[0], p[1], p[2]);
      pts += std::string(buf) + "\n";
      seg += std::to_string(s.labels[f] + 1) + "\n";
      txt += std::string(buf) + " 0 1 0 " + std::to_string(s.labels[f] + 1) + "\n";
    }
}

}  // namespace partsynth::testing
