#pragma once
// Helpers shared by the io tests: scratch files, tiny shapes, InputError assertions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include "partsynth/core/error.h"
#include "partsynth/core/label_set.h"
#include "partsynth/core/log.h"
#include "partsynth/core/shape.h"
#include "test_data.h"

namespace partsynth::testing {

/// Write `content` (text or bytes) to dir/name and return the path.
inline std::filesystem::path write_file(const std::filesystem::path& dir, const std::string& name,
                                        const std::string& content) {
  std::filesystem::path p = dir / name;
  std::ofstream out(p, std::ios::binary);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  return p;
}

/// The complete contents of a file.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

/// Files in `dir` (names), sorted.
inline std::vector<std::string> list_dir(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

/// Append a little-endian (or big-endian) value's bytes.
template <class T>
void put(std::string& s, T v, bool big_endian = false) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big_endian)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  s.append(reinterpret_cast<const char*>(b), sizeof(T));
}

/// Run `fn`, expect an InputError and check its parts: the file name (a substring of file()),
/// the exact element, and a substring of the problem. what() must contain all three.
inline void expect_input_error(const std::function<void()>& fn, const std::string& file_part,
                               const std::string& element, const std::string& problem_part) {
  try {
    fn();
    ADD_FAILURE() << "expected InputError (" << element << ": " << problem_part
                  << "), nothing was thrown";
  } catch (const InputError& e) {
    EXPECT_NE(e.file().find(file_part), std::string::npos) << "file: " << e.what();
    EXPECT_EQ(e.element(), element) << e.what();
    EXPECT_NE(e.problem().find(problem_part), std::string::npos) << "problem: " << e.what();
    const std::string what = e.what();
    EXPECT_NE(what.find(file_part), std::string::npos) << what;
    EXPECT_NE(what.find(element), std::string::npos) << what;
    EXPECT_NE(what.find(problem_part), std::string::npos) << what;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got: " << e.what();
  }
}

/// Collects warnings while alive.
struct WarningCapture {
  std::vector<std::string> messages;
  WarningSink previous;
  WarningCapture() {
    previous = set_warning_sink([this](const std::string& m) { messages.push_back(m); });
  }
  ~WarningCapture() { set_warning_sink(previous); }
};

/// Two tetrahedra sharing nothing (component 0 = first, 1 = second), 8 vertices, 8 faces.
/// Labels: faces 0-1 label 0, 2-3 label 1, 4-7 label 2; component names "left", "right".
inline Shape two_tets() {
  Shape s;
  s.name = "two_tets";
  s.mesh.V.resize(8, 3);
  s.mesh.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1,  //
      3.25, 0.1, 1e-9, 4.5, 0, 0, 3, 1.0 / 3.0, 0, 3, 0, -2.75;
  s.mesh.F.resize(8, 3);
  s.mesh.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3,  //
      4, 6, 5, 4, 5, 7, 4, 7, 6, 5, 6, 7;
  s.labels.resize(8);
  s.labels << 0, 0, 1, 1, 2, 2, 2, 2;
  s.components.resize(8);
  s.components << 0, 0, 0, 0, 1, 1, 1, 1;
  s.component_names = {"left", "right"};
  return s;
}

/// The label set used with two_tets(): back, seat, legs (the names have no blanks except "arm
/// rest").
inline LabelSet three_labels() {
  LabelSet l;
  l.add("back");
  l.add("seat");
  l.add("arm rest");
  return l;
}

/// Mesh equality helpers.
inline void expect_same_geometry(const Shape& a, const Shape& b, double tol) {
  ASSERT_EQ(a.mesh.V.rows(), b.mesh.V.rows());
  ASSERT_EQ(a.mesh.F.rows(), b.mesh.F.rows());
  EXPECT_LE((a.mesh.V - b.mesh.V).cwiseAbs().maxCoeff(), tol);
  EXPECT_EQ(a.mesh.F, b.mesh.F);
}

}  // namespace partsynth::testing
