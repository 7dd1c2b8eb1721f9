#include "partsynth/store/blob_codec.h"

#include <bit>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace partsynth {
namespace {

static_assert(sizeof(double) == 8 && sizeof(int) == 4,
              "the store assumes 8-byte doubles, 4-byte ints");
static_assert(std::endian::native == std::endian::little || std::endian::native == std::endian::big,
              "mixed-endian platforms are not supported");

constexpr bool k_swap = std::endian::native == std::endian::big;

/// Reverse the byte order of every `width`-byte element of buf (big-endian hosts only).
void swap_elements(char* buf, size_t n_bytes, size_t width) {
  for (size_t at = 0; at + width <= n_bytes; at += width)
    for (size_t i = 0; i < width / 2; ++i) std::swap(buf[at + i], buf[at + width - 1 - i]);
}

using RowMajorXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using RowMajorXi = Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

template <class RowMajor, class Dense>
std::string encode_row_major(const Dense& M) {
  using Scalar = typename RowMajor::Scalar;
  const RowMajor R = M;
  std::string out(sizeof(Scalar) * static_cast<size_t>(R.size()), '\0');
  if (!out.empty()) std::memcpy(out.data(), R.data(), out.size());
  if constexpr (k_swap) swap_elements(out.data(), out.size(), sizeof(Scalar));
  return out;
}

template <class RowMajor>
RowMajor decode_row_major(std::string_view bytes, int rows, int cols) {
  using Scalar = typename RowMajor::Scalar;
  RowMajor R(rows, cols);
  const size_t n = sizeof(Scalar) * static_cast<size_t>(R.size());
  if (n > 0 && bytes.size() >= n) std::memcpy(R.data(), bytes.data(), n);  // blobs may be unaligned
  if constexpr (k_swap) swap_elements(reinterpret_cast<char*>(R.data()), n, sizeof(Scalar));
  return R;
}

void append_utf8(std::string& out, uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

/// Minimal parser for a JSON array of strings.
class StringArrayParser {
 public:
  explicit StringArrayParser(std::string_view s) : s_(s) {}

  std::optional<std::vector<std::string>> parse() {
    std::vector<std::string> out;
    skip_ws();
    if (!eat('[')) return std::nullopt;
    skip_ws();
    if (eat(']')) return finish(std::move(out));
    for (;;) {
      skip_ws();
      std::string item;
      if (!string(item)) return std::nullopt;
      out.push_back(std::move(item));
      skip_ws();
      if (eat(']')) return finish(std::move(out));
      if (!eat(',')) return std::nullopt;
    }
  }

 private:
  std::optional<std::vector<std::string>> finish(std::vector<std::string> out) {
    skip_ws();
    if (i_ != s_.size()) return std::nullopt;
    return out;
  }
  void skip_ws() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t' || s_[i_] == '\r'))
      ++i_;
  }
  bool eat(char c) {
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  bool hex4(uint32_t& v) {
    if (i_ + 4 > s_.size()) return false;
    v = 0;
    for (int k = 0; k < 4; ++k) {
      char c = s_[i_++];
      v <<= 4;
      if (c >= '0' && c <= '9')
        v |= static_cast<uint32_t>(c - '0');
      else if (c >= 'a' && c <= 'f')
        v |= static_cast<uint32_t>(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F')
        v |= static_cast<uint32_t>(c - 'A' + 10);
      else
        return false;
    }
    return true;
  }
  bool string(std::string& out) {
    if (!eat('"')) return false;
    while (i_ < s_.size()) {
      char c = s_[i_++];
      if (c == '"') return true;
      if (static_cast<unsigned char>(c) < 0x20) return false;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i_ >= s_.size()) return false;
      char e = s_[i_++];
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          uint32_t cp = 0;
          if (!hex4(cp)) return false;
          if (cp >= 0xD800 && cp < 0xDC00) {  // high surrogate: a low one must follow
            uint32_t lo = 0;
            if (!eat('\\') || !eat('u') || !hex4(lo) || lo < 0xDC00 || lo >= 0xE000) return false;
            cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
          } else if (cp >= 0xDC00 && cp < 0xE000) {
            return false;
          }
          append_utf8(out, cp);
          break;
        }
        default:
          return false;
      }
    }
    return false;  // unterminated
  }

  std::string_view s_;
  size_t i_ = 0;
};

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
  if constexpr (k_swap) swap_elements(out.data(), out.size(), sizeof(int));
  return out;
}

Eigen::VectorXi decode_int32_vector(std::string_view bytes, int n) {
  Eigen::VectorXi v(n);
  const size_t size = sizeof(int) * static_cast<size_t>(n);
  if (size > 0 && bytes.size() >= size) std::memcpy(v.data(), bytes.data(), size);
  if constexpr (k_swap) swap_elements(reinterpret_cast<char*>(v.data()), size, sizeof(int));
  return v;
}

std::string encode_string_array(const std::vector<std::string>& names) {
  std::string out = "[";
  for (size_t k = 0; k < names.size(); ++k) {
    if (k) out += ',';
    out += '"';
    for (char c : names[k]) {
      switch (c) {
        case '"':
          out += "\\\"";
          break;
        case '\\':
          out += "\\\\";
          break;
        case '\n':
          out += "\\n";
          break;
        case '\r':
          out += "\\r";
          break;
        case '\t':
          out += "\\t";
          break;
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
            out += buf;
          } else {
            out += c;
          }
      }
    }
    out += '"';
  }
  out += ']';
  return out;
}

std::optional<std::vector<std::string>> decode_string_array(std::string_view json) {
  return StringArrayParser(json).parse();
}

}  // namespace partsynth
