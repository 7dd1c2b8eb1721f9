// Tested by tests/cli/collection_folder_test.cpp (`partsynth sample` writes through it).
#include "partsynth/io/write_sample_folder.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "partsynth/io/atomic_folder.h"
#include "partsynth/io/seg_file.h"
#include "partsynth/io/write_obj.h"

namespace partsynth {
namespace fs = std::filesystem;

void write_sample_folder(const fs::path& given, const Collection& c, bool force,
                         Progress* progress) {
  write_sample_folder(
      given, c.family, c.labels, static_cast<int>(c.shapes.size()),
      [&](int i) { return c.shapes[static_cast<size_t>(i)]; }, force, progress);
}

void write_sample_folder(const fs::path& given, const std::string& family, const LabelSet& labels,
                         int count, const std::function<Shape(int)>& shape, bool force,
                         Progress* progress) {
  write_folder_atomically(given, force, [&](const fs::path& tmp) {
    fs::create_directories(tmp / "shapes");
    fs::create_directories(tmp / "gt");
    nlohmann::json manifest;
    manifest["family"] = family;
    manifest["generator"] = "partsynth sample";
    manifest["labels"] = nlohmann::json::array();
    for (int i = 0; i < labels.size(); ++i)
      manifest["labels"].push_back({{"name", labels.names[i]}, {"color", labels.colors[i]}});
    manifest["shapes"] = nlohmann::json::array();
    for (int i = 0; i < count; ++i) {
      const Shape s = shape(i);
      write_obj(tmp / "shapes" / (s.name + ".obj"), s, labels);
      write_seg(tmp / "gt" / (s.name + ".seg"), s.labels);
      manifest["shapes"].push_back({{"name", s.name},
                                    {"mesh", "shapes/" + s.name + ".obj"},
                                    {"labels", "gt/" + s.name + ".seg"}});
      if (progress) progress->tick();
    }
    std::ofstream(tmp / "manifest.json") << manifest.dump(1) << "\n";
  });
}

}  // namespace partsynth
