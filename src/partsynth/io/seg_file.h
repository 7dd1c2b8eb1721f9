#pragma once
/// Per-face label files (.seg): one integer per line, line i = label of face i.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <string_view>

namespace partsynth {

/// Read a .seg file. Each line holds one integer (surrounding blanks allowed); blank lines are
/// allowed only after the last label. -1 means unlabeled; values below -1 are rejected.
/// @param expected_faces  number of faces of the mesh; pass -1 to skip the count check
/// @return                one raw label per face
/// Throws InputError(path, "line N", problem) for a non-integer or blank line in the middle,
/// InputError(path, "", "has N labels but the mesh has M faces") for a count mismatch, and
/// InputError(path, "", "cannot open file: ...") when unreadable.
Eigen::VectorXi read_seg(const std::filesystem::path& path, int expected_faces);

/// read_seg on bytes already in memory; `file` names them in messages.
Eigen::VectorXi parse_seg(std::string_view data, const std::string& file, int expected_faces);

/// Write `labels` as a .seg file (one integer per line), atomically.
/// Throws InputError(path, "", "cannot write file: ...") on I/O failure.
void write_seg(const std::filesystem::path& path, const Eigen::VectorXi& labels);

}  // namespace partsynth
