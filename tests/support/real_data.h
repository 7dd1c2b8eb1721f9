#pragma once
// The real datasets as collections, for tests that run on them.
#include "partsynth/io/collection_reader.h"
#include "test_data.h"

namespace partsynth::testing {

inline std::filesystem::path coseg_chairs_dir() { return datasets_dir() / "coseg-chairs"; }

/// The 23 COSEG chairs imported through their labels.csv (one label set: back, seat, legs).
/// Precondition: coseg_chairs_dir() exists (guard with PARTSYNTH_REQUIRE_DATASET).
inline Collection coseg_chairs() {
  ImportOptions opt;
  opt.label_names_csv = coseg_chairs_dir() / "labels.csv";
  return read_collection(coseg_chairs_dir(), opt);
}

}  // namespace partsynth::testing
