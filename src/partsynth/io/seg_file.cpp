#include "partsynth/io/seg_file.h"

#include <algorithm>
#include <vector>

#include "partsynth/core/error.h"
#include "partsynth/io/atomic_write.h"
#include "partsynth/io/file_bytes.h"
#include "partsynth/io/text_scan.h"

namespace partsynth {

Eigen::VectorXi read_seg(const std::filesystem::path& path, int expected_faces) {
  const FileView file(path);
  return parse_seg(file.bytes(), path.string(), expected_faces);
}

Eigen::VectorXi parse_seg(std::string_view data, const std::string& fname, int expected_faces) {
  std::vector<int> labels;
  // Every label takes at least 2 bytes ("0\n"): reserve no more than the file can hold.
  if (expected_faces > 0)
    labels.reserve(std::min(static_cast<size_t>(expected_faces), data.size() / 2 + 1));
  text::LineReader lines(data);
  std::string_view line;
  long first_blank = 0;  // line number of a blank line seen after some labels, 0 if none
  while (lines.next(line)) {
    std::string_view s = text::trim(line);
    if (lines.line_no() == 1 && s.substr(0, 3) == "\xEF\xBB\xBF") s = text::trim(s.substr(3));
    if (s.empty()) {
      if (!first_blank) first_blank = lines.line_no();
      continue;
    }
    if (first_blank)
      throw InputError(fname, "line " + std::to_string(first_blank),
                       "empty line before the last label (line i must hold the label of face i-1)");
    int v;
    if (!text::parse_int(s, v)) {
      const std::string_view magnitude = s[0] == '+' || s[0] == '-' ? s.substr(1) : s;
      const bool integer_text =
          !magnitude.empty() && magnitude.find_first_not_of("0123456789") == std::string_view::npos;
      throw InputError(fname, "line " + std::to_string(lines.line_no()),
                       "label " + text::quoted(s) +
                           (integer_text ? " is out of range (labels are integers below 2^31)"
                                         : " is not an integer"));
    }
    if (v < -1)
      throw InputError(
          fname, "line " + std::to_string(lines.line_no()),
          "label " + std::to_string(v) + " is invalid (labels are >= 0, or -1 for unlabeled)");
    labels.push_back(v);
  }
  if (expected_faces >= 0 && static_cast<long long>(labels.size()) != expected_faces)
    throw InputError(fname, "",
                     "has " + std::to_string(labels.size()) + " labels but the mesh has " +
                         std::to_string(expected_faces) + " faces");
  return Eigen::Map<const Eigen::VectorXi>(labels.data(), static_cast<Eigen::Index>(labels.size()));
}

void write_seg(const std::filesystem::path& path, const Eigen::VectorXi& labels) {
  std::string out;
  out.reserve(static_cast<size_t>(labels.size()) * 3);
  for (Eigen::Index i = 0; i < labels.size(); ++i) {
    text::append_int(out, labels[i]);
    out += '\n';
  }
  write_file_atomically(path, out);
}

}  // namespace partsynth
