#pragma once
// Shared set-up for the benchmark programs: datasets, sample collections, scratch files.
#include <sys/resource.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "partsynth/core/collection.h"
#include "partsynth/io/collection_reader.h"
#include "partsynth/sample/generate.h"

namespace partsynth::bench {

inline std::filesystem::path datasets_dir() {
  if (const char* env = std::getenv("PARTSYNTH_DATASETS")) return env;
  return PARTSYNTH_DATASETS_DEFAULT;
}

inline std::filesystem::path coseg_chairs_dir() { return datasets_dir() / "coseg-chairs"; }

/// The 23 real COSEG chairs with one label set, or an empty collection when absent.
inline Collection real_chairs() {
  if (!std::filesystem::exists(coseg_chairs_dir())) return {};
  ImportOptions opt;
  opt.label_names_csv = coseg_chairs_dir() / "labels.csv";
  return read_collection(coseg_chairs_dir(), opt);
}

inline Collection sample_chairs(int count) {
  sample::SampleOptions opt;
  opt.count = count;
  return sample::generate_collection(sample::Family::chairs, opt);
}

inline long total_faces(const Collection& c) {
  long n = 0;
  for (const Shape& s : c.shapes) n += s.num_faces();
  return n;
}

/// Peak resident memory of this process so far, in MiB.
inline double peak_rss_mib() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

inline std::filesystem::path scratch(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / "partsynth-bench";
  std::filesystem::create_directories(dir);
  return dir / name;
}

}  // namespace partsynth::bench
