// Tested by tests/coanalysis/segmentation/segmentation_metrics_test.cpp (reads reference
// segmentations).
#include "partsynth/coanalysis/evaluation/psb_reader.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <map>

#include "partsynth/core/error.h"

namespace partsynth {

std::vector<int> read_segment_ids(const std::filesystem::path& path, int expected_faces) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "", "cannot open file");
  std::vector<int> ids;
  std::string line;
  long line_no = 0, blank_at = 0;
  while (std::getline(in, line)) {
    ++line_no;
    size_t b = line.find_first_not_of(" \t\r");
    if (b == std::string::npos) {
      if (!blank_at) blank_at = line_no;
      continue;
    }
    if (blank_at)
      throw InputError(path.string(), "line " + std::to_string(blank_at),
                       "blank line before the last segment id");
    size_t e = line.find_last_not_of(" \t\r") + 1;
    int v = 0;
    const auto r = std::from_chars(line.data() + b, line.data() + e, v);
    if (r.ec != std::errc() || r.ptr != line.data() + e)
      throw InputError(path.string(), "line " + std::to_string(line_no),
                       "expected one integer segment id, got '" + line.substr(b, e - b) + "'");
    ids.push_back(v);
  }
  if (expected_faces >= 0 && static_cast<int>(ids.size()) != expected_faces)
    throw InputError(path.string(), "",
                     "has " + std::to_string(ids.size()) + " segment ids but the mesh has " +
                         std::to_string(expected_faces) + " faces");
  return ids;
}

std::vector<std::vector<int>> read_psb_segmentations(const std::filesystem::path& gt_folder,
                                                     const std::string& id, int expected_faces) {
  std::vector<std::vector<int>> out;
  const std::filesystem::path dir = gt_folder / id;
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) {
    std::map<int, std::filesystem::path> files;
    const std::string prefix = id + "_";
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (entry.path().extension() != ".seg" || name.rfind(prefix, 0) != 0) continue;
      const std::string k = name.substr(prefix.size(), name.size() - prefix.size() - 4);
      int kv = 0;
      const auto r = std::from_chars(k.data(), k.data() + k.size(), kv);
      if (k.empty() || r.ec != std::errc() || r.ptr != k.data() + k.size()) continue;
      files[kv] = entry.path();
    }
    for (const auto& [k, p] : files) out.push_back(read_segment_ids(p, expected_faces));
    if (!out.empty()) return out;
  }
  const std::filesystem::path single = gt_folder / (id + ".seg");
  if (std::filesystem::is_regular_file(single, ec))
    out.push_back(read_segment_ids(single, expected_faces));
  return out;
}

std::string psb_category(const std::string& shape_name) {
  static const char* names[20] = {"Human", "Cup",     "Glasses", "Airplane", "Ant",
                                  "Chair", "Octopus", "Table",   "Teddy",    "Hand",
                                  "Plier", "Fish",    "Bird",    "Spring",   "Armadillo",
                                  "Bust",  "Mech",    "Bearing", "Vase",     "FourLeg"};
  int v = 0;
  const auto r = std::from_chars(shape_name.data(), shape_name.data() + shape_name.size(), v);
  if (shape_name.empty() || r.ec != std::errc() || r.ptr != shape_name.data() + shape_name.size())
    return "";
  if (v < 1 || v > 400) return "";
  return names[(v - 1) / 20];
}

}  // namespace partsynth
