#pragma once
/// Byte encodings of the shape columns of a collection database: raw little-endian arrays for
/// meshes, labels and components, and a JSON array of strings for component names.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace partsynth {

/// #rows*3 little-endian doubles, row-major (x0 y0 z0 x1 …). Precondition: V has 3 columns or
/// no rows.
std::string encode_vertices(const Eigen::MatrixXd& V);

/// Inverse of encode_vertices: a rows by 3 matrix. Precondition: bytes.size() == rows*3*8.
Eigen::MatrixXd decode_vertices(std::string_view bytes, int rows);

/// rows*cols little-endian int32, row-major. Works for F (#F by 3) and for vectors (#F by 1).
std::string encode_int32(const Eigen::MatrixXi& M);

/// #v little-endian int32 (per-face labels or components).
std::string encode_int32(const Eigen::VectorXi& v);

/// Inverse of encode_int32: a rows by cols matrix. Precondition: bytes.size() == rows*cols*4.
Eigen::MatrixXi decode_int32(std::string_view bytes, int rows, int cols);

/// Inverse of encode_int32 for vectors. Precondition: bytes.size() == n*4.
Eigen::VectorXi decode_int32_vector(std::string_view bytes, int n);

/// The names as a compact JSON array of strings (nlohmann_json; UTF-8 passed through; quotes,
/// backslashes and control characters escaped), e.g. ["seat","leg \"a\""].
/// @throws nlohmann::json::type_error when a name is not valid UTF-8 (names are checked before:
/// core/name_check.h).
std::string encode_string_array(const std::vector<std::string>& names);

/// Parse a JSON array of strings written by encode_string_array (any valid JSON string array is
/// accepted, including \uXXXX escapes). Returns nullopt when the text is not such an array.
std::optional<std::vector<std::string>> decode_string_array(std::string_view json);

}  // namespace partsynth
