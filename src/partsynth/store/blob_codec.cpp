#include "partsynth/store/blob_codec.h"

#include <bit>
#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>

#include "partsynth/core/bounded_json.h"
#include "partsynth/core/byte_order.h"

namespace partsynth {
namespace {

static_assert(sizeof(double) == 8 && sizeof(int) == 4,
              "the store assumes 8-byte doubles, 4-byte ints");
using RowMajorXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMajorXi = Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

template <class RowMajor, class Dense>
std::string encode_row_major(const Dense& M) {
  using Scalar = typename RowMajor::Scalar;
  const RowMajor R = M;
  std::string out(sizeof(Scalar) * static_cast<size_t>(R.size()), '\0');
  if (!out.empty()) std::memcpy(out.data(), R.data(), out.size());
  swap_to_little_endian(out.data(), out.size(), sizeof(Scalar));
  return out;
}

template <class RowMajor>
RowMajor decode_row_major(std::string_view bytes, int rows, int cols) {
  using Scalar = typename RowMajor::Scalar;
  RowMajor R(rows, cols);
  const size_t n = sizeof(Scalar) * static_cast<size_t>(R.size());
  if (n > 0 && bytes.size() >= n) std::memcpy(R.data(), bytes.data(), n);  // blobs may be unaligned
  swap_to_little_endian(reinterpret_cast<char*>(R.data()), n, sizeof(Scalar));
  return R;
}

}  // namespace

std::string encode_vertices(const Eigen::MatrixXd& V) {
  if (V.rows() == 0) return {};
  return encode_row_major<RowMajorXd>(V);
}

Eigen::MatrixXd decode_vertices(std::string_view bytes, int rows) {
  return decode_row_major<RowMajorXd>(bytes, rows, 3);
}

std::string encode_int32(const Eigen::MatrixXi& M) { return encode_row_major<RowMajorXi>(M); }

Eigen::MatrixXi decode_int32(std::string_view bytes, int rows, int cols) {
  return decode_row_major<RowMajorXi>(bytes, rows, cols);
}

std::string encode_int32(const Eigen::VectorXi& v) {
  std::string out(sizeof(int) * static_cast<size_t>(v.size()), '\0');
  if (!out.empty()) std::memcpy(out.data(), v.data(), out.size());
  swap_to_little_endian(out.data(), out.size(), sizeof(int));
  return out;
}

Eigen::VectorXi decode_int32_vector(std::string_view bytes, int n) {
  Eigen::VectorXi v(n);
  const size_t size = sizeof(int) * static_cast<size_t>(n);
  if (size > 0 && bytes.size() >= size) std::memcpy(v.data(), bytes.data(), size);
  swap_to_little_endian(reinterpret_cast<char*>(v.data()), size, sizeof(int));
  return v;
}

std::string encode_string_array(const std::vector<std::string>& names) {
  // Compact, UTF-8 passed through, control characters as \u00XX: the text earlier versions wrote.
  return nlohmann::json(names).dump(-1, ' ', false, nlohmann::json::error_handler_t::strict);
}

std::optional<std::vector<std::string>> decode_string_array(std::string_view text) {
  nlohmann::json doc;
  JsonProblem problem;
  if (!try_parse_bounded_json(text, doc, problem) || !doc.is_array()) return std::nullopt;
  std::vector<std::string> out;
  out.reserve(doc.size());
  for (const nlohmann::json& item : doc) {
    if (!item.is_string()) return std::nullopt;
    out.push_back(item.get<std::string>());
  }
  return out;
}

}  // namespace partsynth
