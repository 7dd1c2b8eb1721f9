#include "partsynth/core/name_check.h"

#include <algorithm>
#include <cstdint>

#include "partsynth/core/error.h"

namespace partsynth {
namespace {

/// Decode the UTF-8 sequence at name[i]; returns its length, 0 when invalid.
size_t decode_utf8(std::string_view s, size_t i, uint32_t& cp) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  size_t len;
  uint32_t min;
  if (c < 0x80) {
    cp = c;
    return 1;
  } else if ((c & 0xE0) == 0xC0) {
    len = 2, cp = c & 0x1Fu, min = 0x80;
  } else if ((c & 0xF0) == 0xE0) {
    len = 3, cp = c & 0x0Fu, min = 0x800;
  } else if ((c & 0xF8) == 0xF0) {
    len = 4, cp = c & 0x07u, min = 0x10000;
  } else {
    return 0;
  }
  if (i + len > s.size()) return 0;
  for (size_t k = 1; k < len; ++k) {
    if ((b(i + k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (b(i + k) & 0x3Fu);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return len;
}

std::string hex_code(uint32_t cp) {
  static const char* digits = "0123456789ABCDEF";
  std::string h;
  for (int shift = 12; shift >= 0; shift -= 4) h += digits[(cp >> shift) & 0xF];
  return "U+" + h;
}

}  // namespace

std::string name_problem(std::string_view name) {
  for (size_t i = 0; i < name.size();) {
    uint32_t cp = 0;
    const size_t len = decode_utf8(name, i, cp);
    if (len == 0) return "byte " + std::to_string(i) + " is not valid UTF-8";
    if (cp < 0x20 || (cp >= 0x7F && cp <= 0x9F))
      return "has the control character " + hex_code(cp) + " at byte " + std::to_string(i);
    if ((cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069))
      return "has the bidirectional formatting character " + hex_code(cp) + " at byte " +
             std::to_string(i);
    i += len;
  }
  return "";
}

std::string printable_name(std::string_view name) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  const size_t n = std::min<size_t>(name.size(), 60);
  for (size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    if (c >= 0x20 && c < 0x7F && c != '\\') {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += digits[c >> 4];
      out += digits[c & 0xF];
    }
  }
  if (name.size() > n) out += "...";
  return out;
}

void check_name(std::string_view name, const std::string& file, const std::string& element,
                const std::string& what) {
  const std::string problem = name_problem(name);
  if (!problem.empty())
    throw InputError(file, element, what + " '" + printable_name(name) + "' " + problem);
}

}  // namespace partsynth
