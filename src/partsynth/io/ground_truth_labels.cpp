// Tested by tests/coanalysis/clustering/coanalyze_cli_test.cpp (`eval --gt` reads them).
#include "partsynth/io/ground_truth_labels.h"

#include <map>
#include <optional>

#include "partsynth/core/error.h"
#include "partsynth/io/label_csv.h"
#include "partsynth/io/seg_file.h"

namespace partsynth {

namespace fs = std::filesystem;

bool is_label_ground_truth_folder(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".seg") return true;
  return false;
}

GroundTruthLabels read_ground_truth_labels(const std::vector<Shape>& shapes, const fs::path& dir,
                                           const fs::path& label_names_csv) {
  std::optional<LabelNameTable> names;
  if (!label_names_csv.empty()) names = read_label_csv(label_names_csv);
  GroundTruthLabels out;
  std::map<std::string, int> ids;
  for (const Shape& shape : shapes) {
    const fs::path file = dir / (shape.name + ".seg");
    if (!fs::exists(file))
      throw InputError(file.string(), "", "no ground truth for shape " + shape.name);
    const Eigen::VectorXi raw = read_seg(file, shape.num_faces());
    std::vector<int> t(static_cast<size_t>(raw.size()));
    for (Eigen::Index f = 0; f < raw.size(); ++f) {
      if (raw[f] < 0) {
        t[static_cast<size_t>(f)] = -1;
        continue;
      }
      std::string name = std::to_string(raw[f]);
      if (names) {
        const std::string* n = names->find(shape.name, raw[f]);
        if (!n)
          throw InputError(label_names_csv.string(), "",
                           "no name for label " + std::to_string(raw[f]) + " of shape " +
                               shape.name + " (used by " + file.string() + ")");
        name = *n;
      }
      const auto it = ids.emplace(name, static_cast<int>(out.names.size()));
      if (it.second) out.names.push_back(name);
      t[static_cast<size_t>(f)] = it.first->second;
    }
    out.labels.push_back(std::move(t));
  }
  return out;
}

}  // namespace partsynth
